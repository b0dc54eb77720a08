#include "devices/emulator/emulator.h"

#include <span>
#include <utility>

#include "devices/emulator/modbus_turntable_server.h"
#include "devices/logging.h"

namespace nf::devices {

namespace {

QByteArray bytesOf(const std::vector<std::uint8_t>& v) {
    return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}

}  // namespace

Emulator::Emulator(const SimulationConfig& config, const EmulatorOptions& options, QObject* parent)
    : QObject(parent), options_(options), world_(config), responder_(world_.turntable(), options.timeScale) {
    world_.board().faults() = options_.boardFaults;
    if (options_.gyroProfile) world_.board().setFrameProfile(*options_.gyroProfile);
    world_.turntable().setReplyDelay(options_.replyDelay_s);
    world_.turntable().setRefuseCommands(options_.turntableRefuses);
    connect(&turntablePty_, &PtyEndpoint::received, this, &Emulator::onTurntableBytes);
    connect(&boardPty_, &PtyEndpoint::received, this, &Emulator::onBoardBytes);
    tick_.setTimerType(Qt::PreciseTimer);
    tick_.setInterval(2);
    connect(&tick_, &QTimer::timeout, this, &Emulator::tick);
}

Emulator::~Emulator() { stop(); }

QString Emulator::startModbus() {
    if (QString e = modbusPty_.open({}); !e.isEmpty()) return e;
    connect(&modbusPty_, &PtyEndpoint::received, &turntablePty_, &PtyEndpoint::write, Qt::UniqueConnection);
    modbusServer_ = std::make_unique<ModbusTurntableServer>(world_.turntable(), *options_.turntableModbus);
    if (QString e = modbusServer_->start(modbusPty_.slavePath()); !e.isEmpty()) {
        modbusServer_.reset();
        modbusPty_.close();
        return e;
    }
    qCInfo(lcSim) << "emulator: turntable is Modbus slave" << options_.turntableModbus->slaveId << "of profile"
                  << options_.turntableModbus->name;
    return {};
}

QString Emulator::start() {
    if (QString e = turntablePty_.open(options_.turntableLink); !e.isEmpty()) return e;
    if (QString e = boardPty_.open(options_.gyroLink); !e.isEmpty()) {
        turntablePty_.close();
        return e;
    }
    if (options_.turntableModbus) {
        if (QString e = startModbus(); !e.isEmpty()) {
            turntablePty_.close();
            boardPty_.close();
            return e;
        }
    }
    qCInfo(lcSim) << "emulator serving: turntable" << options_.turntableLink << "->" << turntablePty() << ", gyro"
                  << options_.gyroLink << "->" << gyroPty();
    wall_.start();
    lastWallNs_ = 0;
    tick_.start();
    schedule(options_.unplugAfter_s, "unplug the board", [this] { unplugBoard(); });
    schedule(options_.stallBoardAfter_s, "stall the board", [this] { world_.board().faults().stalled = true; });
    schedule(options_.stallTurntableAfter_s, "stall the turntable", [this] { world_.turntable().setStalled(true); });
    schedule(options_.turntableFaultAfter_s, "turntable drive fault",
             [this] { world_.turntable().injectFault(devicesim::TurntableFault::Drive); });
    schedule(options_.exitAfter_s, "exit", [this] { emit finished(); });
    return {};
}

void Emulator::stop() {
    tick_.stop();
    if (modbusServer_) modbusServer_->disconnectDevice();
    modbusServer_.reset();
    modbusPty_.close();
    turntablePty_.close();
    boardPty_.close();
}

void Emulator::schedule(double seconds, const char* what, std::function<void()> action) {
    if (seconds < 0.0) return;
    QTimer::singleShot(static_cast<int>(seconds * 1000), this, [this, what, action = std::move(action)] {
        qCDebug(lcSim) << "emulator: scheduled" << what << "at" << wall_.elapsed() << "ms";
        action();
    });
}

void Emulator::unplugBoard() {
    boardPty_.close();
    qCDebug(lcSim) << "emulator: board pty removed";
    emit status(QStringLiteral("gyro: unplugged"));
    schedule(options_.replugAfter_s, "replug the board", [this] { replugBoard(); });
}

void Emulator::replugBoard() {
    if (QString e = boardPty_.open(options_.gyroLink); !e.isEmpty()) {
        qCWarning(lcSim) << "emulator: replug failed:" << e;
        emit problem(QStringLiteral("replug: %1").arg(e));
    }
    emit status(QStringLiteral("gyro: replugged -> %1").arg(gyroPty()));
}

void Emulator::onTurntableBytes(const QByteArray& bytes) {
    if (options_.turntableModbus) {
        modbusPty_.write(bytes);  // to Qt's Modbus server, which answers through modbusPty_
        return;
    }
    responder_.receive(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                       [this](const devicesim::TurntableResponder::Reply& r) {
                           const QByteArray reply = QByteArray::fromStdString(r.line);
                           qCDebug(lcSim)
                               << "emulator: turntable reply" << reply.trimmed() << "in" << r.delay.count() << "ms";
                           QTimer::singleShot(r.delay, this, [this, reply] { turntablePty_.write(reply); });
                       });
}

void Emulator::onBoardBytes(const QByteArray& bytes) {
    out_.clear();
    world_.board().receive(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                                         static_cast<std::size_t>(bytes.size())),
                           out_);
    if (!out_.empty()) boardPty_.write(bytesOf(out_));
}

void Emulator::tick() {
    const qint64 now = wall_.nsecsElapsed();
    const double wallDt = static_cast<double>(now - lastWallNs_) * 1e-9;
    lastWallNs_ = now;
    out_.clear();
    world_.advanceWall(wallDt, options_.timeScale, out_);
    if (!out_.empty() && boardPty_.isOpen()) boardPty_.write(bytesOf(out_));
}

}  // namespace nf::devices
