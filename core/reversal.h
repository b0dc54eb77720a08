// CW/CCW combination. The encoder's first-harmonic error and a constant encoder/gyro
// latency bias the azimuth by amounts that flip sign with the direction of rotation, while
// the Earth-rate signal does not: the plain mean of one session in each direction cancels
// them without any calibration.
#pragma once

#include "core/estimator.h"

namespace nf {

/// Mean of two single-direction fits. The fitted Earth-rate vectors are averaged, not the
/// angles: a first-harmonic encoder error adds -C*e^{i psi} to the vector in one direction
/// and +C*e^{i psi} in the other, so the vector mean cancels it exactly, while the mean of
/// the two angles keeps a second-order residual (C/B)^2*sin(2(phi - psi))/2 (about 29" for
/// the paper's eq. 12 turntable). Likewise a latency tau rotates the vectors by -/+ Omega*tau.
/// Equal weights: only they cancel. Both fits must be valid.
FindResult combineDirections(const DirectionFit& first, const DirectionFit& second);

/// Combine the results of two recordings made in opposite directions. Each must be valid;
/// otherwise the result is invalid with a message saying which one failed.
FindResult combineRecordings(const FindResult& first, const FindResult& second);

}  // namespace nf
