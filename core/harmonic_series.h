// A periodic angle-measurement error f(alpha) = a0 + sum_k s_k*sin(k*alpha) + c_k*cos(k*alpha).
// Coefficients are stored in rad (SI inside core); calibration files carry arcsec.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace nf {

struct Harmonic {
    int k = 1;         ///< harmonic order, >= 1
    double sin = 0.0;  ///< coefficient of sin(k*alpha), rad
    double cos = 0.0;  ///< coefficient of cos(k*alpha), rad
};

class HarmonicSeries {
public:
    HarmonicSeries() = default;
    HarmonicSeries(double a0, std::vector<Harmonic> harmonics);

    double a0() const { return a0_; }
    const std::vector<Harmonic>& harmonics() const { return harmonics_; }
    bool empty() const { return a0_ == 0.0 && harmonics_.empty(); }
    int maxOrder() const { return maxOrder_; }

    /// f(alpha), rad. Direct evaluation, for plots and tests.
    double operator()(double alpha) const;

    /// f(alpha) from cos(alpha) and sin(alpha) by the Chebyshev recurrence: no trig calls,
    /// the form used in the hot loops.
    double evaluate(double cosAlpha, double sinAlpha) const;

    /// f at n angles given their cosines and sines; four samples at a time through all
    /// orders, so that the recurrence vectorises across samples and stays in registers.
    /// Equal to evaluate() element by element to rounding (the vector clone may fuse
    /// multiply-adds).
    void evaluate(const double* cosAlpha, const double* sinAlpha, double* f, std::size_t n) const;

    /// Amplitude and phase of harmonic k written as A*sin(k*alpha + psi); (0, 0) if absent.
    void amplitudePhase(int k, double& amplitude, double& psi) const;

    /// Empty string when valid; otherwise a message naming the offending entry.
    [[nodiscard]] std::string validate() const;

private:
    double a0_ = 0.0;
    std::vector<Harmonic> harmonics_;
    // Dense coefficient arrays indexed by k (index 0 unused) for the recurrence.
    std::vector<double> sinByK_, cosByK_;
    int maxOrder_ = 0;
};

}  // namespace nf
