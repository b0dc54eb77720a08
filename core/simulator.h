// The physical simulator: what a real board would report for a given instrument, site and
// set of error sources. It deliberately does not use the estimator's simplified model
// (eqs. 3-5): the gyro sensitive axis is a 3-D unit vector in the local-level frame
// (east-north-up), carried round by the table about a rotation axis that may be tilted off
// the vertical, dotted with the full Earth-rate vector, and integrated over each sample
// interval with Simpson's rule. Seeded and reproducible.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/random.h"
#include "core/simulation_config.h"
#include "core/simulator_flicker.h"
#include "core/sample.h"

namespace nf {

/// Where the table is. By default the simulator follows the rate profile of its config
/// (constant rate, optional spin-up and reversal); a live turntable model (the simulated
/// controller, which obeys commands) supplies the motion instead through this interface.
class TableMotion {
public:
    virtual ~TableMotion() = default;
    struct Step {
        double alphaMid = 0.0;  ///< true table angle half way through the step, rad (unwrapped)
        double alpha1 = 0.0;    ///< true table angle at the end of the step, rad (unwrapped)
        double rate1 = 0.0;     ///< true table rate at the end of the step, rad/s
    };
    /// Advance the table by h seconds and report where it went.
    virtual Step advance(double h) = 0;
    /// True angle and rate now (the start of the next step).
    virtual double angle() const = 0;
    virtual double rate() const = 0;
};

class Simulator {
public:
    /// The config must have passed validate(); the constructor does not re-check.
    /// With `motion`, the table follows it (not owned; it must outlive the simulator) and
    /// the config's rate profile, duration and start angle are not used: the recording
    /// has no end (totalSamples() is the largest count).
    explicit Simulator(const SimulationConfig& config, TableMotion* motion = nullptr);

    /// Number of samples of the whole recording: one at t = 0 and one per interval.
    std::uint64_t totalSamples() const { return total_; }
    std::uint64_t samplesGenerated() const { return index_; }
    bool finished() const { return index_ >= total_; }

    /// Write up to out.size() next samples; returns how many were written (0 when finished).
    std::size_t generate(std::span<Sample> out);

    /// True table angle and rate at the last generated sample (for tests and the backend).
    double trueAngle() const { return alpha_; }
    double trueRate() const { return rate_; }

    /// The sensed input rate of the gyro axis (before gyro errors) at true table angle alpha
    /// and rate omega: the 3-D dot product. Exposed so tests can check it against eq. (1).
    double gyroInputRate(double alpha, double omega) const;

private:
    double baseRateAt(double t) const;     // base (ripple-free) rate with the acceleration limit
    double rateAt(double t) const;         // with ripple
    double earthTerm(double alpha) const;  // u(alpha) . w_ie
    Sample makeSample(double alphaEncoder);

    SimulationConfig cfg_;
    TableMotion* motion_ = nullptr;
    Random rng_;
    std::uint64_t total_ = 0;
    std::uint64_t index_ = 0;
    double h_ = 0.0;  // sample interval
    // Earth-rate projections of the base frame axes (after the level tilt): earthTerm(a) =
    // cos(theta)*(gx*cos a + gy*sin a) + sin(theta)*gz.
    double gx_ = 0.0, gy_ = 0.0, gz_ = 0.0;
    double sinTheta_ = 0.0, cosTheta_ = 0.0;
    double rippleOmega_ = 0.0;  // rad/s of the ripple phase
    // Rate-profile segments: piecewise-linear base rate (time, rate) breakpoints.
    std::vector<std::array<double, 2>> profile_;
    // State at the last sample.
    double t_ = 0.0;
    double alpha_ = 0.0;  // true table angle
    double rate_ = 0.0;
    double earthPrev_ = 0.0;      // earthTerm at alpha_
    double gyroFraction_ = 0.0;   // fractional pulses not yet counted, [0, 1)
    std::int64_t gyroCount_ = 0;  // cumulative pulses
    double biasMarkov_ = 0.0;
    double biasWalk_ = 0.0;
    FlickerBiasProcess flicker_;
    double markovDecay_ = 0.0, markovDrive_ = 0.0;
    std::int64_t prevTurn_ = 0;
};

/// Simulate a whole recording into memory.
std::vector<Sample> simulate(const SimulationConfig& config);

}  // namespace nf
