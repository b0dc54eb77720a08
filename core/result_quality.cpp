#include "core/result_quality.h"

#include <cmath>
#include <cstdio>

#include "core/analysis.h"

namespace nf {
namespace {

std::string format(const char* pattern, double a, double b) {
    char line[200];
    std::snprintf(line, sizeof line, pattern, a, b);
    return line;
}

}  // namespace

std::string validate(const QualityLimits& l) {
    if (!(l.earthRateTolerance > 0 && l.earthRateTolerance < 1)) return "Earth-rate tolerance must be in (0, 1)";
    if (!(l.residualFactor > 1 && l.residualFactor <= 1000)) return "residual factor must be in (1, 1000]";
    if (!(l.sigmaFactor > 1 && l.sigmaFactor <= 1000)) return "sigma factor must be in (1, 1000]";
    return {};
}

double residualFloor(const Instrument& instrument, double arw, double encoderNoise_rad) {
    if (!(instrument.sample_rate_hz > 0)) return NAN;
    const double dt = 1.0 / instrument.sample_rate_hz;
    const double q = instrument.scale_factor_rad;
    // White reading noise e on the angle enters Y through -d(alpha)*sin(theta): differenced,
    // so each increment carries 2 e^2 sin^2(theta) of it.
    const double e = std::sin(instrument.tilt_rad) * encoderNoise_rad;
    return std::sqrt(q * q / 6.0 + 2.0 * e * e + arw * arw * dt);
}

double plannedSigma(const FindResult& r, const Site& site, const Instrument& instrument) {
    const double duration =
        (r.positive.valid ? r.positive.duration_s : 0.0) + (r.negative.valid ? r.negative.duration_s : 0.0);
    if (!(instrument.arw_rad_sqrt_s > 0) || !(duration > 0) || !(std::abs(site.latitude_rad) < 1.5)) return NAN;
    return cramerRaoSigma(instrument.arw_rad_sqrt_s, site.latitude_rad, instrument.tilt_rad, duration);
}

QualityVerdict judgeQuality(const FindResult& r, const Site& site, const Instrument& instrument,
                            const QualityLimits& limits) {
    QualityVerdict v;
    if (!r.valid) {
        v.valid = false;
        v.reason = r.problem;
        return v;
    }
    v.earthRateOff = std::abs(r.earthRateRatio - 1.0);
    const double floor = residualFloor(instrument, r.noiseArw_rad_sqrt_s, r.encoderNoise_rad);
    v.residualFactor = floor > 0 ? r.residualRms_rad / floor : NAN;
    const double planned = plannedSigma(r, site, instrument);
    v.sigmaFactor = planned > 0 ? r.sigma_rad / planned : NAN;
    // NaN-safe comparisons: a figure that is not finite fails.
    if (!(v.earthRateOff <= limits.earthRateTolerance)) {
        v.valid = false;
        v.reason = format("Earth-rate ratio %.3f is outside 1 +/- %.3f", r.earthRateRatio, limits.earthRateTolerance);
    } else if (std::isfinite(floor) && !(v.residualFactor <= limits.residualFactor)) {
        v.valid = false;
        v.reason =
            format("residual RMS is %.1f times the instrument's (limit %.1f)", v.residualFactor, limits.residualFactor);
    } else if (std::isfinite(planned) && !(v.sigmaFactor <= limits.sigmaFactor)) {
        v.valid = false;
        v.reason = format("sigma is %.1f times the planned sigma (limit %.1f)", v.sigmaFactor, limits.sigmaFactor);
    }
    return v;
}

void applyVerdict(FindResult& r, const QualityVerdict& v) {
    if (v.valid || !r.valid) return;
    r.valid = false;
    r.problem = "quality check failed: " + v.reason;
}

}  // namespace nf
