// Turntable controller line protocol of docs/protocol.md §2: command and reply lines, both
// directions (the host driver formats commands and parses replies; the simulated controller and
// the emulator parse commands and format replies), plus the ASCII line syntax that the
// acquisition board's command lines (§1.2) share. Plain C++20, C locale.
//
// Syntax choices the protocol leaves open, made the same for both devices:
//  * Commands are upper case. Tokens are separated by runs of spaces or tabs; blanks around a
//    line and its terminator ("\n", "\r\n", a lone "\r") are ignored.
//  * A line longer than kMaxLineBytes (terminator excluded) is refused as a whole: ERR 2 for a
//    command, an unknown reply for a reply. An empty command line is ERR 1.
//  * Numbers are C-locale decimals (std::from_chars; an optional leading '+'); inf and nan are
//    refused. Formatters write angles and rates with 3 decimals.
//  * Replies are printable ASCII; any other byte makes the reply unknown. Texts that a
//    formatter writes into a line (an identity, an error text) have such bytes escaped as
//    \xHH, so a formatted line can never break the line framing. What the turntable
//    controller echoes of a bad command (echoText) is shorter: other bytes become '?', cut at
//    kMaxEchoChars, as docs/protocol.md §2.1 says.
//
// Formatters return the line without its terminator; append kCommandTerminator (host) or
// kReplyTerminator (controller) on the wire.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace nf::protocol {

// ---- line syntax shared by both devices --------------------------------------------------

inline constexpr std::size_t kMaxLineBytes = 256;  ///< longest accepted line, terminator excluded
inline constexpr std::string_view kCommandTerminator = "\n";
inline constexpr std::string_view kReplyTerminator = "\r\n";

/// The line without its trailing "\r" / "\n" characters.
std::string_view stripLineTerminator(std::string_view line);

/// First token of a line and the rest, both trimmed of spaces and tabs.
struct CommandWords {
    std::string_view word;
    std::string_view rest;
};
CommandWords splitCommandWord(std::string_view line);

/// The whole of `token` as a finite C-locale number, or nullopt.
std::optional<double> parseFiniteNumber(std::string_view token);

/// `bytes` for an error text: printable ASCII kept, other bytes as \xHH, cut to `limit`
/// characters (an ellipsis "..." marks the cut).
std::string printableText(std::string_view bytes, std::size_t limit = 64);

/// The error text of an over-long line (LineSplitter cuts them, so no length is quoted).
std::string lineTooLongText();

/// Fixed 3 decimals, C locale; "-0.000" prints as "0.000".
std::string formatFixed3(double v);
/// At most 6 significant digits, C locale ("0.001", "100000", "1e+06").
std::string formatShortNumber(double v);

/// Splits a byte stream into lines. An over-long line is delivered cut to kMaxLineBytes + 1
/// bytes, so the parsers refuse it, and the rest of it up to its '\n' is dropped: the buffer
/// never grows past that, whatever arrives. A lone "\r" does not end a line (it is stripped
/// when it precedes "\n").
class LineSplitter {
public:
    LineSplitter() { buffer_.reserve(kMaxLineBytes + 1); }

    /// Calls onLine(std::string_view) for each complete line, terminator stripped.
    template <class OnLine>
    void feed(std::string_view bytes, OnLine&& onLine) {
        for (const char c : bytes) {
            if (c == '\n') {
                onLine(stripLineTerminator(buffer_));
                buffer_.clear();
            } else if (buffer_.size() <= kMaxLineBytes) {
                buffer_.push_back(c);
            }
        }
    }
    /// Bytes of the incomplete line held (at most kMaxLineBytes + 1).
    std::size_t pending() const { return buffer_.size(); }
    void clear() { buffer_.clear(); }

private:
    std::string buffer_;
};

// ---- turntable commands ------------------------------------------------------------------

enum class TurntableCommandKind {
    Identify,
    SetRate,
    SetAcceleration,
    Stop,
    Home,
    MoveTo,
    QueryStatus,
    QueryError,
    Watchdog
};

struct TurntableCommand {
    TurntableCommandKind kind = TurntableCommandKind::Identify;
    double value = 0.0;  ///< deg/s (RATE), deg/s^2 (ACC, > 0), deg in [0, 360) (POS), s in [0, 3600] (WDOG)
    bool operator==(const TurntableCommand&) const = default;
};

/// Error codes of §2 (0 = none).
enum class TurntableError : int {
    None = 0,
    UnknownCommand = 1,
    BadArgument = 2,
    NotAllowed = 3,
    DriveFault = 4,
    OverSpeed = 5,
    EncoderFault = 6,
    WatchdogStop = 7,  ///< the controller stopped the table itself: no command within the WDOG time
};

/// Longest accepted WDOG time, s (0 disarms the watchdog).
inline constexpr double kMaxWatchdogSeconds = 3600.0;
/// Accepted ACC range, deg/s^2: keeps every motion plan of a controller finite.
inline constexpr double kMinAccelerationDeg = 1e-3;
inline constexpr double kMaxAccelerationDeg = 1e5;
/// Characters of a bad command that the controller echoes in its error text.
inline constexpr std::size_t kMaxEchoChars = 32;

/// A bad command's text as the controller echoes it (docs/protocol.md §2.1): printable ASCII,
/// every other byte as '?', cut at kMaxEchoChars characters with "..." after the cut.
std::string echoText(std::string_view bytes);

/// The ERR 2 texts of values outside the ranges of docs/protocol.md §2.1, written once for the
/// command parser and the simulated controller's typed commands.
std::string accelerationRangeText(double degPerS2);   ///< "bad argument: acceleration 0 outside [0.001, 100000]"
std::string positionRangeText(std::string_view deg);  ///< "bad argument: position 360 outside [0, 360)"
std::string watchdogRangeText(double seconds);        ///< "bad argument: watchdog 3601 s outside [0, 3600]"

/// "ID?", "RATE 10.000", "ACC 5.000", "STOP", "HOME", "POS 123.456", "STAT?", "ERR?", "WDOG 3.000".
/// POS is wrapped into [0, 360) after rounding, so it is always acceptable.
std::string formatTurntableCommand(const TurntableCommand& command);

/// A parsed command, or the error the controller replies with.
struct TurntableCommandParse {
    std::optional<TurntableCommand> command;
    TurntableError error = TurntableError::UnknownCommand;  ///< when !command
    std::string errorText;  ///< "unknown command: X", "bad argument: abc"; printable ASCII
    bool ok() const { return command.has_value(); }
};

/// Parse one command line, with the error texts of docs/protocol.md §2.1: "unknown command:
/// empty line", "unknown command: <word>", "bad argument: missing value", "bad argument:
/// <token>", "bad argument: unexpected <token>", the range texts above, and lineTooLongText().
/// Ranges: RATE any finite number (the controller applies its own limit), ACC in
/// [kMinAccelerationDeg, kMaxAccelerationDeg], POS in [0, 360), WDOG in [0, kMaxWatchdogSeconds].
TurntableCommandParse parseTurntableCommand(std::string_view line);

// ---- turntable replies -------------------------------------------------------------------

enum class TurntableState { Idle, Accel, Run, Decel, Homing, Moving, Fault };

/// "IDLE", "ACCEL", "RUN", "DECEL", "HOMING", "MOVING", "FAULT".
std::string_view turntableStateName(TurntableState state);
std::optional<TurntableState> parseTurntableState(std::string_view name);

struct TurntableStatus {
    TurntableState state = TurntableState::Idle;
    double rateDegPerS = 0.0;
    double angleDeg = 0.0;     ///< [0, 360)
    std::uint32_t faults = 0;  ///< fault bits, hexadecimal on the wire
    bool operator==(const TurntableStatus&) const = default;
};

std::string formatOkReply();                                 ///< "OK"
std::string formatIdentityReply(std::string_view identity);  ///< "ID NF-TT-1 ..."
/// "STAT RUN 10.000 123.456 0": 3 decimals, the angle wrapped into [0, 360) after rounding,
/// faults in upper-case hexadecimal without prefix.
std::string formatStatusReply(const TurntableStatus& status);
/// "ERR 2 bad argument: abc"; the text is escaped and cut so that the line fits kMaxLineBytes.
std::string formatErrorReply(int code, std::string_view text);
std::string formatErrorReply(TurntableError code, std::string_view text);

enum class TurntableReplyKind {
    Ok,         ///< "OK" to RATE, ACC, STOP, HOME, POS
    Identity,   ///< "ID <text>" to ID?
    Status,     ///< "STAT ..." to STAT?
    LastError,  ///< "ERR <code> <text>" to ERR? (code 0: none)
    Error,      ///< "ERR <code> <text>", code >= 1, to any other command: it was refused
    Unknown,    ///< anything else, including a well-formed reply of the wrong kind
};

struct TurntableReply {
    TurntableReplyKind kind = TurntableReplyKind::Unknown;
    std::string identity;    ///< Identity
    TurntableStatus status;  ///< Status
    int errorCode = 0;       ///< LastError, Error
    std::string errorText;   ///< LastError, Error
    std::string problem;     ///< Unknown: what was wrong, quoting the line (printable)
};

/// Parse the reply line to `answering`. A reply is never ignored: whatever is not an
/// expected reply is Unknown, with the reason in `problem`.
TurntableReply parseTurntableReply(std::string_view line, TurntableCommandKind answering);

}  // namespace nf::protocol
