#include "app/station/session_record.h"

#include "app/archive/result_from_find.h"
#include "core/constants.h"

namespace nf::runs {
namespace {

// Never null strings: an empty field is stored as "", not SQL NULL.
QString field(const QString& s) { return s.isNull() ? QStringLiteral("") : s; }

}  // namespace

archive::ProfileIdentity gyroProfileOf(const devices::Acquisition* board) {
    if (!board) return {};
    const devices::BoardInfo info = board->info();
    return {info.profileName, info.profileSha256};
}

archive::ProfileIdentity turntableProfileOf(const devices::Turntable* turntable) {
    if (!turntable) return {};
    return {turntable->profileName(), turntable->profileSha256()};
}

archive::SessionRecord sessionRecordOf(const Site& site, const session::AcquisitionPlan& plan,
                                       const Instrument& instrument, const RecordLabels& labels) {
    archive::SessionRecord rec;
    rec.siteName = field(QString::fromStdString(site.name));
    rec.latitude_rad = site.latitude_rad;
    rec.stationId = field(labels.stationId);
    rec.operatorName = field(labels.operatorName);
    rec.notes = field(labels.notes);
    rec.plan = plan;
    rec.instrument = instrument;
    rec.calibration.name = field(labels.calibration.name);
    rec.calibration.sha256 = field(labels.calibration.sha256);
    rec.calibration.json = field(labels.calibration.json);
    rec.turntableIdentity = field(labels.turntableIdentity);
    rec.boardIdentity = field(labels.boardIdentity);
    rec.gyroProfile = labels.gyroProfile;
    rec.turntableProfile = labels.turntableProfile;
    rec.source = labels.source;
    return rec;
}

session::AcquisitionPlan calibrationRunPlan(const session::CalibrationPlan& plan, int direction) {
    session::AcquisitionPlan run;
    run.duration_s = plan.turns * kTwoPi / plan.tableRate_rad_s;
    run.tableRate_rad_s = plan.tableRate_rad_s;
    run.direction = direction;
    run.wholeTurns = true;
    return run;
}

QString calibrationRunNotes(int direction, const QString& notes) {
    return QStringLiteral("in-situ calibration run (%1)%2%3")
        .arg(direction > 0 ? QStringLiteral("CW") : QStringLiteral("CCW"),
             notes.isEmpty() ? QString() : QStringLiteral(": "), notes);
}

archive::ResultRecord liveResultOf(const session::SessionOutcome& o, double meanTilt_rad) {
    archive::ResultRecord r = archive::toResult(o.result, o.compensated, o.compensated ? o.alternate : std::nullopt,
                                                static_cast<qint64>(o.link.dropped), o.rateStability,
                                                QStringLiteral("live"), QStringLiteral("{}"));
    r.tilt_rad = meanTilt_rad;
    return r;
}

}  // namespace nf::runs
