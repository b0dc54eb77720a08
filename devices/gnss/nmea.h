// NMEA 0183 as plain C++ (no Qt), for the GNSS receiver and the emulator's GNSS port: sentence
// framing with its checksum, the GGA fields Qt Positioning does not expose, and the GGA and
// RMC sentences the emulator writes. Positions themselves are read by Qt Positioning
// (QNmeaPositionInfoSource); this file only reads what it cannot give.
//
// Choices the standard leaves to the reader:
//  * A sentence starts at '$' and ends at "\n" (a "\r" before it is dropped). Bytes outside a
//    sentence are garbage; a '$' inside one starts over (the cut one is garbage).
//  * NMEA 0183 limits a sentence to 82 characters; high-precision receivers exceed it with
//    extra decimals, so up to kMaxSentenceChars are read and longer ones are discarded whole.
//  * The checksum "*HH" is required: a sentence without one is refused like a bad one, since
//    a receiver that omits it cannot be told from line noise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace nf::gnss {

inline constexpr std::size_t kMaxSentenceChars = 120;  ///< '$' to checksum, terminator excluded

/// GGA field 6, the fix quality indicator.
enum class FixQuality : int {
    None = 0,
    Gps = 1,
    Dgps = 2,
    Pps = 3,
    RtkFixed = 4,
    RtkFloat = 5,
    Estimated = 6,  ///< dead reckoning
    Manual = 7,
    Simulation = 8,
};

/// Whether the quality is a satellite fix: 1 to 5. Dead reckoning, a manually entered position
/// and a receiver's simulation mode are not, so their positions are never used.
bool isFix(FixQuality quality);
/// "no fix", "GPS", "DGPS", "PPS", "RTK fixed", "RTK float", "estimated", "manual", "simulation".
std::string_view fixQualityName(FixQuality quality);

/// XOR of the characters between '$' and '*' (`body` is that part).
std::uint8_t checksumOf(std::string_view body);
/// "$" + body + "*HH".
std::string withChecksum(std::string_view body);

enum class SentenceError { None, NotASentence, NoChecksum, BadChecksum, NotPrintable };
/// What is wrong with one framed line ('$' ... "*HH", terminator excluded).
SentenceError checkSentence(std::string_view line);
std::string_view sentenceErrorText(SentenceError error);

/// The sentence type after the two-letter talker: "GGA" for "$GPGGA,..." or "$GNGGA,...".
std::string_view sentenceType(std::string_view line);

/// What GGA says beyond the position (which Qt Positioning reads).
struct GgaFields {
    std::optional<int> utcMillisecond;  ///< field 1 ("hhmmss.ss") as milliseconds of the UTC day
    FixQuality quality = FixQuality::None;
    int satellites = -1;                      ///< field 7; -1 when absent
    std::optional<double> hdop;               ///< field 8
    std::optional<double> geoidSeparation_m;  ///< field 11: ellipsoid height minus MSL height
    std::optional<double> differentialAge_s;  ///< field 13
};

/// The fields of a checked GGA sentence, or nullopt with *error naming the bad field. A fix
/// without latitude and longitude fields is refused, so a fix always has a position.
std::optional<GgaFields> parseGga(std::string_view line, std::string* error);

/// Splits a byte stream into sentences (see the choices above).
class SentenceFramer {
public:
    enum class Problem { Garbage, Overlong };
    using SentenceHandler = std::function<void(std::string_view line)>;
    /// `bytes`: how many bytes the problem discarded.
    using ProblemHandler = std::function<void(Problem problem, std::size_t bytes)>;

    SentenceFramer(SentenceHandler onSentence, ProblemHandler onProblem);
    void feed(std::string_view bytes);
    /// Forget a partial sentence (a port reopened).
    void reset();

private:
    void discardCurrent(Problem problem);
    SentenceHandler onSentence_;
    ProblemHandler onProblem_;
    std::string line_;
    bool skipping_ = false;  ///< inside an over-long line, until its end
    std::size_t garbage_ = 0;
};

/// What the emulator's receiver says once a second.
struct ReceiverReport {
    double secondsOfDay = 0.0;  ///< UTC
    int year = 2026, month = 1, day = 1;
    double latitude_deg = 0.0, longitude_deg = 0.0;
    double mslHeight_m = 0.0;
    std::optional<double> geoidSeparation_m;
    FixQuality quality = FixQuality::Gps;
    int satellites = 9;
    double hdop = 0.9;
};

/// "$GPGGA,...*HH" (no terminator); without a fix the position fields are empty, as
/// receivers write them.
std::string formatGga(const ReceiverReport& report);
/// "$GPRMC,...*HH" (status A with a fix, V without).
std::string formatRmc(const ReceiverReport& report);

}  // namespace nf::gnss
