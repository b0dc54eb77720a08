#include "core/simulator_flicker.h"

#include <cmath>
#include <numbers>

namespace nf {

std::vector<double> flickerCorrelationTimes(const FlickerBias& flicker) {
    std::vector<double> out;
    if (!(flicker.instability_rad_s > 0) || !(flicker.shortest_s > 0)) return out;
    // A hair of slack, so that longest = shortest*2^k keeps its last octave despite rounding.
    for (double t = flicker.shortest_s; t <= flicker.longest_s * (1.0 + 1e-9); t *= 2.0) out.push_back(t);
    return out;
}

double flickerComponentVariance(const FlickerBias& flicker) {
    return flicker.instability_rad_s * flicker.instability_rad_s * std::numbers::ln2 / std::numbers::pi;
}

double flickerAllanVariance(const FlickerBias& flicker, double tau, double step_s) {
    const double q2 = flickerComponentVariance(flicker);
    double sum = 0.0;
    if (step_s > 0) {
        // D = h*(S2 - S1), S1 and S2 the sums of m consecutive values: AVAR = q^2*(V - C)/m^2
        // with V = Var(S1)/q^2 = m + 2*sum_{j<m} (m - j)*a^j and C = Cov(S1, S2)/q^2 =
        // a*(1 - a^m)^2/(1 - a)^2.
        const double m = std::round(tau / step_s);
        for (double t : flickerCorrelationTimes(flicker)) {
            const double a = std::exp(-step_s / t), am = std::pow(a, m), b = 1.0 - a;
            const double v = m + 2.0 * a * (m * b - 1.0 + am) / (b * b);
            const double c = a * (1.0 - am) * (1.0 - am) / (b * b);
            sum += q2 * (v - c) / (m * m);
        }
        return sum;
    }
    for (double t : flickerCorrelationTimes(flicker)) {
        const double x = tau / t;
        // For x << 1 the bracket cancels to (2/3)*x^3 (and the last terms): use the series
        // there, where the closed form loses its digits.
        const double bracket =
            x < 1e-3 ? x * x * x * (2.0 / 3.0 - x / 2.0) : 2.0 * x - 3.0 + 4.0 * std::exp(-x) - std::exp(-2.0 * x);
        sum += q2 * bracket / (x * x);
    }
    return sum;
}

FlickerBiasProcess::FlickerBiasProcess(const FlickerBias& flicker, double step_s, Random& rng) {
    const double q = std::sqrt(flickerComponentVariance(flicker));
    for (double t : flickerCorrelationTimes(flicker)) {
        const double a = std::exp(-step_s / t);
        decay_.push_back(a);
        drive_.push_back(q * std::sqrt(1.0 - a * a));
        state_.push_back(q * rng.normal());
        sum_ += state_.back();
    }
}

void FlickerBiasProcess::advance(Random& rng) {
    sum_ = 0.0;
    for (std::size_t j = 0; j < state_.size(); ++j) {
        state_[j] = decay_[j] * state_[j] + drive_[j] * rng.normal();
        sum_ += state_[j];
    }
}

}  // namespace nf
