#include "survey/report_data.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/units.h"
#include "survey/azimuth_chain.h"
#include "survey/job_json.h"

namespace nf::survey {
namespace {

using Json = nlohmann::ordered_json;

// NaN (not available) becomes null in JSON and an empty CSV cell.
Json deg(double rad) { return std::isfinite(rad) ? Json(units::radToDeg(rad)) : Json(nullptr); }
Json arcsec(double rad) { return std::isfinite(rad) ? Json(units::radToArcsec(rad)) : Json(nullptr); }
Json text(double rad, ProjectUnit unit) {
    return std::isfinite(rad) ? Json(formatProjectAngle(rad, unit)) : Json(nullptr);
}

Json constantJson(const ConstantEstimate& c) {
    return {{"available", c.available},
            {"runs", c.runs},
            {"value_arcsec", arcsec(c.value_rad)},
            {"sigma_arcsec", arcsec(c.sigma_rad)},
            {"propagated_sigma_arcsec", arcsec(c.propagatedSigma_rad)},
            {"scatter_sigma_arcsec", arcsec(c.scatterSigma_rad)},
            {"scatter_used", c.scatterUsed}};
}

Json flagsJson(const RunReduction& r) {
    Json flags = Json::array();
    for (CheckKind k : r.failedChecks) flags.push_back(checkKindName(k));
    return flags;
}

Json runJson(const Job& job, const Run& run, const RunReduction& r) {
    const ProjectUnit u = job.units;
    return {{"id", run.id},
            {"line", run.line},
            {"group", runGroupName(run.group)},
            {"session_uuid", run.sessionUuid},
            {"started_utc", run.startedUtc},
            {"duration_s", run.duration_s},
            {"measured_deg", deg(run.measured.azimuth_rad)},
            {"measured_text", text(run.measured.azimuth_rad, u)},
            {"measured_sigma_arcsec", arcsec(run.measured.sigma_rad)},
            {"qa_valid", run.measured.valid},
            {"qa_problem", run.measured.problem},
            {"earth_rate_ratio", run.measured.earthRateRatio},
            {"beta_deg", deg(run.beta_rad)},
            {"beta_sigma_arcsec", arcsec(run.betaSigma_rad)},
            {"constant_arcsec", arcsec(r.constant_rad)},
            {"constant_sigma_arcsec", arcsec(r.constantSigma_rad)},
            {"target_true_deg", deg(r.targetTrue_rad)},
            {"grid_azimuth_deg", deg(r.grid_rad)},
            {"grid_azimuth_text", text(r.grid_rad, u)},
            {"grid_azimuth_sigma_arcsec", arcsec(r.gridSigma_rad)},
            {"decision", run.rejected ? "rejected" : "accepted"},
            {"reason", run.reason},
            {"used", r.used},
            {"flags", flagsJson(r)}};
}

Json knownEdgeJson(const Job& job, const Line& line) {
    const Station* s = findStation(job, line.station);
    return {{"line", line.name},
            {"station", line.station},
            {"target", line.target},
            {"grid_azimuth_deg", deg(line.gridAzimuth_rad.value_or(NAN))},
            {"grid_azimuth_text", text(line.gridAzimuth_rad.value_or(NAN), job.units)},
            {"grid_azimuth_sigma_arcsec", arcsec(line.gridAzimuthSigma_rad)},
            {"convergence_deg", deg(s->convergence_rad.value_or(NAN))}};
}

Json orientationJson(const Job& job, const LineOrientation& o) {
    const Line* line = findLine(job, o.line);
    const ProjectUnit u = job.units;
    return {{"line", o.line},
            {"station", line->station},
            {"target", line->target},
            {"available", o.available},
            {"runs", o.runs},
            {"measured_deg", deg(o.measured_rad)},
            {"beta_deg", deg(o.beta_rad)},
            {"target_true_deg", deg(o.targetTrue_rad)},
            {"convergence_deg", deg(o.convergence_rad)},
            {"laplace_arcsec", arcsec(findStation(job, line->station)->laplace_rad)},
            {"arc_to_chord_arcsec", arcsec(line->arcToChord_rad)},
            {"grid_azimuth_deg", deg(o.grid_rad)},
            {"grid_azimuth_text", text(o.grid_rad, u)},
            {"sigma_arcsec", arcsec(o.sigma_rad)},
            {"propagated_sigma_arcsec", arcsec(o.propagatedSigma_rad)},
            {"scatter_sigma_arcsec", arcsec(o.scatterSigma_rad)},
            {"scatter_used", o.scatterUsed},
            {"back_azimuth_deg", deg(o.back_rad)},
            {"back_azimuth_text", text(o.back_rad, u)}};
}

// ---- CSV ----------------------------------------------------------------------------------
// A field with a comma, a quote or a line break is quoted (RFC 4180); names are user text.
std::string csvField(const std::string& v) {
    if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
    std::string q = "\"";
    for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string number(double v, int decimals) {
    if (!std::isfinite(v)) return {};
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}
std::string degCell(double rad) { return number(units::radToDeg(rad), 9); }
std::string arcsecCell(double rad) { return number(units::radToArcsec(rad), 3); }
std::string textCell(double rad, ProjectUnit u) { return std::isfinite(rad) ? formatProjectAngle(rad, u) : ""; }

constexpr std::array<const char*, 24> kColumns = {"record",
                                                  "line",
                                                  "station",
                                                  "target",
                                                  "role",
                                                  "run",
                                                  "group",
                                                  "started_utc",
                                                  "duration_s",
                                                  "measured_deg",
                                                  "sigma_arcsec",
                                                  "qa",
                                                  "beta_deg",
                                                  "beta_sigma_arcsec",
                                                  "constant_arcsec",
                                                  "target_true_deg",
                                                  "convergence_deg",
                                                  "grid_azimuth_deg",
                                                  "grid_azimuth_sigma_arcsec",
                                                  "grid_azimuth_text",
                                                  "back_azimuth_deg",
                                                  "decision",
                                                  "reason",
                                                  "flags"};

// The columns, in the order of kColumns.
enum Col : std::size_t {
    kRecord,
    kLine,
    kStation,
    kTarget,
    kRole,
    kRun,
    kGroup,
    kStarted,
    kDuration,
    kMeasured,
    kSigma,
    kQa,
    kBeta,
    kBetaSigma,
    kConstant,
    kTargetTrue,
    kConvergence,
    kGrid,
    kGridSigma,
    kGridText,
    kBack,
    kDecision,
    kReason,
    kFlags
};

using Row = std::array<std::string, kColumns.size()>;

std::string rowText(const Row& row) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
        if (i) line += ',';
        line += csvField(row[i]);
    }
    return line + "\n";
}

Row lineRow(const Job& job, const Line& line, const JobReduction& red) {
    Row row{};
    const Station* s = findStation(job, line.station);
    row[kRecord] = "line";
    row[kLine] = line.name;
    row[kStation] = line.station;
    row[kTarget] = line.target;
    row[kRole] = line.knownEdge ? "known" : "oriented";
    row[kConvergence] = s->convergence_rad ? degCell(*s->convergence_rad) : "";
    if (line.knownEdge) {
        row[kGrid] = degCell(*line.gridAzimuth_rad);
        row[kGridSigma] = arcsecCell(line.gridAzimuthSigma_rad);
        row[kGridText] = textCell(*line.gridAzimuth_rad, job.units);
        row[kBack] = degCell(backAzimuth(*line.gridAzimuth_rad));
        return row;
    }
    for (const LineOrientation& o : red.orientations)
        if (o.line == line.name && o.available) {
            row[kMeasured] = degCell(o.measured_rad);
            row[kBeta] = degCell(o.beta_rad);
            row[kTargetTrue] = degCell(o.targetTrue_rad);
            row[kGrid] = degCell(o.grid_rad);
            row[kGridSigma] = arcsecCell(o.sigma_rad);
            row[kGridText] = textCell(o.grid_rad, job.units);
            row[kBack] = degCell(o.back_rad);
        }
    return row;
}

Row runRow(const Job& job, const Run& run, const RunReduction& r) {
    Row row{};
    const Line* line = findLine(job, run.line);
    row[kRecord] = "run";
    row[kLine] = run.line;
    row[kStation] = line->station;
    row[kTarget] = line->target;
    row[kRole] = line->knownEdge ? "known" : "oriented";
    row[kRun] = std::to_string(run.id);
    row[kGroup] = runGroupName(run.group);
    row[kStarted] = run.startedUtc;
    row[kDuration] = number(run.duration_s, 1);
    row[kMeasured] = degCell(run.measured.azimuth_rad);
    row[kSigma] = arcsecCell(run.measured.sigma_rad);
    row[kQa] = run.measured.valid ? "valid" : "invalid: " + run.measured.problem;
    row[kBeta] = degCell(run.beta_rad);
    row[kBetaSigma] = arcsecCell(run.betaSigma_rad);
    row[kConstant] = arcsecCell(r.constant_rad);
    row[kTargetTrue] = degCell(r.targetTrue_rad);
    const Station* s = findStation(job, line->station);
    row[kConvergence] = s->convergence_rad ? degCell(*s->convergence_rad) : "";
    row[kGrid] = degCell(r.grid_rad);
    row[kGridSigma] = arcsecCell(r.gridSigma_rad);
    row[kGridText] = textCell(r.grid_rad, job.units);
    row[kBack] = std::isfinite(r.grid_rad) ? degCell(backAzimuth(r.grid_rad)) : "";
    row[kDecision] = run.rejected ? "rejected" : "accepted";
    row[kReason] = run.reason;
    for (CheckKind k : r.failedChecks) row[kFlags] += (row[kFlags].empty() ? "" : " ") + std::string(checkKindName(k));
    return row;
}

}  // namespace

std::string reportJson(const Job& job, const JobReduction& red) {
    Json j;
    j["format"] = "northfinder-orientation-report";
    j["version"] = 1;
    j["job"] = job.name;
    j["instrument"] = job.instrument;
    j["procedure"] = procedureText(job.procedure);
    j["units"] = projectUnitName(job.units);
    j["tolerance_preset"] = tolerancePresetName(job.tolerancePreset);
    j["stations"] = Json::array();
    for (const Station& s : job.stations) j["stations"].push_back(stationToJson(s));
    j["known_edges"] = Json::array();
    for (const Line& l : job.lines)
        if (l.knownEdge) j["known_edges"].push_back(knownEdgeJson(job, l));
    const InstrumentConstant& c = red.constant;
    j["instrument_constant"] = {{"before", constantJson(c.before)},
                                {"after", constantJson(c.after)},
                                {"drift_arcsec", arcsec(c.drift_rad)},
                                {"drift_sigma_arcsec", arcsec(c.driftSigma_rad)},
                                {"applied", constantJson(c.applied)}};
    j["oriented_edges"] = Json::array();
    for (const LineOrientation& o : red.orientations) j["oriented_edges"].push_back(orientationJson(job, o));
    j["runs"] = Json::array();
    for (std::size_t i = 0; i < job.runs.size(); ++i) j["runs"].push_back(runJson(job, job.runs[i], red.runs[i]));
    j["checks"] = Json::array();
    for (const ToleranceCheck& t : red.checks)
        j["checks"].push_back({{"check", checkKindName(t.kind)},
                               {"subject", t.subject},
                               {"figure_arcsec", arcsec(t.figure_rad)},
                               {"limit_arcsec", arcsec(t.limit_rad)},
                               {"pass", t.pass},
                               {"runs", t.runs}});
    j["next_step"] = describe(red.next);
    j["notes"] = red.notes;
    return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string reportCsv(const Job& job, const JobReduction& red) {
    Row header{};
    for (std::size_t i = 0; i < kColumns.size(); ++i) header[i] = kColumns[i];
    std::string out = rowText(header);
    for (const Line& l : job.lines) out += rowText(lineRow(job, l, red));
    for (std::size_t i = 0; i < job.runs.size(); ++i) out += rowText(runRow(job, job.runs[i], red.runs[i]));
    return out;
}

}  // namespace nf::survey
