#include "devices/protocol/gyro_decoder.h"

#include <algorithm>
#include <cstring>

namespace nf::protocol {
namespace {

// Version, type and length of every sample frame as one little-endian word: one compare
// recognises the common case, and its CRC can start from the constant register below.
constexpr std::uint8_t kSampleHeader[4] = {kProtocolVersion, static_cast<std::uint8_t>(FrameType::Sample),
                                           static_cast<std::uint8_t>(kSamplePayloadBytes), 0};
constexpr std::uint32_t kSampleHeaderWord = loadLe32(kSampleHeader);

// The CRC register after the sample header, so that a sample frame's check covers only its
// payload (constant-initialised tables: safe at static initialisation).
const std::uint16_t kSampleHeaderCrc = crc16CcittUpdate(kCrc16CcittInit, kSampleHeader, sizeof kSampleHeader);

}  // namespace

void GyroFrameDecoder::feed(const std::uint8_t* data, std::size_t n, std::vector<Sample>& out) {
    stats_.bytes += n;
    feedThroughTail(
        buffer_, buffered_, data, n, [this] { return bytesToDecideFront(); },
        [&](const std::uint8_t* p, std::size_t k) { return decode(p, k, out); });
}

void GyroFrameDecoder::reset() {
    buffered_ = 0;
    stats_ = {};
    track_ = {};
    hunt_.locked = true;
}

// The buffer starts with an undecided candidate (decode() consumed everything before it):
// a sync byte, or a sync word with less than its whole frame behind it.
std::size_t GyroFrameDecoder::bytesToDecideFront() const {
    if (buffered_ < kHeaderBytes) return kHeaderBytes - buffered_;
    return loadLe16(buffer_.data() + 4) + kFrameOverheadBytes - buffered_;
}

// Decodes p[0, n) as far as it can be decided and returns how many bytes were consumed;
// the rest is the beginning of a candidate frame that needs more bytes.
std::size_t GyroFrameDecoder::decode(const std::uint8_t* p, std::size_t n, std::vector<Sample>& out) {
    std::size_t i = 0;
    while (i < n) {
        const std::uint8_t* f = p + i;
        const std::size_t avail = n - i;
        if (f[0] != kSync0 || (avail >= 2 && f[1] != kSync1)) {
            i += hunt_.skipGarbage(stats_, f, avail, kSync0);
            continue;
        }
        if (avail < kHeaderBytes) break;
        if (loadLe32(f + 2) == kSampleHeaderWord) {
            if (avail < kSampleFrameBytes) break;
            if (crc16CcittUpdate(kSampleHeaderCrc, f + kHeaderBytes, kSamplePayloadBytes) ==
                loadLe16(f + kHeaderBytes + kSamplePayloadBytes)) {
                acceptSample(f + kHeaderBytes, out);
                i += kSampleFrameBytes;
            } else {
                i += hunt_.reject(stats_, stats_.crcErrors);
            }
            continue;
        }
        if (f[2] != kProtocolVersion) {
            i += hunt_.reject(stats_, stats_.badVersion);
            continue;
        }
        const std::size_t length = loadLe16(f + 4);
        if (!isPlausibleLength(f[3], length)) {
            i += hunt_.reject(stats_, stats_.badLength);
            continue;
        }
        if (avail < length + kFrameOverheadBytes) break;
        if (frameCrc(f, length) != loadLe16(f + kHeaderBytes + length)) {
            i += hunt_.reject(stats_, stats_.crcErrors);
            continue;
        }
        acceptControl(f, length, out);
        i += length + kFrameOverheadBytes;
    }
    return i;
}

void GyroFrameDecoder::acceptSample(const std::uint8_t* payload, std::vector<Sample>& out) {
    const Sample s = decodeSamplePayload(payload);
    track_.accept(stats_, hunt_, s.sequence, kSampleFrameBytes);
    out.push_back(s);
}

void countSequenceJump(GyroDecoderStats& stats, std::uint32_t last, std::uint32_t next) {
    const std::uint32_t missing = next - last - 1u;  // modulo 2^32
    if (missing < 0x80000000u) {
        ++stats.sequenceGaps;
        stats.lostFrames += missing;
    } else {
        ++stats.sequenceRegressions;
    }
}

void GyroFrameDecoder::acceptControl(const std::uint8_t* frame, std::size_t length, const std::vector<Sample>& out) {
    const auto type = static_cast<FrameType>(frame[3]);
    switch (type) {
    case FrameType::Identity: ++stats_.identityFrames; break;
    case FrameType::Config: ++stats_.configFrames; break;
    case FrameType::Ack: ++stats_.ackFrames; break;
    case FrameType::Error: ++stats_.errorFrames; break;
    default: ++stats_.unknownTypeFrames; break;
    }
    hunt_.locked = true;
    ++stats_.frames;
    stats_.frameBytes += length + kFrameOverheadBytes;
    if (onControl_) onControl_(ControlFrame{type, std::span(frame + kHeaderBytes, length), out.size()});
}

}  // namespace nf::protocol
