// Site and instrument parameters, with validation that names the impossible value.
// All members are SI (rad, s, rad/s); see units.h for the edge conversions.
#pragma once

#include <cstdint>
#include <numbers>
#include <string>

#include "core/harmonic_series.h"

namespace nf {

struct Site {
    std::string name;
    double latitude_rad = 0.0;  ///< geodetic latitude, north positive, |L| < 90 deg
};

/// What the north finder knows about its own hardware (the instrument profile).
struct Instrument {
    double tilt_rad = 30.0 * std::numbers::pi / 180.0;                      ///< gyro axis elevation theta
    double scale_factor_rad = 0.466 * std::numbers::pi / (180.0 * 3600.0);  ///< Q, rad/pulse
    double sample_rate_hz = 1000.0;
    std::int64_t counts_per_turn = 1 << 24;                     ///< encoder counts per revolution
    double table_rate_rad_s = 10.0 * std::numbers::pi / 180.0;  ///< nominal |Omega|
    double arw_rad_sqrt_s = 0.0;  ///< nominal angle random walk (the planner's figure), rad/sqrt(s)
};

/// Gyro error sources (simulation truth, or the error-budget inputs).
struct GyroErrors {
    double bias_rad_s = 0.0;                     ///< constant bias
    double arw_rad_sqrt_s = 0.0;                 ///< angle random walk N
    double bias_instability_rad_s = 0.0;         ///< Gauss-Markov bias, steady-state sigma
    double bias_correlation_s = 100.0;           ///< Gauss-Markov correlation time
    double rate_random_walk_rad_s_sqrt_s = 0.0;  ///< K, rad/s/sqrt(s)
    double scale_factor_error = 0.0;             ///< relative (1e-6 = 1 ppm)
};

/// Turntable and encoder error sources (simulation truth).
struct TableErrors {
    HarmonicSeries periodic;                                       ///< f(alpha), the encoder's periodic error
    double encoder_noise_rad = 0.0;                                ///< xi, white, per reading (1 sigma)
    double rate_ripple_relative = 0.0;                             ///< amplitude of the rate ripple / |Omega|
    double rate_ripple_hz = 0.0;                                   ///< ripple frequency; 0 = once per turn
    double latency_s = 0.0;                                        ///< encoder latched this much after the gyro
    double level_tilt_x_rad = 0.0;                                 ///< rotation-axis tilt about the base x axis
    double level_tilt_y_rad = 0.0;                                 ///< rotation-axis tilt about the base y axis
    double acceleration_rad_s2 = 20.0 * std::numbers::pi / 180.0;  ///< acceleration limit
};

/// Empty string when valid; otherwise one line naming the field and the accepted range.
[[nodiscard]] std::string validate(const Site& site);
[[nodiscard]] std::string validate(const Instrument& instrument);
[[nodiscard]] std::string validate(const GyroErrors& errors);
[[nodiscard]] std::string validate(const TableErrors& errors);

}  // namespace nf
