#include "app/station/station.h"

#include "app/session/abort_and_wait.h"

#include "app/session/archive_state.h"
#include "app/station/logging.h"
#include "app/station/session_record.h"

#include "devices/simulated/simulated_instrument.h"

namespace nf::op {
namespace {

constexpr int kStatisticsIntervalMs = 500;

}  // namespace

QString linkStateName(LinkState state) {
    switch (state) {
    case LinkState::Disconnected: return QStringLiteral("Disconnected");
    case LinkState::Connecting: return QStringLiteral("Connecting");
    case LinkState::Connected: return QStringLiteral("Connected");
    }
    return {};
}

Station::Station(QObject* parent)
    : QObject(parent), archive_(std::make_unique<archive::Archive>()), recorder_(archive_.get()) {
    qRegisterMetaType<nf::op::LinkState>();
    statsTimer_.setInterval(kStatisticsIntervalMs);
    connect(&statsTimer_, &QTimer::timeout, this, [this] { emit statisticsChanged(statistics()); });
    connect(archive_.get(), &archive::Archive::writeFailed, this, &Station::archiveError);
}

Station::~Station() {
    // A session still running when the program closes: stop the table and wait for rest (or
    // the loud report that it could not be confirmed), and leave the archive session
    // Interrupted (close() marks it) with its samples.
    if (sessionRunning()) session::abortAndWait(*controller_);
    controller_.reset();
    teardownDevices();
    archive_->close();
}

QString Station::openArchive(const QString& path) {
    if (isRunning()) return tr("a session is running; the archive cannot change now");
    const QString e = archive_->open(path);
    if (e.isEmpty()) archive_->recoverInterrupted();
    return e;
}

bool Station::archiveOpen() const { return archive_->isOpen(); }

Instrument Station::effectiveInstrument() const {
    if (devices_.acquisition && devices_.acquisition->isConnected())
        return session::withBoardConfiguration(profile_, devices_.acquisition->info());
    return profile_;
}

QString Station::connectDevices(const devices::DeviceSettings& settings) {
    if (isRunning()) return tr("a session is running");
    teardownDevices();
    devices::Devices d;
    if (QString e = devices::createDevices(settings, d); !e.isEmpty()) return e;
    settings_ = settings;
    devices_ = std::move(d);
    turntableUp_ = boardUp_ = false;
    devices::Turntable* t = devices_.turntable.get();
    devices::Acquisition* a = devices_.acquisition.get();
    connect(t, &devices::Turntable::connected, this, [this] {
        turntableUp_ = true;
        onDeviceConnected();
    });
    connect(a, &devices::Acquisition::connected, this, [this] {
        boardUp_ = true;
        onDeviceConnected();
    });
    connect(t, &devices::Turntable::disconnected, this, &Station::onDeviceLost);
    connect(a, &devices::Acquisition::disconnected, this, &Station::onDeviceLost);
    // While a session runs, its controller reports device errors (and ends the session).
    // While connecting, a device that cannot be opened or does not answer ends the attempt
    // with one message naming every device that failed. Per device the last word counts: a
    // port that fails to open first reports itself "device disconnected" (the serial error
    // signal), then "cannot open": it never was connected, so only the second is news.
    auto idleError = [this](int device, const QString& m) {
        if (isRunning()) return;
        if (linkState_ == LinkState::Connecting) {
            connectErrors_[device] = m;
            if (!openingDevices_) failConnection();
            return;
        }
        emit deviceError(m);
    };
    connect(t, &devices::Turntable::errorOccurred, this, [idleError](const QString& m) { idleError(0, m); });
    connect(a, &devices::Acquisition::errorOccurred, this, [idleError](const QString& m) { idleError(1, m); });
    connect(a, &devices::Acquisition::samplesReceived, this, [this](const QVector<Sample>& v) {
        if (!sessionRunning()) return;
        live_.addSamples(std::span<const Sample>(v.constData(), static_cast<std::size_t>(v.size())));
        emit samplesArrived();
    });
    connectErrors_.clear();
    ++attempt_;
    qCDebug(runs::lcStation) << "station: connecting, attempt" << attempt_ << "turntable" << settings.turntablePort
                             << "board" << settings.gyroPort
                             << (settings.backend == devices::DeviceSettings::Backend::Serial ? "(serial)"
                                                                                              : "(simulated)");
    setLinkState(LinkState::Connecting);
    // Both ports are opened before any failure is reported, so that one message names both.
    openingDevices_ = true;
    t->connectDevice();
    a->connectDevice();
    openingDevices_ = false;
    if (!connectErrors_.isEmpty()) failConnection();
    return {};
}

void Station::failConnection() {
    const QStringList errors = connectErrors_.values();  // turntable first
    const QString message =
        errors.size() == 1 ? errors.front() : tr("cannot connect: %1").arg(errors.join(QStringLiteral("; ")));
    connectErrors_.clear();
    qCWarning(runs::lcStation) << "station: connection failed:" << message;
    // Nothing of this attempt may speak later (a retry timer, a late "disconnected"); the
    // devices themselves go once control is back in the event loop (this may run inside
    // one of their signals), unless a new attempt has replaced them by then.
    statsTimer_.stop();
    if (devices_.turntable) {
        devices_.turntable->disconnect(this);
        devices_.acquisition->disconnect(this);
    }
    const quint64 attempt = ++attempt_;
    QTimer::singleShot(0, this, [this, attempt] {
        if (attempt == attempt_ && linkState_ == LinkState::Disconnected) teardownDevices();
    });
    setLinkState(LinkState::Disconnected, message);
    emit deviceError(message);
}

void Station::onDeviceConnected() {
    if (turntableUp_ && boardUp_) {
        qCDebug(runs::lcStation) << "station: connected:" << turntableIdentity() << ";" << boardIdentity();
        setLinkState(LinkState::Connected, tr("%1; %2").arg(turntableIdentity(), boardIdentity()));
        statsTimer_.start();
    }
}

void Station::onDeviceLost(const QString& reason) {
    // While connecting, the error signal that comes with it ends the attempt.
    if (linkState_ == LinkState::Connecting) return;
    const bool wasUp = linkState_ != LinkState::Disconnected;
    turntableUp_ = turntableUp_ && devices_.turntable && devices_.turntable->isConnected();
    boardUp_ = boardUp_ && devices_.acquisition && devices_.acquisition->isConnected();
    statsTimer_.stop();
    qCWarning(runs::lcStation) << "station: device lost:" << reason << (isRunning() ? "(during a session)" : "");
    setLinkState(LinkState::Disconnected, reason);
    if (wasUp && !isRunning()) emit deviceError(reason);
}

void Station::disconnectDevices() {
    qCDebug(runs::lcStation) << "station: disconnecting the devices";
    if (sessionRunning()) session::abortAndWait(*controller_);
    teardownDevices();
    setLinkState(LinkState::Disconnected);
}

void Station::teardownDevices() {
    statsTimer_.stop();
    if (controller_ && !sessionRunning()) controller_.reset();
    if (devices_.turntable) {
        devices_.turntable->disconnect(this);
        devices_.acquisition->disconnect(this);
        if (devices_.acquisition->isConnected()) devices_.acquisition->disconnectDevice();
        if (devices_.turntable->isConnected()) devices_.turntable->disconnectDevice();
    }
    devices_ = devices::Devices();
    turntableUp_ = boardUp_ = false;
}

void Station::setLinkState(LinkState state, const QString& detail) {
    if (state == linkState_ && detail.isEmpty()) return;
    linkState_ = state;
    emit linkStateChanged(state, detail);
}

devices::SimulatedInstrument* Station::simulated() const { return devices_.simulated.get(); }

devices::LinkStatistics Station::statistics() const {
    return devices_.acquisition ? devices_.acquisition->statistics() : devices::LinkStatistics{};
}

QString Station::turntableIdentity() const { return devices_.turntable ? devices_.turntable->identity() : QString(); }

QString Station::boardIdentity() const {
    return devices_.acquisition ? devices_.acquisition->info().identity : QString();
}

archive::ProfileIdentity Station::gyroProfile() const { return runs::gyroProfileOf(devices_.acquisition.get()); }

archive::ProfileIdentity Station::turntableProfile() const {
    return runs::turntableProfileOf(devices_.turntable.get());
}

bool Station::isRunning() const { return busy_ || sessionRunning(); }

bool Station::sessionRunning() const {
    return controller_ && controller_->state() != session::SessionState::Idle &&
           !session::isFinal(controller_->state());
}

session::SessionState Station::sessionState() const {
    return controller_ ? controller_->state() : session::SessionState::Idle;
}

QString Station::startSession(const session::SessionPlan& plan, const SessionLabels& labels) {
    if (isRunning()) return tr("a session is already running");
    if (linkState_ != LinkState::Connected || !devices_.turntable) return tr("the instrument is not connected");
    controller_ = std::make_unique<session::SessionController>(devices_.turntable.get(), devices_.acquisition.get(),
                                                               effectiveInstrument());
    controller_->setKeepRecorded(false);
    session::SessionController* c = controller_.get();
    connect(c, &session::SessionController::stateChanged, this, &Station::sessionStateChanged);
    connect(c, &session::SessionController::progress, this, &Station::progress);
    connect(c, &session::SessionController::liveEstimate, this, [this](const FindResult& r) {
        live_.addEstimate(r);
        emit liveEstimate(r);
    });
    connect(c, &session::SessionController::errorOccurred, this, &Station::deviceError);
    connect(c, &session::SessionController::samplesRecorded, this, [this](const QVector<Sample>& v) {
        const std::span<const Sample> s(v.constData(), static_cast<std::size_t>(v.size()));
        if (QString e = recorder_.append(s); !e.isEmpty()) emit archiveError(e);
    });
    connect(c, &session::SessionController::finished, this, &Station::onFinished);

    // The simulated instrument stands where the operator says: otherwise a latitude typed for
    // the session would disagree with the simulated gyro's and the Earth-rate check fail.
    if (devices::SimulatedInstrument* sim = simulated()) {
        sim->world().board().setSite(plan.site);
        settings_.simulation.site = plan.site;
    }
    plan_ = plan;
    recorder_.reset();
    lastOutcome_.reset();
    if (QString e = c->start(plan); !e.isEmpty()) {
        controller_.reset();
        return e;
    }
    LiveSignalsConfig lc;
    lc.site = plan.site;
    lc.instrument = c->outcome().instrument;
    lc.options.wholeTurns = plan.wholeTurns;
    // 0.1 s rate blocks: the pulse quantisation averages down to Q/0.1 s (0.0013 deg/s), below
    // the Earth-rate modulation (about 0.003 deg/s), so the plotted gyro rate shows the signal.
    lc.rateBlock_s = 0.1;
    if (plan.compensation) lc.options.compensation = plan.calibration;
    live_.reset(lc);

    if (archive_->isOpen()) {
        runs::RecordLabels rl;
        rl.stationId = plan.station;
        rl.operatorName = plan.operatorName;
        rl.notes = plan.notes;
        rl.calibration = labels.calibration;
        rl.turntableIdentity = turntableIdentity();
        rl.boardIdentity = boardIdentity();
        rl.gyroProfile = gyroProfile();
        rl.turntableProfile = turntableProfile();
        rl.source = devices_.simulated ? QStringLiteral("simulator") : QStringLiteral("device");
        if (QString e = recorder_.begin(runs::sessionRecordOf(plan.site, plan, c->outcome().instrument, rl));
            !e.isEmpty())
            emit archiveError(tr("the session is not archived: %1").arg(e));
    }
    return {};
}

void Station::abortSession() {
    if (sessionRunning()) controller_->abort();
}

void Station::onFinished(const session::SessionOutcome& o) {
    lastOutcome_ = o;
    if (QString e = recorder_.finish(o, archiveStateOf(o.state)); !e.isEmpty()) emit archiveError(e);
    emit sessionFinished(o, recorder_.id());
}

}  // namespace nf::op
