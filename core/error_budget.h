// The error budget of a north-finding session: for a site, an instrument (with its gyro and
// turntable error figures), a session plan and the loaded calibration, the predicted
// contribution of each error source to the azimuth's random error (sigma) and to its bias,
// and their total. Closed forms only (no simulation), so a what-if over duration and table
// rate can call it per slider step. Formulas and their checks: docs/calibration.md,
// "Error budget".
#pragma once

#include <string>
#include <vector>

#include "core/params.h"

namespace nf {

struct ErrorBudgetInputs {
    Site site;
    Instrument instrument;      ///< tilt, scale factor Q, sample rate, counts per turn, table rate |Omega|
    GyroErrors gyro;            ///< ARW, bias instability (+ correlation time), rate random walk
    TableErrors table;          ///< periodic (the best knowledge of it), encoder noise, ripple, latency, level tilt
    double duration_s = 600.0;  ///< the whole session (both directions together for a reversal)
    bool reversal = false;      ///< CW then CCW, combined
    bool compensated = false;   ///< table.periodic is removed by compensation
    /// With compensation: 1 sigma of the loaded calibration's first-harmonic coefficients (the
    /// rms of the sin and cos standard errors), rad. 0 when the file carries none.
    double calibrationSigma1_rad = 0.0;
    /// The estimator's shortest boundary taper, s (EstimatorOptions: a tenth of the 1 s noise
    /// block); it lengthens with the encoder noise as the estimator's does.
    double taper_s = 0.1;
};

struct BudgetItem {
    std::string id;          ///< stable key: arw, quantisation, encoder_periodic, encoder_noise, rate_ripple,
                             ///< latency, level_tilt, bias_instability, rate_random_walk, total
    std::string label;       ///< English name (the GUI translates by id)
    double sigma_rad = 0.0;  ///< random part, 1 sigma
    double bias_rad = 0.0;   ///< systematic part: the largest |bias| over azimuths (1 sigma where uncertain)
    std::string basis;       ///< the formula, in words, for a tooltip or a report
};

/// One item per source in the order above, then "total": sigma and bias each the root sum of
/// squares of the items (independent sources). Inputs are not validated here beyond what the
/// formulas need; a non-positive duration or rate gives zeros.
std::vector<BudgetItem> errorBudget(const ErrorBudgetInputs& inputs);

}  // namespace nf
