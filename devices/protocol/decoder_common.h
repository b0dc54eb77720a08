// What every decoder of the board's stream shares (the built-in frame's, gyro_decoder.h, and
// the profile-driven one, profile_decoder.h): the link statistics, the one rule for sequence
// gaps, the hunt for a sync after garbage or a refused candidate, and the fixed tail buffer
// that lets a frame split across reads be decoded without allocating. Plain C++20.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace nf::protocol {

/// Link statistics. 64-bit, so they do not wrap in any session; all start at 0.
struct GyroDecoderStats {
    std::uint64_t bytes = 0;           ///< bytes fed
    std::uint64_t frameBytes = 0;      ///< bytes of accepted frames
    std::uint64_t discardedBytes = 0;  ///< bytes not part of an accepted frame
    std::uint64_t frames = 0;          ///< accepted frames (good CRC), all types
    std::uint64_t sampleFrames = 0;
    std::uint64_t identityFrames = 0;
    std::uint64_t configFrames = 0;
    std::uint64_t ackFrames = 0;
    std::uint64_t errorFrames = 0;
    std::uint64_t unknownTypeFrames = 0;  ///< good CRC, type not in §1.1 (handed on all the same)
    std::uint64_t crcErrors = 0;          ///< candidate frames refused for their CRC
    std::uint64_t badVersion = 0;         ///< candidate frames refused for their version byte
    std::uint64_t badLength = 0;          ///< candidate frames refused for an impossible length
    /// Times the decoder lost frame alignment and had to hunt for a sync word (garbage, or a
    /// refused candidate, where a frame should have started). Leading garbage counts once.
    std::uint64_t resyncs = 0;
    /// Sample sequence numbers: a jump forward by d + 1 (modulo 2^32, d < 2^31) is one gap of d
    /// lost frames; a repeated or backward number is a regression. Either re-anchors the count.
    std::uint64_t sequenceGaps = 0;
    std::uint64_t lostFrames = 0;
    std::uint64_t sequenceRegressions = 0;
    /// Profile-driven text lines (profile_decoder.h) refused for their prefix, column count or
    /// a number; the built-in decoder never counts here.
    std::uint64_t malformed = 0;
    bool operator==(const GyroDecoderStats&) const = default;
};

/// Counts a sample sequence number `next` that does not follow `last`: the one rule of
/// GyroDecoderStats::sequenceGaps for every decoder.
void countSequenceJump(GyroDecoderStats& stats, std::uint32_t last, std::uint32_t next);

/// Resynchronisation: whether the decoder expects a frame at the next byte, and what it does
/// with bytes that are not one.
struct FrameHunt {
    bool locked = true;
    void loseLock(GyroDecoderStats& stats) {
        if (locked) ++stats.resyncs;
        locked = false;
    }
    /// A refused candidate: only its first sync byte is dropped, for its claimed extent may
    /// hold a real frame. Returns the bytes consumed (1).
    std::size_t reject(GyroDecoderStats& stats, std::uint64_t& reason) {
        ++reason;
        loseLock(stats);
        ++stats.discardedBytes;
        return 1;
    }
    /// Drops bytes up to the next possible first sync byte; p[0] does not start a frame.
    std::size_t skipGarbage(GyroDecoderStats& stats, const std::uint8_t* p, std::size_t n, std::uint8_t sync0) {
        loseLock(stats);
        const void* next = n > 1 ? std::memchr(p + 1, sync0, n - 1) : nullptr;
        const std::size_t skipped = next ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(next) - p) : n;
        stats.discardedBytes += skipped;
        return skipped;
    }
};

/// The bookkeeping of every accepted sample frame: the sequence rule, the lock, the counters.
struct SampleTrack {
    std::uint32_t lastSequence = 0;
    bool haveSequence = false;
    void accept(GyroDecoderStats& stats, FrameHunt& hunt, std::uint32_t sequence, std::size_t frameBytes) {
        if (haveSequence && sequence != lastSequence + 1) countSequenceJump(stats, lastSequence, sequence);
        lastSequence = sequence;
        haveSequence = true;
        hunt.locked = true;
        ++stats.frames;
        ++stats.sampleFrames;
        stats.frameBytes += frameBytes;
    }
};

/// Decodes `n` bytes after the `buffered` bytes held in `buffer` (a frame begun in an earlier
/// read): the front frame is completed in the buffer, then decoding goes back to the caller's
/// bytes in place as soon as the undecided bytes all lie in them; what stays undecided at the
/// end is kept in the buffer. `decideFront()` is how many more bytes decide the buffer's front
/// candidate; `decode(p, k)` decodes p[0, k) as far as it can and returns the bytes consumed.
template <std::size_t N, class DecideFront, class Decode>
void feedThroughTail(std::array<std::uint8_t, N>& buffer, std::size_t& buffered, const std::uint8_t* data,
                     std::size_t n, DecideFront&& decideFront, Decode&& decode) {
    while (buffered > 0 && n > 0) {
        const std::size_t old = buffered;
        const std::size_t take = std::min(n, decideFront());
        std::memcpy(buffer.data() + buffered, data, take);
        buffered += take;
        const std::size_t used = decode(buffer.data(), buffered);
        if (used >= old) {
            buffered = 0;
            data += used - old;
            n -= used - old;
        } else {
            std::memmove(buffer.data(), buffer.data() + used, buffered - used);
            buffered -= used;
            data += take;
            n -= take;
        }
    }
    if (n == 0) return;
    const std::size_t used = decode(data, n);
    buffered = n - used;
    std::memcpy(buffer.data(), data + used, buffered);
}

}  // namespace nf::protocol
