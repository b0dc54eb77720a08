#include "devices/logging.h"

namespace nf::devices {

Q_LOGGING_CATEGORY(lcTurntable, "nf.devices.turntable", QtWarningMsg)
Q_LOGGING_CATEGORY(lcBoard, "nf.devices.board", QtWarningMsg)
Q_LOGGING_CATEGORY(lcLink, "nf.devices.link", QtWarningMsg)
Q_LOGGING_CATEGORY(lcSim, "nf.devices.sim", QtWarningMsg)
Q_LOGGING_CATEGORY(lcGnss, "nf.devices.gnss", QtWarningMsg)
Q_LOGGING_CATEGORY(lcModbus, "nf.devices.modbus", QtWarningMsg)

}  // namespace nf::devices
