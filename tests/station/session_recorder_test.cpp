// The one recorder of runs into the archive (app/station): the record it builds, samples stored
// as they arrive, the result with the mean tilt, the final state, and every archive error
// handed back instead of dropped.
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <cmath>
#include <vector>

#include "app/archive/archive.h"
#include "app/station/session_record.h"
#include "app/station/session_recorder.h"
#include "qt_wait.h"

namespace nf::runs {
namespace {

std::vector<Sample> samplesWithTilt(int n, float x, float y) {
    std::vector<Sample> v(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        v[i].sequence = static_cast<std::uint32_t>(i);
        v[i].time_us = static_cast<std::uint32_t>(i * 1000);
        v[i].tilt_x_rad = x;
        v[i].tilt_y_rad = y;
    }
    return v;
}

session::SessionPlan reversalPlan() {
    session::SessionPlan plan;
    plan.site.name = "Pillar 7";
    plan.site.latitude_rad = 0.5;
    plan.duration_s = 360.0;  // both directions together
    plan.reversal = true;
    plan.direction = -1;
    plan.sigmaTarget_rad = 1e-5;
    plan.wholeTurns = true;
    return plan;
}

TEST(SessionRecord, CarriesThePlanAndLabelsAndNeverNullStrings) {
    const session::SessionPlan plan = reversalPlan();
    Instrument in;
    in.counts_per_turn = 1 << 20;
    RecordLabels labels;  // all empty, null QStrings
    labels.source = QStringLiteral("simulator");
    const archive::SessionRecord rec = sessionRecordOf(plan.site, plan, in, labels);
    EXPECT_EQ(rec.siteName, QStringLiteral("Pillar 7"));
    EXPECT_DOUBLE_EQ(rec.latitude_rad, 0.5);
    EXPECT_EQ(rec.plan, static_cast<const session::AcquisitionPlan&>(plan));
    EXPECT_DOUBLE_EQ(rec.plan.duration_s, 360.0);  // the whole session, not one direction
    EXPECT_EQ(rec.instrument.counts_per_turn, 1 << 20);
    EXPECT_EQ(rec.source, QStringLiteral("simulator"));
    for (const QString* s :
         {&rec.stationId, &rec.operatorName, &rec.notes, &rec.calibration.name, &rec.calibration.sha256,
          &rec.calibration.json, &rec.turntableIdentity, &rec.boardIdentity}) {
        EXPECT_FALSE(s->isNull());
        EXPECT_TRUE(s->isEmpty());
    }
}

TEST(SessionRecord, ACalibrationRunIsNWholeTurnsInOneDirection) {
    session::CalibrationPlan plan;
    plan.turns = 12;
    plan.tableRate_rad_s = 0.25;
    const session::AcquisitionPlan run = calibrationRunPlan(plan, -1);
    EXPECT_NEAR(run.duration_s, 12 * 2 * M_PI / 0.25, 1e-9);
    EXPECT_EQ(run.direction, -1);
    EXPECT_TRUE(run.wholeTurns);
    EXPECT_FALSE(run.reversal);
    EXPECT_EQ(calibrationRunNotes(1, {}), QStringLiteral("in-situ calibration run (CW)"));
    EXPECT_EQ(calibrationRunNotes(-1, QStringLiteral("pier B")),
              QStringLiteral("in-situ calibration run (CCW): pier B"));
}

class Recorder : public ::testing::Test {
protected:
    void SetUp() override {
        test::qtApp();  // the archive's SQL driver needs the application object
        ASSERT_TRUE(dir_.isValid());
        path_ = dir_.filePath(QStringLiteral("runs.sqlite"));
        ASSERT_EQ(archive_.open(path_), QString());
    }
    QTemporaryDir dir_;
    QString path_;
    archive::Archive archive_;
};

TEST_F(Recorder, StoresSamplesResultWithTheMeanTiltAndTheFinalState) {
    SessionRecorder r(&archive_);
    const session::SessionPlan plan = reversalPlan();
    ASSERT_EQ(r.begin(sessionRecordOf(plan.site, plan, Instrument{}, RecordLabels{})), QString());
    ASSERT_TRUE(r.recording());
    const qint64 id = r.id();
    ASSERT_GT(id, 0);
    // Two blocks with different tilts; the mean tilt vector worked out by hand.
    const auto a = samplesWithTilt(3000, 2e-5f, 0.0f);
    const auto b = samplesWithTilt(1000, 6e-5f, 1.6e-4f);
    EXPECT_EQ(r.append(a), QString());
    EXPECT_EQ(r.append(b), QString());
    const double mx = (3000 * 2e-5 + 1000 * 6e-5) / 4000.0, my = (1000 * 1.6e-4) / 4000.0;
    EXPECT_NEAR(r.meanTilt(), std::sqrt(mx * mx + my * my), 1e-9);

    session::SessionOutcome o;
    o.state = session::SessionState::Done;
    o.result.valid = true;
    o.result.azimuth_rad = 1.25;
    o.result.sigma_rad = 2e-5;
    o.link.dropped = 7;
    o.rateStability = 3e-4;
    EXPECT_EQ(r.finish(o, archive::SessionState::Done), QString());
    EXPECT_FALSE(r.recording());
    EXPECT_EQ(r.id(), id);  // still names the session it recorded

    const auto stored = archive_.session(id);
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->state, archive::SessionState::Done);
    EXPECT_EQ(stored->sampleCount, 4000);
    EXPECT_DOUBLE_EQ(stored->plan.duration_s, 360.0);
    EXPECT_TRUE(stored->plan.reversal);
    EXPECT_DOUBLE_EQ(stored->plan.sigmaTarget_rad, 1e-5);
    const auto results = archive_.results(id);
    ASSERT_EQ(results.size(), 1);
    EXPECT_DOUBLE_EQ(results[0].azimuth_rad, 1.25);
    EXPECT_EQ(results[0].droppedSamples, 7);
    EXPECT_NEAR(results[0].tilt_rad, std::sqrt(mx * mx + my * my), 1e-9);
    EXPECT_EQ(results[0].label, QStringLiteral("live"));
}

TEST_F(Recorder, AFailedSessionKeepsItsSamplesAndReasonAndNoResult) {
    SessionRecorder r(&archive_);
    const session::SessionPlan plan = reversalPlan();
    ASSERT_EQ(r.begin(sessionRecordOf(plan.site, plan, Instrument{}, RecordLabels{})), QString());
    EXPECT_EQ(r.append(samplesWithTilt(500, 0, 0)), QString());
    session::SessionOutcome o;
    o.state = session::SessionState::Failed;
    o.reason = QStringLiteral("turntable fault (status bits 4)");
    EXPECT_EQ(r.finish(o, archive::SessionState::Failed), QString());
    const auto stored = archive_.session(r.id());
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->state, archive::SessionState::Failed);
    EXPECT_EQ(stored->failureReason, o.reason);
    EXPECT_EQ(stored->sampleCount, 500);
    EXPECT_TRUE(archive_.results(r.id()).isEmpty());
}

TEST_F(Recorder, ArchiveErrorsAreHandedBackNotDropped) {
    SessionRecorder r(&archive_);
    const session::SessionPlan plan = reversalPlan();
    ASSERT_EQ(r.begin(sessionRecordOf(plan.site, plan, Instrument{}, RecordLabels{})), QString());
    ASSERT_EQ(r.append(samplesWithTilt(100, 0, 0)), QString());
    // Another owner ends the session behind the recorder's back: the final write is refused.
    ASSERT_EQ(archive_.flush(), QString());
    ASSERT_EQ(archive_.finishSession(r.id(), archive::SessionState::Aborted, QStringLiteral("elsewhere")), QString());
    EXPECT_FALSE(r.finish(archive::SessionState::Done, {}).isEmpty());

    // A refused session: the error comes back, nothing is recorded, the tilt still counts.
    archive::Archive readOnly;
    archive::OpenOptions options;
    options.readOnly = true;
    ASSERT_EQ(readOnly.open(path_, options), QString());
    SessionRecorder refused(&readOnly);
    EXPECT_FALSE(refused.begin(sessionRecordOf(plan.site, plan, Instrument{}, RecordLabels{})).isEmpty());
    EXPECT_FALSE(refused.recording());
    EXPECT_EQ(refused.id(), 0);
    EXPECT_EQ(refused.append(samplesWithTilt(10, 1e-4f, 0)), QString());
    EXPECT_NEAR(refused.meanTilt(), 1e-4, 1e-9);
    EXPECT_EQ(refused.finish(archive::SessionState::Done, {}), QString());
}

TEST(RecorderWithoutArchive, RecordsNothingAndSaysNothing) {
    SessionRecorder r(nullptr);
    session::SessionPlan plan;
    EXPECT_EQ(r.begin(sessionRecordOf(plan.site, plan, Instrument{}, RecordLabels{})), QString());
    EXPECT_FALSE(r.recording());
    EXPECT_EQ(r.append(samplesWithTilt(10, 0, 0)), QString());
    EXPECT_EQ(r.finish(archive::SessionState::Done, {}), QString());
}

}  // namespace
}  // namespace nf::runs
