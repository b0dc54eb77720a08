// The error budget against independent references: the closed forms recomputed here, and
// noise-free simulations of the systematic sources (latency, level tilt, ripple, encoder
// periodic error) and of pulse quantisation through the real estimator.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/analysis.h"
#include "core/error_budget.h"
#include "session.h"

namespace nf {
namespace {

using test::arcsec;

const BudgetItem& item(const std::vector<BudgetItem>& items, const std::string& id) {
    for (const BudgetItem& i : items)
        if (i.id == id) return i;
    static const BudgetItem none{};
    ADD_FAILURE() << "no item " << id;
    return none;
}

ErrorBudgetInputs inputsFor(const SimulationConfig& c, bool reversal = false) {
    ErrorBudgetInputs in;
    in.site = c.site;
    in.instrument = c.instrument;
    in.gyro = c.gyro;
    in.table = c.table;
    in.duration_s = c.duration_s;
    in.reversal = reversal;
    return in;
}

double simulatedError(const SimulationConfig& c) {
    const FindResult r = test::run(c);
    EXPECT_TRUE(r.valid) << r.problem;
    return test::azimuthError(r, c);
}

TEST(ErrorBudget, ListsEverySourceAndTotalsThemByRootSumOfSquares) {
    SimulationConfig c = test::paperSession(226.54, 600);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.gyro.bias_instability_rad_s = 0.005 * kDegToRad / 3600.0;
    c.table.latency_s = 1e-3;
    c.table.level_tilt_x_rad = 10 * kArcsecToRad;
    c.table.periodic = test::paperEq12();
    const std::vector<BudgetItem> b = errorBudget(inputsFor(c));
    const std::vector<std::string> ids{"arw",     "quantisation", "encoder_periodic", "encoder_noise",    "rate_ripple",
                                       "latency", "level_tilt",   "bias_instability", "rate_random_walk", "total"};
    ASSERT_EQ(b.size(), ids.size());
    double s2 = 0, b2 = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(b[i].id, ids[i]);
        EXPECT_FALSE(b[i].label.empty());
        if (i + 1 < ids.size()) s2 += b[i].sigma_rad * b[i].sigma_rad, b2 += b[i].bias_rad * b[i].bias_rad;
    }
    EXPECT_DOUBLE_EQ(b.back().sigma_rad, std::sqrt(s2));
    EXPECT_DOUBLE_EQ(b.back().bias_rad, std::sqrt(b2));
    // docs/design.md §4: 0.003 deg/sqrt(h), L = theta = 30 deg, 10 min -> 190".
    EXPECT_NEAR(arcsec(item(b, "arw").sigma_rad), 190.0, 1.0);
    // 1 ms at 10 deg/s is 36"; 10" of tilt at 30 deg latitude 5.77"; eq. 12 uncompensated: 2.40" * 0.443 deg/".
    EXPECT_NEAR(arcsec(item(b, "latency").bias_rad), 36.0, 0.01);
    EXPECT_NEAR(arcsec(item(b, "level_tilt").bias_rad), 10 * std::tan(kPi / 6), 1e-9);
    EXPECT_NEAR(item(b, "encoder_periodic").bias_rad * kRadToDeg, 2.3995 * 0.443, 0.01);
    // The paper's bias instability is a few percent of its ARW at the table frequency.
    EXPECT_GT(item(b, "bias_instability").sigma_rad, 0.0);
    EXPECT_LT(item(b, "bias_instability").sigma_rad, 0.05 * item(b, "arw").sigma_rad);

    // A reversal cancels the direction-odd biases; compensation leaves the calibration's uncertainty.
    ErrorBudgetInputs rev = inputsFor(c, true);
    const std::vector<BudgetItem> r = errorBudget(rev);
    EXPECT_EQ(item(r, "latency").bias_rad, 0.0);
    EXPECT_EQ(item(r, "encoder_periodic").bias_rad, 0.0);
    EXPECT_EQ(item(r, "level_tilt").bias_rad, item(b, "level_tilt").bias_rad);
    ErrorBudgetInputs comp = inputsFor(c);
    comp.compensated = true;
    comp.calibrationSigma1_rad = 0.01 * kArcsecToRad;
    EXPECT_NEAR(item(errorBudget(comp), "encoder_periodic").bias_rad * kRadToDeg, 0.00443, 0.00002);
    // Cheap enough for a slider: no simulation inside.
    ErrorBudgetInputs none;
    none.duration_s = 0;
    for (const BudgetItem& i : errorBudget(none)) EXPECT_EQ(i.sigma_rad + i.bias_rad, 0.0) << i.id;
}

TEST(ErrorBudget, SystematicItemsMatchNoiseFreeSimulations) {
    // Latency: one direction is biased by Omega*tau.
    SimulationConfig lat = test::paperSession(100.0, 180);
    lat.table.latency_s = 1e-3;
    const double latencyBudget = item(errorBudget(inputsFor(lat)), "latency").bias_rad;
    EXPECT_NEAR(std::abs(simulatedError(lat)), latencyBudget, 0.1 * latencyBudget);

    // Level tilt: the worst orientation reaches |tilt|*tan(L), none exceeds it.
    double worst = 0.0;
    double tiltBudget = 0.0;
    for (double az : {0.0, 45.0, 90.0, 135.0}) {
        SimulationConfig t = test::paperSession(az, 180);
        t.site.latitude_rad = 45 * kDegToRad;
        t.table.level_tilt_x_rad = 30 * kArcsecToRad;
        tiltBudget = item(errorBudget(inputsFor(t)), "level_tilt").bias_rad;
        const double e = std::abs(simulatedError(t));
        EXPECT_LT(e, 1.1 * tiltBudget) << "azimuth " << az;
        worst = std::max(worst, e);
    }
    EXPECT_GT(worst, 0.85 * tiltBudget);

    // Encoder periodic error, uncompensated: the envelope of the Fig. 2 curve.
    double periodicWorst = 0.0;
    double periodicBudget = 0.0;
    for (double az : {30.0, 120.0, 210.0, 300.0}) {
        SimulationConfig p = test::paperSession(az, 180);
        p.table.periodic = HarmonicSeries(0.0, {{1, 0.0, 1.0 * kArcsecToRad}});
        periodicBudget = item(errorBudget(inputsFor(p)), "encoder_periodic").bias_rad;
        periodicWorst = std::max(periodicWorst, std::abs(simulatedError(p)));
    }
    EXPECT_LT(periodicWorst, 1.05 * periodicBudget);
    EXPECT_GT(periodicWorst, 0.85 * periodicBudget);

    // Once-per-turn ripple through 1 ms of latency: what the ripple adds to the latency's bias.
    double rippleWorst = 0.0, rippleBudget = 0.0;
    for (double az : {0.0, 90.0, 45.0, 135.0}) {
        SimulationConfig base = test::paperSession(az, 180);
        base.table.latency_s = 1e-3;
        SimulationConfig rip = base;
        rip.table.rate_ripple_relative = 1e-2;
        rippleBudget = item(errorBudget(inputsFor(rip)), "rate_ripple").bias_rad;
        rippleWorst = std::max(rippleWorst, std::abs(simulatedError(rip) - simulatedError(base)));
    }
    std::printf("ripple: simulated worst %.2f\", budget %.2f\"\n", arcsec(rippleWorst), arcsec(rippleBudget));
    EXPECT_LT(rippleWorst, 1.15 * rippleBudget);
    EXPECT_GT(rippleWorst, 0.7 * rippleBudget);
}

// The reading-error formula where its assumption holds exactly: white encoder noise (with a
// fine gyro quantum, so that nothing else is left). Pulse quantisation uses the same formula as
// a bound: a noise-free counter's phase advances regularly, and its end terms cancel better.
double rmsOverSeeds(SimulationConfig c, int seeds) {
    double sum2 = 0.0;
    for (int s = 1; s <= seeds; ++s) {
        c.azimuth_rad = (17.0 + 29.0 * s) * kDegToRad;
        c.seed = static_cast<std::uint64_t>(s);
        const double e = simulatedError(c);
        sum2 += e * e;
    }
    return std::sqrt(sum2 / seeds);
}

TEST(ErrorBudget, ReadingErrorsMatchTheScatterOfSimulatedSessions) {
    SimulationConfig c = test::paperSession(0.0, 120);
    c.table.encoder_noise_rad = 0.5 * kArcsecToRad;
    c.instrument.scale_factor_rad = 0.001 * kArcsecToRad;
    const double rms = rmsOverSeeds(c, 16);
    const double budget = item(errorBudget(inputsFor(c)), "encoder_noise").sigma_rad;
    std::printf("encoder noise: simulated rms %.3f\", budget %.3f\"\n", arcsec(rms), arcsec(budget));
    // 16 sessions pin an rms to about +-18 % (1 sigma).
    EXPECT_GT(rms, 0.65 * budget);
    EXPECT_LT(rms, 1.4 * budget);

    SimulationConfig q = test::paperSession(0.0, 120);
    const double qRms = rmsOverSeeds(q, 12);
    const double qBudget = item(errorBudget(inputsFor(q)), "quantisation").sigma_rad;
    std::printf("quantisation: simulated rms %.3f\", budget (bound) %.3f\"\n", arcsec(qRms), arcsec(qBudget));
    EXPECT_LT(qRms, qBudget);
    EXPECT_GT(qRms, 0.1 * qBudget);
}

}  // namespace
}  // namespace nf
