// What the acquisition board reports, and the epoch form the estimator consumes.
#pragma once

#include <cstdint>

namespace nf {

/// Status bits of a Sample (the board's status word).
enum SampleFlag : std::uint16_t {
    kFlagIndex = 1u << 0,         ///< the table passed the encoder zero index in this interval
    kFlagGyroFault = 1u << 1,     ///< gyro reported a fault (lost lock, laser current)
    kFlagEncoderFault = 1u << 2,  ///< encoder signal fault
    kFlagOverTemperature = 1u << 3,
};

/// One board sample, exactly as the board latches it. Counters are cumulative and wrap
/// (two's complement); consumers difference them, so quantisation is carried, never lost.
struct Sample {
    std::uint32_t sequence = 0;       ///< frame counter, +1 per sample interval, wraps
    std::uint32_t time_us = 0;        ///< board clock at the latch instant, microseconds, wraps
    std::uint32_t gyro_count = 0;     ///< cumulative gyro pulse counter (signed pulses, wraps)
    std::uint32_t encoder_count = 0;  ///< cumulative encoder count, 0 at the zero index, wraps
    std::uint16_t flags = 0;          ///< SampleFlag bits
    std::uint16_t reserved = 0;
    float temperature_c = 0.0f;  ///< gyro temperature, degC
    float tilt_x_rad = 0.0f;     ///< level tilt about the base x axis (reference edge), rad
    float tilt_y_rad = 0.0f;     ///< level tilt about the base y axis, rad
};
static_assert(sizeof(Sample) == 32, "Sample is a packed 32-byte record");

/// One measurement epoch in SI units: the form both the binary and the CSV recordings
/// reduce to before estimation.
struct Epoch {
    double time_s = 0.0;      ///< sample instant
    double angle_rad = 0.0;   ///< measured table angle alpha' (wrapped or unwrapped)
    std::int64_t pulses = 0;  ///< gyro pulses counted since the previous epoch (0 on the first)
    /// The previous epoch is not comparable with this one (the board restarted or the link
    /// resynchronised after an implausible jump): no increment spans the two.
    bool restart = false;
};

}  // namespace nf
