// The job file round trip, and bad input: each refused with a message naming the field, the
// job left as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "survey/job_json.h"
#include "survey_sample_job.h"

namespace nf::survey {
namespace {

using test::deg;
using test::sec;

Job fullJob() {
    Job job = test::sampleJob();
    job.stations[0].geodetic = GeodeticPosition{deg(30.5), deg(114.25), 42.0};
    job.stations[0].grid = GridPosition{38500123.456, 3375000.789, "EPSG:4526"};
    job.stations[0].laplace_rad = sec(4.5);
    job.lines[1].arcToChord_rad = sec(-0.3);
    job.procedure = Procedure{4, 2, 3};
    job.tolerancePreset = TolerancePreset::Custom;
    job.customLimits = {sec(10.0), sec(5.0), sec(15.0), sec(20.0)};
    job.units = ProjectUnit::Mil6000;
    survey::Run a = test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(5.0), deg(40.4), sec(1.5));
    a.measured.reversal = true;
    a.sessionUuid = "3f1c2a9e-7b0d-4c55-9a61-0d2f7e8b1c44";
    test::addOrFail(job, a);
    survey::Run b = test::sampleRun("P1-P2", RunGroup::Middle, deg(100.0), sec(6.0), deg(45.0));
    b.rejected = true;
    b.reason = "target not sighted";
    test::addOrFail(job, b);
    survey::Run c = test::sampleRun("K1-K2", RunGroup::After, 0.0, 0.0, deg(40.4));
    c.measured.valid = false;
    c.measured.problem = "Earth-rate ratio 0.4 is off 1";
    test::addOrFail(job, c);
    return job;
}

TEST(JobJson, RoundTrip) {
    const Job job = fullJob();
    Job back;
    ASSERT_EQ(jobFromJson(jobToJson(job), back), "");
    EXPECT_EQ(jobToJson(back), jobToJson(job));  // everything written is read
    EXPECT_EQ(back.procedure.before, 4);
    EXPECT_EQ(back.tolerancePreset, TolerancePreset::Custom);
    EXPECT_NEAR(back.customLimits.constantDrift_rad, sec(15.0), 1e-15);
    EXPECT_EQ(back.units, ProjectUnit::Mil6000);
    ASSERT_TRUE(back.stations[0].grid);
    EXPECT_EQ(back.stations[0].grid->crs, "EPSG:4526");
    EXPECT_NEAR(back.stations[0].geodetic->latitude_rad, deg(30.5), 1e-15);
    EXPECT_NEAR(*back.stations[0].convergence_rad, deg(0.4), 1e-15);
    EXPECT_FALSE(back.stations[1].convergence_rad);
    EXPECT_NEAR(*back.lines[0].gridAzimuth_rad, deg(60.0), 1e-15);
    EXPECT_TRUE(back.runs[1].rejected);
    EXPECT_EQ(back.runs[1].reason, "target not sighted");
    EXPECT_FALSE(back.runs[2].measured.valid);
    EXPECT_TRUE(back.runs[0].measured.reversal);
    EXPECT_NEAR(back.runs[0].betaSigma_rad, sec(1.5), 1e-15);
    EXPECT_EQ(back.runs[2].id, 3);
    EXPECT_EQ(back.runs[0].sessionUuid, "3f1c2a9e-7b0d-4c55-9a61-0d2f7e8b1c44");
    EXPECT_EQ(back.runs[1].sessionUuid, "");
}

// Files written before runs knew their archived session have no "session_uuid": they load.
TEST(JobJson, AFileWithoutSessionUuidsLoads) {
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(jobToJson(fullJob()));
    for (auto& run : doc["runs"]) run.erase("session_uuid");
    Job back;
    ASSERT_EQ(jobFromJson(doc.dump(), back), "");
    ASSERT_EQ(back.runs.size(), 3u);
    EXPECT_EQ(back.runs[0].sessionUuid, "");
    EXPECT_NEAR(back.runs[0].beta_rad, deg(40.4), 1e-15);
    doc["runs"][0]["session_uuid"] = 7;
    EXPECT_EQ(jobFromJson(doc.dump(), back).rfind("runs[0].session_uuid: expected a string", 0), 0u);
}

// The job's file with one change made by `edit`, then read over a job that must not change.
std::string readEdited(const std::function<void(nlohmann::ordered_json&)>& edit) {
    nlohmann::ordered_json doc = nlohmann::ordered_json::parse(jobToJson(fullJob()));
    edit(doc);
    Job job = test::sampleJob();
    const std::string before = jobToJson(job);
    const std::string e = jobFromJson(doc.dump(), job);
    EXPECT_EQ(jobToJson(job), before) << "the job changed on: " << e;
    return e;
}

TEST(JobJson, BadInputNamesTheFieldAndChangesNothing) {
    using J = nlohmann::ordered_json;
    EXPECT_EQ(readEdited([](J& d) { d["runs"][0]["beta_deg"] = 360.0; }), "runs[0]: β must be in [0°, 360°)");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][0]["beta_deg"] = -0.5; }), "runs[0]: β must be in [0°, 360°)");
    EXPECT_EQ(readEdited([](J& d) { d["lines"][0].erase("grid_azimuth_deg"); }),
              "lines[0] (K1-K2): a known edge needs its grid azimuth");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][1]["line"] = "Q1-Q2"; }), "runs[1]: unknown line \"Q1-Q2\"");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][0]["measured"]["azimuth_deg"] = "20"; }),
              "runs[0].measured.azimuth_deg: not a finite number (found \"20\")");
    EXPECT_EQ(readEdited([](J& d) { d["lines"][0]["grid_azimuth_deg"] = nullptr; }),
              "lines[0].grid_azimuth_deg: not a finite number (found null)");
    EXPECT_EQ(readEdited([](J& d) { d["stations"][0]["position"]["latitude_deg"] = 91.0; }),
              "stations[0] (K1): the latitude must be between −90° and 90°");
    EXPECT_EQ(readEdited([](J& d) { d["stations"][0]["grid"]["crs"] = ""; }),
              "stations[0] (K1): grid coordinates need their CRS");
    EXPECT_EQ(readEdited([](J& d) { d["stations"][2]["name"] = "K1"; }), "stations[2]: the name \"K1\" is used twice");
    EXPECT_EQ(readEdited([](J& d) { d["lines"][1]["grid_azimuth_deg"] = 10.0; }),
              "lines[1] (P1-P2): an edge to orient has no given azimuth (make it a known edge)");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][1]["group"] = "before"; }),
              "runs[1]: a before run belongs on the known edge, not on P1-P2");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][1]["group"] = "during"; }),
              "runs[1].group: expected \"before\", \"middle\" or \"after\"");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][1]["reason"] = ""; }), "runs[1]: a rejected run needs its reason");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][1]["id"] = 1; }), "runs[1]: the id must be a positive number used once");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][0]["beta_sigma_arcsec"] = -1.0; }),
              "runs[0]: β's σ must be a finite angle from 0 to below 1°");
    EXPECT_EQ(readEdited([](J& d) { d["lines"][0]["grid_azimuth_sigm_arcsec"] = 1.0; }),
              "lines[0].grid_azimuth_sigm_arcsec: unknown key");
    EXPECT_EQ(readEdited([](J& d) { d["version"] = 2; }), "version: 2 is not supported (this program reads version 1)");
    EXPECT_EQ(readEdited([](J& d) { d["format"] = "northfinder-calibration"; }),
              "format: expected \"northfinder-job\" (found \"northfinder-calibration\")");
    EXPECT_EQ(readEdited([](J& d) { d["procedure"] = "3-2"; }),
              "procedure: expected three counts such as \"3-2-3\" (found \"3-2\")");
    EXPECT_EQ(readEdited([](J& d) { d["units"] = "grad"; }),
              "units: expected \"dms\", \"deg\", \"gon\", \"mil6400\" or \"mil6000\" (found \"grad\")");
    EXPECT_EQ(readEdited([](J& d) { d["tolerance"]["custom"]["run_spread_arcsec"] = 0.0; }),
              "tolerance run_spread: must be a positive angle below 1°");
    EXPECT_EQ(readEdited([](J& d) { d["stations"] = J::object(); }), "stations: expected an array (found {})");
    EXPECT_EQ(readEdited([](J& d) { d["runs"][0]["measured"].erase("valid"); }), "runs[0].measured.valid: missing");
}

TEST(JobJson, NotJsonAndNaN) {
    Job job = test::sampleJob();
    const std::string before = jobToJson(job);
    EXPECT_NE(jobFromJson("{\"format\": ", job), "");
    EXPECT_NE(jobFromJson("[1, 2]", job), "");
    // JSON has no NaN; nlohmann writes it as null, which is refused by name.
    Job nan = fullJob();
    nan.runs[0].beta_rad = NAN;
    EXPECT_EQ(validate(nan), "runs[0]: β must be in [0°, 360°)");
    EXPECT_NE(jobFromJson(jobToJson(nan), job).find("runs[0].beta_deg: not a finite number"), std::string::npos);
    EXPECT_EQ(jobToJson(job), before);
}

TEST(JobModel, EditsAreValidatedAndChangeNothingOnError) {
    Job job = test::sampleJob();
    const std::string before = jobToJson(job);
    EXPECT_EQ(addRun(job, test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(5.0), kTwoPi)),
              "runs[0]: β must be in [0°, 360°)");
    EXPECT_EQ(addRun(job, test::sampleRun("nowhere", RunGroup::Before, deg(20.0), sec(5.0), 0.0)),
              "runs[0]: unknown line \"nowhere\"");
    EXPECT_EQ(addRun(job, test::sampleRun("K1-K2", RunGroup::Before, NAN, sec(5.0), 0.0)),
              "runs[0]: the measured azimuth T must be in [0°, 360°)");
    EXPECT_EQ(addRun(job, test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), NAN, 0.0)),
              "runs[0]: the measured σ_T must be a finite angle above 0 and below 1°");
    Line noAzimuth;
    noAzimuth.name = "K1-P1";
    noAzimuth.station = "K1";
    noAzimuth.target = "P1";
    noAzimuth.knownEdge = true;
    EXPECT_EQ(addLine(job, noAzimuth), "lines[2] (K1-P1): a known edge needs its grid azimuth");
    Station bad;
    bad.name = "X\n";
    EXPECT_EQ(addStation(job, bad), "stations[4]: the name \"X\\x0A\" holds a control character");
    bad.name = "X";
    bad.convergence_rad = NAN;
    EXPECT_EQ(addStation(job, bad), "stations[4] (X): the meridian convergence must be a finite angle within ±90°");
    EXPECT_EQ(jobToJson(job), before);
    int id = 0;
    ASSERT_EQ(addRun(job, test::sampleRun("K1-K2", RunGroup::Before, deg(20.0), sec(5.0), 0.0), &id), "");
    EXPECT_EQ(id, 1);
}

}  // namespace
}  // namespace nf::survey
