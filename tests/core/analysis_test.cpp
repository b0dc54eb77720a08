// Analysis figures against docs/design.md's worked examples and the paper's Fig. 2.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis.h"
#include "session.h"

namespace nf {
namespace {

TEST(Analysis, CramerRaoMatchesTheDesignExamples) {
    const double lat = 30 * kDegToRad, tilt = 30 * kDegToRad;
    // N = 0.003 deg/sqrt(h), 10 minutes: 190"; ten times better gyro: 19".
    const double n = 0.003 * kDegToRad / 60.0;
    EXPECT_NEAR(cramerRaoSigma(n, lat, tilt, 600) * kRadToArcsec, 190.0, 0.5);
    EXPECT_NEAR(cramerRaoSigma(n / 10, lat, tilt, 600) * kRadToArcsec, 19.0, 0.05);
    // Quadrupling the time halves sigma, and the inverse gives the time back.
    EXPECT_NEAR(cramerRaoSigma(n, lat, tilt, 2400) / cramerRaoSigma(n, lat, tilt, 600), 0.5, 1e-12);
    EXPECT_NEAR(durationForSigma(n, lat, tilt, cramerRaoSigma(n, lat, tilt, 600)), 600.0, 1e-9);
}

TEST(Analysis, PredictedBiasIsPointFourFourThreeDegreesPerArcsecond) {
    const HarmonicSeries oneArcsec(0.0, {{1, 1.0 * kArcsecToRad, 0.0}});
    const double lat = 30 * kDegToRad, tilt = 30 * kDegToRad, omega = 10 * kDegToRad;
    EXPECT_NEAR(predictedMaxBias(oneArcsec, lat, tilt, omega) * kRadToDeg, 0.443, 0.0005);
    // Independent of anything but the first harmonic and the geometry.
    const HarmonicSeries withHigher(5.0 * kArcsecToRad,
                                    {{1, 1.0 * kArcsecToRad, 0.0}, {2, 3.0 * kArcsecToRad, 1.0 * kArcsecToRad}});
    EXPECT_DOUBLE_EQ(predictedMaxBias(withHigher, lat, tilt, omega), predictedMaxBias(oneArcsec, lat, tilt, omega));
    // Flips with the direction of rotation.
    EXPECT_NEAR(predictedBias(oneArcsec, 1.0, lat, tilt, -omega), -predictedBias(oneArcsec, 1.0, lat, tilt, omega),
                1e-15);
}

TEST(Analysis, SimulatedFig2CurveFollowsTheAnalyticCurve) {
    SimulationConfig base = test::paperSession(0.0, 108);  // 3 whole turns
    const HarmonicSeries series(0.0, {{1, -2.2607 * kArcsecToRad, -0.8042 * kArcsecToRad}});
    std::vector<BiasPoint> curve =
        biasCurve(series, base.site.latitude_rad, base.instrument.tilt_rad, base.instrument.table_rate_rad_s, 8);
    ASSERT_EQ(curve.size(), 8u);
    simulateBiasCurve(curve, series, base);
    const double maxBias =
        predictedMaxBias(series, base.site.latitude_rad, base.instrument.tilt_rad, base.instrument.table_rate_rad_s);
    for (const BiasPoint& p : curve) {
        ASSERT_FALSE(std::isnan(p.simulated_rad));
        EXPECT_NEAR(p.simulated_rad, p.analytic_rad, 0.03 * maxBias) << p.azimuth_rad * kRadToDeg;
    }
}

}  // namespace
}  // namespace nf
