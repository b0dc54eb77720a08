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

// The model's columns: white angle (tau^-2), white rate (tau^-1), flat floor (1), rate walk
// (tau/3), in the order of AllanNoise.
constexpr int kTerms = 4;
double basis(double tau, int j) {
    switch (j) {
    case 0: return 1.0 / (tau * tau);
    case 1: return 1.0 / tau;
    case 2: return 1.0;
    default: return tau / 3.0;
    }
}

// A chi-square interval of a variance estimate v with dof degrees of freedom, as deviations.
void chiSquareInterval(double v, double dof, double& low, double& high) {
    low = std::sqrt(v * dof / chiSquareQuantile(dof, kZ95));
    high = std::sqrt(v * dof / std::max(1e-9, chiSquareQuantile(dof, -kZ95)));
}

struct Pass {
    std::vector<int> active;  // the terms kept, indices into basis()
    Eigen::VectorXd coef;
    Eigen::MatrixXd cov;
    double model(double tau) const {
        double v = 0.0;
        for (std::size_t i = 0; i < active.size(); ++i) v += coef(static_cast<Eigen::Index>(i)) * basis(tau, active[i]);
        return v;
    }
};

// One weighted least-squares pass, in relative terms: the estimate's variance is 2*sigma^4/dof,
// so each row is divided by its point's sigma^2 (columns scaled to unit norm, as the terms span
// twelve orders of magnitude). The coefficients come from the rows as observed; with a
// previous pass, the covariance is the expected one at that pass's model (its sigma^2 and the
// points' current dof), where the observed sigma^2 would make a low point look precise.
Pass fitPass(const std::vector<const AllanPoint*>& used, const Pass* previous) {
    Pass pass;
    pass.active = {0, 1, 2, 3};
    while (!pass.active.empty()) {
        const int k = static_cast<int>(pass.active.size());
        if (used.size() < static_cast<std::size_t>(k)) break;
        const auto rows = static_cast<Eigen::Index>(used.size());
        Eigen::MatrixXd a(rows, k), expected(rows, k);
        Eigen::VectorXd b(rows);
        for (std::size_t r = 0; r < used.size(); ++r) {
            const double observed = used[r]->adev_rad_s * used[r]->adev_rad_s;
            const double modelled = previous ? previous->model(used[r]->tau_s) : 0.0;
            const double w = std::sqrt(used[r]->dof / 2.0);
            const auto row = static_cast<Eigen::Index>(r);
            b(row) = w;
            for (int j = 0; j < k; ++j) {
                const double x = basis(used[r]->tau_s, pass.active[static_cast<std::size_t>(j)]);
                a(row, j) = w * x / observed;
                expected(row, j) = w * x / (modelled > 0 ? modelled : observed);
            }
        }
        const Eigen::VectorXd scale = a.colwise().norm().transpose();
        const Eigen::MatrixXd as = a * scale.cwiseInverse().asDiagonal();
        const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(as);
        pass.coef = qr.solve(b).cwiseQuotient(scale);
        int worst = -1;
        for (int i = 0; i < k; ++i)
            if (pass.coef(i) < 0 && (worst < 0 || pass.coef(i) < pass.coef(worst))) worst = i;
        if (worst < 0) {
            const Eigen::MatrixXd es = expected * scale.cwiseInverse().asDiagonal();
            const Eigen::MatrixXd inv = (es.transpose() * es).inverse();
            // Octave-spaced overlapping estimates share their data: neighbours correlate, so
            // the points hold about half the information they would if independent. A fit
            // worse than the points' own scatter widens the intervals further.
            const double dofFit = static_cast<double>(used.size()) - k;
            const double chi2 = dofFit > 0 ? (as * qr.solve(b) - b).squaredNorm() / dofFit : 1.0;
            pass.cov = 2.0 * std::max(1.0, chi2) *
                       (scale.cwiseInverse().asDiagonal() * inv * scale.cwiseInverse().asDiagonal());
            return pass;
        }
        pass.active.erase(pass.active.begin() + worst);
    }
    pass.active.clear();
    return pass;
}

// The edf of a point under the fitted mixture: each noise's share w_i of the model variance
// with its own edf_i, the standard deviations of the shares added (1/sqrt(edf) = sum of
// w_i/sqrt(edf_i)), i.e. the components' estimates taken as correlated as they can be. The
// Monte Carlo of AllanDeviation.IntervalsCoverTheTruth... checks the coverage this gives.
double mixtureEdf(const AllanPoint& p, double tau0, const Pass& pass) {
    const double total = pass.model(p.tau_s);
    if (!(total > 0) || p.phase_points == 0) return p.dof;
    const double n = static_cast<double>(p.phase_points), m = std::round(p.tau_s / tau0);
    double sd = 0.0;
    for (std::size_t i = 0; i < pass.active.size(); ++i) {
        const double share = pass.coef(static_cast<Eigen::Index>(i)) * basis(p.tau_s, pass.active[i]) / total;
        sd += share / std::sqrt(std::max(1.0, allanEdf(static_cast<AllanNoise>(pass.active[i]), n, m)));
    }
    return std::clamp(1.0 / (sd * sd), 1.0, n - 2.0 * m);
}

}  // namespace

double allanEdf(AllanNoise noise, double n, double m) {
    switch (noise) {
    case AllanNoise::WhitePhase: return (n + 1.0) * (n - 2.0 * m) / (2.0 * (n - m));
    case AllanNoise::WhiteRate:
        return (3.0 * (n - 1.0) / (2.0 * m) - 2.0 * (n - 2.0) / n) * 4.0 * m * m / (4.0 * m * m + 5.0);
    case AllanNoise::FlickerRate:
        return m == 1.0 ? 2.0 * (n - 2.0) * (n - 2.0) / (2.3 * n - 4.9) : 5.0 * n * n / (4.0 * m * (n + 3.0 * m));
    case AllanNoise::RandomWalkRate:
        return (n - 2.0) / m * ((n - 1.0) * (n - 1.0) - 3.0 * m * (n - 1.0) + 4.0 * m * m) / ((n - 3.0) * (n - 3.0));
    }
    return 1.0;
}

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
        AllanPoint p;
        p.tau_s = tau;
        p.adev_rad_s = std::sqrt(avar);
        p.phase_points = n;
        // Clamped to what the data can hold.
        p.dof = std::clamp(allanEdf(AllanNoise::WhiteRate, static_cast<double>(n), static_cast<double>(m)), 1.0,
                           static_cast<double>(terms));
        chiSquareInterval(avar, p.dof, p.low_rad_s, p.high_rad_s);
        out.push_back(p);
    }
    return out;
}

AllanFit fitAllan(const std::vector<AllanPoint>& points) {
    AllanFit fit;
    if (points.empty()) return fit;
    // Below ~100 samples the quantisation is a deterministic pattern, not white angle noise,
    // and its points (with the most degrees of freedom) would rule the fit.
    const double tau0 = points.front().tau_s;
    std::vector<AllanPoint> fitted = points;
    std::vector<const AllanPoint*> used;
    for (const AllanPoint& p : fitted)
        if (p.adev_rad_s > 0 && p.tau_s >= 100.0 * tau0) used.push_back(&p);
    Pass pass = fitPass(used, nullptr);
    // Three more passes with the mixture's edf (and the expected covariance) settle it.
    for (int i = 0; i < 3 && !pass.active.empty(); ++i) {
        for (AllanPoint& p : fitted) p.dof = mixtureEdf(p, tau0, pass);
        const Pass next = fitPass(used, &pass);
        if (next.active.empty()) break;
        pass = next;
    }
    if (pass.active.empty()) return fit;
    for (AllanPoint& p : fitted) {
        p.dof = mixtureEdf(p, tau0, pass);
        chiSquareInterval(p.adev_rad_s * p.adev_rad_s, p.dof, p.low_rad_s, p.high_rad_s);
    }
    fit.points = std::move(fitted);
    auto figure = [&](int term, double scale) {
        NoiseFigure f;
        for (std::size_t i = 0; i < pass.active.size(); ++i) {
            if (pass.active[i] != term) continue;
            const auto at = static_cast<Eigen::Index>(i);
            const double c = pass.coef(at);
            const double var = std::max(0.0, pass.cov(at, at));
            f.value = std::sqrt(c) * scale;
            f.resolved = c * c > 4.0 * var;
            // Satterthwaite: the coefficient as a scaled chi-square of 2c^2/var(c) dof.
            const double dof = var > 0 ? std::max(1.0, 2.0 * c * c / var) : 1e9;
            chiSquareInterval(c, dof, f.low, f.high);
            f.low *= scale;
            f.high *= scale;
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
