// The simulator's flicker (1/f) bias: bias instability as IEEE Std 952 defines it, a rate
// noise of one-sided PSD B^2/(pi*f) whose Allan deviation is flat at B*sqrt(2*ln 2/pi)
// = 0.664*B. Made, as is usual, of independent first-order Gauss-Markov processes whose
// correlation times are spaced by octaves: a process of variance q^2 and correlation time T
// has the PSD 4*q^2*T/(1 + (2*pi*f*T)^2), and summed over T = T0*2^j these approach
// q^2/(f*ln 2), which is B^2/(pi*f) with the same q^2 = B^2*ln(2)/pi for every octave.
// Between 64*shortest and longest/32 the floor is within 1 % of 0.664*B (flickerAllanVariance
// gives the model's exact Allan variance, for the tests and the docs).
#pragma once

#include <vector>

#include "core/random.h"
#include "core/simulation_config.h"

namespace nf {

/// Correlation times of the octave components: shortest*2^j up to longest.
std::vector<double> flickerCorrelationTimes(const FlickerBias& flicker);

/// Steady-state variance of each component, rad^2/s^2: B^2*ln(2)/pi.
double flickerComponentVariance(const FlickerBias& flicker);

/// The model's Allan variance at tau (rad^2/s^2), summed over the components. With step 0,
/// of the continuous processes: (q*T/tau)^2 * (2*tau/T - 3 + 4*exp(-tau/T) - exp(-2*tau/T)).
/// With a step h (tau a multiple of it), of the processes as FlickerBiasProcess draws them,
/// held over each step: AR(1) sums of autocovariance q^2*a^|k|, a = exp(-h/T), which differ
/// from the continuous form where tau or T is a few steps.
double flickerAllanVariance(const FlickerBias& flicker, double tau, double step_s = 0.0);

/// The flicker bias sampled every `step` seconds (each component an exact AR(1) recursion),
/// starting in its steady state.
class FlickerBiasProcess {
public:
    FlickerBiasProcess() = default;
    FlickerBiasProcess(const FlickerBias& flicker, double step_s, Random& rng);
    bool active() const { return !decay_.empty(); }
    double value() const { return sum_; }  ///< rad/s
    void advance(Random& rng);

private:
    std::vector<double> decay_, drive_, state_;
    double sum_ = 0.0;
};

}  // namespace nf
