// A whole 3-2-3 job on core's simulator: an instrument with a known constant Δ (the simulated
// reference direction is turned by −Δ, so the instrument reads T = A − Δ), a known edge of
// given grid azimuth and an edge to orient. The reduction must recover Δ within its σ and the
// edge's grid azimuth within 2σ, and the checks of the 15″ class must pass.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/units.h"
#include "session.h"
#include "survey/reduction.h"
#include "survey_sample_job.h"

namespace nf::survey {
namespace {

using test::deg;
using test::sec;

struct Truth {
    double constant = sec(45.0);
    double knownGrid = deg(72.25), knownGamma = deg(0.35), knownBeta = deg(33.3);
    double orientGrid = deg(211.123456), orientGamma = deg(0.42), orientBeta = deg(150.5);
};

// One simulated session with the reference direction at true azimuth `reference`.
FindResult simulatedRun(double reference, const Truth& truth, std::uint64_t seed) {
    SimulationConfig c = test::paperSession(0.0, 120.0);
    c.azimuth_rad = units::wrapTwoPi(reference - truth.constant);
    c.gyro.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.00005);
    c.seed = seed;
    return test::run(c);
}

TEST(SimulatedJob, ThreeTwoThreeRecoversTheConstantAndTheGridAzimuth) {
    const Truth truth;
    Job job = test::sampleJob(units::radToDeg(truth.knownGrid), 0.0, units::radToDeg(truth.knownGamma),
                              units::radToDeg(truth.orientGamma));
    // The reference direction's true azimuth on each station, from the chain: A = α + γ − β.
    const double refKnown = truth.knownGrid + truth.knownGamma - truth.knownBeta;
    const double refOrient = truth.orientGrid + truth.orientGamma - truth.orientBeta;
    std::uint64_t seed = 1000;
    while (true) {
        const NextStep step = nextStep(job);
        if (step.complete) break;
        const bool known = step.knownEdge;
        const FindResult result = simulatedRun(known ? refKnown : refOrient, truth, ++seed);
        ASSERT_TRUE(result.valid) << result.problem;
        survey::Run run;
        run.line = step.line;
        run.group = step.group;
        run.duration_s = 120.0;
        run.measured = measurementOf(result);
        run.beta_rad = known ? truth.knownBeta : truth.orientBeta;
        ASSERT_EQ(addRun(job, run), "");
    }
    ASSERT_EQ(job.runs.size(), 8u);
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    const ConstantEstimate& applied = r.constant.applied;
    ASSERT_TRUE(applied.available);
    EXPECT_EQ(applied.runs, 6);
    const double constantError = units::wrapPi(applied.value_rad - truth.constant);
    EXPECT_LT(std::fabs(constantError), applied.sigma_rad)
        << "Δ " << units::radToArcsec(applied.value_rad) << "″ ± " << units::radToArcsec(applied.sigma_rad) << "″";
    ASSERT_EQ(r.orientations.size(), 1u);
    const LineOrientation& o = r.orientations[0];
    ASSERT_TRUE(o.available);
    const double gridError = units::wrapPi(o.grid_rad - truth.orientGrid);
    EXPECT_LT(std::fabs(gridError), 2.0 * o.sigma_rad)
        << "α_t error " << units::radToArcsec(gridError) << "″, σ " << units::radToArcsec(o.sigma_rad) << "″";
    // The figures of docs/performance.md ("Orientation job on the simulator").
    std::printf("simulated 3-2-3: constant %+.2f\" +- %.2f\" (error %+.2f\"), grid azimuth error %+.2f\" +- %.2f\"\n",
                units::radToArcsec(applied.value_rad), units::radToArcsec(applied.sigma_rad),
                units::radToArcsec(constantError), units::radToArcsec(gridError), units::radToArcsec(o.sigma_rad));
    EXPECT_NEAR(o.back_rad, units::wrapTwoPi(o.grid_rad + kPi), 1e-12);
    // The σ is the instrument's: a few arcseconds, not zero and not inflated.
    EXPECT_GT(units::radToArcsec(o.sigma_rad), 1.0);
    EXPECT_LT(units::radToArcsec(o.sigma_rad), 10.0);
    EXPECT_EQ(r.checks.size(), 5u);
    for (const ToleranceCheck& c : r.checks)
        EXPECT_TRUE(c.pass) << checkKindName(c.kind) << " " << c.subject << ": " << units::radToArcsec(c.figure_rad);
}

}  // namespace
}  // namespace nf::survey
