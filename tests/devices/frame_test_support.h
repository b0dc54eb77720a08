// Shared by the frame-profile tests: the profiles they decode and the streams they feed.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/random.h"
#include "core/sample.h"
#include "devices/protocol/frame_profile.h"
#include "devices/protocol/profile_encoder.h"

namespace nf::frametest {

using Bytes = std::vector<std::uint8_t>;

inline std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

inline std::string examplePath() {
    return std::string(NF_TEST_DATA_DIR) + "/../../resources/profiles/board-example-be.json";
}

inline protocol::FrameProfile parsed(const std::string& json) {
    protocol::FrameProfile p;
    const std::string e = protocol::parseFrameProfile(json, p);
    EXPECT_EQ(e, "");
    return p;
}

inline protocol::FrameProfile exampleProfile() { return parsed(readFile(examplePath())); }

/// A third binary profile unlike both others: one sync byte, a big-endian u16 length field
/// with frames of 40 to 200 bytes, CRC-32 over everything after the sync, 64-bit time,
/// a 20-bit gyro counter and the angle as a float64 in degrees.
inline protocol::FrameProfile crc32Profile() {
    return parsed(R"({"format": "northfinder-frame-profile", "version": 1, "name": "crc32 board",
      "framing": {"sync": "7E", "length_field": {"offset": 1, "type": "u16", "order": "big"},
                  "min_length": 40, "max_length": 200},
      "checksum": {"algorithm": "CRC-32", "from": 1, "to": -4, "at": -4},
      "fields": [
        {"name": "time", "offset": 3, "type": "u64", "scale": 1e-9},
        {"name": "sequence", "offset": 11, "type": "u32", "bits": 24},
        {"name": "gyro_count", "offset": 15, "type": "i32", "bits": 20},
        {"name": "encoder_angle", "offset": 19, "type": "float64", "scale": 0.017453292519943295},
        {"name": "temperature", "offset": 27, "type": "float32", "add": -273.15},
        {"name": "flags", "offset": 31, "type": "u16"}],
      "board": {"counts_per_turn": 1296000, "scale_factor_arcsec_per_pulse": 1.0, "sample_rate_hz": 200}})");
}

inline protocol::FrameProfile lineProfile() {
    return parsed(R"({"format": "northfinder-frame-profile", "version": 1, "name": "text board", "form": "line",
      "line": {"prefix": "$GYR,", "separator": ",", "columns": 6},
      "fields": [
        {"name": "sequence", "column": 0, "type": "u32"},
        {"name": "time", "column": 1, "type": "u32", "scale": 1e-3},
        {"name": "gyro_increment", "column": 2, "type": "i32"},
        {"name": "encoder_count", "column": 3, "type": "u32", "bits": 16},
        {"name": "temperature", "column": 5, "type": "float32"}],
      "board": {"counts_per_turn": 65536, "scale_factor_arcsec_per_pulse": 2.0, "sample_rate_hz": 10}})");
}

/// A plausible board sample: sequence and clock advance, counters move by less than half of
/// any counter width the profiles use.
inline Sample stepSample(Random& rng, const Sample& previous, std::uint32_t timeStep_us) {
    Sample s = previous;
    ++s.sequence;
    s.time_us += timeStep_us;
    s.gyro_count += static_cast<std::uint32_t>(static_cast<std::int32_t>(rng.next() % 2001) - 1000);
    s.encoder_count += static_cast<std::uint32_t>(static_cast<std::int32_t>(rng.next() % 20001) - 10000);
    s.flags = static_cast<std::uint16_t>(rng.next() & 0x7u);
    s.temperature_c = static_cast<float>(20.0 + 10.0 * rng.uniform());
    s.tilt_x_rad = static_cast<float>((rng.uniform() - 0.5) * 1e-3);
    s.tilt_y_rad = static_cast<float>((rng.uniform() - 0.5) * 1e-3);
    return s;
}

/// `frames` frames of `profile` from plausible samples (returned in *samples if given).
inline Bytes encodedStream(const protocol::FrameProfile& profile, std::size_t frames, std::uint64_t seed,
                           std::vector<Sample>* samples = nullptr, std::uint32_t timeStep_us = 1000) {
    Random rng(seed);
    protocol::ProfileFrameEncoder encoder(profile);
    Bytes bytes;
    Sample s;
    s.sequence = static_cast<std::uint32_t>(rng.next() % 1000);
    s.time_us = s.sequence * timeStep_us;
    for (std::size_t i = 0; i < frames; ++i) {
        s = stepSample(rng, s, timeStep_us);
        encoder.append(s, bytes);
        if (samples) samples->push_back(s);
    }
    return bytes;
}

}  // namespace nf::frametest
