// The tolerance checks at their limits: a figure at the limit passes, one just over fails,
// and a failing check flags its runs without dropping them.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/units.h"
#include "survey/reduction.h"
#include "survey_sample_job.h"

namespace nf::survey {
namespace {

using test::deg;
using test::sec;

constexpr double kHair = 0.01;  // arcsec either side of a limit

const ToleranceCheck* find(const JobReduction& r, CheckKind kind) {
    for (const ToleranceCheck& c : r.checks)
        if (c.kind == kind) return &c;
    return nullptr;
}

// The job's check of `kind` (a failed expectation when it has none).
ToleranceCheck checkOf(const Job& job, CheckKind kind, JobReduction& r) {
    EXPECT_EQ(reduce(job, r), "");
    const ToleranceCheck* c = find(r, kind);
    EXPECT_NE(c, nullptr) << checkKindName(kind);
    return c ? *c : ToleranceCheck{};
}

// A figure `over` arcseconds beyond a limit of `limit` arcseconds passes when over < 0.
void expectVerdict(const ToleranceCheck& c, double limit, double over) {
    EXPECT_NEAR(units::radToArcsec(c.figure_rad), limit + over, 1e-6);
    EXPECT_NEAR(units::radToArcsec(c.limit_rad), limit, 1e-9);
    EXPECT_EQ(c.pass, over < 0.0);
}

// Known-edge runs with Δ_i = d (see instrument_constant_test: T_i = 20° − d).
void known(Job& job, RunGroup g, double d, double sigmaT = 2.0) {
    test::addOrFail(job, test::sampleRun("K1-K2", g, deg(20.0) - sec(d), sec(sigmaT), deg(40.4)));
}
void orient(Job& job, double t, double sigmaT = 2.0) {
    test::addOrFail(job, test::sampleRun("P1-P2", RunGroup::Middle, deg(100.0) + sec(t), sec(sigmaT), deg(45.0)));
}

TEST(Tolerances, Presets) {
    const ToleranceLimits a = *presetLimits(TolerancePreset::Class15);
    EXPECT_NEAR(units::radToArcsec(a.runSpread_rad), 40.0, 1e-9);
    EXPECT_NEAR(units::radToArcsec(a.orientationMeanError_rad), 10.0, 1e-9);
    EXPECT_NEAR(units::radToArcsec(a.constantDrift_rad), 40.0, 1e-9);
    EXPECT_NEAR(units::radToArcsec(a.independentOrientations_rad), 40.0, 1e-9);
    const ToleranceLimits b = *presetLimits(TolerancePreset::Class25);
    EXPECT_NEAR(units::radToArcsec(b.runSpread_rad), 70.0, 1e-9);
    EXPECT_NEAR(units::radToArcsec(b.orientationMeanError_rad), 15.0, 1e-9);
    EXPECT_NEAR(units::radToArcsec(b.constantDrift_rad), 70.0, 1e-9);
    EXPECT_NEAR(units::radToArcsec(b.independentOrientations_rad), 60.0, 1e-9);
    EXPECT_FALSE(presetLimits(TolerancePreset::Custom));
    EXPECT_EQ(parseTolerancePreset("25\""), TolerancePreset::Class25);
    EXPECT_FALSE(parseTolerancePreset("10\""));
}

TEST(Tolerances, RunSpreadOnOneEdgeAtItsLimit) {
    for (double over : {-kHair, kHair}) {
        Job job = test::sampleJob();  // 15″ class: 40″
        known(job, RunGroup::Before, 0.0);
        known(job, RunGroup::Before, 20.0 + over);
        known(job, RunGroup::Before, -20.0);
        JobReduction r;
        const ToleranceCheck c = checkOf(job, CheckKind::RunSpread, r);
        EXPECT_EQ(c.subject, "K1-K2 before");
        expectVerdict(c, 40.0, over);
        // Failing flags all three runs; none is dropped.
        EXPECT_EQ(r.runs.size(), 3u);
        for (const RunReduction& run : r.runs) {
            EXPECT_TRUE(run.used);
            EXPECT_EQ(run.failedChecks.size(), over < 0.0 ? 0u : 1u);
        }
    }
}

TEST(Tolerances, ConstantDriftAtItsLimit) {
    for (double over : {-kHair, kHair}) {
        Job job = test::sampleJob();
        job.tolerancePreset = TolerancePreset::Class25;  // drift 70″
        known(job, RunGroup::Before, 10.0);
        known(job, RunGroup::After, 80.0 + over);
        JobReduction r;
        const ToleranceCheck c = checkOf(job, CheckKind::ConstantDrift, r);
        expectVerdict(c, 70.0, over);
        EXPECT_EQ(c.runs.size(), 2u);
    }
}

TEST(Tolerances, IndependentOrientationsAndMeanErrorAtTheirLimits) {
    for (double over : {-kHair, kHair}) {
        Job job = test::sampleJob();
        known(job, RunGroup::Before, 0.0);
        orient(job, 0.0);
        orient(job, 40.0 + over);  // 15″ class: 40″
        JobReduction r;
        const ToleranceCheck c = checkOf(job, CheckKind::IndependentOrientations, r);
        EXPECT_EQ(c.subject, "P1-P2");
        expectVerdict(c, 40.0, over);
    }
    // Mean error: the orientation's σ against a custom limit set a hair either side of it.
    Job job = test::sampleJob();
    known(job, RunGroup::Before, 0.0, 4.0);
    orient(job, 0.0, 6.0);
    orient(job, 0.0, 6.0);
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    // σ² = σ_Δ̄² + ¼(36 + 36) = (16 + 9) + 18: σ = √43″ (no scatter: the runs agree).
    const double sigma = std::sqrt(43.0);
    EXPECT_NEAR(units::radToArcsec(r.orientations[0].sigma_rad), sigma, 1e-6);
    for (double over : {-kHair, kHair}) {
        job.tolerancePreset = TolerancePreset::Custom;
        job.customLimits = *presetLimits(TolerancePreset::Class15);
        job.customLimits.orientationMeanError_rad = sec(sigma - over);
        expectVerdict(checkOf(job, CheckKind::OrientationMeanError, r), sigma - over, over);
    }
}

TEST(Tolerances, RejectedRunsAreLeftOutOfTheChecksButKept) {
    Job job = test::sampleJob();
    known(job, RunGroup::Before, 0.0);
    known(job, RunGroup::Before, 90.0);  // a blunder
    known(job, RunGroup::Before, 5.0);
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    EXPECT_FALSE(find(r, CheckKind::RunSpread)->pass);
    ASSERT_EQ(decideRun(job, 2, true, "spread 90\" over the limit"), "");
    ASSERT_EQ(reduce(job, r), "");
    EXPECT_TRUE(find(r, CheckKind::RunSpread)->pass);
    EXPECT_NEAR(units::radToArcsec(r.constant.before.value_rad), 2.5, 1e-6);
    EXPECT_EQ(r.runs.size(), 3u);
    EXPECT_FALSE(r.runs[1].used);
}

TEST(Tolerances, CustomLimitsAreValidated) {
    Job job = test::sampleJob();
    job.tolerancePreset = TolerancePreset::Custom;
    EXPECT_EQ(validate(job), "tolerance run_spread: must be a positive angle below 1°");
    job.customLimits = {sec(10.0), sec(5.0), sec(15.0), sec(NAN)};
    EXPECT_EQ(validate(job), "tolerance independent_orientations: must be a positive angle below 1°");
    job.customLimits.independentOrientations_rad = sec(20.0);
    EXPECT_EQ(validate(job), "");
}

}  // namespace
}  // namespace nf::survey
