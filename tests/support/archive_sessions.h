// Test helpers: a temporary archive filled with simulated sessions stored the way a find
// stores them (session record, raw samples, the live result of the estimator), for the
// operator and ui tests of the archive browser.
#pragma once

#include <gtest/gtest.h>

#include <QDateTime>
#include <QString>
#include <QTemporaryDir>

#include <memory>
#include <vector>

#include "app/archive/archive.h"
#include "app/archive/result_from_find.h"
#include "core/calibration_file.h"
#include "core/find_pipeline.h"
#include "qt_wait.h"
#include "session.h"

namespace nf::test {

struct SimulatedSession {
    QString site = QStringLiteral("Pillar 3");
    QString station;
    QString notes;
    double azimuthDeg = 226.54;
    double durationS = 30.0;
    std::uint64_t seed = 1;
    bool encoderError = false;      ///< the paper's eq. 12 periodic encoder error in the simulation
    bool storeCalibration = false;  ///< record the session with eq. 12 as its calibration (uncompensated)
    QDateTime createdUtc;           ///< invalid: now
};

/// The simulation of a SimulatedSession: the paper's geometry, a quiet gyro.
inline SimulationConfig configOf(const SimulatedSession& s) {
    SimulationConfig c = paperSession(s.azimuthDeg, s.durationS);
    c.gyro.arw_rad_sqrt_s = 0.0003 * kDegToRad / 60.0;
    c.instrument.arw_rad_sqrt_s = c.gyro.arw_rad_sqrt_s;
    c.seed = s.seed;
    if (s.encoderError) c.table.periodic = paperEq12();
    return c;
}

/// eq. 12 as a calibration file's text.
inline QString paperCalibrationJson() {
    Calibration cal;
    cal.turntable = "paper eq. 12";
    cal.series = paperEq12();
    return QString::fromStdString(calibrationToJson(cal));
}

/// Simulate, store session + samples + the live (uncompensated, default options) result.
/// Returns the session id (> 0), or 0 after a gtest failure.
inline qint64 storeSimulated(archive::Archive& a, const SimulatedSession& s,
                             std::vector<Sample>* samplesOut = nullptr) {
    const SimulationConfig c = configOf(s);
    const std::vector<Sample> samples = simulate(c);
    archive::SessionRecord rec;
    rec.siteName = s.site;
    rec.stationId = s.station;
    rec.notes = s.notes;
    rec.latitude_rad = c.site.latitude_rad;
    rec.plan.duration_s = c.duration_s;
    rec.plan.tableRate_rad_s = c.instrument.table_rate_rad_s;
    rec.instrument = c.instrument;
    rec.source = QStringLiteral("simulator");
    if (s.createdUtc.isValid()) rec.createdUtc = s.createdUtc;
    if (s.storeCalibration) {
        rec.calibration.name = QStringLiteral("eq12.json");
        rec.calibration.json = paperCalibrationJson();
    }
    const qint64 id = a.createSession(rec);
    EXPECT_GT(id, 0) << a.lastError().toStdString();
    if (id <= 0) return 0;
    EXPECT_EQ(a.appendSamples(id, samples).toStdString(), "");
    EpochBuilder builder(c.instrument.counts_per_turn);
    const std::vector<Epoch> epochs = builder.convert(samples);
    EstimatorOptions o;
    o.fallbackArw_rad_sqrt_s = c.instrument.arw_rad_sqrt_s;
    const PipelineRun run = runFinder(epochs, c.site, c.instrument, o);
    EXPECT_TRUE(run.result.valid) << run.result.problem;
    archive::ResultRecord r =
        archive::toResult(run.result, false, std::nullopt, 0, 1e-4, QStringLiteral("live"), QStringLiteral("{}"));
    r.tilt_rad = archive::meanTilt(samples);
    EXPECT_GT(a.addResult(id, r), 0) << a.lastError().toStdString();
    EXPECT_EQ(a.finishSession(id, archive::SessionState::Done).toStdString(), "");
    if (samplesOut) *samplesOut = samples;
    return id;
}

/// A finished session without a single sample (one aborted before its data). Returns its id
/// (> 0), or 0 after a gtest failure.
inline qint64 storeEmptySession(archive::Archive& a) {
    archive::SessionRecord empty;
    empty.siteName = QStringLiteral("empty");
    empty.latitude_rad = 0.5;
    const qint64 id = a.createSession(empty);
    EXPECT_GT(id, 0) << a.lastError().toStdString();
    if (id <= 0) return 0;
    EXPECT_EQ(a.finishSession(id, archive::SessionState::Failed, QStringLiteral("no data")).toStdString(), "");
    return id;
}

/// An archive in a temporary directory.
struct TempArchive {
    QTemporaryDir dir;
    archive::Archive archive;
    TempArchive() {
        qtApp();  // the SQLite driver is a plugin: it needs the application object (a GUI test makes its own first)
        const QString e = archive.open(dir.filePath(QStringLiteral("archive.sqlite")));
        EXPECT_EQ(e.toStdString(), "");
    }
    QString path(const QString& name) const { return dir.filePath(name); }
};

}  // namespace nf::test

// Readable QStrings in gtest's failure messages (found by argument-dependent lookup); the
// same as tests/archive/archive_fixtures.h, which is not included together with this.
QT_BEGIN_NAMESPACE
inline void PrintTo(const QString& s, std::ostream* os) { *os << '"' << s.toStdString() << '"'; }
QT_END_NAMESPACE
