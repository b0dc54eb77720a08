#include "devices/sim/turntable_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/units.h"

namespace nf::devicesim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative slack on limit comparisons, so that a limit given in degrees and converted the
// same way as the command is never refused by rounding.
constexpr double kLimitSlack = 1e-12;
// A target closer than this (rad, ~2e-4 arcsec) counts as reached; also the tolerance of the
// "can we still stop before it" test, so that rounding never sends HOME round a full turn.
constexpr double kAngleTolerance = 1e-9;

constexpr double kMinAccel = protocol::kMinAccelerationDeg * kDegToRad;
constexpr double kMaxAccel = protocol::kMaxAccelerationDeg * kDegToRad;

double signOf(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

std::string_view faultText(TurntableFault f) {
    switch (f) {
    case TurntableFault::Drive: return "drive fault";
    case TurntableFault::OverSpeed: return "over-speed";
    case TurntableFault::Encoder: return "encoder fault";
    }
    return "fault";
}

}  // namespace

// ---- StepProfile -----------------------------------------------------------------------

double StepProfile::rateAt(double tau) const {
    double t = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const MotionSegment& s = segments[i];
        if (tau <= t + s.duration || i + 1 == count) {
            const double e = std::clamp(tau - t, 0.0, s.duration);
            return s.rate0 + s.accel * e;
        }
        t += s.duration;
    }
    return rateStart;
}

double StepProfile::angleAt(double tau) const {
    double t = 0.0;
    double angle = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const MotionSegment& s = segments[i];
        const bool last = tau <= t + s.duration || i + 1 == count;
        const double e = last ? std::clamp(tau - t, 0.0, s.duration) : s.duration;
        angle += s.rate0 * e + 0.5 * s.accel * e * e;
        if (last) break;
        t += s.duration;
    }
    return angle;
}

// ---- construction ----------------------------------------------------------------------

TurntableModel::TurntableModel() : TurntableModel(Config{}) {}

TurntableModel::TurntableModel(Config config) : cfg_(std::move(config)) {
    auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (!positive(cfg_.max_rate) || !positive(cfg_.move_rate) || !positive(cfg_.coast_decel))
        throw std::invalid_argument("TurntableModel: rates and decelerations must be finite and > 0");
    if (!(cfg_.acceleration >= kMinAccel && cfg_.acceleration <= kMaxAccel))
        throw std::invalid_argument("TurntableModel: acceleration outside the ACC range");
    if (!std::isfinite(cfg_.start_angle)) throw std::invalid_argument("TurntableModel: start angle must be finite");
    if (cfg_.max_rate > kMaxRateLimit) throw std::invalid_argument("TurntableModel: rate limit above kMaxRateLimit");
    // The identity goes on the wire verbatim: it must keep the reply a single ASCII line.
    if (cfg_.identity.empty() || std::any_of(cfg_.identity.begin(), cfg_.identity.end(), [](char c) {
            return static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F;
        }))
        throw std::invalid_argument("TurntableModel: identity must be non-empty printable ASCII");
    maxRate_ = cfg_.max_rate;
    accel_ = cfg_.acceleration;
    const double a0 = units::wrapTwoPi(cfg_.start_angle);
    startPlan(a0, 0.0);
    endPlanAt(a0, 0.0);
}

// ---- plans -----------------------------------------------------------------------------

void TurntableModel::startPlan(double angle, double rate) {
    planSize_ = 0;
    cursor_ = Cursor{};
    // The start of the next phase is kept in the first slot until a phase is appended.
    plan_[0] = Phase{0.0, 0.0, rate, angle};
}

void TurntableModel::addPhase(double duration, double accel) {
    if (!(duration > 0.0) || planSize_ + 1 >= kMaxPhases) return;
    Phase& p = plan_[planSize_];
    p.duration = duration;
    p.accel = accel;
    const double rate1 = p.rate0 + accel * duration;
    const double angle1 = p.angle0 + p.rate0 * duration + 0.5 * accel * duration * duration;
    ++planSize_;
    plan_[planSize_] = Phase{0.0, 0.0, rate1, angle1};
}

void TurntableModel::endPlanAt(double angle, double rate) {
    // Snapping the tail to the exact target removes the rounding of the closed forms, so a
    // finished HOME is on the index and a finished ramp is at the commanded rate exactly.
    plan_[planSize_] = Phase{kInf, 0.0, rate, angle};
    ++planSize_;
}

void TurntableModel::planRamp(double target_rate, double accel_limit) {
    const double w = trueRate();
    startPlan(unwrappedAngle(), w);
    const double dw = target_rate - w;
    addPhase(std::abs(dw) / accel_limit, signOf(dw) * accel_limit);
    endPlanAt(plan_[planSize_].angle0, target_rate);
}

void TurntableModel::planMove(double target_angle_rad, Mode mode) {
    mode_ = mode;
    moveTarget_ = target_angle_rad;
    commanded_ = 0.0;
    const double theta = unwrappedAngle();
    const double w = trueRate();
    const double a = accel_;
    const double s = std::abs(w);

    double dir = signOf(w);
    double distance = 0.0;
    if (dir == 0.0) {
        const double d = units::wrapPi(target_angle_rad - theta);
        dir = d >= 0.0 ? 1.0 : -1.0;
        distance = std::abs(d);
        if (distance < kAngleTolerance) {
            startPlan(theta, 0.0);
            endPlanAt(theta + d, 0.0);
            return;
        }
    } else {
        // Keep turning the way we go: the first occurrence of the target beyond the braking
        // distance, so the table never has to overshoot and come back.
        const double braking = s * s / (2.0 * a);
        distance = dir > 0.0 ? units::wrapTwoPi(target_angle_rad - theta) : units::wrapTwoPi(theta - target_angle_rad);
        if (distance < braking - kAngleTolerance)
            distance += kTwoPi * std::ceil((braking - kAngleTolerance - distance) / kTwoPi);
    }

    const double cruise = std::max(std::min(std::max(cfg_.move_rate, s), maxRate_), s);
    double peak = std::max(std::sqrt((2.0 * a * distance + s * s) / 2.0), s);
    double cruiseTime = 0.0;
    if (peak > cruise) {
        peak = cruise;
        const double rampDistance = (2.0 * cruise * cruise - s * s) / (2.0 * a);
        cruiseTime = std::max(distance - rampDistance, 0.0) / cruise;
    }
    startPlan(theta, w);
    addPhase((peak - s) / a, dir * a);
    addPhase(cruiseTime, 0.0);
    addPhase(peak / a, -dir * a);
    endPlanAt(theta + dir * distance, 0.0);
}

double TurntableModel::planPeakSpeed() const {
    // Rate is linear inside a phase, so its extremes are at phase boundaries.
    double peak = std::abs(trueRate());
    for (std::size_t i = cursor_.index + 1; i < planSize_; ++i) peak = std::max(peak, std::abs(plan_[i].rate0));
    return peak;
}

// ---- time ------------------------------------------------------------------------------

template <class Visit>
TurntableModel::Cursor TurntableModel::walk(double dt, Visit&& visit) const {
    Cursor c = cursor_;
    double remaining = dt;
    while (remaining > 0.0) {
        const Phase& p = plan_[c.index];
        const double left = p.duration - c.elapsed;  // infinite for the tail: the loop ends there
        if (remaining < left) {
            visit(p, c.elapsed, remaining);
            const double y = remaining - c.compensation;
            const double t = c.elapsed + y;
            c.compensation = (t - c.elapsed) - y;
            c.elapsed = t;
            break;
        }
        if (left > 0.0) visit(p, c.elapsed, left);
        remaining -= std::max(left, 0.0);
        ++c.index;
        c.elapsed = 0.0;
        c.compensation = 0.0;
    }
    return c;
}

void TurntableModel::advance(double dt_s) {
    if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;
    cursor_ = walk(dt_s, [](const Phase&, double, double) {});
    const double y = dt_s - timeCompensation_;
    const double t = time_ + y;
    timeCompensation_ = (t - time_) - y;
    time_ = t;
}

StepProfile TurntableModel::stepProfile(double dt_s) const {
    StepProfile out;
    out.angleStart = unwrappedAngle();
    out.rateStart = trueRate();
    out.rateEnd = out.rateStart;
    if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return out;
    out.dt = dt_s;
    walk(dt_s, [&out](const Phase& p, double from, double len) {
        if (out.count == StepProfile::kMaxSegments) return;  // a plan never has more phases
        const MotionSegment seg{len, p.rate0 + p.accel * from, p.accel};
        out.segments[out.count++] = seg;
        out.angleIncrement += seg.rate0 * len + 0.5 * seg.accel * len * len;
        out.rateEnd = seg.rate0 + seg.accel * len;
    });
    out.constantAcceleration = out.count <= 1;
    return out;
}

// ---- state -----------------------------------------------------------------------------

double TurntableModel::unwrappedAngle() const {
    const Phase& p = plan_[cursor_.index];
    const double e = cursor_.elapsed;
    return p.angle0 + p.rate0 * e + 0.5 * p.accel * e * e;
}

double TurntableModel::trueAngle() const { return units::wrapTwoPi(unwrappedAngle()); }

double TurntableModel::trueRate() const {
    const Phase& p = plan_[cursor_.index];
    const double w = p.rate0 + p.accel * cursor_.elapsed;
    if (cursor_.index + 1 >= planSize_) return w;
    // Rounding of elapsed near the end of a phase must not carry the rate past the phase's
    // exact end rate: a braking table would otherwise show a tiny reversed rate.
    const double w1 = plan_[cursor_.index + 1].rate0;
    return std::clamp(w, std::min(p.rate0, w1), std::max(p.rate0, w1));
}

TurntableState TurntableModel::state() const {
    if (faults_ != 0) return TurntableState::Fault;
    const Phase& p = plan_[cursor_.index];
    const bool finished = cursor_.index + 1 == planSize_;
    switch (mode_) {
    case Mode::Home: return finished ? TurntableState::Idle : TurntableState::Homing;
    case Mode::Move: return finished ? TurntableState::Idle : TurntableState::Moving;
    case Mode::Coast: return TurntableState::Idle;  // only reachable with faults cleared
    case Mode::Rate: break;
    }
    if (finished) return trueRate() == 0.0 ? TurntableState::Idle : TurntableState::Run;
    // Decided from the exact ends of the ramp, not the sign of the current rate, so that
    // rounding at the very end of a braking ramp cannot flip DECEL into ACCEL.
    const double target = plan_[cursor_.index + 1].rate0;
    if (target == 0.0) return TurntableState::Decel;
    if (p.rate0 * target >= 0.0)
        return std::abs(target) > std::abs(p.rate0) ? TurntableState::Accel : TurntableState::Decel;
    return std::abs(p.accel) * cursor_.elapsed < std::abs(p.rate0) ? TurntableState::Decel : TurntableState::Accel;
}

// ---- commands --------------------------------------------------------------------------

TurntableResult TurntableModel::fail(TurntableError code, std::string text) {
    lastCode_ = code;
    lastText_ = text;
    return TurntableResult{code, std::move(text)};
}

TurntableResult TurntableModel::motionAllowed() const {
    if (refuse_) return {TurntableError::NotAllowed, "not allowed in this state: remote control refused"};
    for (TurntableFault f : {TurntableFault::Drive, TurntableFault::OverSpeed, TurntableFault::Encoder})
        if (faults_ & turntableFaultBit(f))
            return {static_cast<TurntableError>(static_cast<int>(f)), std::string(faultText(f))};
    return {};
}

TurntableResult TurntableModel::setRate(double rad_per_s) {
    if (!std::isfinite(rad_per_s)) return fail(TurntableError::BadArgument, "bad argument: rate not finite");
    if (std::abs(rad_per_s) > maxRate_ * (1.0 + kLimitSlack))
        return fail(TurntableError::BadArgument,
                    "bad argument: rate " + protocol::formatShortNumber(rad_per_s * kRadToDeg) + " exceeds the limit " +
                        protocol::formatFixed3(maxRate_ * kRadToDeg));
    if (auto r = motionAllowed(); !r.ok()) return fail(r.code, std::move(r.text));
    mode_ = Mode::Rate;
    commanded_ = rad_per_s;
    planRamp(rad_per_s, accel_);
    return {};
}

TurntableResult TurntableModel::setAcceleration(double rad_per_s2) {
    if (!(rad_per_s2 >= kMinAccel * (1.0 - kLimitSlack) && rad_per_s2 <= kMaxAccel * (1.0 + kLimitSlack)))
        return fail(TurntableError::BadArgument, protocol::accelerationRangeText(rad_per_s2 * kRadToDeg));
    accel_ = rad_per_s2;
    // A ramp or move under way continues under the new limit; coasting is friction, not drive.
    switch (mode_) {
    case Mode::Rate: planRamp(commanded_, accel_); break;
    case Mode::Home:
    case Mode::Move:
        if (cursor_.index + 1 != planSize_) planMove(moveTarget_, mode_);
        break;
    case Mode::Coast: break;
    }
    return {};
}

TurntableResult TurntableModel::stop() {
    if (refuse_) return fail(TurntableError::NotAllowed, "not allowed in this state: remote control refused");
    if (faults_ != 0) {
        if (!atRest()) return fail(TurntableError::NotAllowed, "not allowed in this state: coasting down");
        faults_ = 0;
        mode_ = Mode::Rate;
        commanded_ = 0.0;
        const double theta = unwrappedAngle();
        startPlan(theta, 0.0);
        endPlanAt(theta, 0.0);
        return {};
    }
    mode_ = Mode::Rate;
    commanded_ = 0.0;
    planRamp(0.0, accel_);
    return {};
}

TurntableResult TurntableModel::home() {
    if (auto r = motionAllowed(); !r.ok()) return fail(r.code, std::move(r.text));
    planMove(0.0, Mode::Home);
    return {};
}

TurntableResult TurntableModel::moveTo(double rad) {
    if (!(rad >= 0.0 && rad < kTwoPi))
        return fail(TurntableError::BadArgument,
                    protocol::positionRangeText(protocol::formatShortNumber(rad * kRadToDeg)));
    if (auto r = motionAllowed(); !r.ok()) return fail(r.code, std::move(r.text));
    planMove(rad, Mode::Move);
    return {};
}

TurntableResult TurntableModel::takeLastError() {
    TurntableResult r{lastCode_, lastCode_ == TurntableError::None ? std::string("none") : lastText_};
    lastCode_ = TurntableError::None;
    lastText_.clear();
    return r;
}

TurntableResult TurntableModel::setWatchdog(double seconds) {
    if (!(seconds >= 0.0 && seconds <= protocol::kMaxWatchdogSeconds))
        return fail(TurntableError::BadArgument, protocol::watchdogRangeText(seconds));
    watchdog_s_ = seconds;
    silence_s_ = 0.0;
    return {};
}

void TurntableModel::hearCommand() {
    silence_s_ = 0.0;
    watchdogTripped_ = false;
}

void TurntableModel::hearNothingFor(double wall_s) {
    if (!(wall_s > 0.0) || !std::isfinite(wall_s) || watchdog_s_ <= 0.0 || watchdogTripped_) return;
    silence_s_ += wall_s;
    if (silence_s_ < watchdog_s_) return;
    watchdogTripped_ = true;
    // A coasting (faulted) table is already on its way to rest; anything else is told to stop.
    const bool moving = !atRest() || commanded_ != 0.0 || mode_ == Mode::Home || mode_ == Mode::Move;
    if (!moving || mode_ == Mode::Coast) return;
    mode_ = Mode::Rate;
    commanded_ = 0.0;
    planRamp(0.0, accel_);
    // Nobody is asking: the stop is latched as the last error for the next ERR?, not returned.
    (void)fail(TurntableError::WatchdogStop,
               "watchdog stop: no command for " + protocol::formatShortNumber(watchdog_s_) + " s");
}

// ---- knobs -----------------------------------------------------------------------------

void TurntableModel::tripFault(TurntableFault fault) {
    faults_ |= turntableFaultBit(fault);
    lastCode_ = static_cast<TurntableError>(static_cast<int>(fault));
    lastText_ = std::string(faultText(fault));
    mode_ = Mode::Coast;
    commanded_ = 0.0;
    planRamp(0.0, cfg_.coast_decel);
}

void TurntableModel::injectFault(TurntableFault fault) {
    if (mode_ == Mode::Coast) {
        // Already coasting: re-planning would only restart the same deceleration.
        faults_ |= turntableFaultBit(fault);
        lastCode_ = static_cast<TurntableError>(static_cast<int>(fault));
        lastText_ = std::string(faultText(fault));
        return;
    }
    tripFault(fault);
}

void TurntableModel::setMaxRate(double rad_per_s) {
    if (!(rad_per_s > 0.0 && rad_per_s <= kMaxRateLimit))
        throw std::invalid_argument("TurntableModel::setMaxRate: rate must be in (0, kMaxRateLimit]");
    maxRate_ = rad_per_s;
    if (planPeakSpeed() > rad_per_s * (1.0 + kLimitSlack)) injectFault(TurntableFault::OverSpeed);
}

// ---- protocol edge ---------------------------------------------------------------------

std::string TurntableModel::handleLine(std::string_view line) {
    using Kind = protocol::TurntableCommandKind;
    auto reply = [](const TurntableResult& r) {
        return r.ok() ? protocol::formatOkReply() : protocol::formatErrorReply(r.code, r.text);
    };

    // Any line, even a bad one, shows the host is alive.
    hearCommand();
    const protocol::TurntableCommandParse parsed = protocol::parseTurntableCommand(line);
    if (!parsed.ok()) return reply(fail(parsed.error, parsed.errorText));

    const double value = parsed.command->value;
    switch (parsed.command->kind) {
    case Kind::Identify: return protocol::formatIdentityReply(cfg_.identity);
    case Kind::QueryStatus:
        return protocol::formatStatusReply({state(), trueRate() * kRadToDeg, trueAngle() * kRadToDeg, faults_});
    case Kind::QueryError: {
        const TurntableResult last = takeLastError();
        return protocol::formatErrorReply(last.code, last.text);
    }
    case Kind::SetRate: return reply(setRate(value * kDegToRad));
    case Kind::SetAcceleration: return reply(setAcceleration(value * kDegToRad));
    case Kind::Stop: return reply(stop());
    case Kind::Home: return reply(home());
    case Kind::Watchdog: return reply(setWatchdog(value));
    // The parser checked [0, 360) in degrees, where the contract states it; the conversion
    // of a value just below 360 may round to 2*pi, which is the same angle as 0.
    case Kind::MoveTo: return reply(moveTo(units::wrapTwoPi(value * kDegToRad)));
    }
    return reply(fail(TurntableError::UnknownCommand, "unknown command"));  // not reached: every kind is served
}

}  // namespace nf::devicesim
