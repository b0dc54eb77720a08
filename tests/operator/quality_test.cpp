// The QA lights: each check turns from good to warning to bad where its threshold says, and
// its advice names the figure.
#include <gtest/gtest.h>

#include "app/operator/quality.h"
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
    o.link.samples = 600000;
    o.rateStability = 0.0005;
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
    ASSERT_EQ(checks.size(), 6);
    for (const QaCheck& c : checks) EXPECT_EQ(c.level, QaLevel::Good) << c.key.toStdString();
    EXPECT_EQ(worstLevel(checks), QaLevel::Good);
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
        {"dropped", [](auto& o, double&) { o.link.dropped = 10; o.link.gaps = 2; },
         [](auto& o, double&) { o.link.dropped = 10000; o.link.gaps = 9; }},
        {"rate_stability", [](auto& o, double&) { o.rateStability = 0.005; },
         [](auto& o, double&) { o.rateStability = 0.02; }},
        {"tilt", [](auto&, double& t) { t = 60.0 * kArcsecToRad; }, [](auto&, double& t) { t = 300.0 * kArcsecToRad; }},
    };
    for (const Case& c : cases) {
        session::SessionOutcome o = healthy();
        double tilt = 5.0 * kArcsecToRad;
        c.amber(o, tilt);
        auto checks = qualityChecks(o, tilt, 30.0 * kDegToRad);
        EXPECT_EQ(level(checks, c.key), QaLevel::Warning) << c.key;
        EXPECT_EQ(worstLevel(checks), QaLevel::Warning) << c.key;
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
