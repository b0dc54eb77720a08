// The app-level orientation job: every edit is validated and saved to the archive at once, a
// bad entry changes nothing (job, archive, signal), γ of a station comes from geodesy (checked
// against the ellipsoidal series, not PROJ), runs are filed on the step the procedure names,
// and a whole 3-2-3 job reduces to the hand-worked Δ and α_t.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>

#include <cmath>

#include "app/archive/archive.h"
#include "app/archive/job_records.h"
#include "app/station/orientation_job.h"
#include "archive/archive_fixtures.h"
#include "core/units.h"
#include "qt_wait.h"
#include "survey/job_json.h"

namespace nf::runs {
namespace {

double deg(double d) { return units::degToRad(d); }
double sec(double s) { return units::arcsecToRad(s); }

// γ on the GRS 80 ellipsoid by the Gauss–Krüger series (docs/surveying.md), independent of PROJ:
// γ = l·sinφ·[1 + (l²cos²φ/3)(1 + 3η² + 2η⁴) + (l⁴cos⁴φ/15)(2 − t²)].
double convergenceSeries(double latDeg, double lonDeg, double cmDeg) {
    const double f = 1.0 / 298.257222101, e2 = f * (2.0 - f), ep2 = e2 / (1.0 - e2);
    const double phi = deg(latDeg), l = deg(lonDeg - cmDeg);
    const double c = std::cos(phi), t = std::tan(phi), eta2 = ep2 * c * c;
    return l * std::sin(phi) *
           (1.0 + (l * l * c * c / 3.0) * (1.0 + 3.0 * eta2 + 2.0 * eta2 * eta2) +
            (std::pow(l, 4) * std::pow(c, 4) / 15.0) * (2.0 - t * t));
}

FindResult found(double azimuthDeg, double sigmaArcsec) {
    FindResult r;
    r.valid = true;
    r.azimuth_rad = units::wrapTwoPi(deg(azimuthDeg));
    r.sigma_rad = sec(sigmaArcsec);
    r.earthRateRatio = 1.0;
    return r;
}

RunEntry runEntry(double tDeg, double betaDeg, double sigmaArcsec = 4.0) {
    RunEntry e;
    e.result = found(tDeg, sigmaArcsec);
    e.sessionUuid = QStringLiteral("6a0e5d2c-0000-4000-8000-00000000000%1").arg(static_cast<int>(tDeg) % 10);
    e.startedUtc = QDateTime(QDate(2026, 12, 17), QTime(10, 0), Qt::UTC);
    e.duration_s = 300.0;
    e.beta_rad = deg(betaDeg);
    e.betaSigma_rad = sec(2.0);
    return e;
}

class OrientationJobTest : public archive::test::TempArchiveTest {
protected:
    void SetUp() override {
        TempArchiveTest::SetUp();
        ASSERT_EQ(archive_.open(path_), "");
    }

    /// The job as a second reader of the archive sees it.
    std::string stored(qint64 id) {
        archive::Archive other;
        EXPECT_EQ(other.open(path_), "");
        archive::JobRecord record;
        EXPECT_EQ(archive::JobRecords(other).load(id, record), "");
        return survey::jobToJson(record.job);
    }

    /// `edit` fails with a message containing `expected`, and neither the job nor the signal
    /// shows any change.
    void expectRefusedInMemory(OrientationJob& job, const std::function<QString()>& edit, const QString& expected) {
        const std::string before = survey::jobToJson(job.job());
        QSignalSpy spy(&job, &OrientationJob::changed);
        const QString e = edit();
        EXPECT_TRUE(e.contains(expected)) << "message: " << e.toStdString() << "\nexpected: " << expected.toStdString();
        EXPECT_EQ(survey::jobToJson(job.job()), before);
        EXPECT_EQ(spy.count(), 0);
    }
    /// ... nor the archive.
    void expectRefused(OrientationJob& job, const std::function<QString()>& edit, const QString& expected) {
        const std::string before = survey::jobToJson(job.job());
        expectRefusedInMemory(job, edit, expected);
        EXPECT_EQ(stored(job.id()), before);
    }

    /// A 3-2-3 job with stations given γ directly: known edge K1 → K2 at 60° ± 3″, γ₀ = 0.4°;
    /// edge to orient P1 → P2, γ = 0.5°.
    void makeJob(OrientationJob& job) {
        JobSettings s;
        s.name = QStringLiteral("Tunnel A");
        s.instrument = QStringLiteral("simulated NF-1");
        ASSERT_EQ(job.create(s), "");
        for (auto [name, gamma] : {std::pair{"K1", 0.4}, {"K2", NAN}, {"P1", 0.5}, {"P2", NAN}}) {
            StationEntry st;
            st.name = QString::fromLatin1(name);
            if (!std::isnan(gamma)) st.convergence_rad = deg(gamma);
            ASSERT_EQ(job.addStation(st), "") << name;
        }
        ASSERT_EQ(job.addLine({.name = "K1-K2",
                               .station = "K1",
                               .target = "K2",
                               .knownEdge = true,
                               .gridAzimuth_rad = deg(60.0),
                               .gridAzimuthSigma_rad = sec(3.0)}),
                  "");
        ASSERT_EQ(job.addLine({.name = "P1-P2", .station = "P1", .target = "P2"}), "");
    }

    archive::Archive archive_;
};

TEST_F(OrientationJobTest, EveryEditIsSavedAtOnceAndReopens) {
    OrientationJob job(archive_);
    QSignalSpy spy(&job, &OrientationJob::changed);
    EXPECT_FALSE(job.isOpen());
    EXPECT_EQ(job.addLine({.name = "x"}), QStringLiteral("no job is open"));
    makeJob(job);
    EXPECT_EQ(spy.count(), 1 + 4 + 2);
    ASSERT_TRUE(job.isOpen());
    EXPECT_EQ(job.uuid().size(), 36);
    EXPECT_EQ(stored(job.id()), survey::jobToJson(job.job()));
    int id = 0;
    ASSERT_EQ(job.fileRun(runEntry(20.0, 40.0), &id), "");
    EXPECT_EQ(id, 1);
    EXPECT_EQ(stored(job.id()), survey::jobToJson(job.job()));
    ASSERT_EQ(job.decideRun(1, true, QStringLiteral("target not sighted")), "");
    EXPECT_EQ(stored(job.id()), survey::jobToJson(job.job()));

    OrientationJob again(archive_);
    ASSERT_EQ(again.open(job.id()), "");
    EXPECT_EQ(again.uuid(), job.uuid());
    EXPECT_EQ(survey::jobToJson(again.job()), survey::jobToJson(job.job()));
    EXPECT_EQ(again.job().runs[0].sessionUuid, "6a0e5d2c-0000-4000-8000-000000000000");
    EXPECT_EQ(again.job().runs[0].startedUtc, "2026-12-17T10:00:00.000Z");
    EXPECT_TRUE(again.job().runs[0].rejected);
    EXPECT_EQ(again.open(999), QStringLiteral("no job 999 in the archive"));
    EXPECT_EQ(again.id(), job.id());  // a failed open keeps the current job

    // The archive reopened on another file: the job's row is not there, edits are refused.
    ASSERT_EQ(archive_.open(dir_.filePath(QStringLiteral("other.sqlite"))), "");
    expectRefusedInMemory(
        job, [&] { return job.decideRun(1, false, {}); }, QStringLiteral("the archive changed"));
    ASSERT_EQ(archive_.open(path_), "");

    job.close();
    EXPECT_FALSE(job.isOpen());
    EXPECT_EQ(job.job().runs.size(), 0u);
}

TEST_F(OrientationJobTest, CreateRefusesABadSetting) {
    OrientationJob job(archive_);
    JobSettings s;
    EXPECT_EQ(job.create(s), QStringLiteral("the job needs a name"));
    s.name = QStringLiteral("ok");
    s.procedure = {0, 2, 3};
    EXPECT_TRUE(job.create(s).contains(QStringLiteral("before"))) << job.create(s).toStdString();
    s.procedure = {};
    s.tolerancePreset = survey::TolerancePreset::Custom;  // with no custom limits
    EXPECT_NE(job.create(s), "");
    EXPECT_FALSE(job.isOpen());
    QList<archive::JobSummary> list;
    ASSERT_EQ(archive::JobRecords(archive_).list(list), "");
    EXPECT_TRUE(list.isEmpty());
}

TEST_F(OrientationJobTest, StationOnAGridGetsTheSeriesConvergence) {
    OrientationJob job(archive_);
    ASSERT_EQ(job.create({.name = QStringLiteral("grid")}), "");
    // Geodetic position on CGCS2000 3° Gauss–Krüger CM 114°E (EPSG:4547), east of the CM.
    StationEntry a;
    a.name = QStringLiteral("A");
    a.geodetic = survey::GeodeticPosition{deg(30.5), deg(114.8), 35.0};
    a.grid = GridChoice{.crs = QStringLiteral("EPSG:4547")};
    ASSERT_EQ(job.addStation(a), "");
    const survey::Station& sa = job.job().stations[0];
    ASSERT_TRUE(sa.convergence_rad);
    EXPECT_NEAR(*sa.convergence_rad, convergenceSeries(30.5, 114.8, 114.0), sec(0.01));
    EXPECT_GT(*sa.convergence_rad, 0.0);  // grid north east of true north: east of the CM in the north
    ASSERT_TRUE(sa.grid);
    EXPECT_EQ(sa.grid->crs, "EPSG:4547");
    EXPECT_GT(sa.grid->easting_m, 500000.0);

    // The same point given by its grid coordinates on a custom central meridian 114°E (GRS 80,
    // k = 1, 500 km false easting, which is EPSG:4547's definition): same γ, same position.
    StationEntry b;
    b.name = QStringLiteral("B");
    b.easting_m = sa.grid->easting_m;
    b.northing_m = sa.grid->northing_m;
    b.height_m = 35.0;
    b.grid = GridChoice{.centralMeridian_rad = deg(114.0)};
    ASSERT_EQ(job.addStation(b), "");
    const survey::Station& sb = job.job().stations[1];
    ASSERT_TRUE(sb.geodetic);
    EXPECT_NEAR(sb.geodetic->latitude_rad, deg(30.5), 1e-10);
    EXPECT_NEAR(sb.geodetic->longitude_rad, deg(114.8), 1e-10);
    EXPECT_NEAR(*sb.convergence_rad, convergenceSeries(30.5, 114.8, 114.0), sec(0.01));

    // Southern hemisphere, west of the CM (UTM 33S, CM 15°E): γ = l·sinφ·… is positive again.
    StationEntry c;
    c.name = QStringLiteral("C");
    c.geodetic = survey::GeodeticPosition{deg(-33.9), deg(13.2), 0.0};
    c.grid = GridChoice{.crs = QStringLiteral("EPSG:32733")};
    ASSERT_EQ(job.addStation(c), "");
    // UTM is on WGS 84; its flattening differs from GRS 80's by 1e-10 relative: nothing at 0.01″.
    EXPECT_NEAR(*job.job().stations[2].convergence_rad, convergenceSeries(-33.9, 13.2, 15.0), sec(0.01));
    EXPECT_GT(*job.job().stations[2].convergence_rad, 0.0);
}

TEST_F(OrientationJobTest, BadStationEntriesChangeNothing) {
    OrientationJob job(archive_);
    makeJob(job);
    StationEntry s;
    s.name = QStringLiteral("X");
    s.geodetic = survey::GeodeticPosition{deg(91.0), deg(114.0), 0.0};
    s.grid = GridChoice{.crs = QStringLiteral("EPSG:4547")};
    expectRefused(
        job, [&] { return job.addStation(s); }, QStringLiteral("station X: latitude 91"));
    s.grid.reset();  // impossible coordinates without a grid are refused too
    expectRefused(
        job, [&] { return job.addStation(s); }, QStringLiteral("latitude 91"));
    s.geodetic = survey::GeodeticPosition{deg(30.0), deg(114.0), 0.0};
    s.grid = GridChoice{.crs = QStringLiteral("EPSG:9999")};
    expectRefused(
        job, [&] { return job.addStation(s); }, QStringLiteral("EPSG:9999"));
    s.grid = GridChoice{.crs = QStringLiteral("EPSG:4547")};
    s.geodetic = survey::GeodeticPosition{deg(30.0), deg(100.0), 0.0};  // 14° from the zone's CM
    expectRefused(
        job, [&] { return job.addStation(s); }, QStringLiteral("station X: "));
    s.geodetic.reset();
    s.easting_m = 500000.0;
    expectRefused(
        job, [&] { return job.addStation(s); }, QStringLiteral("both easting and northing"));
    s.northing_m = std::nan("");
    expectRefused(
        job, [&] { return job.addStation(s); }, QStringLiteral("station X: "));
    StationEntry dup;
    dup.name = QStringLiteral("K1");
    expectRefused(
        job, [&] { return job.addStation(dup); }, QStringLiteral("\"K1\" is used twice"));
    StationEntry both;
    both.name = QStringLiteral("Y");
    both.geodetic = survey::GeodeticPosition{deg(30.0), deg(114.0), 0.0};
    both.grid = GridChoice{.crs = QStringLiteral("EPSG:4547")};
    both.convergence_rad = deg(0.1);
    expectRefused(
        job, [&] { return job.addStation(both); }, QStringLiteral("do not give it as well"));
}

TEST_F(OrientationJobTest, BadLinesChangeNothing) {
    OrientationJob job(archive_);
    makeJob(job);
    expectRefused(
        job, [&] { return job.addLine({.name = "K1-P1", .station = "K1", .target = "P1", .knownEdge = true}); },
        QStringLiteral("a known edge needs its grid azimuth"));
    expectRefused(
        job, [&] { return job.addLine({.name = "K1-Q", .station = "K1", .target = "Q"}); },
        QStringLiteral("unknown target \"Q\""));
    expectRefused(
        job,
        [&] {
            return job.addLine(
                {.name = "K2-P1", .station = "K2", .target = "P1", .knownEdge = true, .gridAzimuth_rad = deg(360.0)});
        },
        QStringLiteral("the grid azimuth must be in [0°, 360°)"));
}

TEST_F(OrientationJobTest, RunsGoWhereTheProcedureSaysAndBadRunsChangeNothing) {
    OrientationJob job(archive_);
    makeJob(job);
    EXPECT_EQ(survey::describe(job.nextStep()), "known edge K1-K2 (before): run 1 of 3");
    for (double beta : {360.0, -0.001}) {
        RunEntry e = runEntry(20.0, 0.0);
        e.beta_rad = deg(beta);
        expectRefused(
            job, [&] { return job.fileRun(e); }, QStringLiteral("β must be an angle in [0°, 360°)"));
    }
    RunEntry nan = runEntry(20.0, 0.0);
    nan.beta_rad = std::nan("");
    expectRefused(
        job, [&] { return job.fileRun(nan); }, QStringLiteral("β must be"));
    RunEntry wideSigma = runEntry(20.0, 40.0);
    wideSigma.betaSigma_rad = deg(2.0);
    expectRefused(
        job, [&] { return job.fileRun(wideSigma); }, QStringLiteral("β's σ"));
    RunEntry elsewhere = runEntry(20.0, 40.0);
    elsewhere.line = QStringLiteral("Q-R");
    expectRefused(
        job, [&] { return job.fileRun(elsewhere); }, QStringLiteral("the job has no line \"Q-R\""));
    expectRefused(
        job, [&] { return job.decideRun(7, true, QStringLiteral("why")); }, QStringLiteral("no run 7"));

    // T of the known edge: Δ = (α₀ + γ₀) − T₀ − β₀ with Δ = 30″, α₀ = 60°, γ₀ = 0.4°, β₀ = 40°:
    // T₀ = 20.4° − 30″.
    const double t0 = 20.4 - 30.0 / 3600.0;
    for (int i = 0; i < 3; ++i) ASSERT_EQ(job.fileRun(runEntry(t0, 40.0)), "");
    EXPECT_EQ(survey::describe(job.nextStep()), "edge to orient P1-P2: run 1 of 2");
    // A run on the known edge named explicitly in the middle of the job: "after" needs a usable
    // middle run first, so it is "before".
    RunEntry extra = runEntry(t0, 40.0);
    extra.line = QStringLiteral("K1-K2");
    int extraId = 0;
    ASSERT_EQ(job.fileRun(extra, &extraId), "");
    EXPECT_EQ(job.job().runs.back().group, survey::RunGroup::Before);
    expectRefused(
        job, [&] { return job.decideRun(extraId, true, QStringLiteral("  ")); }, QStringLiteral("needs a reason"));
    ASSERT_EQ(job.decideRun(extraId, true, QStringLiteral("extra")), "");

    // The edge to orient: α_t = T + Δ + β − γ = 100° + 30″ + 45° − 0.5° = 144.5° + 30″.
    for (int i = 0; i < 2; ++i) ASSERT_EQ(job.fileRun(runEntry(100.0, 45.0)), "");
    EXPECT_EQ(job.job().runs.back().group, survey::RunGroup::Middle);
    EXPECT_EQ(survey::describe(job.nextStep()), "known edge K1-K2 (after): run 1 of 3");
    for (int i = 0; i < 3; ++i) ASSERT_EQ(job.fileRun(runEntry(t0, 40.0)), "");
    EXPECT_TRUE(job.nextStep().complete);
    expectRefused(
        job, [&] { return job.fileRun(runEntry(t0, 40.0)); }, QStringLiteral("the procedure is complete"));

    survey::JobReduction r;
    ASSERT_EQ(job.reduction(r), "");
    EXPECT_NEAR(r.constant.applied.value_rad, sec(30.0), sec(1e-6));
    ASSERT_EQ(r.orientations.size(), 1u);
    ASSERT_TRUE(r.orientations[0].available);
    EXPECT_NEAR(r.orientations[0].grid_rad, deg(144.5 + 30.0 / 3600.0), sec(1e-6));
    EXPECT_NEAR(r.orientations[0].back_rad, deg(324.5 + 30.0 / 3600.0), sec(1e-6));
    // σ² = σ_Δ̄² + Σ(1/n)²(σ_T² + σ_β²) with identical runs (no scatter): Δ̄ from 6 runs of
    // σ_T = 4″, σ_β = 2″ and σ_α₀ = 3″ (the procedure's σ_Δ̄ is checked in survey's tests);
    // here only that it is larger than the runs' own part: sqrt((16 + 4) / 2) = 3.16″.
    EXPECT_GT(r.orientations[0].sigma_rad, sec(std::sqrt(10.0)));
}

TEST_F(OrientationJobTest, AnArchiveWriteFailureChangesNothing) {
    OrientationJob job(archive_);
    makeJob(job);
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("raw"));
        db.setDatabaseName(path_);
        ASSERT_TRUE(db.open());
        QSqlQuery q(db);
        ASSERT_TRUE(q.exec(QStringLiteral(
            "CREATE TRIGGER refuse BEFORE UPDATE ON jobs BEGIN SELECT RAISE(ABORT, 'the disk says no'); END")));
    }
    QSqlDatabase::removeDatabase(QStringLiteral("raw"));
    const std::string before = survey::jobToJson(job.job());
    QSignalSpy spy(&job, &OrientationJob::changed);
    const QString e = job.fileRun(runEntry(20.0, 40.0));
    EXPECT_TRUE(e.contains(QStringLiteral("the disk says no"))) << e.toStdString();
    EXPECT_EQ(survey::jobToJson(job.job()), before);
    EXPECT_EQ(spy.count(), 0);
}

TEST_F(OrientationJobTest, AnInvalidFindResultIsKeptNotCounted) {
    OrientationJob job(archive_);
    makeJob(job);
    RunEntry e = runEntry(20.0, 40.0);
    e.result.valid = false;
    e.result.problem = "Earth-rate ratio 0.4 is far from 1";
    e.result.azimuth_rad = std::nan("");
    e.result.earthRateRatio = std::nan("");
    ASSERT_EQ(job.fileRun(e), "");
    EXPECT_EQ(survey::describe(job.nextStep()), "known edge K1-K2 (before): run 1 of 3");
    EXPECT_EQ(stored(job.id()), survey::jobToJson(job.job()));  // no NaN in the stored file
    EXPECT_EQ(job.job().runs[0].measured.problem, "Earth-rate ratio 0.4 is far from 1");
}

}  // namespace
}  // namespace nf::runs
