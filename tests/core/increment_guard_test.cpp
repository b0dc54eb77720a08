// The increment guard: no clean increment is refused (across seeds, noise, bias, encoder
// noise, spin-up and reversal), the tolerance is the documented sum, and one corrupt gyro
// value in a CSV row or an .nfr block is a counted gap instead of a wrong azimuth (issue 12
// D1: the same recordings gave 60 deg and 150 deg, "valid", before the guard).
#include "core/increment_guard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/find_pipeline.h"
#include "core/recording/binary_recording.h"
#include "core/recording/csv_recording.h"
#include "session.h"

namespace nf {
namespace {

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("nf_guard_" + std::to_string(::getpid()) + "_" + name)).string();
}

SimulationConfig noisySession(std::uint64_t seed) {
    SimulationConfig c = test::paperSession(226.54, 120.0);
    c.seed = seed;
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.gyro.bias_rad_s = 1.0 * kDegToRad / 3600.0;
    c.gyro.scale_factor_error = 100e-6;
    c.table.encoder_noise_rad = 1.0 * kArcsecToRad;
    c.table.periodic = test::paperEq12();
    c.instrument.arw_rad_sqrt_s = c.gyro.arw_rad_sqrt_s;
    return c;
}

TEST(IncrementGuard, RefusesNoCleanIncrement) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        SimulationConfig c = noisySession(seed);
        c.start_at_rest = seed % 2 == 0;
        c.reverse = seed >= 3;
        c.direction = seed == 4 ? -1 : +1;
        std::vector<Epoch> epochs = test::simulateEpochs(c);
        IncrementGuard guard(c.instrument);
        guard.apply(epochs);
        EXPECT_EQ(guard.refused(), 0u) << "seed " << seed;
    }
}

// A noisy or coarse encoder differences its reading noise into every increment's misfit
// (2 s_e^2 sin^2(theta)): with a fixed 5" allowance, 2" of noise had 403 and 5" had 28 737 of
// 120 000 clean increments refused, and every refusal a gap (the azimuth moved 8 and 38 deg).
// The guard learns the noise from the angle's second differences instead, and still refuses a
// corrupt gyro counter there.
TEST(IncrementGuard, ANoisyOrCoarseEncoderIsLearntNotRefused) {
    struct Case {
        double noise_arcsec;
        std::int64_t countsPerTurn;
    };
    for (const Case k : {Case{2.0, 1 << 24}, Case{5.0, 1 << 24}, Case{0.0, 1 << 16}}) {
        SimulationConfig c = noisySession(7);
        c.table.periodic = {};
        c.table.encoder_noise_rad = k.noise_arcsec * kArcsecToRad;
        c.instrument.counts_per_turn = k.countsPerTurn;
        std::vector<Epoch> epochs = test::simulateEpochs(c);
        IncrementGuard guard(c.instrument);
        guard.apply(epochs);
        EXPECT_EQ(guard.refused(), 0u) << k.noise_arcsec << "\" " << k.countsPerTurn;
        // Independent figure: white reading noise s_e gives a step noise of sqrt(2) s_e. (A
        // coarse encoder's rounding is not white at a steady rate, so it is not compared.)
        if (k.noise_arcsec > 0)
            EXPECT_NEAR(guard.encoderDifferenceNoise() / (std::sqrt(2.0) * k.noise_arcsec * kArcsecToRad), 1.0, 0.1)
                << k.noise_arcsec << "\" " << k.countsPerTurn;

        // One corrupt gyro counter (1000 pulses, 466") is still refused on the noisy encoder.
        std::vector<Epoch> corrupt = test::simulateEpochs(c);
        corrupt[60000].pulses += 1000;
        IncrementGuard again(c.instrument);
        again.apply(corrupt);
        EXPECT_EQ(again.refused(), 1u) << k.noise_arcsec << "\" " << k.countsPerTurn;
        EXPECT_TRUE(corrupt[60000].restart);
    }
}

TEST(IncrementGuard, ToleranceIsTheDocumentedSum) {
    Instrument in;
    in.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;  // below the floor of 0.01 deg/sqrt(h)
    const IncrementGuard g(in);
    const double dAngle = 0.01 * kDegToRad, dt = 1e-3;
    const double q = 0.466 * kArcsecToRad, s = 0.5;
    const double expected = (7.2921150e-5 + 100.0 * kDegToRad / 3600.0) * dt + 1e-3 * dAngle * s + 3.0 * q +
                            5.0 * kArcsecToRad * s + 8.0 * (0.01 * kDegToRad / 60.0) * std::sqrt(dt) +
                            // a guard that has not yet seen the encoder assumes 20" of reading noise
                            8.0 * std::sqrt(2.0) * 20.0 * kArcsecToRad * s;
    EXPECT_NEAR(g.tolerance(dAngle, dt), expected, 1e-15);
    // An increment just inside is kept, just outside refused.
    const double pulsesOfTable = dAngle * std::sin(in.tilt_rad) / q;
    const auto inside = static_cast<std::int64_t>(std::floor(pulsesOfTable + 0.9 * expected / q));
    const auto outside = static_cast<std::int64_t>(std::ceil(pulsesOfTable + 1.1 * expected / q));
    IncrementGuard guard(in);
    Epoch a{0.0, 0.0, 0}, b{dt, dAngle, inside}, c{2 * dt, 2 * dAngle, outside};
    EXPECT_TRUE(guard.check(a));
    EXPECT_TRUE(guard.check(b));
    EXPECT_FALSE(b.restart);
    EXPECT_FALSE(guard.check(c));
    EXPECT_TRUE(c.restart);  // the gap: no increment spans the refused one
    EXPECT_EQ(guard.refused(), 1u);
}

TEST(IncrementGuard, NotANumberIsRefused) {
    Instrument in;
    IncrementGuard guard(in);
    Epoch a{0.0, 0.0, 0}, b{1e-3, NAN, 18};
    guard.check(a);
    EXPECT_FALSE(guard.check(b));
}

struct Recording {
    SimulationConfig config;
    std::vector<Sample> samples;
    FindResult clean;
};

Recording cleanRecording() {
    Recording r;
    r.config = test::paperSession(226.54, 300.0);
    r.config.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    r.config.instrument.arw_rad_sqrt_s = r.config.gyro.arw_rad_sqrt_s;
    r.samples = simulate(r.config);
    return r;
}

TEST(IncrementGuard, OneCorruptCsvPulsesValueIsAGap) {
    Recording rec = cleanRecording();
    EpochBuilder builder(rec.config.instrument.counts_per_turn);
    std::vector<Epoch> epochs = builder.convert(rec.samples);
    const std::string cleanPath = tempPath("clean.csv"), badPath = tempPath("bad.csv");
    ASSERT_EQ(writeCsvRecording(cleanPath, epochs), "");
    epochs[123457].pulses = 1000000;  // the mutation
    ASSERT_EQ(writeCsvRecording(badPath, epochs), "");
    const PipelineRun clean = runFinder(cleanPath, rec.config.site, rec.config.instrument, {}, 2);
    const PipelineRun bad = runFinder(badPath, rec.config.site, rec.config.instrument, {}, 2);
    std::filesystem::remove(cleanPath);
    std::filesystem::remove(badPath);
    ASSERT_TRUE(clean.result.valid && bad.result.valid) << bad.result.problem;
    EXPECT_EQ(clean.link.implausible, 0u);
    EXPECT_EQ(bad.link.implausible, 1u);
    // One increment less: the azimuth moves by far less than its sigma.
    EXPECT_LT(std::abs(std::remainder(bad.result.azimuth_rad - clean.result.azimuth_rad, kTwoPi)),
              0.1 * clean.result.sigma_rad);
    EXPECT_LT(std::abs(test::azimuthError(bad.result, rec.config)), 3.0 * bad.result.sigma_rad);
    EXPECT_NEAR(bad.result.earthRateRatio, 1.0, 0.05);
}

TEST(IncrementGuard, OneCorruptNfrCounterIsAGap) {
    Recording rec = cleanRecording();
    RecordingHeader header;
    header.source = "simulator";
    header.site = rec.config.site;
    header.instrument = rec.config.instrument;
    const std::string cleanPath = tempPath("clean.nfr"), badPath = tempPath("bad.nfr");
    ASSERT_EQ(writeBinaryRecording(cleanPath, header, rec.samples), "");
    rec.samples[200001].gyro_count = 0x80000000u;  // the mutation, in a block with a valid CRC
    ASSERT_EQ(writeBinaryRecording(badPath, header, rec.samples), "");
    const PipelineRun clean = runFinder(cleanPath, rec.config.site, rec.config.instrument, {}, 1);
    const PipelineRun bad = runFinder(badPath, rec.config.site, rec.config.instrument, {}, 1);
    std::vector<ResidualPoint> points;
    EXPECT_EQ(residualsOf(badPath, rec.config.site, rec.config.instrument, {}, bad, 1000, points), "");
    std::filesystem::remove(cleanPath);
    std::filesystem::remove(badPath);
    ASSERT_TRUE(clean.result.valid && bad.result.valid) << bad.result.problem;
    EXPECT_EQ(clean.link.implausible, 0u);
    EXPECT_EQ(bad.link.implausible, 2u);  // the jump to the corrupt value and the one back
    EXPECT_LT(std::abs(std::remainder(bad.result.azimuth_rad - clean.result.azimuth_rad, kTwoPi)),
              0.1 * clean.result.sigma_rad);
    EXPECT_NEAR(bad.result.earthRateRatio, 1.0, 0.05);
    // The residuals do not carry the spike either (1 s block means, deg/h).
    double worst = 0;
    for (const ResidualPoint& p : points) worst = std::max(worst, std::abs(p.residual_rad_s));
    EXPECT_LT(worst * 180.0 / kPi * 3600.0, 50.0);
}

}  // namespace
}  // namespace nf
