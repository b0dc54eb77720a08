// Simulated turntable controller: the motion of the table and the ASCII protocol of
// docs/protocol.md §2, shared by the simulated backend and the pty emulator. Plain C++20, no Qt.
//
// Motion is planned, not stepped: every command turns into a short list of phases of constant
// acceleration computed in closed form when the command arrives, and advance() only moves
// along that plan. Stepping with any dt therefore gives the same trajectory, a ramp is exact
// (angle = a*t^2/2), HOME and POS stop exactly on the target, and the acquisition-board
// simulation can integrate the gyro input over a step from the same phases (stepProfile()).
//
// Units: SI everywhere in the typed API (rad, rad/s, rad/s^2, s). Degrees exist only in
// handleLine(), the protocol edge, and in the human-readable error texts that go on the wire.
//
// Choices the protocol document now states (docs/protocol.md §2.1; the line syntax and its
// texts live in devices/protocol/turntable_line.*):
//  * Commands are case-sensitive upper case; anything else is ERR 1. Surrounding spaces, tabs
//    and a trailing "\r" are ignored; tokens are separated by runs of spaces or tabs.
//  * A line longer than 256 bytes (terminator excluded) is ERR 2 before it is parsed; an empty
//    line is ERR 1, so every line gets exactly one reply.
//  * Checks run in the order: unknown command (1), syntax and range of the argument (2),
//    remote refusal knob (3), latched fault (4/5/6 = the lowest active fault), state (3).
//  * ERR? reports the last error and clears it; successful commands do not clear it.
//    A fault, when it trips, also becomes the last error.
//  * In FAULT the table coasts down (drive disabled). RATE/HOME/POS get the fault's code;
//    STOP while still turning gets ERR 3; STOP at rest clears all faults (state IDLE). ACC and
//    the queries are accepted in every state.
//  * Any motion command replaces the current one (no queueing); outside FAULT, STOP = RATE 0.
//  * STAT: rate and angle with 3 decimals ("-0.000" prints as "0.000", an angle that rounds
//    to 360.000 prints as 0.000), faults in upper-case hex without prefix (drive 1,
//    over-speed 2, encoder 4).
//  * States: ACCEL while |rate| grows, DECEL while it shrinks (a reversal shows DECEL then
//    ACCEL), RUN at a non-zero commanded rate, IDLE at rest, HOMING/MOVING until the table
//    rests on the target.
//  * HOME/POS target: at rest the shortest way (exactly half a turn: positive direction);
//    when turning, the first occurrence of the target in the direction of travel that can
//    be reached without overshoot. Moves cruise at max(move rate, current speed), at most the
//    rate limit. ACC during a move re-plans it from the current state by the same rule.
//  * Lowering the rate limit below the current (or planned) speed trips the over-speed fault.
//  * Watchdog (WDOG <s>, off at power-up): armed, a controller that hears no command line for
//    <s> seconds stops the table by itself, as STOP would, and ERR? then reports ERR 7. The
//    silence is counted on the controller's own clock, the wall clock: a host that dies stops
//    the table after the same real time whether or not the simulation is accelerated.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/constants.h"
#include "devices/protocol/turntable_line.h"

namespace nf::devicesim {

// The wire's states and error codes (docs/protocol.md §2), shared with the protocol library.
using protocol::TurntableError;
using protocol::TurntableState;
using protocol::turntableStateName;

/// Faults that latch and put the controller in FAULT. The values are the protocol error codes.
enum class TurntableFault : int { Drive = 4, OverSpeed = 5, Encoder = 6 };

/// Bit of a fault in the STAT fault word: drive 0x1, over-speed 0x2, encoder 0x4.
constexpr std::uint32_t turntableFaultBit(TurntableFault f) {
    return 1u << (static_cast<int>(f) - static_cast<int>(TurntableFault::Drive));
}

/// Outcome of a command: code None with empty text on success.
struct [[nodiscard]] TurntableResult {
    TurntableError code = TurntableError::None;
    std::string text;  ///< the protocol text, e.g. "bad argument: abc"
    bool ok() const { return code == TurntableError::None; }
};

/// Motion over one step, for integrating the gyro input: piecewise-constant acceleration.
struct MotionSegment {
    double duration = 0.0;  ///< s
    double rate0 = 0.0;     ///< rad/s at the start of the segment
    double accel = 0.0;     ///< rad/s^2, constant over the segment
};

struct StepProfile {
    /// A step crosses at most every finite phase of a plan (3) plus the resting/running tail.
    static constexpr std::size_t kMaxSegments = 4;

    double dt = 0.0;
    double angleStart = 0.0;           ///< unwrapped (cumulative) true angle at the start, rad
    double rateStart = 0.0;            ///< rad/s
    double rateEnd = 0.0;              ///< rad/s
    double angleIncrement = 0.0;       ///< rad over the step (summed per segment, not differenced)
    bool constantAcceleration = true;  ///< a single segment: rate is linear in time over the step
    std::array<MotionSegment, kMaxSegments> segments{};
    std::size_t count = 0;

    /// Rate at time tau in [0, dt] after the start of the step.
    double rateAt(double tau) const;
    /// Angle increment from the start of the step to tau in [0, dt], rad.
    double angleAt(double tau) const;
};

class TurntableModel {
public:
    struct Config {
        std::string identity = "NF-TT-1 sn 0001 fw 1.0 sim";
        double max_rate = 60.0 * kDegToRad;      ///< rad/s (60 deg/s)
        double acceleration = 10.0 * kDegToRad;  ///< rad/s^2 (10 deg/s^2)
        double move_rate = 20.0 * kDegToRad;     ///< cruise rad/s of HOME/POS started from rest
        double coast_decel = 5.0 * kDegToRad;    ///< rad/s^2 while the drive is off (friction)
        double start_angle = 0.0;                ///< rad
    };

    /// Highest rate limit the model accepts, rad/s (~57 000 deg/s): keeps every plan finite.
    /// (The ACC range and the line length are the protocol's: devices/protocol/turntable_line.h.)
    static constexpr double kMaxRateLimit = 1000.0;

    TurntableModel();
    /// Throws std::invalid_argument for rates or decelerations that are not finite and > 0, a
    /// rate limit above kMaxRateLimit, an acceleration outside the ACC range, or an identity
    /// that is empty or not printable ASCII.
    explicit TurntableModel(Config config);

    // ---- protocol edge -------------------------------------------------------------------
    /// Execute one command line (with or without its "\n" / "\r\n") and return the single reply
    /// line, without terminator (the caller appends "\r\n"). Never throws for any input bytes.
    /// Lines are parsed and replies formatted by the protocol library (protocol::
    /// parseTurntableCommand, format*Reply), so the texts are those of docs/protocol.md §2.
    std::string handleLine(std::string_view line);

    // ---- typed commands (SI) -------------------------------------------------------------
    TurntableResult setRate(double rad_per_s);
    TurntableResult setAcceleration(double rad_per_s2);
    TurntableResult stop();
    TurntableResult home();
    TurntableResult moveTo(double rad);
    /// The protocol's ERR?: the last error, then cleared.
    TurntableResult takeLastError();
    /// Arm (seconds > 0) or disarm (0) the watchdog; refused outside [0, kMaxWatchdogSeconds].
    TurntableResult setWatchdog(double seconds);
    double watchdog() const { return watchdog_s_; }
    const std::string& identity() const { return cfg_.identity; }

    // ---- time ----------------------------------------------------------------------------
    /// Move the simulation forward by dt_s >= 0 (negative or non-finite values are ignored).
    void advance(double dt_s);
    /// The motion advance(dt_s) would perform, without performing it.
    StepProfile stepProfile(double dt_s) const;
    double time() const { return time_; }
    /// Wall-clock time passed with no command line heard (handleLine() resets it). When it
    /// reaches the armed watchdog time, the table is stopped and ERR 7 latched, once per silence.
    void hearNothingFor(double wall_s);
    /// A command was heard (a line, or a Modbus request): the host is alive, the silence ends.
    void hearCommand();
    /// The watchdog stopped the table during the current silence.
    bool watchdogTripped() const { return watchdogTripped_; }

    // ---- state ---------------------------------------------------------------------------
    TurntableState state() const;
    double trueAngle() const;                            ///< rad in [0, 2*pi)
    double unwrappedAngle() const;                       ///< rad, cumulative from the start (encoder count sense)
    double trueRate() const;                             ///< rad/s
    double commandedRate() const { return commanded_; }  ///< rad/s of the last RATE (0 after STOP)
    double acceleration() const { return accel_; }       ///< rad/s^2
    double maxRate() const { return maxRate_; }          ///< rad/s
    std::uint32_t faults() const { return faults_; }     ///< STAT fault word
    bool atRest() const { return trueRate() == 0.0; }

    // ---- fault knobs ---------------------------------------------------------------------
    /// Latch a fault: the drive lets go, the table coasts down at the coast deceleration.
    void injectFault(TurntableFault fault);
    /// Answer ERR 3 to RATE, STOP, HOME and POS (a controller switched to local control).
    void setRefuseCommands(bool refuse) { refuse_ = refuse; }
    bool refusesCommands() const { return refuse_; }
    /// The model always answers at once; the backend or emulator holds the reply back by
    /// replyDelay() seconds, or withholds it entirely while stalled().
    void setReplyDelay(double seconds) { replyDelay_ = seconds > 0.0 ? seconds : 0.0; }
    double replyDelay() const { return replyDelay_; }
    void setStalled(bool stalled) { stalled_ = stalled; }
    bool stalled() const { return stalled_; }
    /// Rate limit for RATE and moves. Throws std::invalid_argument unless in (0, kMaxRateLimit].
    /// A limit below the current or planned speed trips the over-speed fault.
    void setMaxRate(double rad_per_s);

private:
    enum class Mode { Rate, Home, Move, Coast };

    // One phase of constant acceleration; its start angle and rate are stored so that
    // positions inside it come from the closed form instead of accumulated increments.
    struct Phase {
        double duration = 0.0;  // s; infinite for the last phase of every plan
        double accel = 0.0;
        double rate0 = 0.0;
        double angle0 = 0.0;  // unwrapped
    };
    static constexpr std::size_t kMaxPhases = StepProfile::kMaxSegments;

    struct Cursor {
        std::size_t index = 0;
        double elapsed = 0.0;       // s into plan_[index]
        double compensation = 0.0;  // Kahan term of elapsed: long RUN phases stay exact
    };
    template <class Visit>
    Cursor walk(double dt, Visit&& visit) const;

    void startPlan(double angle, double rate);
    void addPhase(double duration, double accel);
    void endPlanAt(double angle, double rate);
    void planRamp(double target_rate, double accel_limit);
    void planMove(double target_angle_rad, Mode mode);
    double planPeakSpeed() const;
    void tripFault(TurntableFault fault);
    TurntableResult fail(TurntableError code, std::string text);
    TurntableResult motionAllowed() const;

    Config cfg_;
    double maxRate_ = 0.0;
    double accel_ = 0.0;
    double commanded_ = 0.0;
    Mode mode_ = Mode::Rate;
    double moveTarget_ = 0.0;  // wrapped rad, target of HOME (0) or POS

    std::array<Phase, kMaxPhases> plan_{};
    std::size_t planSize_ = 0;
    Cursor cursor_{};
    double time_ = 0.0;
    double timeCompensation_ = 0.0;

    std::uint32_t faults_ = 0;
    TurntableError lastCode_ = TurntableError::None;
    std::string lastText_;
    bool refuse_ = false;
    bool stalled_ = false;
    double replyDelay_ = 0.0;
    double watchdog_s_ = 0.0;  // 0: disarmed
    double silence_s_ = 0.0;
    bool watchdogTripped_ = false;
};

}  // namespace nf::devicesim
