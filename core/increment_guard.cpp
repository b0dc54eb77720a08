#include "core/increment_guard.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"

namespace nf {

IncrementGuard::IncrementGuard(const Instrument& instrument)
    : q_(instrument.scale_factor_rad),
      sinTheta_(std::abs(std::sin(instrument.tilt_rad))),
      arw_(std::max(instrument.arw_rad_sqrt_s, kMinArw_rad_sqrt_s)) {}

double IncrementGuard::tolerance(double dAngle_rad, double dt_s) const {
    const double dt = std::max(dt_s, 0.0);
    return (kEarthRate + kMaxBias_rad_s) * dt + kMaxRelative * std::abs(dAngle_rad) * sinTheta_ + kReadingPulses * q_ +
           kEncoderReading_rad * sinTheta_ + kNoiseSigmas * arw_ * std::sqrt(dt) +
           kNoiseSigmas * encoderDifferenceNoise() * sinTheta_;
}

double IncrementGuard::encoderDifferenceNoise() const {
    // White reading noise s_e: a step carries e_i - e_(i-1) (variance 2 s_e^2), the second
    // difference e_i - 2 e_(i-1) + e_(i-2) (variance 6 s_e^2).
    if (learned_ < kLearnFree) return kStartStepNoise_rad;
    return std::sqrt(secondDiffMs_ / 3.0);
}

void IncrementGuard::learnEncoderNoise(double dAngle_rad, double dt_s) {
    // Only steps of one sample interval each compare: across a gap a step is several long.
    if (havePrevStep_ && dt_s > 0 && std::abs(dt_s - prevDt_) <= 1e-3 * dt_s) {
        double d2 = dAngle_rad - prevDAngle_;
        // A corrupt encoder value must not teach the guard to accept anything: each term is
        // clipped at 16 times the mean square so far (the start is free, so the first
        // readings of a noisy encoder are not refused while the mean is learnt).
        const double sq = d2 * d2;
        const double weight = 1.0 / static_cast<double>(std::min<std::uint64_t>(learned_ + 1, kLearnSpan));
        const double term = learned_ < kLearnFree ? sq : std::min(sq, 16.0 * secondDiffMs_);
        if (std::isfinite(term)) {
            secondDiffMs_ += weight * (term - secondDiffMs_);
            ++learned_;
        }
    }
    prevDAngle_ = dAngle_rad;
    prevDt_ = dt_s;
    havePrevStep_ = std::isfinite(dAngle_rad);
}

double IncrementGuard::misfit(double dAngle_rad, std::int64_t pulses) const {
    return std::abs(static_cast<double>(pulses) * q_ - dAngle_rad * sinTheta_);
}

bool IncrementGuard::check(Epoch& e) {
    bool plausible = true;
    if (havePrev_ && !e.restart) {
        double dAngle = e.angle_rad - prev_.angle_rad;
        // Wrapped angles (a CSV in [0, 360)) jump by a turn at the wrap.
        if (std::abs(dAngle) > kPi) dAngle = std::remainder(dAngle, kTwoPi);
        const double dt = e.time_s - prev_.time_s;
        learnEncoderNoise(dAngle, dt);
        const double m = misfit(dAngle, e.pulses);
        // NaN-safe: a misfit that is not finite is refused as well.
        plausible = m <= tolerance(dAngle, dt);
        if (!plausible) {
            e.restart = true;
            ++refused_;
        }
    } else {
        havePrevStep_ = false;  // a restart: the next step has no predecessor to compare with
    }
    havePrev_ = true;
    prev_ = e;
    return plausible;
}

void GuardedSink::consume(std::span<const Epoch> epochs) {
    buffer_.assign(epochs.begin(), epochs.end());
    guard_.apply(buffer_);
    next_.consume(buffer_);
}

}  // namespace nf
