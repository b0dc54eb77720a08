// Gyro characterisation against independent references: the Allan variance of white rate
// noise in closed form, and the fitted figures of a simulated gyro (ARW, Gauss-Markov bias,
// rate random walk) against the truth the simulator was given.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/allan_deviation.h"
#include "core/random.h"
#include "session.h"

namespace nf {
namespace {

TEST(AllanDeviation, WhiteRateNoiseFollowsNOverRootTau) {
    // x = integral of white rate noise of density N: sigma(tau) = N/sqrt(tau), exactly.
    Random rng(5);
    const double n = 1e-4, tau0 = 0.01;
    std::vector<double> x(200000, 0.0);
    for (std::size_t i = 1; i < x.size(); ++i) x[i] = x[i - 1] + n * std::sqrt(tau0) * rng.normal();
    const auto points = overlappingAllanDeviation(x, tau0);
    ASSERT_GT(points.size(), 10u);
    for (const AllanPoint& p : points) {
        const double truth = n / std::sqrt(p.tau_s);
        EXPECT_LE(p.low_rad_s, truth * 1.02) << p.tau_s;  // the 95 % interval holds the truth
        EXPECT_GE(p.high_rad_s, truth * 0.98) << p.tau_s;
        EXPECT_LT(p.low_rad_s, p.adev_rad_s);
        EXPECT_GT(p.high_rad_s, p.adev_rad_s);
    }
    const AllanFit fit = fitAllan(points);
    EXPECT_TRUE(fit.arw.resolved);
    EXPECT_LE(fit.arw.low, n);
    EXPECT_GE(fit.arw.high, n);
}

TEST(AllanDeviation, FittedFiguresOfASimulatedGyroHoldTheTruth) {
    // One hour on the turning table (the table and Earth terms removed), ARW and rate random
    // walk; the pulse quantisation is there too (the slope -1 part).
    SimulationConfig c = test::paperSession(120.0, 3600.0);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.gyro.rate_random_walk_rad_s_sqrt_s = 2e-3 * kDegToRad / 3600.0;  // deg/h/sqrt(s): above the ARW beyond ~100 s
    c.seed = 31;
    const GyroRecord rec = gyroRecord(test::simulateEpochs(c), c.site, c.instrument);
    ASSERT_TRUE(rec.problem.empty()) << rec.problem;
    const AllanFit fit = fitAllan(overlappingAllanDeviation(rec.angle, rec.tau0));
    auto show = [](const char* name, const NoiseFigure& f, double truth, double unit) {
        std::printf("%s: fitted %.4g [%.4g, %.4g], truth %.4g\n", name, f.value / unit, f.low / unit, f.high / unit,
                    truth / unit);
    };
    show("ARW deg/sqrt(h)", fit.arw, c.gyro.arw_rad_sqrt_s, kDegToRad / 60.0);
    show("RRW deg/h/sqrt(s)", fit.rateRandomWalk, c.gyro.rate_random_walk_rad_s_sqrt_s, kDegToRad / 3600.0);
    EXPECT_TRUE(fit.arw.resolved);
    EXPECT_TRUE(fit.arw.low <= c.gyro.arw_rad_sqrt_s && c.gyro.arw_rad_sqrt_s <= fit.arw.high);
    // One hour holds few long averaging times: the rate walk's interval is wide (it need not
    // clear zero), but it holds the truth.
    EXPECT_TRUE(fit.rateRandomWalk.low <= c.gyro.rate_random_walk_rad_s_sqrt_s &&
                c.gyro.rate_random_walk_rad_s_sqrt_s <= fit.rateRandomWalk.high);
}

}  // namespace
}  // namespace nf
