// Detecting an uncalibrated turntable from the residuals (issue 11): harmonics k >= 2 of the
// encoder error are structure at k times the table rate. The paper's eq. 12 uncompensated is
// flagged; an ideal encoder is not; compensated with its own calibration it is not; and over
// many seeds an ideal encoder is flagged no more often than the stated false-alarm rate allows.
#include "core/turntable_harmonics.h"

#include <gtest/gtest.h>

#include "session.h"

namespace nf {
namespace {

SimulationConfig config(std::uint64_t seed, bool eq12, double duration = 300.0) {
    SimulationConfig c = test::paperSession(226.54, duration);
    c.seed = seed;
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    if (eq12) c.table.periodic = test::paperEq12();
    return c;
}

TurntableHarmonicsVerdict verdict(const SimulationConfig& c, const HarmonicSeries& compensation) {
    TurntableHarmonicsTest t(c.instrument, c.site, compensation);
    t.add(test::simulateEpochs(c));
    return t.result();
}

TEST(TurntableHarmonics, ChiSquareQuantileMatchesTables) {
    // Table values (Abramowitz & Stegun 26.8): chi2_{0.999}(10) = 29.588, chi2_{0.95}(4) = 9.488,
    // chi2_{0.99}(20) = 37.566.
    EXPECT_NEAR(chiSquareQuantile(10, 1e-3), 29.588, 0.3);
    EXPECT_NEAR(chiSquareQuantile(4, 0.05), 9.488, 0.1);
    EXPECT_NEAR(chiSquareQuantile(20, 0.01), 37.566, 0.2);
}

TEST(TurntableHarmonics, ThePapersTurntableUncompensatedIsFlagged) {
    const SimulationConfig c = config(1, true);
    const TurntableHarmonicsVerdict v = verdict(c, {});
    ASSERT_TRUE(v.tested);
    EXPECT_TRUE(v.significant) << v.statistic << " vs " << v.threshold;
    // The strongest is eq. 12's k = 2 (1.69"), recovered in size.
    EXPECT_EQ(v.strongestOrder, 2);
    EXPECT_NEAR(v.strongestAmplitude_rad * kRadToArcsec, std::hypot(0.0953, 1.6863), 0.3);
}

TEST(TurntableHarmonics, AnIdealEncoderAndACompensatedOneAreNot) {
    const SimulationConfig ideal = config(2, false);
    const TurntableHarmonicsVerdict a = verdict(ideal, {});
    ASSERT_TRUE(a.tested);
    EXPECT_FALSE(a.significant) << a.statistic << " vs " << a.threshold;
    const SimulationConfig eq12 = config(3, true);
    const TurntableHarmonicsVerdict b = verdict(eq12, test::paperEq12());
    ASSERT_TRUE(b.tested);
    EXPECT_FALSE(b.significant) << b.statistic << " vs " << b.threshold;
}

TEST(TurntableHarmonics, NoFalseFlagsAcrossSeedsAtTheStatedRate) {
    // 40 ideal-encoder sessions of 2 minutes (reversals and spin-ups among them): at a
    // false-alarm rate of 1e-3 the chance of even one flag is 4 %; of two, under 0.1 %.
    int flagged = 0;
    double sum = 0;
    for (std::uint64_t seed = 100; seed < 140; ++seed) {
        SimulationConfig c = config(seed, false, 120.0);
        c.reverse = seed % 3 == 0;
        c.start_at_rest = seed % 5 == 0;
        const TurntableHarmonicsVerdict v = verdict(c, {});
        ASSERT_TRUE(v.tested) << seed;
        flagged += v.significant ? 1 : 0;
        sum += v.statistic;
    }
    EXPECT_LE(flagged, 1);
    // The statistic is not degenerate: its mean is of the order of its degrees of freedom
    // (at most that: the differenced quantisation makes the test conservative).
    EXPECT_GT(sum / 40, 1.0);
    EXPECT_LT(sum / 40, 2.0 * 2 * (TurntableHarmonicsTest::kMaxOrder - 1));
}

}  // namespace
}  // namespace nf
