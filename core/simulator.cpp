#include "core/simulator.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/fast_trig.h"

namespace nf {
namespace {

struct Vec3 {
    double x, y, z;  // east, north, up
};
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// Rotate v about the unit axis k by angle a (Rodrigues).
Vec3 rotate(const Vec3& v, const Vec3& k, double a) {
    const double c = std::cos(a), s = std::sin(a);
    const Vec3 kxv{k.y * v.z - k.z * v.y, k.z * v.x - k.x * v.z, k.x * v.y - k.y * v.x};
    const double kv = dot(k, v);
    return {v.x * c + kxv.x * s + k.x * kv * (1 - c), v.y * c + kxv.y * s + k.y * kv * (1 - c),
            v.z * c + kxv.z * s + k.z * kv * (1 - c)};
}

}  // namespace

Simulator::Simulator(const SimulationConfig& config, TableMotion* motion)
    : cfg_(config), motion_(motion), rng_(config.seed) {
    const Instrument& in = cfg_.instrument;
    h_ = 1.0 / in.sample_rate_hz;
    total_ = motion ? ~std::uint64_t{0}
                    : static_cast<std::uint64_t>(std::floor(cfg_.duration_s * in.sample_rate_hz + 0.5)) + 1;
    sinTheta_ = std::sin(in.tilt_rad);
    cosTheta_ = std::cos(in.tilt_rad);

    // Base frame in east-north-up. With the table turning right-handed about the up axis
    // (encoder-positive = counter-clockwise seen from above) and the gyro axis elevated by
    // theta, the horizontal Earth term is cos(theta)*cos(L)*cos(alpha - A) for a reference
    // edge of azimuth A; eq. (1) writes cos(alpha + phi), hence A = -phi.
    const double phi = cfg_.azimuth_rad;
    Vec3 xb{-std::sin(phi), std::cos(phi), 0.0};
    Vec3 yb{-std::cos(phi), -std::sin(phi), 0.0};
    Vec3 zb{0.0, 0.0, 1.0};
    // Level tilt of the rotation axis: small rotations of the whole table frame about the
    // base x and y axes.
    const Vec3 ax = xb, ay = yb;
    for (Vec3* v : {&xb, &yb, &zb}) {
        *v = rotate(*v, ax, cfg_.table.level_tilt_x_rad);
    }
    const Vec3 ay2 = rotate(ay, ax, cfg_.table.level_tilt_x_rad);
    for (Vec3* v : {&xb, &yb, &zb}) {
        *v = rotate(*v, ay2, cfg_.table.level_tilt_y_rad);
    }
    const double lat = cfg_.site.latitude_rad;
    const Vec3 earth{0.0, kEarthRate * std::cos(lat), kEarthRate * std::sin(lat)};
    gx_ = dot(xb, earth);
    gy_ = dot(yb, earth);
    gz_ = dot(zb, earth);

    // Rate profile: piecewise-linear base rate limited by the acceleration.
    const double cruise = cfg_.direction * in.table_rate_rad_s;
    const double accel = cfg_.table.acceleration_rad_s2;
    if (cfg_.start_at_rest) {
        profile_.push_back({0.0, 0.0});
        profile_.push_back({std::abs(cruise) / accel, cruise});
    } else {
        profile_.push_back({0.0, cruise});
    }
    if (cfg_.reverse) {
        // Centre the reversal on duration/2 so that both directions get equal time.
        const double half = std::abs(cruise) / accel;
        profile_.push_back({cfg_.duration_s / 2 - half, cruise});
        profile_.push_back({cfg_.duration_s / 2 + half, -cruise});
    }
    rippleOmega_ = cfg_.table.rate_ripple_hz > 0 ? kTwoPi * cfg_.table.rate_ripple_hz : in.table_rate_rad_s;

    const double tau = cfg_.gyro.bias_correlation_s;
    markovDecay_ = std::exp(-h_ / tau);
    markovDrive_ = cfg_.gyro.bias_instability_rad_s * std::sqrt(1.0 - markovDecay_ * markovDecay_);
    if (cfg_.gyro.bias_instability_rad_s > 0) biasMarkov_ = cfg_.gyro.bias_instability_rad_s * rng_.normal();
    // Drawn only when configured, so that the sessions without it keep their random sequence.
    if (cfg_.flicker.instability_rad_s > 0) flicker_ = FlickerBiasProcess(cfg_.flicker, h_, rng_);

    alpha_ = motion ? motion->angle() : cfg_.start_angle_rad;
    rate_ = motion ? motion->rate() : rateAt(0.0);
    earthPrev_ = earthTerm(alpha_);
    gyroCount_ = static_cast<std::int32_t>(cfg_.gyro_counter_start);
    // A real counter is not at a pulse edge when the recording starts.
    gyroFraction_ = rng_.uniform();
}

double Simulator::baseRateAt(double t) const {
    if (t <= profile_.front()[0]) return profile_.front()[1];
    for (std::size_t i = 1; i < profile_.size(); ++i) {
        if (t < profile_[i][0]) {
            const auto& a = profile_[i - 1];
            const auto& b = profile_[i];
            return a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0]);
        }
    }
    return profile_.back()[1];
}

double Simulator::rateAt(double t) const {
    const double base = baseRateAt(t);
    if (cfg_.table.rate_ripple_relative == 0.0) return base;
    return base * (1.0 + cfg_.table.rate_ripple_relative * std::sin(rippleOmega_ * t));
}

double Simulator::earthTerm(double alpha) const {
    double s, c;
    sinCos(alpha, s, c);
    return cosTheta_ * (gx_ * c + gy_ * s) + sinTheta_ * gz_;
}

double Simulator::gyroInputRate(double alpha, double omega) const { return earthTerm(alpha) + omega * sinTheta_; }

Sample Simulator::makeSample(double alphaEncoder) {
    const TableErrors& te = cfg_.table;
    double measured = alphaEncoder;
    if (!te.periodic.empty()) {
        double s, c;
        sinCos(alphaEncoder, s, c);
        measured += te.periodic.evaluate(c, s);
    }
    if (te.encoder_noise_rad > 0) measured += te.encoder_noise_rad * rng_.normal();
    const double countsPerRad = static_cast<double>(cfg_.instrument.counts_per_turn) / kTwoPi;
    const auto encoder = static_cast<std::int64_t>(std::floor(measured * countsPerRad));
    const auto turn = static_cast<std::int64_t>(std::floor(measured / kTwoPi));

    Sample s;
    s.sequence = cfg_.sequence_start + static_cast<std::uint32_t>(index_);
    s.time_us =
        static_cast<std::uint32_t>(static_cast<std::uint64_t>(std::llround((cfg_.board_time_start_s + t_) * 1e6)));
    s.gyro_count = static_cast<std::uint32_t>(gyroCount_);
    s.encoder_count = static_cast<std::uint32_t>(encoder);
    if (index_ > 0 && turn != prevTurn_) s.flags |= kFlagIndex;
    prevTurn_ = turn;
    s.temperature_c = static_cast<float>(cfg_.temperature_c);
    s.tilt_x_rad = static_cast<float>(te.level_tilt_x_rad);
    s.tilt_y_rad = static_cast<float>(te.level_tilt_y_rad);
    return s;
}

std::size_t Simulator::generate(std::span<Sample> out) {
    const GyroErrors& ge = cfg_.gyro;
    const double q = cfg_.instrument.scale_factor_rad;
    const double latency = cfg_.table.latency_s;
    const double arwStep = ge.arw_rad_sqrt_s * std::sqrt(h_);
    const double walkStep = ge.rate_random_walk_rad_s_sqrt_s * std::sqrt(h_);
    std::size_t written = 0;
    while (written < out.size() && index_ < total_) {
        if (index_ > 0) {
            // Advance one interval [t0, t1]: Simpson's rule for the table angle and for the
            // Earth-rate projection on the moving gyro axis.
            const double t0 = t_, t1 = static_cast<double>(index_) * h_, tm = 0.5 * (t0 + t1);
            double alphaMid, dAlpha, r1;
            if (motion_) {
                const TableMotion::Step step = motion_->advance(t1 - t0);
                alphaMid = step.alphaMid;
                dAlpha = step.alpha1 - alpha_;
                r1 = step.rate1;
            } else {
                const double r0 = rate_, rm = rateAt(tm);
                r1 = rateAt(t1);
                dAlpha = (t1 - t0) / 6.0 * (r0 + 4.0 * rm + r1);
                alphaMid = alpha_ + 0.25 * (t1 - t0) * (r0 + rm);
            }
            const double alpha1 = alpha_ + dAlpha;
            const double e1 = earthTerm(alpha1);
            const double earthAngle = (t1 - t0) / 6.0 * (earthPrev_ + 4.0 * earthTerm(alphaMid) + e1);

            double gyroAngle = (1.0 + ge.scale_factor_error) * (earthAngle + sinTheta_ * dAlpha) +
                               (ge.bias_rad_s + biasMarkov_ + biasWalk_ + flicker_.value()) * (t1 - t0);
            if (arwStep > 0) gyroAngle += arwStep * rng_.normal();
            if (markovDrive_ > 0) biasMarkov_ = markovDecay_ * biasMarkov_ + markovDrive_ * rng_.normal();
            if (walkStep > 0) biasWalk_ += walkStep * rng_.normal();
            if (flicker_.active()) flicker_.advance(rng_);

            // Cumulative counter: carry the fraction so that quantisation is never lost.
            gyroFraction_ += gyroAngle / q;
            const double whole = std::floor(gyroFraction_);
            gyroCount_ += static_cast<std::int64_t>(whole);
            gyroFraction_ -= whole;

            t_ = t1;
            alpha_ = alpha1;
            rate_ = r1;
            earthPrev_ = e1;
        }
        // The encoder is latched `latency` after the gyro counter.
        const double alphaEncoder = latency == 0.0 ? alpha_ : alpha_ + rate_ * latency;
        out[written++] = makeSample(alphaEncoder);
        ++index_;
    }
    return written;
}

std::vector<Sample> simulate(const SimulationConfig& config) {
    Simulator sim(config);
    std::vector<Sample> samples(sim.totalSamples());
    sim.generate(samples);
    return samples;
}

}  // namespace nf
