#include "app/station/calibration_run.h"

#include "app/session/abort_and_wait.h"

#include "app/session/archive_state.h"

#include <QDateTime>
#include <QStringList>

#include <cmath>
#include <span>

#include "app/station/station.h"
#include "app/station/logging.h"
#include "app/station/session_record.h"
#include "core/analysis.h"
#include "core/constants.h"

namespace nf::op {

CalibrationRun::CalibrationRun(Station& station, QObject* parent) : QObject(parent), station_(station) {
    qRegisterMetaType<nf::op::CalibrationRunResult>();
}

CalibrationRun::~CalibrationRun() {
    // Closing the wizard mid-run: stop the table and end the sessions Aborted, samples kept.
    if (running_ && controller_) {
        controller_->disconnect(this);
        session::abortAndWait(*controller_);  // the STOP goes out, and rest is confirmed
        // Nobody is left to show an archive error to: the log has it.
        for (runs::SessionRecorder& r : recorders_)
            if (QString e = r.finish(archive::SessionState::Aborted, tr("the calibration window was closed"));
                !e.isEmpty())
                qCWarning(runs::lcStation) << "calibration run: the archive did not end a run cleanly:" << e;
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
    controller_->setKeepRecorded(false);  // the recorders store the samples as they arrive
    session::CalibrationController* c = controller_.get();
    connect(c, &session::CalibrationController::stateChanged, this, &CalibrationRun::stateChanged);
    connect(c, &session::CalibrationController::progress, this, &CalibrationRun::progress);
    connect(c, &session::CalibrationController::runStarted, this, &CalibrationRun::onRunStarted);
    connect(c, &session::CalibrationController::samplesRecorded, this, [this](int run, const QVector<Sample>& v) {
        const std::span<const Sample> s(v.constData(), static_cast<std::size_t>(v.size()));
        if (QString e = recorders_[run == 0 ? 0 : 1].append(s); !e.isEmpty()) emit archiveError(e);
    });
    connect(c, &session::CalibrationController::finished, this, &CalibrationRun::onFinished);
    request_ = request;
    result_ = CalibrationRunResult{};
    for (runs::SessionRecorder& r : recorders_) {
        r.setArchive(station_.archive());
        r.reset();
    }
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
    runs::RecordLabels labels;
    labels.operatorName = request_.operatorName;
    labels.stationId = request_.stationId;
    // The archive browser filters on notes: every calibration run says what it is.
    labels.notes = runs::calibrationRunNotes(direction, request_.notes);
    labels.turntableIdentity = station_.turntableIdentity();
    labels.boardIdentity = station_.boardIdentity();
    labels.gyroProfile = station_.gyroProfile();
    labels.turntableProfile = station_.turntableProfile();
    labels.source = station_.simulated() ? QStringLiteral("simulator") : QStringLiteral("device");
    const int i = run == 0 ? 0 : 1;
    const archive::SessionRecord rec =
        runs::sessionRecordOf(request_.plan.site, runs::calibrationRunPlan(request_.plan, direction),
                              controller_->outcome().instrument, labels);
    if (QString e = recorders_[i].begin(rec); !e.isEmpty()) {
        emit archiveError(tr("the calibration run is not archived: %1").arg(e));
        return;
    }
    result_.sessionIds[i] = recorders_[i].id();
}

void CalibrationRun::onFinished(const session::CalibrationOutcome& o) {
    result_.outcome = o;
    QStringList errors;
    for (runs::SessionRecorder& r : recorders_)
        if (QString e = r.finish(archiveStateOf(o.state), o.reason); !e.isEmpty()) errors << e;
    if (!errors.isEmpty()) emit archiveError(errors.join(QStringLiteral("; ")));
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
