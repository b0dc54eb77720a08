#include "survey/job_json.h"

#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>

#include "core/json_document.h"
#include "core/printable_excerpt.h"
#include "core/units.h"

namespace nf::survey {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kFormat = "northfinder-job";
constexpr int kVersion = 1;

std::string dumpText(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }
std::string found(const Json& j) { return " (found " + printableExcerpt(dumpText(j), 43, NonAscii::Keep) + ")"; }

// ---- writing ------------------------------------------------------------------------------
double deg(double rad) { return units::radToDeg(rad); }
double arcsec(double rad) { return units::radToArcsec(rad); }

}  // namespace

Json stationToJson(const Station& s) {
    Json j;
    j["name"] = s.name;
    if (s.geodetic)
        j["position"] = {{"latitude_deg", deg(s.geodetic->latitude_rad)},
                         {"longitude_deg", deg(s.geodetic->longitude_rad)},
                         {"height_m", s.geodetic->height_m}};
    if (s.grid)
        j["grid"] = {{"easting_m", s.grid->easting_m}, {"northing_m", s.grid->northing_m}, {"crs", s.grid->crs}};
    if (s.convergence_rad) j["convergence_deg"] = deg(*s.convergence_rad);
    j["laplace_arcsec"] = arcsec(s.laplace_rad);
    return j;
}

namespace {

Json lineJson(const Line& l) {
    Json j = {{"name", l.name}, {"station", l.station}, {"target", l.target}, {"known_edge", l.knownEdge}};
    if (l.gridAzimuth_rad) j["grid_azimuth_deg"] = deg(*l.gridAzimuth_rad);
    j["grid_azimuth_sigma_arcsec"] = arcsec(l.gridAzimuthSigma_rad);
    j["arc_to_chord_arcsec"] = arcsec(l.arcToChord_rad);
    return j;
}

Json runJson(const Run& r) {
    const Measurement& m = r.measured;
    return {{"id", r.id},
            {"line", r.line},
            {"group", runGroupName(r.group)},
            {"session_uuid", r.sessionUuid},
            {"started_utc", r.startedUtc},
            {"duration_s", r.duration_s},
            {"measured",
             {{"azimuth_deg", deg(m.azimuth_rad)},
              {"sigma_arcsec", arcsec(m.sigma_rad)},
              {"valid", m.valid},
              {"problem", m.problem},
              {"earth_rate_ratio", m.earthRateRatio},
              {"reversal", m.reversal}}},
            {"beta_deg", deg(r.beta_rad)},
            {"beta_sigma_arcsec", arcsec(r.betaSigma_rad)},
            {"decision", r.rejected ? "rejected" : "accepted"},
            {"reason", r.reason}};
}

Json limitsJson(const ToleranceLimits& l) {
    return {{"run_spread_arcsec", arcsec(l.runSpread_rad)},
            {"orientation_mean_error_arcsec", arcsec(l.orientationMeanError_rad)},
            {"constant_drift_arcsec", arcsec(l.constantDrift_rad)},
            {"independent_orientations_arcsec", arcsec(l.independentOrientations_rad)}};
}

// ---- reading: each reader names the path of what it refuses ------------------------------
class Object {
public:
    Object(const Json& j, std::string path) : j_(j), path_(std::move(path)) {}

    std::string at(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

    /// Unknown keys are refused: a misspelt optional key would otherwise be lost silently.
    std::string onlyKeys(std::initializer_list<const char*> keys) const {
        for (auto it = j_.begin(); it != j_.end(); ++it) {
            bool known = false;
            for (const char* k : keys) known = known || it.key() == k;
            if (!known) return at(it.key().c_str()) + ": unknown key";
        }
        return {};
    }
    const Json* find(const char* key) const {
        auto it = j_.find(key);
        return it == j_.end() ? nullptr : &*it;
    }
    std::string string(const char* key, std::string& out, bool required = true) const {
        const Json* v = find(key);
        if (!v) return required ? at(key) + ": missing" : std::string();
        if (!v->is_string()) return at(key) + ": expected a string" + found(*v);
        out = v->get<std::string>();
        return {};
    }
    std::string boolean(const char* key, bool& out, bool required = true) const {
        const Json* v = find(key);
        if (!v) return required ? at(key) + ": missing" : std::string();
        if (!v->is_boolean()) return at(key) + ": expected true or false" + found(*v);
        out = v->get<bool>();
        return {};
    }
    std::string number(const char* key, double& out, bool required = true) const {
        const Json* v = find(key);
        if (!v) return required ? at(key) + ": missing" : std::string();
        if (!v->is_number() || !std::isfinite(v->get<double>())) return at(key) + ": not a finite number" + found(*v);
        out = v->get<double>();
        return {};
    }
    // A number in degrees or arcseconds, returned in radians.
    std::string degrees(const char* key, double& rad, bool required = true) const {
        double v = units::radToDeg(rad);
        if (std::string e = number(key, v, required); !e.empty()) return e;
        rad = units::degToRad(v);
        return {};
    }
    std::string arcseconds(const char* key, double& rad, bool required = true) const {
        double v = units::radToArcsec(rad);
        if (std::string e = number(key, v, required); !e.empty()) return e;
        rad = units::arcsecToRad(v);
        return {};
    }
    std::string object(const char* key, const Json*& out) const {
        out = find(key);
        if (out && !out->is_object()) return at(key) + ": expected an object" + found(*out);
        return {};
    }
    std::string array(const char* key, const Json*& out) const {
        out = find(key);
        if (!out) return at(key) + ": missing";
        if (!out->is_array()) return at(key) + ": expected an array" + found(*out);
        return {};
    }

private:
    const Json& j_;
    std::string path_;
};

#define NF_TRY(expr)                                \
    do {                                            \
        if (std::string e_ = (expr); !e_.empty()) { \
            return e_;                              \
        }                                           \
    } while (false)

// An optional member object, read by `read` into `out` when present.
template <class T, class Read>
std::string readOptionalObject(const Object& parent, const char* key, std::optional<T>& out, Read read) {
    const Json* member = nullptr;
    NF_TRY(parent.object(key, member));
    if (!member) return {};
    T value;
    NF_TRY(read(Object(*member, parent.at(key)), value));
    out = value;
    return {};
}

std::string readGeodetic(const Object& p, GeodeticPosition& g) {
    NF_TRY(p.onlyKeys({"latitude_deg", "longitude_deg", "height_m"}));
    NF_TRY(p.degrees("latitude_deg", g.latitude_rad));
    NF_TRY(p.degrees("longitude_deg", g.longitude_rad));
    return p.number("height_m", g.height_m, false);
}

std::string readGrid(const Object& p, GridPosition& g) {
    NF_TRY(p.onlyKeys({"easting_m", "northing_m", "crs"}));
    NF_TRY(p.number("easting_m", g.easting_m));
    NF_TRY(p.number("northing_m", g.northing_m));
    return p.string("crs", g.crs);
}

std::string readStation(const Json& j, const std::string& path, Station& s) {
    if (!j.is_object()) return path + ": expected an object" + found(j);
    const Object o(j, path);
    NF_TRY(o.onlyKeys({"name", "position", "grid", "convergence_deg", "laplace_arcsec"}));
    NF_TRY(o.string("name", s.name));
    NF_TRY(readOptionalObject(o, "position", s.geodetic, readGeodetic));
    NF_TRY(readOptionalObject(o, "grid", s.grid, readGrid));
    if (o.find("convergence_deg")) {
        double gamma = 0.0;
        NF_TRY(o.degrees("convergence_deg", gamma));
        s.convergence_rad = gamma;
    }
    NF_TRY(o.arcseconds("laplace_arcsec", s.laplace_rad, false));
    return {};
}

std::string readLine(const Json& j, const std::string& path, Line& l) {
    if (!j.is_object()) return path + ": expected an object" + found(j);
    const Object o(j, path);
    NF_TRY(o.onlyKeys({"name", "station", "target", "known_edge", "grid_azimuth_deg", "grid_azimuth_sigma_arcsec",
                       "arc_to_chord_arcsec"}));
    NF_TRY(o.string("name", l.name));
    NF_TRY(o.string("station", l.station));
    NF_TRY(o.string("target", l.target));
    NF_TRY(o.boolean("known_edge", l.knownEdge));
    if (o.find("grid_azimuth_deg")) {
        double alpha = 0.0;
        NF_TRY(o.degrees("grid_azimuth_deg", alpha));
        l.gridAzimuth_rad = alpha;
    }
    NF_TRY(o.arcseconds("grid_azimuth_sigma_arcsec", l.gridAzimuthSigma_rad, false));
    NF_TRY(o.arcseconds("arc_to_chord_arcsec", l.arcToChord_rad, false));
    return {};
}

std::string readRun(const Json& j, const std::string& path, Run& r) {
    if (!j.is_object()) return path + ": expected an object" + found(j);
    const Object o(j, path);
    NF_TRY(o.onlyKeys({"id", "line", "group", "session_uuid", "started_utc", "duration_s", "measured", "beta_deg",
                       "beta_sigma_arcsec", "decision", "reason"}));
    const Json* id = o.find("id");
    if (!id) return o.at("id") + ": missing";
    if (!id->is_number_integer() || id->get<std::int64_t>() < 1 || id->get<std::int64_t>() > 1000000)
        return o.at("id") + ": expected an integer from 1 to 1000000" + found(*id);
    r.id = static_cast<int>(id->get<std::int64_t>());
    NF_TRY(o.string("line", r.line));
    std::string group;
    NF_TRY(o.string("group", group));
    if (!parseRunGroup(group, r.group)) return o.at("group") + ": expected \"before\", \"middle\" or \"after\"";
    // Optional: files written before runs knew their session have none.
    NF_TRY(o.string("session_uuid", r.sessionUuid, false));
    NF_TRY(o.string("started_utc", r.startedUtc, false));
    NF_TRY(o.number("duration_s", r.duration_s, false));
    const Json* measured = nullptr;
    NF_TRY(o.object("measured", measured));
    if (!measured) return o.at("measured") + ": missing";
    const Object m(*measured, o.at("measured"));
    NF_TRY(m.onlyKeys({"azimuth_deg", "sigma_arcsec", "valid", "problem", "earth_rate_ratio", "reversal"}));
    NF_TRY(m.boolean("valid", r.measured.valid));
    NF_TRY(m.degrees("azimuth_deg", r.measured.azimuth_rad, r.measured.valid));
    NF_TRY(m.arcseconds("sigma_arcsec", r.measured.sigma_rad, r.measured.valid));
    NF_TRY(m.string("problem", r.measured.problem, false));
    NF_TRY(m.number("earth_rate_ratio", r.measured.earthRateRatio, false));
    NF_TRY(m.boolean("reversal", r.measured.reversal, false));
    NF_TRY(o.degrees("beta_deg", r.beta_rad));
    NF_TRY(o.arcseconds("beta_sigma_arcsec", r.betaSigma_rad, false));
    std::string decision = "accepted";
    NF_TRY(o.string("decision", decision, false));
    if (decision != "accepted" && decision != "rejected")
        return o.at("decision") + ": expected \"accepted\" or \"rejected\"";
    r.rejected = decision == "rejected";
    NF_TRY(o.string("reason", r.reason, false));
    return {};
}

template <class T, class Read>
std::string readArray(const Object& top, const char* key, std::vector<T>& out, Read read) {
    const Json* list = nullptr;
    NF_TRY(top.array(key, list));
    for (std::size_t i = 0; i < list->size(); ++i) {
        T item;
        NF_TRY(read((*list)[i], std::string(key) + "[" + std::to_string(i) + "]", item));
        out.push_back(std::move(item));
    }
    return {};
}

std::string readTolerance(const Object& top, Job& job) {
    const Json* t = nullptr;
    NF_TRY(top.object("tolerance", t));
    if (!t) return "tolerance: missing";
    const Object o(*t, "tolerance");
    NF_TRY(o.onlyKeys({"preset", "custom"}));
    std::string preset;
    NF_TRY(o.string("preset", preset));
    const auto p = parseTolerancePreset(preset);
    if (!p) return "tolerance.preset: expected \"15\\\"\", \"25\\\"\" or \"custom\"" + found(Json(preset));
    job.tolerancePreset = *p;
    const Json* custom = nullptr;
    NF_TRY(o.object("custom", custom));
    if (!custom) return *p == TolerancePreset::Custom ? "tolerance.custom: missing" : std::string();
    const Object c(*custom, "tolerance.custom");
    NF_TRY(c.onlyKeys({"run_spread_arcsec", "orientation_mean_error_arcsec", "constant_drift_arcsec",
                       "independent_orientations_arcsec"}));
    NF_TRY(c.arcseconds("run_spread_arcsec", job.customLimits.runSpread_rad));
    NF_TRY(c.arcseconds("orientation_mean_error_arcsec", job.customLimits.orientationMeanError_rad));
    NF_TRY(c.arcseconds("constant_drift_arcsec", job.customLimits.constantDrift_rad));
    NF_TRY(c.arcseconds("independent_orientations_arcsec", job.customLimits.independentOrientations_rad));
    return {};
}

std::string readJob(const Json& doc, Job& job) {
    if (!doc.is_object()) return "the job file is not a JSON object";
    const Object top(doc, "");
    NF_TRY(top.onlyKeys(
        {"format", "version", "name", "instrument", "procedure", "tolerance", "units", "stations", "lines", "runs"}));
    std::string format;
    NF_TRY(top.string("format", format));
    if (format != kFormat) return std::string("format: expected \"") + kFormat + "\"" + found(Json(format));
    const Json* version = top.find("version");
    if (!version) return "version: missing";
    if (!version->is_number_integer() || version->get<std::int64_t>() != kVersion)
        return "version: " + dumpText(*version) + " is not supported (this program reads version 1)";
    NF_TRY(top.string("name", job.name, false));
    NF_TRY(top.string("instrument", job.instrument, false));
    std::string procedure = procedureText(job.procedure);
    NF_TRY(top.string("procedure", procedure, false));
    NF_TRY(parseProcedure(procedure, job.procedure));
    NF_TRY(readTolerance(top, job));
    std::string unit(projectUnitName(job.units));
    NF_TRY(top.string("units", unit, false));
    const auto u = parseProjectUnit(unit);
    if (!u) return "units: expected \"dms\", \"deg\", \"gon\", \"mil6400\" or \"mil6000\"" + found(Json(unit));
    job.units = *u;
    NF_TRY(readArray(top, "stations", job.stations, readStation));
    NF_TRY(readArray(top, "lines", job.lines, readLine));
    NF_TRY(readArray(top, "runs", job.runs, readRun));
    return validate(job);
}

}  // namespace

std::string jobToJson(const Job& job) {
    Json j;
    j["format"] = kFormat;
    j["version"] = kVersion;
    j["name"] = job.name;
    j["instrument"] = job.instrument;
    j["procedure"] = procedureText(job.procedure);
    j["tolerance"] = {{"preset", tolerancePresetName(job.tolerancePreset)}};
    if (job.tolerancePreset == TolerancePreset::Custom) j["tolerance"]["custom"] = limitsJson(job.customLimits);
    j["units"] = projectUnitName(job.units);
    j["stations"] = Json::array();
    for (const Station& s : job.stations) j["stations"].push_back(stationToJson(s));
    j["lines"] = Json::array();
    for (const Line& l : job.lines) j["lines"].push_back(lineJson(l));
    j["runs"] = Json::array();
    for (const Run& r : job.runs) j["runs"].push_back(runJson(r));
    return j.dump(2) + "\n";
}

std::string jobFromJson(const std::string& text, Job& job) {
    Json doc;
    if (std::string e = parseJsonDocument(text, doc); !e.empty()) return e;
    Job read;
    if (std::string e = readJob(doc, read); !e.empty()) return e;
    job = std::move(read);
    return {};
}

}  // namespace nf::survey
