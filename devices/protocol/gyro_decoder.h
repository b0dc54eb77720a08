// Incremental decoder of the acquisition board's frame stream (docs/protocol.md §1.1, §1.3).
//
// Whatever chunk sizes the serial port delivers, the same samples and statistics come out
// (the tests cut a stream at every byte). After garbage, a bad CRC, an unknown version or an
// impossible length the search for the next sync word restarts at the byte after the failed
// sync word, so a frame hidden inside a bogus frame's claimed extent is still found.
//
// No allocation per frame: bytes are decoded in place from the caller's chunk; only the
// unresolved tail (less than one maximum frame) is kept, in a fixed member buffer. Samples are
// appended to a caller-owned vector (reserve maxSamples(n) ahead and it never reallocates);
// the other frames go to a handler as a view of their payload.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "core/sample.h"
#include "devices/protocol/decoder_common.h"
#include "devices/protocol/gyro_frame.h"

namespace nf::protocol {

/// A non-sample frame. The payload view is valid only during the handler call.
struct ControlFrame {
    FrameType type = FrameType::Identity;  ///< may be a value outside the enumerators
    std::span<const std::uint8_t> payload;
    /// out.size() of the feed() call when this frame was decoded: the samples before it in
    /// the stream are out[0 .. sampleIndex) (e.g. those in flight before a STOP's ack).
    std::size_t sampleIndex = 0;
};

class GyroFrameDecoder {
public:
    using ControlHandler = std::function<void(const ControlFrame&)>;

    /// Holds the unresolved tail of one feed while the next is copied in behind it.
    static constexpr std::size_t kBufferCapacity = 2 * kMaxFrameBytes;

    GyroFrameDecoder() = default;
    explicit GyroFrameDecoder(ControlHandler onControl) : onControl_(std::move(onControl)) {}

    /// Called from feed() for each non-sample frame; it must not call feed() itself.
    void setControlHandler(ControlHandler onControl) { onControl_ = std::move(onControl); }

    /// Decode `n` more bytes; samples are appended to `out` in stream order.
    void feed(const std::uint8_t* data, std::size_t n, std::vector<Sample>& out);
    void feed(std::span<const std::uint8_t> data, std::vector<Sample>& out) { feed(data.data(), data.size(), out); }

    /// Most samples one feed of `n` bytes can append: reserve this much and feed never allocates.
    std::size_t maxSamples(std::size_t n) const { return (buffered_ + n) / kSampleFrameBytes; }

    const GyroDecoderStats& stats() const { return stats_; }
    /// Bytes held back as the possible start of a frame; stats().bytes ==
    /// frameBytes + discardedBytes + bufferedBytes() at all times.
    std::size_t bufferedBytes() const { return buffered_; }

    /// Forget the buffered tail, the sequence history and the statistics (a new connection).
    void reset();

private:
    std::size_t decode(const std::uint8_t* p, std::size_t n, std::vector<Sample>& out);
    std::size_t bytesToDecideFront() const;
    void acceptSample(const std::uint8_t* frame, std::vector<Sample>& out);
    void acceptControl(const std::uint8_t* frame, std::size_t length, const std::vector<Sample>& out);

    std::array<std::uint8_t, kBufferCapacity> buffer_{};
    std::size_t buffered_ = 0;
    ControlHandler onControl_;
    GyroDecoderStats stats_;
    SampleTrack track_;
    FrameHunt hunt_;
};

}  // namespace nf::protocol
