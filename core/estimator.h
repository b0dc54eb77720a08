// The north-finding estimator (docs/design.md §2): weighted least squares of the
// pre-processed gyro increments on the encoder angle, in batch and streaming form.
//
// Per increment i (epochs i-1 -> i, measured angles a0, a1, optionally compensated
// a = a' - f(a')):
//   Y_i  = pulses_i*Q - (a1 - a0)*sin(theta) - w_ie*sin(L)*sin(theta)*dt_i
//   Y_i  = X0*dt*c_i + X1*dt*s_i + b*dt + d*dt*tau_i + noise
//   c_i  = (sin a1 - sin a0)/(a1 - a0) = sinc(da/2)*cos(eta),  s_i = (cos a1 - cos a0)/(a1 - a0)
//        = -sinc(da/2)*sin(eta)
// so (X0, X1) = W*(cos phi, sin phi), W = w_ie*cos(L)*cos(theta)*ratio: the length of X over
// its expected value is the Earth-rate check, phi = atan2(X1, X0). Rows are weighted by
// 1/dt (angle random walk has variance N^2*dt), so an increment spanning lost frames gets
// its proper weight. The normal equations are plain sums: streaming accumulation is O(1)
// per sample, chunks of a file can be accumulated in parallel and added, and the batch
// estimate is the streaming estimate over the whole span.
//
// Uncertainty. At 1 kHz the residuals are dominated by reading errors of the two cumulative
// angles (pulse quantisation, encoder noise and resolution): differenced noise whose sum over
// any span telescopes to its two ends, so it barely affects phi, yet it inflates the raw
// residual variance ~1000-fold. The white-noise level is therefore measured on triangular
// (Bartlett) weightings of the residuals over two adjacent blocks of ~1 s, and over four:
// of a reading error of level S only S*sum(dg^2) ~ S*2/n survives, against N^2*sum(g^2*dt)
// of the white rate noise. The two widths give N^2 and S (see solve()); Cov(X) =
// N^2*(H'WH)^-1 plus the reading errors' share S*(H'WH)^-1*B*(H'WH)^-1 (B: the tapered ends
// and the regressors' change between samples), sigma_phi by linearising atan2.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/sample.h"

namespace nf {

struct EstimatorOptions {
    bool biasTerm = true;     ///< unknown constant column (gyro bias, scale-factor, tilt errors)
    bool driftTerm = false;   ///< linear bias drift column
    bool wholeTurns = false;  ///< keep only whole turns of each direction
    HarmonicSeries compensation;  ///< encoder error to remove (empty: none)
    /// Increments slower than this are left out (table stopped, or turning round).
    double deadBandRate_rad_s = 0.5 * std::numbers::pi / 180.0;
    /// Noise block length in samples at the nominal sample rate; 0 = about one second.
    /// (Blocks are laid out in time from the time origin, so parallel chunks of one file
    /// share them.) A tenth of it is the shortest boundary taper; the taper grows with the
    /// measured reading noise up to twice the block length.
    int noiseBlockSamples = 0;
    /// Leave out increments while the table accelerates (spin-up, reversal): there a
    /// gyro/encoder latency or an encoder lag is not a steady bias and would not cancel.
    bool excludeAcceleration = true;
    /// ARW to fall back on when the residuals cannot resolve the white noise (rad/sqrt(s));
    /// 0 = use the conservative bound from the long blocks instead.
    double fallbackArw_rad_sqrt_s = 0.0;
};

/// Additive least-squares sums of one direction of rotation. Columns: c, s, bias, drift.
struct NormalSums {
    std::array<double, 10> hh{};  ///< upper triangle of sum dt*u*u' (row-major 00,01,02,03,11,...)
    std::array<double, 4> hy{};   ///< sum u*Y
    double yy = 0.0;              ///< sum Y^2/dt
    double count = 0.0;           ///< increments
    double time = 0.0;            ///< sum dt
    double angle = 0.0;           ///< sum |da|
    NormalSums& operator+=(const NormalSums& o);
    NormalSums& operator-=(const NormalSums& o);
};

/// Statistics of weighted residual sums d = z - G'X, one per window of adjacent blocks (not
/// tapered; used for the noise level only).
struct NoiseSums {
    std::array<double, 10> gg{};  ///< sum over windows of G*G'
    std::array<double, 4> gy{};   ///< sum G*z
    double yy = 0.0;              ///< sum z^2
    double time = 0.0;            ///< sum of sum(g^2*dt): what white rate noise N^2 contributes
    double white = 0.0;           ///< sum of sum((g_i - g_i+1)^2): what a white reading error contributes
    double blocks = 0.0;          ///< windows
    NoiseSums& operator+=(const NoiseSums& o);
};

/// One increment's regressors, kept near the ends of the data for the boundary taper.
struct RawIncrement {
    double c = 0.0, s = 0.0, tau = 0.0;  ///< regressors u0, u1, u3 (u2 = 1)
    double y = 0.0, dt = 0.0;
};

/// Everything accumulated for one direction (+1: encoder-increasing rotation, -1: reverse).
///
/// Boundary taper. A cumulative counter is read to within one pulse, and that reading error
/// telescopes through the increments into the two ends of the data: Q*(v_0*H_0 - v_n*H_n).
/// Unweighted, that costs up to ~2Q/(W*T) of azimuth (15-30" for 10 minutes at 1 kHz with
/// Q = 0.466"). Weights that ramp linearly from 0 to 1 over the first and the last
/// `taperLength` increments turn the end terms into a sum of small differences, shrinking
/// them ~sqrt(12*taperLength)-fold. The weights are applied at solve time from the
/// increments kept at the ends, so accumulation stays O(1) and additive.
struct DirectionSums {
    int taperLength = 0;         ///< longest taper (edge buffer length); 0: no taper
    int ringCapacity = 0;        ///< taperLength plus the acceleration guard
    std::vector<RawIncrement> lead;        ///< first taperLength increments
    std::vector<RawIncrement> leadCross;   ///< taperLength increments after the first crossing
    std::vector<RawIncrement> trailCross;  ///< taperLength increments up to the last crossing
    std::vector<RawIncrement> ring;        ///< the last ringCapacity increments (circular)
    std::size_t ringNext = 0;
    std::vector<RawIncrement> trail() const;  ///< the ring, oldest first
    void pushIncrements(const struct IncrementBatch& inc, std::size_t from, std::size_t to);
    /// Take the newest n increments back out of the total (at most the ring's length);
    /// returns how many were taken.
    std::size_t retract(std::size_t n);

    NormalSums total;
    NormalSums atFirstCrossing;  ///< prefix sums when the reference angle was first crossed
    NormalSums atLastCrossing;
    bool crossed = false;
    NoiseSums pairs, quads;  ///< triangles over two and over four adjacent blocks
    /// Second differences of the measured angle (sum of squares, count): the reading noise of
    /// the encoder. The table moves smoothly, so its own second difference over one sample
    /// is far below an arcsecond; what is left is sigma_e^2*(1 + 4 + 1) of white readings.
    double angleSecondDiffSq = 0.0, angleSecondDiffs = 0.0;
    void mergeLater(const DirectionSums& later);  ///< append a later chunk's sums
    NormalSums window(bool wholeTurns) const;     ///< untapered sums of the window
    /// The window with ramps of `taper` increments at its ends (at most taperLength).
    NormalSums taperedWindow(bool wholeTurns, std::size_t taper, std::size_t* used = nullptr) const;
};

/// Increments of one batch of epochs, as arrays (the estimator's working set).
struct IncrementBatch {
    static constexpr std::size_t kCapacity = 256;
    double c[kCapacity], s[kCapacity], tau[kCapacity], y[kCapacity], dt[kCapacity];
    double absAlpha[kCapacity], measured[kCapacity], time[kCapacity];
    std::size_t n = 0;
};

/// Sums of a run of increments (hh, hy as in NormalSums).
struct SegmentSums {
    double hh[10];
    double hy[4];
    double yy;
    double angle;
};

struct DirectionFit {
    bool valid = false;
    std::string problem;           ///< why not valid
    double azimuth_rad = 0.0;      ///< phi in [0, 2pi)
    double sigma_rad = 0.0;        ///< 1 sigma of phi
    double earthRateRatio = 0.0;   ///< |X| / (w_ie cos L cos theta)
    double bias_rad_s = 0.0;       ///< fitted constant (gyro bias + scale/tilt effects)
    double drift_rad_s2 = 0.0;
    double samples = 0.0;          ///< increments used
    double duration_s = 0.0;
    double turns = 0.0;
    double residualRms_rad = 0.0;  ///< raw per-increment residual RMS (quantisation dominated)
    double noiseArw_rad_sqrt_s = 0.0;  ///< white-noise level used for sigma
    double encoderNoise_rad = 0.0;     ///< measured white reading noise of the table angle, 1 sigma
    enum class NoiseSource { Residuals, Instrument, Bound } noiseSource = NoiseSource::Residuals;
    double x[2] = {0, 0};                 ///< fitted Earth-rate vector (X0, X1), rad/s
    double cov[2][2] = {{0, 0}, {0, 0}};  ///< covariance of (X0, X1), rad^2/s^2
};

struct FindResult {
    bool valid = false;
    std::string problem;
    double azimuth_rad = 0.0;
    double sigma_rad = 0.0;
    double earthRateRatio = 0.0;
    double samples = 0.0;
    double turns = 0.0;
    double residualRms_rad = 0.0;
    double noiseArw_rad_sqrt_s = 0.0;
    double encoderNoise_rad = 0.0;   ///< measured white reading noise of the table angle, 1 sigma
    bool reversal = false;           ///< both directions used, mean taken
    DirectionFit positive, negative; ///< per direction (invalid when absent)
    std::uint64_t excludedIncrements = 0;  ///< in the dead band
};

/// Statistics of one finished noise block, as affine functions of X (residual = y - h'X):
/// its plain sum and its sum weighted by the position p in [0, 1] through the block.
struct BlockForm {
    double sy = 0.0, ry = 0.0;
    std::array<double, 4> sh{}, rh{};
    double time = 0.0, count = 0.0;
};

/// The streaming estimator. add() costs O(1) per epoch; result() can be called at any time.
class Estimator {
public:
    Estimator(const Site& site, const Instrument& instrument, const EstimatorOptions& options);

    /// Reference angle whose crossings delimit whole turns; default: the first epoch's angle.
    void setReferenceAngle(double rad);
    /// Time origin of the drift column; default: the first epoch's time.
    void setTimeOrigin(double seconds);

    /// O(1) per epoch. Single epochs are buffered (up to kPending) and processed as a batch,
    /// since setting up the vectorised stages costs more than the work for one sample;
    /// result(), mergeLater() and flush() take the buffered ones into account.
    static constexpr std::size_t kPending = 256;
    void add(const Epoch& epoch) {
        pending_[pendingCount_++] = epoch;
        if (pendingCount_ == kPending) flush();
    }
    void add(std::span<const Epoch> epochs);  ///< same result as one add() per epoch
    void flush();  ///< process buffered epochs now (sums() then includes them)

    /// Append the sums of an estimator that consumed the epochs that follow this one's
    /// (parallel chunks of one file). Both must share reference angle and time origin.
    void mergeLater(const Estimator& later);

    FindResult result() const;
    const DirectionSums& sums(int direction) const { return direction > 0 ? pos_ : neg_; }
    std::uint64_t epochs() const { return epochs_ + pendingCount_; }
    std::uint64_t excluded() const { return excluded_; }

private:
    struct BlockState {
        std::array<double, 4> h{}, ht{};  // sum dt*u, sum dt*u*tau
        double y = 0.0, yt = 0.0, t = 0.0;  // sum Y, sum Y*tau, sum dt
        double start = 0.0;   // start of its first increment
        int n = 0;
        double length = 0.0;   // nominal duration, s
        double end = 0.0;        // end of the current block: boundary(k + 1)
    };
    void process(std::span<const Epoch> epochs);
    void buildIncrements(const Epoch* e, const double* c, const double* s, const double* f, std::size_t n,
                         IncrementBatch& inc);
    void accumulate(const IncrementBatch& inc);
    void addBlock(BlockState& block, DirectionSums& sums);
    BlockForm formOf(const BlockState& block) const;
    void addForm(const BlockForm& f, DirectionSums& sums, bool pairs);
    void joinSeam(Estimator& later);
    void closeBlocks();
    void updateTurnBounds();
    double boundary(const BlockState& b, std::int64_t k) const;
    void moveBlockTo(BlockState& b, double t);
    DirectionFit solve(const DirectionSums& d) const;
    std::size_t taperFor(double encoderNoise_rad) const;

    Instrument instrument_;
    EstimatorOptions options_;
    bool compensating_ = false;
    double sinTheta_, verticalEarth_, horizontalScale_;
    DirectionSums pos_, neg_;
    BlockState block_;
    std::array<BlockForm, 3> recent_{};  // the blocks just before, oldest first, unbroken
    int recentCount_ = 0;
    // The start of this estimator's data, for joining it to an earlier chunk: its first noise
    // block (raw, as closed) and up to three complete blocks after it, while unbroken.
    bool headOpen_ = true, haveFirstBlock_ = false;
    BlockState firstBlock_;
    int firstBlockDirection_ = 0;
    std::array<BlockForm, 3> head_{};
    int headCount_ = 0;
    int blockDirection_ = 0;
    int taper_ = 0;
    int minTaper_ = 0;  // the boundary taper without reading noise beyond pulse quantisation
    static constexpr int kLongestTaperFactor = 20;
    double fastRate_ = 0.0, slowRate_ = 0.0;  // smoothed table rate, for the acceleration test
    bool accelerating_ = false;
    int lastDirection_ = 0;
    // The last kept increment (for the angle's second difference) and a running mean of the
    // squared second differences (the acceleration test's noise floor).
    double lastKeptMeasured_ = 0.0, lastKeptDt_ = 0.0;
    double secondDiffVar_ = 0.0;
    static constexpr int kRateWarmup = 1000;  // samples after which the smoothing weights rule
    int rateSamples_ = 0, secondDiffSamples_ = 0;
    // Previous epoch.
    bool havePrev_ = false;
    double prevAngle_ = 0.0, prevTime_ = 0.0, prevCos_ = 1.0, prevSin_ = 0.0, prevF_ = 0.0;
    double turnAngle_ = 0.0;  // unwrapped measured angle relative to the reference
    double turnBelow_ = 0.0, turnAbove_ = 0.0;  // multiples of 2pi bracketing turnAngle_
    bool referenceSet_ = false, originSet_ = false;
    double reference_ = 0.0, origin_ = 0.0;
    std::uint64_t epochs_ = 0, excluded_ = 0;
    std::array<Epoch, kPending> pending_{};
    std::size_t pendingCount_ = 0;
};

/// The boundary taper, in increments, for reading errors of the angle: the shortest ramp
/// (sized for pulse quantisation, Q^2/12 per reading) lengthened in proportion to the ends'
/// error when the encoder adds (sin(theta)*sigma_e)^2, up to `longest`.
double boundaryTaperIncrements(double shortest, double longest, double scaleFactor_rad, double tilt_rad,
                               double encoderNoise_rad);

/// Batch form: the estimate over a whole span (equal to streaming over the same epochs).
FindResult estimate(std::span<const Epoch> epochs, const Site& site, const Instrument& instrument,
                    const EstimatorOptions& options);

}  // namespace nf
