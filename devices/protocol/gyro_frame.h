// Acquisition-board ("gyro") wire format of docs/protocol.md §1: frame layout and constants,
// frame encoders (what the board, and so the simulator and the emulator, send), payload
// decoders for the non-sample frames, and the host -> board command lines. Plain C++20.
//
// Encoders never produce a frame the decoder would refuse: texts longer than a payload can
// hold are cut (at a UTF-8 character boundary), numbers are rounded and clamped to their
// wire range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/checksum.h"
#include "core/little_endian.h"
#include "core/sample.h"

namespace nf::protocol {

// ---- frame layout (§1.1) -----------------------------------------------------------------

inline constexpr std::uint8_t kSync0 = 0xA5;
inline constexpr std::uint8_t kSync1 = 0x5A;
inline constexpr std::uint8_t kProtocolVersion = 1;

inline constexpr std::size_t kHeaderBytes = 6;  ///< sync, version, type, length
inline constexpr std::size_t kCrcBytes = 2;
inline constexpr std::size_t kFrameOverheadBytes = kHeaderBytes + kCrcBytes;
inline constexpr std::size_t kMaxPayloadBytes = 1024;
inline constexpr std::size_t kMaxFrameBytes = kMaxPayloadBytes + kFrameOverheadBytes;
inline constexpr std::size_t kSamplePayloadBytes = 28;
inline constexpr std::size_t kSampleFrameBytes = kSamplePayloadBytes + kFrameOverheadBytes;
inline constexpr std::size_t kConfigPayloadBytes = 24;
inline constexpr std::size_t kErrorCodeBytes = 2;  ///< the u16 in front of an error text

/// Frame types. Values outside the list can arrive (a newer board); they stay representable.
enum class FrameType : std::uint8_t {
    Sample = 0x01,
    Identity = 0x10,
    Config = 0x11,
    Ack = 0x12,
    Error = 0x7F,
};

/// Whether `length` is a possible payload length for `type` (§1.1): a sample frame is exactly
/// 28 bytes, a config frame 24, an error frame at least its code; nothing exceeds 1024.
/// Unknown types are held only to the 1024 limit.
constexpr bool isPlausibleLength(std::uint8_t type, std::size_t length) {
    switch (static_cast<FrameType>(type)) {
    case FrameType::Sample: return length == kSamplePayloadBytes;
    case FrameType::Config: return length == kConfigPayloadBytes;
    case FrameType::Error: return length >= kErrorCodeBytes && length <= kMaxPayloadBytes;
    default: return length <= kMaxPayloadBytes;
    }
}

/// Error codes of the board's error frame (§1.2).
enum class BoardError : std::uint16_t {
    UnknownCommand = 1,
    BadArgument = 2,
    NotAllowedNow = 3,
    HardwareFault = 4,
};

using nf::loadLe16;
using nf::loadLe32;

/// The CRC stored in a frame (CRC-16/CCITT-FALSE, core/checksum.h): over version .. end of payload, i.e. `frame + 2`,
/// `kHeaderBytes - 2 + payloadLength` bytes.
std::uint16_t frameCrc(const std::uint8_t* frame, std::size_t payloadLength);

// ---- sample payload ----------------------------------------------------------------------

/// Wire form of the temperature: 0.01 degC, rounded half away from zero, clamped to int16.
/// NaN encodes as 0 (a board has no NaN; the simulator should not produce one).
std::int16_t temperatureToWire(float celsius);
/// Wire form of a tilt: nrad, rounded half away from zero, clamped to int32 (NaN -> 0).
std::int32_t tiltToWire(float radians);
inline float temperatureFromWire(std::int16_t centiCelsius) { return static_cast<float>(centiCelsius * 0.01); }
inline float tiltFromWire(std::int32_t nanoradians) { return static_cast<float>(nanoradians * 1e-9); }

/// Encode one sample frame (kSampleFrameBytes bytes) into `out`. Returns kSampleFrameBytes.
/// Sample::reserved is not on the wire.
std::size_t encodeSampleFrame(const Sample& sample, std::uint8_t* out);
/// Decode a sample payload (kSamplePayloadBytes bytes, already checked). Inline because the
/// decoder runs it once per frame.
inline Sample decodeSamplePayload(const std::uint8_t* p) {
    Sample s;
    s.sequence = loadLe32(p);
    s.time_us = loadLe32(p + 4);
    s.gyro_count = loadLe32(p + 8);
    s.encoder_count = loadLe32(p + 12);
    s.flags = loadLe16(p + 16);
    s.temperature_c = temperatureFromWire(static_cast<std::int16_t>(loadLe16(p + 18)));
    s.tilt_x_rad = tiltFromWire(static_cast<std::int32_t>(loadLe32(p + 20)));
    s.tilt_y_rad = tiltFromWire(static_cast<std::int32_t>(loadLe32(p + 24)));
    return s;
}

// ---- other frames ------------------------------------------------------------------------

/// Board configuration, the config frame's payload.
struct BoardConfig {
    std::uint32_t countsPerTurn = 0;         ///< encoder counts per table turn
    double scaleFactorArcsecPerPulse = 0.0;  ///< gyro scale factor
    double sampleRateHz = 0.0;
    bool operator==(const BoardConfig&) const = default;
};

/// A board error frame's payload.
struct BoardErrorReply {
    std::uint16_t code = 0;  ///< BoardError value, or whatever the board sent
    std::string_view text;   ///< points into the decoded payload
};

/// Any frame into `out` (room for kFrameOverheadBytes + payload.size()). Returns the frame
/// size, or 0 (nothing written) when the payload exceeds kMaxPayloadBytes.
std::size_t encodeFrame(FrameType type, std::span<const std::uint8_t> payload, std::uint8_t* out);

// Each encodeX writes into `out`, which must hold the returned size (at most kMaxFrameBytes);
// each appendX appends the same bytes to `out`. Texts are cut to fit one payload.
std::size_t encodeIdentityFrame(std::string_view text, std::uint8_t* out);
std::size_t encodeConfigFrame(const BoardConfig& config, std::uint8_t* out);
std::size_t encodeAckFrame(std::string_view commandText, std::uint8_t* out);
std::size_t encodeErrorFrame(std::uint16_t code, std::string_view text, std::uint8_t* out);

void appendSampleFrame(std::vector<std::uint8_t>& out, const Sample& sample);
void appendIdentityFrame(std::vector<std::uint8_t>& out, std::string_view text);
void appendConfigFrame(std::vector<std::uint8_t>& out, const BoardConfig& config);
void appendAckFrame(std::vector<std::uint8_t>& out, std::string_view commandText);
void appendErrorFrame(std::vector<std::uint8_t>& out, std::uint16_t code, std::string_view text);

/// Payload decoders; each returns nullopt when the payload has the wrong size.
std::optional<BoardConfig> decodeConfigPayload(std::span<const std::uint8_t> payload);
std::optional<BoardErrorReply> decodeErrorPayload(std::span<const std::uint8_t> payload);
/// Identity and ack payloads are plain text.
std::string_view payloadText(std::span<const std::uint8_t> payload);

// ---- host -> board commands (§1.2) -------------------------------------------------------

inline constexpr std::string_view kBoardCommandTerminator = "\n";
inline constexpr std::size_t kMaxCommandLineBytes = 256;  ///< terminator excluded
inline constexpr double kMinSampleRateHz = 1.0;
inline constexpr double kMaxSampleRateHz = 20000.0;

enum class BoardCommandKind { Identify, QueryConfig, Start, Stop, SetRate };

struct BoardCommand {
    BoardCommandKind kind = BoardCommandKind::Identify;
    double rateHz = 0.0;  ///< SetRate only
    bool operator==(const BoardCommand&) const = default;
};

/// Outcome of parsing a command line: a command, or the error frame the board answers with.
struct BoardCommandParse {
    std::optional<BoardCommand> command;
    BoardError error = BoardError::UnknownCommand;  ///< when !command
    std::string errorText;  ///< e.g. "unknown command: FOO", "bad argument: abc"; printable ASCII
    bool ok() const { return command.has_value(); }
};

/// The command line without its terminator (append kBoardCommandTerminator on the wire):
/// "ID?", "CONFIG?", "START", "STOP", "RATE 1000" (shortest exact decimal, C locale).
std::string formatBoardCommand(const BoardCommand& command);

/// Parse one line (a trailing "\n", "\r\n" or "\r" is ignored). Commands are upper case;
/// spaces and tabs around tokens are ignored. A rate must be a finite number in [1, 20000].
/// Over-long lines (> kMaxCommandLineBytes) are BadArgument, empty lines UnknownCommand.
BoardCommandParse parseBoardCommand(std::string_view line);

}  // namespace nf::protocol
