// Residual series: after the fit only noise is left, at the level the error model predicts.
#include <gtest/gtest.h>

#include <cmath>

#include "core/residuals.h"
#include "session.h"

namespace nf {
namespace {

TEST(ResidualSeries, OneSecondMeansShowWhiteNoisePlusTelescopedQuantisation) {
    SimulationConfig c = test::paperSession(80.0, 300);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    const std::vector<Epoch> epochs = test::simulateEpochs(c);
    const FindResult r = estimate(epochs, c.site, c.instrument, {});
    ASSERT_TRUE(r.valid);
    ResidualSeries series(c.site, c.instrument, {}, r, epochs.front().time_s, 1000);
    series.add(epochs);
    const std::vector<ResidualPoint> points = series.points();
    ASSERT_EQ(points.size(), 300u);
    double sum = 0.0, sum2 = 0.0;
    for (const ResidualPoint& p : points) {
        EXPECT_EQ(p.direction, 1);
        sum += p.residual_rad_s;
        sum2 += p.residual_rad_s * p.residual_rad_s;
    }
    const double mean = sum / 300.0, rms = std::sqrt(sum2 / 300.0);
    // Over T = 1 s: white noise N/sqrt(T); the block's quantisation telescopes to
    // Q*(v0 - v1)/T with variance Q^2/6/T^2.
    const double q = c.instrument.scale_factor_rad;
    const double expected = std::sqrt(c.gyro.arw_rad_sqrt_s * c.gyro.arw_rad_sqrt_s + q * q / 6.0);
    EXPECT_NEAR(rms / expected, 1.0, 0.15);
    EXPECT_LT(std::abs(mean), 4.0 * expected / std::sqrt(300.0));
    // The residuals of a fit are orthogonal to its signal: no Earth-rate modulation is left.
    double c1 = 0.0, s1 = 0.0;
    for (const ResidualPoint& p : points) {
        const double a = 10.0 * kDegToRad * p.time_s;
        c1 += p.residual_rad_s * std::cos(a + c.azimuth_rad);
        s1 += p.residual_rad_s * std::sin(a + c.azimuth_rad);
    }
    EXPECT_LT(std::hypot(c1, s1) / 300.0, 4.0 * expected / std::sqrt(150.0));
}

}  // namespace
}  // namespace nf

namespace nf {
namespace {

// The live edge and the end of a run: a block cut short carries the quantisation of its own
// length, Q*(v0 - v1)/T_partial (up to Q/dt = 466 deg/h for one 1 kHz increment), while a
// block of at least half the block length is bounded by Q/(T_block/2). No point may exceed it.
TEST(ResidualSeries, NoPartialBlockSpikeAtTheEdgeOfTheData) {
    const double q = test::paperSession().instrument.scale_factor_rad;
    for (const double duration : {30.003, 30.0015, 30.0007, 12.25}) {
        SimulationConfig c = test::paperSession(80.0, duration);
        c.gyro.arw_rad_sqrt_s = 0.0;  // what is left is the quantisation alone
        const std::vector<Epoch> epochs = test::simulateEpochs(c);
        const FindResult r = estimate(epochs, c.site, c.instrument, {});
        ASSERT_TRUE(r.valid);
        // Fed in pieces, as the live plots feed it, and read after each piece.
        ResidualSeries series(c.site, c.instrument, {}, r, epochs.front().time_s, 1000);
        const std::span<const Epoch> all(epochs);
        for (std::size_t from = 0; from < all.size(); from += 777) {
            series.add(all.subspan(from, std::min<std::size_t>(777, all.size() - from)));
            for (const ResidualPoint& p : series.points())
                ASSERT_LT(std::abs(p.residual_rad_s), 2.0 * q / 1.0 * 1.05 + 1e-9)
                    << "duration " << duration << " s, point at " << p.time_s << " s";
        }
        // Whole blocks are all kept.
        EXPECT_GE(series.points().size(), static_cast<std::size_t>(std::floor(duration)));
    }
}

}  // namespace
}  // namespace nf
