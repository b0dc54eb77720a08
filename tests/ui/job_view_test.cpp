// The job dock's view model (app/presentation/job_view): the hand-worked 3-2-3 job of
// ui/job_sample.h, shown in the job's unit.
#include "app/presentation/job_view.h"

#include <gtest/gtest.h>

#include "ui/job_sample.h"

namespace nf::op {
namespace {

using survey::RunGroup;
using test::deg;
using test::sec;

using test::handWorkedJob;

JobView viewOf(const survey::Job& job) {
    survey::JobReduction r;
    EXPECT_EQ(survey::reduce(job, r), "");
    return jobView(job, r);
}

TEST(JobView, AHandWorkedJobReadsInDms) {
    const JobView v = viewOf(handWorkedJob());
    EXPECT_TRUE(v.complete);
    EXPECT_EQ(v.nextStep, QStringLiteral("complete"));
    ASSERT_EQ(v.lines.size(), 2);
    EXPECT_EQ(v.lines[0].role, QStringLiteral("known edge α₀ = 60°00'00.00\" ± 3.0\""));
    EXPECT_EQ(v.lines[1].role, QStringLiteral("to orient"));
    ASSERT_EQ(v.stations.size(), 4);
    EXPECT_TRUE(v.stations[0].contains(QStringLiteral("γ = 0°24'00.00\""))) << v.stations[0].toStdString();
    EXPECT_TRUE(v.stations[1].contains(QStringLiteral("γ not given")));

    EXPECT_EQ(v.constant.before, QStringLiteral("1420.0\" ± 6.5\" (n = 3)"));
    EXPECT_EQ(v.constant.after, QStringLiteral("1420.0\" ± 6.5\" (n = 3)"));
    EXPECT_EQ(v.constant.drift, QStringLiteral("0.0\" ± 8.2\""));  // √(2·100/3): α₀ cancels
    EXPECT_EQ(v.constant.applied, QStringLiteral("1420.0\" ± 5.1\""));

    ASSERT_EQ(v.runs.size(), 8);
    EXPECT_EQ(v.runs[0].group, QStringLiteral("before"));
    EXPECT_EQ(v.runs[0].measured, QStringLiteral("20°00'00.00\""));
    EXPECT_EQ(v.runs[0].beta, QStringLiteral("40°00'10.00\""));
    const JobRunRow& m1 = v.runs[6];
    EXPECT_EQ(m1.group, QStringLiteral("middle"));
    EXPECT_EQ(m1.targetTrue, QStringLiteral("130°23'40.00\""));  // T + Δ̄ + β
    EXPECT_EQ(m1.grid, QStringLiteral("129°53'40.00\""));        // − γ
    EXPECT_EQ(v.runs[7].grid, QStringLiteral("129°54'00.00\""));
    EXPECT_EQ(m1.status, QStringLiteral("used"));

    EXPECT_EQ(v.final.line, QStringLiteral("P1-P2"));
    EXPECT_TRUE(v.final.available);
    EXPECT_EQ(v.final.azimuth, QStringLiteral("129°53'50.00\""));
    EXPECT_EQ(v.final.sigma, QStringLiteral("± 11.2\""));
    EXPECT_EQ(v.final.back, QStringLiteral("back azimuth 309°53'50.00\""));

    // The lights: spreads of 20″ within 40″, no drift, and the mean error 11.2″ above 10″.
    bool sawMeanError = false;
    for (const JobCheckLight& c : v.checks) {
        if (c.title == QStringLiteral("Mean error of the orientation")) {
            sawMeanError = true;
            EXPECT_FALSE(c.pass);
            EXPECT_EQ(c.figure, QStringLiteral("11.2\""));
            EXPECT_EQ(c.limit, QStringLiteral("10.0\""));
            EXPECT_EQ(c.subject, QStringLiteral("P1-P2"));
        } else {
            EXPECT_TRUE(c.pass) << c.title.toStdString() << " " << c.figure.toStdString();
        }
        if (c.title == QStringLiteral("Run-to-run spread"))
            EXPECT_TRUE(c.subject == QStringLiteral("K1-K2 before") || c.subject == QStringLiteral("K1-K2 after"))
                << c.subject.toStdString();
        if (c.title == QStringLiteral("Constant drift before/after"))
            EXPECT_EQ(c.subject, QStringLiteral("Δ after − Δ before"));
    }
    EXPECT_TRUE(sawMeanError);
    // The failing check flags the runs it comes from, and keeps them.
    EXPECT_TRUE(m1.flagged);
    EXPECT_EQ(m1.flags, QStringLiteral("Mean error of the orientation"));
    EXPECT_FALSE(v.runs[0].flagged);
    EXPECT_EQ(v.runs[0].flags, QString());
}

TEST(JobView, TheJobsUnitIsUsedEverywhere) {
    survey::Job job = handWorkedJob();
    job.units = survey::ProjectUnit::Gon;
    const JobView v = viewOf(job);
    // 129°53′50″ = 129.897222° = 144.330247 gon; 11.21″ = 0.00346 gon.
    EXPECT_EQ(v.final.azimuth, QStringLiteral("144.33025 gon"));
    EXPECT_EQ(v.final.sigma, QStringLiteral("± 0.00346 gon"));
    EXPECT_TRUE(v.settings.contains(QStringLiteral("gon"))) << v.settings.toStdString();
    job.units = survey::ProjectUnit::Mil6000;
    // 129.897222° · 6000/360 = 2164.954 mil6000.
    EXPECT_EQ(viewOf(job).final.azimuth, QStringLiteral("2164.954 mil6000"));
}

TEST(JobView, TheNextStepAndTheDecisionsAreSpelledOut) {
    survey::Job job = test::sampleJob();
    EXPECT_EQ(viewOf(job).nextStep, QStringLiteral("known edge K1-K2 (before): run 1 of 3"));
    test::addOrFail(job, test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(3.0), deg(40.0)));
    EXPECT_EQ(viewOf(job).nextStep, QStringLiteral("known edge K1-K2 (before): run 2 of 3"));

    survey::Run bad = test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(3.0), deg(40.0));
    bad.measured.valid = false;
    bad.measured.problem = "Earth-rate ratio 1.5";
    test::addOrFail(job, bad);
    int id = 0;
    ASSERT_EQ(survey::addRun(job, test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(3.0), deg(40.0)), &id), "");
    ASSERT_EQ(survey::decideRun(job, id, true, "table bumped"), "");
    const JobView v = viewOf(job);
    ASSERT_EQ(v.runs.size(), 3);
    EXPECT_TRUE(v.runs[1].invalid);
    EXPECT_EQ(v.runs[1].status, QStringLiteral("invalid QA: Earth-rate ratio 1.5"));
    EXPECT_EQ(v.runs[1].measured, QStringLiteral("—"));
    EXPECT_TRUE(v.runs[2].rejected);
    EXPECT_EQ(v.runs[2].status, QStringLiteral("rejected: table bumped"));
    // Neither counts: the procedure still asks for the second run.
    EXPECT_EQ(v.nextStep, QStringLiteral("known edge K1-K2 (before): run 2 of 3"));
    EXPECT_FALSE(v.final.available);
    EXPECT_EQ(v.final.line, QStringLiteral("P1-P2"));
    EXPECT_EQ(v.final.azimuth, QStringLiteral("—"));

    survey::Job empty;
    empty.name = "x";
    EXPECT_EQ(viewOf(empty).nextStep, QStringLiteral("add a known edge"));
    EXPECT_EQ(viewOf(empty).final.line, QString());
}

}  // namespace
}  // namespace nf::op
