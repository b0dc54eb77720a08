// `northfinder-cli job` end to end on the simulator: a whole 3-2-3 job with a simulated
// instrument constant, its JSON and its deliverables (PDF text, CSV, JSON, Gama XML); and a
// bad-input test for every new entry: a clear one-line message naming the problem, exit code
// 2, and the job in the archive unchanged.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <cmath>

#include "cli_process.h"
#include "qt_wait.h"

namespace {

using nf::test::CliRun;
using nf::test::runCli;
using nf::test::runCliJson;

constexpr double kTrueReference_deg = 20.0;  // A, the true azimuth of the reference direction
constexpr double kConstant_arcsec = 25.0;    // Δ of the simulated instrument: it measures A − Δ
constexpr double kKnownAzimuth_deg = 60.0;   // α₀ of K1 → K2
constexpr double kOrientTruth_deg = 145.0;   // the true grid azimuth of P1 → P2

class JobCli : public ::testing::Test {
protected:
    void SetUp() override {
        nf::test::qtApp();
        ASSERT_TRUE(dir_.isValid());
        db_ = dir_.filePath("a.sqlite");
    }
    QStringList job(const QString& verb, const QStringList& more) const {
        return QStringList{"job", verb, "--archive", db_, "--job", "T1"} + more;
    }
    QJsonObject show() const { return runCliJson(job("show", {"--json"})); }

    /// The job K1 → K2 (known, 60°) and P1 → P2 on EPSG:4547; returns γ of K1 and P1 (deg).
    std::pair<double, double> makeJob() const {
        EXPECT_EQ(runCli({"job", "new", "--archive", db_, "--name", "T1", "--instrument", "sim"}).code, 0);
        EXPECT_EQ(runCli(job("add-station",
                             {"--name", "K1", "--latitude", "30.5", "--longitude", "114.8", "--crs", "EPSG:4547"}))
                      .code,
                  0);
        EXPECT_EQ(runCli(job("add-station", {"--name", "K2"})).code, 0);
        EXPECT_EQ(runCli(job("add-station", {"--name", "P1", "--easting", "578000", "--northing", "3376500",
                                             "--central-meridian", "114"}))
                      .code,
                  0);
        EXPECT_EQ(runCli(job("add-station", {"--name", "P2"})).code, 0);
        EXPECT_EQ(runCli(job("add-line", {"--from", "K1", "--to", "K2", "--known", "--azimuth", "60", "--unit", "deg",
                                          "--azimuth-sigma", "1"}))
                      .code,
                  0);
        const QJsonObject j = runCliJson(job("add-line", {"--from", "P1", "--to", "P2", "--json"}));
        const QJsonArray stations = j["stations"].toArray();
        return {stations[0].toObject()["convergence_deg"].toDouble(),
                stations[2].toObject()["convergence_deg"].toDouble()};
    }

    QTemporaryDir dir_;
    QString db_;
};

QString number(double v) { return QString::number(v, 'f', 10); }

TEST_F(JobCli, ASimulatedThreeTwoThreeJobRecoversTheConstantAndTheAzimuth) {
    const auto [gammaK, gammaP] = makeJob();
    // γ east of the CM in the north is positive; the series (docs/surveying.md) gives about
    // l·sinφ = 0.8° · sin 30.5° = 0.406°.
    EXPECT_NEAR(gammaK, 0.8 * std::sin(30.5 * M_PI / 180.0), 0.002);
    EXPECT_GT(gammaP, 0.0);
    // β from the reference direction to the target: A_t − A, with A_t = α + γ.
    const QString betaKnown = number(kKnownAzimuth_deg + gammaK - kTrueReference_deg);
    const QString betaOrient = number(kOrientTruth_deg + gammaP - kTrueReference_deg);
    const QStringList sim = {"--simulate",
                             "--azimuth",
                             number(kTrueReference_deg),
                             "--latitude",
                             "30.5",
                             "--duration",
                             "120",
                             "--instrument-constant",
                             number(kConstant_arcsec),
                             "--beta-sigma",
                             "1",
                             "--unit",
                             "deg",
                             "--json"};
    int seed = 1;
    for (const QString& beta :
         {betaKnown, betaKnown, betaKnown, betaOrient, betaOrient, betaKnown, betaKnown, betaKnown}) {
        const QJsonObject j =
            runCliJson(job("run", sim + QStringList{"--beta", beta, "--seed", QString::number(seed)}));
        EXPECT_EQ(j["filed_run"].toInt(), seed);
        ++seed;
    }
    const QJsonObject j = show();
    EXPECT_EQ(j["next_step"].toString(), "complete");
    const QJsonArray runs = j["runs"].toArray();
    ASSERT_EQ(runs.size(), 8);
    EXPECT_EQ(runs[3].toObject()["group"].toString(), "middle");
    EXPECT_EQ(runs[7].toObject()["group"].toString(), "after");
    EXPECT_EQ(runs[0].toObject()["session_uuid"].toString().size(), 36);  // the archived session

    const QJsonObject applied = j["instrument_constant"].toObject()["applied"].toObject();
    const double delta = applied["value_arcsec"].toDouble(), sigmaDelta = applied["sigma_arcsec"].toDouble();
    EXPECT_GT(sigmaDelta, 0.0);
    EXPECT_LT(std::abs(delta - kConstant_arcsec), sigmaDelta) << "Δ " << delta << "″ ± " << sigmaDelta;
    const QJsonObject edge = j["oriented_edges"].toArray()[0].toObject();
    ASSERT_TRUE(edge["available"].toBool());
    const double alphaError = (edge["grid_azimuth_deg"].toDouble() - kOrientTruth_deg) * 3600.0;
    EXPECT_LT(std::abs(alphaError), 2.0 * edge["sigma_arcsec"].toDouble())
        << "α_t off by " << alphaError << "″ ± " << edge["sigma_arcsec"].toDouble();
    EXPECT_NEAR(edge["back_azimuth_deg"].toDouble(), edge["grid_azimuth_deg"].toDouble() + 180.0, 1e-9);
    for (const QJsonValue& c : j["checks"].toArray()) EXPECT_TRUE(c.toObject()["pass"].toBool());

    // The deliverables.
    const QString pdf = dir_.filePath("r.pdf"), csv = dir_.filePath("r.csv"), json = dir_.filePath("r.json"),
                  gama = dir_.filePath("r.xml");
    const CliRun r =
        runCli(job("report", {"--pdf", pdf, "--csv", csv, "--json", json, "--gama", gama, "--language", "en"}));
    ASSERT_EQ(r.code, 0) << r.errText();
    QProcess text;
    text.start("pdftotext", {pdf, "-"});
    ASSERT_TRUE(text.waitForFinished(30000));
    const QString pdfText = QString::fromUtf8(text.readAllStandardOutput());
    EXPECT_TRUE(pdfText.contains("Gyro orientation results"));
    EXPECT_TRUE(pdfText.contains("Mean Δ applied"));
    EXPECT_TRUE(pdfText.contains(edge["grid_azimuth_text"].toString())) << pdfText.toStdString();
    EXPECT_TRUE(pdfText.contains(edge["back_azimuth_text"].toString()));
    QFile csvFile(csv);
    ASSERT_TRUE(csvFile.open(QIODevice::ReadOnly));
    EXPECT_EQ(csvFile.readAll().count('\n'), 1 + 2 + 8);  // header, two lines, eight runs
    QFile jsonFile(json);
    ASSERT_TRUE(jsonFile.open(QIODevice::ReadOnly));
    EXPECT_EQ(QJsonDocument::fromJson(jsonFile.readAll()).object()["format"].toString(),
              "northfinder-orientation-report");
    QFile xmlFile(gama);
    ASSERT_TRUE(xmlFile.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&xmlFile);
    int azimuths = 0;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("azimuth")) {
            ++azimuths;
            EXPECT_EQ(xml.attributes().value("from").toString(), "P1");
        }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_EQ(azimuths, 1);
}

// Each bad entry: exit 2, one line on stderr that holds `expected`, the job as it was.
class JobCliBadInput : public JobCli {
protected:
    void expectRefused(const QStringList& args, const QString& expected) {
        const QByteArray before = runCli(job("show", {"--json"})).out;
        const CliRun r = runCli(args);
        EXPECT_EQ(r.code, 2) << args.join(' ').toStdString() << "\nstderr: " << r.errText();
        EXPECT_EQ(r.err.count('\n'), 1) << r.errText();
        EXPECT_TRUE(QString::fromUtf8(r.err).contains(expected))
            << args.join(' ').toStdString() << "\nstderr: " << r.errText() << "\nexpected: " << expected.toStdString();
        const QByteArray after = runCli(job("show", {"--json"})).out;
        // The report's "generated" time is not in the JSON, so the same job prints the same bytes.
        EXPECT_EQ(after, before) << args.join(' ').toStdString();
    }
};

TEST_F(JobCliBadInput, EveryEntryIsCheckedAndChangesNothing) {
    makeJob();
    // Stations: impossible coordinates, a CRS PROJ does not know, half a position, two positions.
    expectRefused(job("add-station", {"--name", "X", "--latitude", "95", "--longitude", "114"}), "latitude");
    expectRefused(job("add-station", {"--name", "X", "--latitude", "30", "--longitude", "114", "--crs", "EPSG:99999"}),
                  "EPSG:99999");
    expectRefused(job("add-station", {"--name", "X", "--latitude", "30", "--longitude", "100", "--crs", "EPSG:4547"}),
                  "station X");
    expectRefused(job("add-station", {"--name", "X", "--easting", "500000"}), "give both --easting and --northing");
    expectRefused(job("add-station", {"--name", "X", "--easting", "5e5", "--northing", "3e6"}),
                  "grid coordinates need their CRS or central meridian");
    expectRefused(job("add-station", {"--name", "X", "--latitude", "30", "--longitude", "114", "--crs", "EPSG:4547",
                                      "--central-meridian", "114"}),
                  "not both");
    expectRefused(job("add-station", {"--name", "K1"}), "\"K1\" is used twice");
    // Lines: a known edge without an azimuth, an azimuth out of range, a unit nobody knows.
    expectRefused(job("add-line", {"--from", "K1", "--to", "P2", "--known"}), "a known edge needs its grid azimuth");
    expectRefused(job("add-line", {"--from", "K1", "--to", "P2", "--azimuth", "30"}), "add --known");
    expectRefused(job("add-line", {"--from", "K1", "--to", "P2", "--known", "--azimuth", "400", "--unit", "deg"}),
                  "the grid azimuth must be in [0°, 360°)");
    expectRefused(job("add-line", {"--from", "K1", "--to", "P2", "--known", "--azimuth", "30", "--unit", "furlong"}),
                  "--unit: \"furlong\"");
    expectRefused(job("add-line", {"--from", "K1", "--to", "Q"}), "unknown target \"Q\"");
    // Runs: β out of range or not an angle, σ missing, an unknown line; nothing is simulated then.
    const QStringList sim = {"--simulate", "--duration", "60", "--beta-sigma", "1", "--unit", "deg"};
    expectRefused(job("run", sim + QStringList{"--beta", "360"}), "β must be an angle in [0°, 360°)");
    expectRefused(job("run", sim + QStringList{"--beta", "-1"}), "β must be an angle in [0°, 360°)");
    expectRefused(job("run", sim + QStringList{"--beta", "abc"}), "--beta");
    expectRefused(job("run", {"--simulate", "--beta", "40"}), "--beta-sigma");
    expectRefused(job("run", sim + QStringList{"--beta", "40", "--line", "Q-R"}), "the job has no line \"Q-R\"");
    expectRefused(job("run", {"--turntable", "/nonexistent", "--gyro", "/nonexistent", "--latitude", "30", "--beta",
                              "40", "--beta-sigma", "1", "--instrument-constant", "5"}),
                  "--instrument-constant applies to --simulate only");
    // Decisions and settings.
    expectRefused(job("decide", {"--run", "1", "--reject", ""}), "needs a reason");
    expectRefused(job("decide", {"--run", "9", "--accept"}), "no run 9");
    expectRefused(job("decide", {"--run", "1"}), "--reject REASON or --accept");
    expectRefused(job("report", {}), "give at least one of --pdf, --csv, --json, --gama");
    expectRefused({"job", "show", "--archive", db_, "--job", "nowhere"}, "no job named \"nowhere\"");
    expectRefused({"job", "new", "--archive", db_, "--name", "T2", "--procedure", "0-2-3"}, "--procedure");
    expectRefused({"job", "new", "--archive", db_, "--name", "T2", "--tolerance", "30"}, "--tolerance: \"30\"");
    expectRefused({"job", "new", "--archive", db_, "--name", "T2", "--tolerance", "custom"}, "--run-spread");
    expectRefused({"job", "new", "--archive", db_, "--name", "T2", "--units", "furlong"}, "--units");
    expectRefused({"job", "frobnicate"}, "unknown verb");
    const CliRun list = runCli({"job", "list", "--archive", db_});
    EXPECT_EQ(list.out.count('\n'), 1);  // T2 was never made
}

}  // namespace
