// Acquisition-board frame profiles (docs/devices.md "Writing a frame profile"): a JSON file
// that describes how a board other than ours frames its samples, so that it connects without
// code. Format "northfinder-frame-profile", version 1. Plain C++20.
//
// A profile describes the sample frame only: framing (sync bytes, a fixed length or a length
// field), the checksum and its byte range, the fields and what each one is on the Sample, and
// the board constants that our own board reports in its config frame. The built-in frame of
// docs/protocol.md §1.1 is one profile (builtinFrameProfileJson()), decoded bit-identically.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "devices/protocol/frame_checksum.h"

namespace nf::protocol {

inline constexpr std::string_view kFrameProfileFormat = "northfinder-frame-profile";
inline constexpr int kFrameProfileVersion = 1;
inline constexpr std::size_t kMaxProfileFrameBytes = 1024;
inline constexpr std::size_t kMaxProfileLineBytes = 256;

/// What a field is on the Sample. The counters (sequence, board time, gyro, encoder) are
/// extended to the Sample's 32-bit wrapping counters from their own width.
enum class FieldQuantity : std::uint8_t {
    Sequence,
    Time,           ///< board clock; scale = seconds per count
    GyroCount,      ///< cumulative gyro pulse counter
    GyroIncrement,  ///< gyro pulses counted in this frame (signed)
    EncoderCount,   ///< cumulative encoder count
    EncoderAngle,   ///< table angle; scale (and offset) to radians
    Flags,          ///< status bits, mapped by flag_bits
    Temperature,    ///< scale (and offset) to degrees Celsius
    TiltX,          ///< scale to radians
    TiltY,
};
inline constexpr std::size_t kFieldQuantities = 10;

/// The profile's name of a quantity ("sequence", "gyro_increment", ...).
std::string_view quantityName(FieldQuantity q);

enum class FieldType : std::uint8_t { U8, U16, U32, U64, I8, I16, I32, I64, F32, F64 };
std::string_view fieldTypeName(FieldType t);
std::size_t fieldTypeBytes(FieldType t);
inline bool isFloatType(FieldType t) { return t == FieldType::F32 || t == FieldType::F64; }
inline bool isSignedType(FieldType t) { return t >= FieldType::I8 && t <= FieldType::I64; }

enum class ByteOrder : std::uint8_t { Little, Big };

struct FrameField {
    FieldQuantity quantity = FieldQuantity::Sequence;
    std::size_t offset = 0;  ///< binary form: byte offset in the frame; line form: column
    FieldType type = FieldType::U32;
    ByteOrder order = ByteOrder::Little;
    double scale = 1.0;  ///< raw * scale + add, in the quantity's unit
    double add = 0.0;    ///< "offset" in the file (the word offset already names the position)
    unsigned bits = 32;  ///< counters: the width at which the board's counter wraps
};

struct FrameLengthField {
    std::size_t offset = 0;
    FieldType type = FieldType::U8;  ///< unsigned integer only
    ByteOrder order = ByteOrder::Little;
    std::int64_t adjust = 0;  ///< frame length = value + adjust
};

enum class FrameForm : std::uint8_t { Binary, Line };

/// A validated profile, as parseFrameProfile() makes it.
struct FrameProfile {
    std::string name;
    std::string description;
    FrameForm form = FrameForm::Binary;

    // Binary form
    std::vector<std::uint8_t> sync;
    std::size_t length = 0;  ///< fixed frame length; 0 with a length field
    bool hasLengthField = false;
    FrameLengthField lengthField;
    std::size_t minLength = 0;  ///< length field: the accepted range of frame lengths
    std::size_t maxLength = 0;

    FrameChecksum checksum;
    std::string checksumName;  ///< as the profile named it (a preset, "XOR-8", or "custom")
    /// Byte range [from, to) and value position; negative values count from the frame's end.
    std::int64_t checksumFrom = 0, checksumTo = 0, checksumAt = 0;
    ByteOrder checksumOrder = ByteOrder::Little;

    // Line form
    std::string prefix;  ///< a line must start with it (it is not a column)
    char separator = ',';
    std::size_t columns = 0;  ///< a line has exactly this many columns

    std::vector<FrameField> fields;  ///< each quantity at most once, sorted by offset

    /// Board constants (our board sends them in its config frame).
    std::uint32_t countsPerTurn = 0;
    double scaleFactorArcsecPerPulse = 0.0;
    double sampleRateHz = 0.0;
    /// flag_bits: the board's bit for each SampleFlag bit 0..3 (-1: not sent).
    std::array<int, 4> flagBits{0, 1, 2, 3};
    /// Lines the host sends to start and stop the stream (empty: the board streams always).
    std::string startCommand, stopCommand;

    const FrameField* field(FieldQuantity q) const;
    /// The frame's longest possible length (binary) or line (line form).
    std::size_t maxFrameBytes() const;
};

/// Parse and validate profile JSON into `out`. "" or one line naming the element and the
/// problem (`fields[2] "temperature": bytes 20..21 overlap "flags" (bytes 20..21)`); `out` is
/// unchanged on error.
[[nodiscard]] std::string parseFrameProfile(const std::string& json, FrameProfile& out);

/// The built-in frame of docs/protocol.md §1.1 as a profile (the board constants are those
/// the simulated board reports; a real board of ours sends its own in the config frame).
std::string_view builtinFrameProfileJson();
const FrameProfile& builtinFrameProfile();

}  // namespace nf::protocol
