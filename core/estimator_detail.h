// The estimator's working state (core/estimator.h): the additive least-squares sums, the
// increments kept for the boundary taper, and the batches the hot loops run over. Internal to
// the estimator; nothing outside core/estimator.cpp should need these.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace nf::detail {

/// Columns of the regression, u = (c, s, 1, tau): the Earth-rate pair, the bias, the drift.
enum Column : std::size_t { kCos = 0, kSin = 1, kBias = 2, kDrift = 3 };
inline constexpr std::size_t kColumns = 4;

/// A symmetric 4x4 matrix over the columns, as its upper triangle packed row by row
/// (00, 01, 02, 03, 11, 12, 13, 22, 23, 33): what the hot loops accumulate.
using PackedMatrix = std::array<double, kColumns*(kColumns + 1) / 2>;

/// Where entry (i, j) of a PackedMatrix is stored.
constexpr std::size_t packedIndex(std::size_t i, std::size_t j) {
    return i > j ? packedIndex(j, i) : i * (2 * kColumns - i - 1) / 2 + j;
}
static_assert(packedIndex(kCos, kCos) == 0 && packedIndex(kSin, kSin) == 4 && packedIndex(kBias, kBias) == 7 &&
              packedIndex(kDrift, kDrift) == 9 && packedIndex(kDrift, kBias) == 8);

/// Additive least-squares sums of one direction of rotation.
struct NormalSums {
    PackedMatrix hh{};                  ///< sum dt*u*u'
    std::array<double, kColumns> hy{};  ///< sum u*Y
    double yy = 0.0;                    ///< sum Y^2/dt
    double count = 0.0;                 ///< increments
    double time = 0.0;                  ///< sum dt
    double angle = 0.0;                 ///< sum |da|
    NormalSums& operator+=(const NormalSums& o);
    NormalSums& operator-=(const NormalSums& o);
};

/// Statistics of weighted residual sums d = z - G'X, one per window of adjacent blocks (not
/// tapered; used for the noise level only).
struct NoiseSums {
    PackedMatrix gg{};                  ///< sum over windows of G*G'
    std::array<double, kColumns> gy{};  ///< sum G*z
    double yy = 0.0;                    ///< sum z^2
    double time = 0.0;                  ///< sum of sum(g^2*dt): what white rate noise N^2 contributes
    double white = 0.0;                 ///< sum of sum((g_i - g_i+1)^2): what a white reading error contributes
    /// sum of sum((g_i+1 - 2*g_i + g_i-1)^2): what a reading error contributes whose running sum
    /// is bounded (the quasi-periodic rounding of a coarse encoder, the difference of a white
    /// sequence): such an error reaches a window only through the kinks of its weights.
    double kink = 0.0;
    double blocks = 0.0;  ///< windows
    NoiseSums& operator+=(const NoiseSums& o);
};

/// The widths, in noise blocks, of the triangular windows whose mean squares give the noise
/// levels: three widths for three levels (white rate noise, white reading error, bounded
/// reading error).
inline constexpr std::array<int, 3> kTriangleWidths = {2, 4, 8};
inline constexpr int kWidestTriangle = kTriangleWidths.back();

/// One increment's regressors, kept near the ends of the data for the boundary taper.
struct RawIncrement {
    double c = 0.0, s = 0.0, tau = 0.0;  ///< regressors u[kCos], u[kSin], u[kDrift] (u[kBias] = 1)
    double y = 0.0, dt = 0.0;
};

/// An internal boundary of one direction's data: a gap or restart seam, a stretch left out
/// (dead band, acceleration), the other direction's data in between. The reading errors
/// telescope into it as into the two ends of the data, so it is tapered like them, at solve
/// time, from the increments kept on either side.
struct Seam {
    std::vector<RawIncrement> before;  ///< up to taperLength increments before it, oldest first
    std::vector<RawIncrement> after;   ///< up to taperLength increments after it
    double beforeRun = 0.0;            ///< increments of the unbroken run that ends at it
    double afterRun = -1.0;            ///< of the run that starts at it (-1: still running)
};

/// One end of an unbroken run as the fit weights it: its outermost increment and the sum of
/// the squared weight steps, 1/m for a ramp of m (1 untapered): its share of the reading errors.
struct TaperedEnd {
    RawIncrement edge;
    double weight = 1.0;
};

/// Increments of one batch of epochs, as arrays (the estimator's working set).
struct IncrementBatch {
    static constexpr std::size_t kCapacity = 256;
    double c[kCapacity], s[kCapacity], tau[kCapacity], y[kCapacity], dt[kCapacity];
    double absAlpha[kCapacity], measured[kCapacity], time[kCapacity];
    std::size_t n = 0;
};

/// The last `capacity` increments of one direction, circular. Every increment passes through
/// it, so it is kept as columns like the batch: a run is copied in as five contiguous
/// stretches rather than gathered into RawIncrements one by one.
class IncrementRing {
public:
    explicit IncrementRing(std::size_t capacity = 0) : capacity_(capacity) {}
    void push(const IncrementBatch& inc, std::size_t from, std::size_t to);
    std::vector<RawIncrement> inOrder() const;  ///< oldest first
    /// Hold these (oldest first, at most the capacity), laid out as while the ring first fills.
    void assign(const std::vector<RawIncrement>& increments);

private:
    enum Field : std::size_t { kC, kS, kTau, kY, kDt, kFields };
    std::size_t capacity_ = 0, size_ = 0;
    std::size_t next_ = 0;                  ///< where the next increment goes (the oldest, once full)
    std::vector<double> columns_[kFields];  ///< allocated on first use
};

/// One batch of n epochs as arrays of n + 1, entry 0 the epoch before the batch: time,
/// measured angle, pulses times the scale factor, and cos, sin of the angle with the encoder
/// error f removed.
struct EpochArrays {
    const double *time, *angle, *pulseAngle, *c, *s, *f;
    std::size_t n;
};

/// Everything accumulated for one direction (+1: encoder-increasing rotation, -1: reverse).
///
/// Boundary taper. A cumulative counter is read to within one pulse, and that reading error
/// telescopes through the increments into the two ends of the data: Q*(v_0*H_0 - v_n*H_n).
/// Unweighted, that costs up to ~2Q/(W*T) of azimuth (15-30" for 10 minutes at 1 kHz with
/// Q = 0.466"). Weights that ramp linearly from 0 to 1 over the first and the last
/// `taperLength` increments turn the end terms into a sum of small differences, shrinking
/// them ~sqrt(12*taperLength)-fold. The weights are applied at solve time from the
/// increments kept at the ends, so accumulation stays O(1) and additive. Every internal
/// boundary (a Seam) has two such ends, and is tapered the same way.
struct DirectionSums {
    int taperLength = 0;                   ///< longest taper (edge buffer length); 0: no taper
    int ringCapacity = 0;                  ///< taperLength plus the acceleration guard
    std::vector<RawIncrement> lead;        ///< first taperLength increments
    std::vector<RawIncrement> leadCross;   ///< taperLength increments after the first crossing
    std::vector<RawIncrement> trailCross;  ///< taperLength increments up to the last crossing
    IncrementRing ring;                    ///< the last ringCapacity increments
    /// Internal boundaries, oldest first. Past kMostSeams they are left untapered (each holds
    /// up to two edge buffers).
    std::vector<Seam> seams;
    static constexpr std::size_t kMostSeams = 256;
    bool open = false;        ///< the stream's last increment went to this direction, with no break since
    bool broken = false;      ///< a break has been seen
    bool cleanStart = false;  ///< the first increment came before any break (for joining chunks)
    double run = 0.0;         ///< increments of the current unbroken run
    std::size_t seamsAtFirstCrossing = 0, seamsAtLastCrossing = 0;
    void breakRun() {
        open = false;
        broken = true;
    }
    /// Called before each run of increments of this direction: after a break, the boundary
    /// becomes a seam.
    void startRun();
    std::vector<RawIncrement> trail() const;  ///< the ring, oldest first
    void pushIncrements(const IncrementBatch& inc, std::size_t from, std::size_t to);
    /// Take the newest n increments back out of the total (at most the ring's length);
    /// returns how many were taken.
    std::size_t retract(std::size_t n);

    NormalSums total;
    NormalSums atFirstCrossing;  ///< prefix sums when the reference angle was first crossed
    NormalSums atLastCrossing;
    bool crossed = false;
    /// Triangles over kTriangleWidths[f] adjacent blocks (two, four and eight).
    std::array<NoiseSums, 3> triangles;
    /// Second differences of the measured angle (sum of squares, count): the reading noise of
    /// the encoder. The table moves smoothly, so its own second difference over one sample
    /// is far below an arcsecond; what is left is sigma_e^2*(1 + 4 + 1) of white readings.
    double angleSecondDiffSq = 0.0, angleSecondDiffs = 0.0;
    void mergeLater(const DirectionSums& later);  ///< append a later chunk's sums
    NormalSums window(bool wholeTurns) const;     ///< untapered sums of the window
    /// The window with ramps of `taper` increments (at most taperLength) at its ends and on
    /// both sides of each seam inside it; `ends` receives every end as the fit weights it.
    NormalSums taperedWindow(bool wholeTurns, std::size_t taper, std::vector<TaperedEnd>* ends = nullptr) const;
};

/// Sums of a run of increments (hh, hy as in NormalSums).
struct SegmentSums {
    PackedMatrix hh;
    std::array<double, kColumns> hy;
    double yy;
    double angle;
};

/// Statistics of one finished noise block, as affine functions of X (residual = y - h'X):
/// its plain sum and its sum weighted by the position p in [0, 1] through the block.
struct BlockForm {
    double sy = 0.0, ry = 0.0;
    std::array<double, kColumns> sh{}, rh{};
    double time = 0.0, count = 0.0;
};

/// The noise block being filled.
struct BlockState {
    std::array<double, kColumns> h{}, ht{};  // sum dt*u, sum dt*u*tau
    double y = 0.0, yt = 0.0, t = 0.0;       // sum Y, sum Y*tau, sum dt
    double start = 0.0;                      // start of its first increment
    int n = 0;
    double length = 0.0;  // nominal duration, s
    double end = 0.0;     // end of the current block: boundary(k + 1)
};

/// What the classification of increments (direction, dead band, acceleration, turn
/// crossings) carries from one increment to the next.
struct ClassifierState {
    double turnAngle = 0.0;                   ///< unwrapped measured angle relative to the reference
    double turnBelow = 0.0, turnAbove = 0.0;  ///< multiples of 2pi bracketing turnAngle
    double fastRate = 0.0, slowRate = 0.0;    ///< smoothed table rate, for the acceleration test
    bool accelerating = false;
    int lastDirection = 0;
    /// The last kept increment (for the angle's second difference) and a running mean of the
    /// squared second differences (the acceleration test's noise floor).
    double lastKeptMeasured = 0.0, lastKeptDt = 0.0;
    double secondDiffVar = 0.0;
    int rateSamples = 0, secondDiffSamples = 0;  ///< counted up to the warm-up length
};

}  // namespace nf::detail
