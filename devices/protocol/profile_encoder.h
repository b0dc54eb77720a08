// The board's side of a frame profile: samples encoded as the profile describes them (what a
// board of that kind sends), for the simulated board, the emulator, recorded example files
// and the tests. Plain C++20. Stateful, because a profile may carry per-frame increments and
// a clock in units other than the Sample's microseconds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/sample.h"
#include "devices/protocol/frame_profile.h"

namespace nf::protocol {

class ProfileFrameEncoder {
public:
    explicit ProfileFrameEncoder(FrameProfile profile) : profile_(std::move(profile)) {}

    /// Append one frame (binary) or line (line form, '\n'-terminated) for `sample`. Values
    /// beyond a field's range are clamped; a length-field frame has the profile's min_length.
    void append(const Sample& sample, std::vector<std::uint8_t>& out);

    const FrameProfile& profile() const { return profile_; }
    /// Start again as for a new stream (the first gyro increment counts from 0).
    void reset() { have_ = false; }

private:
    FrameProfile profile_;
    bool have_ = false;
    std::uint32_t lastGyro_ = 0, lastTime_ = 0;
    std::int64_t time_us_ = 0;  ///< the board clock unwrapped, microseconds
};

}  // namespace nf::protocol
