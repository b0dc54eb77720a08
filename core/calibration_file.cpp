// Calibration file I/O. The file carries arcsec (what a lab engineer reads off a fit report);
// the conversion to rad happens here and nowhere else.
//
// Unknown keys are preserved so that a file written by a newer tool, or annotated by hand,
// survives a load/save cycle. Calibration has no per-harmonic slot for them, so the unknown
// keys of harmonic entries travel inside extraJson under the member "harmonics" (a name that
// can never be an unknown top-level key), as an object keyed by the harmonic order:
//     {"operator": "J. Doe", "harmonics": {"3": {"note": "suspect"}}}
// They are keyed by k, not by position, because HarmonicSeries is free to reorder entries.
#include "core/calibration_file.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <system_error>
#include <string>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/json_document.h"
#include "core/printable_excerpt.h"
#include "core/units.h"

namespace nf {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormatName = "northfinder-calibration";
constexpr std::int64_t kVersion = 1;
constexpr double kLimitArcsec = 3600.0;  // a turntable this bad is a broken turntable
constexpr int kMaxOrder = 64;
constexpr std::size_t kMaxFileBytes = 1u << 20;
constexpr const char* kHarmonicExtrasKey = "harmonics";

constexpr const char* kProcedureKey = "procedure";
constexpr const char* kSourceSessionsKey = "source_sessions";

constexpr std::array<const char*, 9> kTopLevelKeys = {
    "format", "version", "units", "a0", "turntable", "date", "harmonics", "procedure", "source_sessions"};
constexpr std::array<const char*, 3> kHarmonicKeys = {"k", "sin", "cos"};

template <std::size_t N>
bool isKnown(const std::string& key, const std::array<const char*, N>& keys) {
    for (const char* k : keys)
        if (key == k) return true;
    return false;
}

std::string dumpText(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

// What was found, short enough for a one-line message.
std::string found(const Json& j) { return " (found " + printableExcerpt(dumpText(j), 43, NonAscii::Keep) + ")"; }

std::string checkFormat(const Json& doc) {
    auto it = doc.find("format");
    if (it == doc.end()) return "format: missing";
    if (!it->is_string() || it->get_ref<const std::string&>() != kFormatName)
        return std::string("format: expected \"") + kFormatName + "\"" + found(*it);
    return {};
}

std::string checkVersion(const Json& doc) {
    auto it = doc.find("version");
    if (it == doc.end()) return "version: missing";
    if (!it->is_number_integer()) return "version: expected the integer 1" + found(*it);
    bool one = it->is_number_unsigned() ? it->get<std::uint64_t>() == 1u : it->get<std::int64_t>() == kVersion;
    if (!one) return "version: " + dumpText(*it) + " is not supported (this program reads version 1)";
    return {};
}

std::string checkUnits(const Json& doc) {
    auto it = doc.find("units");
    if (it == doc.end()) return "units: missing";
    if (!it->is_string() || it->get_ref<const std::string&>() != "arcsec")
        return "units: expected \"arcsec\"" + found(*it);
    return {};
}

std::string readCoefficient(const Json& j, const std::string& path, double& arcsec) {
    if (!j.is_number()) return path + ": not a finite number" + found(j);
    double v = j.get<double>();
    if (!std::isfinite(v)) return path + ": not a finite number";
    if (!(std::fabs(v) < kLimitArcsec)) return path + ": |value| must be below 3600 arcsec" + found(j);
    arcsec = v;
    return {};
}

// Standard errors travel as extra keys of a harmonic entry (so files from the curve fit and
// from the in-situ fit look alike, and an older reader keeps them); they are checked all the same.
constexpr std::array<const char*, 2> kSigmaKeys = {"sin_sigma", "cos_sigma"};

std::string readSigma(const Json& j, const std::string& path) {
    if (!j.is_number() || !std::isfinite(j.get<double>())) return path + ": not a finite number" + found(j);
    const double v = j.get<double>();
    if (!(v >= 0.0 && v < kLimitArcsec)) return path + ": must be from 0 to below 3600 arcsec" + found(j);
    return {};
}

// "procedure": how an in-situ calibration was made. Every member is optional; those present
// must have their type. Unknown members are kept like any other unknown key.
struct ProcedureNumber {
    const char* key;
    double lo, hi;  // accepted range, inclusive
};
constexpr std::array<ProcedureNumber, 11> kProcedureNumbers = {{
    {"table_rate_deg_s", 0.0, 360.0},
    {"latitude_deg", -90.0, 90.0},
    {"tilt_deg", -90.0, 90.0},
    {"sample_rate_hz", 0.0, 1e7},
    {"turns_cw", 0.0, 1e9},
    {"turns_ccw", 0.0, 1e9},
    {"duration_cw_s", 0.0, 1e9},
    {"duration_ccw_s", 0.0, 1e9},
    {"arw_deg_sqrt_h", 0.0, 1e6},
    {"earth_rate_ratio", 0.0, 1e6},
    {"first_harmonic_bias_sigma_arcsec", 0.0, 1e9},
}};

std::string readOrder(const Json& j, const std::string& path, int& k);

std::string checkProcedure(const Json& doc) {
    auto it = doc.find("procedure");
    if (it == doc.end()) return {};
    if (!it->is_object()) return "procedure: expected an object" + found(*it);
    if (auto m = it->find("method"); m != it->end() && !m->is_string())
        return "procedure.method: expected a string" + found(*m);
    if (auto m = it->find("order"); m != it->end()) {
        int k = 0;
        if (auto e = readOrder(*m, "procedure.order", k); !e.empty()) return e;
    }
    for (const ProcedureNumber& n : kProcedureNumbers) {
        auto m = it->find(n.key);
        if (m == it->end()) continue;
        const std::string path = std::string("procedure.") + n.key;
        if (!m->is_number() || !std::isfinite(m->get<double>())) return path + ": not a finite number" + found(*m);
        const double v = m->get<double>();
        if (v < n.lo || v > n.hi) return path + ": out of range" + found(*m);
    }
    return {};
}

std::string checkSourceSessions(const Json& doc) {
    auto it = doc.find("source_sessions");
    if (it == doc.end()) return {};
    if (!it->is_array()) return "source_sessions: expected an array of strings" + found(*it);
    for (std::size_t i = 0; i < it->size(); ++i)
        if (!(*it)[i].is_string())
            return "source_sessions[" + std::to_string(i) + "]: expected a string" + found((*it)[i]);
    return {};
}

std::string readOptionalString(const Json& doc, const char* key, std::string& out) {
    auto it = doc.find(key);
    if (it == doc.end()) return {};
    if (!it->is_string()) return std::string(key) + ": expected a string" + found(*it);
    out = it->get<std::string>();
    return {};
}

bool isLeapYear(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

int daysInMonth(int y, int m) {
    static constexpr std::array<int, 12> kDays = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return (m == 2 && isLeapYear(y)) ? 29 : kDays[static_cast<std::size_t>(m - 1)];
}

std::string checkDate(const std::string& date) {
    constexpr std::array<std::size_t, 2> kDashes = {4, 7};
    bool shaped = date.size() == 10 && date[kDashes[0]] == '-' && date[kDashes[1]] == '-';
    for (std::size_t i = 0; shaped && i < date.size(); ++i)
        if (i != kDashes[0] && i != kDashes[1] && (date[i] < '0' || date[i] > '9')) shaped = false;
    if (!shaped) return "date: expected YYYY-MM-DD" + found(Json(date));
    int y = std::stoi(date.substr(0, 4)), m = std::stoi(date.substr(5, 2)), d = std::stoi(date.substr(8, 2));
    if (m < 1 || m > 12 || d < 1 || d > daysInMonth(y, m)) return "date: " + date + " is not a calendar date";
    return {};
}

std::string readOrder(const Json& j, const std::string& path, int& k) {
    const std::string rangeError = path + ": must be an integer from 1 to 64";
    if (!j.is_number_integer()) return rangeError + found(j);
    if (j.is_number_unsigned()) {
        auto v = j.get<std::uint64_t>();
        if (v < 1 || v > static_cast<std::uint64_t>(kMaxOrder)) return rangeError + found(j);
        k = static_cast<int>(v);
        return {};
    }
    auto v = j.get<std::int64_t>();
    if (v < 1 || v > kMaxOrder) return rangeError + found(j);
    k = static_cast<int>(v);
    return {};
}

std::string readHarmonic(const Json& entry, const std::string& path, Harmonic& h, std::optional<HarmonicSigma>& sigma,
                         Json& extras) {
    if (!entry.is_object()) return path + ": expected an object with k, sin and cos" + found(entry);
    for (const char* key : kHarmonicKeys)
        if (!entry.contains(key)) return path + "." + key + ": missing";
    double sinAs = 0.0, cosAs = 0.0;
    if (auto e = readOrder(entry.at("k"), path + ".k", h.k); !e.empty()) return e;
    if (auto e = readCoefficient(entry.at("sin"), path + ".sin", sinAs); !e.empty()) return e;
    if (auto e = readCoefficient(entry.at("cos"), path + ".cos", cosAs); !e.empty()) return e;
    h.sin = units::arcsecToRad(sinAs);
    h.cos = units::arcsecToRad(cosAs);
    for (const char* key : kSigmaKeys)
        if (auto it = entry.find(key); it != entry.end())
            if (auto e = readSigma(*it, path + "." + key); !e.empty()) return e;
    // Only a pair is a standard error; a lone sigma key stays an unknown key of the entry.
    const bool pair = entry.contains(kSigmaKeys[0]) && entry.contains(kSigmaKeys[1]);
    if (pair)
        sigma = HarmonicSigma{h.k, units::arcsecToRad(entry.at(kSigmaKeys[0]).get<double>()),
                              units::arcsecToRad(entry.at(kSigmaKeys[1]).get<double>())};
    extras = Json::object();
    for (const auto& [key, value] : entry.items())
        if (!isKnown(key, kHarmonicKeys) && !(pair && isKnown(key, kSigmaKeys))) extras[key] = value;
    return {};
}

std::string readHarmonics(const Json& doc, std::vector<Harmonic>& harmonics, std::vector<HarmonicSigma>& sigmas,
                          Json& extrasByK) {
    auto it = doc.find("harmonics");
    if (it == doc.end()) return "harmonics: missing";
    if (!it->is_array()) return "harmonics: expected an array" + found(*it);
    std::map<int, std::size_t> indexOfK;
    for (std::size_t i = 0; i < it->size(); ++i) {
        Harmonic h;
        std::optional<HarmonicSigma> sigma;
        Json extras;
        std::string path = "harmonics[" + std::to_string(i) + "]";
        if (auto e = readHarmonic((*it)[i], path, h, sigma, extras); !e.empty()) return e;
        auto [seen, fresh] = indexOfK.emplace(h.k, i);
        if (!fresh)
            return "harmonics: k = " + std::to_string(h.k) + " appears twice (harmonics[" +
                   std::to_string(seen->second) + "] and " + path + ")";
        if (!extras.empty()) extrasByK[std::to_string(h.k)] = std::move(extras);
        if (sigma) sigmas.push_back(*sigma);
        harmonics.push_back(h);
    }
    std::sort(sigmas.begin(), sigmas.end(), [](const HarmonicSigma& a, const HarmonicSigma& b) { return a.k < b.k; });
    return {};
}

std::string readA0(const Json& doc, double& a0Arcsec) {
    a0Arcsec = 0.0;
    auto it = doc.find("a0");
    if (it == doc.end()) return {};
    return readCoefficient(*it, "a0", a0Arcsec);
}

std::string buildSeries(double a0Arcsec, std::vector<Harmonic> harmonics, HarmonicSeries& out) {
    try {
        HarmonicSeries series(units::arcsecToRad(a0Arcsec), std::move(harmonics));
        if (std::string e = series.validate(); !e.empty()) return "harmonics: " + e;
        out = std::move(series);
    } catch (const std::exception& ex) {
        return std::string("harmonics: ") + ex.what();
    }
    return {};
}

std::string parseDocument(const std::string& text, Json& doc) {
    if (std::string e = parseJsonDocument(text, doc); !e.empty()) return e;
    if (!doc.is_object()) return "top level: expected a JSON object" + found(doc);
    return {};
}

// Written to 1e-9 arcsec: the arcsec -> rad -> arcsec trip otherwise turns 2.0549 into
// 2.0549000000000004 in the file, and nothing physical lives below a nano-arcsecond.
double toFileArcsec(double rad) {
    double as = units::radToArcsec(rad);
    constexpr double kQuantum = 1e9;
    if (!(std::fabs(as) < 1e6)) return as;
    return std::round(as * kQuantum) / kQuantum;
}

// Extras as stored in Calibration::extraJson; anything that is not an object counts as none.
Json parseExtras(const std::string& text) {
    Json extras;
    if (text.empty() || !parseDocument(text, extras).empty()) return Json::object();
    return extras;
}

Json harmonicEntry(const Harmonic& h, const std::vector<HarmonicSigma>& sigmas, const Json& harmonicExtras) {
    Json entry = Json::object();
    entry["k"] = h.k;
    entry["sin"] = toFileArcsec(h.sin);
    entry["cos"] = toFileArcsec(h.cos);
    auto sigma = std::find_if(sigmas.begin(), sigmas.end(), [&](const HarmonicSigma& s) { return s.k == h.k; });
    if (sigma != sigmas.end()) {
        entry[kSigmaKeys[0]] = toFileArcsec(sigma->sin);
        entry[kSigmaKeys[1]] = toFileArcsec(sigma->cos);
    }
    auto it = harmonicExtras.find(std::to_string(h.k));
    if (it != harmonicExtras.end() && it->is_object())
        for (const auto& [key, value] : it->items())
            if (!isKnown(key, kHarmonicKeys) && !(sigma != sigmas.end() && isKnown(key, kSigmaKeys)))
                entry[key] = value;
    return entry;
}

// One harmonic per line reads like the paper's table; everything else is indented JSON.
std::string compactObject(const Json& obj) {
    std::string out = "{";
    bool first = true;
    for (const auto& [key, value] : obj.items()) {
        out += (first ? "" : ", ") + dumpText(Json(key)) + ": " + dumpText(value);
        first = false;
    }
    return out + "}";
}

std::string indentNested(const std::string& text) {
    std::string out;
    for (char c : text) {
        out += c;
        if (c == '\n') out += "  ";  // dump() escapes newlines inside strings, so this is safe
    }
    return out;
}

std::string layout(const Json& doc) {
    std::string out = "{\n";
    bool first = true;
    for (const auto& [key, value] : doc.items()) {
        out += first ? "  " : ",\n  ";
        first = false;
        out += dumpText(Json(key)) + ": ";
        if (key == "harmonics" && value.is_array() && !value.empty()) {
            out += "[\n";
            for (std::size_t i = 0; i < value.size(); ++i)
                out += "    " + compactObject(value[i]) + (i + 1 < value.size() ? ",\n" : "\n");
            out += "  ]";
        } else {
            out += indentNested(value.dump(2, ' ', false, Json::error_handler_t::replace));
        }
    }
    return out + "\n}\n";
}

std::string errnoText(int err) { return std::generic_category().message(err); }

double numberOr(const Json& obj, const char* key, double fallback) {
    auto it = obj.find(key);
    return it != obj.end() && it->is_number() ? it->get<double>() : fallback;
}

bool isProcedureKey(const std::string& key) {
    if (key == "method" || key == "order") return true;
    for (const ProcedureNumber& n : kProcedureNumbers)
        if (key == n.key) return true;
    return false;
}

/// The "procedure" object (checked by checkProcedure) into its type; members this program does
/// not know go to `unknown`.
CalibrationProcedure readProcedure(const Json& p, Json& unknown) {
    CalibrationProcedure r;
    if (auto m = p.find("method"); m != p.end() && m->is_string()) r.method = m->get<std::string>();
    r.order = static_cast<int>(numberOr(p, "order", 0.0));
    r.tableRate_rad_s = units::degToRad(numberOr(p, "table_rate_deg_s", 0.0));
    r.latitude_rad = units::degToRad(numberOr(p, "latitude_deg", 0.0));
    r.tilt_rad = units::degToRad(numberOr(p, "tilt_deg", 0.0));
    r.sampleRate_hz = numberOr(p, "sample_rate_hz", 0.0);
    r.turnsPositive = numberOr(p, "turns_cw", 0.0);
    r.turnsNegative = numberOr(p, "turns_ccw", 0.0);
    r.durationPositive_s = numberOr(p, "duration_cw_s", 0.0);
    r.durationNegative_s = numberOr(p, "duration_ccw_s", 0.0);
    r.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(numberOr(p, "arw_deg_sqrt_h", 0.0));
    r.earthRateRatio = numberOr(p, "earth_rate_ratio", 0.0);
    r.firstHarmonicBiasSigma_rad = units::arcsecToRad(numberOr(p, "first_harmonic_bias_sigma_arcsec", 0.0));
    unknown = Json::object();
    for (const auto& [key, value] : p.items())
        if (!isProcedureKey(key)) unknown[key] = value;
    return r;
}

Json procedureJson(const CalibrationProcedure& r, const Json& unknown) {
    Json p = Json::object();
    p["method"] = r.method;
    if (r.order >= 1 && r.order <= kMaxOrder) p["order"] = r.order;
    // Rounded like the coefficients: these are read by people.
    auto put = [&](const char* key, double v) { p[key] = std::round(v * 1e9) / 1e9; };
    put("table_rate_deg_s", units::radToDeg(r.tableRate_rad_s));
    put("latitude_deg", units::radToDeg(r.latitude_rad));
    put("tilt_deg", units::radToDeg(r.tilt_rad));
    put("sample_rate_hz", r.sampleRate_hz);
    put("turns_cw", r.turnsPositive);
    put("turns_ccw", r.turnsNegative);
    put("duration_cw_s", r.durationPositive_s);
    put("duration_ccw_s", r.durationNegative_s);
    put("arw_deg_sqrt_h", units::radPerSqrtSecToDegPerSqrtHour(r.arw_rad_sqrt_s));
    put("earth_rate_ratio", r.earthRateRatio);
    put("first_harmonic_bias_sigma_arcsec", units::radToArcsec(r.firstHarmonicBiasSigma_rad));
    if (unknown.is_object())
        for (const auto& [key, value] : unknown.items())
            if (!isProcedureKey(key)) p[key] = value;
    return p;
}

}  // namespace

std::string parseCalibration(const std::string& jsonText, Calibration& out) {
    Json doc;
    if (std::string e = parseDocument(jsonText, doc); !e.empty()) return e;
    for (auto check : {checkFormat, checkVersion, checkUnits, checkProcedure, checkSourceSessions})
        if (std::string e = check(doc); !e.empty()) return e;

    Calibration cal;
    if (std::string e = readOptionalString(doc, "turntable", cal.turntable); !e.empty()) return e;
    if (std::string e = readOptionalString(doc, "date", cal.date); !e.empty()) return e;
    if (doc.contains("date"))
        if (std::string e = checkDate(cal.date); !e.empty()) return e;

    double a0Arcsec = 0.0;
    if (std::string e = readA0(doc, a0Arcsec); !e.empty()) return e;
    std::vector<Harmonic> harmonics;
    Json harmonicExtras = Json::object();
    if (std::string e = readHarmonics(doc, harmonics, cal.sigmas, harmonicExtras); !e.empty()) return e;
    if (std::string e = buildSeries(a0Arcsec, std::move(harmonics), cal.series); !e.empty()) return e;

    Json extras = Json::object();
    for (const auto& [key, value] : doc.items())
        if (!isKnown(key, kTopLevelKeys)) extras[key] = value;
    if (!harmonicExtras.empty()) extras[kHarmonicExtrasKey] = std::move(harmonicExtras);
    if (auto it = doc.find(kProcedureKey); it != doc.end()) {
        Json unknown;
        cal.procedure = readProcedure(*it, unknown);
        if (!unknown.empty()) extras[kProcedureKey] = std::move(unknown);
    }
    if (auto it = doc.find(kSourceSessionsKey); it != doc.end())
        for (const Json& id : *it) cal.sourceSessions.push_back(id.get<std::string>());
    cal.extraJson = dumpText(extras);

    out = std::move(cal);
    return {};
}

std::string readCalibrationFile(const std::string& path, Calibration& out) {
    const std::string where = "calibration file \"" + path + "\"";
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) return "cannot read " + where + ": no such file";
    if (std::filesystem::is_directory(status)) return "cannot read " + where + ": it is a directory";
    if (!std::filesystem::is_regular_file(status))  // a FIFO with no writer would block the read for ever
        return "cannot read " + where + ": not a regular file";

    std::ifstream in(path, std::ios::binary);
    if (!in) return "cannot read " + where + ": " + errnoText(errno);
    // Read one byte past the limit instead of trusting the size: a FIFO or a growing file has none.
    std::string text(kMaxFileBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad()) return "cannot read " + where + ": read error";
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) return "cannot read " + where + ": larger than 1 MiB";

    if (std::string e = parseCalibration(text, out); !e.empty()) return where + ": " + e;
    return {};
}

std::string calibrationToJson(const Calibration& cal) {
    Json extras = parseExtras(cal.extraJson);
    Json harmonicExtras = Json::object();
    if (auto it = extras.find(kHarmonicExtrasKey); it != extras.end() && it->is_object()) harmonicExtras = *it;

    Json doc = Json::object();
    doc["format"] = kFormatName;
    doc["version"] = kVersion;
    if (!cal.turntable.empty()) doc["turntable"] = cal.turntable;
    if (!cal.date.empty()) doc["date"] = cal.date;
    doc["units"] = "arcsec";
    doc["a0"] = toFileArcsec(cal.series.a0());
    Json harmonics = Json::array();
    for (const Harmonic& h : cal.series.harmonics()) harmonics.push_back(harmonicEntry(h, cal.sigmas, harmonicExtras));
    doc["harmonics"] = std::move(harmonics);
    if (cal.procedure) {
        auto unknown = extras.find(kProcedureKey);
        doc[kProcedureKey] = procedureJson(*cal.procedure, unknown != extras.end() ? *unknown : Json::object());
    }
    if (!cal.sourceSessions.empty()) doc[kSourceSessionsKey] = cal.sourceSessions;
    for (const auto& [key, value] : extras.items())
        if (!isKnown(key, kTopLevelKeys)) doc[key] = value;
    return layout(doc);
}

std::string writeCalibrationFile(const std::string& path, const Calibration& cal) {
    const std::string where = "calibration file \"" + path + "\"";
    Json extras;
    if (!cal.extraJson.empty() && !parseDocument(cal.extraJson, extras).empty())
        return "cannot write " + where + ": extraJson is not a JSON object";
    // Never leave a file on disk that readCalibrationFile would refuse.
    std::string text = calibrationToJson(cal);
    Calibration check;
    if (std::string e = parseCalibration(text, check); !e.empty()) return "cannot write " + where + ": " + e;

    // Complete or absent, and never in place of a device (writeFileAtomically).
    if (std::string e = writeFileAtomically(path, text); !e.empty())
        return "cannot write " + where + e.substr(e.rfind(": "));  // the system's reason
    return {};
}

}  // namespace nf
