// The error-budget inputs of the operator's current set-up: the site, the instrument profile,
// the loaded calibration (compensation, with its first-harmonic standard error) and, when the
// simulator is the instrument, its known gyro and turntable error figures. A real instrument's
// gyro figures come from its stored characterisation (Allan deviation: ARW, bias instability,
// rate random walk); without one, the figures beyond the profile's ARW count as zero (the view
// says so).
#pragma once

#include <optional>

#include "app/archive/records.h"
#include "core/allan_deviation.h"
#include "core/calibration_file.h"
#include "core/error_budget.h"
#include "core/simulation_config.h"

namespace nf::op {

/// loaded: the calibration in use (null: none, the session is uncompensated); simulated: the
/// simulator's truth (null: a real instrument; the simulator's figures are exact and win);
/// characterised: the stored gyro characterisation (null: none).
ErrorBudgetInputs budgetInputsFor(const Site& site, const Instrument& profile, const Calibration* loaded,
                                  const SimulationConfig* simulated, double duration_s, bool reversal,
                                  const AllanFit* characterised = nullptr);

/// The budget's gyro figures from a characterisation at the table rate |Omega| (rad/s): its
/// ARW and rate random walk as they are, and its bias instability B (flicker) as the
/// Gauss-Markov bias of sigma B and correlation time 1/|Omega|, which has the flicker floor's
/// power density B^2/|Omega| at the table frequency (the only thing the budget's item uses).
/// At another rate (the view's what-if slider) the match is approximate: at twice or half the
/// rate that Gauss-Markov density is 20 % below the flicker one, its sigma item 10 %.
GyroErrors gyroErrorsOf(const AllanFit& characterised, double tableRate_rad_s);

/// The rms of the k = 1 sin and cos standard errors the file carries, rad; 0 when it has none.
double firstHarmonicSigma(const Calibration& cal);

/// The calibration an archive identity carries (its JSON); nullopt when none is loaded or the
/// text does not parse.
std::optional<Calibration> calibrationOf(const archive::CalibrationIdentity& identity);

}  // namespace nf::op
