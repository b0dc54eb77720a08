// Gyro characterisation against independent references: the Allan variance of white rate
// noise in closed form; the simulator's flicker bias against its power spectrum and against
// the flicker floor 0.664*B; and the fitted figures of a simulated gyro (ARW, flicker bias
// instability, rate random walk) against the truth the simulator was given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/allan_deviation.h"
#include "core/random.h"
#include "core/simulator_flicker.h"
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

// The Allan variance from a one-sided rate PSD S(f), by numerical quadrature in log f:
// sigma^2(tau) = 2 * integral S(f) * sin^4(pi*f*tau) / (pi*f*tau)^2 df.
template <class Psd>
double allanVarianceFromPsd(const Psd& psd, double tau) {
    double sum = 0.0;
    const double lo = std::log(1e-9), hi = std::log(1e3 / tau);
    const int steps = 200000;
    const double h = (hi - lo) / steps;
    for (int i = 0; i < steps; ++i) {
        const double f = std::exp(lo + (i + 0.5) * h);
        const double x = kPi * f * tau;
        const double s = std::sin(x);
        sum += psd(f) * s * s * s * s / (x * x) * f * h;  // df = f * d(ln f)
    }
    return 2.0 * sum;
}

TEST(AllanDeviation, FlickerModelHasTheFlatFloorOfBiasInstability) {
    // The model (octave-spaced Gauss-Markov components) against two independent references:
    // its own power spectrum integrated numerically (which checks the closed form summed in
    // flickerAllanVariance), and the flat floor B*sqrt(2*ln 2/pi) of true 1/f noise.
    FlickerBias f;
    f.instability_rad_s = 0.01 * kDegToRad / 3600.0;
    f.shortest_s = 1.0;
    f.longest_s = 65536.0;
    const std::vector<double> times = flickerCorrelationTimes(f);
    ASSERT_EQ(times.size(), 17u);
    const double q2 = flickerComponentVariance(f);
    auto psd = [&](double freq) {
        double s = 0.0;
        for (double t : times) s += 4.0 * q2 * t / (1.0 + std::pow(2.0 * kPi * freq * t, 2));
        return s;
    };
    for (double tau : {0.1, 3.0, 100.0, 4000.0, 1e5}) {
        EXPECT_NEAR(flickerAllanVariance(f, tau) / allanVarianceFromPsd(psd, tau), 1.0, 1e-3) << tau;
        // Sampled finely against the fastest component, the held processes have the continuous
        // Allan variance.
        const double step = std::min(tau, f.shortest_s) / 1000;
        EXPECT_NEAR(flickerAllanVariance(f, tau, step) / flickerAllanVariance(f, tau), 1.0, 2e-3) << tau;
    }
    const double floor = f.instability_rad_s * std::sqrt(2.0 * std::log(2.0) / kPi);
    EXPECT_NEAR(floor / f.instability_rad_s, 0.664, 5e-4);
    for (double tau = 64.0; tau <= 65536.0 / 32; tau *= 2)
        EXPECT_NEAR(std::sqrt(flickerAllanVariance(f, tau)) / floor, 1.0, 0.01) << tau;
    // Between the corners the spectrum itself is B^2/(pi*f) (what makes the floor flat).
    for (double freq : {1e-3, 1e-2})
        EXPECT_NEAR(psd(freq) / (f.instability_rad_s * f.instability_rad_s / (kPi * freq)), 1.0, 0.03) << freq;
}

TEST(AllanDeviation, SimulatedFlickerBiasFollowsItsAllanVariance) {
    // The process as the simulator draws it, integrated to an angle, over independent seeds:
    // at every octave the mean of the seeds' Allan variances agrees with the model's (as
    // sampled) within 3.5 standard errors of that mean, the errors taken from the seeds'
    // own scatter (no assumption on the estimator's degrees of freedom).
    FlickerBias f;
    f.instability_rad_s = 0.01 * kDegToRad / 3600.0;
    f.shortest_s = 0.5;
    f.longest_s = 1.0e4;
    const double tau0 = 0.1;
    const int seeds = 12;
    std::vector<std::vector<double>> avar;
    for (int seed = 0; seed < seeds; ++seed) {
        Random rng(900 + static_cast<std::uint64_t>(seed));
        FlickerBiasProcess process(f, tau0, rng);
        std::vector<double> x(100000, 0.0);
        for (std::size_t i = 1; i < x.size(); ++i) {
            x[i] = x[i - 1] + process.value() * tau0;
            process.advance(rng);
        }
        const auto points = overlappingAllanDeviation(x, tau0);
        avar.emplace_back();
        for (const AllanPoint& p : points) avar.back().push_back(p.adev_rad_s * p.adev_rad_s);
    }
    const std::size_t octaves = avar.front().size();
    ASSERT_GE(octaves, 12u);
    for (std::size_t k = 0; k < octaves; ++k) {
        const double tau = tau0 * std::pow(2.0, static_cast<double>(k));
        double mean = 0.0, sq = 0.0;
        for (const auto& a : avar) mean += a[k] / seeds;
        for (const auto& a : avar) sq += (a[k] - mean) * (a[k] - mean);
        const double se = std::sqrt(sq / (seeds - 1) / seeds);
        const double model = flickerAllanVariance(f, tau, tau0);
        std::printf("tau %8.1f s: adev %.4g (se of the variance %.1f %%), model %.4g deg/h\n", tau,
                    std::sqrt(mean) / kDegToRad * 3600, 100 * se / mean, std::sqrt(model) / kDegToRad * 3600);
        EXPECT_LT(std::abs(mean - model), 3.5 * se) << tau;
        EXPECT_LT(se, 0.25 * mean) << tau;  // the comparison has teeth
    }
}

// Ten hours at 10 Hz on the turning table: ARW, a flicker bias instability and a rate random
// walk, each dominating its own stretch of averaging times.
SimulationConfig arwFlickerAndRateWalk() {
    SimulationConfig c = test::paperSession(75.0, 36000.0);
    c.instrument.sample_rate_hz = 10.0;
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.flicker.instability_rad_s = 0.05 * kDegToRad / 3600.0;
    c.flicker.shortest_s = 0.25;
    c.gyro.rate_random_walk_rad_s_sqrt_s = 2e-3 * kDegToRad / 3600.0;
    return c;
}

TEST(AllanDeviation, FittedArwBiasInstabilityAndRateWalkHoldTheTruth) {
    // Ten hours at 10 Hz on the turning table: ARW, a flicker bias instability and a rate
    // random walk, each dominating its own stretch of averaging times (ARW below ~30 s, the
    // floor to ~800 s, the walk beyond), plus the pulse quantisation.
    SimulationConfig c = arwFlickerAndRateWalk();
    c.seed = 4;
    ASSERT_EQ(validate(c), "");
    const GyroRecord rec = gyroRecord(test::simulateEpochs(c), c.site, c.instrument);
    ASSERT_TRUE(rec.problem.empty()) << rec.problem;
    const auto points = overlappingAllanDeviation(rec.angle, rec.tau0);
    for (const AllanPoint& p : points) {
        const double model = std::sqrt(c.gyro.arw_rad_sqrt_s * c.gyro.arw_rad_sqrt_s / p.tau_s +
                                       flickerAllanVariance(c.flicker, p.tau_s) +
                                       std::pow(c.gyro.rate_random_walk_rad_s_sqrt_s, 2) * p.tau_s / 3.0);
        std::printf("tau %8.1f s: adev %.4g [%.4g, %.4g] dof %.1f, model %.4g deg/h\n", p.tau_s,
                    p.adev_rad_s / kDegToRad * 3600, p.low_rad_s / kDegToRad * 3600, p.high_rad_s / kDegToRad * 3600,
                    p.dof, model / kDegToRad * 3600);
    }
    const AllanFit fit = fitAllan(points);
    auto check = [](const char* name, const NoiseFigure& fig, double truth, double unit) {
        std::printf("%s: fitted %.4g [%.4g, %.4g], truth %.4g\n", name, fig.value / unit, fig.low / unit,
                    fig.high / unit, truth / unit);
        EXPECT_TRUE(fig.low <= truth && truth <= fig.high) << name;
    };
    check("ARW deg/sqrt(h)", fit.arw, c.gyro.arw_rad_sqrt_s, kDegToRad / 60.0);
    check("BI deg/h", fit.biasInstability, c.flicker.instability_rad_s, kDegToRad / 3600.0);
    check("RRW deg/h/sqrt(s)", fit.rateRandomWalk, c.gyro.rate_random_walk_rad_s_sqrt_s, kDegToRad / 3600.0);
    EXPECT_TRUE(fit.arw.resolved);
    EXPECT_TRUE(fit.biasInstability.resolved);
}

// The gyro of arwFlickerAndRateWalk() drawn directly as its rate processes, integrated and
// read in whole pulses as the board counts them (the table and Earth terms, which gyroRecord
// removes, left out): fast enough for a Monte Carlo of many seeds.
std::vector<double> directGyroAngle(const SimulationConfig& c, std::uint64_t seed) {
    Random rng(seed);
    const double tau0 = 1.0 / c.instrument.sample_rate_hz, q = c.instrument.scale_factor_rad;
    FlickerBiasProcess flicker(c.flicker, tau0, rng);
    const auto n = static_cast<std::size_t>(c.duration_s / tau0);
    std::vector<double> x(n, 0.0);
    double angle = 0.0, walk = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
        angle += (c.gyro.arw_rad_sqrt_s / std::sqrt(tau0) * rng.normal() + flicker.value() + walk) * tau0;
        flicker.advance(rng);
        walk += c.gyro.rate_random_walk_rad_s_sqrt_s * std::sqrt(tau0) * rng.normal();
        x[i] = q * std::floor(angle / q);
    }
    return x;
}

// P(X <= k) of a binomial(n, p), summed directly.
double binomialCdf(int k, int n, double p) {
    double sum = 0.0;
    for (int i = 0; i <= k; ++i)
        sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) +
                        (n - i) * std::log1p(-p));
    return sum;
}

TEST(AllanDeviation, EdfFormulasMatchTheirClosedFormsAtKnownPoints) {
    // NIST SP 1065 table 12 values are for these formulas; spot values computed by hand:
    // white FM, N = 1025, m = 1: (3*1024/2 - 2*1023/1025) * 4/9 = 681.8...
    EXPECT_NEAR(allanEdf(AllanNoise::WhiteRate, 1025, 1), (1536.0 - 2046.0 / 1025.0) * 4.0 / 9.0, 1e-9);
    // Flicker FM, N = 1025, m = 1 and m = 8.
    EXPECT_NEAR(allanEdf(AllanNoise::FlickerRate, 1025, 1), 2.0 * 1023.0 * 1023.0 / (2.3 * 1025.0 - 4.9), 1e-9);
    EXPECT_NEAR(allanEdf(AllanNoise::FlickerRate, 1025, 8), 5.0 * 1025.0 * 1025.0 / (32.0 * (1025.0 + 24.0)), 1e-9);
    // Random walk FM at m = (N - 1)/4, the longest tau: few degrees of freedom.
    const double rw = allanEdf(AllanNoise::RandomWalkRate, 1025, 256);
    EXPECT_NEAR(rw, 1023.0 / 256.0 * (1024.0 * 1024.0 - 768.0 * 1024.0 + 4.0 * 65536.0) / (1022.0 * 1022.0), 1e-9);
    EXPECT_LT(rw, 5.0);
    // At the same tau the slower noises hold fewer degrees of freedom than white rate noise.
    for (double m : {4.0, 32.0, 128.0}) {
        EXPECT_LT(allanEdf(AllanNoise::FlickerRate, 1025, m), allanEdf(AllanNoise::WhiteRate, 1025, m)) << m;
        EXPECT_LT(allanEdf(AllanNoise::RandomWalkRate, 1025, m), allanEdf(AllanNoise::FlickerRate, 1025, m)) << m;
    }
}

// How often the 95 % intervals hold the truth over 40 seeds of the ten-hour ARW + flicker +
// rate walk gyro (about 5 s of CPU). With the white-rate edf at every point, symmetric
// intervals and the observed variances in the covariance, these seeds held it 36/39/29 times
// (seeds 1-40 of the full simulation 34/37/33, docs/algorithm.md section 9). Each figure must
// be at its nominal level within the binomial spread: no count below the 0.5 % quantile of
// binomial(40, 0.95), which is 34, nor the misses of all three together outside the 0.5 % and
// 99.5 % quantiles of binomial(120, 0.05), 1 and 13 (intervals neither too narrow nor too wide).
TEST(AllanDeviation, IntervalsCoverTheTruthAtTheirNominalLevel) {
    const int seeds = 40;
    const SimulationConfig c = arwFlickerAndRateWalk();
    const double truth[3] = {c.gyro.arw_rad_sqrt_s, c.flicker.instability_rad_s, c.gyro.rate_random_walk_rad_s_sqrt_s};
    int held[3] = {0, 0, 0};
    for (int seed = 1; seed <= seeds; ++seed) {
        const std::vector<double> x = directGyroAngle(c, 7000 + static_cast<std::uint64_t>(seed));
        const AllanFit fit = fitAllan(overlappingAllanDeviation(x, 1.0 / c.instrument.sample_rate_hz));
        const NoiseFigure* figures[3] = {&fit.arw, &fit.biasInstability, &fit.rateRandomWalk};
        for (int j = 0; j < 3; ++j) held[j] += figures[j]->low <= truth[j] && truth[j] <= figures[j]->high ? 1 : 0;
    }
    std::printf("95 %% intervals holding the truth: ARW %d, BI %d, RRW %d of %d\n", held[0], held[1], held[2], seeds);
    int lowest = 0;
    while (binomialCdf(lowest, seeds, 0.95) < 0.005) ++lowest;
    int missesLow = 0, missesHigh = 0;
    while (binomialCdf(missesLow, 3 * seeds, 0.05) < 0.005) ++missesLow;
    while (binomialCdf(missesHigh, 3 * seeds, 0.05) < 0.995) ++missesHigh;
    for (int j = 0; j < 3; ++j) EXPECT_GE(held[j], lowest) << j;
    const int misses = 3 * seeds - held[0] - held[1] - held[2];
    EXPECT_GE(misses, missesLow);
    EXPECT_LE(misses, missesHigh);
}

// The fitted points carry the mixture's edf: at long tau, where the rate walk rules, fewer
// degrees of freedom than white rate noise would give, and intervals wide enough to hold it.
TEST(AllanDeviation, FittedPointsCarryTheMixturesDegreesOfFreedom) {
    const SimulationConfig c = arwFlickerAndRateWalk();
    const std::vector<double> x = directGyroAngle(c, 7001);
    const auto points = overlappingAllanDeviation(x, 1.0 / c.instrument.sample_rate_hz);
    const AllanFit fit = fitAllan(points);
    ASSERT_EQ(fit.points.size(), points.size());
    const AllanPoint& last = fit.points.back();
    const double n = static_cast<double>(x.size()), m = std::round(last.tau_s * c.instrument.sample_rate_hz);
    EXPECT_LT(last.dof, 0.7 * points.back().dof);
    EXPECT_GE(last.dof, allanEdf(AllanNoise::RandomWalkRate, n, m) * 0.999);
    EXPECT_GT(last.high_rad_s / last.adev_rad_s, points.back().high_rad_s / points.back().adev_rad_s);
}

}  // namespace
}  // namespace nf
