// The simulated backend: a SimulatedWorld on a clock (real time or accelerated), reached
// through two Links that carry the real protocols, so that the real drivers and decoders run
// (the idea of QGroundControl's MockLink). Fault knobs: see setters.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>

#include "devices/link/link.h"
#include "devices/sim/simulated_world.h"
#include "devices/sim/turntable_responder.h"

namespace nf::devices {

class SimulatedInstrument;

/// What both simulated ends share: open and close count towards the instrument's clock, the
/// bytes received wait for readAll(), and unplug() makes the port vanish as when a USB cable
/// is pulled. Subclasses decide what a write does.
class SimulatedLink : public Link {
    Q_OBJECT
public:
    SimulatedLink(SimulatedInstrument* instrument, QString name, QObject* parent = nullptr);
    [[nodiscard]] bool open(QString* error) override;
    void close() override;
    bool isOpen() const override { return open_; }
    QByteArray readAll() override;
    QString description() const override { return QStringLiteral("simulated %1").arg(name_); }
    void unplug();
    /// Bytes from the device, now (readyRead is emitted); dropped while closed.
    void deliver(const QByteArray& bytes);

protected:
    /// Called when the link closes: forget what was half received.
    virtual void forget() {}

    SimulatedInstrument* instrument_;

private:
    QString name_;
    QByteArray rx_;
    bool open_ = false;
};

/// The turntable controller's end: command lines in, reply lines out, through the one
/// TurntableResponder (after the model's reply delay; never, while it is stalled).
class SimulatedTurntableLink : public SimulatedLink {
    Q_OBJECT
public:
    explicit SimulatedTurntableLink(SimulatedInstrument* instrument, QObject* parent = nullptr);
    void write(const QByteArray& bytes) override;

private:
    void forget() override { responder_.clear(); }
    devicesim::TurntableResponder responder_;
};

/// The acquisition board's end: command lines in, frames out.
class SimulatedBoardLink : public SimulatedLink {
    Q_OBJECT
public:
    explicit SimulatedBoardLink(SimulatedInstrument* instrument, QObject* parent = nullptr);
    void write(const QByteArray& bytes) override;
};

class SimulatedInstrument : public QObject {
    Q_OBJECT
public:
    /// timeScale: simulated seconds per wall-clock second (1 = real time).
    SimulatedInstrument(const SimulationConfig& config, double timeScale, QObject* parent = nullptr);
    ~SimulatedInstrument() override;

    devicesim::SimulatedWorld& world() { return world_; }
    double timeScale() const { return timeScale_; }
    /// The links (owned by the caller once taken: hand them to the drivers).
    SimulatedTurntableLink* takeTurntableLink();
    SimulatedBoardLink* takeBoardLink();

    // Fault knobs.
    devicesim::BoardFaults& boardFaults() { return world_.board().faults(); }
    void unplugBoard();
    void unplugTurntable();

    /// Advance the simulation now by this much simulated time (tests drive it by hand).
    void step(double simulatedSeconds);

private:
    friend class SimulatedLink;
    void tick();
    void sendBoardFrames();  // the frames in scratch_
    void linkOpened();
    void linkClosed();

    devicesim::SimulatedWorld world_;
    double timeScale_;
    QTimer timer_;
    QElapsedTimer wall_;
    qint64 lastWallNs_ = 0;
    int openLinks_ = 0;
    SimulatedTurntableLink* turntableLink_;
    SimulatedBoardLink* boardLink_;
    bool turntableTaken_ = false, boardTaken_ = false;
    std::vector<std::uint8_t> scratch_;
};

}  // namespace nf::devices
