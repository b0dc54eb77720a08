#include "app/presentation/budget_inputs.h"

#include <cmath>

#include "app/presentation/planning.h"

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

GyroErrors gyroErrorsOf(const AllanFit& c, double tableRate_rad_s) {
    GyroErrors g;
    g.arw_rad_sqrt_s = figureInUse(c.arw);
    g.rate_random_walk_rad_s_sqrt_s = figureInUse(c.rateRandomWalk);
    const double omega = std::abs(tableRate_rad_s);
    if (omega > 0) {
        // IEEE 952: flicker rate noise of PSD B^2/(2 pi f) has the Allan floor 0.664 B; at
        // f = Omega/(2 pi) that is B^2/Omega, and a Gauss-Markov bias (sigma, tau_c) has the
        // density 2 sigma^2 tau_c/(1 + (Omega tau_c)^2), equal to it for sigma = B, tau_c = 1/Omega.
        g.bias_instability_rad_s = figureInUse(c.biasInstability);
        g.bias_correlation_s = 1.0 / omega;
    }
    return g;
}

ErrorBudgetInputs budgetInputsFor(const Site& site, const Instrument& profile, const Calibration* loaded,
                                  const SimulationConfig* simulated, double duration_s, bool reversal,
                                  const AllanFit* characterised) {
    ErrorBudgetInputs in;
    in.site = site;
    in.instrument = characterisedProfile(profile, characterised);
    in.gyro.arw_rad_sqrt_s = in.instrument.arw_rad_sqrt_s;
    if (characterised) in.gyro = gyroErrorsOf(*characterised, profile.table_rate_rad_s);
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
