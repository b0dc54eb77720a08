#include "app/station/simulator_presets.h"

#include "app/archive/archive.h"
#include "core/calibration_file.h"
#include "core/constants.h"

namespace nf::op {

LoadedCalibration paperTurntableCalibration() {
    LoadedCalibration c;
    c.cal.turntable = "paper prototype (eq. 12)";
    c.cal.date = "2016-01-01";
    c.cal.series = paperTurntableError();
    c.cal.extraJson = "{}";
    c.name = QString::fromStdString(c.cal.turntable);
    c.sourceKind = QStringLiteral("preset");
    c.json = QString::fromStdString(calibrationToJson(c.cal));
    c.sha256 = archive::Archive::sha256Hex(c.json.toUtf8());
    return c;
}

SimulationConfig simulationFor(const SimulatorChoice& choice, const Site& site, const Instrument& instrument) {
    SimulationConfig c;
    c.site = site;
    c.instrument = instrument;
    c.azimuth_rad = choice.azimuth_rad;
    c.gyro.arw_rad_sqrt_s = choice.arw_rad_sqrt_s;
    if (choice.paperEncoderError) c.table.periodic = paperTurntableError();
    c.seed = choice.seed;
    return c;
}

}  // namespace nf::op
