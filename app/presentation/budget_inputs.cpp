#include "app/presentation/budget_inputs.h"

#include <cmath>

namespace nf::op {

double firstHarmonicSigma(const Calibration& cal) {
    for (const HarmonicSigma& s : cal.sigmas)
        if (s.k == 1) return std::sqrt((s.sin * s.sin + s.cos * s.cos) / 2.0);
    return 0.0;
}

std::optional<Calibration> calibrationOf(const archive::CalibrationIdentity& identity) {
    if (identity.json.isEmpty()) return std::nullopt;
    Calibration cal;
    if (!parseCalibration(identity.json.toStdString(), cal).empty()) return std::nullopt;
    return cal;
}

ErrorBudgetInputs budgetInputsFor(const Site& site, const Instrument& profile, const Calibration* loaded,
                                  const SimulationConfig* simulated, double duration_s, bool reversal) {
    ErrorBudgetInputs in;
    in.site = site;
    in.instrument = profile;
    in.gyro.arw_rad_sqrt_s = profile.arw_rad_sqrt_s;
    if (simulated) {
        // The simulator's errors are known exactly; its site and rate follow the operator's.
        in.gyro = simulated->gyro;
        in.table = simulated->table;
    }
    in.duration_s = duration_s;
    in.reversal = reversal;
    if (loaded) {
        // Compensated: what is left of the first harmonic is the calibration's own uncertainty.
        in.compensated = true;
        in.table.periodic = loaded->series;
        in.calibrationSigma1_rad = firstHarmonicSigma(*loaded);
    }
    return in;
}

}  // namespace nf::op
