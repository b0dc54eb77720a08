// What the session panel shows before a session starts: the duration presets and the 1-sigma
// the Cramer-Rao bound promises for them (docs/design.md §4), and the serial ports there are.
#pragma once

#include <QList>
#include <QStringList>

#include "core/params.h"

namespace nf::op {

/// 2, 5, 10 and 20 minutes, in seconds.
QList<double> durationPresets();

/// The Cramer-Rao 1-sigma of the azimuth for this instrument (its nominal ARW), latitude and
/// duration, rad; NaN when the profile has no ARW figure or the inputs are out of range.
double expectedSigma(const Instrument& instrument, double latitude_rad, double duration_s);

/// Serial ports of this machine ("/dev/ttyUSB0", ...), sorted; the devices layer enumerates.
QStringList availableSerialPorts();

}  // namespace nf::op
