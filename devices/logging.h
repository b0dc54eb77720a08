// Logging categories of the devices library, so that a field engineer can trace the serial
// exchange with QT_LOGGING_RULES (docs/logging-devices.md). Default level: warnings.
#pragma once

#include <QLoggingCategory>

namespace nf::devices {

Q_DECLARE_LOGGING_CATEGORY(lcTurntable)  ///< "nf.devices.turntable": lines to and from the turntable controller
Q_DECLARE_LOGGING_CATEGORY(lcBoard)      ///< "nf.devices.board": acquisition-board commands, frames, decoder faults
Q_DECLARE_LOGGING_CATEGORY(lcLink)       ///< "nf.devices.link": serial links opened, closed, lost
Q_DECLARE_LOGGING_CATEGORY(lcSim)        ///< "nf.devices.sim": the simulated instrument and the pty emulator
Q_DECLARE_LOGGING_CATEGORY(lcGnss)       ///< "nf.devices.gnss": NMEA sentences, fixes gained and lost, refused bytes
Q_DECLARE_LOGGING_CATEGORY(
    lcModbus)  ///< "nf.devices.modbus": Modbus RTU turntable requests, replies, exceptions, timeouts

}  // namespace nf::devices
