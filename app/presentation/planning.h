// What the session panel shows before a session starts: the duration presets and the 1-sigma
// the Cramer-Rao bound promises for them (docs/design.md §4), the instrument profile that
// figure rests on (with a stored gyro characterisation, its measured ARW) and the serial
// ports there are.
#pragma once

#include <QList>
#include <QStringList>

#include "core/allan_deviation.h"
#include "core/params.h"

namespace nf::op {

/// 2, 5, 10 and 20 minutes, in seconds.
QList<double> durationPresets();

/// The Cramer-Rao 1-sigma of the azimuth for this instrument (its nominal ARW), latitude and
/// duration, rad; NaN when the profile has no ARW figure or the inputs are out of range.
double expectedSigma(const Instrument& instrument, double latitude_rad, double duration_s);

/// The figure a characterisation gives for planning and fallback: its value when the recording
/// resolved it, else its upper bound (a figure hidden in the noise is no larger than that).
double figureInUse(const NoiseFigure& figure);

/// The profile with the characterised ARW in place of the typed one (the profile as it is when
/// `characterised` is null): what the planner, the estimator's fallback ARW of live finds and
/// reprocessing, and the error budget use, so that they rest on a measured figure.
Instrument characterisedProfile(const Instrument& profile, const AllanFit* characterised);

/// Serial ports of this machine ("/dev/ttyUSB0", ...), sorted; the devices layer enumerates.
QStringList availableSerialPorts();

}  // namespace nf::op
