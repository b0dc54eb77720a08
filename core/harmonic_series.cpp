#include "core/harmonic_series.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nf {

HarmonicSeries::HarmonicSeries(double a0, std::vector<Harmonic> harmonics) : a0_(a0), harmonics_(std::move(harmonics)) {
    std::sort(harmonics_.begin(), harmonics_.end(), [](const Harmonic& a, const Harmonic& b) { return a.k < b.k; });
    for (const Harmonic& h : harmonics_) maxOrder_ = std::max(maxOrder_, h.k);
    sinByK_.assign(static_cast<std::size_t>(maxOrder_) + 1, 0.0);
    cosByK_.assign(static_cast<std::size_t>(maxOrder_) + 1, 0.0);
    for (const Harmonic& h : harmonics_) {
        if (h.k < 1) continue;  // rejected by validate(); never indexes out of range
        sinByK_[static_cast<std::size_t>(h.k)] += h.sin;
        cosByK_[static_cast<std::size_t>(h.k)] += h.cos;
    }
}

double HarmonicSeries::operator()(double alpha) const {
    double f = a0_;
    for (const Harmonic& h : harmonics_) f += h.sin * std::sin(h.k * alpha) + h.cos * std::cos(h.k * alpha);
    return f;
}

double HarmonicSeries::evaluate(double c1, double s1) const {
    // Chebyshev recurrence: cos((k+1)a) = 2cos(a)cos(ka) - cos((k-1)a), likewise for sin.
    double f = a0_;
    double cPrev = 1.0, sPrev = 0.0, c = c1, s = s1;
    const double twoC = 2.0 * c1;
    for (int k = 1; k <= maxOrder_; ++k) {
        f += sinByK_[static_cast<std::size_t>(k)] * s + cosByK_[static_cast<std::size_t>(k)] * c;
        const double cNext = twoC * c - cPrev;
        const double sNext = twoC * s - sPrev;
        cPrev = c;
        sPrev = s;
        c = cNext;
        s = sNext;
    }
    return f;
}

namespace {

constexpr std::size_t kLanes = 8;

// f at kLanes angles, all orders in turn: the recurrence's state stays in (vector)
// registers instead of going through memory once per order. The lanes do what the
// k-outer loop over arrays did, expression for expression, so the values are the same
// (including where the AVX2 clone fuses a multiply-add).
__attribute__((always_inline)) inline void evaluateLanes(double a0, const std::vector<double>& sinByK,
                                                         const std::vector<double>& cosByK, int maxOrder,
                                                         const double* c1, const double* s1, double* f) {
    double sum[kLanes], cPrev[kLanes], sPrev[kLanes], c[kLanes], s[kLanes], twoC[kLanes];
    for (std::size_t i = 0; i < kLanes; ++i) {
        sum[i] = a0;
        cPrev[i] = 1.0;
        sPrev[i] = 0.0;
        c[i] = c1[i];
        s[i] = s1[i];
        twoC[i] = 2.0 * c1[i];
    }
    for (int k = 1; k <= maxOrder; ++k) {
        const double sk = sinByK[static_cast<std::size_t>(k)], ck = cosByK[static_cast<std::size_t>(k)];
        for (std::size_t i = 0; i < kLanes; ++i) {
            sum[i] += sk * s[i] + ck * c[i];
            const double cNext = twoC[i] * c[i] - cPrev[i];
            const double sNext = twoC[i] * s[i] - sPrev[i];
            cPrev[i] = c[i];
            sPrev[i] = s[i];
            c[i] = cNext;
            s[i] = sNext;
        }
    }
    for (std::size_t i = 0; i < kLanes; ++i) f[i] = sum[i];
}

}  // namespace

__attribute__((target_clones("arch=x86-64-v3", "default"))) void HarmonicSeries::evaluate(const double* c1,
                                                                                          const double* s1, double* f,
                                                                                          std::size_t n) const {
    const std::size_t whole = n - n % kLanes;
    for (std::size_t i = 0; i < whole; i += kLanes)
        evaluateLanes(a0_, sinByK_, cosByK_, maxOrder_, c1 + i, s1 + i, f + i);
    if (whole == n) return;
    // The last few through the same lanes (padded), so that they round as the others do.
    double c[kLanes], s[kLanes] = {}, out[kLanes];
    std::fill(c, c + kLanes, 1.0);
    std::copy(c1 + whole, c1 + n, c);
    std::copy(s1 + whole, s1 + n, s);
    evaluateLanes(a0_, sinByK_, cosByK_, maxOrder_, c, s, out);
    std::copy(out, out + (n - whole), f + whole);
}

void HarmonicSeries::amplitudePhase(int k, double& amplitude, double& psi) const {
    // A*sin(k a + psi) = A cos(psi) sin(k a) + A sin(psi) cos(k a)
    amplitude = 0.0;
    psi = 0.0;
    if (k < 1 || k > maxOrder_) return;
    const double s = sinByK_[static_cast<std::size_t>(k)];
    const double c = cosByK_[static_cast<std::size_t>(k)];
    amplitude = std::hypot(s, c);
    psi = std::atan2(c, s);
}

std::string HarmonicSeries::validate() const {
    char buf[160];
    if (!std::isfinite(a0_)) return "a0: not a finite number";
    for (std::size_t i = 0; i < harmonics_.size(); ++i) {
        const Harmonic& h = harmonics_[i];
        if (h.k < 1 || h.k > 64) {
            std::snprintf(buf, sizeof buf, "harmonic %zu: order k = %d outside 1..64", i, h.k);
            return buf;
        }
        if (!std::isfinite(h.sin) || !std::isfinite(h.cos)) {
            std::snprintf(buf, sizeof buf, "harmonic k = %d: coefficient is not finite", h.k);
            return buf;
        }
        if (i > 0 && harmonics_[i - 1].k == h.k) {
            std::snprintf(buf, sizeof buf, "harmonic k = %d appears twice", h.k);
            return buf;
        }
    }
    return {};
}

}  // namespace nf
