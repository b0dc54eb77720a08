// When a result may be trusted: the quality limits that make an estimate invalid, in one
// place for the CLI, the GUI's lights, the archive and the reports (docs/algorithm.md,
// "Quality gate"). An estimate is refused when
//   - its Earth-rate ratio is off 1 by more than earthRateTolerance (the model does not fit:
//     wrong latitude, tilt or scale factor, a moving base, corrupt data);
//   - its residual RMS exceeds residualFactor times the instrument's floor (pulse
//     quantisation Q^2/6 plus white noise N^2*dt per increment);
//   - its sigma exceeds sigmaFactor times the Cramer-Rao sigma planned for the data used
//     (only when the instrument profile gives an ARW).
#pragma once

#include <cmath>
#include <string>

#include "core/estimator.h"
#include "core/params.h"

namespace nf {

struct QualityLimits {
    double earthRateTolerance = 0.15;  ///< |ratio - 1| above this: invalid
    double earthRateWarning = 0.05;    ///< ... above this: a warning
    double residualFactor = 3.0;       ///< residual RMS / floor above this: invalid
    double residualWarning = 1.5;
    double sigmaFactor = 3.0;  ///< sigma / planned sigma above this: invalid
    double sigmaWarning = 1.5;
};

/// "" or one line naming the limit out of range.
[[nodiscard]] std::string validate(const QualityLimits& limits);

/// The residual RMS per increment the instrument alone explains, rad:
/// sqrt(Q^2/6 + 2 (e sin(theta))^2 + N^2*dt), with e the measured encoder reading noise.
double residualFloor(const Instrument& instrument, double arw_rad_sqrt_s, double encoderNoise_rad = 0.0);

/// The Cramer-Rao sigma for the instrument's nominal ARW over the duration the estimate used;
/// NaN when the profile has no ARW.
double plannedSigma(const FindResult& result, const Site& site, const Instrument& instrument);

struct QualityVerdict {
    bool valid = true;
    std::string reason;           ///< why not valid ("" when valid)
    double earthRateOff = NAN;    ///< |ratio - 1|
    double residualFactor = NAN;  ///< residual RMS / floor
    double sigmaFactor = NAN;     ///< sigma / planned sigma (NaN: no plan)
};

/// The verdict on a valid estimate (an invalid one is returned as not valid, its problem as
/// the reason).
QualityVerdict judgeQuality(const FindResult& result, const Site& site, const Instrument& instrument,
                            const QualityLimits& limits);

/// Mark the result invalid when the verdict refuses it (its figures are kept).
void applyVerdict(FindResult& result, const QualityVerdict& verdict);

}  // namespace nf
