#include "survey/job.h"

#include <cmath>
#include <set>
#include <utility>

#include "core/constants.h"
#include "core/printable_excerpt.h"
#include "core/units.h"

namespace nf::survey {
namespace {
constexpr std::size_t kMaxNameBytes = 64;
constexpr double kMaxSigma_rad = kPi / 180.0;  // a σ of a degree or more is a typing error, not a survey

std::string quoted(const std::string& text) {
    std::string q(1, '"');
    q += printableExcerpt(text, 40, NonAscii::Keep);
    q += '"';
    return q;
}

std::string checkName(const std::string& where, const std::string& name) {
    if (name.empty()) return where + ": the name is empty";
    if (name.size() > kMaxNameBytes) return where + ": the name is longer than 64 bytes";
    for (unsigned char c : name)
        if (c < 0x20 || c == 0x7f) return where + ": the name " + quoted(name) + " holds a control character";
    return {};
}

bool finite(double v) { return std::isfinite(v); }

std::string checkSigma(const std::string& where, const char* what, double sigma) {
    if (!finite(sigma) || sigma < 0.0 || sigma >= kMaxSigma_rad)
        return where + ": " + what + " must be a finite angle from 0 to below 1°";
    return {};
}

std::string checkStation(const Station& s, const std::string& where) {
    if (std::string e = checkName(where, s.name); !e.empty()) return e;
    const std::string at = where + " (" + s.name + ")";
    if (s.geodetic) {
        const GeodeticPosition& p = *s.geodetic;
        if (!finite(p.latitude_rad) || std::fabs(p.latitude_rad) >= kPi / 2.0)
            return at + ": the latitude must be between −90° and 90°";
        if (!finite(p.longitude_rad) || std::fabs(p.longitude_rad) > kPi)
            return at + ": the longitude must be from −180° to 180°";
        if (!finite(p.height_m) || std::fabs(p.height_m) > 1.0e5) return at + ": the height must be within ±100 km";
    }
    if (s.grid) {
        if (!finite(s.grid->easting_m) || !finite(s.grid->northing_m))
            return at + ": the grid coordinates must be finite numbers";
        if (s.grid->crs.empty()) return at + ": grid coordinates need their CRS";
    }
    if (s.convergence_rad && (!finite(*s.convergence_rad) || std::fabs(*s.convergence_rad) >= kPi / 2.0))
        return at + ": the meridian convergence must be a finite angle within ±90°";
    if (!finite(s.laplace_rad) || std::fabs(s.laplace_rad) >= kMaxSigma_rad)
        return at + ": the Laplace correction must be a finite angle within ±1°";
    return {};
}

std::string checkLine(const Job& job, const Line& l, const std::string& where) {
    if (std::string e = checkName(where, l.name); !e.empty()) return e;
    const std::string at = where + " (" + l.name + ")";
    if (!findStation(job, l.station)) return at + ": unknown station " + quoted(l.station);
    if (!findStation(job, l.target)) return at + ": unknown target " + quoted(l.target);
    if (l.station == l.target) return at + ": the station and the target are the same point";
    if (l.knownEdge && !l.gridAzimuth_rad) return at + ": a known edge needs its grid azimuth";
    if (!l.knownEdge && l.gridAzimuth_rad)
        return at + ": an edge to orient has no given azimuth (make it a known edge)";
    if (l.gridAzimuth_rad && (!finite(*l.gridAzimuth_rad) || *l.gridAzimuth_rad < 0.0 || *l.gridAzimuth_rad >= kTwoPi))
        return at + ": the grid azimuth must be in [0°, 360°)";
    if (std::string e = checkSigma(at, "the grid azimuth's σ", l.gridAzimuthSigma_rad); !e.empty()) return e;
    if (!finite(l.arcToChord_rad) || std::fabs(l.arcToChord_rad) >= kMaxSigma_rad)
        return at + ": the arc-to-chord reduction must be a finite angle within ±1°";
    return {};
}

std::string checkRun(const Job& job, const Run& r, const std::string& where) {
    const Line* line = findLine(job, r.line);
    if (!line) return where + ": unknown line " + quoted(r.line);
    if (line->knownEdge == (r.group == RunGroup::Middle))
        return where + ": a " + std::string(runGroupName(r.group)) + " run belongs on " +
               (r.group == RunGroup::Middle ? "an edge to orient" : "the known edge") + ", not on " + line->name;
    if (!finite(r.duration_s) || r.duration_s < 0.0) return where + ": the duration must be a finite number of seconds";
    if (!finite(r.beta_rad) || r.beta_rad < 0.0 || r.beta_rad >= kTwoPi) return where + ": β must be in [0°, 360°)";
    if (std::string e = checkSigma(where, "β's σ", r.betaSigma_rad); !e.empty()) return e;
    const Measurement& m = r.measured;
    if (m.valid) {
        if (!finite(m.azimuth_rad) || m.azimuth_rad < 0.0 || m.azimuth_rad >= kTwoPi)
            return where + ": the measured azimuth T must be in [0°, 360°)";
        if (!finite(m.sigma_rad) || m.sigma_rad <= 0.0 || m.sigma_rad >= kMaxSigma_rad)
            return where + ": the measured σ_T must be a finite angle above 0 and below 1°";
    }
    if (r.rejected && r.reason.empty()) return where + ": a rejected run needs its reason";
    return {};
}

template <class T>
std::string checkUnique(const std::vector<T>& items, const char* what) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < items.size(); ++i)
        if (!seen.insert(items[i].name).second)
            return std::string(what) + "[" + std::to_string(i) + "]: the name " + quoted(items[i].name) +
                   " is used twice";
    return {};
}

// `edit` applied to a copy; the copy replaces the job only when it is valid.
template <class Edit>
std::string editValid(Job& job, Edit edit) {
    Job changed = job;
    edit(changed);
    if (std::string e = validate(changed); !e.empty()) return e;
    job = std::move(changed);
    return {};
}
}  // namespace

Measurement measurementOf(const FindResult& r) {
    // An invalid result may hold NaNs; the job file has no NaN, and nothing counts them.
    const auto finiteOrZero = [&](double v) { return r.valid || std::isfinite(v) ? v : 0.0; };
    return {finiteOrZero(r.azimuth_rad),
            finiteOrZero(r.sigma_rad),
            r.valid,
            r.problem,
            finiteOrZero(r.earthRateRatio),
            r.reversal};
}

bool isUsable(const Run& run) { return !run.rejected && run.measured.valid; }

std::string validate(const Job& job) {
    if (std::string e = validate(job.procedure); !e.empty()) return e;
    if (job.tolerancePreset == TolerancePreset::Custom)
        if (std::string e = validate(job.customLimits); !e.empty()) return e;
    for (std::size_t i = 0; i < job.stations.size(); ++i)
        if (std::string e = checkStation(job.stations[i], "stations[" + std::to_string(i) + "]"); !e.empty()) return e;
    if (std::string e = checkUnique(job.stations, "stations"); !e.empty()) return e;
    for (std::size_t i = 0; i < job.lines.size(); ++i)
        if (std::string e = checkLine(job, job.lines[i], "lines[" + std::to_string(i) + "]"); !e.empty()) return e;
    if (std::string e = checkUnique(job.lines, "lines"); !e.empty()) return e;
    std::set<int> ids;
    for (std::size_t i = 0; i < job.runs.size(); ++i) {
        const std::string where = "runs[" + std::to_string(i) + "]";
        if (std::string e = checkRun(job, job.runs[i], where); !e.empty()) return e;
        if (job.runs[i].id < 1 || !ids.insert(job.runs[i].id).second)
            return where + ": the id must be a positive number used once";
    }
    return {};
}

ToleranceLimits limitsOf(const Job& job) { return presetLimits(job.tolerancePreset).value_or(job.customLimits); }

const Station* findStation(const Job& job, const std::string& name) {
    for (const Station& s : job.stations)
        if (s.name == name) return &s;
    return nullptr;
}

const Line* findLine(const Job& job, const std::string& name) {
    for (const Line& l : job.lines)
        if (l.name == name) return &l;
    return nullptr;
}

const Run* findRun(const Job& job, int id) {
    for (const Run& r : job.runs)
        if (r.id == id) return &r;
    return nullptr;
}

std::optional<LineCorrections> correctionsOf(const Job& job, const Line& line) {
    const Station* s = findStation(job, line.station);
    if (!s || !s->convergence_rad) return std::nullopt;
    return LineCorrections{*s->convergence_rad, s->laplace_rad, line.arcToChord_rad};
}

std::string addStation(Job& job, Station station) {
    return editValid(job, [&](Job& j) { j.stations.push_back(std::move(station)); });
}

std::string addLine(Job& job, Line line) {
    return editValid(job, [&](Job& j) { j.lines.push_back(std::move(line)); });
}

std::string addRun(Job& job, Run run, int* id) {
    int next = 1;
    for (const Run& r : job.runs) next = std::max(next, r.id + 1);
    run.id = next;
    std::string e = editValid(job, [&](Job& j) { j.runs.push_back(std::move(run)); });
    if (e.empty() && id) *id = next;
    return e;
}

std::string decideRun(Job& job, int id, bool rejected, std::string reason) {
    if (!findRun(job, id)) return "no run " + std::to_string(id) + " in the job";
    return editValid(job, [&](Job& j) {
        for (Run& r : j.runs)
            if (r.id == id) {
                r.rejected = rejected;
                r.reason = std::move(reason);
            }
    });
}

}  // namespace nf::survey
