#include "devices/simulated/simulated_instrument.h"

#include <QPointer>

#include "devices/logging.h"

#include <algorithm>
#include <cmath>

namespace nf::devices {

// ---- turntable link ----------------------------------------------------------------------

SimulatedTurntableLink::SimulatedTurntableLink(SimulatedInstrument* instrument, QObject* parent)
    : Link(parent), instrument_(instrument),
      responder_(instrument->world().turntable(), instrument->timeScale()) {}

bool SimulatedTurntableLink::open(QString*) {
    if (!open_) {
        open_ = true;
        instrument_->linkOpened();
    }
    return true;
}

void SimulatedTurntableLink::close() {
    if (open_) {
        open_ = false;
        instrument_->linkClosed();
    }
    rx_.clear();
    responder_.clear();
}

void SimulatedTurntableLink::write(const QByteArray& bytes) {
    if (!open_) return;
    responder_.receive(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                       [this](const devicesim::TurntableResponder::Reply& r) {
        qCDebug(lcSim) << "simulated turntable replies" << QByteArray::fromStdString(r.line).trimmed() << "in"
                       << r.delay.count() << "ms";
        // Always from the event loop (as a serial port's readyRead would), after the delay.
        QPointer<SimulatedTurntableLink> self(this);
        const QByteArray reply = QByteArray::fromStdString(r.line);
        QTimer::singleShot(r.delay, this, [self, reply] {
            if (!self || !self->open_) return;
            self->rx_ += reply;
            emit self->readyRead();
        });
    });
}

QByteArray SimulatedTurntableLink::readAll() {
    QByteArray out;
    out.swap(rx_);
    return out;
}

void SimulatedTurntableLink::unplug() {
    if (!open_) return;
    qCDebug(lcSim) << "simulated turntable unplugged";
    close();
    emit disconnected(QStringLiteral("device disconnected (simulated turntable unplugged)"));
}

// ---- board link --------------------------------------------------------------------------

SimulatedBoardLink::SimulatedBoardLink(SimulatedInstrument* instrument, QObject* parent)
    : Link(parent), instrument_(instrument) {}

bool SimulatedBoardLink::open(QString*) {
    if (!open_) {
        open_ = true;
        instrument_->linkOpened();
    }
    return true;
}

void SimulatedBoardLink::close() {
    if (open_) {
        open_ = false;
        instrument_->linkClosed();
    }
    rx_.clear();
}

void SimulatedBoardLink::write(const QByteArray& bytes) {
    if (!open_) return;
    std::vector<std::uint8_t> out;
    instrument_->world().board().receive(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                      static_cast<std::size_t>(bytes.size())),
        out);
    if (out.empty()) return;
    QPointer<SimulatedBoardLink> self(this);
    QTimer::singleShot(0, this, [self, out] {
        if (self) self->deliver(out);
    });
}

void SimulatedBoardLink::deliver(const std::vector<std::uint8_t>& bytes) {
    if (!open_ || bytes.empty()) return;
    rx_.append(reinterpret_cast<const char*>(bytes.data()), static_cast<qsizetype>(bytes.size()));
    emit readyRead();
}

QByteArray SimulatedBoardLink::readAll() {
    QByteArray out;
    out.swap(rx_);
    return out;
}

void SimulatedBoardLink::unplug() {
    if (!open_) return;
    qCDebug(lcSim) << "simulated acquisition board unplugged";
    close();
    emit disconnected(QStringLiteral("device disconnected (simulated acquisition board unplugged)"));
}

// ---- instrument --------------------------------------------------------------------------

SimulatedInstrument::SimulatedInstrument(const SimulationConfig& config, double timeScale, QObject* parent)
    : QObject(parent), world_(config), timeScale_(timeScale > 0 ? timeScale : 1.0),
      turntableLink_(new SimulatedTurntableLink(this)), boardLink_(new SimulatedBoardLink(this)) {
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
    if (!scratch_.empty()) boardLink_->deliver(scratch_);
}

void SimulatedInstrument::tick() {
    const qint64 now = wall_.nsecsElapsed();
    const double wallDt = static_cast<double>(now - lastWallNs_) * 1e-9;
    lastWallNs_ = now;
    scratch_.clear();
    world_.advanceWall(wallDt, timeScale_, scratch_);
    if (!scratch_.empty()) boardLink_->deliver(scratch_);
}

}  // namespace nf::devices
