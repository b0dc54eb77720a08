// The quality gate: a clean simulated session passes; a wrong latitude (Earth-rate ratio), a
// gyro far noisier than its profile (sigma against the plan) and a disturbed base (residual
// RMS) each make the result invalid with a reason that names the figure.
#include "core/result_quality.h"

#include <gtest/gtest.h>

#include "core/analysis.h"
#include "core/find_pipeline.h"
#include "session.h"

namespace nf {
namespace {

SimulationConfig session(double arwDegSqrtH, std::uint64_t seed = 3) {
    SimulationConfig c = test::paperSession(226.54, 300.0);
    c.gyro.arw_rad_sqrt_s = arwDegSqrtH * kDegToRad / 60.0;
    c.instrument.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;  // the profile's figure
    c.seed = seed;
    return c;
}

TEST(ResultQuality, ACleanSessionPasses) {
    const SimulationConfig c = session(0.003);
    const FindResult r = test::run(c);
    ASSERT_TRUE(r.valid);
    const QualityVerdict v = judgeQuality(r, c.site, c.instrument, {});
    EXPECT_TRUE(v.valid) << v.reason;
    EXPECT_LT(v.earthRateOff, 0.05);
    EXPECT_LT(v.residualFactor, 1.5);
    EXPECT_LT(v.sigmaFactor, 1.5);
    EXPECT_GT(v.sigmaFactor, 0.5);
}

TEST(ResultQuality, PlannedSigmaIsTheCramerRaoBoundOfTheDataUsed) {
    const SimulationConfig c = session(0.003);
    const FindResult r = test::run(c);
    const double expected = std::sqrt(2.0) * c.instrument.arw_rad_sqrt_s /
                            (kEarthRate * std::cos(c.site.latitude_rad) * std::cos(c.instrument.tilt_rad) *
                             std::sqrt(r.positive.duration_s));
    EXPECT_NEAR(plannedSigma(r, c.site, c.instrument), expected, 1e-12);
    Instrument noArw = c.instrument;
    noArw.arw_rad_sqrt_s = 0;
    EXPECT_TRUE(std::isnan(plannedSigma(r, c.site, noArw)));
}

TEST(ResultQuality, AWrongLatitudeIsInvalid) {
    const SimulationConfig c = session(0.003);
    Site wrong = c.site;
    wrong.latitude_rad = 55.0 * kDegToRad;  // cos 55 / cos 30: ratio 1.51
    FindResult r = estimate(test::simulateEpochs(c), wrong, c.instrument, {});
    ASSERT_TRUE(r.valid);
    const QualityVerdict v = judgeQuality(r, wrong, c.instrument, {});
    EXPECT_FALSE(v.valid);
    EXPECT_NE(v.reason.find("Earth-rate ratio"), std::string::npos) << v.reason;
    applyVerdict(r, v);
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.problem.find("quality check failed"), std::string::npos);
    // A wider band, given by the operator, accepts it.
    QualityLimits wide;
    wide.earthRateTolerance = 0.6;
    r.valid = true;
    EXPECT_TRUE(judgeQuality(r, wrong, c.instrument, wide).valid);
}

TEST(ResultQuality, AGyroTenTimesNoisierThanItsProfileIsInvalid) {
    const SimulationConfig c = session(0.03);
    const FindResult r = test::run(c);
    ASSERT_TRUE(r.valid);
    const QualityVerdict v = judgeQuality(r, c.site, c.instrument, {});
    EXPECT_FALSE(v.valid);
    EXPECT_NE(v.reason.find("sigma"), std::string::npos) << v.reason;
    EXPECT_GT(v.sigmaFactor, 5.0);
}

TEST(ResultQuality, ResidualsFarAboveTheFloorAreInvalid) {
    const SimulationConfig c = session(0.003);
    FindResult r = test::run(c);
    r.residualRms_rad = 4.0 * residualFloor(c.instrument, r.noiseArw_rad_sqrt_s);
    const QualityVerdict v = judgeQuality(r, c.site, c.instrument, {});
    EXPECT_FALSE(v.valid);
    EXPECT_NE(v.reason.find("residual"), std::string::npos) << v.reason;
}

TEST(ResultQuality, LimitsAreValidated) {
    QualityLimits l;
    EXPECT_EQ(validate(l), "");
    l.earthRateTolerance = 0;
    EXPECT_NE(validate(l), "");
    l = {};
    l.sigmaFactor = 0.5;
    EXPECT_NE(validate(l), "");
}

}  // namespace
}  // namespace nf
