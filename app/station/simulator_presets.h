// The simulated instrument the connection dialog offers: what the operator chooses (true
// azimuth, gyro noise, whether the turntable has the paper's encoder error, time scale) turned
// into the simulator's full configuration.
#pragma once

#include <numbers>

#include "core/harmonic_series.h"
#include "core/paper_turntable.h"
#include "core/params.h"
#include "core/simulation_config.h"
#include "app/station/calibration_loader.h"

namespace nf::op {

struct SimulatorChoice {
    double azimuth_rad = 226.54 * std::numbers::pi / 180.0;  ///< the paper's reference azimuth
    /// Gyro angle random walk, rad/sqrt(s); default 0.003 deg/sqrt(h), the design brief's
    /// example (a 10-minute session gives about 190" at 30 deg latitude).
    double arw_rad_sqrt_s = 0.003 * std::numbers::pi / 180.0 / 60.0;
    /// The turntable of the paper's eq. 12 (a preset: choosing it loads its calibration, see
    /// paperTurntableCalibration). Off by default, so that the out-of-the-box instrument is
    /// consistent: an ideal encoder and no calibration.
    bool paperEncoderError = false;
    double timeScale = 1.0;  ///< simulated seconds per wall second
    std::uint64_t seed = 1;
};

/// The paper's turntable angle error (its eq. 12), rad: core's, offered with the presets.
using nf::paperTurntableError;

/// The calibration of the paper's turntable, as the operator loads it with that preset (it is
/// the simulator's own: compensating with it removes the simulated error exactly).
LoadedCalibration paperTurntableCalibration();

/// The simulator configuration for a choice, at the site and with the instrument profile
/// (tilt, scale factor, counts per turn, sample rate) the operator has set.
SimulationConfig simulationFor(const SimulatorChoice& choice, const Site& site, const Instrument& instrument);

}  // namespace nf::op
