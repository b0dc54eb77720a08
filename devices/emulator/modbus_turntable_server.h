// The simulated turntable controller as a Modbus RTU drive: the emulator's TurntableModel
// behind Qt's QModbusRtuSerialServer, with the register map of a TurntableProfile. Qt's server
// does the framing, CRC, slave addressing and exception replies; this class only turns the
// register writes into the model's typed commands (a refusal becomes a Modbus exception) and
// fills the read registers from the model before each read. Being Qt's server, not ours, it is
// the independent counterpart of ModbusTurntable in the pty tests.
//
// Register semantics (docs/devices.md, "Writing a turntable profile"): writing run = start
// turns the table at the set-point (signed, or its magnitude with the direction register);
// a set-point or direction written while the table is commanded to turn takes effect at once;
// run = stop, or enable = off, stops it. A stalled model does not answer at all.
#pragma once

#include <QModbusRtuSerialServer>

#include "devices/modbus/turntable_profile.h"
#include "devices/sim/turntable_model.h"

namespace nf::devices {

class ModbusTurntableServer : public QModbusRtuSerialServer {
    Q_OBJECT
public:
    ModbusTurntableServer(devicesim::TurntableModel& model, const TurntableProfile& profile, QObject* parent = nullptr);

    /// Serve on the serial port `port` (the emulator's pty) with the profile's settings.
    /// "" or the reason it could not be opened.
    [[nodiscard]] QString start(const QString& port);

protected:
    QModbusResponse processRequest(const QModbusPdu& request) override;

private:
    // The holding registers a write request changes: address -> new word.
    using Writes = QMap<int, quint16>;
    [[nodiscard]] std::optional<QModbusPdu::ExceptionCode> apply(const Writes& writes);
    QVector<quint16> wordsAfter(const RegisterSpec& reg, const Writes& writes) const;
    double signedSetpoint(const Writes& writes) const;
    void refreshReadRegisters();
    void put(const RegisterSpec& reg, const std::optional<QVector<quint16>>& words);

    devicesim::TurntableModel& model_;
    TurntableProfile profile_;
    bool enabled_;
};

}  // namespace nf::devices
