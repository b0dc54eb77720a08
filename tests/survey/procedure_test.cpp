// The procedure: parsing "3-2-3", the next step of a job as runs come in, and decisions on runs.
#include <gtest/gtest.h>

#include <vector>

#include "survey/job.h"
#include "survey/procedure.h"
#include "survey_sample_job.h"

namespace nf::survey {
namespace {

using test::deg;
using test::sec;

TEST(Procedure, ParsesAndRefuses) {
    Procedure p;
    ASSERT_EQ(parseProcedure("4-1-2", p), "");
    EXPECT_EQ(p.before, 4);
    EXPECT_EQ(p.middle, 1);
    EXPECT_EQ(p.after, 2);
    EXPECT_EQ(procedureText(p), "4-1-2");
    ASSERT_EQ(parseProcedure("2-2-0", p), "");
    EXPECT_EQ(p.after, 0);
    const Procedure kept = p;
    for (const char* bad : {"3-2", "3-2-3-1", "a-b-c", "3--3", "", "3-2-+3", "3-2-3 ", "3.0-2-3", "21-2-3"}) {
        const std::string e = parseProcedure(bad, p);
        EXPECT_NE(e.find("procedure"), std::string::npos) << bad;
        EXPECT_EQ(procedureText(p), procedureText(kept)) << bad;
    }
    EXPECT_EQ(parseProcedure("0-2-3", p), "procedure: the runs before must be from 1 to 20");
    EXPECT_EQ(parseProcedure("3-0-3", p), "procedure: the orientations must be from 1 to 20");
    EXPECT_EQ(procedureText(Procedure{}), "3-2-3");  // the default
}

TEST(Procedure, NextStepFollowsThreeTwoThree) {
    Job job = test::sampleJob();
    auto next = [&] { return describe(nextStep(job)); };
    auto known = [&](RunGroup g) { test::addOrFail(job, test::sampleRun("K1-K2", g, deg(20.0), sec(5.0), deg(40.4))); };
    auto orient = [&] {
        test::addOrFail(job, test::sampleRun("P1-P2", RunGroup::Middle, deg(80.0), sec(5.0), deg(10.0)));
    };
    EXPECT_EQ(next(), "known edge K1-K2 (before): run 1 of 3");
    known(RunGroup::Before);
    EXPECT_EQ(next(), "known edge K1-K2 (before): run 2 of 3");
    known(RunGroup::Before);
    known(RunGroup::Before);
    EXPECT_EQ(next(), "edge to orient P1-P2: run 1 of 2");
    const NextStep s = nextStep(job);
    EXPECT_EQ(s.group, RunGroup::Middle);
    EXPECT_FALSE(s.knownEdge);
    orient();
    EXPECT_EQ(next(), "edge to orient P1-P2: run 2 of 2");
    orient();
    EXPECT_EQ(next(), "known edge K1-K2 (after): run 1 of 3");
    known(RunGroup::After);
    known(RunGroup::After);
    known(RunGroup::After);
    EXPECT_TRUE(nextStep(job).complete);
    EXPECT_EQ(next(), "complete");

    // Rejecting a run keeps it in the job, and the procedure asks for it again.
    ASSERT_EQ(decideRun(job, 2, true, "table bumped"), "");
    EXPECT_EQ(job.runs.size(), 8u);
    EXPECT_TRUE(job.runs[1].rejected);
    EXPECT_EQ(job.runs[1].reason, "table bumped");
    EXPECT_EQ(next(), "known edge K1-K2 (before): run 3 of 3");
    // Accepting it again restores the step; the reason stays as the note.
    ASSERT_EQ(decideRun(job, 2, false, "bump was elsewhere"), "");
    EXPECT_EQ(next(), "complete");
}

TEST(Procedure, AJobWithoutItsLinesAsksForThem) {
    Job job = test::sampleJob();
    const std::vector<Line> lines = job.lines;
    job.lines.clear();
    EXPECT_EQ(describe(nextStep(job)), "add a known edge");
    EXPECT_FALSE(nextStep(job).complete);
    job.lines = {lines[1]};
    EXPECT_EQ(describe(nextStep(job)), "add a known edge");
    job.lines = {lines[0]};
    EXPECT_EQ(describe(nextStep(job)), "add an edge to orient");
    job.lines = lines;
    EXPECT_EQ(describe(nextStep(job)), "known edge K1-K2 (before): run 1 of 3");
}

TEST(Procedure, AnInvalidMeasurementDoesNotCount) {
    Job job = test::sampleJob();
    survey::Run r = test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(5.0), deg(40.4));
    r.measured.valid = false;
    r.measured.problem = "Earth-rate ratio 0.5";
    test::addOrFail(job, r);
    EXPECT_EQ(describe(nextStep(job)), "known edge K1-K2 (before): run 1 of 3");
}

TEST(Procedure, DecisionsAreChecked) {
    Job job = test::sampleJob();
    test::addOrFail(job, test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(5.0), deg(40.4)));
    EXPECT_EQ(decideRun(job, 1, true, ""), "runs[0]: a rejected run needs its reason");
    EXPECT_FALSE(job.runs[0].rejected);
    EXPECT_EQ(decideRun(job, 7, true, "x"), "no run 7 in the job");
}

}  // namespace
}  // namespace nf::survey
