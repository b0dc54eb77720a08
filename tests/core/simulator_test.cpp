// The simulator against the paper's eq. (1) and against closed-form integrals, written here
// independently of the simulator's own 3-D geometry and Simpson integration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/epoch_builder.h"
#include "core/simulator.h"
#include "session.h"

namespace nf {
namespace {

double eq1(double omega, double theta, double lat, double alpha, double phi) {
    return omega * std::sin(theta) + kEarthRate * std::sin(lat) * std::sin(theta) +
           kEarthRate * std::cos(lat) * std::cos(theta) * std::cos(alpha + phi);
}

TEST(Simulator, GyroInputRateIsEquationOneWhenLevel) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 200; ++i) {
        SimulationConfig c;
        c.site.latitude_rad = (u(rng) * 170 - 85) * kDegToRad;
        c.instrument.tilt_rad = u(rng) * 80 * kDegToRad;
        c.azimuth_rad = u(rng) * kTwoPi;
        const Simulator sim(c);
        const double alpha = u(rng) * 40 - 20, omega = u(rng) - 0.5;
        EXPECT_NEAR(sim.gyroInputRate(alpha, omega),
                    eq1(omega, c.instrument.tilt_rad, c.site.latitude_rad, alpha, c.azimuth_rad),
                    1e-18 + 1e-15 * std::abs(omega));
    }
}

TEST(Simulator, LevelTiltPerturbsTheEarthTermBySmallAngles) {
    SimulationConfig c = test::paperSession(100.0, 1);
    c.table.level_tilt_x_rad = 30.0 * kArcsecToRad;
    c.table.level_tilt_y_rad = -20.0 * kArcsecToRad;
    const Simulator tilted(c);
    double maxDiff = 0.0;
    for (int i = 0; i < 360; ++i) {
        const double a = i * kDegToRad;
        const double d =
            tilted.gyroInputRate(a, 0.0) - eq1(0.0, c.instrument.tilt_rad, c.site.latitude_rad, a, c.azimuth_rad);
        maxDiff = std::max(maxDiff, std::abs(d));
    }
    const double tilt = std::hypot(30.0, 20.0) * kArcsecToRad;
    EXPECT_GT(maxDiff, 0.1 * kEarthRate * tilt);   // the tilt is felt...
    EXPECT_LT(maxDiff, 1.01 * kEarthRate * tilt);  // ...but only to first order in the tilt
}

TEST(Simulator, PulseCounterIntegratesTheClosedFormWithinOnePulse) {
    // Constant rate, noise-free: the gyro angle is sin(theta)*Omega*T + w sinL sin(theta) T +
    // w cosL cos(theta) (sin(Omega T + a0 + phi) - sin(a0 + phi)) / Omega.
    SimulationConfig c = test::paperSession(226.54, 300);
    c.start_angle_rad = 0.7;
    const std::vector<Sample> s = simulate(c);
    std::int64_t pulses = 0;
    for (std::size_t i = 1; i < s.size(); ++i)
        pulses += static_cast<std::int32_t>(s[i].gyro_count - s[i - 1].gyro_count);
    const double w = 10.0 * kDegToRad, t = 300.0, th = kPi / 6, lat = kPi / 6, a0 = 0.7, phi = c.azimuth_rad;
    const double angle =
        std::sin(th) * w * t + kEarthRate * std::sin(lat) * std::sin(th) * t +
        kEarthRate * std::cos(lat) * std::cos(th) * (std::sin(w * t + a0 + phi) - std::sin(a0 + phi)) / w;
    EXPECT_NEAR(static_cast<double>(pulses) * c.instrument.scale_factor_rad, angle, c.instrument.scale_factor_rad);
}

TEST(Simulator, EncoderReportsAngleWithPeriodicErrorAndIndexOncePerTurn) {
    SimulationConfig c = test::paperSession(10.0, 100);
    c.table.periodic = test::paperEq12();
    const std::vector<Sample> s = simulate(c);
    const double radPerCount = kTwoPi / static_cast<double>(c.instrument.counts_per_turn);
    int indexFlags = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double trueAngle = 10.0 * kDegToRad * static_cast<double>(i) * 1e-3;
        const double measured = static_cast<double>(static_cast<std::int32_t>(s[i].encoder_count)) * radPerCount;
        ASSERT_NEAR(measured - trueAngle, c.table.periodic(trueAngle), 1.01 * radPerCount) << i;
        if (s[i].flags & kFlagIndex) ++indexFlags;
    }
    EXPECT_EQ(indexFlags, 2);  // 1000 deg of rotation passes the index twice
}

TEST(Simulator, SameSeedSameRecordingOtherSeedOther) {
    SimulationConfig c = test::paperSession(10.0, 10);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.table.encoder_noise_rad = 0.1 * kArcsecToRad;
    const std::vector<Sample> a = simulate(c), b = simulate(c);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Sample)), 0);
    c.seed = 2;
    const std::vector<Sample> other = simulate(c);
    EXPECT_NE(std::memcmp(a.data(), other.data(), a.size() * sizeof(Sample)), 0);
}

TEST(Simulator, ChunkedGenerationEqualsWhole) {
    SimulationConfig c = test::paperSession(10.0, 20);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    const std::vector<Sample> whole = simulate(c);
    Simulator sim(c);
    std::vector<Sample> pieces;
    std::vector<Sample> buf(777);
    while (!sim.finished()) {
        const std::size_t n = sim.generate(buf);
        pieces.insert(pieces.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
    }
    ASSERT_EQ(pieces.size(), whole.size());
    EXPECT_EQ(std::memcmp(pieces.data(), whole.data(), whole.size() * sizeof(Sample)), 0);
}

TEST(Simulator, ArwHasTheConfiguredDensity) {
    // Per-sample gyro angle noise must have variance N^2*dt; quantisation adds Q^2/6 to the
    // variance of a difference of sums over blocks, which long blocks make negligible.
    SimulationConfig c = test::paperSession(0.0, 200);
    c.gyro.arw_rad_sqrt_s = 0.01 * kDegToRad / 60.0;
    SimulationConfig quiet = c;
    quiet.gyro.arw_rad_sqrt_s = 0.0;
    const std::vector<Sample> noisy = simulate(c), clean = simulate(quiet);
    constexpr std::size_t kBlock = 2000;  // 2 s
    double sum2 = 0.0;
    int blocks = 0;
    for (std::size_t i = kBlock; i < noisy.size(); i += kBlock) {
        const auto dn = static_cast<std::int32_t>(noisy[i].gyro_count - noisy[i - kBlock].gyro_count);
        const auto dc = static_cast<std::int32_t>(clean[i].gyro_count - clean[i - kBlock].gyro_count);
        const double d = (dn - dc) * c.instrument.scale_factor_rad;
        sum2 += d * d;
        ++blocks;
    }
    const double expected = c.gyro.arw_rad_sqrt_s * c.gyro.arw_rad_sqrt_s * 2.0;
    EXPECT_NEAR(sum2 / blocks / expected, 1.0, 4.0 * std::sqrt(2.0 / blocks) + 0.05);
}

TEST(Simulator, RateProfileHonoursAccelerationAndReversal) {
    SimulationConfig c = test::paperSession(0.0, 60);
    c.start_at_rest = true;
    c.reverse = true;
    c.table.acceleration_rad_s2 = 5.0 * kDegToRad;
    Simulator sim(c);
    std::vector<Sample> one(1);
    double previous = 0.0, maxStep = 0.0;
    sim.generate(one);
    EXPECT_EQ(sim.trueRate(), 0.0);
    while (!sim.finished()) {
        sim.generate(one);
        maxStep = std::max(maxStep, std::abs(sim.trueRate() - previous));
        previous = sim.trueRate();
    }
    EXPECT_LE(maxStep, 5.0 * kDegToRad * 1e-3 * 1.0001);
    EXPECT_NEAR(sim.trueRate(), -10.0 * kDegToRad, 1e-12);
}

TEST(Simulator, RawCountersWrapAndDifferencesSurvive) {
    SimulationConfig c = test::paperSession(0.0, 2);
    const std::vector<Sample> plain = simulate(c);
    c.gyro_counter_start = 0xFFFFFFFFu - 100u;
    const std::vector<Sample> s = simulate(c);
    ASSERT_LT(s.back().gyro_count, s.front().gyro_count);  // the raw counter wrapped
    EpochBuilder a(c.instrument.counts_per_turn), b(c.instrument.counts_per_turn);
    const std::vector<Epoch> ea = a.convert(plain), eb = b.convert(s);
    ASSERT_EQ(ea.size(), eb.size());
    for (std::size_t i = 0; i < ea.size(); ++i) ASSERT_EQ(ea[i].pulses, eb[i].pulses) << i;
}

}  // namespace
}  // namespace nf
