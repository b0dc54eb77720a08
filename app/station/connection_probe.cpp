#include "app/station/connection_probe.h"

#include "app/station/logging.h"
#include "devices/simulated/simulated_instrument.h"

namespace nf::op {

ConnectionProbe::ConnectionProbe(QObject* parent) : QObject(parent) {
    reading_.setSingleShot(true);
    deadline_.setSingleShot(true);
    connect(&reading_, &QTimer::timeout, this, [this] {
        if (devices_.acquisition) devices_.acquisition->stopStreaming();
        finish();
    });
    connect(&deadline_, &QTimer::timeout, this, [this] {
        if (!result_.boardConnected) result_.errors << tr("acquisition board: no answer within 3 s");
        finish();
    });
}

ConnectionProbe::~ConnectionProbe() {
    if (devices_.acquisition) devices_.acquisition->disconnectDevice();
    if (devices_.turntable) devices_.turntable->disconnectDevice();
}

void ConnectionProbe::start(const devices::DeviceSettings& settings) {
    if (running_) return;
    running_ = true;
    result_ = {};
    if (QString e = devices::createDevices(settings, devices_); !e.isEmpty()) {
        result_.errors << e;
        QMetaObject::invokeMethod(this, &ConnectionProbe::finish, Qt::QueuedConnection);
        return;
    }
    devices::Acquisition* board = devices_.acquisition.get();
    devices::Turntable* table = devices_.turntable.get();
    connect(board, &devices::Acquisition::errorOccurred, this, [this](const QString& m) { result_.errors << m; });
    connect(board, &devices::Acquisition::connected, this, [this, board](const devices::BoardInfo& info) {
        result_.boardConnected = true;
        result_.boardIdentity = info.identity;
        board->startStreaming();
    });
    connect(board, &devices::Acquisition::streamingChanged, this, &ConnectionProbe::boardStreaming);
    connect(table, &devices::Turntable::errorOccurred, this, [this](const QString& m) { result_.errors << m; });
    connect(table, &devices::Turntable::connected, this, [this, table](const QString& identity) {
        result_.turntableConnected = true;
        result_.turntableIdentity = identity;
        table->queryStatus();
    });
    connect(table, &devices::Turntable::statusChanged, this, [this](const devices::TurntableStatus& s) {
        result_.haveTurntableStatus = true;
        result_.turntableStatus = s;
    });
    qCDebug(runs::lcStation) << "connection test: reading the board for" << duration_ms_ << "ms";
    deadline_.start(3000);
    table->connectDevice();
    board->connectDevice();
}

void ConnectionProbe::boardStreaming(bool on) {
    if (!on || !running_) return;
    deadline_.stop();
    framesAtStart_ = devices_.acquisition->statistics().frames;
    clock_.start();
    reading_.start(duration_ms_);
}

void ConnectionProbe::finish() {
    if (!running_) return;
    running_ = false;
    reading_.stop();
    deadline_.stop();
    if (devices_.acquisition) {
        const devices::LinkStatistics l = devices_.acquisition->statistics();
        if (clock_.isValid()) result_.seconds = static_cast<double>(clock_.nsecsElapsed()) * 1e-9;
        result_.frames = l.frames - framesAtStart_;
        result_.crcErrors = l.crcErrors;
        result_.lostFrames = l.lostFrames;
        result_.resyncs = l.resyncs;
        result_.lastFrame = devices_.acquisition->lastFrameFields();
        devices_.acquisition->disconnectDevice();
    }
    if (devices_.turntable) devices_.turntable->disconnectDevice();
    emit finished(result_);
    // The drivers may still be inside a signal of theirs: let them go from the event loop.
    QMetaObject::invokeMethod(
        this, [this] { devices_ = devices::Devices(); }, Qt::QueuedConnection);
}

}  // namespace nf::op
