#include "app/station/calibration_run.h"

#include "app/session/abort_and_wait.h"

#include "app/session/archive_state.h"

#include <QDateTime>
#include <QStringList>

#include <cmath>
#include <span>

#include "app/station/station.h"
#include "core/analysis.h"
#include "core/constants.h"

namespace nf::op {
namespace {

// Never null strings: an empty field is stored as "", not SQL NULL (as the station does).
QString field(const QString& s) { return s.isNull() ? QStringLiteral("") : s; }

}  // namespace

archive::SessionRecord calibrationRunRecord(const session::CalibrationPlan& plan, const Instrument& instrument,
                                            int direction, const QString& notes) {
    archive::SessionRecord rec;
    rec.siteName = field(QString::fromStdString(plan.site.name));
    rec.latitude_rad = plan.site.latitude_rad;
    rec.plan.duration_s = plan.turns * kTwoPi / plan.tableRate_rad_s;
    rec.plan.tableRate_rad_s = plan.tableRate_rad_s;
    rec.plan.direction = direction;
    rec.plan.wholeTurns = true;
    rec.instrument = instrument;
    rec.instrument.table_rate_rad_s = plan.tableRate_rad_s;
    // The archive browser filters on notes: every calibration run says what it is.
    rec.notes = calibrationRunNotes(direction, notes);
    return rec;
}

QString calibrationRunNotes(int direction, const QString& notes) {
    return QStringLiteral("in-situ calibration run (%1)%2%3")
        .arg(direction > 0 ? QStringLiteral("CW") : QStringLiteral("CCW"),
             notes.isEmpty() ? QString() : QStringLiteral(": "), notes);
}

CalibrationRun::CalibrationRun(Station& station, QObject* parent) : QObject(parent), station_(station) {
    qRegisterMetaType<nf::op::CalibrationRunResult>();
}

CalibrationRun::~CalibrationRun() {
    // Closing the wizard mid-run: stop the table and end the sessions Aborted, samples kept.
    if (running_ && controller_) {
        controller_->disconnect(this);
        session::abortAndWait(*controller_);  // the STOP goes out, and rest is confirmed
        if (archive::Archive* a = station_.archive(); a && a->isOpen()) {
            // The window is going away: nobody is left to tell of a failed write. A session that
            // cannot be finished stays Running, and the next open marks it Interrupted.
            (void)a->flush();
            for (qint64 id : result_.sessionIds)
                if (id > 0)
                    (void)a->finishSession(id, archive::SessionState::Aborted, tr("the calibration window was closed"));
        }
        station_.setBusy(false);
    }
}

bool CalibrationRun::isRunning() const { return running_; }

QString CalibrationRun::start(const CalibrationRunRequest& request) {
    if (running_) return tr("a calibration is already running");
    if (station_.isRunning()) return tr("a session is running on the instrument");
    if (station_.linkState() != LinkState::Connected || !station_.turntable() || !station_.acquisition())
        return tr("the instrument is not connected");
    if (QString e = session::validate(request.plan); !e.isEmpty()) return e;
    controller_ = std::make_unique<session::CalibrationController>(station_.turntable(), station_.acquisition(),
                                                                    station_.effectiveInstrument());
    session::CalibrationController* c = controller_.get();
    connect(c, &session::CalibrationController::stateChanged, this, &CalibrationRun::stateChanged);
    connect(c, &session::CalibrationController::progress, this, &CalibrationRun::progress);
    connect(c, &session::CalibrationController::runStarted, this, &CalibrationRun::onRunStarted);
    connect(c, &session::CalibrationController::samplesRecorded, this, [this](int run, const QVector<Sample>& v) {
        const qint64 id = result_.sessionIds[run == 0 ? 0 : 1];
        if (id <= 0) return;
        const std::span<const Sample> s(v.constData(), static_cast<std::size_t>(v.size()));
        if (QString e = station_.archive()->appendSamples(id, s); !e.isEmpty()) emit archiveError(e);
    });
    connect(c, &session::CalibrationController::finished, this, &CalibrationRun::onFinished);
    request_ = request;
    result_ = CalibrationRunResult{};
    // Busy before start(): the station leaves the devices' errors to the controller.
    station_.setBusy(true);
    running_ = true;
    if (QString e = c->start(request.plan); !e.isEmpty()) {
        station_.setBusy(false);
        running_ = false;
        controller_.reset();
        return e;
    }
    return {};
}

void CalibrationRun::abort() {
    if (running_ && controller_) controller_->abort();
}

void CalibrationRun::onRunStarted(int run, int direction) {
    archive::Archive* a = station_.archive();
    if (!a || !a->isOpen()) return;
    archive::SessionRecord rec = calibrationRunRecord(request_.plan, controller_->outcome().instrument, direction,
                                                      request_.notes);
    rec.operatorName = field(request_.operatorName);
    rec.stationId = field(request_.stationId);
    rec.turntableIdentity = field(station_.turntableIdentity());
    rec.boardIdentity = field(station_.boardIdentity());
    rec.source = station_.simulated() ? QStringLiteral("simulator") : QStringLiteral("device");
    const qint64 id = a->createSession(rec);
    if (id <= 0) {
        emit archiveError(tr("the calibration run is not archived: %1").arg(a->lastError()));
        return;
    }
    result_.sessionIds[run == 0 ? 0 : 1] = id;
}

void CalibrationRun::onFinished(const session::CalibrationOutcome& o) {
    result_.outcome = o;
    if (archive::Archive* a = station_.archive(); a && a->isOpen()) {
        QStringList errors;
        if (QString e = a->flush(); !e.isEmpty()) errors << e;
        for (qint64 id : result_.sessionIds)
            if (id > 0)
                if (QString e = a->finishSession(id, archiveStateOf(o.state), o.reason); !e.isEmpty()) errors << e;
        if (!errors.isEmpty()) emit archiveError(errors.join(QStringLiteral("; ")));
    }
    const CalibrationFit& fit = o.fit;
    if (o.state == session::CalibrationState::Done && fit.valid) {
        std::vector<std::string> ids;
        for (qint64 id : result_.sessionIds)
            if (id > 0) ids.push_back(std::to_string(id));
        const QString name = request_.turntableName.isEmpty() ? station_.turntableIdentity() : request_.turntableName;
        const QString date = QDateTime::currentDateTimeUtc().date().toString(Qt::ISODate);
        result_.calibration = calibrationFromFit(fit, name.toStdString(), date.toStdString(), ids);
        const double lat = fit.site.latitude_rad, tilt = fit.instrument.tilt_rad;
        const double rate = std::abs(fit.positive.rate_rad_s);
        result_.predictedMaxBias_rad = predictedMaxBias(fit.series, lat, tilt, rate);
        result_.firstHarmonicBiasSigma_rad = fit.firstHarmonicBiasSigma(lat, tilt, rate);
        const double limit = request_.biasLimit_rad;
        result_.biasAboveLimit = limit > 0 && result_.firstHarmonicBiasSigma_rad > limit;
        if (request_.reference)
            result_.comparison = compareCalibrations(fit.series, *request_.reference, lat, tilt, rate);
        result_.valid = true;
    }
    running_ = false;
    station_.setBusy(false);
    emit finished(result_);
}

}  // namespace nf::op
