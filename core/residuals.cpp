#include "core/residuals.h"

#include <cmath>

#include "core/constants.h"

namespace nf {

ResidualSeries::ResidualSeries(const Site& site, const Instrument& instrument, const EstimatorOptions& options,
                               const FindResult& result, double timeOrigin, int blockIncrements)
    : instrument_(instrument),
      options_(options),
      result_(result),
      origin_(timeOrigin),
      sinTheta_(std::sin(instrument.tilt_rad)),
      verticalEarth_(kEarthRate * std::sin(site.latitude_rad) * std::sin(instrument.tilt_rad)),
      blockIncrements_(blockIncrements < 1 ? 1 : blockIncrements) {}

void ResidualSeries::closeBlock(std::vector<ResidualPoint>& into) const {
    if (count_ == 0 || sumDt_ <= 0 || 2 * count_ < blockIncrements_) return;
    into.push_back({sumTime_ / count_, sumResidual_ / sumDt_, direction_});
}

void ResidualSeries::add(std::span<const Epoch> epochs) {
    const bool compensate = !options_.compensation.empty();
    for (const Epoch& e : epochs) {
        const double f = compensate ? options_.compensation(e.angle_rad) : 0.0;
        if (!havePrev_ || e.restart) {
            havePrev_ = true;
            prev_ = e;
            prevF_ = f;
            continue;
        }
        const double dt = e.time_s - prev_.time_s;
        double dMeasured = e.angle_rad - prev_.angle_rad;
        if (std::abs(dMeasured) > kPi) dMeasured = std::remainder(dMeasured, kTwoPi);
        const int direction = dMeasured > 0 ? 1 : -1;
        const DirectionFit& fit = direction > 0 ? result_.positive : result_.negative;
        if (dt > 0 && std::abs(dMeasured) >= options_.deadBandRate_rad_s * dt && fit.valid) {
            const double a0 = prev_.angle_rad - prevF_, a1 = e.angle_rad - f;
            const double dAlpha = dMeasured - (f - prevF_);
            const double c = (std::sin(a1) - std::sin(a0)) / dAlpha, s = (std::cos(a1) - std::cos(a0)) / dAlpha;
            const double tMid = 0.5 * (e.time_s + prev_.time_s);
            const double y =
                static_cast<double>(e.pulses) * instrument_.scale_factor_rad - dAlpha * sinTheta_ - verticalEarth_ * dt;
            const double model =
                dt * (fit.x[0] * c + fit.x[1] * s + fit.bias_rad_s + fit.drift_rad_s2 * (tMid - origin_));
            if (count_ > 0 && (direction != direction_ || count_ >= blockIncrements_)) {
                closeBlock(points_);
                sumResidual_ = sumDt_ = sumTime_ = 0.0;
                count_ = 0;
            }
            direction_ = direction;
            sumResidual_ += y - model;
            sumDt_ += dt;
            sumTime_ += tMid;
            ++count_;
        }
        prev_ = e;
        prevF_ = f;
    }
}

std::vector<ResidualPoint> ResidualSeries::points() const {
    std::vector<ResidualPoint> out = points_;
    closeBlock(out);
    return out;
}

}  // namespace nf
