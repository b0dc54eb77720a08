#include "devices/protocol/gyro_frame.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "devices/protocol/turntable_line.h"  // the ASCII line syntax both devices share

static_assert(nf::protocol::kMaxCommandLineBytes == nf::protocol::kMaxLineBytes);

namespace nf::protocol {
namespace {

// Round half away from zero and clamp into [lo, hi]; NaN has no wire value, so it becomes 0.
template <class Int>
Int roundClamped(double x) {
    if (std::isnan(x)) return 0;
    constexpr double lo = std::numeric_limits<Int>::min();
    constexpr double hi = std::numeric_limits<Int>::max();
    return static_cast<Int>(std::clamp(std::round(x), lo, hi));
}

// Longest prefix of `text` within `limit` bytes that does not split a UTF-8 sequence.
std::string_view cutUtf8(std::string_view text, std::size_t limit) {
    if (text.size() <= limit) return text;
    std::size_t n = limit;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0u) == 0x80u) --n;
    return text.substr(0, n);
}

std::span<const std::uint8_t> bytesOf(std::string_view text) {
    return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

// Encoders write in place: grow by the most the frame can take, then trim to what it took.
template <class Encode>
void appendWith(std::vector<std::uint8_t>& out, std::size_t maxBytes, Encode&& encode) {
    const std::size_t start = out.size();
    out.resize(start + maxBytes);
    out.resize(start + encode(out.data() + start));
}

std::string formatRate(double hz) {
    std::array<char, 64> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), hz);
    return std::string(buf.data(), r.ptr);
}

BoardCommandParse commandError(BoardError code, std::string text) {
    BoardCommandParse p;
    p.error = code;
    p.errorText = std::move(text);
    return p;
}

BoardCommandParse commandOk(BoardCommandKind kind, double rateHz = 0.0) {
    BoardCommandParse p;
    p.command = BoardCommand{kind, rateHz};
    return p;
}

BoardCommandParse parseRateArgument(std::string_view argument) {
    if (argument.empty()) return commandError(BoardError::BadArgument, "bad argument: missing sample rate");
    const std::optional<double> hz = parseFiniteNumber(argument);
    if (!hz) return commandError(BoardError::BadArgument, "bad argument: " + printableText(argument));
    if (*hz < kMinSampleRateHz || *hz > kMaxSampleRateHz)
        return commandError(BoardError::BadArgument,
                            "bad argument: " + printableText(argument) + " (sample rate 1-20000 Hz)");
    return commandOk(BoardCommandKind::SetRate, *hz);
}

}  // namespace

std::uint16_t frameCrc(const std::uint8_t* frame, std::size_t payloadLength) {
    return crc16CcittUpdate(kCrc16CcittInit, frame + 2, kHeaderBytes - 2 + payloadLength);
}

std::int16_t temperatureToWire(float celsius) { return roundClamped<std::int16_t>(double{celsius} * 100.0); }

std::int32_t tiltToWire(float radians) { return roundClamped<std::int32_t>(double{radians} * 1e9); }

std::size_t encodeFrame(FrameType type, std::span<const std::uint8_t> payload, std::uint8_t* out) {
    if (payload.size() > kMaxPayloadBytes) return 0;
    out[0] = kSync0;
    out[1] = kSync1;
    out[2] = kProtocolVersion;
    out[3] = static_cast<std::uint8_t>(type);
    storeLe16(out + 4, static_cast<std::uint16_t>(payload.size()));
    if (!payload.empty()) std::memcpy(out + kHeaderBytes, payload.data(), payload.size());
    storeLe16(out + kHeaderBytes + payload.size(), frameCrc(out, payload.size()));
    return payload.size() + kFrameOverheadBytes;
}

std::size_t encodeSampleFrame(const Sample& s, std::uint8_t* out) {
    std::array<std::uint8_t, kSamplePayloadBytes> p;
    storeLe32(&p[0], s.sequence);
    storeLe32(&p[4], s.time_us);
    storeLe32(&p[8], s.gyro_count);
    storeLe32(&p[12], s.encoder_count);
    storeLe16(&p[16], s.flags);
    storeLe16(&p[18], static_cast<std::uint16_t>(temperatureToWire(s.temperature_c)));
    storeLe32(&p[20], static_cast<std::uint32_t>(tiltToWire(s.tilt_x_rad)));
    storeLe32(&p[24], static_cast<std::uint32_t>(tiltToWire(s.tilt_y_rad)));
    return encodeFrame(FrameType::Sample, p, out);
}

std::size_t encodeIdentityFrame(std::string_view text, std::uint8_t* out) {
    return encodeFrame(FrameType::Identity, bytesOf(cutUtf8(text, kMaxPayloadBytes)), out);
}

std::size_t encodeConfigFrame(const BoardConfig& c, std::uint8_t* out) {
    std::array<std::uint8_t, kConfigPayloadBytes> p{};
    storeLe32(&p[0], c.countsPerTurn);
    storeLe32(&p[4], 0);
    storeLe64(&p[8], std::bit_cast<std::uint64_t>(c.scaleFactorArcsecPerPulse));
    storeLe64(&p[16], std::bit_cast<std::uint64_t>(c.sampleRateHz));
    return encodeFrame(FrameType::Config, p, out);
}

std::size_t encodeAckFrame(std::string_view commandText, std::uint8_t* out) {
    return encodeFrame(FrameType::Ack, bytesOf(cutUtf8(commandText, kMaxPayloadBytes)), out);
}

std::size_t encodeErrorFrame(std::uint16_t code, std::string_view text, std::uint8_t* out) {
    std::array<std::uint8_t, kMaxPayloadBytes> p;
    const std::string_view cut = cutUtf8(text, kMaxPayloadBytes - kErrorCodeBytes);
    storeLe16(&p[0], code);
    std::memcpy(&p[kErrorCodeBytes], cut.data(), cut.size());
    return encodeFrame(FrameType::Error, std::span(p.data(), kErrorCodeBytes + cut.size()), out);
}

void appendSampleFrame(std::vector<std::uint8_t>& out, const Sample& sample) {
    appendWith(out, kSampleFrameBytes, [&](std::uint8_t* p) { return encodeSampleFrame(sample, p); });
}

void appendIdentityFrame(std::vector<std::uint8_t>& out, std::string_view text) {
    appendWith(out, kMaxFrameBytes, [&](std::uint8_t* p) { return encodeIdentityFrame(text, p); });
}

void appendConfigFrame(std::vector<std::uint8_t>& out, const BoardConfig& config) {
    appendWith(out, kMaxFrameBytes, [&](std::uint8_t* p) { return encodeConfigFrame(config, p); });
}

void appendAckFrame(std::vector<std::uint8_t>& out, std::string_view commandText) {
    appendWith(out, kMaxFrameBytes, [&](std::uint8_t* p) { return encodeAckFrame(commandText, p); });
}

void appendErrorFrame(std::vector<std::uint8_t>& out, std::uint16_t code, std::string_view text) {
    appendWith(out, kMaxFrameBytes, [&](std::uint8_t* p) { return encodeErrorFrame(code, text, p); });
}

std::optional<BoardConfig> decodeConfigPayload(std::span<const std::uint8_t> p) {
    if (p.size() != kConfigPayloadBytes) return std::nullopt;
    BoardConfig c;
    c.countsPerTurn = loadLe32(&p[0]);
    c.scaleFactorArcsecPerPulse = std::bit_cast<double>(loadLe64(&p[8]));
    c.sampleRateHz = std::bit_cast<double>(loadLe64(&p[16]));
    return c;
}

std::optional<BoardErrorReply> decodeErrorPayload(std::span<const std::uint8_t> p) {
    if (p.size() < kErrorCodeBytes) return std::nullopt;
    const auto* text = reinterpret_cast<const char*>(p.data() + kErrorCodeBytes);
    return BoardErrorReply{loadLe16(p.data()), std::string_view(text, p.size() - kErrorCodeBytes)};
}

std::string_view payloadText(std::span<const std::uint8_t> p) {
    return {reinterpret_cast<const char*>(p.data()), p.size()};
}

std::string formatBoardCommand(const BoardCommand& command) {
    switch (command.kind) {
    case BoardCommandKind::Identify: return "ID?";
    case BoardCommandKind::QueryConfig: return "CONFIG?";
    case BoardCommandKind::Start: return "START";
    case BoardCommandKind::Stop: return "STOP";
    case BoardCommandKind::SetRate: return "RATE " + formatRate(command.rateHz);
    }
    return {};
}

BoardCommandParse parseBoardCommand(std::string_view rawLine) {
    const std::string_view line = stripLineTerminator(rawLine);
    if (line.size() > kMaxCommandLineBytes) return commandError(BoardError::BadArgument, lineTooLongText());
    const CommandWords words = splitCommandWord(line);
    if (words.word.empty()) return commandError(BoardError::UnknownCommand, "unknown command: (empty line)");

    struct Simple {
        std::string_view word;
        BoardCommandKind kind;
    };
    static constexpr std::array<Simple, 4> kSimple{{{"ID?", BoardCommandKind::Identify},
                                                    {"CONFIG?", BoardCommandKind::QueryConfig},
                                                    {"START", BoardCommandKind::Start},
                                                    {"STOP", BoardCommandKind::Stop}}};
    for (const Simple& s : kSimple) {
        if (words.word != s.word) continue;
        if (!words.rest.empty())
            return commandError(BoardError::BadArgument, "bad argument: " + printableText(words.rest));
        return commandOk(s.kind);
    }
    if (words.word == "RATE") return parseRateArgument(words.rest);
    return commandError(BoardError::UnknownCommand, "unknown command: " + printableText(words.word));
}

}  // namespace nf::protocol
