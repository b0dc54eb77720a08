// What the physics predicts, independent of any recording: the Cramer-Rao bound of the
// azimuth for white rate noise (docs/design.md §4) and the azimuth bias caused by an
// encoder periodic error (paper eq. 11, Fig. 2).
#pragma once

#include <vector>

#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/simulation_config.h"

namespace nf {

/// sigma_phi >= sqrt(2)*N / (w_ie*cos(L)*cos(theta)*sqrt(T)), rad.
double cramerRaoSigma(double arw_rad_sqrt_s, double latitude_rad, double tilt_rad, double duration_s);

/// Session length needed for a target sigma (inverse of cramerRaoSigma), s.
double durationForSigma(double arw_rad_sqrt_s, double latitude_rad, double tilt_rad, double sigma_rad);

/// Azimuth bias (estimated minus true, rad) caused by the encoder periodic error `series`
/// for true azimuth phi, signed table rate omega: the paper's eq. (11),
/// arcsin(C*sin(phi - psi)/B) with C/B = A*tan(theta)*omega/(w_ie*cos L), where
/// A*sin(alpha + psi) is the first harmonic. Higher harmonics are orthogonal to the Earth
/// signal over whole turns and do not enter to first order.
double predictedBias(const HarmonicSeries& series, double phi_rad, double latitude_rad, double tilt_rad,
                     double omega_rad_s);

/// Largest |bias| over all azimuths for the series (the Fig. 2 envelope), rad.
double predictedMaxBias(const HarmonicSeries& series, double latitude_rad, double tilt_rad, double omega_rad_s);

struct BiasPoint {
    double azimuth_rad = 0.0;
    double analytic_rad = 0.0;
    double simulated_rad = 0.0;  ///< NaN unless a simulation was run
};

/// The Fig. 2 curve: analytic bias at `points` azimuths evenly spread over [0, 2pi).
std::vector<BiasPoint> biasCurve(const HarmonicSeries& series, double latitude_rad, double tilt_rad, double omega_rad_s,
                                 int points);

/// The same curve by simulation: for each point, a noise-free session of `base` (whose
/// table.periodic is replaced by `series` and azimuth by the point) estimated without
/// compensation. Fills simulated_rad.
void simulateBiasCurve(std::vector<BiasPoint>& curve, const HarmonicSeries& series, SimulationConfig base);

}  // namespace nf
