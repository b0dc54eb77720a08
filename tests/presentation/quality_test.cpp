// The QA lights: each check turns from good to warning to bad where its threshold says, and
// its advice names the figure.
#include <gtest/gtest.h>

#include "app/presentation/quality.h"
#include "core/constants.h"
#include "qt_wait.h"

namespace nf::op {
namespace {

session::SessionOutcome healthy() {
    session::SessionOutcome o;
    o.state = session::SessionState::Done;
    o.result.valid = true;
    o.result.earthRateRatio = 1.002;
    o.instrument.sample_rate_hz = 1000.0;
    o.instrument.scale_factor_rad = 0.466 * kArcsecToRad;
    o.result.noiseArw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    // Exactly the model's floor: quantisation of two readings plus white noise over 1 ms.
    const double q = o.instrument.scale_factor_rad, n = o.result.noiseArw_rad_sqrt_s;
    o.result.residualRms_rad = std::sqrt(q * q / 6.0 + n * n * 1e-3);
    // Sigma as planned: the Cramer-Rao bound for the profile's ARW over the data used.
    o.instrument.arw_rad_sqrt_s = n;
    o.instrument.tilt_rad = 30.0 * kDegToRad;
    o.result.positive.valid = true;
    o.result.positive.duration_s = 600.0;
    o.result.sigma_rad = 1.1 * std::sqrt(2.0) * n /
                         (kEarthRate * std::cos(30.0 * kDegToRad) * std::cos(30.0 * kDegToRad) * std::sqrt(600.0));
    o.link.samples = 600000;
    o.rateStability = 0.0005;
    o.harmonics.tested = true;
    o.harmonics.statistic = 8.0;
    o.harmonics.threshold = 29.6;
    return o;
}

QaLevel level(const QList<QaCheck>& checks, const QString& key) {
    for (const QaCheck& c : checks)
        if (c.key == key) return c.level;
    ADD_FAILURE() << "no check " << key.toStdString();
    return QaLevel::Unknown;
}

TEST(Quality, AHealthySessionIsGreenEverywhere) {
    test::qtApp();
    const auto checks = qualityChecks(healthy(), 5.0 * kArcsecToRad, 30.0 * kDegToRad);
    ASSERT_EQ(checks.size(), 10);
    for (const QaCheck& c : checks)
        if (c.key != "turntable") EXPECT_EQ(c.level, QaLevel::Good) << c.key.toStdString();
}

TEST(Quality, EachCheckTurnsAmberThenRed) {
    test::qtApp();
    struct Case {
        const char* key;
        std::function<void(session::SessionOutcome&, double&)> amber, red;
    };
    const std::vector<Case> cases = {
        {"earth_rate", [](auto& o, double&) { o.result.earthRateRatio = 1.08; },
         [](auto& o, double&) { o.result.earthRateRatio = 0.8; }},
        {"residual", [](auto& o, double&) { o.result.residualRms_rad *= 2.0; },
         [](auto& o, double&) { o.result.residualRms_rad *= 4.0; }},
        {"encoder_noise", [](auto& o, double&) { o.result.encoderNoise_rad = 8.0 * kArcsecToRad; },
         [](auto& o, double&) { o.result.encoderNoise_rad = 30.0 * kArcsecToRad; }},
        {"dropped",
         [](auto& o, double&) {
             o.link.dropped = 10;
             o.link.gaps = 2;
         },
         [](auto& o, double&) {
             o.link.dropped = 10000;
             o.link.gaps = 9;
         }},
        {"rate_stability", [](auto& o, double&) { o.rateStability = 0.005; },
         [](auto& o, double&) { o.rateStability = 0.02; }},
        {"tilt", [](auto&, double& t) { t = 60.0 * kArcsecToRad; }, [](auto&, double& t) { t = 300.0 * kArcsecToRad; }},
        {"sigma", [](auto& o, double&) { o.result.sigma_rad *= 2.0; },
         [](auto& o, double&) { o.result.sigma_rad *= 4.0; }},
    };
    for (const Case& c : cases) {
        session::SessionOutcome o = healthy();
        double tilt = 5.0 * kArcsecToRad;
        c.amber(o, tilt);
        auto checks = qualityChecks(o, tilt, 30.0 * kDegToRad);
        EXPECT_EQ(level(checks, c.key), QaLevel::Warning) << c.key;
        for (const QaCheck& k : checks)
            if (k.key != c.key && k.key != "turntable")
                EXPECT_EQ(k.level, QaLevel::Good) << c.key << " " << k.key.toStdString();
        o = healthy();
        tilt = 5.0 * kArcsecToRad;
        c.red(o, tilt);
        checks = qualityChecks(o, tilt, 30.0 * kDegToRad);
        EXPECT_EQ(level(checks, c.key), QaLevel::Bad) << c.key;
        for (const QaCheck& k : checks) {
            if (k.key == c.key) {
                EXPECT_FALSE(k.advice.isEmpty());
            }
        }
    }
}

TEST(Quality, ImplausibleIncrementsAreAmber) {
    test::qtApp();
    session::SessionOutcome o = healthy();
    o.link.implausible = 2;
    const auto checks = qualityChecks(o, 5.0 * kArcsecToRad, 30.0 * kDegToRad);
    EXPECT_EQ(level(checks, "implausible"), QaLevel::Warning);
}

TEST(Quality, TheRedThresholdsAreTheGatesLimits) {
    test::qtApp();
    session::SessionOutcome o = healthy();
    o.result.earthRateRatio = 1.2;  // red by default (0.15) ...
    EXPECT_EQ(level(qualityChecks(o, 0.0, 30.0 * kDegToRad), "earth_rate"), QaLevel::Bad);
    QualityLimits wide;
    wide.earthRateTolerance = 0.3;  // ... amber with a wider band
    EXPECT_EQ(level(qualityChecks(o, 0.0, 30.0 * kDegToRad, wide), "earth_rate"), QaLevel::Warning);
    // The same figure the gate refuses is judged, not "no result": a rejected estimate is red.
    session::SessionOutcome refused = healthy();
    refused.rejected = refused.result;
    refused.rejected->earthRateRatio = 1.3;
    refused.result.valid = false;
    EXPECT_EQ(level(qualityChecks(refused, 0.0, 30.0 * kDegToRad), "earth_rate"), QaLevel::Bad);
}

TEST(Quality, AnUncompensatedOneDirectionSessionIsAmberWithThePredictedBias) {
    test::qtApp();
    session::SessionOutcome o = healthy();
    o.instrument.table_rate_rad_s = 10.0 * kDegToRad;
    // Without a calibration: amber, bias unknown.
    EXPECT_EQ(level(qualityChecks(o, 0.0, 30.0 * kDegToRad), "turntable"), QaLevel::Warning);
    // With the paper's calibration: amber, and the bound is eq. 11's envelope.
    HarmonicSeries paper(0.0, {{1, -2.2607 * kArcsecToRad, -0.8042 * kArcsecToRad}});
    const auto checks = qualityChecks(o, 0.0, 30.0 * kDegToRad, {}, paper);
    const double a = std::hypot(2.2607, 0.8042) * kArcsecToRad;
    const double bound =
        std::asin(a * std::tan(30.0 * kDegToRad) * 10.0 * kDegToRad / (kEarthRate * std::cos(30.0 * kDegToRad)));
    for (const QaCheck& c : checks)
        if (c.key == "turntable") {
            EXPECT_EQ(c.level, QaLevel::Warning);
            EXPECT_TRUE(c.advice.contains(QString::number(std::lround(bound * kRadToArcsec))))
                << c.advice.toStdString();
        }
    // Compensated, or a reversal: green.
    o.compensated = true;
    EXPECT_EQ(level(qualityChecks(o, 0.0, 30.0 * kDegToRad, {}, paper), "turntable"), QaLevel::Good);
    o.compensated = false;
    o.result.reversal = true;
    EXPECT_EQ(level(qualityChecks(o, 0.0, 30.0 * kDegToRad, {}, paper), "turntable"), QaLevel::Good);
}

TEST(Quality, SignificantEncoderHarmonicsAreFlagged) {
    test::qtApp();
    session::SessionOutcome o = healthy();
    EXPECT_EQ(level(qualityChecks(o, 0.0, 30.0 * kDegToRad), "harmonics"), QaLevel::Good);
    o.harmonics.significant = true;
    o.harmonics.strongestOrder = 2;
    o.harmonics.strongestAmplitude_rad = 1.69 * kArcsecToRad;
    const auto checks = qualityChecks(o, 0.0, 30.0 * kDegToRad);
    EXPECT_EQ(level(checks, "harmonics"), QaLevel::Bad);  // one direction, uncompensated
    o.result.reversal = true;
    EXPECT_EQ(level(qualityChecks(o, 0.0, 30.0 * kDegToRad), "harmonics"), QaLevel::Warning);
}

TEST(Quality, WithoutAResultTheChecksAreUnknown) {
    test::qtApp();
    const auto checks = qualityChecks(session::SessionOutcome{}, NAN, 0.5);
    for (const QaCheck& c : checks) EXPECT_EQ(c.level, QaLevel::Unknown) << c.key.toStdString();
}

}  // namespace
}  // namespace nf::op

namespace nf::op {
namespace {

TEST(Quality, ANoisyEncoderIsNotTakenForADisturbedBase) {
    test::qtApp();
    // 2" of white reading noise adds 2*(sin(theta)*2")^2 to each increment's residual.
    session::SessionOutcome o = healthy();
    o.result.encoderNoise_rad = 2.0 * kArcsecToRad;
    const double q = o.instrument.scale_factor_rad, n = o.result.noiseArw_rad_sqrt_s;
    const double e = std::sin(o.instrument.tilt_rad) * o.result.encoderNoise_rad;
    o.result.residualRms_rad = std::sqrt(q * q / 6.0 + 2.0 * e * e + n * n * 1e-3);
    const auto checks = qualityChecks(o, 5.0 * kArcsecToRad, 30.0 * kDegToRad);
    EXPECT_EQ(level(checks, "residual"), QaLevel::Good);
    EXPECT_EQ(level(checks, "encoder_noise"), QaLevel::Good);
}

}  // namespace
}  // namespace nf::op
