// Detects an uncalibrated turntable from the data themselves. An encoder periodic error f(a)
// enters every increment as -sin(theta)*(f(a_1) - f(a_0)), so the residual summed over a block
// of increments holds -sin(theta)*[f(a_end) - f(a_start)]. Its first harmonic is
// indistinguishable from the Earth signal in one direction, but harmonics k >= 2 are not:
// they are structure at k times the table rate. This test fits, per block (about 1 s),
//   rho_b = sum Y_i = [bias, X0, X1 per direction] (the estimator's columns)
//         + sum_{k=2..K} S_k*(sin k*a_end - sin k*a_start) + C_k*(cos k*a_end - cos k*a_start)
// (X0, X1 columns from the block's end angles: exact at a steady rate, as within a block)
// by least squares and asks whether the harmonic coefficients differ from zero: the Wald
// statistic b_h' V_hh^-1 b_h / s^2 against the chi-square quantile of 2(K-1) degrees of
// freedom at the stated false-alarm rate, s^2 from the fit's own residuals. (The quantisation
// part of the block noise is differenced, so its effect on smooth regressors is smaller than
// s^2 assumes: the test is conservative.) Angles are compensated as the estimator's are, so a
// correct calibration leaves nothing to find.
#pragma once

#include <array>
#include <span>

#include <Eigen/Dense>

#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/sample.h"

namespace nf {

struct TurntableHarmonicsVerdict {
    bool tested = false;       ///< enough blocks for the test
    bool significant = false;  ///< harmonics k >= 2 detected: an uncalibrated turntable
    double statistic = 0.0;    ///< Wald chi-square of the harmonic coefficients
    double threshold = 0.0;    ///< chi-square quantile at the false-alarm rate
    double falseAlarm = 0.0;
    int strongestOrder = 0;               ///< k of the largest fitted harmonic
    double strongestAmplitude_rad = 0.0;  ///< its amplitude in the encoder error f
    double blocks = 0.0;
};

class TurntableHarmonicsTest {
public:
    static constexpr int kMaxOrder = 6;
    static constexpr double kFalseAlarm = 1e-3;

    /// compensation: the series the estimator removes (empty: none).
    TurntableHarmonicsTest(const Instrument& instrument, const Site& site, const HarmonicSeries& compensation,
                           double blockSeconds = 1.0);
    void add(std::span<const Epoch> epochs);
    /// Append a later chunk's sums (parallel chunks of one file; blocks do not span chunks).
    void mergeLater(const TurntableHarmonicsTest& later);
    TurntableHarmonicsVerdict result(double falseAlarm = kFalseAlarm) const;

private:
    static constexpr int kColumns = 6 + 2 * (kMaxOrder - 1);
    using Vector = Eigen::Matrix<double, kColumns, 1>;
    using Matrix = Eigen::Matrix<double, kColumns, kColumns>;
    void closeBlock();

    Instrument instrument_;
    HarmonicSeries compensation_;
    double sinTheta_, verticalEarth_, deadBand_;
    int blockIncrements_;
    Matrix xx_ = Matrix::Zero();
    Vector xy_ = Vector::Zero();
    double yy_ = 0.0, blocks_ = 0.0;
    // The block being summed. Everything telescopes over a block at a steady rate, so only its
    // end angles need trig (and the compensation): per epoch it costs a few additions.
    bool havePrev_ = false;
    double prevMeasured_ = 0.0, prevTime_ = 0.0;
    int direction_ = 0, count_ = 0;
    double startMeasured_ = 0.0, span_ = 0.0;  // unwrapped measured angle at the start, and since
    double pulses_ = 0.0, t_ = 0.0;
};

/// The chi-square quantile with `dof` degrees of freedom exceeded with probability p
/// (Wilson-Hilferty; within 1 % for dof >= 4 and p >= 1e-6).
double chiSquareQuantile(int dof, double p);

}  // namespace nf
