#include "core/recording/header_json.h"

#include "core/json_document.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

namespace nf {
namespace {

using nlohmann::json;

// HarmonicSeries allocates dense arrays up to the largest order, so an order read from a
// file must be bounded before construction; 64 is the calibration-file limit as well.
constexpr int kMaxHarmonicOrder = 64;

// ---- writing ---------------------------------------------------------------------------

json toJson(const Site& s) { return {{"name", s.name}, {"latitude_rad", s.latitude_rad}}; }

json toJson(const Instrument& i) {
    return {{"tilt_rad", i.tilt_rad},
            {"scale_factor_rad_per_pulse", i.scale_factor_rad},
            {"sample_rate_hz", i.sample_rate_hz},
            {"counts_per_turn", i.counts_per_turn},
            {"table_rate_rad_s", i.table_rate_rad_s},
            {"arw_rad_sqrt_s", i.arw_rad_sqrt_s}};
}

json toJson(const GyroErrors& g) {
    return {{"bias_rad_s", g.bias_rad_s},
            {"arw_rad_sqrt_s", g.arw_rad_sqrt_s},
            {"bias_instability_rad_s", g.bias_instability_rad_s},
            {"bias_correlation_s", g.bias_correlation_s},
            {"rate_random_walk_rad_s_sqrt_s", g.rate_random_walk_rad_s_sqrt_s},
            {"scale_factor_error_relative", g.scale_factor_error}};
}

json toJson(const FlickerBias& f) {
    return {{"instability_rad_s", f.instability_rad_s}, {"shortest_s", f.shortest_s}, {"longest_s", f.longest_s}};
}

json toJson(const HarmonicSeries& h) {
    json list = json::array();
    for (const Harmonic& term : h.harmonics())
        list.push_back({{"k", term.k}, {"sin_rad", term.sin}, {"cos_rad", term.cos}});
    return {{"a0_rad", h.a0()}, {"harmonics", std::move(list)}};
}

json toJson(const TableErrors& t) {
    return {{"periodic", toJson(t.periodic)},
            {"encoder_noise_rad", t.encoder_noise_rad},
            {"rate_ripple_relative", t.rate_ripple_relative},
            {"rate_ripple_hz", t.rate_ripple_hz},
            {"latency_s", t.latency_s},
            {"level_tilt_x_rad", t.level_tilt_x_rad},
            {"level_tilt_y_rad", t.level_tilt_y_rad},
            {"acceleration_rad_s2", t.acceleration_rad_s2}};
}

json toJson(const SimulationConfig& c) {
    return {{"site", toJson(c.site)},
            {"instrument", toJson(c.instrument)},
            {"gyro", toJson(c.gyro)},
            {"flicker", toJson(c.flicker)},
            {"table", toJson(c.table)},
            {"azimuth_rad", c.azimuth_rad},
            {"duration_s", c.duration_s},
            {"start_angle_rad", c.start_angle_rad},
            {"direction", c.direction},
            {"reverse", c.reverse},
            {"start_at_rest", c.start_at_rest},
            {"seed", c.seed},
            {"gyro_counter_start", c.gyro_counter_start},
            {"sequence_start", c.sequence_start},
            {"temperature_c", c.temperature_c}};
}

// ---- reading ---------------------------------------------------------------------------

// A view of one JSON object that remembers its path, so every error names the field the
// way a user would find it in the file. The first error sticks; later reads are no-ops.
class Fields {
public:
    /// KeepMissing: a missing key leaves its field as it was (the archive's columns, which rows
    /// of an older program may lack); otherwise it is an error.
    enum class Missing { Error, Keep };

    Fields(const json& object, std::string path, std::string& error, Missing missing = Missing::Error)
        : object_(object), path_(std::move(path)), error_(error), missing_(missing) {
        if (error_.empty() && !object_.is_object()) error_ = where() + "expected an object";
    }

    bool ok() const { return error_.empty(); }

    void text(const char* key, std::string& out) {
        if (const json* v = find(key)) {
            if (v->is_string()) out = v->get<std::string>();
            else fail(key, "expected a string");
        }
    }

    void number(const char* key, double& out) {
        if (const json* v = find(key)) {
            if (v->is_number() && std::isfinite(v->get<double>())) out = v->get<double>();
            else fail(key, "not a finite number");
        }
    }

    void boolean(const char* key, bool& out) {
        if (const json* v = find(key)) {
            if (v->is_boolean()) out = v->get<bool>();
            else fail(key, "expected true or false");
        }
    }

    template <typename Int>
    void integer(const char* key, Int& out, Int lo = std::numeric_limits<Int>::min(),
                 Int hi = std::numeric_limits<Int>::max()) {
        const json* v = find(key);
        if (!v) return;
        if (!inRange(*v, lo, hi)) {
            fail(key, "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
            return;
        }
        out = v->is_number_unsigned() ? static_cast<Int>(v->get<std::uint64_t>())
                                      : static_cast<Int>(v->get<std::int64_t>());
    }

    /// The sub-object at `key` (or null when missing / after an error).
    const json* child(const char* key) { return find(key); }
    std::string path(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
    void fail(const char* key, const std::string& why) {
        if (error_.empty()) error_ = path(key) + ": " + why;
    }

private:
    std::string where() const { return path_.empty() ? "" : path_ + ": "; }

    const json* find(const char* key) {
        if (!ok()) return nullptr;
        auto it = object_.find(key);
        if (it == object_.end()) {
            if (missing_ == Missing::Error) fail(key, "missing");
            return nullptr;
        }
        return &*it;
    }

    template <typename Int>
    static bool inRange(const json& v, Int lo, Int hi) {
        // Floats are refused even when integral: the writer never emits them.
        if (v.is_number_unsigned()) {
            const std::uint64_t u = v.get<std::uint64_t>();
            return std::cmp_greater_equal(u, lo) && std::cmp_less_equal(u, hi);
        }
        if (v.is_number_integer()) {
            const std::int64_t s = v.get<std::int64_t>();
            return std::cmp_greater_equal(s, lo) && std::cmp_less_equal(s, hi);
        }
        return false;
    }

    const json& object_;
    std::string path_;
    std::string& error_;
    Missing missing_;
};

void readSite(const json& j, const std::string& path, std::string& error, Site& out) {
    Fields f(j, path, error);
    f.text("name", out.name);
    f.number("latitude_rad", out.latitude_rad);
}

void readInstrument(const json& j, const std::string& path, std::string& error, Instrument& out,
                    Fields::Missing missing = Fields::Missing::Error) {
    Fields f(j, path, error, missing);
    f.number("tilt_rad", out.tilt_rad);
    f.number("scale_factor_rad_per_pulse", out.scale_factor_rad);
    f.number("sample_rate_hz", out.sample_rate_hz);
    f.integer<std::int64_t>("counts_per_turn", out.counts_per_turn);
    f.number("table_rate_rad_s", out.table_rate_rad_s);
    f.number("arw_rad_sqrt_s", out.arw_rad_sqrt_s);
}

void readGyro(const json& j, const std::string& path, std::string& error, GyroErrors& out) {
    Fields f(j, path, error);
    f.number("bias_rad_s", out.bias_rad_s);
    f.number("arw_rad_sqrt_s", out.arw_rad_sqrt_s);
    f.number("bias_instability_rad_s", out.bias_instability_rad_s);
    f.number("bias_correlation_s", out.bias_correlation_s);
    f.number("rate_random_walk_rad_s_sqrt_s", out.rate_random_walk_rad_s_sqrt_s);
    f.number("scale_factor_error_relative", out.scale_factor_error);
}

void readFlicker(const json& j, const std::string& path, std::string& error, FlickerBias& out) {
    Fields f(j, path, error);
    f.number("instability_rad_s", out.instability_rad_s);
    f.number("shortest_s", out.shortest_s);
    f.number("longest_s", out.longest_s);
}

void readHarmonic(const json& j, const std::string& path, std::string& error, Harmonic& out) {
    Fields f(j, path, error);
    f.integer<int>("k", out.k, 1, kMaxHarmonicOrder);
    f.number("sin_rad", out.sin);
    f.number("cos_rad", out.cos);
}

void readSeries(const json& j, const std::string& path, std::string& error, HarmonicSeries& out) {
    Fields f(j, path, error);
    double a0 = 0.0;
    f.number("a0_rad", a0);
    const json* list = f.child("harmonics");
    if (!f.ok()) return;
    if (!list->is_array()) {
        f.fail("harmonics", "expected an array");
        return;
    }
    std::vector<Harmonic> terms;
    std::set<int> orders;
    for (std::size_t i = 0; i < list->size() && error.empty(); ++i) {
        const std::string itemPath = f.path("harmonics") + "[" + std::to_string(i) + "]";
        Harmonic h;
        readHarmonic((*list)[i], itemPath, error, h);
        if (error.empty() && !orders.insert(h.k).second)
            error = itemPath + ".k: order " + std::to_string(h.k) + " appears twice";
        terms.push_back(h);
    }
    if (error.empty()) out = HarmonicSeries(a0, std::move(terms));
}

void readTable(const json& j, const std::string& path, std::string& error, TableErrors& out) {
    Fields f(j, path, error);
    if (const json* periodic = f.child("periodic")) readSeries(*periodic, f.path("periodic"), error, out.periodic);
    f.number("encoder_noise_rad", out.encoder_noise_rad);
    f.number("rate_ripple_relative", out.rate_ripple_relative);
    f.number("rate_ripple_hz", out.rate_ripple_hz);
    f.number("latency_s", out.latency_s);
    f.number("level_tilt_x_rad", out.level_tilt_x_rad);
    f.number("level_tilt_y_rad", out.level_tilt_y_rad);
    f.number("acceleration_rad_s2", out.acceleration_rad_s2);
}

void readTruth(const json& j, const std::string& path, std::string& error, SimulationConfig& out) {
    Fields f(j, path, error);
    if (const json* v = f.child("site")) readSite(*v, f.path("site"), error, out.site);
    if (const json* v = f.child("instrument")) readInstrument(*v, f.path("instrument"), error, out.instrument);
    if (const json* v = f.child("gyro")) readGyro(*v, f.path("gyro"), error, out.gyro);
    // Written since the simulator has a flicker bias; a recording from before has none.
    if (auto v = j.find("flicker"); f.ok() && v != j.end() && !v->is_null())
        readFlicker(*v, f.path("flicker"), error, out.flicker);
    if (const json* v = f.child("table")) readTable(*v, f.path("table"), error, out.table);
    f.number("azimuth_rad", out.azimuth_rad);
    f.number("duration_s", out.duration_s);
    f.number("start_angle_rad", out.start_angle_rad);
    f.integer<int>("direction", out.direction, -1, 1);
    f.boolean("reverse", out.reverse);
    f.boolean("start_at_rest", out.start_at_rest);
    f.integer<std::uint64_t>("seed", out.seed);
    f.integer<std::uint32_t>("gyro_counter_start", out.gyro_counter_start);
    f.integer<std::uint32_t>("sequence_start", out.sequence_start);
    f.number("temperature_c", out.temperature_c);
}

void readHeader(const json& j, std::string& error, RecordingHeader& out) {
    Fields f(j, "", error);
    f.text("created_utc", out.created_utc);
    f.text("source", out.source);
    f.text("device_identity", out.device_identity);
    f.text("notes", out.notes);
    if (const json* v = f.child("site")) readSite(*v, "site", error, out.site);
    if (const json* v = f.child("instrument")) readInstrument(*v, "instrument", error, out.instrument);
    if (!error.empty()) return;
    auto truth = j.find("truth");
    if (truth == j.end() || truth->is_null()) return;
    SimulationConfig config;
    readTruth(*truth, "truth", error, config);
    if (error.empty()) out.truth = std::move(config);
}

}  // namespace

std::string headerToJson(const RecordingHeader& h) {
    json j = {{"created_utc", h.created_utc},
              {"source", h.source},
              {"device_identity", h.device_identity},
              {"notes", h.notes},
              {"site", toJson(h.site)},
              {"instrument", toJson(h.instrument)}};
    if (h.truth) j["truth"] = toJson(*h.truth);
    return j.dump(2, ' ', false, json::error_handler_t::replace);
}

std::string instrumentToJson(const Instrument& instrument) { return toJson(instrument).dump(); }

std::string instrumentFromJson(const std::string& text, Instrument& out) {
    json j;
    if (std::string e = parseJsonDocument(text, j); !e.empty()) return "instrument JSON: " + e;
    std::string error;
    Instrument parsed = out;
    readInstrument(j, "instrument", error, parsed, Fields::Missing::Keep);
    if (error.empty()) out = parsed;
    return error;
}

std::string headerFromJson(const std::string& text, RecordingHeader& out) {
    json j;
    if (std::string e = parseJsonDocument(text, j); !e.empty()) return "header JSON: " + e;
    std::string error;
    RecordingHeader parsed;
    readHeader(j, error, parsed);
    if (error.empty()) out = std::move(parsed);
    return error;
}

}  // namespace nf
