// The instrument constant and the orientation with their σ: hand-worked means and
// propagation, and the propagation against a Monte Carlo of whole jobs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/units.h"
#include "survey/reduction.h"
#include "survey_sample_job.h"

namespace nf::survey {
namespace {

using test::deg;
using test::sec;

double asec(double rad) { return units::radToArcsec(rad); }

// Known edge K1-K2: α₀ = 60°, γ₀ = 0.4°, β₀ = 40.4°, so Δ_i = (α₀ + γ₀) − T_i − β₀ = 20° − T_i:
// a run measuring T_i = 20° − d gives Δ_i = d.
void addKnown(Job& job, RunGroup group, double constantArcsec, double sigmaTArcsec = 5.0) {
    test::addOrFail(job,
                    test::sampleRun("K1-K2", group, deg(20.0) - sec(constantArcsec), sec(sigmaTArcsec), deg(40.4)));
}

TEST(InstrumentConstant, HandWorkedBeforeAfterDriftAndApplied) {
    Job job = test::sampleJob(60.0, 3.0);
    for (double d : {30.0, 34.0, 26.0}) addKnown(job, RunGroup::Before, d);
    for (double d : {40.0, 48.0, 32.0}) addKnown(job, RunGroup::After, d);
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    const InstrumentConstant& c = r.constant;
    // Before: mean 30″. Own part Σ(1/3)²·25 = 8.333″²; scatter s = 4″, s²/n = 5.333″² is smaller,
    // so the propagation stands: σ = √(8.333 + 3²) = 4.1633″.
    EXPECT_NEAR(asec(c.before.value_rad), 30.0, 1e-6);
    EXPECT_NEAR(asec(c.before.sigma_rad), std::sqrt(25.0 / 3.0 + 9.0), 1e-6);
    EXPECT_NEAR(asec(c.before.scatterSigma_rad), 4.0 / std::sqrt(3.0), 1e-6);
    EXPECT_FALSE(c.before.scatterUsed);
    // After: mean 40″, s = 8″, s²/n = 21.333″² > 8.333″²: the scatter is used, σ = √(21.333 + 9).
    EXPECT_NEAR(asec(c.after.value_rad), 40.0, 1e-6);
    EXPECT_TRUE(c.after.scatterUsed);
    EXPECT_NEAR(asec(c.after.sigma_rad), std::sqrt(64.0 / 3.0 + 9.0), 1e-6);
    EXPECT_NEAR(asec(c.after.propagatedSigma_rad), std::sqrt(25.0 / 3.0 + 9.0), 1e-6);
    // Drift 10″; the known edge's σ_α₀ cancels in it: σ = √(8.333 + 21.333).
    ASSERT_TRUE(c.driftAvailable);
    EXPECT_NEAR(asec(c.drift_rad), 10.0, 1e-6);
    EXPECT_NEAR(asec(c.driftSigma_rad), std::sqrt(25.0 / 3.0 + 64.0 / 3.0), 1e-6);
    // Applied: (30 + 40)/2 = 35″; σ² = ¼(8.333 + 21.333) + 9 (α₀ enters whole).
    EXPECT_NEAR(asec(c.applied.value_rad), 35.0, 1e-6);
    EXPECT_NEAR(asec(c.applied.sigma_rad), std::sqrt(0.25 * (25.0 / 3.0 + 64.0 / 3.0) + 9.0), 1e-6);
    EXPECT_EQ(c.applied.runs, 6);
    // Each run's own Δ_i and σ: √(5² + 3²).
    EXPECT_NEAR(asec(r.runs[1].constant_rad), 34.0, 1e-6);
    EXPECT_NEAR(asec(r.runs[1].constantSigma_rad), std::sqrt(34.0), 1e-6);
}

TEST(InstrumentConstant, OnlyBeforeIsAppliedAlone) {
    Job job = test::sampleJob();
    addKnown(job, RunGroup::Before, 12.0);
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    EXPECT_TRUE(r.constant.applied.available);
    EXPECT_NEAR(asec(r.constant.applied.value_rad), 12.0, 1e-6);
    EXPECT_FALSE(r.constant.driftAvailable);
    EXPECT_TRUE(std::isnan(r.constant.before.scatterSigma_rad));
}

TEST(InstrumentConstant, ConstantsAcrossZeroAverageCircularly) {
    // Δ_i = −2″ and +4″ around zero: the mean is +1″, not 180°.
    Job job = test::sampleJob();
    addKnown(job, RunGroup::Before, -2.0);
    addKnown(job, RunGroup::Before, 4.0);
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    EXPECT_NEAR(asec(r.constant.before.value_rad), 1.0, 1e-6);
}

TEST(Orientation, HandWorkedGridAzimuthOfTheEdgeToOrient) {
    // Δ̄ = 35″ (from the example above). Edge P1-P2, γ = 0.5°: runs T = 100°, 100°00'10" with
    // β = 45°: A_t = 145°00'05" + 35″ = 145°00'40", α_t = 144°30'40", back 324°30'40".
    Job job = test::sampleJob(60.0, 3.0, 0.4, 0.5);
    for (double d : {30.0, 34.0, 26.0}) addKnown(job, RunGroup::Before, d);
    test::addOrFail(job, test::sampleRun("P1-P2", RunGroup::Middle, deg(100.0), sec(6.0), deg(45.0), sec(2.0)));
    test::addOrFail(job,
                    test::sampleRun("P1-P2", RunGroup::Middle, deg(100.0) + sec(10.0), sec(6.0), deg(45.0), sec(2.0)));
    for (double d : {40.0, 48.0, 32.0}) addKnown(job, RunGroup::After, d);
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    ASSERT_EQ(r.orientations.size(), 1u);
    const LineOrientation& o = r.orientations[0];
    ASSERT_TRUE(o.available);
    EXPECT_NEAR(o.grid_rad, deg(144.5) + sec(40.0), 1e-10);
    EXPECT_NEAR(o.back_rad, deg(324.5) + sec(40.0), 1e-10);
    EXPECT_NEAR(o.targetTrue_rad, deg(145.0) + sec(40.0), 1e-10);
    EXPECT_NEAR(o.convergence_rad, deg(0.5), 1e-15);
    // Own part Σ(1/2)²(36 + 4) = 20″²; scatter s = 7.071″, s²/n = 25″² is larger and is used:
    // σ² = σ_Δ̄² + 25 with σ_Δ̄² = ¼(8.333 + 21.333) + 9 = 16.4167.
    EXPECT_TRUE(o.scatterUsed);
    EXPECT_NEAR(asec(o.sigma_rad), std::sqrt(16.416666666666667 + 25.0), 1e-6);
    EXPECT_NEAR(asec(o.propagatedSigma_rad), std::sqrt(16.416666666666667 + 20.0), 1e-6);
    // One run's α_t and σ: 144°30'35" ± √(6² + σ_Δ̄² + 2²).
    EXPECT_NEAR(r.runs[3].grid_rad, deg(144.5) + sec(35.0), 1e-10);
    EXPECT_NEAR(asec(r.runs[3].gridSigma_rad), std::sqrt(36.0 + 16.416666666666667 + 4.0), 1e-6);
}

// Monte Carlo: a 3-2-3 job whose given α₀, measured T_i and read β_i carry Gaussian errors
// of the stated σ (α₀ drawn once per job, as a given coordinate is). The spread of Δ̄, of the
// drift and of α_t over many jobs must match the propagated σ (not the scatter-based one,
// which is itself random).
TEST(Orientation, PropagatedSigmaMatchesMonteCarlo) {
    const double sigmaAlpha0 = sec(4.0), sigmaBeta = sec(3.0);
    const std::vector<double> sigmaT = {sec(5.0),  sec(8.0), sec(6.0), sec(10.0),
                                        sec(12.0), sec(4.0), sec(5.0), sec(7.0)};
    const std::vector<RunGroup> groups = {RunGroup::Before, RunGroup::Before, RunGroup::Before, RunGroup::Middle,
                                          RunGroup::Middle, RunGroup::After,  RunGroup::After,  RunGroup::After};
    const double trueDelta = sec(25.0), trueGrid = deg(123.4);
    const double gammaK = deg(0.4), gammaP = deg(0.5), betaK = deg(40.4), betaP = deg(300.0);
    // The reference direction's true azimuth on each line, so that T = A_ref − Δ.
    const double refK = units::wrapTwoPi(deg(60.0) + gammaK - betaK),
                 refP = units::wrapTwoPi(trueGrid + gammaP - betaP);

    std::mt19937_64 rng(20261217);
    std::normal_distribution<double> z(0.0, 1.0);
    constexpr int kJobs = 4000;
    std::vector<double> eApplied, eDrift, eGrid;
    double sApplied = 0.0, sDrift = 0.0, sGrid = 0.0;
    for (int k = 0; k < kJobs; ++k) {
        Job job = test::sampleJob(60.0, 4.0);
        job.lines[0].gridAzimuth_rad = deg(60.0) + sigmaAlpha0 * z(rng);
        for (std::size_t i = 0; i < groups.size(); ++i) {
            const bool known = groups[i] != RunGroup::Middle;
            const double t = (known ? refK : refP) - trueDelta + sigmaT[i] * z(rng);
            const double beta = (known ? betaK : betaP) + sigmaBeta * z(rng);
            test::addOrFail(job, test::sampleRun(known ? "K1-K2" : "P1-P2", groups[i], t, sigmaT[i], beta, sigmaBeta));
        }
        JobReduction r;
        ASSERT_EQ(reduce(job, r), "");
        eApplied.push_back(units::wrapPi(r.constant.applied.value_rad - trueDelta));
        eDrift.push_back(r.constant.drift_rad);
        eGrid.push_back(units::wrapPi(r.orientations[0].grid_rad - trueGrid));
        sApplied = r.constant.applied.propagatedSigma_rad;  // the same every job: σ are given
        sDrift = std::sqrt(1.0 / 9.0 * (25 + 64 + 36 + 3 * 9) + 1.0 / 9.0 * (16 + 25 + 49 + 3 * 9)) * sec(1.0);
        sGrid = r.orientations[0].propagatedSigma_rad;
    }
    auto rms = [](const std::vector<double>& e) {
        double s = 0.0;
        for (double x : e) s += x * x;
        return std::sqrt(s / static_cast<double>(e.size()));
    };
    // With 4000 jobs the RMS is known to ~1.1 %; 5 % is over four of its σ.
    EXPECT_NEAR(rms(eApplied) / sApplied, 1.0, 0.05);
    EXPECT_NEAR(rms(eDrift) / sDrift, 1.0, 0.05);
    EXPECT_NEAR(rms(eGrid) / sGrid, 1.0, 0.05);
    // The drift's σ by hand (α₀ cancels) is what the reduction propagates when no scatter wins.
    Job job = test::sampleJob(60.0, 4.0);
    for (std::size_t i = 0; i < groups.size(); ++i)
        if (groups[i] != RunGroup::Middle)
            test::addOrFail(job, test::sampleRun("K1-K2", groups[i], refK - trueDelta, sigmaT[i], betaK, sigmaBeta));
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    EXPECT_NEAR(r.constant.driftSigma_rad / sDrift, 1.0, 1e-9);
}

}  // namespace
}  // namespace nf::survey
