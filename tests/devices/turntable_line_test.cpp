#include "devices/protocol/turntable_line.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/random.h"

namespace {

using namespace nf::protocol;
using Kind = TurntableCommandKind;
using Reply = TurntableReplyKind;

constexpr std::array<Kind, 8> kAllCommands = {Kind::Identify, Kind::SetRate, Kind::SetAcceleration, Kind::Stop,
                                              Kind::Home,     Kind::MoveTo,  Kind::QueryStatus,     Kind::QueryError};
constexpr std::array<Kind, 5> kOkCommands = {Kind::SetRate, Kind::SetAcceleration, Kind::Stop, Kind::Home,
                                             Kind::MoveTo};
constexpr std::array<TurntableState, 7> kAllStates = {
    TurntableState::Idle,   TurntableState::Accel,  TurntableState::Run,  TurntableState::Decel,
    TurntableState::Homing, TurntableState::Moving, TurntableState::Fault};

bool printableAscii(std::string_view s) {
    for (char c : s)
        if (c < 0x20 || c > 0x7E) return false;
    return true;
}

TurntableCommand command(Kind kind, double value = 0.0) { return TurntableCommand{kind, value}; }

}  // namespace

// ---- commands ----------------------------------------------------------------------------

TEST(TurntableCommands, FormatOfEachCommand) {
    EXPECT_EQ(formatTurntableCommand(command(Kind::Identify)), "ID?");
    EXPECT_EQ(formatTurntableCommand(command(Kind::SetRate, 10.0)), "RATE 10.000");
    EXPECT_EQ(formatTurntableCommand(command(Kind::SetRate, -5.5)), "RATE -5.500");
    EXPECT_EQ(formatTurntableCommand(command(Kind::SetAcceleration, 2.25)), "ACC 2.250");
    EXPECT_EQ(formatTurntableCommand(command(Kind::Stop)), "STOP");
    EXPECT_EQ(formatTurntableCommand(command(Kind::Home)), "HOME");
    EXPECT_EQ(formatTurntableCommand(command(Kind::MoveTo, 123.4564)), "POS 123.456");
    EXPECT_EQ(formatTurntableCommand(command(Kind::QueryStatus)), "STAT?");
    EXPECT_EQ(formatTurntableCommand(command(Kind::QueryError)), "ERR?");
}

TEST(TurntableCommands, FormattedNumbersStayInRangeAndUnsigned) {
    EXPECT_EQ(formatTurntableCommand(command(Kind::MoveTo, 359.9996)), "POS 0.000");  // not 360.000
    EXPECT_EQ(formatTurntableCommand(command(Kind::MoveTo, -10.0)), "POS 350.000");
    EXPECT_EQ(formatTurntableCommand(command(Kind::MoveTo, 720.5)), "POS 0.500");
    EXPECT_EQ(formatTurntableCommand(command(Kind::MoveTo, -1e-12)), "POS 0.000");
    EXPECT_EQ(formatTurntableCommand(command(Kind::SetRate, -0.0001)), "RATE 0.000");
    EXPECT_EQ(formatTurntableCommand(command(Kind::SetRate, 0.0005)),
              "RATE 0.001");  // 0.0005 is a little above in binary
}

TEST(TurntableCommands, EachCommandFormatsAndParsesBack) {
    const std::vector<TurntableCommand> commands = {command(Kind::Identify),
                                                    command(Kind::SetRate, 10.0),
                                                    command(Kind::SetRate, -60.125),
                                                    command(Kind::SetRate, 0.0),
                                                    command(Kind::SetAcceleration, 5.0),
                                                    command(Kind::Stop),
                                                    command(Kind::Home),
                                                    command(Kind::MoveTo, 0.0),
                                                    command(Kind::MoveTo, 359.999),
                                                    command(Kind::QueryStatus),
                                                    command(Kind::QueryError)};
    for (const TurntableCommand& c : commands) {
        const std::string line = formatTurntableCommand(c) + std::string(kCommandTerminator);
        const TurntableCommandParse p = parseTurntableCommand(line);
        ASSERT_TRUE(p.ok()) << line << p.errorText;
        EXPECT_EQ(*p.command, c) << line;
    }
}

TEST(TurntableCommands, LineEndingsBlanksAndNumberSpellingsAreTolerated) {
    for (const char* line : {"RATE 10", "RATE 10\n", "RATE 10\r\n", "  RATE \t 10  \r\n", "RATE +10", "RATE 1e1",
                             "RATE 10.000", "RATE 010"}) {
        const TurntableCommandParse p = parseTurntableCommand(line);
        ASSERT_TRUE(p.ok()) << line;
        EXPECT_EQ(p.command->value, 10.0) << line;
    }
    EXPECT_TRUE(parseTurntableCommand("  STAT?\r").ok());
}

TEST(TurntableCommands, BadInputGetsTheRightError) {
    struct Case {
        std::string line;
        TurntableError code;
        std::string text;
    };
    const std::vector<Case> cases = {
        {"FOO", TurntableError::UnknownCommand, "unknown command: FOO"},
        {"rate 10", TurntableError::UnknownCommand, "unknown command: rate"},
        {"", TurntableError::UnknownCommand, "unknown command: empty line"},
        {" \t\r\n", TurntableError::UnknownCommand, "unknown command: empty line"},
        {"R\xC3\x84TE 1", TurntableError::UnknownCommand, "unknown command: R??TE"},
        {std::string("ID?\0", 4), TurntableError::UnknownCommand, "unknown command: ID??"},
        {"RATE abc", TurntableError::BadArgument, "bad argument: abc"},
        {"RATE", TurntableError::BadArgument, "bad argument: missing value"},
        {"RATE inf", TurntableError::BadArgument, "bad argument: inf"},
        {"RATE -nan", TurntableError::BadArgument, "bad argument: -nan"},
        {"RATE 1e400", TurntableError::BadArgument, "bad argument: 1e400"},
        {"RATE 1,5", TurntableError::BadArgument, "bad argument: 1,5"},  // C locale only
        {"RATE 1 2", TurntableError::BadArgument, "bad argument: unexpected 2"},
        {"RATE ++1", TurntableError::BadArgument, "bad argument: ++1"},
        {"ACC 0", TurntableError::BadArgument, "bad argument: acceleration 0 outside [0.001, 100000]"},
        {"ACC -2", TurntableError::BadArgument, "bad argument: acceleration -2 outside [0.001, 100000]"},
        {"POS 360", TurntableError::BadArgument, "bad argument: position 360 outside [0, 360)"},
        {"POS -0.5", TurntableError::BadArgument, "bad argument: position -0.5 outside [0, 360)"},
        {"STOP 5", TurntableError::BadArgument, "bad argument: unexpected 5"},
        {"HOME now please", TurntableError::BadArgument, "bad argument: unexpected now"},
        {"RATE \x7F", TurntableError::BadArgument, "bad argument: ?"},
        // The rest of docs/protocol.md §2.1: the ACC and WDOG ranges, the echo cut at 32 characters.
        {"ACC 1e6", TurntableError::BadArgument, "bad argument: acceleration 1e+06 outside [0.001, 100000]"},
        {"ACC 0.0009", TurntableError::BadArgument, "bad argument: acceleration 0.0009 outside [0.001, 100000]"},
        {"WDOG 3601", TurntableError::BadArgument, "bad argument: watchdog 3601 s outside [0, 3600]"},
        {"WDOG -1", TurntableError::BadArgument, "bad argument: watchdog -1 s outside [0, 3600]"},
        {"RATE abc def", TurntableError::BadArgument, "bad argument: abc"},  // the value is judged first
        {"\rSTAT? x\r", TurntableError::BadArgument, "bad argument: unexpected x"},
        {std::string(40, 'Q'), TurntableError::UnknownCommand, "unknown command: " + std::string(32, 'Q') + "..."},
        {std::string(32, 'Q'), TurntableError::UnknownCommand, "unknown command: " + std::string(32, 'Q')},
    };
    for (const Case& c : cases) {
        const TurntableCommandParse p = parseTurntableCommand(c.line);
        ASSERT_FALSE(p.ok()) << c.line;
        EXPECT_EQ(p.error, c.code) << c.line;
        EXPECT_EQ(p.errorText, c.text) << c.line;
    }
    // The protocol's own example.
    const TurntableCommandParse p = parseTurntableCommand("RATE abc");
    EXPECT_EQ(formatErrorReply(p.error, p.errorText), "ERR 2 bad argument: abc");
    EXPECT_EQ(formatErrorReply(parseTurntableCommand("X").error, parseTurntableCommand("X").errorText),
              "ERR 1 unknown command: X");
}

TEST(TurntableCommands, OverlongLinesAreRefusedWhole) {
    const std::string atLimit = "RATE " + std::string(kMaxLineBytes - 7, ' ') + "10";
    ASSERT_EQ(atLimit.size(), kMaxLineBytes);
    EXPECT_TRUE(parseTurntableCommand(atLimit + "\r\n").ok());
    const TurntableCommandParse p = parseTurntableCommand(atLimit + "0");
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error, TurntableError::BadArgument);
    EXPECT_EQ(p.errorText, "bad argument: line longer than 256 bytes");
    EXPECT_FALSE(parseTurntableCommand(std::string(100000, 'A')).ok());
}

// ---- replies -----------------------------------------------------------------------------

TEST(TurntableReplies, FormatOfEachReply) {
    EXPECT_EQ(formatOkReply(), "OK");
    EXPECT_EQ(formatIdentityReply("NF-TT-1 sn 0001 fw 1.0"), "ID NF-TT-1 sn 0001 fw 1.0");
    EXPECT_EQ(formatStatusReply({TurntableState::Run, 10.0, 123.456, 0}), "STAT RUN 10.000 123.456 0");
    EXPECT_EQ(formatStatusReply({TurntableState::Fault, -0.0001, 359.9999, 0x1A}), "STAT FAULT 0.000 0.000 1A");
    EXPECT_EQ(formatStatusReply({TurntableState::Decel, -3.25, 0.0, 0xFFFFFFFFu}), "STAT DECEL -3.250 0.000 FFFFFFFF");
    EXPECT_EQ(formatErrorReply(0, "none"), "ERR 0 none");
    EXPECT_EQ(formatErrorReply(TurntableError::NotAllowed, "not allowed in this state"),
              "ERR 3 not allowed in this state");
    EXPECT_EQ(formatErrorReply(5, ""), "ERR 5");
}

TEST(TurntableReplies, StateNamesRoundTrip) {
    for (TurntableState s : kAllStates) {
        const auto back = parseTurntableState(turntableStateName(s));
        ASSERT_TRUE(back.has_value());
        EXPECT_EQ(*back, s);
    }
    EXPECT_FALSE(parseTurntableState("run").has_value());
    EXPECT_FALSE(parseTurntableState("").has_value());
}

TEST(TurntableReplies, EveryReplyKindParses) {
    for (Kind k : kOkCommands) {
        const TurntableReply r = parseTurntableReply("OK\r\n", k);
        EXPECT_EQ(r.kind, Reply::Ok) << static_cast<int>(k);
        const TurntableReply e = parseTurntableReply("ERR 3 not allowed in this state\r\n", k);
        EXPECT_EQ(e.kind, Reply::Error);
        EXPECT_EQ(e.errorCode, 3);
        EXPECT_EQ(e.errorText, "not allowed in this state");
    }
    TurntableReply r = parseTurntableReply("ID NF-TT-1 sn 0001 fw 1.0\r\n", Kind::Identify);
    EXPECT_EQ(r.kind, Reply::Identity);
    EXPECT_EQ(r.identity, "NF-TT-1 sn 0001 fw 1.0");

    r = parseTurntableReply("STAT RUN 10.000 123.456 0\r\n", Kind::QueryStatus);
    ASSERT_EQ(r.kind, Reply::Status);
    EXPECT_EQ(r.status, (TurntableStatus{TurntableState::Run, 10.0, 123.456, 0}));

    r = parseTurntableReply("ERR 0 none\r\n", Kind::QueryError);
    EXPECT_EQ(r.kind, Reply::LastError);
    EXPECT_EQ(r.errorCode, 0);
    EXPECT_EQ(r.errorText, "none");
    r = parseTurntableReply("ERR 6 encoder fault\r\n", Kind::QueryError);
    EXPECT_EQ(r.kind, Reply::LastError);
    EXPECT_EQ(r.errorCode, 6);

    r = parseTurntableReply("ERR 4 drive fault", Kind::QueryStatus);  // a query can be refused too
    EXPECT_EQ(r.kind, Reply::Error);
    EXPECT_EQ(r.errorCode, 4);
    r = parseTurntableReply("ERR 9", Kind::Home);  // a code this host does not know is still an error
    EXPECT_EQ(r.kind, Reply::Error);
    EXPECT_EQ(r.errorCode, 9);
    EXPECT_EQ(r.errorText, "");
}

TEST(TurntableReplies, RepliesSurviveBlanksAndLineEndings) {
    EXPECT_EQ(parseTurntableReply("  OK \t\r\n", Kind::Stop).kind, Reply::Ok);
    EXPECT_EQ(parseTurntableReply("OK\r", Kind::Stop).kind, Reply::Ok);
    EXPECT_EQ(parseTurntableReply("OK\n", Kind::Stop).kind, Reply::Ok);
    const TurntableReply r = parseTurntableReply("STAT   HOMING\t-1.5  0.25   0x1a  \r\n", Kind::QueryStatus);
    ASSERT_EQ(r.kind, Reply::Status);
    EXPECT_EQ(r.status, (TurntableStatus{TurntableState::Homing, -1.5, 0.25, 0x1A}));
    const TurntableReply e = parseTurntableReply("ERR  2   bad argument:  abc ", Kind::SetRate);
    EXPECT_EQ(e.kind, Reply::Error);
    EXPECT_EQ(e.errorText, "bad argument:  abc");  // inner spacing of a text is kept
}

TEST(TurntableReplies, UnexpectedRepliesAreFlaggedUnknown) {
    struct Case {
        std::string line;
        Kind answering;
    };
    const std::vector<Case> cases = {
        {"OK", Kind::Identify},
        {"OK", Kind::QueryStatus},
        {"OK", Kind::QueryError},
        {"OK extra", Kind::SetRate},
        {"ok", Kind::SetRate},
        {"ID NF-TT-1", Kind::SetRate},
        {"STAT RUN 10.000 123.456 0", Kind::SetRate},
        {"STAT RUN 10.000 123.456 0", Kind::Identify},
        {"ERR", Kind::SetRate},
        {"ERR x text", Kind::SetRate},
        {"ERR -1 text", Kind::SetRate},
        {"ERR 0 none", Kind::SetRate},  // "no error" is no answer to a command
        {"ERR 99999999999 x", Kind::QueryError},
        {"STAT RUN 10.000 123.456", Kind::QueryStatus},
        {"STAT RUN 10.000 123.456 0 7", Kind::QueryStatus},
        {"STAT SPIN 10.000 123.456 0", Kind::QueryStatus},
        {"STAT RUN abc 123.456 0", Kind::QueryStatus},
        {"STAT RUN nan 123.456 0", Kind::QueryStatus},
        {"STAT RUN 10 inf 0", Kind::QueryStatus},
        {"STAT RUN 10 20 xyz", Kind::QueryStatus},
        {"STAT RUN 10 20 -1", Kind::QueryStatus},
        {"STAT RUN 10 20 100000000", Kind::QueryStatus},  // more than 32 fault bits
        {"", Kind::Stop},
        {"   ", Kind::Stop},
        {"hello", Kind::Home},
        {"OK\xC3\xA9", Kind::Stop},
        {std::string("OK\0", 3), Kind::Stop},
        {"O\x1BK", Kind::Stop},
        {std::string(300, 'K'), Kind::Stop},
    };
    for (const Case& c : cases) {
        const TurntableReply r = parseTurntableReply(c.line, c.answering);
        EXPECT_EQ(r.kind, Reply::Unknown) << c.line;
        EXPECT_FALSE(r.problem.empty()) << c.line;
        EXPECT_TRUE(printableAscii(r.problem)) << r.problem;
        EXPECT_LE(r.problem.size(), 200u) << r.problem;
    }
    EXPECT_EQ(parseTurntableReply("OK", Kind::Identify).problem, "unexpected reply to ID?: \"OK\"");
    EXPECT_EQ(parseTurntableReply("OK\xC3\xA9", Kind::Stop).problem, "non-ASCII byte 0xC3 in reply: \"OK\\xC3\\xA9\"");
}

TEST(TurntableReplies, StatusRoundTripsForEveryState) {
    nf::Random rng(4);
    for (int i = 0; i < 2000; ++i) {
        const TurntableStatus s{kAllStates[i % kAllStates.size()], std::round((rng.uniform() - 0.5) * 1.2e5) / 1000.0,
                                std::floor(rng.uniform() * 360000.0) / 1000.0, static_cast<std::uint32_t>(rng.next())};
        const TurntableReply r = parseTurntableReply(formatStatusReply(s), Kind::QueryStatus);
        ASSERT_EQ(r.kind, Reply::Status) << formatStatusReply(s);
        EXPECT_EQ(r.status.state, s.state);
        EXPECT_NEAR(r.status.rateDegPerS, s.rateDegPerS, 1e-9);
        EXPECT_NEAR(r.status.angleDeg, s.angleDeg, 1e-9);
        EXPECT_EQ(r.status.faults, s.faults);
    }
}

TEST(TurntableReplies, FormattedTextsCannotBreakTheLine) {
    const std::string id = formatIdentityReply("evil\r\nOK");
    EXPECT_EQ(id, "ID evil\\x0D\\x0AOK");
    const TurntableReply r = parseTurntableReply(id, Kind::Identify);
    EXPECT_EQ(r.kind, Reply::Identity);
    EXPECT_EQ(r.identity, "evil\\x0D\\x0AOK");

    const std::string err = formatErrorReply(2, std::string(1000, '\x01'));
    EXPECT_LE(err.size(), kMaxLineBytes);
    EXPECT_TRUE(printableAscii(err));
    EXPECT_EQ(err.substr(err.size() - 3), "...");
    EXPECT_EQ(parseTurntableReply(err, Kind::SetRate).kind, Reply::Error);
    EXPECT_LE(formatIdentityReply(std::string(1000, 'x')).size(), kMaxLineBytes);
}

// ---- line syntax -------------------------------------------------------------------------

TEST(LineSyntax, PrintableTextEscapesAndCuts) {
    EXPECT_EQ(printableText("abc"), "abc");
    EXPECT_EQ(printableText(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(printableText("\xFF"), "\\xFF");
    EXPECT_EQ(printableText("abcdefgh", 8), "abcdefgh");  // fits exactly: no ellipsis
    EXPECT_EQ(printableText("abcdefghi", 8), "abcde...");
    EXPECT_EQ(printableText("ab\x01\x02", 9), "ab\\x01...");  // an escape is never split
    EXPECT_EQ(printableText("ab\x01\x02", 8), "ab...");
    EXPECT_EQ(printableText("abcdef", 2), "");  // too narrow even for the ellipsis
}

TEST(LineSyntax, EchoTextIsPrintableAndCutAt32Characters) {
    // docs/protocol.md §2.1: "Echoed text is printable ASCII (others become ?), cut at 32 characters."
    EXPECT_EQ(echoText("FOO"), "FOO");
    EXPECT_EQ(echoText(std::string("F\x01O\xFF", 4)), "F?O?");
    EXPECT_EQ(echoText(std::string("a\0b", 3)), "a?b");
    EXPECT_EQ(echoText("\t\x7F"), "??");
    EXPECT_EQ(echoText(std::string(32, 'x')), std::string(32, 'x'));  // fits: no ellipsis
    EXPECT_EQ(echoText(std::string(33, 'x')), std::string(32, 'x') + "...");
    EXPECT_EQ(echoText(std::string(10000, '\xC3')), std::string(32, '?') + "...");
    EXPECT_EQ(echoText(""), "");
}

TEST(LineSyntax, NumbersAreFiniteCLocaleDecimals) {
    EXPECT_EQ(parseFiniteNumber("1.5"), 1.5);
    EXPECT_EQ(parseFiniteNumber("-1e-3"), -1e-3);
    EXPECT_EQ(parseFiniteNumber("+7"), 7.0);
    EXPECT_EQ(parseFiniteNumber(".5"), 0.5);
    for (const char* bad : {"", "+", "-", "1.5x", " 1", "1 ", "inf", "-inf", "nan", "infinity", "1e309", "0x10", "1,5",
                            "+-1", "--1", "e5"})
        EXPECT_FALSE(parseFiniteNumber(bad).has_value()) << bad;
}

TEST(LineSyntax, SplitterDeliversLinesWhateverTheChunks) {
    const std::string stream = "OK\r\nSTAT RUN 1.000 2.000 0\r\n\r\nID x\n" + std::string(600, 'Z') + "\r\nOK\r\npart";
    for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{64}, stream.size()}) {
        LineSplitter splitter;
        std::vector<std::string> lines;
        for (std::size_t at = 0; at < stream.size(); at += chunk)
            splitter.feed(std::string_view(stream).substr(at, chunk),
                          [&](std::string_view l) { lines.emplace_back(l); });
        ASSERT_EQ(lines.size(), 6u) << chunk;
        EXPECT_EQ(lines[0], "OK");
        EXPECT_EQ(lines[1], "STAT RUN 1.000 2.000 0");
        EXPECT_EQ(lines[2], "");
        EXPECT_EQ(lines[3], "ID x");
        EXPECT_EQ(lines[4].size(), kMaxLineBytes + 1);  // cut, so that it is refused
        EXPECT_EQ(parseTurntableReply(lines[4], Kind::Stop).kind, Reply::Unknown);
        EXPECT_FALSE(parseTurntableCommand(lines[4]).ok());
        EXPECT_EQ(lines[5], "OK");  // the line after the over-long one is intact
        EXPECT_EQ(splitter.pending(), 4u);
    }
}

// ---- randomised --------------------------------------------------------------------------

namespace {

std::string randomLine(nf::Random& rng) {
    static const std::vector<std::string> vocabulary = {
        "ID?",      "RATE", "ACC",   "STOP", "HOME", "POS",   "STAT?", "ERR?",     "OK",
        "ID",       "STAT", "ERR",   "RUN",  "IDLE", "FAULT", "0",     "10",       "-5.5",
        "359.9999", "360",  "1e999", "nan",  "inf",  "+",     "-",     "0x1A",     "FFFFFFFF",
        ".",        "e",    "\r",    "\n",   "\t",   " ",     "  ",    "\xC3\xA9", std::string(1, '\0')};
    std::string line;
    const std::size_t target = rng.next() % 8 == 0 ? rng.next() % 400 : rng.next() % 40;
    while (line.size() < target) {
        switch (rng.next() % 4) {
        case 0: line += static_cast<char>(rng.next()); break;
        case 1: line += ' '; break;
        default: line += vocabulary[rng.next() % vocabulary.size()]; break;
        }
    }
    return line;
}

}  // namespace

TEST(TurntableRandomised, GarbageLinesNeverCrashAndAlwaysGetAnAnswer) {
    nf::Random rng(2718);
    constexpr int kLines = 150000;
    LineSplitter splitter;
    std::size_t parsedOk = 0;
    std::size_t splitLines = 0;
    for (int i = 0; i < kLines; ++i) {
        const std::string line = randomLine(rng);

        const TurntableCommandParse p = parseTurntableCommand(line);
        if (p.ok()) {
            ++parsedOk;
            // Canonical form: formatting is a fixed point after one round.
            const std::string canonical = formatTurntableCommand(*p.command);
            const TurntableCommandParse again = parseTurntableCommand(canonical);
            ASSERT_TRUE(again.ok()) << canonical;
            ASSERT_EQ(formatTurntableCommand(*again.command), canonical);
        } else {
            ASSERT_TRUE(p.error == TurntableError::UnknownCommand || p.error == TurntableError::BadArgument);
            ASSERT_TRUE(printableAscii(p.errorText)) << p.errorText;
            const std::string reply = formatErrorReply(p.error, p.errorText);
            ASSERT_LE(reply.size(), kMaxLineBytes);
            const TurntableReply back = parseTurntableReply(reply, Kind::SetRate);
            ASSERT_EQ(back.kind, Reply::Error) << reply;
            ASSERT_EQ(back.errorCode, static_cast<int>(p.error));
        }

        for (Kind k : kAllCommands) {
            const TurntableReply r = parseTurntableReply(line, k);
            if (r.kind == Reply::Unknown) {
                ASSERT_FALSE(r.problem.empty());
                ASSERT_TRUE(printableAscii(r.problem));
            } else if (r.kind == Reply::Status) {
                const TurntableReply again = parseTurntableReply(formatStatusReply(r.status), k);
                ASSERT_EQ(again.kind, Reply::Status);
            } else if (r.kind == Reply::Error || r.kind == Reply::LastError) {
                ASSERT_GE(r.errorCode, 0);
            }
        }

        splitter.feed(line, [&](std::string_view l) {
            ++splitLines;
            ASSERT_LE(l.size(), kMaxLineBytes + 1);
        });
        ASSERT_LE(splitter.pending(), kMaxLineBytes + 1);
    }
    EXPECT_GT(parsedOk, 100u);  // the generator does reach valid commands
    EXPECT_GT(splitLines, 1000u);
}
