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
// (Bartlett) weightings of the residuals over two adjacent blocks of ~1 s, over four and over
// eight: of a white reading error of level S only S*sum(dg^2) ~ S*2/n survives, of one whose
// running sum is bounded (a coarse encoder's rounding) R*sum(d2g^2) ~ R*6/n^2, against
// N^2*sum(g^2*dt) of the white rate noise. The three widths give N^2, S and R (see
// noiseLevels()); Cov(X) = N^2*(H'WH)^-1 plus the reading errors' share
// (H'WH)^-1*B*(H'WH)^-1 (B: the tapered ends and the regressors' change between samples),
// sigma_phi by linearising atan2.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include <Eigen/Core>

#include "core/estimator_detail.h"
#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/sample.h"

namespace nf {

struct EstimatorOptions {
    bool biasTerm = true;         ///< unknown constant column (gyro bias, scale-factor, tilt errors)
    bool driftTerm = false;       ///< linear bias drift column
    bool wholeTurns = false;      ///< keep only whole turns of each direction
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

struct DirectionFit {
    bool valid = false;
    std::string problem;          ///< why not valid
    double azimuth_rad = 0.0;     ///< phi in [0, 2pi)
    double sigma_rad = 0.0;       ///< 1 sigma of phi
    double earthRateRatio = 0.0;  ///< |X| / (w_ie cos L cos theta)
    double bias_rad_s = 0.0;      ///< fitted constant (gyro bias + scale/tilt effects)
    double drift_rad_s2 = 0.0;
    double samples = 0.0;  ///< increments used
    double duration_s = 0.0;
    double turns = 0.0;
    double residualRms_rad = 0.0;      ///< raw per-increment residual RMS (quantisation dominated)
    double noiseArw_rad_sqrt_s = 0.0;  ///< white-noise level used for sigma
    double encoderNoise_rad = 0.0;     ///< measured white reading noise of the table angle, 1 sigma
    enum class NoiseSource { Residuals, Instrument, Bound } noiseSource = NoiseSource::Residuals;
    Eigen::Vector2d x = Eigen::Vector2d::Zero();    ///< fitted Earth-rate vector (X0, X1), rad/s
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();  ///< covariance of (X0, X1), rad^2/s^2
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
    double encoderNoise_rad = 0.0;         ///< measured white reading noise of the table angle, 1 sigma
    bool reversal = false;                 ///< both directions used, mean taken
    DirectionFit positive, negative;       ///< per direction (invalid when absent)
    std::uint64_t excludedIncrements = 0;  ///< in the dead band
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
    /// result(), mergeLater() and flush() take the buffered ones into account. They are
    /// buffered as the columns the batch stages read, so that flush() need not copy them again.
    static constexpr std::size_t kPending = 1024;
    void add(const Epoch& epoch) {
        const std::size_t k = ++pendingCount_;  // entry 0 is left for the epoch before
        pending_.time[k] = epoch.time_s;
        pending_.angle[k] = epoch.angle_rad;
        pending_.pulseAngle[k] = static_cast<double>(epoch.pulses) * instrument_.scale_factor_rad;
        pending_.restart[k] = epoch.restart;
        if (k == kPending) flush();
    }
    void add(std::span<const Epoch> epochs);  ///< same result as one add() per epoch
    void flush();                             ///< process buffered epochs now

    /// Append the sums of an estimator that consumed the epochs that follow this one's
    /// (parallel chunks of one file). Both must share reference angle and time origin.
    void mergeLater(const Estimator& later);

    FindResult result() const;
    std::uint64_t epochs() const { return epochs_ + pendingCount_; }
    std::uint64_t excluded() const { return excluded_; }

private:
    using BlockState = detail::BlockState;
    using BlockForm = detail::BlockForm;
    using DirectionSums = detail::DirectionSums;
    using IncrementBatch = detail::IncrementBatch;
    void process(std::span<const Epoch> epochs);
    /// One batch of n epochs as columns of n + 1 entries, the epochs at 1..n: entry 0 of time
    /// and angle is overwritten with the epoch before the batch.
    void processBatch(double* time, double* angle, const double* pulseAngle, const bool* restart, std::size_t n);
    /// The increments of a batch epoch by epoch (restarts, stalled time, wrapped angles);
    /// `restart` holds the epochs' flags at 1..n like the columns of `e`.
    void buildIncrements(const detail::EpochArrays& e, const bool* restart, IncrementBatch& inc);
    /// The increments of a batch without a restart (the vectorised common case); false, and
    /// nothing changed, when one of them is not clean (buildIncrements() handles those).
    bool cleanIncrements(const detail::EpochArrays& e, IncrementBatch& inc);
    void accumulate(const IncrementBatch& inc);
    void addBlock(BlockState& block, DirectionSums& sums);
    BlockForm formOf(const BlockState& block) const;
    /// Block f closes the windows that end on it: those at least minWidth blocks wide.
    void addForm(const BlockForm& f, DirectionSums& sums, int minWidth);
    void joinSeam(Estimator& later);
    void closeBlocks();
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
    static constexpr std::size_t kRecent = detail::kWidestTriangle - 1;
    std::array<BlockForm, kRecent> recent_{};  // the blocks just before, oldest first, unbroken
    int recentCount_ = 0;
    // The start of this estimator's data, for joining it to an earlier chunk: its first noise
    // block (raw, as closed) and up to kRecent complete blocks after it, while unbroken.
    bool headOpen_ = true, haveFirstBlock_ = false;
    BlockState firstBlock_;
    int firstBlockDirection_ = 0;
    std::array<BlockForm, kRecent> head_{};
    int headCount_ = 0;
    int blockDirection_ = 0;
    int taper_ = 0;
    int minTaper_ = 0;  // the boundary taper without reading noise beyond pulse quantisation
    static constexpr int kLongestTaperFactor = 20;
    detail::ClassifierState classifier_;
    static constexpr int kRateWarmup = 1000;  // samples after which the smoothing weights rule
    // Previous epoch.
    bool havePrev_ = false;
    double prevAngle_ = 0.0, prevTime_ = 0.0, prevCos_ = 1.0, prevSin_ = 0.0, prevF_ = 0.0;
    bool referenceSet_ = false, originSet_ = false;
    double reference_ = 0.0, origin_ = 0.0;
    std::uint64_t epochs_ = 0, excluded_ = 0;
    struct PendingEpochs {
        double time[kPending + 1], angle[kPending + 1], pulseAngle[kPending + 1];
        bool restart[kPending + 1];
    };
    PendingEpochs pending_{};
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
