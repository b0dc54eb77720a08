#include "devices/protocol/turntable_line.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

#include "core/printable_excerpt.h"
#include "core/strict_number.h"

namespace nf::protocol {
namespace {

constexpr bool isBlank(char c) { return c == ' ' || c == '\t'; }
constexpr bool isPrintable(char c) { return c >= 0x20 && c <= 0x7E; }

std::string_view trimBlanks(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

// A controller ignores spaces, tabs and stray line-end bytes at either end of a command line.
std::string_view trimCommandLine(std::string_view s) {
    auto edge = [](char c) { return isBlank(c) || c == '\r' || c == '\n'; };
    while (!s.empty() && edge(s.front())) s.remove_prefix(1);
    while (!s.empty() && edge(s.back())) s.remove_suffix(1);
    return s;
}

// Tokens separated by blanks; stores at most out.size() of them but counts them all, so a
// caller can tell "exactly N" from "more than N".
template <std::size_t N>
std::size_t splitBlanks(std::string_view s, std::array<std::string_view, N>& out) {
    std::size_t count = 0;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isBlank(s[i])) ++i;
        if (i == s.size()) break;
        std::size_t j = i;
        while (j < s.size() && !isBlank(s[j])) ++j;
        if (count < N) out[count] = s.substr(i, j - i);
        ++count;
        i = j;
    }
    return count;
}

struct CommandSpec {
    std::string_view word;
    TurntableCommandKind kind;
    bool takesValue;
};

constexpr std::array<CommandSpec, 9> kCommands{{
    {"ID?", TurntableCommandKind::Identify, false},
    {"RATE", TurntableCommandKind::SetRate, true},
    {"ACC", TurntableCommandKind::SetAcceleration, true},
    {"STOP", TurntableCommandKind::Stop, false},
    {"HOME", TurntableCommandKind::Home, false},
    {"POS", TurntableCommandKind::MoveTo, true},
    {"STAT?", TurntableCommandKind::QueryStatus, false},
    {"ERR?", TurntableCommandKind::QueryError, false},
    {"WDOG", TurntableCommandKind::Watchdog, true},
}};

const CommandSpec& specOf(TurntableCommandKind kind) {
    for (const CommandSpec& s : kCommands)
        if (s.kind == kind) return s;
    return kCommands[0];
}

constexpr std::array<std::string_view, 7> kStateNames{"IDLE", "ACCEL", "RUN", "DECEL", "HOMING", "MOVING", "FAULT"};

// Rounding can carry 359.9996 up to "360.000", which is outside [0, 360): that is 0.
std::string formatDegrees360(double deg) {
    double wrapped = std::fmod(deg, 360.0);
    if (wrapped < 0.0) wrapped += 360.0;
    std::string s = formatFixed3(wrapped);
    return s == "360.000" ? "0.000" : s;
}

std::string formatHex(std::uint32_t v) {
    std::array<char, 16> buf;
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, 16);
    std::string s(buf.data(), r.ptr);
    for (char& c : s)
        if (c >= 'a' && c <= 'f') c = static_cast<char>(c - 'a' + 'A');
    return s;
}

std::optional<std::uint32_t> parseHex32(std::string_view token) {
    if (token.size() > 2 && token[0] == '0' && (token[1] == 'x' || token[1] == 'X')) token.remove_prefix(2);
    std::uint32_t v = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v, 16);
    if (token.empty() || r.ec != std::errc() || r.ptr != token.data() + token.size()) return std::nullopt;
    return v;
}

std::optional<int> parseErrorCode(std::string_view token) {
    int v = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if (token.empty() || r.ec != std::errc() || r.ptr != token.data() + token.size() || v < 0) return std::nullopt;
    return v;
}

TurntableCommandParse commandError(TurntableError code, std::string text) {
    TurntableCommandParse p;
    p.error = code;
    p.errorText = std::move(text);
    return p;
}

// The range rules of §2.1 for the commands that take a value; "" when acceptable.
std::string valueRangeProblem(TurntableCommandKind kind, double v, std::string_view token) {
    if (kind == TurntableCommandKind::SetAcceleration && !(v >= kMinAccelerationDeg && v <= kMaxAccelerationDeg))
        return accelerationRangeText(v);
    if (kind == TurntableCommandKind::MoveTo && !(v >= 0.0 && v < 360.0)) return positionRangeText(echoText(token));
    if (kind == TurntableCommandKind::Watchdog && !(v >= 0.0 && v <= kMaxWatchdogSeconds)) return watchdogRangeText(v);
    return {};
}

TurntableCommandParse unexpectedArgument(std::string_view token) {
    return commandError(TurntableError::BadArgument, "bad argument: unexpected " + echoText(token));
}

// The argument is the first token after the command word; a second token is one too many.
TurntableCommandParse parseValueCommand(TurntableCommandKind kind, std::string_view rest) {
    const CommandWords w = splitCommandWord(rest);
    if (w.word.empty()) return commandError(TurntableError::BadArgument, "bad argument: missing value");
    const std::optional<double> v = parseFiniteNumber(w.word);
    if (!v) return commandError(TurntableError::BadArgument, "bad argument: " + echoText(w.word));
    if (!w.rest.empty()) return unexpectedArgument(splitCommandWord(w.rest).word);
    if (std::string problem = valueRangeProblem(kind, *v, w.word); !problem.empty())
        return commandError(TurntableError::BadArgument, std::move(problem));
    TurntableCommandParse p;
    p.command = TurntableCommand{kind, *v};
    return p;
}

TurntableReply unknownReply(std::string why, std::string_view line) {
    TurntableReply r;
    r.problem = std::move(why) + ": \"" + printableText(line) + "\"";
    return r;
}

// The first byte that a reply line must not contain, if any.
std::optional<unsigned char> firstNonPrintable(std::string_view line) {
    for (const char c : line)
        if (!isPrintable(c) && c != '\t') return static_cast<unsigned char>(c);
    return std::nullopt;
}

TurntableReply parseErrorReply(std::string_view line, std::string_view rest, TurntableCommandKind answering) {
    const CommandWords w = splitCommandWord(rest);
    const std::optional<int> code = parseErrorCode(w.word);
    if (!code) return unknownReply("malformed ERR reply", line);
    const bool lastError = answering == TurntableCommandKind::QueryError;
    if (!lastError && *code == 0) return unknownReply("ERR 0 in reply to " + std::string(specOf(answering).word), line);
    TurntableReply r;
    r.kind = lastError ? TurntableReplyKind::LastError : TurntableReplyKind::Error;
    r.errorCode = *code;
    r.errorText = std::string(w.rest);
    return r;
}

TurntableReply parseStatusReply(std::string_view line, std::string_view rest) {
    std::array<std::string_view, 4> t;
    if (splitBlanks(rest, t) != t.size()) return unknownReply("malformed STAT reply (want 4 fields)", line);
    const std::optional<TurntableState> state = parseTurntableState(t[0]);
    const std::optional<double> rate = parseFiniteNumber(t[1]);
    const std::optional<double> angle = parseFiniteNumber(t[2]);
    const std::optional<std::uint32_t> faults = parseHex32(t[3]);
    if (!state) return unknownReply("unknown state in STAT reply", line);
    if (!rate || !angle || !faults) return unknownReply("malformed number in STAT reply", line);
    TurntableReply r;
    r.kind = TurntableReplyKind::Status;
    r.status = TurntableStatus{*state, *rate, *angle, *faults};
    return r;
}

// The reply kinds other than ERR that `answering` expects.
TurntableReply parseValueReply(std::string_view line, const CommandWords& w, TurntableCommandKind answering) {
    TurntableReply r;
    switch (answering) {
    case TurntableCommandKind::Identify:
        if (w.word != "ID") break;
        r.kind = TurntableReplyKind::Identity;
        r.identity = std::string(w.rest);
        return r;
    case TurntableCommandKind::QueryStatus:
        if (w.word != "STAT") break;
        return parseStatusReply(line, w.rest);
    case TurntableCommandKind::QueryError: break;
    default:
        if (w.word != "OK" || !w.rest.empty()) break;
        r.kind = TurntableReplyKind::Ok;
        return r;
    }
    return unknownReply("unexpected reply to " + std::string(specOf(answering).word), line);
}

}  // namespace

std::string_view stripLineTerminator(std::string_view line) {
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
    return line;
}

CommandWords splitCommandWord(std::string_view line) {
    line = trimBlanks(line);
    std::size_t end = 0;
    while (end < line.size() && !isBlank(line[end])) ++end;
    return {line.substr(0, end), trimBlanks(line.substr(end))};
}

std::optional<double> parseFiniteNumber(std::string_view token) { return nf::parseFiniteNumber(token); }

std::string printableText(std::string_view bytes, std::size_t limit) { return printableExcerpt(bytes, limit); }

std::string lineTooLongText() { return "bad argument: line longer than " + std::to_string(kMaxLineBytes) + " bytes"; }

std::string formatFixed3(double v) {
    std::array<char, 400> buf;  // the widest double in fixed notation is 309 digits
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 3);
    std::string s(buf.data(), r.ptr);
    if (s == "-0.000") s.erase(0, 1);
    return s;
}

std::string formatShortNumber(double v) {
    std::array<char, 64> buf;  // 6 significant digits and an exponent always fit
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 6);
    return std::string(buf.data(), r.ptr);
}

std::string echoText(std::string_view bytes) {
    std::string out;
    const std::size_t n = std::min(bytes.size(), kMaxEchoChars);
    out.reserve(n + 3);
    for (std::size_t i = 0; i < n; ++i) out.push_back(isPrintable(bytes[i]) ? bytes[i] : '?');
    if (bytes.size() > kMaxEchoChars) out += "...";
    return out;
}

std::string accelerationRangeText(double degPerS2) {
    return "bad argument: acceleration " + formatShortNumber(degPerS2) + " outside [" +
           formatShortNumber(kMinAccelerationDeg) + ", " + formatShortNumber(kMaxAccelerationDeg) + "]";
}

std::string positionRangeText(std::string_view deg) {
    return "bad argument: position " + std::string(deg) + " outside [0, 360)";
}

std::string watchdogRangeText(double seconds) {
    return "bad argument: watchdog " + formatShortNumber(seconds) + " s outside [0, " +
           formatShortNumber(kMaxWatchdogSeconds) + "]";
}

std::string formatTurntableCommand(const TurntableCommand& command) {
    const CommandSpec& spec = specOf(command.kind);
    std::string line(spec.word);
    if (!spec.takesValue) return line;
    line += ' ';
    line +=
        command.kind == TurntableCommandKind::MoveTo ? formatDegrees360(command.value) : formatFixed3(command.value);
    return line;
}

TurntableCommandParse parseTurntableCommand(std::string_view rawLine) {
    const std::string_view line = stripLineTerminator(rawLine);
    if (line.size() > kMaxLineBytes) return commandError(TurntableError::BadArgument, lineTooLongText());
    const CommandWords w = splitCommandWord(trimCommandLine(line));
    if (w.word.empty()) return commandError(TurntableError::UnknownCommand, "unknown command: empty line");
    for (const CommandSpec& spec : kCommands) {
        if (w.word != spec.word) continue;
        if (spec.takesValue) return parseValueCommand(spec.kind, w.rest);
        if (!w.rest.empty()) return unexpectedArgument(splitCommandWord(w.rest).word);
        TurntableCommandParse p;
        p.command = TurntableCommand{spec.kind, 0.0};
        return p;
    }
    return commandError(TurntableError::UnknownCommand, "unknown command: " + echoText(w.word));
}

std::string_view turntableStateName(TurntableState state) {
    const auto i = static_cast<std::size_t>(state);
    return i < kStateNames.size() ? kStateNames[i] : std::string_view("FAULT");
}

std::optional<TurntableState> parseTurntableState(std::string_view name) {
    for (std::size_t i = 0; i < kStateNames.size(); ++i)
        if (kStateNames[i] == name) return static_cast<TurntableState>(i);
    return std::nullopt;
}

std::string formatOkReply() { return "OK"; }

std::string formatIdentityReply(std::string_view identity) {
    constexpr std::string_view kPrefix = "ID ";
    return std::string(kPrefix) + printableText(identity, kMaxLineBytes - kPrefix.size());
}

std::string formatStatusReply(const TurntableStatus& s) {
    std::string line = "STAT ";
    line += turntableStateName(s.state);
    line += ' ';
    line += formatFixed3(s.rateDegPerS);
    line += ' ';
    line += formatDegrees360(s.angleDeg);
    line += ' ';
    line += formatHex(s.faults);
    return line;
}

std::string formatErrorReply(int code, std::string_view text) {
    std::string line = "ERR " + std::to_string(code);
    if (text.empty()) return line;
    line += ' ';
    return line + printableText(text, kMaxLineBytes - line.size());
}

std::string formatErrorReply(TurntableError code, std::string_view text) {
    return formatErrorReply(static_cast<int>(code), text);
}

TurntableReply parseTurntableReply(std::string_view rawLine, TurntableCommandKind answering) {
    const std::string_view line = stripLineTerminator(rawLine);
    if (line.size() > kMaxLineBytes)
        return unknownReply("reply longer than " + std::to_string(kMaxLineBytes) + " bytes", line);
    if (const auto bad = firstNonPrintable(line)) {
        static constexpr char kHex[] = "0123456789ABCDEF";
        return unknownReply(std::string("non-ASCII byte 0x") + kHex[*bad >> 4] + kHex[*bad & 0xFu] + " in reply", line);
    }
    const CommandWords w = splitCommandWord(line);
    if (w.word == "ERR") return parseErrorReply(line, w.rest, answering);
    return parseValueReply(line, w, answering);
}

}  // namespace nf::protocol
