#include "app/presentation/planning.h"

#include <cmath>

#include "core/analysis.h"
#include "devices/link/serial_link.h"

namespace nf::op {

QList<double> durationPresets() { return {120.0, 300.0, 600.0, 1200.0}; }

double expectedSigma(const Instrument& instrument, double latitude_rad, double duration_s) {
    if (!(instrument.arw_rad_sqrt_s > 0) || !(duration_s > 0) || !(std::abs(latitude_rad) < 1.5)) return NAN;
    return cramerRaoSigma(instrument.arw_rad_sqrt_s, latitude_rad, instrument.tilt_rad, duration_s);
}

double figureInUse(const NoiseFigure& figure) { return figure.resolved ? figure.value : figure.high; }

Instrument characterisedProfile(const Instrument& profile, const AllanFit* characterised) {
    Instrument in = profile;
    if (characterised && figureInUse(characterised->arw) > 0) in.arw_rad_sqrt_s = figureInUse(characterised->arw);
    return in;
}

QStringList availableSerialPorts() { return devices::SerialLink::availablePorts(); }

}  // namespace nf::op
