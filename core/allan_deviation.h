// Gyro characterisation (IEEE Std 952 / 1431): the overlapping Allan deviation of the gyro
// rate at octave-spaced averaging times with chi-square confidence intervals, and the noise
// figures fitted to it: angle random walk (the slope -1/2 line read at tau = 1 s), bias
// instability (the flat floor over 0.664) and rate random walk (the slope +1/2 line read at
// tau = 3 s). A recording on the turning table serves as well as a static one: the table
// term, the vertical Earth rate and the fitted horizontal Earth term are removed first.
#pragma once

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
};

/// IEEE Std 952: flicker rate noise of bias instability B has the flat Allan floor
/// sqrt(2 ln 2 / pi) B, written 0.664 B by convention.
inline constexpr double kFlickerAllanFloor = 0.664;

/// Overlapping Allan deviation of the rate whose integral `angle` is sampled every tau0
/// seconds, at tau = tau0 * 2^k while at least 4 averaging intervals fit.
std::vector<AllanPoint> overlappingAllanDeviation(std::span<const double> angle, double tau0);

/// Weighted least squares of sigma^2(tau) = a/tau^2 + N^2/tau + (0.664*B)^2 + K^2*tau/3 on the
/// points (terms that come out negative are dropped and the rest refitted).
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
