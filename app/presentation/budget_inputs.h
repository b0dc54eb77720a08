// The error-budget inputs of the operator's current set-up: the site, the instrument profile,
// the loaded calibration (compensation, with its first-harmonic standard error) and, when the
// simulator is the instrument, its known gyro and turntable error figures. A real instrument's
// figures beyond the ARW are not in the profile, so they count as zero (the view says so).
#pragma once

#include <optional>

#include "app/archive/records.h"
#include "core/calibration_file.h"
#include "core/error_budget.h"
#include "core/simulation_config.h"

namespace nf::op {

/// loaded: the calibration in use (null: none, the session is uncompensated); simulated: the
/// simulator's truth (null: a real instrument).
ErrorBudgetInputs budgetInputsFor(const Site& site, const Instrument& profile, const Calibration* loaded,
                                  const SimulationConfig* simulated, double duration_s, bool reversal);

/// The rms of the k = 1 sin and cos standard errors the file carries, rad; 0 when it has none.
double firstHarmonicSigma(const Calibration& cal);

/// The calibration an archive identity carries (its JSON); nullopt when none is loaded or the
/// text does not parse.
std::optional<Calibration> calibrationOf(const archive::CalibrationIdentity& identity);

}  // namespace nf::op
