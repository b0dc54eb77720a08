#include "core/increment_guard.h"

#include <cmath>

#include "core/constants.h"

namespace nf {

IncrementGuard::IncrementGuard(const Instrument& instrument)
    : q_(instrument.scale_factor_rad),
      sinTheta_(std::abs(std::sin(instrument.tilt_rad))),
      arw_(std::max(instrument.arw_rad_sqrt_s, kMinArw_rad_sqrt_s)) {}

double IncrementGuard::tolerance(double dAngle_rad, double dt_s) const {
    const double dt = std::max(dt_s, 0.0);
    return (kEarthRate + kMaxBias_rad_s) * dt + kMaxRelative * std::abs(dAngle_rad) * sinTheta_ +
           kReadingPulses * q_ + kEncoderReading_rad * sinTheta_ + kNoiseSigmas * arw_ * std::sqrt(dt);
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
        const double m = misfit(dAngle, e.pulses);
        // NaN-safe: a misfit that is not finite is refused as well.
        plausible = m <= tolerance(dAngle, e.time_s - prev_.time_s);
        if (!plausible) {
            e.restart = true;
            ++refused_;
        }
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
