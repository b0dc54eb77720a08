// The report data (JSON, CSV) and the GNU Gama XML export of a reduced 3-2-3 job. The XML is
// read back with a real XML parser (QXmlStreamReader) and checked for the documented elements.
#include <gtest/gtest.h>

#include <QString>
#include <QXmlStreamReader>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <vector>

#include "core/units.h"
#include "survey/gama_xml.h"
#include "survey/reduction.h"
#include "survey/report_data.h"
#include "survey_sample_job.h"

namespace nf::survey {
namespace {

using test::deg;
using test::sec;

// The hand-worked job of instrument_constant_test: Δ̄ = 35″, α_t = 144°30'40" ± √41.4167″.
Job reducedJob(JobReduction& r) {
    Job job = test::sampleJob(60.0, 3.0, 0.4, 0.5);
    job.name = "Tunnel <A&B>";
    job.stations[2].grid = GridPosition{500123.25, 3375000.5, "EPSG:4547"};
    auto known = [&](RunGroup g, double d) {
        test::addOrFail(job, test::sampleRun("K1-K2", g, deg(20.0) - sec(d), sec(5.0), deg(40.4)));
    };
    for (double d : {30.0, 34.0, 26.0}) known(RunGroup::Before, d);
    test::addOrFail(job, test::sampleRun("P1-P2", RunGroup::Middle, deg(100.0), sec(6.0), deg(45.0), sec(2.0)));
    test::addOrFail(job,
                    test::sampleRun("P1-P2", RunGroup::Middle, deg(100.0) + sec(10.0), sec(6.0), deg(45.0), sec(2.0)));
    for (double d : {40.0, 48.0, 32.0}) known(RunGroup::After, d);
    survey::Run rejected = test::sampleRun("P1-P2", RunGroup::Middle, deg(101.0), sec(6.0), deg(45.0));
    rejected.rejected = true;
    rejected.reason = "wrong target, \"P3\"";
    test::addOrFail(job, rejected);
    EXPECT_EQ(reduce(job, r), "");
    return job;
}

const double kSigma = std::sqrt(16.416666666666667 + 25.0);  // arcsec

TEST(ReportJson, HoldsTheOrientationTable) {
    JobReduction r;
    const Job job = reducedJob(r);
    const auto j = nlohmann::json::parse(reportJson(job, r));
    EXPECT_EQ(j["format"], "northfinder-orientation-report");
    EXPECT_EQ(j["procedure"], "3-2-3");
    EXPECT_EQ(j["units"], "dms");
    EXPECT_EQ(j["instrument"], "simulated");
    const auto& k = j["known_edges"][0];
    EXPECT_EQ(k["line"], "K1-K2");
    EXPECT_NEAR(k["grid_azimuth_deg"].get<double>(), 60.0, 1e-12);
    EXPECT_NEAR(k["convergence_deg"].get<double>(), 0.4, 1e-12);
    const auto& c = j["instrument_constant"];
    EXPECT_NEAR(c["before"]["value_arcsec"].get<double>(), 30.0, 1e-6);
    EXPECT_NEAR(c["after"]["value_arcsec"].get<double>(), 40.0, 1e-6);
    EXPECT_NEAR(c["drift_arcsec"].get<double>(), 10.0, 1e-6);
    EXPECT_NEAR(c["applied"]["value_arcsec"].get<double>(), 35.0, 1e-6);
    const auto& o = j["oriented_edges"][0];
    EXPECT_EQ(o["station"], "P1");
    EXPECT_EQ(o["target"], "P2");
    EXPECT_NEAR(o["grid_azimuth_deg"].get<double>(), 144.5 + 40.0 / 3600.0, 1e-9);
    EXPECT_EQ(o["grid_azimuth_text"], "144\u00b030'40.00\"");
    EXPECT_NEAR(o["back_azimuth_deg"].get<double>(), 324.5 + 40.0 / 3600.0, 1e-9);
    EXPECT_NEAR(o["sigma_arcsec"].get<double>(), kSigma, 1e-6);
    EXPECT_NEAR(o["convergence_deg"].get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(o["target_true_deg"].get<double>(), 145.0 + 40.0 / 3600.0, 1e-9);
    ASSERT_EQ(j["runs"].size(), 9u);
    EXPECT_EQ(j["runs"][8]["decision"], "rejected");
    EXPECT_EQ(j["runs"][8]["reason"], "wrong target, \"P3\"");
    EXPECT_EQ(j["runs"][8]["used"], false);
    EXPECT_EQ(j["runs"][0]["started_utc"], "2026-12-17T10:00:00Z");
    EXPECT_EQ(j["runs"][0]["duration_s"], 600.0);
    EXPECT_EQ(j["runs"][0]["qa_valid"], true);
    // The checks: spread before and after, orientations, mean error, drift — all with figure and limit.
    std::map<std::string, int> kinds;
    for (const auto& check : j["checks"]) {
        ++kinds[check["check"].get<std::string>()];
        EXPECT_TRUE(check["figure_arcsec"].is_number());
        EXPECT_TRUE(check["limit_arcsec"].is_number());
    }
    EXPECT_EQ(kinds["run_spread"], 2);
    EXPECT_EQ(kinds["independent_orientations"], 1);
    EXPECT_EQ(kinds["orientation_mean_error"], 1);
    EXPECT_EQ(kinds["constant_drift"], 1);
    EXPECT_EQ(j["next_step"], "complete");
}

std::vector<std::string> csvRow(const std::string& line) {  // RFC 4180, enough for this test
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        if (quoted && ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
            fields.back() += '"';
            ++i;
        } else if (ch == '"') {
            quoted = !quoted;
        } else if (ch == ',' && !quoted) {
            fields.emplace_back();
        } else {
            fields.back() += ch;
        }
    }
    return fields;
}

TEST(ReportCsv, OneRowPerLineAndPerRun) {
    JobReduction r;
    const Job job = reducedJob(r);
    std::istringstream in(reportCsv(job, r));
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) rows.push_back(csvRow(line));
    ASSERT_EQ(rows.size(), 1u + 2u + 9u);  // header, two lines, nine runs
    const auto& header = rows[0];
    auto col = [&](const char* name) {
        const auto it = std::find(header.begin(), header.end(), name);
        EXPECT_NE(it, header.end()) << name;
        return static_cast<std::size_t>(it - header.begin());
    };
    for (const auto& row : rows) EXPECT_EQ(row.size(), header.size());
    EXPECT_EQ(rows[1][col("record")], "line");
    EXPECT_EQ(rows[1][col("role")], "known");
    EXPECT_EQ(rows[2][col("line")], "P1-P2");
    EXPECT_EQ(rows[2][col("role")], "oriented");
    EXPECT_NEAR(std::stod(rows[2][col("grid_azimuth_deg")]), 144.5 + 40.0 / 3600.0, 1e-8);
    EXPECT_NEAR(std::stod(rows[2][col("grid_azimuth_sigma_arcsec")]), kSigma, 1e-3);
    EXPECT_NEAR(std::stod(rows[2][col("back_azimuth_deg")]), 324.5 + 40.0 / 3600.0, 1e-8);
    EXPECT_EQ(rows[3][col("record")], "run");
    EXPECT_EQ(rows[3][col("group")], "before");
    EXPECT_NEAR(std::stod(rows[3][col("constant_arcsec")]), 30.0, 1e-3);
    EXPECT_EQ(rows[3][col("qa")], "valid");
    EXPECT_EQ(rows[11][col("decision")], "rejected");
    EXPECT_EQ(rows[11][col("reason")], "wrong target, \"P3\"");  // quoted and read back whole
    EXPECT_EQ(rows[3][col("convergence_deg")].substr(0, 5), "0.400");
}

struct GamaAzimuth {
    std::string from, to, val, stdev;
};

// Parse with a real XML reader: well-formed, namespaced, the documented nesting.
std::vector<GamaAzimuth> parseGama(const std::string& xml, std::vector<std::string>& points) {
    QXmlStreamReader reader(QString::fromStdString(xml));
    std::vector<GamaAzimuth> out;
    std::vector<std::string> path;
    while (!reader.atEnd()) {
        reader.readNext();
        if (reader.isStartElement()) {
            EXPECT_EQ(reader.namespaceUri().toString(), "http://www.gnu.org/software/gama/gama-local");
            path.push_back(reader.name().toString().toStdString());
            const auto a = reader.attributes();
            if (path.back() == "azimuth") {
                EXPECT_EQ(path.size(), 4u);
                EXPECT_EQ(path[2], "points-observations");
                out.push_back({a.value("from").toString().toStdString(), a.value("to").toString().toStdString(),
                               a.value("val").toString().toStdString(), a.value("stdev").toString().toStdString()});
            } else if (path.back() == "point") {
                points.push_back(a.value("id").toString().toStdString() + " x=" +
                                 a.value("x").toString().toStdString() + " y=" + a.value("y").toString().toStdString());
            } else if (path.back() == "network") {
                EXPECT_EQ(a.value("axes-xy").toString(), "ne");
                EXPECT_EQ(a.value("angles").toString(), "left-handed");
            }
            if (path.size() == 1) {
                EXPECT_EQ(path[0], "gama-local");
            }
            if (path.size() == 2) {
                EXPECT_EQ(path[1], "network");
            }
        } else if (reader.isEndElement()) {
            path.pop_back();
        }
    }
    EXPECT_FALSE(reader.hasError()) << reader.errorString().toStdString();
    return out;
}

TEST(GamaXml, ParsesAndHoldsTheAzimuthsInGon) {
    JobReduction r;
    const Job job = reducedJob(r);
    std::vector<std::string> points;
    const auto az = parseGama(gamaLocalXml(job, r, GamaAngles::Gon), points);
    ASSERT_EQ(az.size(), 1u);
    EXPECT_EQ(az[0].from, "P1");
    EXPECT_EQ(az[0].to, "P2");
    // 144°30'40" = 144.511111...° × 400/360 = 160.567901 gon; σ √41.4167″ = 6.4356″ / 0.324 = 19.86 cc.
    EXPECT_EQ(az[0].val, "160.567901");
    EXPECT_NEAR(std::stod(az[0].stdev), kSigma / 0.324, 0.006);
    ASSERT_EQ(points.size(), 1u);
    EXPECT_EQ(points[0], "P1 x=3375000.5000 y=500123.2500");  // x north, y east
}

TEST(GamaXml, ParsesAndHoldsTheAzimuthsInDms) {
    JobReduction r;
    const Job job = reducedJob(r);
    std::vector<std::string> points;
    const std::string xml = gamaLocalXml(job, r, GamaAngles::Dms);
    const auto az = parseGama(xml, points);
    ASSERT_EQ(az.size(), 1u);
    EXPECT_EQ(az[0].val, "144-30-40.000");
    EXPECT_TRUE(std::regex_match(az[0].val, std::regex(R"(\d+-\d\d-\d\d\.\d+)")));
    EXPECT_NEAR(std::stod(az[0].stdev), kSigma, 0.006);
    EXPECT_NE(xml.find("Tunnel &lt;A&amp;B&gt;"), std::string::npos);  // the job's name, escaped
}

TEST(GamaXml, NoOrientationNoObservation) {
    Job job = test::sampleJob();
    JobReduction r;
    ASSERT_EQ(reduce(job, r), "");
    std::vector<std::string> points;
    EXPECT_TRUE(parseGama(gamaLocalXml(job, r, GamaAngles::Gon), points).empty());
}

}  // namespace
}  // namespace nf::survey
