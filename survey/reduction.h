// The reduction of a job: every run through the chain of azimuths, the instrument constant,
// the orientation of each edge to orient with its σ, the tolerance checks and the next step.
// Rejected runs and runs without a valid measurement are kept and shown but not counted.
//
// An orientation α_t of line l is the circular mean of its runs' α_t,i = T_i + Δ̄ + β_i + c_l;
// Δ̄ (the mean applied) is shared by its runs, so
//     σ² = σ_Δ̄² + max( Σ_i (1/n)² (σ_T,i² + σ_β,i²), s²/n )
// with s the sample standard deviation of the α_t,i (when n ≥ 2), as for the constant.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "survey/instrument_constant.h"
#include "survey/job.h"
#include "survey/procedure.h"
#include "survey/tolerances.h"

namespace nf::survey {

struct RunReduction {
    int id = 0;
    bool used = false;          ///< counted (accepted, valid measurement, corrections known)
    double constant_rad = NAN;  ///< Δ_i (known-edge runs)
    double constantSigma_rad = NAN;
    double trueAzimuth_rad = NAN;         ///< A = T + Δ̄
    double targetTrue_rad = NAN;          ///< A_t
    double grid_rad = NAN;                ///< α_t
    double gridSigma_rad = NAN;           ///< σ of this run's α_t (σ_T, σ_Δ̄, σ_β)
    std::vector<CheckKind> failedChecks;  ///< the flags: checks this run takes part in that fail
};

struct LineOrientation {
    std::string line;
    bool available = false;
    int runs = 0;
    double measured_rad = NAN;     ///< circular mean of T
    double beta_rad = NAN;         ///< circular mean of β
    double targetTrue_rad = NAN;   ///< A_t
    double convergence_rad = NAN;  ///< γ
    double grid_rad = NAN;         ///< α_t
    double sigma_rad = NAN;
    double propagatedSigma_rad = NAN;
    double scatterSigma_rad = NAN;  ///< s/√n (NaN: fewer than two runs)
    bool scatterUsed = false;
    double back_rad = NAN;  ///< back azimuth
};

struct JobReduction {
    InstrumentConstant constant;
    std::vector<RunReduction> runs;             ///< one per run of the job, in its order
    std::vector<LineOrientation> orientations;  ///< one per edge to orient, in the job's order
    std::vector<ToleranceCheck> checks;
    NextStep next;
    std::vector<std::string> notes;  ///< why something is not available ("station K1: γ not given")
};

/// "" and the reduction, or the job's validation error (and `out` unchanged).
[[nodiscard]] std::string reduce(const Job& job, JobReduction& out);

}  // namespace nf::survey
