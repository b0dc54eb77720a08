// The simulated turntable controller against docs/protocol.md §2: exact reply texts, the
// motion (closed-form ramps, reversal, STOP, HOME, POS), every error code, the fault and
// link knobs, and a randomised robustness run over mutated and random lines.
#include "devices/sim/turntable_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/constants.h"

namespace {

using nf::kDegToRad;
using nf::kRadToDeg;
using nf::devicesim::StepProfile;
using nf::devicesim::TurntableError;
using nf::devicesim::TurntableFault;
using nf::devicesim::TurntableModel;
using nf::devicesim::TurntableState;

constexpr double kStep = 1e-3;  // s, the step of the time-stepped tests

TurntableModel::Config configAt(double start_deg) {
    TurntableModel::Config c;
    c.start_angle = start_deg * kDegToRad;
    return c;
}

struct Stat {
    std::string state;
    double rate = 0.0;
    double angle = 0.0;
    std::string rateText, angleText, faults;
};

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    std::string t;
    while (in >> t) out.push_back(t);
    return out;
}

Stat stat(TurntableModel& m) {
    const std::string r = m.handleLine("STAT?");
    const auto f = split(r);
    EXPECT_EQ(f.size(), 5u) << r;
    Stat s;
    if (f.size() != 5) return s;
    EXPECT_EQ(f[0], "STAT");
    s.state = f[1];
    s.rateText = f[2];
    s.angleText = f[3];
    s.faults = f[4];
    s.rate = std::stod(f[2]);
    s.angle = std::stod(f[3]);
    return s;
}

double deg(double rad) { return rad * kRadToDeg; }

// ---- reply texts -----------------------------------------------------------------------

TEST(TurntableModel, QueriesAtPowerUp) {
    TurntableModel m;
    EXPECT_EQ(m.handleLine("ID?"), "ID NF-TT-1 sn 0001 fw 1.0 sim");
    EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 0.000 0");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 0 none");
}

TEST(TurntableModel, ConfiguredIdentity) {
    TurntableModel::Config c;
    c.identity = "ACME RT-200 sn 7 fw 2.1";
    TurntableModel m(c);
    EXPECT_EQ(m.handleLine("ID?"), "ID ACME RT-200 sn 7 fw 2.1");
    c.identity = "two\nlines";
    EXPECT_THROW(TurntableModel{c}, std::invalid_argument);
}

TEST(TurntableModel, EveryCommandReply) {
    TurntableModel m;
    EXPECT_EQ(m.handleLine("ACC 20"), "OK");
    EXPECT_EQ(m.handleLine("RATE 10"), "OK");
    EXPECT_EQ(m.handleLine("STAT?"), "STAT ACCEL 0.000 0.000 0");
    m.advance(10.0);  // 0.5 s ramp (2.5 deg) then 9.5 s at 10 deg/s
    EXPECT_EQ(m.handleLine("STAT?"), "STAT RUN 10.000 97.500 0");
    EXPECT_EQ(m.handleLine("STOP"), "OK");
    EXPECT_EQ(m.handleLine("STAT?"), "STAT DECEL 10.000 97.500 0");
    m.advance(1.0);  // 0.5 s braking (2.5 deg)
    EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 100.000 0");
    EXPECT_EQ(m.handleLine("POS 120.5"), "OK");
    EXPECT_EQ(m.handleLine("STAT?"), "STAT MOVING 0.000 100.000 0");
    m.advance(60.0);
    EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 120.500 0");
    EXPECT_EQ(m.handleLine("HOME"), "OK");
    EXPECT_EQ(m.handleLine("STAT?"), "STAT HOMING 0.000 120.500 0");
    m.advance(60.0);
    EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 0.000 0");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 0 none");
}

TEST(TurntableModel, NegativeRateFormatting) {
    TurntableModel m;
    EXPECT_EQ(m.handleLine("ACC 100"), "OK");
    EXPECT_EQ(m.handleLine("RATE -12.3456"), "OK");
    m.advance(1.0);
    const Stat s = stat(m);
    EXPECT_EQ(s.state, "RUN");
    EXPECT_EQ(s.rateText, "-12.346");
    EXPECT_GE(s.angle, 0.0);
    EXPECT_LT(s.angle, 360.0);
}

TEST(TurntableModel, LineHandling) {
    TurntableModel m;
    EXPECT_EQ(m.handleLine("STAT?\n"), "STAT IDLE 0.000 0.000 0");
    EXPECT_EQ(m.handleLine("STAT?\r\n"), "STAT IDLE 0.000 0.000 0");
    EXPECT_EQ(m.handleLine("  STAT?  \r"), "STAT IDLE 0.000 0.000 0");
    EXPECT_EQ(m.handleLine("\tRATE\t5\r"), "OK");
    EXPECT_EQ(m.handleLine("RATE   +5"), "OK");
    EXPECT_EQ(m.handleLine("RATE -.5"), "OK");
    EXPECT_EQ(m.handleLine("RATE 1e1"), "OK");
    EXPECT_EQ(m.handleLine("ACC 2.5E1"), "OK");
    EXPECT_EQ(m.handleLine("stat?"), "ERR 1 unknown command: stat?");
    EXPECT_EQ(m.handleLine("Rate 5"), "ERR 1 unknown command: Rate");
    EXPECT_EQ(m.handleLine("STAT ?"), "ERR 1 unknown command: STAT");
    EXPECT_EQ(m.handleLine(""), "ERR 1 unknown command: empty line");
    EXPECT_EQ(m.handleLine(" \t \r\n"), "ERR 1 unknown command: empty line");
    // 256 bytes is the longest line; the terminator does not count.
    std::string longest = "STAT?" + std::string(251, ' ');
    ASSERT_EQ(longest.size(), 256u);
    EXPECT_EQ(m.handleLine(longest + "\r\n").rfind("STAT ", 0), 0u);
    EXPECT_EQ(m.handleLine(longest + " "), "ERR 2 bad argument: line longer than 256 bytes");
    EXPECT_EQ(m.handleLine(std::string(10000, 'A')), "ERR 2 bad argument: line longer than 256 bytes");
}

TEST(TurntableModel, ErrorEchoIsSanitisedAndShort) {
    TurntableModel m;
    EXPECT_EQ(m.handleLine(std::string("F\x01O\xFF")), "ERR 1 unknown command: F?O?");
    EXPECT_EQ(m.handleLine("RATE " + std::string(40, '9') + "x"),
              "ERR 2 bad argument: " + std::string(32, '9') + "...");
}

// The controller speaks through the protocol library: every refusal is the library's parse
// of the line, formatted by the library, and both give the texts docs/protocol.md §2.1 states.
TEST(TurntableModel, RefusalsAreTheTextsOfTheProtocolDocument) {
    struct Case {
        std::string line, reply;
    };
    const std::vector<Case> cases = {
        {"", "ERR 1 unknown command: empty line"},
        {" \t\r", "ERR 1 unknown command: empty line"},
        {"rate 10", "ERR 1 unknown command: rate"},
        {std::string("F\x01O\xFF"), "ERR 1 unknown command: F?O?"},
        {std::string(40, 'A'), "ERR 1 unknown command: " + std::string(32, 'A') + "..."},
        {"RATE abc", "ERR 2 bad argument: abc"},
        {"RATE", "ERR 2 bad argument: missing value"},
        {"RATE 10 20", "ERR 2 bad argument: unexpected 20"},
        {"STOP now please", "ERR 2 bad argument: unexpected now"},
        {"RATE " + std::string(40, '9') + "x", "ERR 2 bad argument: " + std::string(32, '9') + "..."},
        {"ACC 0", "ERR 2 bad argument: acceleration 0 outside [0.001, 100000]"},
        {"POS 360", "ERR 2 bad argument: position 360 outside [0, 360)"},
        {"WDOG 3601", "ERR 2 bad argument: watchdog 3601 s outside [0, 3600]"},
        {std::string(300, 'A'), "ERR 2 bad argument: line longer than 256 bytes"},
    };
    for (const Case& c : cases) {
        TurntableModel m;
        EXPECT_EQ(m.handleLine(c.line), c.reply) << c.line;
        const nf::protocol::TurntableCommandParse p = nf::protocol::parseTurntableCommand(c.line);
        ASSERT_FALSE(p.ok()) << c.line;
        EXPECT_EQ(nf::protocol::formatErrorReply(p.error, p.errorText), c.reply) << c.line;
        EXPECT_EQ(m.handleLine("ERR?"), c.reply) << c.line;  // and it is the last error
    }
}

// ---- error codes -----------------------------------------------------------------------

TEST(TurntableModel, BadArguments) {
    TurntableModel m;
    EXPECT_EQ(m.handleLine("RATE abc"), "ERR 2 bad argument: abc");
    EXPECT_EQ(m.handleLine("RATE"), "ERR 2 bad argument: missing value");
    EXPECT_EQ(m.handleLine("RATE 10 20"), "ERR 2 bad argument: unexpected 20");
    EXPECT_EQ(m.handleLine("RATE nan"), "ERR 2 bad argument: nan");
    EXPECT_EQ(m.handleLine("RATE inf"), "ERR 2 bad argument: inf");
    EXPECT_EQ(m.handleLine("RATE -inf"), "ERR 2 bad argument: -inf");
    EXPECT_EQ(m.handleLine("RATE 1e999"), "ERR 2 bad argument: 1e999");
    EXPECT_EQ(m.handleLine("RATE 0x10"), "ERR 2 bad argument: 0x10");
    EXPECT_EQ(m.handleLine("RATE +-1"), "ERR 2 bad argument: +-1");
    EXPECT_EQ(m.handleLine("RATE 10deg"), "ERR 2 bad argument: 10deg");
    EXPECT_EQ(m.handleLine("RATE 60.001"), "ERR 2 bad argument: rate 60.001 exceeds the limit 60.000");
    EXPECT_EQ(m.handleLine("RATE -61"), "ERR 2 bad argument: rate -61 exceeds the limit 60.000");
    EXPECT_EQ(m.handleLine("RATE 60"), "OK");
    EXPECT_EQ(m.handleLine("RATE -60"), "OK");
    EXPECT_EQ(m.handleLine("ACC 0"), "ERR 2 bad argument: acceleration 0 outside [0.001, 100000]");
    EXPECT_EQ(m.handleLine("ACC -5"), "ERR 2 bad argument: acceleration -5 outside [0.001, 100000]");
    EXPECT_EQ(m.handleLine("ACC 1e6"), "ERR 2 bad argument: acceleration 1e+06 outside [0.001, 100000]");
    EXPECT_EQ(m.handleLine("ACC 0.001"), "OK");
    EXPECT_EQ(m.handleLine("ACC 100000"), "OK");
    EXPECT_EQ(m.handleLine("POS 360"), "ERR 2 bad argument: position 360 outside [0, 360)");
    EXPECT_EQ(m.handleLine("POS -1"), "ERR 2 bad argument: position -1 outside [0, 360)");
    EXPECT_EQ(m.handleLine("POS"), "ERR 2 bad argument: missing value");
    EXPECT_EQ(m.handleLine("POS 359.9999"), "OK");
    EXPECT_EQ(m.handleLine("ID? x"), "ERR 2 bad argument: unexpected x");
    EXPECT_EQ(m.handleLine("STOP now"), "ERR 2 bad argument: unexpected now");
    EXPECT_EQ(m.handleLine("HOME 0"), "ERR 2 bad argument: unexpected 0");
    EXPECT_EQ(m.handleLine("STAT? 1"), "ERR 2 bad argument: unexpected 1");
    EXPECT_EQ(m.handleLine("ERR? 1"), "ERR 2 bad argument: unexpected 1");
}

TEST(TurntableModel, RejectedCommandsChangeNothing) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("RATE 10"), "OK");
    m.advance(5.0);
    const double accel = m.acceleration();
    EXPECT_NE(m.handleLine("RATE 100"), "OK");
    EXPECT_NE(m.handleLine("ACC 0"), "OK");
    EXPECT_NE(m.handleLine("POS 400"), "OK");
    EXPECT_EQ(m.state(), TurntableState::Run);
    EXPECT_DOUBLE_EQ(m.commandedRate(), 10.0 * kDegToRad);
    EXPECT_EQ(m.acceleration(), accel);
}

TEST(TurntableModel, ErrQueryReportsLastErrorAndClearsIt) {
    TurntableModel m;
    EXPECT_EQ(m.handleLine("RATE abc"), "ERR 2 bad argument: abc");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 2 bad argument: abc");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 0 none");
    // A later success does not clear it; a later error replaces it.
    EXPECT_EQ(m.handleLine("FOO"), "ERR 1 unknown command: FOO");
    EXPECT_EQ(m.handleLine("RATE 1"), "OK");
    EXPECT_EQ(m.handleLine("STAT?").rfind("STAT ", 0), 0u);
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 1 unknown command: FOO");
    EXPECT_EQ(m.handleLine("FOO"), "ERR 1 unknown command: FOO");
    EXPECT_EQ(m.handleLine("POS 400"), "ERR 2 bad argument: position 400 outside [0, 360)");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 2 bad argument: position 400 outside [0, 360)");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 0 none");
    // Typed commands share the same error register.
    EXPECT_EQ(m.setRate(1e6).code, TurntableError::BadArgument);
    const auto last = m.takeLastError();
    EXPECT_EQ(last.code, TurntableError::BadArgument);
    EXPECT_EQ(m.takeLastError().code, TurntableError::None);
}

TEST(TurntableModel, RefusalKnob) {
    TurntableModel m;
    m.setRefuseCommands(true);
    EXPECT_TRUE(m.refusesCommands());
    const std::string refused = "ERR 3 not allowed in this state: remote control refused";
    EXPECT_EQ(m.handleLine("RATE 10"), refused);
    EXPECT_EQ(m.handleLine("STOP"), refused);
    EXPECT_EQ(m.handleLine("HOME"), refused);
    EXPECT_EQ(m.handleLine("POS 10"), refused);
    // Parameters and queries are still served; argument errors still come first.
    EXPECT_EQ(m.handleLine("ACC 5"), "OK");
    EXPECT_EQ(m.handleLine("RATE abc"), "ERR 2 bad argument: abc");
    EXPECT_EQ(m.handleLine("ID?").rfind("ID ", 0), 0u);
    EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 0.000 0");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 2 bad argument: abc");
    m.setRefuseCommands(false);
    EXPECT_EQ(m.handleLine("RATE 10"), "OK");
}

TEST(TurntableModel, DriveFaultCoastsDownAndStopAtRestClearsIt) {
    TurntableModel m;  // coast deceleration 5 deg/s^2
    ASSERT_EQ(m.handleLine("ACC 100"), "OK");
    ASSERT_EQ(m.handleLine("RATE 30"), "OK");
    m.advance(2.0);
    ASSERT_EQ(m.state(), TurntableState::Run);
    m.injectFault(TurntableFault::Drive);
    EXPECT_EQ(m.state(), TurntableState::Fault);
    EXPECT_EQ(m.faults(), 1u);
    Stat s = stat(m);
    EXPECT_EQ(s.state, "FAULT");
    EXPECT_EQ(s.rateText, "30.000");
    EXPECT_EQ(s.faults, "1");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 4 drive fault");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 0 none");

    // Coasting: the rate falls at the coast deceleration, not at the (much larger) ACC.
    for (int i = 0; i < 2000; ++i) m.advance(kStep);
    EXPECT_NEAR(deg(m.trueRate()), 30.0 - 5.0 * 2.0, 1e-9);
    EXPECT_EQ(m.handleLine("RATE 10"), "ERR 4 drive fault");
    EXPECT_EQ(m.handleLine("HOME"), "ERR 4 drive fault");
    EXPECT_EQ(m.handleLine("POS 10"), "ERR 4 drive fault");
    EXPECT_EQ(m.handleLine("STOP"), "ERR 3 not allowed in this state: coasting down");
    EXPECT_EQ(m.handleLine("ACC 20"), "OK");
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 3 not allowed in this state: coasting down");

    m.advance(10.0);
    s = stat(m);
    EXPECT_EQ(s.state, "FAULT");
    EXPECT_EQ(s.rateText, "0.000");
    EXPECT_EQ(m.trueRate(), 0.0);
    EXPECT_EQ(s.faults, "1");
    EXPECT_EQ(m.handleLine("STOP"), "OK");
    s = stat(m);
    EXPECT_EQ(s.state, "IDLE");
    EXPECT_EQ(s.faults, "0");
    EXPECT_EQ(m.handleLine("RATE 10"), "OK");
    m.advance(5.0);
    EXPECT_EQ(m.state(), TurntableState::Run);
}

TEST(TurntableModel, FaultDuringMoveAndAtRest) {
    TurntableModel m(configAt(100.0));
    ASSERT_EQ(m.handleLine("HOME"), "OK");
    m.advance(2.0);
    ASSERT_EQ(m.state(), TurntableState::Homing);
    m.injectFault(TurntableFault::Drive);
    m.advance(60.0);
    EXPECT_EQ(m.state(), TurntableState::Fault);
    EXPECT_EQ(m.trueRate(), 0.0);
    EXPECT_GT(deg(m.trueAngle()), 1.0);  // stopped wherever the coast ended, not on the index
    EXPECT_EQ(m.handleLine("STOP"), "OK");
    EXPECT_EQ(m.state(), TurntableState::Idle);

    m.injectFault(TurntableFault::Drive);  // at rest: STOP clears at once
    EXPECT_EQ(m.state(), TurntableState::Fault);
    EXPECT_EQ(m.handleLine("STOP"), "OK");
    EXPECT_EQ(m.state(), TurntableState::Idle);
}

TEST(TurntableModel, OverSpeedAndEncoderFaults) {
    {
        TurntableModel m;
        ASSERT_EQ(m.handleLine("RATE 40"), "OK");
        m.advance(10.0);
        m.setMaxRate(30.0 * kDegToRad);  // the over-speed monitor trips at the new limit
        EXPECT_EQ(m.state(), TurntableState::Fault);
        EXPECT_EQ(stat(m).faults, "2");
        EXPECT_EQ(m.handleLine("RATE 10"), "ERR 5 over-speed");
        EXPECT_EQ(m.handleLine("ERR?"), "ERR 5 over-speed");
        m.advance(20.0);
        EXPECT_EQ(m.handleLine("STOP"), "OK");
        EXPECT_EQ(m.handleLine("RATE 31"), "ERR 2 bad argument: rate 31 exceeds the limit 30.000");
        EXPECT_EQ(m.handleLine("RATE 30"), "OK");
    }
    {
        TurntableModel m;
        ASSERT_EQ(m.handleLine("RATE 20"), "OK");  // still ramping: the planned speed counts
        m.setMaxRate(10.0 * kDegToRad);
        EXPECT_EQ(m.state(), TurntableState::Fault);
    }
    {
        TurntableModel m;
        m.setMaxRate(10.0 * kDegToRad);  // at rest: no trip
        EXPECT_EQ(m.state(), TurntableState::Idle);
        EXPECT_THROW(m.setMaxRate(0.0), std::invalid_argument);
        EXPECT_THROW(m.setMaxRate(std::nan("")), std::invalid_argument);
    }
    {
        TurntableModel m;
        m.injectFault(TurntableFault::Encoder);
        EXPECT_EQ(stat(m).faults, "4");
        EXPECT_EQ(m.handleLine("POS 10"), "ERR 6 encoder fault");
        m.injectFault(TurntableFault::Drive);
        EXPECT_EQ(stat(m).faults, "5");
        EXPECT_EQ(m.handleLine("POS 10"), "ERR 4 drive fault");  // the lowest code wins
        m.injectFault(TurntableFault::OverSpeed);
        EXPECT_EQ(stat(m).faults, "7");
        EXPECT_EQ(m.handleLine("ERR?"), "ERR 5 over-speed");
        EXPECT_EQ(m.handleLine("STOP"), "OK");
        EXPECT_EQ(stat(m).faults, "0");
    }
}

TEST(TurntableModel, ReplyDelayAndStallKnobs) {
    TurntableModel m;
    EXPECT_EQ(m.replyDelay(), 0.0);
    EXPECT_FALSE(m.stalled());
    m.setReplyDelay(0.3);
    EXPECT_DOUBLE_EQ(m.replyDelay(), 0.3);
    m.setReplyDelay(-1.0);
    EXPECT_EQ(m.replyDelay(), 0.0);
    m.setStalled(true);
    EXPECT_TRUE(m.stalled());
    // The model still executes and answers; withholding the reply is the transport's job.
    EXPECT_EQ(m.handleLine("RATE 5"), "OK");
    EXPECT_EQ(m.state(), TurntableState::Accel);
    m.setStalled(false);
    EXPECT_FALSE(m.stalled());
}

// ---- motion ----------------------------------------------------------------------------

TEST(TurntableModel, RampFollowsClosedFormThenRuns) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("ACC 20"), "OK");
    ASSERT_EQ(m.handleLine("RATE 10"), "OK");
    const double a = 20.0, w = 10.0, tr = 0.5;
    double reachedRun = -1.0;
    for (int i = 1; i <= 5000; ++i) {
        m.advance(kStep);
        const double t = i * kStep;
        const double expected = t < tr ? a * t * t / 2.0 : a * tr * tr / 2.0 + w * (t - tr);
        ASSERT_NEAR(deg(m.unwrappedAngle()), expected, 1e-9) << "t=" << t;
        ASSERT_NEAR(deg(m.trueRate()), std::min(a * t, w), 1e-9) << "t=" << t;
        if (reachedRun < 0.0 && m.state() == TurntableState::Run) reachedRun = t;
        if (t < tr - kStep) {
            ASSERT_EQ(m.state(), TurntableState::Accel);
        }
    }
    EXPECT_NEAR(reachedRun, tr, kStep * 1.01);
    // After the ramp: exactly 10 deg/s.
    const double before = deg(m.unwrappedAngle());
    m.advance(3.0);
    EXPECT_NEAR(deg(m.unwrappedAngle()) - before, 30.0, 1e-9);
    EXPECT_EQ(stat(m).rateText, "10.000");
}

TEST(TurntableModel, TrajectoryDoesNotDependOnStepSize) {
    auto run = [](double dt) {
        TurntableModel m(configAt(17.0));
        EXPECT_EQ(m.handleLine("ACC 7"), "OK");
        EXPECT_EQ(m.handleLine("RATE -25"), "OK");
        for (double t = 0.0; t < 11.0; t += dt) m.advance(dt);
        EXPECT_EQ(m.handleLine("POS 200"), "OK");
        for (double t = 0.0; t < 40.0; t += dt) m.advance(dt);
        return m.unwrappedAngle();
    };
    // Step totals differ by rounding only, and both runs end at rest on the same target.
    EXPECT_NEAR(run(1e-3), run(0.37), 1e-9);
}

TEST(TurntableModel, ReversalPassesZeroWithinAccelerationLimit) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("ACC 20"), "OK");
    ASSERT_EQ(m.handleLine("RATE 10"), "OK");
    m.advance(2.0);
    ASSERT_EQ(m.state(), TurntableState::Run);
    ASSERT_EQ(m.handleLine("RATE -10"), "OK");
    const double limit = 20.0 * kDegToRad;
    double prev = m.trueRate();
    bool sawPositive = false, sawNegative = false, sawDecel = false, sawAccelAfterZero = false;
    for (int i = 0; i < 2000; ++i) {
        const StepProfile p = m.stepProfile(kStep);
        for (std::size_t k = 0; k < p.count; ++k) ASSERT_LE(std::abs(p.segments[k].accel), limit * (1 + 1e-12));
        m.advance(kStep);
        const double w = m.trueRate();
        ASSERT_LE(std::abs(w - prev), limit * kStep * (1 + 1e-9)) << "step " << i;
        prev = w;
        if (w > 0.0) sawPositive = true;
        if (w < 0.0) sawNegative = true;
        if (w > 0.0 && m.state() == TurntableState::Decel) sawDecel = true;
        if (w < 0.0 && m.state() == TurntableState::Accel) sawAccelAfterZero = true;
    }
    EXPECT_TRUE(sawPositive && sawNegative);
    EXPECT_TRUE(sawDecel);
    EXPECT_TRUE(sawAccelAfterZero);
    EXPECT_EQ(m.state(), TurntableState::Run);
    EXPECT_EQ(stat(m).rateText, "-10.000");
    // The reversal is symmetric: 1 s of ramp from +10 to -10 comes back to its start angle.
    TurntableModel ref;
    ASSERT_EQ(ref.handleLine("ACC 20"), "OK");
    ASSERT_EQ(ref.handleLine("RATE 10"), "OK");
    ref.advance(2.0);
    ASSERT_EQ(ref.handleLine("RATE -10"), "OK");
    const double start = ref.unwrappedAngle();
    ref.advance(1.0);
    EXPECT_NEAR(ref.unwrappedAngle(), start, 1e-12);
}

TEST(TurntableModel, StopReachesIdleWithClosedFormBrakingDistance) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("ACC 4"), "OK");
    ASSERT_EQ(m.handleLine("RATE -20"), "OK");
    m.advance(10.0);
    ASSERT_EQ(m.state(), TurntableState::Run);
    const double start = deg(m.unwrappedAngle());
    ASSERT_EQ(m.handleLine("STOP"), "OK");
    EXPECT_EQ(m.commandedRate(), 0.0);
    int steps = 0;
    while (m.state() == TurntableState::Decel && steps < 100000) {
        m.advance(kStep);
        ++steps;
    }
    EXPECT_EQ(m.state(), TurntableState::Idle);
    EXPECT_NEAR(steps * kStep, 5.0, kStep * 1.01);
    EXPECT_EQ(m.trueRate(), 0.0);
    EXPECT_NEAR(deg(m.unwrappedAngle()) - start, -20.0 * 20.0 / (2.0 * 4.0), 1e-9);
    // RATE 0 behaves like STOP; at rest it is IDLE at once.
    EXPECT_EQ(m.handleLine("RATE 0"), "OK");
    EXPECT_EQ(m.state(), TurntableState::Idle);
}

// Drives a HOME/POS to completion, checking that the table never turns against the direction
// it started the move in and never passes the target. Returns the final unwrapped angle, deg.
struct MoveTrace {
    double finalAngle = 0.0;
    double maxOvershoot = 0.0;  // deg past the target in the direction of travel
    bool reversed = false;
    bool finished = false;
    std::vector<std::string> states;
};

MoveTrace runMove(TurntableModel& m, double target_unwrapped_deg, double dir) {
    MoveTrace tr;
    for (int i = 0; i < 2000000; ++i) {
        const std::string s(nf::devicesim::turntableStateName(m.state()));
        if (tr.states.empty() || tr.states.back() != s) tr.states.push_back(s);
        if (m.state() == TurntableState::Idle) {
            tr.finished = true;
            break;
        }
        m.advance(kStep);
        if (m.trueRate() * dir < 0.0) tr.reversed = true;
        tr.maxOvershoot = std::max(tr.maxOvershoot, dir * (deg(m.unwrappedAngle()) - target_unwrapped_deg));
    }
    tr.finalAngle = deg(m.unwrappedAngle());
    return tr;
}

double stepTravelDeg(const TurntableModel& m) { return deg(m.maxRate()) * kStep; }

TEST(TurntableModel, HomeFromRestGoesTheShortWay) {
    for (double start : {30.0, 300.0, 179.0, 181.0, 0.5, 359.5}) {
        TurntableModel m(configAt(start));
        ASSERT_EQ(m.handleLine("HOME"), "OK");
        EXPECT_EQ(m.state(), TurntableState::Homing);
        const double target = start < 180.0 ? 0.0 : 360.0;
        const MoveTrace tr = runMove(m, target, start < 180.0 ? -1.0 : 1.0);
        ASSERT_TRUE(tr.finished) << start;
        EXPECT_FALSE(tr.reversed) << start;
        EXPECT_NEAR(tr.finalAngle, target, 1e-3) << start;
        EXPECT_LE(tr.maxOvershoot, stepTravelDeg(m)) << start;
        EXPECT_LE(tr.maxOvershoot, 1e-9) << start;
        const Stat s = stat(m);
        EXPECT_EQ(s.state, "IDLE");
        EXPECT_EQ(s.angleText, "0.000") << start;
        EXPECT_EQ(s.rateText, "0.000");
    }
}

TEST(TurntableModel, HomeWhileTurningKeepsTheDirection) {
    for (double rate : {10.0, -10.0, 60.0, -60.0, 0.3}) {
        TurntableModel m(configAt(100.0));
        ASSERT_EQ(m.handleLine("ACC 50"), "OK");
        ASSERT_EQ(m.handleLine("RATE " + std::to_string(rate)), "OK");
        m.advance(3.0);
        const double here = deg(m.unwrappedAngle());
        const double dir = rate > 0 ? 1.0 : -1.0;
        ASSERT_EQ(m.handleLine("HOME"), "OK");
        const double target = dir > 0 ? 360.0 * std::ceil(here / 360.0) : 360.0 * std::floor(here / 360.0);
        const MoveTrace tr = runMove(m, target, dir);
        ASSERT_TRUE(tr.finished) << rate;
        EXPECT_FALSE(tr.reversed) << rate;
        EXPECT_NEAR(tr.finalAngle, target, 1e-3) << rate;
        EXPECT_LE(tr.maxOvershoot, 1e-9) << rate;
        EXPECT_EQ(stat(m).angleText, "0.000");
        EXPECT_EQ(tr.states.front(), "HOMING");
        EXPECT_EQ(tr.states.back(), "IDLE");
    }
}

TEST(TurntableModel, HomeTooFastToStopAtTheNextIndexTakesALaterOne) {
    TurntableModel m(configAt(350.0));
    ASSERT_EQ(m.handleLine("ACC 1000"), "OK");
    ASSERT_EQ(m.handleLine("RATE 60"), "OK");
    m.advance(0.1);  // at 60 deg/s, about 6 deg before the index
    ASSERT_EQ(m.state(), TurntableState::Run);
    ASSERT_EQ(m.handleLine("ACC 1"), "OK");  // braking now takes 1800 deg = 5 turns
    const double here = deg(m.unwrappedAngle());
    ASSERT_LT(here, 360.0);
    ASSERT_EQ(m.handleLine("HOME"), "OK");
    const double braking = 60.0 * 60.0 / 2.0;
    const double target = 360.0 * std::ceil((here + braking) / 360.0);
    const MoveTrace tr = runMove(m, target, 1.0);
    ASSERT_TRUE(tr.finished);
    EXPECT_FALSE(tr.reversed);
    EXPECT_NEAR(tr.finalAngle, target, 1e-3);
    EXPECT_LE(tr.maxOvershoot, 1e-9);
}

TEST(TurntableModel, PosTakesTheShortWayAndStopsOnTheAngle) {
    {
        TurntableModel m(configAt(350.0));
        ASSERT_EQ(m.handleLine("POS 90"), "OK");
        EXPECT_EQ(m.state(), TurntableState::Moving);
        const MoveTrace tr = runMove(m, 450.0, 1.0);  // via 0: +100 deg, not -260
        ASSERT_TRUE(tr.finished);
        EXPECT_FALSE(tr.reversed);
        EXPECT_LE(tr.maxOvershoot, 1e-9);
        EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 90.000 0");
        EXPECT_NEAR(deg(m.trueAngle()), 90.0, 1e-9);
    }
    {
        TurntableModel m(configAt(10.0));
        ASSERT_EQ(m.handleLine("POS 350"), "OK");
        const MoveTrace tr = runMove(m, -10.0, -1.0);
        ASSERT_TRUE(tr.finished);
        EXPECT_FALSE(tr.reversed);
        EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 350.000 0");
    }
    {
        TurntableModel m(configAt(90.0));  // exactly half a turn: the positive way
        ASSERT_EQ(m.handleLine("POS 270"), "OK");
        m.advance(0.5);
        EXPECT_GT(m.trueRate(), 0.0);
        m.advance(100.0);
        EXPECT_EQ(m.handleLine("STAT?"), "STAT IDLE 0.000 270.000 0");
    }
    {
        TurntableModel m(configAt(42.0));  // already there
        ASSERT_EQ(m.handleLine("POS 42"), "OK");
        EXPECT_EQ(m.state(), TurntableState::Idle);
    }
}

TEST(TurntableModel, MoveProfileIsTrapezoidalAtTheMoveRate) {
    // Default move rate 20 deg/s, ACC 10: 2 s up (20 deg), cruise, 2 s down (20 deg).
    TurntableModel m;
    ASSERT_EQ(m.handleLine("POS 100"), "OK");
    double peak = 0.0;
    int steps = 0;
    while (m.state() == TurntableState::Moving) {
        m.advance(kStep);
        peak = std::max(peak, deg(m.trueRate()));
        ++steps;
    }
    EXPECT_NEAR(peak, 20.0, 1e-9);
    EXPECT_NEAR(steps * kStep, 2.0 + 60.0 / 20.0 + 2.0, kStep * 1.01);
    EXPECT_NEAR(deg(m.trueAngle()), 100.0, 1e-9);
}

TEST(TurntableModel, CommandsDuringAMoveReplaceIt) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("POS 180"), "OK");
    m.advance(3.0);
    ASSERT_EQ(m.handleLine("ACC 2"), "OK");  // re-planned under the new limit, same target
    m.advance(1000.0);
    EXPECT_EQ(m.state(), TurntableState::Idle);
    EXPECT_NEAR(deg(m.trueAngle()), 180.0, 1e-9);

    ASSERT_EQ(m.handleLine("HOME"), "OK");
    m.advance(1.0);
    ASSERT_EQ(m.handleLine("POS 90"), "OK");
    m.advance(1000.0);
    EXPECT_NEAR(deg(m.trueAngle()), 90.0, 1e-9);

    ASSERT_EQ(m.handleLine("POS 300"), "OK");
    m.advance(1.0);
    ASSERT_EQ(m.handleLine("RATE 5"), "OK");
    m.advance(100.0);
    EXPECT_EQ(m.state(), TurntableState::Run);
    ASSERT_EQ(m.handleLine("HOME"), "OK");
    m.advance(1.0);
    ASSERT_EQ(m.handleLine("STOP"), "OK");
    EXPECT_EQ(m.state(), TurntableState::Decel);
    m.advance(100.0);
    EXPECT_EQ(m.state(), TurntableState::Idle);
}

TEST(TurntableModel, StatAngleAlwaysInRange) {
    // Just below 0 rounds to 360.000 with three decimals; it must read 0.000.
    TurntableModel edge(configAt(-1e-10));
    EXPECT_EQ(edge.handleLine("STAT?"), "STAT IDLE 0.000 0.000 0");
    TurntableModel edge2(configAt(359.99999));
    EXPECT_EQ(edge2.handleLine("STAT?"), "STAT IDLE 0.000 0.000 0");

    TurntableModel m;
    ASSERT_EQ(m.handleLine("ACC 1000"), "OK");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> rate(-60.0, 60.0), dt(0.0, 3.0);
    for (int i = 0; i < 3000; ++i) {
        if (i % 50 == 0) {
            ASSERT_EQ(m.handleLine("RATE " + std::to_string(rate(rng))), "OK");
        }
        m.advance(dt(rng));
        const Stat s = stat(m);
        ASSERT_GE(s.angle, 0.0) << s.angleText;
        ASSERT_LT(s.angle, 360.0) << s.angleText;
        ASSERT_GE(m.trueAngle(), 0.0);
        ASSERT_LT(m.trueAngle(), nf::kTwoPi);
    }
}

// ---- step profile for the gyro simulation ---------------------------------------------

TEST(TurntableModel, StepProfileDescribesTheStepExactly) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("ACC 20"), "OK");
    ASSERT_EQ(m.handleLine("RATE 10"), "OK");
    m.advance(0.4);
    // 0.2 s step straddling the end of the ramp at 0.5 s: 0.1 s ramp, then 0.1 s constant.
    const StepProfile p = m.stepProfile(0.2);
    ASSERT_EQ(p.count, 2u);
    EXPECT_FALSE(p.constantAcceleration);
    EXPECT_NEAR(deg(p.rateStart), 8.0, 1e-12);
    EXPECT_NEAR(deg(p.rateEnd), 10.0, 1e-12);
    EXPECT_NEAR(p.segments[0].duration, 0.1, 1e-12);
    EXPECT_NEAR(deg(p.segments[0].accel), 20.0, 1e-12);
    EXPECT_EQ(p.segments[1].accel, 0.0);
    EXPECT_NEAR(deg(p.rateAt(0.05)), 9.0, 1e-12);
    EXPECT_NEAR(deg(p.rateAt(0.15)), 10.0, 1e-12);
    EXPECT_NEAR(deg(p.angleAt(0.1)), 0.9, 1e-12);
    EXPECT_NEAR(p.angleAt(0.2), p.angleIncrement, 1e-15);
    const double before = m.unwrappedAngle();
    EXPECT_EQ(p.angleStart, before);
    EXPECT_EQ(m.unwrappedAngle(), before);  // peeking changes nothing
    m.advance(0.2);
    EXPECT_NEAR(m.unwrappedAngle() - before, p.angleIncrement, 1e-14);
    EXPECT_NEAR(m.trueRate(), p.rateEnd, 1e-15);

    const StepProfile q = m.stepProfile(kStep);
    EXPECT_TRUE(q.constantAcceleration);
    EXPECT_EQ(q.count, 1u);
    EXPECT_EQ(q.rateStart, q.rateEnd);

    const StepProfile none = m.stepProfile(0.0);
    EXPECT_EQ(none.count, 0u);
    EXPECT_EQ(none.angleIncrement, 0.0);
}

TEST(TurntableModel, StepProfileCoversAWholeMove) {
    TurntableModel m(configAt(200.0));
    ASSERT_EQ(m.handleLine("HOME"), "OK");
    const StepProfile p = m.stepProfile(100.0);
    ASSERT_EQ(p.count, 4u);  // up, cruise, down, rest
    EXPECT_NEAR(deg(p.angleIncrement), 160.0, 1e-9);
    EXPECT_EQ(p.rateEnd, 0.0);
    double total = 0.0;
    for (std::size_t i = 0; i < p.count; ++i) total += p.segments[i].duration;
    EXPECT_NEAR(total, 100.0, 1e-9);
    m.advance(100.0);
    EXPECT_EQ(stat(m).angleText, "0.000");
}

TEST(TurntableModel, TypedApiIsSi) {
    TurntableModel m;
    EXPECT_TRUE(m.setAcceleration(0.5).ok());
    EXPECT_EQ(m.acceleration(), 0.5);
    EXPECT_TRUE(m.setRate(0.1).ok());
    m.advance(1.0);
    EXPECT_EQ(m.trueRate(), 0.1);
    EXPECT_EQ(m.state(), TurntableState::Run);
    EXPECT_EQ(m.moveTo(nf::kTwoPi).code, TurntableError::BadArgument);
    EXPECT_EQ(m.moveTo(-0.1).code, TurntableError::BadArgument);
    EXPECT_TRUE(m.moveTo(1.0).ok());
    m.advance(100.0);
    EXPECT_NEAR(m.trueAngle(), 1.0, 1e-12);
    EXPECT_TRUE(m.home().ok());
    m.advance(100.0);
    EXPECT_EQ(m.trueAngle(), 0.0);
    EXPECT_TRUE(m.stop().ok());
    EXPECT_EQ(m.setRate(std::nan("")).code, TurntableError::BadArgument);
    EXPECT_EQ(m.setAcceleration(0.0).code, TurntableError::BadArgument);
    EXPECT_NEAR(m.time(), 201.0, 1e-12);
    EXPECT_EQ(nf::devicesim::turntableStateName(TurntableState::Homing), "HOMING");
}

// ---- robustness ------------------------------------------------------------------------

bool isDecimal3(const std::string& s, bool allowSign) {
    std::size_t i = 0;
    if (allowSign && i < s.size() && s[i] == '-') ++i;
    const std::size_t digits0 = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == digits0 || i >= s.size() || s[i] != '.') return false;
    ++i;
    const std::size_t frac0 = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i == s.size() && i - frac0 == 3;
}

// One of OK, ID <text>, STAT <state> <rate> <angle> <hex>, ERR <int> <text>: printable
// ASCII on a single line.
::testing::AssertionResult wellFormed(const std::string& r) {
    for (char c : r)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F)
            return ::testing::AssertionFailure() << "non-printable byte in reply";
    if (r == "OK") return ::testing::AssertionSuccess();
    if (r.rfind("ID ", 0) == 0 && r.size() > 3) return ::testing::AssertionSuccess();
    if (r.rfind("STAT ", 0) == 0) {
        const auto f = split(r);
        static const std::vector<std::string> states = {"IDLE", "ACCEL", "RUN", "DECEL", "HOMING", "MOVING", "FAULT"};
        if (f.size() != 5 || std::find(states.begin(), states.end(), f[1]) == states.end() || !isDecimal3(f[2], true) ||
            !isDecimal3(f[3], false) || f[4].empty() || f[4].find_first_not_of("0123456789ABCDEF") != std::string::npos)
            return ::testing::AssertionFailure() << "bad STAT: " << r;
        const double angle = std::stod(f[3]);
        if (!(angle >= 0.0 && angle < 360.0)) return ::testing::AssertionFailure() << "angle: " << r;
        return ::testing::AssertionSuccess();
    }
    if (r.rfind("ERR ", 0) == 0) {
        std::size_t i = 4;
        while (i < r.size() && std::isdigit(static_cast<unsigned char>(r[i]))) ++i;
        if (i == 4 || i + 1 >= r.size() || r[i] != ' ') return ::testing::AssertionFailure() << "bad ERR: " << r;
        const int code = std::stoi(r.substr(4, i - 4));
        if (code < 0 || code > 6) return ::testing::AssertionFailure() << "bad code: " << r;
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "unknown reply: " << r;
}

TEST(TurntableModel, RandomLinesAlwaysGetOneWellFormedReply) {
    TurntableModel m;
    std::mt19937_64 rng(20240601);
    auto uniform = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    const std::vector<std::string> valid = {"ID?",  "RATE 10", "RATE -5.5", "ACC 20",      "ACC 0.5",
                                            "STOP", "HOME",    "POS 90",    "POS 359.999", "STAT?",
                                            "ERR?", "RATE 60", "RATE -60",  "POS 0",       "ACC 10000"};
    const std::vector<std::string> numbers = {"0",
                                              "-0",
                                              "1e308",
                                              "-1e308",
                                              "1e-320",
                                              "nan",
                                              "inf",
                                              "1e",
                                              ".",
                                              "-",
                                              "+",
                                              "5.",
                                              ".5",
                                              "360",
                                              "359.9999999999999",
                                              "60.0000000001",
                                              "00000000000000000000000000001",
                                              "1,5",
                                              "0x1p3"};
    int counts[4] = {0, 0, 0, 0};  // OK, ID, STAT, ERR
    constexpr int kLines = 100000;
    for (int n = 0; n < kLines; ++n) {
        std::string line;
        const int kind = uniform(0, 9);
        if (kind < 3) {  // random bytes, including NUL, CR, LF and high bytes
            const int len = uniform(0, kind == 0 ? 300 : 24);
            for (int i = 0; i < len; ++i) line.push_back(static_cast<char>(uniform(0, 255)));
        } else {
            line = valid[static_cast<std::size_t>(uniform(0, static_cast<int>(valid.size()) - 1))];
            const int mutations = uniform(0, 3);
            for (int k = 0; k < mutations; ++k) {
                const auto pos = static_cast<std::size_t>(uniform(0, static_cast<int>(line.size())));
                switch (uniform(0, 7)) {
                case 0: line.insert(pos, 1, static_cast<char>(uniform(0, 255))); break;
                case 1:
                    if (pos < line.size()) line.erase(pos, 1);
                    break;
                case 2:
                    if (pos < line.size()) line[pos] = static_cast<char>(uniform(32, 126));
                    break;
                case 3:
                    if (pos < line.size()) line[pos] = static_cast<char>(std::tolower(line[pos]));
                    break;
                case 4:
                    line = line.substr(0, line.find(' ')) + " " +
                           numbers[static_cast<std::size_t>(uniform(0, static_cast<int>(numbers.size()) - 1))];
                    break;
                case 5: line.insert(pos, std::string(static_cast<std::size_t>(uniform(1, 300)), ' ')); break;
                case 6: line += uniform(0, 1) ? "\r" : "\r\n"; break;
                default: line = " \t" + line + " \t"; break;
                }
            }
        }
        const std::string reply = m.handleLine(line);
        ASSERT_TRUE(wellFormed(reply)) << "line #" << n;
        if (reply == "OK") ++counts[0];
        else if (reply.rfind("ID ", 0) == 0) ++counts[1];
        else if (reply.rfind("STAT ", 0) == 0) ++counts[2];
        else ++counts[3];

        m.advance(std::uniform_real_distribution<double>(0.0, 0.5)(rng));
        ASSERT_TRUE(std::isfinite(m.unwrappedAngle()));
        ASSERT_LE(std::abs(m.trueRate()), m.maxRate() * (1.0 + 1e-9));
        if (n % 5000 == 2500) m.injectFault(TurntableFault::Drive);
        if (n % 7000 == 0) m.setRefuseCommands(!m.refusesCommands());
    }
    for (int c : counts)
        EXPECT_GT(c, 100) << "OK/ID/STAT/ERR " << counts[0] << "/" << counts[1] << "/" << counts[2] << "/" << counts[3];
}

}  // namespace

// ---- watchdog (docs/protocol.md §2.3) ---------------------------------------------------

namespace {

// Run the model for `seconds` of both simulated and wall time, hearing nothing.
void silence(TurntableModel& m, double seconds) {
    for (double t = 0; t < seconds; t += 0.01) {
        m.advance(0.01);
        m.hearNothingFor(0.01);
    }
}

}  // namespace

TEST(TurntableModel, WatchdogIsOffAtPowerUpAndTakesItsRange) {
    TurntableModel m;
    EXPECT_EQ(m.watchdog(), 0.0);
    EXPECT_EQ(m.handleLine("RATE 10"), "OK");
    silence(m, 20.0);  // disarmed: the table keeps turning however long the silence
    EXPECT_EQ(stat(m).state, "RUN");
    EXPECT_EQ(m.handleLine("WDOG 2.5"), "OK");
    EXPECT_EQ(m.watchdog(), 2.5);
    EXPECT_EQ(m.handleLine("WDOG -1").rfind("ERR 2 bad argument", 0), 0u);
    EXPECT_EQ(m.handleLine("WDOG 3601").rfind("ERR 2 bad argument", 0), 0u);
    EXPECT_EQ(m.handleLine("WDOG").rfind("ERR 2 bad argument: missing value", 0), 0u);
    EXPECT_EQ(m.watchdog(), 2.5);  // refused values change nothing
    EXPECT_EQ(m.handleLine("WDOG 0"), "OK");
    EXPECT_EQ(m.watchdog(), 0.0);
}

TEST(TurntableModel, WatchdogStopsTheTableAfterTheSilenceAndLatchesErr7) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("WDOG 2"), "OK");
    ASSERT_EQ(m.handleLine("RATE 10"), "OK");
    // Fed every second, it never trips.
    for (int i = 0; i < 10; ++i) {
        silence(m, 1.0);
        m.handleLine("STAT?");
        ASSERT_EQ(m.commandedRate(), 10.0 * kDegToRad) << i;
    }
    EXPECT_FALSE(m.watchdogTripped());
    silence(m, 1.9);
    EXPECT_EQ(m.commandedRate(), 10.0 * kDegToRad);
    silence(m, 0.2);  // 2.1 s without a command
    EXPECT_TRUE(m.watchdogTripped());
    EXPECT_EQ(m.commandedRate(), 0.0);
    silence(m, 5.0);  // decelerates at the ACC limit like STOP
    EXPECT_TRUE(m.atRest());
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 7 watchdog stop: no command for 2 s");
    EXPECT_EQ(stat(m).state, "IDLE");
    // Any line re-arms it; a trip at rest changes nothing and latches nothing.
    silence(m, 3.0);
    EXPECT_TRUE(m.watchdogTripped());
    EXPECT_EQ(m.handleLine("ERR?"), "ERR 0 none");
}

TEST(TurntableModel, WatchdogCountsOnlyTheWallClockItIsGiven) {
    TurntableModel m;
    ASSERT_EQ(m.handleLine("WDOG 1"), "OK");
    ASSERT_EQ(m.handleLine("RATE 10"), "OK");
    m.advance(100.0);  // accelerated simulated time is not silence
    m.hearNothingFor(0.5);
    EXPECT_EQ(m.commandedRate(), 10.0 * kDegToRad);
    m.hearNothingFor(0.6);
    EXPECT_EQ(m.commandedRate(), 0.0);
}
