#include "app/station/simulator_presets.h"

#include "app/archive/archive.h"
#include "core/calibration_file.h"
#include "core/constants.h"

namespace nf::op {

HarmonicSeries paperTurntableError() {
    const double k = kArcsecToRad;
    return HarmonicSeries(2.0549 * k, {{1, -2.2607 * k, -0.8042 * k},
                                       {2, 0.0953 * k, -1.6863 * k},
                                       {3, -0.2602 * k, 0.9975 * k},
                                       {4, 0.0083 * k, 0.0769 * k},
                                       {5, 0.0693 * k, -0.0006 * k}});
}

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
