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

__attribute__((target_clones("arch=x86-64-v3", "default"))) void HarmonicSeries::evaluate(const double* c1,
                                                                                          const double* s1, double* f,
                                                                                          std::size_t n) const {
    constexpr std::size_t kChunk = 256;
    double cPrev[kChunk], sPrev[kChunk], c[kChunk], s[kChunk];
    for (std::size_t start = 0; start < n; start += kChunk) {
        const std::size_t m = std::min(kChunk, n - start);
        const double* cc = c1 + start;
        const double* ss = s1 + start;
        double* ff = f + start;
        for (std::size_t i = 0; i < m; ++i) {
            ff[i] = a0_;
            cPrev[i] = 1.0;
            sPrev[i] = 0.0;
            c[i] = cc[i];
            s[i] = ss[i];
        }
        for (int k = 1; k <= maxOrder_; ++k) {
            const double sk = sinByK_[static_cast<std::size_t>(k)], ck = cosByK_[static_cast<std::size_t>(k)];
            for (std::size_t i = 0; i < m; ++i) {
                ff[i] += sk * s[i] + ck * c[i];
                const double twoC = 2.0 * cc[i];
                const double cNext = twoC * c[i] - cPrev[i];
                const double sNext = twoC * s[i] - sPrev[i];
                cPrev[i] = c[i];
                sPrev[i] = s[i];
                c[i] = cNext;
                s[i] = sNext;
            }
        }
    }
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
