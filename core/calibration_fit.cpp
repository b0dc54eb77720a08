// The in-situ calibration fit. Model of one block j (increments summed between two epochs
// of one chain, measured angles a0 -> a1, sum of pre-processed gyro increments y):
//
//   y_j = sum_k -sin(theta)*[A_k*(sin k a1 - sin k a0) + B_k*(cos k a1 - cos k a0)]   encoder
//       + X0*C_j + X1*S_j                                                           Earth
//       + b_d*dt_j (+ d_d*dt_j*tau_j)                                  bias (per direction)
//       + w_j + u(a1) - u(a0)                                                       noise
//
// The encoder term is a difference of the same f in both directions; the Earth term C, S
// (the estimator's regressors, sum of c*dt) in the angle domain is sin(alpha+phi)/Omega,
// which flips sign with Omega. One direction alone cannot tell X from the first harmonic;
// both together can. A0 is a constant: it cancels out of every difference.
//
// Noise: w_j is the gyro's white rate noise (variance N^2*dt_j, independent between blocks);
// u is white noise on each epoch's angle reading (gyro pulse quantisation Q^2/12, encoder
// quantisation and reading noise): it enters block j with + and block j+1 with -, so the
// covariance is tridiagonal: N^2*dt + 2*s2 on the diagonal, -s2 between adjacent blocks.
// N^2 and s2 are found from ordinary least-squares residuals (the variogram of the cumulative
// residual at lags of one block and about a second: gamma(m) = N^2*T_m + 2*s2), then the fit is
// repeated as generalised least squares with that covariance (whitened by its bidiagonal
// Cholesky factor, solved by column-pivoting QR), giving efficient estimates and honest
// standard errors in both regimes (quantisation-limited and random-walk-limited).
#include "core/calibration_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/analysis.h"
#include "core/constants.h"

namespace nf {
namespace {

constexpr double kDeadBand_rad_s = 0.5 * kDegToRad;  // slower than this: stopped or turning round
constexpr double kVariogramLag_s = 1.0;

double sinc(double x) { return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x; }

std::string fmt(const char* format, double a, double b = 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, format, a, b);
    return buf;
}

const char* directionName(int d) { return d > 0 ? "positive (CW)" : "negative (CCW)"; }

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

}  // namespace

// ---- accumulation ------------------------------------------------------------------------

CalibrationAccumulator::CalibrationAccumulator(const Site& site, const Instrument& instrument, double block_s)
    : site_(site), instrument_(instrument), block_s_(block_s) {
    sinTheta_ = std::sin(instrument.tilt_rad);
    verticalEarth_ = kEarthRate * std::sin(site.latitude_rad) * sinTheta_;
}

void CalibrationAccumulator::beginRecording() {
    closeBlock();
    havePrev_ = false;
}

void CalibrationAccumulator::closeBlock() {
    if (blockOpen_) rows_.push_back(open_);
    blockOpen_ = false;
}

void CalibrationAccumulator::add(const Epoch& e) {
    ++epochs_;
    auto restartChain = [&] {
        closeBlock();
        ++chain_;
        chainDirection_ = 0;
        prev_ = e;
        unwrapped_ = e.angle_rad;
        havePrev_ = true;
    };
    if (!havePrev_ || e.restart) return restartChain();
    const double dt = e.time_s - prev_.time_s;
    if (!(dt > 0)) return restartChain();
    const double da = std::remainder(e.angle_rad - prev_.angle_rad, kTwoPi);
    const double a0 = unwrapped_, a1 = a0 + da;
    const double rate = da / dt;
    if (std::abs(rate) < kDeadBand_rad_s) {
        restartChain();
        unwrapped_ = a1;
        return;
    }
    const int direction = rate > 0 ? 1 : -1;
    if (chainDirection_ != 0 && direction != chainDirection_) {
        closeBlock();
        ++chain_;
    }
    chainDirection_ = direction;
    if (!blockOpen_) {
        open_ = Row{};
        open_.chain = chain_;
        open_.direction = direction;
        open_.t0 = prev_.time_s;
        open_.a0 = a0;
        blockOpen_ = true;
    }
    const double sc = sinc(0.5 * da), mid = 0.5 * (a0 + a1);
    open_.y += static_cast<double>(e.pulses) * instrument_.scale_factor_rad - da * sinTheta_ - verticalEarth_ * dt;
    open_.earthC += std::cos(mid) * sc * dt;
    open_.earthS += -std::sin(mid) * sc * dt;
    open_.t1 = e.time_s;
    open_.a1 = a1;
    prev_ = e;
    unwrapped_ = a1;
    if (open_.t1 - open_.t0 >= block_s_ * (1.0 - 1e-9)) closeBlock();
}

// ---- fit -----------------------------------------------------------------------------------

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Row = CalibrationAccumulator::Row;

struct Layout {
    int order = 0;
    bool drift = false;
    int harmonics() const { return 2 * order; }
    int earth() const { return 2 * order; }  // X0, X1
    int bias(int dir) const { return 2 * order + 2 + (dir > 0 ? 0 : 1); }
    int drift_(int dir) const { return 2 * order + 4 + (dir > 0 ? 0 : 1); }
    int columns() const { return 2 * order + 4 + (drift ? 2 : 0); }
};

// Design row of block r: harmonic differences by the Chebyshev recurrence at both ends.
void designRow(const Row& r, const Layout& L, double sinTheta, double tauOrigin, double* x) {
    std::fill(x, x + L.columns(), 0.0);
    const double c0 = std::cos(r.a0), s0 = std::sin(r.a0), c1 = std::cos(r.a1), s1 = std::sin(r.a1);
    double cp0 = 1.0, sp0 = 0.0, ck0 = c0, sk0 = s0;
    double cp1 = 1.0, sp1 = 0.0, ck1 = c1, sk1 = s1;
    for (int k = 1; k <= L.order; ++k) {
        x[2 * (k - 1)] = -sinTheta * (sk1 - sk0);
        x[2 * (k - 1) + 1] = -sinTheta * (ck1 - ck0);
        const double cn0 = 2 * c0 * ck0 - cp0, sn0 = 2 * c0 * sk0 - sp0;
        const double cn1 = 2 * c1 * ck1 - cp1, sn1 = 2 * c1 * sk1 - sp1;
        cp0 = ck0;
        sp0 = sk0;
        ck0 = cn0;
        sk0 = sn0;
        cp1 = ck1;
        sp1 = sk1;
        ck1 = cn1;
        sk1 = sn1;
    }
    x[L.earth()] = r.earthC;
    x[L.earth() + 1] = r.earthS;
    const double dt = r.t1 - r.t0;
    x[L.bias(r.direction)] = dt;
    if (L.drift) x[L.drift_(r.direction)] = dt * (0.5 * (r.t0 + r.t1) - tauOrigin);
}

struct Prepared {
    std::vector<const Row*> rows;  // used rows in order
    std::vector<char> adjacent;    // adjacent[i]: rows[i] continues rows[i-1] (shares its first epoch)
};

// Variogram of the cumulative residual along runs of adjacent rows, at lag m rows.
void variogram(const Prepared& p, const VectorXd& r, int m, double& gamma, double& span) {
    double sum = 0.0, sumT = 0.0;
    std::size_t n = 0;
    std::size_t start = 0;
    const std::size_t rows = p.rows.size();
    std::vector<double> cum;
    while (start < rows) {
        std::size_t end = start + 1;
        while (end < rows && p.adjacent[end]) ++end;
        cum.assign(1, 0.0);
        for (std::size_t i = start; i < end; ++i) cum.push_back(cum.back() + r[static_cast<Eigen::Index>(i)]);
        const std::size_t len = end - start;
        for (std::size_t i = 0; i + static_cast<std::size_t>(m) <= len; ++i) {
            const double d = cum[i + static_cast<std::size_t>(m)] - cum[i];
            sum += d * d;
            sumT += p.rows[start + i + static_cast<std::size_t>(m) - 1]->t1 - p.rows[start + i]->t0;
            ++n;
        }
        start = end;
    }
    gamma = n ? sum / static_cast<double>(n) : 0.0;
    span = n ? sumT / static_cast<double>(n) : 0.0;
}

// Solve min |W(y - X b)| with W the inverse Cholesky factor of the tridiagonal covariance
// (adjacent[i]: row i shares its first epoch with row i-1). Z is the workspace (whitened and
// decomposed in place: the matrices are the bulk of the work, copies of them are not free).
// Returns the rank; fills beta and the covariance of beta when the rank is full.
int solveWhitened(const MatrixXd& X, const VectorXd& y, const std::vector<char>& adjacent,
                  const std::vector<double>& dt, double n2, double s2, MatrixXd& Z, VectorXd& beta, MatrixXd& cov) {
    const Eigen::Index n = X.rows(), cols = X.cols();
    std::vector<double> d(static_cast<std::size_t>(n)), l(static_cast<std::size_t>(n), 0.0);
    for (std::size_t i = 0; i < d.size(); ++i) {
        const double a = n2 * dt[i] + 2.0 * s2;
        if (i > 0 && adjacent[i]) l[i] = -s2 / d[i - 1];
        d[i] = std::sqrt(std::max(a - l[i] * l[i], 1e-300));
    }
    auto whiten = [&](double* v) {
        v[0] /= d[0];
        for (std::size_t i = 1; i < d.size(); ++i) v[i] = (v[i] - l[i] * v[i - 1]) / d[i];
    };
    Z = X;
    VectorXd zy = y;
    for (Eigen::Index c = 0; c < cols; ++c) whiten(Z.col(c).data());
    whiten(zy.data());
    // Scale the columns to unit norm: the harmonic, Earth and bias columns differ by orders
    // of magnitude, and the rank decision must not depend on units.
    VectorXd scale(cols);
    for (Eigen::Index c = 0; c < cols; ++c) {
        const double norm = Z.col(c).norm();
        scale[c] = norm > 0 ? 1.0 / norm : 1.0;
        Z.col(c) *= scale[c];
    }
    Eigen::ColPivHouseholderQR<Eigen::Ref<MatrixXd>> qr(Z);
    qr.setThreshold(1e-10);
    const int rank = static_cast<int>(qr.rank());
    if (rank < cols) return rank;
    beta = qr.solve(zy).cwiseProduct(scale);
    const MatrixXd R = qr.matrixR().topLeftCorner(cols, cols).triangularView<Eigen::Upper>();
    const MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(MatrixXd::Identity(cols, cols));
    const MatrixXd P = qr.colsPermutation();
    const MatrixXd covScaled = P * (Rinv * Rinv.transpose()) * P.transpose();
    cov = scale.asDiagonal() * covScaled * scale.asDiagonal();
    return rank;
}

}  // namespace

double CalibrationFit::firstHarmonicBiasSigma(double latitude, double tilt, double omega) const {
    if (harmonics.empty()) return 0.0;
    const FittedHarmonic& h = harmonics.front();
    const double sigmaA = std::sqrt(0.5 * (h.sigmaSin * h.sigmaSin + h.sigmaCos * h.sigmaCos));
    return sigmaA * std::tan(tilt) * std::abs(omega) / (kEarthRate * std::cos(latitude));
}

CalibrationFit fitCalibration(const CalibrationAccumulator& data, const CalibrationFitOptions& o) {
    CalibrationFit fit;
    fit.order = o.order;
    fit.site = data.site();
    fit.instrument = data.instrument();
    if (o.order < 1 || o.order > 64) {
        fit.problem = "order: must be from 1 to 64 (found " + std::to_string(o.order) + ")";
        return fit;
    }
    if (!(o.minTurns >= 1.0)) {
        fit.problem = "minimum turns: must be at least 1";
        return fit;
    }
    const Instrument& in = data.instrument();
    const double sinTheta = std::sin(in.tilt_rad);
    const std::vector<Row>& all = data.rows();

    // Steady rate only: compare each block with its direction's median rate.
    double medianRate[2] = {0.0, 0.0};
    for (int d = 0; d < 2; ++d) {
        std::vector<double> rates;
        for (const Row& r : all)
            if ((r.direction > 0) == (d == 0)) rates.push_back((r.a1 - r.a0) / (r.t1 - r.t0));
        medianRate[d] = median(std::move(rates));
    }
    Prepared p;
    CalibrationRunSummary* runs[2] = {&fit.positive, &fit.negative};
    runs[0]->direction = 1;
    runs[1]->direction = -1;
    double tStart[2] = {0.0, 0.0};
    bool tSet[2] = {false, false};
    const Row* last = nullptr;
    for (const Row& r : all) {
        const int d = r.direction > 0 ? 0 : 1;
        const double rate = (r.a1 - r.a0) / (r.t1 - r.t0);
        if (medianRate[d] == 0.0 || !(std::abs(rate / medianRate[d] - 1.0) <= o.rateTolerance)) {
            ++runs[d]->rowsExcluded;
            last = nullptr;
            continue;
        }
        ++runs[d]->rowsUsed;
        runs[d]->duration_s += r.t1 - r.t0;
        runs[d]->turns += std::abs(r.a1 - r.a0) / kTwoPi;
        if (!tSet[d]) tStart[d] = r.t0, tSet[d] = true;
        p.adjacent.push_back(last && last->chain == r.chain && last->t1 == r.t0);
        p.rows.push_back(&r);
        last = &r;
    }
    // The mean rate (the median of block rates carries the encoder error's slope).
    for (int d = 0; d < 2; ++d)
        if (runs[d]->duration_s > 0)
            runs[d]->rate_rad_s = runs[d]->direction * runs[d]->turns * kTwoPi / runs[d]->duration_s;
    for (int d = 0; d < 2; ++d) {
        if (runs[d]->rowsUsed == 0) {
            fit.problem = std::string("no data turning in the ") + directionName(runs[d]->direction) +
                          " direction: the calibration needs whole turns in both directions";
            return fit;
        }
    }
    for (int d = 0; d < 2; ++d) {
        if (runs[d]->turns < o.minTurns) {
            fit.problem = std::string("too few turns in the ") + directionName(runs[d]->direction) +
                          fmt(" direction: %.2f at steady rate (at least %.0f needed)", runs[d]->turns, o.minTurns);
            return fit;
        }
    }
    // The noise model (and the Earth separation) assumes both directions at one speed.
    const double rateRatio = std::abs(medianRate[0] / medianRate[1]);
    if (std::abs(rateRatio - 1.0) > 0.05) {
        fit.problem =
            fmt("the two directions turned at different rates (%.3f and %.3f deg/s); run both at the same rate",
                medianRate[0] * kRadToDeg, -medianRate[1] * kRadToDeg);
        return fit;
    }

    Layout L;
    L.order = o.order;
    L.drift = o.driftTerm;
    const Eigen::Index n = static_cast<Eigen::Index>(p.rows.size()), cols = L.columns();
    if (n <= 2 * cols) {
        fit.problem = "too little data for order " + std::to_string(o.order);
        return fit;
    }
    MatrixXd X(n, cols);
    VectorXd y(n);
    std::vector<double> xrow(static_cast<std::size_t>(cols));
    for (Eigen::Index i = 0; i < n; ++i) {
        const Row& r = *p.rows[static_cast<std::size_t>(i)];
        designRow(r, L, sinTheta, tStart[r.direction > 0 ? 0 : 1], xrow.data());
        X.row(i) = Eigen::Map<const Eigen::RowVectorXd>(xrow.data(), cols);
        y[i] = r.y;
    }

    std::vector<double> dts(p.rows.size());
    for (std::size_t i = 0; i < dts.size(); ++i) dts[i] = p.rows[i]->t1 - p.rows[i]->t0;

    // Pass 1: ordinary least squares (unit weights, no correlation) for the noise model.
    VectorXd beta;
    MatrixXd cov, work(n, cols);
    if (solveWhitened(X, y, std::vector<char>(p.rows.size(), 0), dts, 0.0, 0.5, work, beta, cov) < cols) {
        fit.problem = "the Earth term and the encoder error cannot be separated with these data";
        return fit;
    }
    VectorXd r = y - X * beta;
    double gamma1 = 0, span1 = 0, gammaM = 0, spanM = 0;
    variogram(p, r, 1, gamma1, span1);
    const int lag = std::max(2, static_cast<int>(std::lround(kVariogramLag_s / std::max(span1, 1e-9))));
    variogram(p, r, lag, gammaM, spanM);
    double n2 = spanM > span1 ? (gammaM - gamma1) / (spanM - span1) : 0.0;
    n2 = std::max(n2, 0.0);
    double s2 = std::max(0.0, 0.5 * (gamma1 - n2 * span1));
    // Exactly noise-free data (a test) would give a singular covariance: fall back on a floor.
    if (n2 * span1 + 2 * s2 <= 0) s2 = 1e-30;

    // Pass 2: generalised least squares with the noise model.
    if (solveWhitened(X, y, p.adjacent, dts, n2, s2, work, beta, cov) < cols) {
        fit.problem = "the Earth term and the encoder error cannot be separated with these data";
        return fit;
    }
    fit.arw_rad_sqrt_s = std::sqrt(n2);
    fit.angleNoise_rad = std::sqrt(s2);

    std::vector<Harmonic> series;
    for (int k = 1; k <= o.order; ++k) {
        const int i = 2 * (k - 1);
        FittedHarmonic h;
        h.k = k;
        h.sin = beta[i];
        h.cos = beta[i + 1];
        h.sigmaSin = std::sqrt(cov(i, i));
        h.sigmaCos = std::sqrt(cov(i + 1, i + 1));
        h.correlation = cov(i, i + 1) / (h.sigmaSin * h.sigmaCos);
        fit.harmonics.push_back(h);
        series.push_back({k, h.sin, h.cos});
    }
    fit.series = HarmonicSeries(0.0, series);
    const int nh = L.harmonics();
    fit.covariance.assign(static_cast<std::size_t>(nh * nh), 0.0);
    for (int a = 0; a < nh; ++a)
        for (int b = 0; b < nh; ++b) fit.covariance[static_cast<std::size_t>(a * nh + b)] = cov(a, b);
    const double x0 = beta[L.earth()], x1 = beta[L.earth() + 1];
    fit.azimuth_rad = std::fmod(std::atan2(x1, x0) + kTwoPi, kTwoPi);
    fit.earthRateRatio = std::hypot(x0, x1) / (kEarthRate * std::cos(data.site().latitude_rad) * std::cos(in.tilt_rad));
    fit.positive.bias_rad_s = beta[L.bias(1)];
    fit.negative.bias_rad_s = beta[L.bias(-1)];

    // The curve for the plots: the observed encoder error is the cumulative data minus the
    // fitted Earth, bias and drift terms, over -sin(theta); a centred moving average over one
    // turn takes out the gyro's random walk (and a0) while leaving every harmonic untouched.
    const int bins = std::max(8, o.curvePoints);
    std::vector<double> obsSum(static_cast<std::size_t>(bins), 0.0), resSum(obsSum), cnt(obsSum);
    {
        VectorXd nonHarmonic = beta;
        nonHarmonic.head(nh).setZero();
        const VectorXd rest = y - X * nonHarmonic;  // = encoder differences + noise
        std::size_t start = 0;
        const std::size_t rows = p.rows.size();
        std::vector<double> ang, val, prefix;
        while (start < rows) {
            std::size_t end = start + 1;
            while (end < rows && p.adjacent[end]) ++end;
            ang.assign(1, p.rows[start]->a0);
            val.assign(1, 0.0);
            for (std::size_t i = start; i < end; ++i) {
                ang.push_back(p.rows[i]->a1);
                val.push_back(val.back() - rest[static_cast<Eigen::Index>(i)] / sinTheta);
            }
            // Trapezoidal mean of val over the angle window [a - pi, a + pi].
            prefix.assign(1, 0.0);
            for (std::size_t i = 1; i < ang.size(); ++i)
                prefix.push_back(prefix.back() + 0.5 * (val[i] + val[i - 1]) * std::abs(ang[i] - ang[i - 1]));
            const double sgn = ang.back() >= ang.front() ? 1.0 : -1.0;
            std::size_t lo = 0, hi = 0;
            for (std::size_t i = 0; i < ang.size(); ++i) {
                const double from = sgn * ang[i] - kPi, to = sgn * ang[i] + kPi;
                if (sgn * ang.front() > from || sgn * ang.back() < to) continue;
                while (sgn * ang[lo + 1] <= from) ++lo;
                while (hi + 1 < ang.size() && sgn * ang[hi + 1] <= to) ++hi;
                const double meanTurn = (prefix[hi] - prefix[lo]) / std::abs(ang[hi] - ang[lo]);
                const double observed = val[i] - meanTurn;
                const double wrapped = std::fmod(std::fmod(ang[i], kTwoPi) + kTwoPi, kTwoPi);
                const auto b =
                    std::min(static_cast<std::size_t>(wrapped / kTwoPi * bins), static_cast<std::size_t>(bins - 1));
                obsSum[b] += observed;
                resSum[b] += observed - fit.series(ang[i]);
                cnt[b] += 1.0;
            }
            start = end;
        }
    }
    double res2 = 0.0;
    int filled = 0;
    for (int b = 0; b < bins; ++b) {
        CalibrationCurvePoint pt;
        pt.angle_rad = (b + 0.5) * kTwoPi / bins;
        pt.fitted_rad = fit.series(pt.angle_rad);
        double var = 0.0;
        std::vector<double> g(static_cast<std::size_t>(nh));
        for (int k = 1; k <= o.order; ++k) {
            g[static_cast<std::size_t>(2 * (k - 1))] = std::sin(k * pt.angle_rad);
            g[static_cast<std::size_t>(2 * (k - 1) + 1)] = std::cos(k * pt.angle_rad);
        }
        for (int a = 0; a < nh; ++a)
            for (int c = 0; c < nh; ++c)
                var += g[static_cast<std::size_t>(a)] * cov(a, c) * g[static_cast<std::size_t>(c)];
        pt.sigma_rad = std::sqrt(std::max(var, 0.0));
        pt.count = static_cast<int>(cnt[static_cast<std::size_t>(b)]);
        if (pt.count > 0) {
            pt.observed_rad = obsSum[static_cast<std::size_t>(b)] / pt.count;
            pt.residual_rad = resSum[static_cast<std::size_t>(b)] / pt.count;
            res2 += pt.residual_rad * pt.residual_rad;
            ++filled;
        } else {
            pt.observed_rad = pt.residual_rad = std::numeric_limits<double>::quiet_NaN();
        }
        fit.curve.push_back(pt);
    }
    fit.residualRms_rad = filled ? std::sqrt(res2 / filled) : 0.0;

    if (std::abs(fit.earthRateRatio - 1.0) > 0.1)
        fit.warnings.push_back(
            fmt("the Earth-rate ratio is %.3f (expected 1): check the latitude, tilt and scale factor",
                fit.earthRateRatio));
    if (o.maxBiasWarning_rad > 0) {
        const double bias = fit.firstHarmonicBiasSigma(data.site().latitude_rad, in.tilt_rad, medianRate[0]);
        if (bias > o.maxBiasWarning_rad)
            fit.warnings.push_back(
                fmt("the first harmonic is uncertain by %.1f\" of azimuth bias (1 sigma) against the %.1f\" asked for: "
                    "calibrate longer",
                    bias * kRadToArcsec, o.maxBiasWarning_rad * kRadToArcsec));
    }
    fit.valid = true;
    return fit;
}

Calibration calibrationFromFit(const CalibrationFit& fit, const std::string& turntable, const std::string& date,
                               const std::vector<std::string>& sources) {
    Calibration cal;
    cal.turntable = turntable;
    cal.date = date;
    cal.series = fit.series;
    cal.extraJson = "{}";
    for (const FittedHarmonic& h : fit.harmonics) cal.sigmas.push_back({h.k, h.sigmaSin, h.sigmaCos});
    CalibrationProcedure p;
    p.method = "gyro-reversal";
    p.order = fit.order;
    p.tableRate_rad_s = 0.5 * (std::abs(fit.positive.rate_rad_s) + std::abs(fit.negative.rate_rad_s));
    p.latitude_rad = fit.site.latitude_rad;
    p.tilt_rad = fit.instrument.tilt_rad;
    p.sampleRate_hz = fit.instrument.sample_rate_hz;
    p.turnsPositive = fit.positive.turns;
    p.turnsNegative = fit.negative.turns;
    p.durationPositive_s = fit.positive.duration_s;
    p.durationNegative_s = fit.negative.duration_s;
    p.arw_rad_sqrt_s = fit.arw_rad_sqrt_s;
    p.earthRateRatio = fit.earthRateRatio;
    p.firstHarmonicBiasSigma_rad =
        fit.firstHarmonicBiasSigma(fit.site.latitude_rad, fit.instrument.tilt_rad, p.tableRate_rad_s);
    cal.procedure = p;
    cal.sourceSessions = sources;
    return cal;
}

double recommendedDurationPerDirection(double arw, double latitude, double tilt, double rate, double targetBias) {
    const double turn = kTwoPi / std::abs(rate);
    if (!(targetBias > 0) || !(arw > 0)) return turn;
    // The first-harmonic uncertainty leaves exactly the Cramer-Rao sigma of a session as long
    // as both runs together (docs/calibration.md): split that time between the directions.
    const double total = durationForSigma(arw, latitude, tilt, targetBias);
    return std::max(1.0, std::ceil(0.5 * total / turn - 1e-9)) * turn;
}

CalibrationComparison compareCalibrations(const HarmonicSeries& newer, const HarmonicSeries& older, double latitude,
                                          double tilt, double omega, int points) {
    CalibrationComparison c;
    std::vector<Harmonic> diff = newer.harmonics();
    for (const Harmonic& h : older.harmonics()) diff.push_back({h.k, -h.sin, -h.cos});
    // Merge equal orders (HarmonicSeries sums duplicates for evaluation; keep the list tidy).
    std::sort(diff.begin(), diff.end(), [](const Harmonic& a, const Harmonic& b) { return a.k < b.k; });
    std::vector<Harmonic> merged;
    for (const Harmonic& h : diff) {
        if (!merged.empty() && merged.back().k == h.k) {
            merged.back().sin += h.sin;
            merged.back().cos += h.cos;
        } else {
            merged.push_back(h);
        }
    }
    // a0 is left out: an in-situ fit cannot see it, so it would only show up as a constant.
    const HarmonicSeries d(0.0, merged);
    const int n = std::max(points, 8);
    double sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
        const double a = kTwoPi * i / n;
        const double v = d(a);
        c.angle_rad.push_back(a);
        c.difference_rad.push_back(v);
        sum2 += v * v;
        c.maxDifference_rad = std::max(c.maxDifference_rad, std::abs(v));
    }
    c.rmsDifference_rad = std::sqrt(sum2 / n);
    c.oldMaxBias_rad = predictedMaxBias(older, latitude, tilt, omega);
    c.newMaxBias_rad = predictedMaxBias(newer, latitude, tilt, omega);
    c.maxBiasChange_rad = predictedMaxBias(d, latitude, tilt, omega);
    return c;
}

}  // namespace nf
