// Each source's contribution, in closed form. W = w_ie*cos(L)*cos(theta) is the Earth signal
// the estimator demodulates; T_d the time per direction (the whole session, or half of it for
// a reversal, whose two estimates are averaged: random parts shrink by sqrt(2), the
// direction-odd biases cancel).
#include "core/error_budget.h"

#include <cmath>

#include "core/analysis.h"
#include "core/constants.h"
#include "core/estimator.h"

namespace nf {
namespace {

// A white error on each epoch's angle reading (pulse quantisation, encoder noise) enters the
// increments differenced: of the least-squares sums only the ends (softened by the taper of m
// increments) and the slow change of the regressors from one sample to the next survive:
// sigma_X = (2/T)*s*sqrt(Omega^2*T*dt/2 + 1/m), sigma_phi = sigma_X / W.
double readingErrorSigma(double s, double omega, double dt, double taperIncrements, double w, double td) {
    const double m = std::max(1.0, taperIncrements);
    return 2.0 * s * std::sqrt(omega * omega * td * dt / 2.0 + 1.0 / m) / (w * td);
}

}  // namespace

std::vector<BudgetItem> errorBudget(const ErrorBudgetInputs& in) {
    const double lat = in.site.latitude_rad, theta = in.instrument.tilt_rad;
    const double omega = std::abs(in.instrument.table_rate_rad_s);
    const double w = kEarthRate * std::cos(lat) * std::cos(theta);
    const double T = in.duration_s;
    const bool usable = T > 0 && omega > 0 && w > 0 && in.instrument.sample_rate_hz > 0;
    const double td = in.reversal ? T / 2 : T;
    const double combine = in.reversal ? 1.0 / std::sqrt(2.0) : 1.0;  // mean of two independent estimates
    const double dt = usable ? 1.0 / in.instrument.sample_rate_hz : 0.0;
    // The estimator lengthens its taper with the encoder's reading noise (up to 20-fold).
    const double shortestTaper = in.taper_s * in.instrument.sample_rate_hz;
    const double taper = boundaryTaperIncrements(shortestTaper, 20.0 * shortestTaper, in.instrument.scale_factor_rad,
                                                 theta, in.table.encoder_noise_rad);
    const double firstHarmonicGain = std::tan(theta) * omega / (kEarthRate * std::cos(lat));
    std::vector<BudgetItem> items;
    auto add = [&](const char* id, const char* label, double sigma, double bias, const char* basis) {
        items.push_back({id, label, usable ? sigma : 0.0, usable ? bias : 0.0, basis});
    };

    add("arw", "Angle random walk", usable ? cramerRaoSigma(in.gyro.arw_rad_sqrt_s, lat, theta, T) : 0.0, 0.0,
        "Cramer-Rao bound sqrt(2)*N/(w_ie*cosL*cos(theta)*sqrt(T))");

    const double encoderStep = kTwoPi / static_cast<double>(std::max<std::int64_t>(1, in.instrument.counts_per_turn));
    const double quantum = std::sqrt(std::pow(in.instrument.scale_factor_rad, 2) / 12.0 +
                                     std::pow(std::sin(theta) * encoderStep, 2) / 12.0);
    add("quantisation", "Pulse and encoder quantisation",
        usable ? combine * readingErrorSigma(quantum, omega, dt, taper, w, td) : 0.0, 0.0,
        "reading error Q/sqrt(12) at the tapered ends of the data: 2*s*sqrt(Omega^2*T*dt/2 + 1/m)/(W*T)");

    double periodicBias = 0.0;
    const char* periodicBasis =
        "first harmonic A: A*tan(theta)*Omega/(w_ie*cosL) (paper eq. 11); cancels in a reversal";
    if (!in.reversal) {
        if (in.compensated) {
            periodicBias = in.calibrationSigma1_rad * firstHarmonicGain;
            periodicBasis = "calibration's first-harmonic standard error times tan(theta)*Omega/(w_ie*cosL) (1 sigma)";
        } else {
            periodicBias = predictedMaxBias(in.table.periodic, lat, theta, omega);
        }
    }
    add("encoder_periodic", "Encoder periodic error (residual)", 0.0, periodicBias, periodicBasis);

    add("encoder_noise", "Encoder random error",
        usable ? combine * readingErrorSigma(std::sin(theta) * in.table.encoder_noise_rad, omega, dt, taper, w, td)
               : 0.0,
        0.0, "white reading noise xi, like quantisation with s = sin(theta)*xi");

    // The measured angle carries the ripple, so the model follows it; what is left is the
    // ripple seen through the latency: the encoder leads by Omega(t)*tau, whose once-per-turn
    // part sin(theta)*tau*dOmega/dt sits at the signal frequency.
    const bool oncePerTurn =
        in.table.rate_ripple_hz <= 0 || std::abs(in.table.rate_ripple_hz * kTwoPi / omega - 1.0) < 1e-3;
    const double rippleBias = oncePerTurn ? std::sin(theta) * std::abs(in.table.latency_s) *
                                                std::abs(in.table.rate_ripple_relative) * omega * omega / w
                                          : 0.0;
    add("rate_ripple", "Table rate ripple", 0.0, rippleBias,
        "once-per-turn ripple through the latency: sin(theta)*tau*epsilon*Omega^2/W; other frequencies average out");

    add("latency", "Encoder/gyro latency", 0.0, in.reversal ? 0.0 : omega * std::abs(in.table.latency_s),
        "Omega*tau per direction; cancels in a reversal");

    add("level_tilt", "Level tilt of the rotation axis", 0.0,
        std::hypot(in.table.level_tilt_x_rad, in.table.level_tilt_y_rad) * std::abs(std::tan(lat)),
        "|tilt|*tan(L) at worst (the vertical Earth rate leaks into the table plane)");

    // A correlated bias acts like white noise of its power density at the table frequency.
    const double tc = in.gyro.bias_correlation_s, sb = in.gyro.bias_instability_rad_s;
    const double markovDensity = tc > 0 ? std::sqrt(2.0 * sb * sb * tc / (1.0 + omega * omega * tc * tc)) : 0.0;
    add("bias_instability", "Bias instability", usable ? cramerRaoSigma(markovDensity, lat, theta, T) : 0.0, 0.0,
        "Gauss-Markov bias: Cramer-Rao with N^2 = 2*sigma^2*tau_c/(1 + (Omega*tau_c)^2)");
    add("rate_random_walk", "Rate random walk",
        usable ? cramerRaoSigma(in.gyro.rate_random_walk_rad_s_sqrt_s / omega, lat, theta, T) : 0.0, 0.0,
        "Cramer-Rao with N = K/Omega");

    double s2 = 0.0, b2 = 0.0;
    for (const BudgetItem& i : items) {
        s2 += i.sigma_rad * i.sigma_rad;
        b2 += i.bias_rad * i.bias_rad;
    }
    items.push_back({"total", "Total", std::sqrt(s2), std::sqrt(b2), "root sum of squares of the sources"});
    return items;
}

}  // namespace nf
