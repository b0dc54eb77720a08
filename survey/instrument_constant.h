// The instrument constant Δ from the runs on known edges: the mean of the runs before, of
// those after, their difference (the drift) and the mean applied, each with its σ.
//
// Propagation. Run i on known line l gives Δ_i = α₀_l + c_l − (T_i + β_i) (c_l: the line's
// given corrections), so Δ_i carries σ_T,i and σ_β,i of its own and σ_α₀,l, which all runs on
// line l share. A combination Σ w_i Δ_i has
//     σ² = Σ_i w_i² (σ_T,i² + σ_β,i²) + Σ_l (Σ_{i on l} w_i)² σ_α₀,l².
// A group's mean has w_i = 1/n; the mean applied is the plain mean of the two group means
// (w_i = 1/(2 n_group)), so α₀ enters it whole; the drift (after − before) has w_i = ±1/n,
// so the α₀ of a common known edge cancels. The runs' scatter can reveal more than their σ:
// with two or more runs in a group, the scatter-based σ of its own part, s/√n (s the sample
// standard deviation of its Δ_i), replaces the propagated Σ w_i²(σ_T² + σ_β²) when it is larger.
#pragma once

#include <cmath>
#include <span>
#include <string>

#include "survey/procedure.h"

namespace nf::survey {

/// One known-edge run as the constant sees it.
struct ConstantRun {
    int id = 0;
    int knownLine = 0;  ///< index of its known line (runs on one line share σ_α₀)
    RunGroup group = RunGroup::Before;
    double constant_rad = 0.0;           ///< Δ_i in (−π, π]
    double ownVariance_rad2 = 0.0;       ///< σ_T² + σ_β²
    double knownAzimuthSigma_rad = 0.0;  ///< σ_α₀ of its line
};

struct ConstantEstimate {
    bool available = false;
    int runs = 0;
    double value_rad = NAN;            ///< in (−π, π]
    double sigma_rad = NAN;            ///< what is used: the larger of propagation and scatter
    double propagatedSigma_rad = NAN;  ///< from σ_T, σ_β and σ_α₀ alone
    double scatterSigma_rad = NAN;     ///< s/√n of the runs' own part (NaN: fewer than two runs)
    bool scatterUsed = false;
};

struct InstrumentConstant {
    ConstantEstimate before, after;
    ConstantEstimate applied;  ///< mean of before and after (or the one there is)
    bool driftAvailable = false;
    double drift_rad = NAN;  ///< Δ after − Δ before, in (−π, π]
    double driftSigma_rad = NAN;
};

/// Δ before, after, applied and the drift from the usable known-edge runs (middle runs are ignored).
InstrumentConstant combineConstants(std::span<const ConstantRun> runs);

}  // namespace nf::survey
