#include "core/reversal.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"

namespace nf {
namespace {

DirectionFit asFit(const FindResult& r) {
    if (r.positive.valid && (!r.negative.valid || r.positive.samples >= r.negative.samples)) return r.positive;
    return r.negative;
}

}  // namespace

FindResult combineDirections(const DirectionFit& a, const DirectionFit& b) {
    FindResult r;
    r.reversal = true;
    const double x0 = 0.5 * (a.x[0] + b.x[0]), x1 = 0.5 * (a.x[1] + b.x[1]);
    const double c00 = 0.25 * (a.cov(0, 0) + b.cov(0, 0));
    const double c01 = 0.25 * (a.cov(0, 1) + b.cov(0, 1));
    const double c11 = 0.25 * (a.cov(1, 1) + b.cov(1, 1));
    const double norm2 = x0 * x0 + x1 * x1;
    if (!(norm2 > 0)) {
        r.reversal = false;
        r.problem = "the two directions cancel: no Earth-rate signal in their mean";
        return r;
    }
    double phi = std::atan2(x1, x0);
    if (phi < 0) phi += kTwoPi;
    r.azimuth_rad = phi >= kTwoPi ? 0.0 : phi;
    r.sigma_rad = std::sqrt(std::max(0.0, (x1 * x1 * c00 - 2.0 * x0 * x1 * c01 + x0 * x0 * c11) / (norm2 * norm2)));
    // Expected Earth-rate vector length, recovered from either fit's own ratio.
    const double normA = std::hypot(a.x[0], a.x[1]);
    const double expected = a.earthRateRatio > 0 ? normA / a.earthRateRatio : normA;
    r.earthRateRatio = expected > 0 ? std::sqrt(norm2) / expected : 0.0;
    r.samples = a.samples + b.samples;
    r.turns = a.turns + b.turns;
    if (r.samples > 0)
        r.residualRms_rad = std::sqrt(
            (a.residualRms_rad * a.residualRms_rad * a.samples + b.residualRms_rad * b.residualRms_rad * b.samples) /
            r.samples);
    r.noiseArw_rad_sqrt_s = std::sqrt(
        0.5 * (a.noiseArw_rad_sqrt_s * a.noiseArw_rad_sqrt_s + b.noiseArw_rad_sqrt_s * b.noiseArw_rad_sqrt_s));
    r.valid = true;
    return r;
}

FindResult combineRecordings(const FindResult& first, const FindResult& second) {
    if (!first.valid || !second.valid) {
        FindResult r;
        r.problem = !first.valid ? "first recording: " + first.problem : "second recording: " + second.problem;
        return r;
    }
    if (first.reversal || second.reversal) {
        FindResult r;
        r.problem = "each recording must turn in one direction only";
        return r;
    }
    const DirectionFit a = asFit(first), b = asFit(second);
    const bool aPositive = first.positive.valid && a.samples == first.positive.samples;
    const bool bPositive = second.positive.valid && b.samples == second.positive.samples;
    if (aPositive == bPositive) {
        FindResult r;
        r.problem = "the two recordings turn in the same direction; a reversal pair needs opposite directions";
        return r;
    }
    FindResult r = combineDirections(a, b);
    r.positive = aPositive ? a : b;
    r.negative = aPositive ? b : a;
    r.excludedIncrements = first.excludedIncrements + second.excludedIncrements;
    return r;
}

}  // namespace nf
