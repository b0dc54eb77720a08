// Turns board samples (wrapping 32-bit counters, board clock) into SI epochs: differences
// the cumulative counters across wrap-around and across lost frames, and counts the gaps.
// Sample time is the board's clock, never the host's arrival time.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/sample.h"

namespace nf {

struct LinkGapStats {
    std::uint64_t samples = 0;   ///< samples turned into epochs
    std::uint64_t dropped = 0;   ///< samples missing according to the sequence counter
    std::uint64_t rejected = 0;  ///< duplicates / out-of-order / clock not advancing
    std::uint64_t gaps = 0;      ///< number of separate sequence gaps
    std::uint64_t restarts = 0;  ///< resynchronisations after an implausible jump
    /// Increments refused as physically impossible (IncrementGuard), each left out as a gap;
    /// filled by whoever guards the epochs.
    std::uint64_t implausible = 0;
};

class EpochBuilder {
public:
    explicit EpochBuilder(std::int64_t countsPerTurn);

    /// Returns true and fills `out` when the sample yields an epoch; false when it is
    /// rejected (repeated or backwards sequence number, board clock not advancing, or a jump
    /// of more than kMaxGap frames). A rejected sample leaves the state alone, so one corrupt
    /// frame costs only itself; but kResyncRun consecutive frames that agree with each other
    /// and not with the past are a board restart: the stream resynchronises on them and the
    /// epoch is marked `restart`.
    bool push(const Sample& sample, Epoch& out);

    static constexpr std::uint32_t kMaxGap = 1u << 20;  ///< ~17 min at 1 kHz
    static constexpr int kResyncRun = 16;

    /// Convenience: convert a whole recording.
    std::vector<Epoch> convert(std::span<const Sample> samples);

    const LinkGapStats& stats() const { return stats_; }
    /// Cumulative encoder count of the last accepted sample (unwrapped, 0 at the index).
    std::int64_t encoderCount() const { return encoder_; }

private:
    double radPerCount_;
    bool started_ = false;
    Sample last_{};
    Sample candidate_{};  // last rejected sample, for recognising a restart
    int candidateRun_ = 0;
    std::int64_t timeUs_ = 0;
    std::int64_t encoder_ = 0;
    LinkGapStats stats_;
};

}  // namespace nf
