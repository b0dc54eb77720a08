#include "core/allan_deviation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/constants.h"
#include "core/estimator.h"

namespace nf {
namespace {

// Chi-square quantile by the Wilson-Hilferty approximation (good to ~1 % for dof >= 2).
double chiSquareQuantile(double dof, double z) {
    const double v = 2.0 / (9.0 * dof);
    const double c = 1.0 - v + z * std::sqrt(v);
    return dof * c * c * c;
}

constexpr double kZ95 = 1.959963984540054;

}  // namespace

std::vector<AllanPoint> overlappingAllanDeviation(std::span<const double> x, double tau0) {
    std::vector<AllanPoint> out;
    const std::size_t n = x.size();
    if (n < 9 || !(tau0 > 0)) return out;
    for (std::size_t m = 1; 4 * m + 1 <= n; m *= 2) {
        // sigma^2 = sum (x[k+2m] - 2x[k+m] + x[k])^2 / (2 tau^2 (n - 2m))
        double sum = 0.0;
        const std::size_t terms = n - 2 * m;
        for (std::size_t k = 0; k < terms; ++k) {
            const double d = x[k + 2 * m] - 2.0 * x[k + m] + x[k];
            sum += d * d;
        }
        const double tau = static_cast<double>(m) * tau0;
        const double avar = sum / (2.0 * tau * tau * static_cast<double>(terms));
        // Equivalent degrees of freedom of the overlapping estimator for white rate noise
        // (Howe, Allan and Barnes 1981), clamped to what the data can hold.
        const double N = static_cast<double>(n), M = static_cast<double>(m);
        double dof = (3.0 * (N - 1.0) / (2.0 * M) - 2.0 * (N - 2.0) / N) * 4.0 * M * M / (4.0 * M * M + 5.0);
        dof = std::clamp(dof, 1.0, static_cast<double>(terms));
        AllanPoint p;
        p.tau_s = tau;
        p.adev_rad_s = std::sqrt(avar);
        p.dof = dof;
        p.low_rad_s = std::sqrt(avar * dof / chiSquareQuantile(dof, kZ95));
        p.high_rad_s = std::sqrt(avar * dof / std::max(1e-9, chiSquareQuantile(dof, -kZ95)));
        out.push_back(p);
    }
    return out;
}

AllanFit fitAllan(const std::vector<AllanPoint>& points) {
    AllanFit fit;
    // Columns: white angle (tau^-2), white rate (tau^-1), flat floor (1), rate walk (tau/3).
    auto basis = [](double tau, int j) {
        switch (j) {
        case 0: return 1.0 / (tau * tau);
        case 1: return 1.0 / tau;
        case 2: return 1.0;
        default: return tau / 3.0;
        }
    };
    std::vector<int> active = {0, 1, 2, 3};
    Eigen::VectorXd coef;
    Eigen::MatrixXd cov;
    while (!active.empty()) {
        // Rows in relative terms (the estimate's variance is 2*sigma^4/dof), columns scaled to
        // unit norm: the terms span twelve orders of magnitude over the octaves.
        const int k = static_cast<int>(active.size());
        std::vector<const AllanPoint*> used;
        // Below ~100 samples the quantisation is a deterministic pattern, not white angle
        // noise, and its points (with the most degrees of freedom) would rule the fit.
        const double shortest = points.empty() ? 0.0 : 100.0 * points.front().tau_s;
        for (const AllanPoint& p : points)
            if (p.adev_rad_s > 0 && p.tau_s >= shortest) used.push_back(&p);
        if (used.size() < static_cast<std::size_t>(k)) return fit;
        Eigen::MatrixXd a(static_cast<Eigen::Index>(used.size()), k);
        Eigen::VectorXd b(static_cast<Eigen::Index>(used.size()));
        for (std::size_t r = 0; r < used.size(); ++r) {
            const double v = used[r]->adev_rad_s * used[r]->adev_rad_s;
            const double w = std::sqrt(used[r]->dof / 2.0);
            b(static_cast<Eigen::Index>(r)) = w;
            for (int j = 0; j < k; ++j)
                a(static_cast<Eigen::Index>(r), j) = w * basis(used[r]->tau_s, active[static_cast<std::size_t>(j)]) / v;
        }
        const Eigen::VectorXd scale = a.colwise().norm().transpose();
        const Eigen::MatrixXd as = a * scale.cwiseInverse().asDiagonal();
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(as);
        coef = qr.solve(b).cwiseQuotient(scale);
        int worst = -1;
        for (int i = 0; i < k; ++i)
            if (coef(i) < 0 && (worst < 0 || coef(i) < coef(worst))) worst = i;
        if (worst < 0) {
            const Eigen::MatrixXd inv = (as.transpose() * as).inverse();
            // Octave-spaced overlapping estimates share their data: neighbours correlate, so
            // the points hold about half the information they would if independent. A fit
            // worse than the points' own scatter widens the intervals further.
            const double dofFit = static_cast<double>(used.size()) - k;
            const double chi2 = dofFit > 0 ? (as * qr.solve(b) - b).squaredNorm() / dofFit : 1.0;
            cov = 2.0 * std::max(1.0, chi2) *
                  (scale.cwiseInverse().asDiagonal() * inv * scale.cwiseInverse().asDiagonal());
            break;
        }
        active.erase(active.begin() + worst);
    }
    if (active.empty()) return fit;
    auto figure = [&](int term, double scale) {
        NoiseFigure f;
        for (std::size_t i = 0; i < active.size(); ++i) {
            if (active[i] != term) continue;
            const double c = coef(static_cast<Eigen::Index>(i));
            const double se = std::sqrt(std::max(0.0, cov(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i))));
            f.value = std::sqrt(c) * scale;
            f.low = std::sqrt(std::max(0.0, c - kZ95 * se)) * scale;
            f.high = std::sqrt(c + kZ95 * se) * scale;
            f.resolved = c > 2.0 * se;
        }
        return f;
    };
    fit.arw = figure(1, 1.0);                                   // sigma(1 s) of the N^2/tau line
    fit.biasInstability = figure(2, 1.0 / kFlickerAllanFloor);  // floor / 0.664
    fit.rateRandomWalk = figure(3, 1.0);                        // sigma(3 s) of the K^2*tau/3 line
    const NoiseFigure angle = figure(0, 1.0 / std::sqrt(3.0));  // overlapping ADEV: 3*s^2/tau^2
    fit.angleNoise_rad = angle.value;
    return fit;
}

GyroRecord gyroRecord(std::span<const Epoch> epochs, const Site& site, const Instrument& instrument) {
    GyroRecord rec;
    if (epochs.size() < 16) {
        rec.problem = "the recording is too short to characterise the gyro";
        return rec;
    }
    rec.tau0 = 1.0 / instrument.sample_rate_hz;
    // The fitted horizontal Earth term of each direction; a static recording has none to fit
    // (its horizontal Earth rate is a constant, which the Allan deviation does not see).
    const FindResult fit = estimate(epochs, site, instrument, {});
    const double sinTheta = std::sin(instrument.tilt_rad);
    const double vertical = kEarthRate * std::sin(site.latitude_rad) * sinTheta;
    double psi = 0.0;
    double lastTime = epochs.front().time_s;
    rec.angle.push_back(0.0);
    for (std::size_t i = 1; i < epochs.size(); ++i) {
        const Epoch& e0 = epochs[i - 1];
        const Epoch& e1 = epochs[i];
        const double dt = e1.time_s - e0.time_s;
        if (!(dt > 0)) {
            rec.problem = "time does not advance in the recording";
            return rec;
        }
        // No increment spans a restart: across one the residual angle simply holds.
        if (!e1.restart) {
            double da = e1.angle_rad - e0.angle_rad;
            if (std::abs(da) > kPi) da = std::remainder(da, kTwoPi);
            const DirectionFit& d = da >= 0 ? fit.positive : fit.negative;
            double earth = 0.0;
            if (d.valid) {
                const double a0 = e0.angle_rad, a1 = e0.angle_rad + da;
                const double c = da != 0 ? (std::sin(a1) - std::sin(a0)) / da : std::cos(a0);
                const double s = da != 0 ? (std::cos(a1) - std::cos(a0)) / da : -std::sin(a0);
                earth = dt * (d.x[0] * c + d.x[1] * s);
            }
            psi += static_cast<double>(e1.pulses) * instrument.scale_factor_rad - da * sinTheta - vertical * dt - earth;
        }
        // Uniform spacing: a gap of k frames is bridged by k - 1 interpolated points.
        const double steps = std::round((e1.time_s - lastTime) / rec.tau0);
        const double before = rec.angle.back();
        for (double k = 1; k < steps; ++k) rec.angle.push_back(before + (psi - before) * k / steps);
        if (steps >= 1) rec.angle.push_back(psi);
        else rec.angle.back() = psi;
        lastTime = epochs.front().time_s + static_cast<double>(rec.angle.size() - 1) * rec.tau0;
    }
    return rec;
}

}  // namespace nf
