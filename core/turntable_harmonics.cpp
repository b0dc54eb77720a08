#include "core/turntable_harmonics.h"

#include <cmath>

#include "core/constants.h"

namespace nf {

namespace {

// The standard normal quantile exceeded with probability p (Acklam's rational approximation,
// relative error below 1.2e-9), for p < 0.5.
double normalUpperQuantile(double p) {
    const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                        1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02, 6.680131188771972e+01,
                        -1.328068155288572e+01};
    const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                        -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
    if (p < 0.02425) {
        const double q = std::sqrt(-2.0 * std::log(p));
        return -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
               ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    }
    const double q = 0.5 - p, r = q * q;
    return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
           (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

}  // namespace

double chiSquareQuantile(int dof, double p) {
    const double k = dof, z = normalUpperQuantile(p);
    const double h = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - h + z * std::sqrt(h), 3.0);
}

TurntableHarmonicsTest::TurntableHarmonicsTest(const Instrument& instrument, const Site& site,
                                               const HarmonicSeries& compensation, double blockSeconds)
    : instrument_(instrument),
      compensation_(compensation),
      sinTheta_(std::sin(instrument.tilt_rad)),
      verticalEarth_(kEarthRate * std::sin(site.latitude_rad) * std::sin(instrument.tilt_rad)),
      deadBand_(0.5 * kDegToRad),
      blockIncrements_(std::max(2, static_cast<int>(std::lround(blockSeconds * instrument.sample_rate_hz)))) {}

void TurntableHarmonicsTest::closeBlock() {
    if (count_ >= blockIncrements_ / 2 && direction_ != 0) {
        const double m0 = startMeasured_, m1 = startMeasured_ + span_;
        const double a0 = compensation_.empty() ? m0 : m0 - compensation_(m0);
        const double a1 = compensation_.empty() ? m1 : m1 - compensation_(m1);
        const double da = a1 - a0;
        const double y = pulses_ * instrument_.scale_factor_rad - da * sinTheta_ - verticalEarth_ * t_;
        Vector x = Vector::Zero();
        const int base = direction_ > 0 ? 0 : 3;
        x(base) = t_;
        x(base + 1) = t_ * (std::sin(a1) - std::sin(a0)) / da;
        x(base + 2) = t_ * (std::cos(a1) - std::cos(a0)) / da;
        for (int k = 2; k <= kMaxOrder; ++k) {
            const int col = 6 + 2 * (k - 2);
            x(col) = std::sin(k * a1) - std::sin(k * a0);
            x(col + 1) = std::cos(k * a1) - std::cos(k * a0);
        }
        xx_.selfadjointView<Eigen::Upper>().rankUpdate(x);
        xy_ += x * y;
        yy_ += y * y;
        blocks_ += 1.0;
    }
    count_ = 0;
    direction_ = 0;
    pulses_ = t_ = 0.0;
    startMeasured_ = prevMeasured_;
    span_ = 0.0;
}

void TurntableHarmonicsTest::add(std::span<const Epoch> epochs) {
    for (const Epoch& e : epochs) {
        if (!havePrev_ || e.restart) {
            if (havePrev_) closeBlock();
            havePrev_ = true;
            prevMeasured_ = e.angle_rad;
            closeBlock();  // an empty block: the next one starts here
        } else {
            double dAlpha = e.angle_rad - prevMeasured_;
            if (std::abs(dAlpha) > kPi) dAlpha = std::remainder(dAlpha, kTwoPi);
            const double dt = e.time_s - prevTime_;
            const int direction = dAlpha > 0 ? 1 : -1;
            if (dt <= 0 || std::abs(dAlpha) < deadBand_ * dt || (direction_ != 0 && direction != direction_)) {
                // Not at speed, or turning round: the block ends before this increment.
                closeBlock();
                prevMeasured_ = e.angle_rad;
                startMeasured_ = e.angle_rad;
            } else {
                direction_ = direction;
                pulses_ += static_cast<double>(e.pulses);
                t_ += dt;
                span_ += dAlpha;
                prevMeasured_ = e.angle_rad;
                if (++count_ >= blockIncrements_) {
                    // The block ends at the unwrapped angle; the next starts there.
                    const double end = startMeasured_ + span_;
                    closeBlock();
                    startMeasured_ = end;
                }
            }
        }
        prevMeasured_ = e.angle_rad;
        prevTime_ = e.time_s;
    }
}

void TurntableHarmonicsTest::mergeLater(const TurntableHarmonicsTest& later) {
    xx_ += later.xx_;
    xy_ += later.xy_;
    yy_ += later.yy_;
    blocks_ += later.blocks_;
}

TurntableHarmonicsVerdict TurntableHarmonicsTest::result(double falseAlarm) const {
    TurntableHarmonicsVerdict v;
    v.falseAlarm = falseAlarm;
    v.blocks = blocks_;
    const int q = 2 * (kMaxOrder - 1);
    v.threshold = chiSquareQuantile(q, falseAlarm);
    if (blocks_ < 4.0 * kColumns) return v;
    // Columns of a direction that never ran are all zero: leave them out.
    std::array<int, kColumns> used{};
    int n = 0;
    for (int i = 0; i < kColumns; ++i)
        if (xx_(std::min(i, i), i) > 0) used[static_cast<std::size_t>(n++)] = i;
    Eigen::MatrixXd a(n, n);
    Eigen::VectorXd b(n);
    const Matrix full = xx_.selfadjointView<Eigen::Upper>();
    for (int i = 0; i < n; ++i) {
        b(i) = xy_(used[static_cast<std::size_t>(i)]);
        for (int j = 0; j < n; ++j)
            a(i, j) = full(used[static_cast<std::size_t>(i)], used[static_cast<std::size_t>(j)]);
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
    if (ldlt.info() != Eigen::Success) return v;
    const Eigen::VectorXd beta = ldlt.solve(b);
    const double rss = std::max(0.0, yy_ - beta.dot(b));
    const double s2 = rss / (blocks_ - n);
    if (!(s2 > 0)) return v;
    const Eigen::MatrixXd cov = ldlt.solve(Eigen::MatrixXd::Identity(n, n));
    // The harmonic columns are the last ones (always present when any block was added).
    const int first = n - q;
    if (first < 0) return v;
    const Eigen::VectorXd bh = beta.tail(q);
    const Eigen::MatrixXd vh = cov.bottomRightCorner(q, q);
    v.statistic = bh.dot(vh.ldlt().solve(bh)) / s2;
    v.tested = true;
    v.significant = v.statistic > v.threshold;
    for (int k = 2; k <= kMaxOrder; ++k) {
        // rho holds -sin(theta)*f: the encoder error's amplitude is the coefficient's / sin(theta).
        const double amp = std::hypot(bh(2 * (k - 2)), bh(2 * (k - 2) + 1)) / std::max(sinTheta_, 1e-9);
        if (amp > v.strongestAmplitude_rad) {
            v.strongestAmplitude_rad = amp;
            v.strongestOrder = k;
        }
    }
    return v;
}

}  // namespace nf
