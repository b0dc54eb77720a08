// The pty emulator: both instruments of one SimulatedWorld on pseudo-terminals, speaking the
// real protocols in real time (or accelerated), with scheduled faults. The turntable's pty is
// answered by the same TurntableResponder as the in-process simulated link, or, with a
// turntable profile, by a Modbus RTU drive (ModbusTurntableServer); `northfinder-cli
// emulate` only reads its options into EmulatorOptions and runs one of these.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "core/simulation_config.h"
#include "devices/modbus/turntable_profile.h"
#include "devices/pty/pty_endpoint.h"
#include "devices/protocol/frame_profile.h"
#include "devices/sim/simulated_world.h"
#include "devices/sim/turntable_responder.h"

namespace nf::devices {

struct EmulatorOptions {
    QString turntableLink;   ///< symlink to create for the turntable's pty
    QString gyroLink;        ///< symlink to create for the acquisition board's pty
    double timeScale = 1.0;  ///< simulated seconds per wall-clock second
    devicesim::BoardFaults boardFaults;
    double replyDelay_s = 0.0;  ///< turntable reply delay, simulated seconds
    bool turntableRefuses = false;
    /// Serve the turntable as a Modbus RTU drive with this register map instead of the line
    /// protocol (emulate --turntable-modbus PROFILE).
    std::optional<TurntableProfile> turntableModbus;
    // Scheduled faults, wall-clock seconds from start(); negative: never.
    double unplugAfter_s = -1.0;  ///< the board's pty vanishes
    double replugAfter_s = -1.0;  ///< ... and comes back this long after
    double stallBoardAfter_s = -1.0;
    double stallTurntableAfter_s = -1.0;
    double turntableFaultAfter_s = -1.0;  ///< a drive fault
    double exitAfter_s = -1.0;            ///< finished() is emitted
    /// The board is one of this frame profile's kind (null: ours, the built-in frame).
    std::shared_ptr<const protocol::FrameProfile> gyroProfile;
};

class ModbusTurntableServer;

class Emulator : public QObject {
    Q_OBJECT
public:
    Emulator(const SimulationConfig& config, const EmulatorOptions& options, QObject* parent = nullptr);
    ~Emulator() override;

    /// Create both ptys and their symlinks and start serving. "" or an error naming the path.
    [[nodiscard]] QString start();
    /// Remove the symlinks and close the ptys.
    void stop();

    QString turntablePty() const { return turntablePty_.slavePath(); }
    QString gyroPty() const { return boardPty_.slavePath(); }
    devicesim::SimulatedWorld& world() { return world_; }

signals:
    /// A line for the operator: "gyro: unplugged", "gyro: replugged -> /dev/pts/7".
    void status(const QString& line);
    /// Something went wrong while serving (a replug that failed).
    void problem(const QString& message);
    /// The --exit-after time has passed.
    void finished();

private:
    void onBoardBytes(const QByteArray& bytes);
    void onTurntableBytes(const QByteArray& bytes);
    void tick();
    void sendBoard(const std::vector<std::uint8_t>& bytes);
    void schedule(double seconds, const char* what, std::function<void()> action);
    [[nodiscard]] QString startModbus();
    void unplugBoard();
    void replugBoard();

    EmulatorOptions options_;
    devicesim::SimulatedWorld world_;
    devicesim::TurntableResponder responder_;
    PtyEndpoint turntablePty_, boardPty_;
    // Modbus: Qt's server opens a serial port, so it gets a pty of its own and the emulator
    // relays bytes between the two masters.
    PtyEndpoint modbusPty_;
    std::unique_ptr<ModbusTurntableServer> modbusServer_;
    QTimer tick_;
    QElapsedTimer wall_;
    qint64 lastWallNs_ = 0;
    std::vector<std::uint8_t> out_;
};

}  // namespace nf::devices
