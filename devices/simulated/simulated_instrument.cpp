#include "devices/simulated/simulated_instrument.h"

#include <QPointer>

#include "devices/logging.h"

#include <utility>

namespace nf::devices {

// ---- either link -----------------------------------------------------------------------

SimulatedLink::SimulatedLink(SimulatedInstrument* instrument, QString name, QObject* parent)
    : Link(parent), instrument_(instrument), name_(std::move(name)) {}

bool SimulatedLink::open(QString*) {
    if (!open_) {
        open_ = true;
        instrument_->linkOpened();
    }
    return true;
}

void SimulatedLink::close() {
    if (open_) {
        open_ = false;
        instrument_->linkClosed();
    }
    rx_.clear();
    forget();
}

QByteArray SimulatedLink::readAll() {
    QByteArray out;
    out.swap(rx_);
    return out;
}

void SimulatedLink::deliver(const QByteArray& bytes) {
    if (!open_ || bytes.isEmpty()) return;
    rx_ += bytes;
    emit readyRead();
}

void SimulatedLink::unplug() {
    if (!open_) return;
    qCDebug(lcSim) << "simulated" << name_ << "unplugged";
    close();
    emit disconnected(QStringLiteral("device disconnected (simulated %1 unplugged)").arg(name_));
}

// ---- turntable link ----------------------------------------------------------------------

SimulatedTurntableLink::SimulatedTurntableLink(SimulatedInstrument* instrument, QObject* parent)
    : SimulatedLink(instrument, QStringLiteral("turntable"), parent),
      responder_(instrument->world().turntable(), instrument->timeScale()) {}

void SimulatedTurntableLink::write(const QByteArray& bytes) {
    if (!isOpen()) return;
    responder_.receive(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                       [this](const devicesim::TurntableResponder::Reply& r) {
                           const QByteArray reply = QByteArray::fromStdString(r.line);
                           qCDebug(lcSim)
                               << "simulated turntable replies" << reply.trimmed() << "in" << r.delay.count() << "ms";
                           // Always from the event loop (as a serial port's readyRead would), after the delay.
                           QPointer<SimulatedTurntableLink> self(this);
                           QTimer::singleShot(r.delay, this, [self, reply] {
                               if (self) self->deliver(reply);
                           });
                       });
}

// ---- board link --------------------------------------------------------------------------

SimulatedBoardLink::SimulatedBoardLink(SimulatedInstrument* instrument, QObject* parent)
    : SimulatedLink(instrument, QStringLiteral("acquisition board"), parent) {}

void SimulatedBoardLink::write(const QByteArray& bytes) {
    if (!isOpen()) return;
    std::vector<std::uint8_t> out;
    instrument_->world().board().receive(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                      static_cast<std::size_t>(bytes.size())),
        out);
    if (out.empty()) return;
    QPointer<SimulatedBoardLink> self(this);
    const QByteArray reply(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size()));
    QTimer::singleShot(0, this, [self, reply] {
        if (self) self->deliver(reply);
    });
}

// ---- instrument --------------------------------------------------------------------------

SimulatedInstrument::SimulatedInstrument(const SimulationConfig& config, double timeScale, QObject* parent)
    : QObject(parent),
      world_(config),
      timeScale_(timeScale > 0 ? timeScale : 1.0),
      turntableLink_(new SimulatedTurntableLink(this)),
      boardLink_(new SimulatedBoardLink(this)) {
    // 5 ms ticks: like a USB serial adapter's batching, and fine enough for 20 Hz plots.
    timer_.setInterval(5);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &SimulatedInstrument::tick);
}

SimulatedInstrument::~SimulatedInstrument() {
    if (!turntableTaken_) delete turntableLink_;
    if (!boardTaken_) delete boardLink_;
}

SimulatedTurntableLink* SimulatedInstrument::takeTurntableLink() {
    turntableTaken_ = true;
    return turntableLink_;
}

SimulatedBoardLink* SimulatedInstrument::takeBoardLink() {
    boardTaken_ = true;
    return boardLink_;
}

void SimulatedInstrument::linkOpened() {
    if (openLinks_++ == 0) {
        qCDebug(lcSim) << "simulated instrument starts its clock at" << timeScale_ << "x";
        wall_.start();
        lastWallNs_ = 0;
        timer_.start();
    }
}

void SimulatedInstrument::linkClosed() {
    if (--openLinks_ <= 0) {
        openLinks_ = 0;
        timer_.stop();
    }
}

void SimulatedInstrument::unplugBoard() { boardLink_->unplug(); }
void SimulatedInstrument::unplugTurntable() { turntableLink_->unplug(); }

void SimulatedInstrument::step(double simulatedSeconds) {
    scratch_.clear();
    world_.advance(simulatedSeconds, scratch_);
    sendBoardFrames();
}

void SimulatedInstrument::tick() {
    const qint64 now = wall_.nsecsElapsed();
    const double wallDt = static_cast<double>(now - lastWallNs_) * 1e-9;
    lastWallNs_ = now;
    scratch_.clear();
    world_.advanceWall(wallDt, timeScale_, scratch_);
    sendBoardFrames();
}

void SimulatedInstrument::sendBoardFrames() {
    if (scratch_.empty()) return;
    boardLink_->deliver(
        QByteArray(reinterpret_cast<const char*>(scratch_.data()), static_cast<qsizetype>(scratch_.size())));
}

}  // namespace nf::devices
