// The chain of azimuths of an orientation survey, written once (docs/surveying.md):
//
//   A   = T + Δ            true (astronomic) azimuth of the instrument's reference direction
//   A_t = A + β            true azimuth of the station → target line
//   α_t = A_t + L − γ + δ  grid azimuth of the line
//
//   T  the azimuth the instrument measured (the estimator's φ)
//   Δ  the instrument constant, true − measured, found on a known edge
//   β  the horizontal angle from the reference direction to the target, clockwise
//   L  the Laplace correction, geodetic − astronomic azimuth (user-entered, usually 0)
//   γ  the meridian convergence at the station: the angle from true north to grid north,
//      positive when grid north lies east of true north (PROJ's sign)
//   δ  the arc-to-chord reduction, grid bearing − projected geodesic's tangent (usually 0)
//
// Every azimuth is reduced to [0, 2π); a constant or a difference to (−π, π]. Radians throughout.
#pragma once

namespace nf::survey {

/// The terms between a line's true azimuth and its grid azimuth.
struct LineCorrections {
    double convergence_rad = 0.0;  ///< γ at the station
    double laplace_rad = 0.0;      ///< L
    double arcToChord_rad = 0.0;   ///< δ
};

/// A = T + Δ, in [0, 2π).
double trueAzimuth(double measured_rad, double constant_rad);
/// A_t = A + β, in [0, 2π).
double targetTrueAzimuth(double trueAzimuth_rad, double beta_rad);
/// α_t = A_t + L − γ + δ, in [0, 2π).
double gridFromTrue(double targetTrue_rad, const LineCorrections& corrections);
/// α_t from the measurement: the whole chain.
double gridAzimuth(double measured_rad, double constant_rad, double beta_rad, const LineCorrections& corrections);
/// The azimuth of the opposite direction, in [0, 2π).
double backAzimuth(double azimuth_rad);
/// Δ from one run on a known edge: the chain solved for Δ, Δ = α₀ − L + γ₀ − δ − T₀ − β₀
/// (with L = δ = 0 the textbook Δ = (α₀ + γ₀) − T₀ − β₀), in (−π, π].
double instrumentConstant(double knownGrid_rad, double measured_rad, double beta_rad,
                          const LineCorrections& corrections);
/// σ of one α_t: T, Δ and β are independent and enter with unit coefficients (γ, L and δ are
/// given numbers without error): σ² = σ_T² + σ_Δ² + σ_β².
double gridAzimuthSigma(double measuredSigma_rad, double constantSigma_rad, double betaSigma_rad);

}  // namespace nf::survey
