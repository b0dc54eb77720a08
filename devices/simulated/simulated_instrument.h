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

/// The turntable controller's end: command lines in, reply lines out (after the model's
/// reply delay; never, while it is stalled).
class SimulatedTurntableLink : public Link {
    Q_OBJECT
public:
    explicit SimulatedTurntableLink(SimulatedInstrument* instrument, QObject* parent = nullptr);
    [[nodiscard]] bool open(QString* error) override;
    void close() override;
    bool isOpen() const override { return open_; }
    void write(const QByteArray& bytes) override;
    QByteArray readAll() override;
    QString description() const override { return QStringLiteral("simulated turntable"); }
    /// The port vanishes, as when a USB cable is pulled.
    void unplug();

private:
    SimulatedInstrument* instrument_;
    devicesim::TurntableResponder responder_;
    QByteArray rx_;
    bool open_ = false;
};

/// The acquisition board's end: command lines in, frames out.
class SimulatedBoardLink : public Link {
    Q_OBJECT
public:
    explicit SimulatedBoardLink(SimulatedInstrument* instrument, QObject* parent = nullptr);
    [[nodiscard]] bool open(QString* error) override;
    void close() override;
    bool isOpen() const override { return open_; }
    void write(const QByteArray& bytes) override;
    QByteArray readAll() override;
    QString description() const override { return QStringLiteral("simulated acquisition board"); }
    void unplug();
    /// Frames from the board (called by the instrument's clock).
    void deliver(const std::vector<std::uint8_t>& bytes);

private:
    SimulatedInstrument* instrument_;
    QByteArray rx_;
    bool open_ = false;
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
    friend class SimulatedTurntableLink;
    friend class SimulatedBoardLink;
    void tick();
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
