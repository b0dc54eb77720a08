// Reprocessing a stored session with other options, and the plots recomputed from its raw
// samples, checked against the estimator run directly through core on the same samples.
#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

#include "app/station/reprocess.h"
#include "archive_sessions.h"
#include "core/residuals.h"
#include "qt_wait.h"

namespace nf::test {
namespace {

using op::ReprocessOptions;
using op::ReprocessOutcome;

// Direct run of core's estimator on the samples: the independent computation.
FindResult direct(const std::vector<Sample>& samples, const SimulationConfig& c, const EstimatorOptions& o) {
    EpochBuilder builder(c.instrument.counts_per_turn);
    return estimate(builder.convert(samples), c.site, c.instrument, o);
}

EstimatorOptions defaults(const SimulationConfig& c) {
    EstimatorOptions o;
    o.fallbackArw_rad_sqrt_s = c.instrument.arw_rad_sqrt_s;
    return o;
}

class Reprocess : public ::testing::Test {
protected:
    void SetUp() override { qtApp(); }
};

TEST_F(Reprocess, CompensationRemovesTheEncoderBiasAsCoreComputesIt) {
    TempArchive t;
    SimulatedSession s;
    s.azimuthDeg = 290.0;  // phi - psi near 90 deg: the first harmonic's bias is near its maximum (~1 deg)
    s.durationS = 60.0;
    s.encoderError = true;
    std::vector<Sample> samples;
    const qint64 id = storeSimulated(t.archive, s, &samples);
    ASSERT_GT(id, 0);
    const SimulationConfig c = configOf(s);

    ReprocessOptions o;
    o.compensation = paperEq12();
    o.calibrationName = QStringLiteral("eq12.json");
    ReprocessOutcome out;
    ASSERT_EQ(op::reprocess(t.archive, id, o, &out), QString());

    EstimatorOptions withComp = defaults(c);
    withComp.compensation = paperEq12();
    const FindResult comp = direct(samples, c, withComp);
    const FindResult uncomp = direct(samples, c, defaults(c));
    ASSERT_TRUE(comp.valid && uncomp.valid);
    // The stored coefficients are rounded to 1e-9" (the calibration file's quantum): the
    // azimuth moves by far less than 1e-9 rad.
    EXPECT_NEAR(out.record.azimuth_rad, comp.azimuth_rad, 1e-9);
    EXPECT_NEAR(out.record.sigma_rad, comp.sigma_rad, 1e-9);
    EXPECT_TRUE(out.record.compensated);
    ASSERT_TRUE(out.record.uncompensatedAzimuth_rad.has_value());
    EXPECT_NEAR(*out.record.uncompensatedAzimuth_rad, uncomp.azimuth_rad, 1e-12);

    // The encoder error costs about a degree uncompensated; compensated, the truth is back.
    EXPECT_GT(std::fabs(azimuthError(uncomp, c)), 0.5 * kDegToRad) << arcsec(azimuthError(uncomp, c));
    EXPECT_LT(std::fabs(arcsec(azimuthError(comp, c))), std::max(4.0 * arcsec(comp.sigma_rad), 20.0))
        << arcsec(azimuthError(comp, c)) << "\" at sigma " << arcsec(comp.sigma_rad);

    // Stored as a new result; the live one is untouched.
    const QList<archive::ResultRecord> results = t.archive.results(id);
    ASSERT_EQ(results.size(), 2);
    EXPECT_EQ(results[0].label, QStringLiteral("live"));
    EXPECT_NEAR(results[0].azimuth_rad, uncomp.azimuth_rad, 1e-12);
    EXPECT_EQ(results[1].id, out.resultId);
    EXPECT_EQ(results[1].label, QStringLiteral("reprocess"));
    EXPECT_EQ(results[1].azimuth_rad, out.record.azimuth_rad);
    EXPECT_TRUE(results[1].compensated);
    const QJsonObject opts = QJsonDocument::fromJson(results[1].optionsJson.toUtf8()).object();
    EXPECT_EQ(opts["calibration"].toString(), QStringLiteral("eq12.json"));
    EXPECT_TRUE(opts["calibration_file"].isObject());
    EXPECT_FALSE(opts["drift_term"].toBool(true));
    const QList<archive::SessionSummary> list = t.archive.listSessions();
    ASSERT_EQ(list.size(), 1);
    EXPECT_TRUE(list[0].compensated);
    EXPECT_EQ(list[0].azimuth_rad, out.record.azimuth_rad);
}

TEST_F(Reprocess, WholeTurnsDriftAndLatitudeAreTheEstimatorsOptions) {
    TempArchive t;
    SimulatedSession s;
    s.durationS = 40.0;  // 400 deg at 10 deg/s: whole turns drop the last 40
    std::vector<Sample> samples;
    const qint64 id = storeSimulated(t.archive, s, &samples);
    ASSERT_GT(id, 0);
    SimulationConfig c = configOf(s);

    ReprocessOptions o;
    o.wholeTurns = true;
    o.driftTerm = true;
    o.latitude_rad = 31.0 * kDegToRad;
    ReprocessOutcome out;
    ASSERT_EQ(op::reprocess(t.archive, id, o, &out), QString());
    EstimatorOptions e = defaults(c);
    e.wholeTurns = true;
    e.driftTerm = true;
    c.site.latitude_rad = 31.0 * kDegToRad;
    const FindResult want = direct(samples, c, e);
    ASSERT_TRUE(want.valid);
    EXPECT_EQ(out.record.azimuth_rad, want.azimuth_rad);
    EXPECT_EQ(out.record.sigma_rad, want.sigma_rad);
    EXPECT_EQ(out.record.turns, want.turns);
    EXPECT_NEAR(out.record.turns, 1.0, 1e-3);  // one whole turn of 1.11
    EXPECT_FALSE(out.record.compensated);
    EXPECT_FALSE(out.record.uncompensatedAzimuth_rad.has_value());
    const QJsonObject opts = QJsonDocument::fromJson(out.record.optionsJson.toUtf8()).object();
    EXPECT_TRUE(opts["whole_turns"].toBool());
    EXPECT_TRUE(opts["drift_term"].toBool());
    EXPECT_NEAR(opts["latitude_deg"].toDouble(), 31.0, 1e-12);
}

TEST_F(Reprocess, PlotsAreRecomputedFromTheRawSamples) {
    TempArchive t;
    SimulatedSession s;
    s.durationS = 60.0;
    s.encoderError = true;
    std::vector<Sample> samples;
    const qint64 id = storeSimulated(t.archive, s, &samples);
    ASSERT_GT(id, 0);
    const SimulationConfig c = configOf(s);
    ReprocessOptions o;
    o.compensation = paperEq12();
    o.driftTerm = true;
    ReprocessOutcome out;
    ASSERT_EQ(op::reprocess(t.archive, id, o, &out), QString());

    report::ReportSession rs;
    QString plotProblem = QStringLiteral("unset");
    ASSERT_EQ(op::loadReportSession(t.archive, id, true, rs, &plotProblem), QString());
    EXPECT_EQ(plotProblem, QString());
    EXPECT_EQ(rs.session.id, id);
    ASSERT_EQ(rs.results.size(), 2);
    // About 200 convergence points over the 60 s; the last is the stored result (the
    // streaming estimate over all samples equals the batch one).
    ASSERT_GE(rs.convergence.size(), 50u);
    EXPECT_LE(rs.convergence.size(), 202u);
    EXPECT_NEAR(rs.convergence.back()[0], 60.0, 0.5);
    EXPECT_NEAR(rs.convergence.back()[1], out.record.azimuth_rad, 1e-9);
    EXPECT_NEAR(rs.convergence.back()[2], out.record.sigma_rad, 1e-9);
    for (std::size_t i = 1; i < rs.convergence.size(); ++i) ASSERT_GT(rs.convergence[i][0], rs.convergence[i - 1][0]);
    // The sigma shrinks as data accumulates.
    EXPECT_GT(rs.convergence[rs.convergence.size() / 4][2], rs.convergence.back()[2]);

    // Residuals: 1 s block means, the same as core's ResidualSeries with the result's options.
    EstimatorOptions e = defaults(c);
    e.compensation = paperEq12();
    e.driftTerm = true;
    EpochBuilder builder(c.instrument.counts_per_turn);
    const std::vector<Epoch> epochs = builder.convert(samples);
    const FindResult fit = estimate(epochs, c.site, c.instrument, e);
    ResidualSeries series(c.site, c.instrument, e, fit, epochs.front().time_s, 1000);
    series.add(epochs);
    const std::vector<ResidualPoint> want = series.points();
    ASSERT_EQ(rs.residuals.size(), want.size());
    EXPECT_NEAR(static_cast<double>(rs.residuals.size()), 60.0, 2.0);
    for (std::size_t i = 0; i < want.size(); ++i) {
        EXPECT_NEAR(rs.residuals[i][0], want[i].time_s - epochs.front().time_s, 1e-9);
        EXPECT_NEAR(rs.residuals[i][1], want[i].residual_rad_s, 1e-12);
    }

    // Without plots: no samples are read, the plots stay empty.
    report::ReportSession plain;
    ASSERT_EQ(op::loadReportSession(t.archive, id, false, plain), QString());
    EXPECT_TRUE(plain.convergence.empty());
    EXPECT_TRUE(plain.residuals.empty());
}

TEST_F(Reprocess, ALiveCompensatedResultIsPlottedWithTheSessionsCalibration) {
    TempArchive t;
    SimulatedSession s;
    s.durationS = 30.0;
    s.encoderError = true;
    s.storeCalibration = true;
    std::vector<Sample> samples;
    const qint64 id = storeSimulated(t.archive, s, &samples);
    ASSERT_GT(id, 0);
    const SimulationConfig c = configOf(s);
    // A live result that says "compensated" with no options: the session's calibration is meant.
    EstimatorOptions e = defaults(c);
    e.compensation = paperEq12();
    const FindResult comp = direct(samples, c, e);
    archive::ResultRecord live =
        archive::toResult(comp, true, std::nullopt, 0, 0.0, QStringLiteral("live"), QStringLiteral("{}"));
    ASSERT_GT(t.archive.addResult(id, live), 0);
    report::ReportSession rs;
    QString problem;
    ASSERT_EQ(op::loadReportSession(t.archive, id, true, rs, &problem), QString());
    EXPECT_EQ(problem, QString());
    ASSERT_FALSE(rs.convergence.empty());
    EXPECT_NEAR(rs.convergence.back()[1], comp.azimuth_rad, 1e-6);  // stored calibration rounded to 1e-9"

    // storedCalibration reads it back.
    HarmonicSeries stored;
    ASSERT_EQ(op::storedCalibration(rs.session, stored), QString());
    EXPECT_NEAR(stored.harmonics().at(0).sin, paperEq12().harmonics().at(0).sin, 1e-15);
}

TEST_F(Reprocess, RefusalsNameTheProblemAndStoreNothing) {
    TempArchive t;
    SimulatedSession s;
    s.durationS = 20.0;
    const qint64 id = storeSimulated(t.archive, s);
    ASSERT_GT(id, 0);

    QString e = op::reprocess(t.archive, id + 7, ReprocessOptions{});
    EXPECT_TRUE(e.contains(QStringLiteral("no session %1").arg(id + 7))) << e.toStdString();

    ReprocessOptions polar;
    polar.latitude_rad = 89.5 * kDegToRad;
    e = op::reprocess(t.archive, id, polar);
    EXPECT_TRUE(e.contains(QStringLiteral("latitude"))) << e.toStdString();

    ReprocessOptions badSeries;
    badSeries.compensation = HarmonicSeries(0.0, {{0, 1e-6, 0.0}});  // k = 0 is not a harmonic
    e = op::reprocess(t.archive, id, badSeries);
    EXPECT_TRUE(e.contains(QStringLiteral("calibration"))) << e.toStdString();
    EXPECT_EQ(t.archive.results(id).size(), 1);

    // A session without samples cannot be reprocessed or plotted.
    const qint64 emptyId = test::storeEmptySession(t.archive);
    ASSERT_GT(emptyId, 0);
    e = op::reprocess(t.archive, emptyId, ReprocessOptions{});
    EXPECT_TRUE(e.contains(QStringLiteral("no raw samples"))) << e.toStdString();
    report::ReportSession rs;
    QString problem;
    ASSERT_EQ(op::loadReportSession(t.archive, emptyId, true, rs, &problem), QString());
    EXPECT_TRUE(problem.contains(QStringLiteral("no result"))) << problem.toStdString();
    EXPECT_TRUE(t.archive.results(emptyId).isEmpty());

    // A compensated result whose calibration was never stored cannot be reproduced.
    archive::ResultRecord orphan;
    orphan.compensated = true;
    orphan.azimuth_rad = 1.0;
    orphan.sigma_rad = 1e-4;
    ASSERT_GT(t.archive.addResult(id, orphan), 0);
    problem.clear();
    ASSERT_EQ(op::loadReportSession(t.archive, id, true, rs, &problem), QString());
    EXPECT_TRUE(problem.contains(QStringLiteral("no stored calibration"))) << problem.toStdString();
    EXPECT_TRUE(rs.convergence.empty());
}

}  // namespace
}  // namespace nf::test
