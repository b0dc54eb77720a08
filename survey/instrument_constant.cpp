#include "survey/instrument_constant.h"

#include <map>
#include <vector>

#include "core/units.h"
#include "survey/circular.h"

namespace nf::survey {
namespace {

struct Group {
    std::vector<const ConstantRun*> runs;
    double propagatedOwn = 0.0;  // Σ (1/n)² (σ_T² + σ_β²)
    double effectiveOwn = 0.0;   // the larger of that and (s/√n)²
    double scatterSigma = NAN;
    double mean = NAN;
};

Group groupOf(std::span<const ConstantRun> runs, RunGroup which) {
    Group g;
    std::vector<double> values;
    for (const ConstantRun& r : runs)
        if (r.group == which) {
            g.runs.push_back(&r);
            values.push_back(r.constant_rad);
        }
    if (g.runs.empty()) return g;
    const double n = static_cast<double>(g.runs.size());
    for (const ConstantRun* r : g.runs) g.propagatedOwn += r->ownVariance_rad2 / (n * n);
    g.effectiveOwn = g.propagatedOwn;
    if (g.runs.size() >= 2) {
        g.scatterSigma = circularSampleStd(values) / std::sqrt(n);
        g.effectiveOwn = std::max(g.propagatedOwn, g.scatterSigma * g.scatterSigma);
    }
    g.mean = units::wrapPi(circularMean(values));
    return g;
}

// Σ_l (Σ_{i on l} w_i)² σ_α₀,l² for groups weighted by `coefficient` (each run 1/n of its group).
double sharedVariance(const std::vector<std::pair<const Group*, double>>& terms) {
    std::map<int, std::pair<double, double>> perLine;  // line -> (Σ w, σ_α₀)
    for (const auto& [group, coefficient] : terms) {
        const double w = coefficient / static_cast<double>(group->runs.size());
        for (const ConstantRun* r : group->runs) {
            auto& [sum, sigma] = perLine[r->knownLine];
            sum += w;
            sigma = r->knownAzimuthSigma_rad;
        }
    }
    double v = 0.0;
    for (const auto& [line, entry] : perLine) v += entry.first * entry.first * entry.second * entry.second;
    return v;
}

ConstantEstimate estimateOf(const std::vector<std::pair<const Group*, double>>& terms, double value) {
    ConstantEstimate e;
    e.available = true;
    e.value_rad = value;
    double propagated = 0.0, effective = 0.0, scatter = 0.0;
    bool anyScatter = false;
    for (const auto& [group, coefficient] : terms) {
        e.runs += static_cast<int>(group->runs.size());
        propagated += coefficient * coefficient * group->propagatedOwn;
        effective += coefficient * coefficient * group->effectiveOwn;
        if (std::isfinite(group->scatterSigma)) {
            anyScatter = true;
            scatter += coefficient * coefficient * group->scatterSigma * group->scatterSigma;
        }
    }
    const double shared = sharedVariance(terms);
    e.propagatedSigma_rad = std::sqrt(propagated + shared);
    e.sigma_rad = std::sqrt(effective + shared);
    e.scatterSigma_rad = anyScatter ? std::sqrt(scatter) : NAN;
    e.scatterUsed = effective > propagated;
    return e;
}

}  // namespace

InstrumentConstant combineConstants(std::span<const ConstantRun> runs) {
    InstrumentConstant out;
    const Group before = groupOf(runs, RunGroup::Before);
    const Group after = groupOf(runs, RunGroup::After);
    const bool haveBefore = !before.runs.empty(), haveAfter = !after.runs.empty();
    if (haveBefore) out.before = estimateOf({{&before, 1.0}}, before.mean);
    if (haveAfter) out.after = estimateOf({{&after, 1.0}}, after.mean);
    if (haveBefore && haveAfter) {
        out.drift_rad = units::wrapPi(after.mean - before.mean);
        const double mean = units::wrapPi(before.mean + 0.5 * out.drift_rad);  // circular mean of the two
        out.applied = estimateOf({{&before, 0.5}, {&after, 0.5}}, mean);
        out.driftAvailable = true;
        out.driftSigma_rad = estimateOf({{&after, 1.0}, {&before, -1.0}}, out.drift_rad).sigma_rad;
    } else if (haveBefore) {
        out.applied = out.before;
    } else if (haveAfter) {
        out.applied = out.after;
    }
    return out;
}

}  // namespace nf::survey
