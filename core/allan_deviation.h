// Gyro characterisation (IEEE Std 952 / 1431): the overlapping Allan deviation of the gyro
// rate at octave-spaced averaging times with chi-square confidence intervals, and the noise
// figures fitted to it: angle random walk (the slope -1/2 line read at tau = 1 s), bias
// instability (the flat floor over 0.664) and rate random walk (the slope +1/2 line read at
// tau = 3 s). A recording on the turning table serves as well as a static one: the table
// term, the vertical Earth rate and the fitted horizontal Earth term are removed first.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/sample.h"

namespace nf {

struct AllanPoint {
    double tau_s = 0.0;
    double adev_rad_s = 0.0;                   ///< overlapping Allan deviation
    double low_rad_s = 0.0, high_rad_s = 0.0;  ///< 95 % confidence interval (chi-square)
    double dof = 0.0;                          ///< equivalent degrees of freedom
    /// Phase (angle) points the estimate was taken from, N; with tau0 = tau/m it gives the
    /// noise-specific degrees of freedom (0: unknown, the dof above is used as it is).
    std::size_t phase_points = 0;
};

/// A fitted figure with its 95 % confidence interval; `resolved` when it is more than two
/// standard errors above zero (otherwise `high` is an upper bound and value may be 0).
struct NoiseFigure {
    double value = 0.0, low = 0.0, high = 0.0;
    bool resolved = false;
};

struct AllanFit {
    NoiseFigure arw;              ///< rad/sqrt(s)
    NoiseFigure biasInstability;  ///< rad/s
    NoiseFigure rateRandomWalk;   ///< rad/s/sqrt(s)
    double angleNoise_rad = 0.0;  ///< white angle (reading) noise, slope -1: quantisation
    /// The points as fitted: each with the equivalent degrees of freedom of the fitted noise
    /// mixture at its tau and the 95 % interval they give (empty when nothing was fitted).
    std::vector<AllanPoint> points;
};

/// IEEE Std 952: flicker rate noise of bias instability B has the flat Allan floor
/// sqrt(2 ln 2 / pi) B, written 0.664 B by convention.
inline constexpr double kFlickerAllanFloor = 0.664;

/// The power-law noises of the Allan model, each with its own equivalent degrees of freedom.
enum class AllanNoise { WhitePhase, WhiteRate, FlickerRate, RandomWalkRate };

/// Equivalent degrees of freedom of the overlapping Allan variance at m = tau/tau0 from N phase
/// points, for one noise type (Howe, Allan and Barnes 1981; the table of NIST SP 1065 §5.2.4,
/// as IEEE Std 1139 gives them). Not clamped.
double allanEdf(AllanNoise noise, double phasePoints, double m);

/// Overlapping Allan deviation of the rate whose integral `angle` is sampled every tau0
/// seconds, at tau = tau0 * 2^k while at least 4 averaging intervals fit. Each point's dof is
/// white rate noise's (the noise is not known yet); fitAllan() replaces it with the fitted
/// mixture's.
std::vector<AllanPoint> overlappingAllanDeviation(std::span<const double> angle, double tau0);

/// Weighted least squares of sigma^2(tau) = a/tau^2 + N^2/tau + (0.664*B)^2 + K^2*tau/3 on the
/// points (terms that come out negative are dropped and the rest refitted), iterated: each
/// point is then weighted by the model's variance at its tau and the edf of the fitted mixture
/// there. A figure's interval is chi-square with its coefficient's own equivalent dof
/// (2*c^2/var(c)), which a term seen on few long-tau points needs: its estimate is skewed.
AllanFit fitAllan(const std::vector<AllanPoint>& points);

struct GyroRecord {
    std::vector<double> angle;  ///< cumulative rate residual at uniform spacing, rad
    double tau0 = 0.0;          ///< spacing, s
    std::string problem;        ///< non-empty when the recording cannot be used
};

/// The gyro's own rate integral from a recording: pulses*Q minus the table term and the
/// Earth rate (vertical, and the horizontal term as the estimator fits it). Lost frames are
/// bridged linearly (the cumulative counters are exact at both ends of a gap).
GyroRecord gyroRecord(std::span<const Epoch> epochs, const Site& site, const Instrument& instrument);

}  // namespace nf
