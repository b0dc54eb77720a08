// Board samples for the decoder tests: any bit pattern the built-in frame can carry.
#pragma once

#include <cstdint>

#include "core/random.h"
#include "core/sample.h"
#include "devices/protocol/gyro_frame.h"

namespace nf::test {

inline Sample randomWireSample(Random& rng, std::uint32_t sequence) {
    Sample s;
    s.sequence = sequence;
    s.time_us = static_cast<std::uint32_t>(rng.next());
    s.gyro_count = static_cast<std::uint32_t>(rng.next());
    s.encoder_count = static_cast<std::uint32_t>(rng.next());
    s.flags = static_cast<std::uint16_t>(rng.next());
    s.temperature_c = protocol::temperatureFromWire(static_cast<std::int16_t>(rng.next()));
    s.tilt_x_rad = protocol::tiltFromWire(static_cast<std::int32_t>(rng.next()));
    s.tilt_y_rad = protocol::tiltFromWire(static_cast<std::int32_t>(rng.next()));
    return s;
}

}  // namespace nf::test
