// Waiting for a fix from a GNSS receiver (NMEA 0183 on a serial port): `position` prints it,
// `job add-station --gnss-link` takes the station's position from it. Only a fix is used.
#pragma once

#include <QString>

#include "devices/gnss/nmea_gnss_receiver.h"

namespace nf::cli {

/// "" and `state` holding a usable position, or why none came within `timeout_s` (what the
/// receiver said last, what was refused).
[[nodiscard]] QString waitForGnssFix(const QString& port, qint32 baud, double timeout_s, devices::GnssState& state);

}  // namespace nf::cli
