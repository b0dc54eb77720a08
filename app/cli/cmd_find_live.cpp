// northfinder-cli find --turntable PORT --gyro PORT: a live session through the session
// controller against real ports (hardware, or `northfinder-cli emulate`).
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <cstdio>

#include "app/session/archive_state.h"
#include "app/station/session_record.h"
#include "app/station/session_recorder.h"
#include "app/session/session_controller.h"
#include "archive_store.h"
#include "cli_common.h"
#include "live_loop.h"
#include "commands.h"
#include "find_run.h"
#include "core/calibration_file.h"
#include "core/units.h"
#include "devices/device_factory.h"

namespace nf::cli {
void addLiveOptions(QCommandLineParser& p) {
    addDeviceOptions(p, QStringLiteral("Live session"));
    p.addOption(QCommandLineOption("target-sigma", "Live session: stop once sigma reaches this.", "arcsec"));
    addOperatorOptions(p);
}

bool isLive(const QCommandLineParser& p) { return p.isSet("turntable") || p.isSet("gyro"); }

int runLiveFind(const QCommandLineParser& p, const FindRequest& request, FindOutcome* outcome) {
    const devices::DeviceSettings settings = readSerialDevices(p, QStringLiteral("live session"));
    if (!p.isSet("latitude")) throw UsageError{"a live session needs the site's --latitude"};

    session::SessionPlan plan;
    applySiteOptions(p, plan.site);
    Instrument instrument;
    applyInstrumentOptions(p, instrument);
    if (p.isSet("nominal-arw"))
        instrument.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(readNumber(p, "nominal-arw"));
    plan.duration_s = p.isSet("duration") ? readNumber(p, "duration") : 600.0;
    if (p.isSet("rate")) {
        const double r = readNumber(p, "rate");
        plan.direction = r < 0 ? -1 : 1;
        plan.tableRate_rad_s = units::degPerSecToRadPerSec(std::abs(r));
    }
    if (p.isSet("acceleration")) plan.acceleration_rad_s2 = units::degToRad(readNumber(p, "acceleration"));
    if (p.isSet("target-sigma")) plan.sigmaTarget_rad = units::arcsecToRad(readNumber(p, "target-sigma"));
    if (p.isSet("turntable-watchdog")) plan.turntableWatchdog_s = readNumber(p, "turntable-watchdog");
    plan.reversal = p.isSet("reverse");
    plan.wholeTurns = p.isSet("whole-turns");
    plan.station = p.value("station");
    plan.operatorName = p.value("operator");
    plan.notes = p.value("notes");
    plan.quality = readQualityLimits(p);
    QString calibrationName;
    runs::RecordLabels labels;
    if (p.isSet("calibration")) {
        Calibration cal;
        if (std::string e = readCalibrationFile(p.value("calibration").toStdString(), cal); !e.empty())
            throw UsageError{QStringLiteral("--calibration: %1").arg(QString::fromStdString(e))};
        plan.calibration = cal.series;
        plan.calibrationName = calibrationName = p.value("calibration");
        plan.compensation = true;
        const CalibrationFileIdentity id = calibrationIdentity(p);
        labels.calibration = {id.name, id.sha256, id.json};
    }
    if (QString e = session::validate(plan); !e.isEmpty()) throw UsageError{e};

    // The archive, when asked for, gets the samples as they arrive: a session killed half way
    // is found as Interrupted by the next start, with its data.
    std::unique_ptr<archive::Archive> store;
    if (p.isSet("archive") || request.archive) {
        store = std::make_unique<archive::Archive>();
        openArchive(*store, p.value("archive"));
    }
    runs::SessionRecorder recorder(store.get());
    ArchiveProblems archiveProblems(QStringLiteral("find"));

    devices::Devices d;
    if (QString e = devices::createDevices(settings, d); !e.isEmpty()) throw UsageError{e};
    session::SessionController controller(d.turntable.get(), d.acquisition.get(), instrument);
    controller.setKeepRecorded(false);  // the recorder stores the samples as they arrive
    int exitCode = 1;
    bool turntableUp = false, boardUp = false, started = false;
    QString connectError;
    QDateTime startedUtc;
    auto tryStart = [&] {
        if (started || !turntableUp || !boardUp) return;
        started = true;
        startedUtc = QDateTime::currentDateTimeUtc();
        if (QString e = controller.start(plan); !e.isEmpty()) {
            std::fprintf(stderr, "northfinder-cli find: %s\n", e.toUtf8().constData());
            QCoreApplication::quit();
            return;
        }
        labels.stationId = plan.station;
        labels.operatorName = plan.operatorName;
        labels.notes = plan.notes;
        labels.turntableIdentity = d.turntable->identity();
        labels.boardIdentity = d.acquisition->info().identity;
        labels.gyroProfile = runs::gyroProfileOf(d.acquisition.get());
        labels.turntableProfile = runs::turntableProfileOf(d.turntable.get());
        archiveProblems.report(
            recorder.begin(runs::sessionRecordOf(plan.site, plan, controller.outcome().instrument, labels)));
    };
    QObject::connect(d.turntable.get(), &devices::Turntable::connected, [&](const QString& id) {
        std::fprintf(stderr, "turntable: %s\n", id.toUtf8().constData());
        turntableUp = true;
        tryStart();
    });
    QObject::connect(d.acquisition.get(), &devices::Acquisition::connected, [&](const devices::BoardInfo& info) {
        std::fprintf(stderr, "board: %s\n", info.identity.toUtf8().constData());
        boardUp = true;
        tryStart();
    });
    // Before the session runs, a device error is fatal here; during it, the controller owns it.
    auto onConnectError = [&](const QString& m) {
        if (started) return;
        std::fprintf(stderr, "northfinder-cli find: %s\n", m.toUtf8().constData());
        QCoreApplication::quit();
    };
    QObject::connect(d.turntable.get(), &devices::Turntable::errorOccurred, onConnectError);
    QObject::connect(d.acquisition.get(), &devices::Acquisition::errorOccurred, onConnectError);
    QObject::connect(&controller, &session::SessionController::stateChanged,
                     [](session::SessionState s, const QString& detail) {
                         std::fprintf(stderr, "[%s]%s%s\n", session::stateName(s).toUtf8().constData(),
                                      detail.isEmpty() ? "" : " ", detail.toUtf8().constData());
                     });
    FindResult live;
    QObject::connect(&controller, &session::SessionController::liveEstimate, [&](const FindResult& r) { live = r; });
    QObject::connect(&controller, &session::SessionController::progress, [&](double done, double left) {
        std::fprintf(stderr, "  %7.1f s acquired, %7.1f s to go", done, left);
        if (live.valid)
            std::fprintf(stderr, "   %s ± %s",
                         units::formatAngle(live.azimuth_rad, units::AngleUnit::Degrees, 4).c_str(),
                         units::formatAngle(live.sigma_rad, units::AngleUnit::Arcsec, 1).c_str());
        std::fputc('\n', stderr);
    });
    QObject::connect(&controller, &session::SessionController::samplesRecorded, [&](const QVector<Sample>& v) {
        archiveProblems.report(
            recorder.append(std::span<const Sample>(v.constData(), static_cast<std::size_t>(v.size()))));
    });
    QObject::connect(&controller, &session::SessionController::finished, [&](const session::SessionOutcome& o) {
        QString sessionUuid;
        if (recorder.recording()) {
            archiveProblems.report(recorder.finish(o, op::archiveStateOf(o.state)));
            std::fprintf(stderr, "stored as session %lld in %s\n", static_cast<long long>(recorder.id()),
                         store->path().toUtf8().constData());
            if (const auto s = store->session(recorder.id())) sessionUuid = s->uuid;
        }
        if (outcome) *outcome = {o.result, sessionUuid, startedUtc, o.acquired_s};
        PipelineRun run;
        run.result = o.result;
        if (o.compensated) run.uncompensated = o.alternate;
        run.link = o.link;
        run.epochs = o.samples;
        run.quality = o.quality;
        run.rejected = o.rejected;
        run.harmonics = o.harmonics;
        if (request.quiet) {
            // The caller prints.
        } else if (p.isSet("json")) {
            QJsonObject j = resultJson(run, o.compensated, std::nullopt);
            j["state"] = session::stateName(o.state);
            if (!o.reason.isEmpty()) j["reason"] = o.reason;
            j["acquired_s"] = o.acquired_s;
            j["rate_stability"] = o.rateStability;
            printJson(j);
        } else {
            printLine(resultText(run, o.compensated, calibrationName, std::nullopt));
        }
        if (o.state != session::SessionState::Done)
            std::fprintf(stderr, "northfinder-cli find: session %s: %s\n",
                         session::stateName(o.state).toUtf8().constData(), o.reason.toUtf8().constData());
        // A session the archive did not keep whole is not a success (as find --simulate).
        exitCode = o.state == session::SessionState::Done && !archiveProblems.any() ? 0 : 1;
        QTimer::singleShot(0, [] { QCoreApplication::quit(); });
    });
    d.turntable->connectDevice();
    d.acquisition->connectDevice();
    runUntilFinishedOrInterrupted(liveSessionOf(controller, started));
    return exitCode;
}

}  // namespace nf::cli
