#include "survey/azimuth_chain.h"

#include <cmath>

#include "core/constants.h"
#include "core/units.h"

namespace nf::survey {

double trueAzimuth(double measured_rad, double constant_rad) { return units::wrapTwoPi(measured_rad + constant_rad); }

double targetTrueAzimuth(double trueAzimuth_rad, double beta_rad) {
    return units::wrapTwoPi(trueAzimuth_rad + beta_rad);
}

double gridFromTrue(double targetTrue_rad, const LineCorrections& c) {
    return units::wrapTwoPi(targetTrue_rad + c.laplace_rad - c.convergence_rad + c.arcToChord_rad);
}

double gridAzimuth(double measured_rad, double constant_rad, double beta_rad, const LineCorrections& corrections) {
    return gridFromTrue(targetTrueAzimuth(trueAzimuth(measured_rad, constant_rad), beta_rad), corrections);
}

double backAzimuth(double azimuth_rad) { return units::wrapTwoPi(azimuth_rad + kPi); }

double instrumentConstant(double knownGrid_rad, double measured_rad, double beta_rad,
                          const LineCorrections& corrections) {
    // The chain with Δ = 0 gives the grid azimuth the instrument alone would report; Δ is what is missing.
    return units::wrapPi(knownGrid_rad - gridAzimuth(measured_rad, 0.0, beta_rad, corrections));
}

double gridAzimuthSigma(double measuredSigma_rad, double constantSigma_rad, double betaSigma_rad) {
    return std::sqrt(measuredSigma_rad * measuredSigma_rad + constantSigma_rad * constantSigma_rad +
                     betaSigma_rad * betaSigma_rad);
}

}  // namespace nf::survey
