// Everything that defines one simulated session: the truth a recording header carries.
#pragma once

#include <cstdint>

#include "core/params.h"

namespace nf {

/// A flicker (1/f) gyro bias of bias-instability figure B: its Allan deviation is flat at
/// 0.664*B for averaging times well inside [shortest, longest] (core/simulator_flicker.h).
struct FlickerBias {
    double instability_rad_s = 0.0;  ///< B, rad/s (0: none)
    double shortest_s = 1.0;         ///< correlation time of the fastest octave component
    double longest_s = 1.0e5;        ///< ... and of the slowest
};

struct SimulationConfig {
    Site site;
    Instrument instrument;
    GyroErrors gyro;
    FlickerBias flicker;  ///< in addition to the gyro's Gauss-Markov bias
    TableErrors table;
    double azimuth_rad = 0.0;      ///< true phi (the angle of eq. 1)
    double duration_s = 600.0;     ///< length of the recording
    double start_angle_rad = 0.0;  ///< true table angle at t = 0
    int direction = +1;            ///< +1: positive (encoder-increasing) rotation first; -1: negative
    bool reverse = false;          ///< reverse the direction at duration/2 (CW then CCW)
    bool start_at_rest = false;    ///< spin up from rest at t = 0 instead of starting at speed
    std::uint64_t seed = 1;
    std::uint32_t gyro_counter_start = 0;  ///< raw counter value at t = 0 (tests counter wrap)
    std::uint32_t sequence_start = 0;
    double board_time_start_s = 0.0;  ///< board clock at t = 0 (a board keeps counting across sessions)
    double temperature_c = 25.0;
};

/// Empty string when valid, otherwise one line naming the field.
[[nodiscard]] std::string validate(const FlickerBias& flicker);
[[nodiscard]] std::string validate(const SimulationConfig& config);

}  // namespace nf
