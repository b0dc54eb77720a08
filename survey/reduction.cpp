#include "survey/reduction.h"

#include <algorithm>
#include <utility>

#include "core/units.h"
#include "survey/azimuth_chain.h"
#include "survey/circular.h"

namespace nf::survey {
namespace {

double ownVariance(const Run& r) {
    return r.measured.sigma_rad * r.measured.sigma_rad + r.betaSigma_rad * r.betaSigma_rad;
}

// T + β of the usable runs of a line and group: their spread is that of Δ_i or α_t,i, since
// the constant and the corrections are common to them.
struct Selection {
    std::vector<int> ids;
    std::vector<double> pointing;  // T + β
};

Selection select(const Job& job, const std::string& line, RunGroup group) {
    Selection s;
    for (const Run& r : job.runs)
        if (r.line == line && r.group == group && isUsable(r)) {
            s.ids.push_back(r.id);
            s.pointing.push_back(targetTrueAzimuth(r.measured.azimuth_rad, r.beta_rad));
        }
    return s;
}

void constantOfRuns(const Job& job, JobReduction& out) {
    std::vector<ConstantRun> runs;
    for (std::size_t i = 0; i < job.runs.size(); ++i) {
        const Run& r = job.runs[i];
        const Line& line = *findLine(job, r.line);
        if (!line.knownEdge || !isUsable(r)) continue;
        const auto corrections = correctionsOf(job, line);
        if (!corrections) continue;
        RunReduction& rr = out.runs[i];
        rr.used = true;
        rr.constant_rad = instrumentConstant(*line.gridAzimuth_rad, r.measured.azimuth_rad, r.beta_rad, *corrections);
        rr.constantSigma_rad = std::sqrt(ownVariance(r) + line.gridAzimuthSigma_rad * line.gridAzimuthSigma_rad);
        const int lineIndex = static_cast<int>(&line - job.lines.data());
        runs.push_back({r.id, lineIndex, r.group, rr.constant_rad, ownVariance(r), line.gridAzimuthSigma_rad});
    }
    out.constant = combineConstants(runs);
}

void gridOfRuns(const Job& job, JobReduction& out) {
    const ConstantEstimate& applied = out.constant.applied;
    if (!applied.available) return;
    for (std::size_t i = 0; i < job.runs.size(); ++i) {
        const Run& r = job.runs[i];
        const Line& line = *findLine(job, r.line);
        const auto corrections = correctionsOf(job, line);
        if (!r.measured.valid || !corrections) continue;
        RunReduction& rr = out.runs[i];
        if (!line.knownEdge) rr.used = isUsable(r);
        rr.trueAzimuth_rad = trueAzimuth(r.measured.azimuth_rad, applied.value_rad);
        rr.targetTrue_rad = targetTrueAzimuth(rr.trueAzimuth_rad, r.beta_rad);
        rr.grid_rad = gridFromTrue(rr.targetTrue_rad, *corrections);
        rr.gridSigma_rad = gridAzimuthSigma(r.measured.sigma_rad, applied.sigma_rad, r.betaSigma_rad);
    }
}

LineOrientation orientationOf(const Job& job, const Line& line, const JobReduction& out) {
    LineOrientation o;
    o.line = line.name;
    const auto corrections = correctionsOf(job, line);
    const ConstantEstimate& applied = out.constant.applied;
    if (!corrections || !applied.available) return o;
    std::vector<double> measured, beta, pointing;
    double own = 0.0;
    for (const Run& r : job.runs)
        if (r.line == line.name && r.group == RunGroup::Middle && isUsable(r)) {
            measured.push_back(r.measured.azimuth_rad);
            beta.push_back(r.beta_rad);
            pointing.push_back(targetTrueAzimuth(r.measured.azimuth_rad, r.beta_rad));
            own += ownVariance(r);
        }
    if (pointing.empty()) return o;
    const double n = static_cast<double>(pointing.size());
    own /= n * n;
    o.available = true;
    o.runs = static_cast<int>(pointing.size());
    o.measured_rad = circularMean(measured);
    o.beta_rad = circularMean(beta);
    o.targetTrue_rad = trueAzimuth(circularMean(pointing), applied.value_rad);
    o.convergence_rad = corrections->convergence_rad;
    o.grid_rad = gridFromTrue(o.targetTrue_rad, *corrections);
    double effective = own;
    if (pointing.size() >= 2) {
        o.scatterSigma_rad = circularSampleStd(pointing) / std::sqrt(n);
        effective = std::max(own, o.scatterSigma_rad * o.scatterSigma_rad);
    }
    const double constantVar = applied.sigma_rad * applied.sigma_rad;
    o.propagatedSigma_rad = std::sqrt(constantVar + own);
    o.sigma_rad = std::sqrt(constantVar + effective);
    o.scatterUsed = effective > own;
    o.back_rad = backAzimuth(o.grid_rad);
    return o;
}

void checksOf(const Job& job, JobReduction& out) {
    const ToleranceLimits limits = limitsOf(job);
    for (const Line& line : job.lines) {
        if (line.knownEdge) {
            for (RunGroup g : {RunGroup::Before, RunGroup::After}) {
                Selection s = select(job, line.name, g);
                if (s.ids.size() < 2) continue;
                out.checks.push_back(makeCheck(CheckKind::RunSpread, line.name + " " + std::string(runGroupName(g)),
                                               circularSpread(s.pointing), limits.runSpread_rad, std::move(s.ids)));
            }
            continue;
        }
        Selection s = select(job, line.name, RunGroup::Middle);
        if (s.ids.size() >= 2)
            out.checks.push_back(makeCheck(CheckKind::IndependentOrientations, line.name, circularSpread(s.pointing),
                                           limits.independentOrientations_rad, s.ids));
        for (const LineOrientation& o : out.orientations)
            if (o.line == line.name && o.available)
                out.checks.push_back(makeCheck(CheckKind::OrientationMeanError, line.name, o.sigma_rad,
                                               limits.orientationMeanError_rad, s.ids));
    }
    if (out.constant.driftAvailable) {
        std::vector<int> ids;
        for (std::size_t i = 0; i < job.runs.size(); ++i)
            if (std::isfinite(out.runs[i].constant_rad) && job.runs[i].group != RunGroup::Middle)
                ids.push_back(job.runs[i].id);
        out.checks.push_back(makeCheck(CheckKind::ConstantDrift, "before/after", std::fabs(out.constant.drift_rad),
                                       limits.constantDrift_rad, std::move(ids)));
    }
    for (const ToleranceCheck& c : out.checks) {
        if (c.pass) continue;
        for (int id : c.runs)
            for (std::size_t i = 0; i < job.runs.size(); ++i)
                if (job.runs[i].id == id) out.runs[i].failedChecks.push_back(c.kind);
    }
}

std::vector<std::string> notesOf(const Job& job, const JobReduction& out) {
    std::vector<std::string> notes;
    for (const Line& line : job.lines) {
        const Station* s = findStation(job, line.station);
        if (!s->convergence_rad)
            notes.push_back("line " + line.name + ": the meridian convergence of station " + s->name +
                            " is not given; its runs are not reduced");
    }
    if (!out.constant.applied.available) notes.push_back("no usable run on a known edge: the constant is not known");
    return notes;
}

}  // namespace

std::string reduce(const Job& job, JobReduction& out) {
    if (std::string e = validate(job); !e.empty()) return e;
    JobReduction r;
    r.runs.resize(job.runs.size());
    for (std::size_t i = 0; i < job.runs.size(); ++i) r.runs[i].id = job.runs[i].id;
    constantOfRuns(job, r);
    gridOfRuns(job, r);
    for (const Line& line : job.lines)
        if (!line.knownEdge) r.orientations.push_back(orientationOf(job, line, r));
    checksOf(job, r);
    r.next = nextStep(job);
    r.notes = notesOf(job, r);
    out = std::move(r);
    return {};
}

}  // namespace nf::survey
