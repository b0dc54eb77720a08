#include "devices/protocol/gyro_frame.h"

#include <gtest/gtest.h>

#include <cstring>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "core/checksum.h"
#include "core/random.h"

namespace {

using namespace nf::protocol;
using nf::Sample;
using Bytes = std::vector<std::uint8_t>;

Bytes sampleFrame(const Sample& s) {
    Bytes b(kSampleFrameBytes);
    EXPECT_EQ(encodeSampleFrame(s, b.data()), kSampleFrameBytes);
    return b;
}

std::uint16_t storedCrc(const Bytes& frame) {
    return static_cast<std::uint16_t>(frame[frame.size() - 2] | frame[frame.size() - 1] << 8);
}

// The CRC a frame must carry, from the core implementation over the range §1.1 states.
std::uint16_t expectedCrc(const Bytes& frame) { return nf::crc16Ccitt(frame.data() + 2, frame.size() - 4); }

std::uint32_t le32(const Bytes& b, std::size_t at) {
    return static_cast<std::uint32_t>(b[at] | b[at + 1] << 8 | b[at + 2] << 16) | static_cast<std::uint32_t>(b[at + 3])
                                                                                      << 24;
}

Sample randomSample(nf::Random& rng) {
    Sample s;
    s.sequence = static_cast<std::uint32_t>(rng.next());
    s.time_us = static_cast<std::uint32_t>(rng.next());
    s.gyro_count = static_cast<std::uint32_t>(rng.next());
    s.encoder_count = static_cast<std::uint32_t>(rng.next());
    s.flags = static_cast<std::uint16_t>(rng.next() & 0xFu);
    s.temperature_c = static_cast<float>(-40.0 + 125.0 * rng.uniform());
    s.tilt_x_rad = static_cast<float>((rng.uniform() - 0.5) * 0.016);  // +-8 mrad: a level's range
    s.tilt_y_rad = static_cast<float>((rng.uniform() - 0.5) * 0.016);
    return s;
}

}  // namespace

// ---- CRC ---------------------------------------------------------------------------------

TEST(FrameCrc, CoversVersionToTheEndOfThePayload) {
    // The check value of CRC-16/CCITT-FALSE, placed where a frame's CRC starts (after the sync).
    const std::string check = "123456789";
    Bytes frame(2 + check.size() + 2);
    std::memcpy(frame.data() + 2, check.data(), check.size());
    EXPECT_EQ(frameCrc(frame.data(), check.size() - (kHeaderBytes - 2)), 0x29B1u);
}

// ---- sample frames -----------------------------------------------------------------------

TEST(SampleFrame, DocumentExampleIsByteExact) {
    Sample s;
    s.sequence = 1;
    s.time_us = 1000;
    s.gyro_count = 39;
    s.encoder_count = 466;
    s.temperature_c = 25.0f;
    const Bytes frame = sampleFrame(s);
    const Bytes expected = {0xA5, 0x5A, 0x01, 0x01, 0x1C, 0x00, 0x01, 0x00, 0x00, 0x00, 0xE8, 0x03,
                            0x00, 0x00, 0x27, 0x00, 0x00, 0x00, 0xD2, 0x01, 0x00, 0x00, 0x00, 0x00,
                            0xC4, 0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};
    ASSERT_EQ(frame.size(), 36u);
    EXPECT_EQ(Bytes(frame.begin(), frame.begin() + 34), expected);
    const std::uint16_t crc = nf::crc16Ccitt(expected.data() + 2, expected.size() - 2);
    EXPECT_EQ(storedCrc(frame), crc);
    EXPECT_EQ(frame[34], crc & 0xFFu);
    EXPECT_EQ(frame[35], crc >> 8);
    std::printf("docs/protocol.md §1.1 example: CRC 0x%04X, final bytes %02X %02X\n", crc, frame[34], frame[35]);
    EXPECT_EQ(crc, 0xA548u);  // also computed bit by bit in Python; printed in docs/protocol.md
    EXPECT_EQ(frame[34], 0x48u);
    EXPECT_EQ(frame[35], 0xA5u);
}

TEST(SampleFrame, EveryFieldAtItsOffsetLittleEndian) {
    Sample s;
    s.sequence = 0x04030201u;
    s.time_us = 0x08070605u;
    s.gyro_count = 0xFFFFFFFEu;  // -2 pulses cumulative
    s.encoder_count = 0x0C0B0A09u;
    s.flags = nf::kFlagIndex | nf::kFlagOverTemperature;
    s.reserved = 0xBEEF;  // not on the wire
    s.temperature_c = -12.34f;
    s.tilt_x_rad = -1e-6f;
    s.tilt_y_rad = 2.5e-3f;
    const Bytes f = sampleFrame(s);
    EXPECT_EQ(le32(f, 6), s.sequence);
    EXPECT_EQ(le32(f, 10), s.time_us);
    EXPECT_EQ(le32(f, 14), s.gyro_count);
    EXPECT_EQ(le32(f, 18), s.encoder_count);
    EXPECT_EQ(f[22], 0x09u);
    EXPECT_EQ(f[23], 0x00u);
    EXPECT_EQ(static_cast<std::int16_t>(f[24] | f[25] << 8), -1234);
    EXPECT_EQ(static_cast<std::int32_t>(le32(f, 26)), -1000);
    EXPECT_EQ(static_cast<std::int32_t>(le32(f, 30)), 2500000);
    EXPECT_EQ(storedCrc(f), expectedCrc(f));
}

TEST(SampleFrame, TemperatureRoundsHalfAwayFromZeroAndClamps) {
    EXPECT_EQ(temperatureToWire(25.0f), 2500);
    EXPECT_EQ(temperatureToWire(0.125f), 13);  // 12.5 centi-degC, exactly representable
    EXPECT_EQ(temperatureToWire(-0.125f), -13);
    EXPECT_EQ(temperatureToWire(0.0049f), 0);
    EXPECT_EQ(temperatureToWire(327.67f), 32767);
    EXPECT_EQ(temperatureToWire(1000.0f), 32767);
    EXPECT_EQ(temperatureToWire(-1000.0f), -32768);
    EXPECT_EQ(temperatureToWire(std::numeric_limits<float>::infinity()), 32767);
    EXPECT_EQ(temperatureToWire(-std::numeric_limits<float>::infinity()), -32768);
    EXPECT_EQ(temperatureToWire(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(SampleFrame, TiltRoundsToNanoradiansAndClamps) {
    EXPECT_EQ(tiltToWire(1e-6f), 1000);
    EXPECT_EQ(tiltToWire(-1e-6f), -1000);
    EXPECT_EQ(tiltToWire(0.0f), 0);
    EXPECT_EQ(tiltToWire(0x1p-31f), 0);  // 0.47 nrad
    EXPECT_EQ(tiltToWire(0x1p-30f), 1);  // 0.93 nrad
    EXPECT_EQ(tiltToWire(3.0f), std::numeric_limits<std::int32_t>::max());
    EXPECT_EQ(tiltToWire(-3.0f), std::numeric_limits<std::int32_t>::min());
    EXPECT_EQ(tiltToWire(std::numeric_limits<float>::infinity()), std::numeric_limits<std::int32_t>::max());
    EXPECT_EQ(tiltToWire(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(SampleFrame, RandomSamplesRoundTripWithinQuantisation) {
    nf::Random rng(3);
    for (int i = 0; i < 200000; ++i) {
        const Sample s = randomSample(rng);
        const Bytes f = sampleFrame(s);
        ASSERT_EQ(storedCrc(f), expectedCrc(f));
        const Sample d = decodeSamplePayload(f.data() + kHeaderBytes);
        ASSERT_EQ(d.sequence, s.sequence);
        ASSERT_EQ(d.time_us, s.time_us);
        ASSERT_EQ(d.gyro_count, s.gyro_count);
        ASSERT_EQ(d.encoder_count, s.encoder_count);
        ASSERT_EQ(d.flags, s.flags);
        ASSERT_EQ(d.reserved, 0);
        // Half a quantum, plus the float rounding of the decoded value.
        ASSERT_NEAR(d.temperature_c, s.temperature_c, 0.005 + std::abs(s.temperature_c) * 0x1p-23);
        ASSERT_NEAR(d.tilt_x_rad, s.tilt_x_rad, 0.5e-9 + std::abs(s.tilt_x_rad) * 0x1p-23);
        ASSERT_NEAR(d.tilt_y_rad, s.tilt_y_rad, 0.5e-9 + std::abs(s.tilt_y_rad) * 0x1p-23);
        // A decoded sample is a fixed point: it encodes to the very same bytes.
        ASSERT_EQ(sampleFrame(d), f);
    }
}

TEST(SampleFrame, ExtremeWireValuesDecodeToTheirValues) {
    Bytes f = sampleFrame(Sample{});
    // Patch temperature and tilts to the wire extremes; the CRC is irrelevant here.
    f[24] = 0x00;
    f[25] = 0x80;                                                  // -32768
    for (int i = 0; i < 4; ++i) f[26 + i] = i == 3 ? 0x7F : 0xFF;  // INT32_MAX
    for (int i = 0; i < 4; ++i) f[30 + i] = i == 3 ? 0x80 : 0x00;  // INT32_MIN
    const Sample d = decodeSamplePayload(f.data() + kHeaderBytes);
    EXPECT_FLOAT_EQ(d.temperature_c, -327.68f);
    EXPECT_FLOAT_EQ(d.tilt_x_rad, 2.147483647f);
    EXPECT_FLOAT_EQ(d.tilt_y_rad, -2.147483648f);
}

// ---- other frames ------------------------------------------------------------------------

TEST(OtherFrames, IdentityFrameLayout) {
    const std::string id = "NF-ACQ-1 sn 0042 fw 1.3";
    Bytes f(kMaxFrameBytes);
    f.resize(encodeIdentityFrame(id, f.data()));
    ASSERT_EQ(f.size(), id.size() + kFrameOverheadBytes);
    EXPECT_EQ(f[0], 0xA5u);
    EXPECT_EQ(f[1], 0x5Au);
    EXPECT_EQ(f[2], 1u);
    EXPECT_EQ(f[3], 0x10u);
    EXPECT_EQ(f[4] | f[5] << 8, static_cast<int>(id.size()));
    EXPECT_EQ(std::string(f.begin() + 6, f.end() - 2), id);
    EXPECT_EQ(storedCrc(f), expectedCrc(f));
    EXPECT_EQ(payloadText(std::span(f).subspan(6, id.size())), id);
}

TEST(OtherFrames, ConfigFrameRoundTrips) {
    const BoardConfig c{1u << 20, 0.98765, 1000.0};
    Bytes f(kMaxFrameBytes);
    f.resize(encodeConfigFrame(c, f.data()));
    ASSERT_EQ(f.size(), kConfigPayloadBytes + kFrameOverheadBytes);
    EXPECT_EQ(f[3], 0x11u);
    EXPECT_EQ(f[4], 24u);
    EXPECT_EQ(le32(f, 6), 1u << 20);
    EXPECT_EQ(le32(f, 10), 0u);  // reserved
    EXPECT_EQ(storedCrc(f), expectedCrc(f));
    const auto d = decodeConfigPayload(std::span(f).subspan(6, 24));
    ASSERT_TRUE(d.has_value());
    EXPECT_EQ(*d, c);  // f64 fields bit-exact
    EXPECT_FALSE(decodeConfigPayload(std::span(f).subspan(6, 23)).has_value());
}

TEST(OtherFrames, AckAndErrorFrames) {
    Bytes f(kMaxFrameBytes);
    f.resize(encodeAckFrame("START", f.data()));
    EXPECT_EQ(f[3], 0x12u);
    EXPECT_EQ(payloadText(std::span(f).subspan(6, f.size() - 8)), "START");
    EXPECT_EQ(storedCrc(f), expectedCrc(f));

    Bytes e(kMaxFrameBytes);
    e.resize(encodeErrorFrame(3, "not allowed now: RATE while streaming", e.data()));
    EXPECT_EQ(e[3], 0x7Fu);
    EXPECT_EQ(storedCrc(e), expectedCrc(e));
    const auto d = decodeErrorPayload(std::span(e).subspan(6, e.size() - 8));
    ASSERT_TRUE(d.has_value());
    EXPECT_EQ(d->code, 3);
    EXPECT_EQ(d->text, "not allowed now: RATE while streaming");
    const std::uint8_t one = 1;
    EXPECT_FALSE(decodeErrorPayload(std::span(&one, 1)).has_value());
    EXPECT_TRUE(decodeErrorPayload(std::span(e).subspan(6, 2)).has_value());  // code, empty text
}

TEST(OtherFrames, OverlongTextsAreCutAtACharacterBoundary) {
    // 1023 ASCII bytes then a 3-byte character: the character does not fit and is dropped whole.
    std::string text(1023, 'x');
    text += "\xE2\x82\xAC";  // U+20AC
    Bytes f(kMaxFrameBytes);
    f.resize(encodeIdentityFrame(text, f.data()));
    EXPECT_EQ(f.size(), 1023 + kFrameOverheadBytes);
    EXPECT_EQ(storedCrc(f), expectedCrc(f));

    f.assign(kMaxFrameBytes, 0);
    f.resize(encodeErrorFrame(2, std::string(5000, 'e'), f.data()));
    EXPECT_EQ(f.size(), kMaxFrameBytes);
    EXPECT_EQ(f[4] | f[5] << 8, 1024);
}

TEST(OtherFrames, EncodeFrameRefusesAnOversizedPayload) {
    const Bytes payload(kMaxPayloadBytes + 1, 0);
    Bytes f(kMaxFrameBytes + 1, 0xEE);
    EXPECT_EQ(encodeFrame(FrameType::Ack, payload, f.data()), 0u);
    EXPECT_EQ(f[0], 0xEEu);  // nothing written
    EXPECT_EQ(encodeFrame(FrameType::Ack, std::span(payload).first(kMaxPayloadBytes), f.data()), kMaxFrameBytes);
}

TEST(OtherFrames, AppendingEqualsEncodingIntoABuffer) {
    Bytes appended = {0x42};  // existing content is kept
    Sample s;
    s.sequence = 9;
    appendSampleFrame(appended, s);
    appendIdentityFrame(appended, "id");
    appendConfigFrame(appended, BoardConfig{4096, 1.5, 2000.0});
    appendAckFrame(appended, "STOP");
    appendErrorFrame(appended, 1, "unknown command: X");

    std::array<std::uint8_t, 5 * kMaxFrameBytes> buf{};
    std::size_t n = 0;
    buf[n++] = 0x42;
    n += encodeSampleFrame(s, buf.data() + n);
    n += encodeIdentityFrame("id", buf.data() + n);
    n += encodeConfigFrame(BoardConfig{4096, 1.5, 2000.0}, buf.data() + n);
    n += encodeAckFrame("STOP", buf.data() + n);
    n += encodeErrorFrame(1, "unknown command: X", buf.data() + n);
    EXPECT_EQ(appended, Bytes(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n)));
}

TEST(OtherFrames, PlausibleLengthsByType) {
    EXPECT_TRUE(isPlausibleLength(0x01, 28));
    EXPECT_FALSE(isPlausibleLength(0x01, 27));
    EXPECT_FALSE(isPlausibleLength(0x01, 29));
    EXPECT_TRUE(isPlausibleLength(0x11, 24));
    EXPECT_FALSE(isPlausibleLength(0x11, 28));
    EXPECT_FALSE(isPlausibleLength(0x7F, 1));
    EXPECT_TRUE(isPlausibleLength(0x7F, 2));
    EXPECT_TRUE(isPlausibleLength(0x10, 0));
    EXPECT_TRUE(isPlausibleLength(0x10, 1024));
    EXPECT_FALSE(isPlausibleLength(0x10, 1025));
    EXPECT_TRUE(isPlausibleLength(0x55, 1024));  // unknown type: only the global limit
    EXPECT_FALSE(isPlausibleLength(0x55, 0xFFFF));
}

// ---- host -> board commands --------------------------------------------------------------

TEST(BoardCommands, EachFormatsAndParsesBack) {
    const std::vector<BoardCommand> commands = {
        {BoardCommandKind::Identify, 0.0},    {BoardCommandKind::QueryConfig, 0.0},  {BoardCommandKind::Start, 0.0},
        {BoardCommandKind::Stop, 0.0},        {BoardCommandKind::SetRate, 1000.0},   {BoardCommandKind::SetRate, 1.0},
        {BoardCommandKind::SetRate, 20000.0}, {BoardCommandKind::SetRate, 333.3333},
    };
    for (const BoardCommand& c : commands) {
        const std::string line = formatBoardCommand(c);
        const BoardCommandParse p = parseBoardCommand(line + std::string(kBoardCommandTerminator));
        ASSERT_TRUE(p.ok()) << line << ": " << p.errorText;
        EXPECT_EQ(*p.command, c) << line;
    }
    EXPECT_EQ(formatBoardCommand({BoardCommandKind::Identify, 0}), "ID?");
    EXPECT_EQ(formatBoardCommand({BoardCommandKind::QueryConfig, 0}), "CONFIG?");
    EXPECT_EQ(formatBoardCommand({BoardCommandKind::SetRate, 1000.0}), "RATE 1000");
    EXPECT_EQ(formatBoardCommand({BoardCommandKind::SetRate, 1000.5}), "RATE 1000.5");
}

TEST(BoardCommands, LineEndingsAndBlanksAreTolerated) {
    for (const char* line : {"START", "START\n", "START\r\n", "  START \t\r\n", "\tSTART"})
        EXPECT_TRUE(parseBoardCommand(line).ok()) << line;
    const BoardCommandParse p = parseBoardCommand("RATE \t 500  \r\n");
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p.command->rateHz, 500.0);
    EXPECT_EQ(parseBoardCommand("RATE +1e3").command->rateHz, 1000.0);
}

TEST(BoardCommands, ErrorsCarryTheBoardsErrorCode) {
    struct Case {
        const char* line;
        BoardError code;
        std::string text;
    };
    const std::vector<Case> cases = {
        {"FOO", BoardError::UnknownCommand, "unknown command: FOO"},
        {"start", BoardError::UnknownCommand, "unknown command: start"},  // upper case only
        {"", BoardError::UnknownCommand, "unknown command: (empty line)"},
        {"  \r\n", BoardError::UnknownCommand, "unknown command: (empty line)"},
        {"RATE abc", BoardError::BadArgument, "bad argument: abc"},
        {"RATE", BoardError::BadArgument, "bad argument: missing sample rate"},
        {"RATE 0.5", BoardError::BadArgument, "bad argument: 0.5 (sample rate 1-20000 Hz)"},
        {"RATE 20001", BoardError::BadArgument, "bad argument: 20001 (sample rate 1-20000 Hz)"},
        {"RATE inf", BoardError::BadArgument, "bad argument: inf"},
        {"RATE nan", BoardError::BadArgument, "bad argument: nan"},
        {"RATE 1e999", BoardError::BadArgument, "bad argument: 1e999"},
        {"RATE 10 20", BoardError::BadArgument, "bad argument: 10 20"},
        {"RATE 0x10", BoardError::BadArgument, "bad argument: 0x10"},
        {"RATE +-5", BoardError::BadArgument, "bad argument: +-5"},
        {"STOP now", BoardError::BadArgument, "bad argument: now"},
        {"ST\xC3\x96P", BoardError::UnknownCommand, "unknown command: ST\\xC3\\x96P"},
        {"ID?\x01", BoardError::UnknownCommand, "unknown command: ID?\\x01"},
    };
    for (const Case& c : cases) {
        const BoardCommandParse p = parseBoardCommand(c.line);
        ASSERT_FALSE(p.ok()) << c.line;
        EXPECT_EQ(p.error, c.code) << c.line;
        EXPECT_EQ(p.errorText, c.text) << c.line;
    }
}

TEST(BoardCommands, OverlongLinesAreRefusedWhole) {
    const std::string atLimit = "RATE " + std::string(kMaxCommandLineBytes - 8, ' ') + "100";
    ASSERT_EQ(atLimit.size(), kMaxCommandLineBytes);
    EXPECT_TRUE(parseBoardCommand(atLimit).ok());
    const BoardCommandParse p = parseBoardCommand(atLimit + " ");
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error, BoardError::BadArgument);
    EXPECT_EQ(p.errorText, "bad argument: line longer than 256 bytes");
}
