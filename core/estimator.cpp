#include "core/estimator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/constants.h"
#include "core/fast_trig.h"
#include "core/reversal.h"

namespace nf {
namespace {

constexpr int kColumns = 4;           // c, s, bias, drift
constexpr double kDriftTimeScale = 1000.0;  // s; keeps the drift column O(1)
constexpr std::size_t kBatch = IncrementBatch::kCapacity;
// How far before the detected onset of a ramp increments are taken back: the smoothed rates
// part some tens of ms after the table starts to accelerate.
constexpr double kAccelerationGuard_s = 0.08;

inline int tri(int i, int j) {  // index into an upper-triangular 4x4 stored row-major
    if (i > j) std::swap(i, j);
    static constexpr int offset[4] = {0, 4, 7, 9};
    return offset[i] + (j - i);
}

inline void addOuter(std::array<double, 10>& m, const double* u, double w) {
    m[0] += w * u[0] * u[0]; m[1] += w * u[0] * u[1]; m[2] += w * u[0] * u[2]; m[3] += w * u[0] * u[3];
    m[4] += w * u[1] * u[1]; m[5] += w * u[1] * u[2]; m[6] += w * u[1] * u[3];
    m[7] += w * u[2] * u[2]; m[8] += w * u[2] * u[3];
    m[9] += w * u[3] * u[3];
}

// Append up to `cap` entries of `from` to `to`.
void fillUpTo(std::vector<RawIncrement>& to, const std::vector<RawIncrement>& from, std::size_t cap) {
    for (std::size_t i = 0; i < from.size() && to.size() < cap; ++i) to.push_back(from[i]);
}

// The last `cap` entries of a ++ b.
std::vector<RawIncrement> lastOf(const std::vector<RawIncrement>& a, const std::vector<RawIncrement>& b,
                                 std::size_t cap) {
    std::vector<RawIncrement> out;
    const std::size_t fromB = std::min(cap, b.size());
    const std::size_t fromA = std::min(cap - fromB, a.size());
    out.insert(out.end(), a.end() - static_cast<std::ptrdiff_t>(fromA), a.end());
    out.insert(out.end(), b.end() - static_cast<std::ptrdiff_t>(fromB), b.end());
    return out;
}

// Remove (1 - w) of each increment's contribution, w ramping over the m increments nearest
// the boundary; `fromEnd` counts the ramp from the last entry backwards.
void applyTaper(NormalSums& n, const std::vector<RawIncrement>& edge, std::size_t m, bool fromEnd) {
    const std::size_t count = std::min(m, edge.size());
    for (std::size_t k = 0; k < count; ++k) {
        const RawIncrement& r = fromEnd ? edge[edge.size() - 1 - k] : edge[k];
        const double keep = (static_cast<double>(k) + 0.5) / static_cast<double>(m);
        const double drop = 1.0 - keep;
        const double u[4] = {r.c, r.s, 1.0, r.tau};
        addOuter(n.hh, u, -drop * r.dt);
        for (int i = 0; i < 4; ++i) n.hy[static_cast<std::size_t>(i)] -= drop * u[i] * r.y;
        n.yy -= drop * r.y * r.y / r.dt;
    }
}

// cos/sin of alpha = alpha' - f from those of alpha': f is arcsec-small, so second order in
// f is exact to rounding, without another trig call.
inline void correctForError(double* c, double* s, const double* f, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double k = 1.0 - 0.5 * f[i] * f[i];
        const double ci = c[i] * k + s[i] * f[i];
        const double si = s[i] * k - c[i] * f[i];
        c[i] = ci;
        s[i] = si;
    }
}

// Sums of one run of increments of the same direction, in registers.
__attribute__((target_clones("arch=x86-64-v3", "default")))
void accumulateSegment(const IncrementBatch& inc, std::size_t from, std::size_t to, SegmentSums& out) {
    double h00 = 0, h01 = 0, h02 = 0, h03 = 0, h11 = 0, h12 = 0, h13 = 0, h22 = 0, h23 = 0, h33 = 0;
    double g0 = 0, g1 = 0, g2 = 0, g3 = 0, yy = 0, angle = 0;
#pragma omp simd reduction(+ : h00, h01, h02, h03, h11, h12, h13, h22, h23, h33, g0, g1, g2, g3, yy, angle)
    for (std::size_t i = from; i < to; ++i) {
        const double w = inc.dt[i], u0 = inc.c[i], u1 = inc.s[i], u3 = inc.tau[i], y = inc.y[i];
        const double wu0 = w * u0, wu1 = w * u1, wu3 = w * u3;
        h00 += wu0 * u0; h01 += wu0 * u1; h02 += wu0; h03 += wu0 * u3;
        h11 += wu1 * u1; h12 += wu1; h13 += wu1 * u3;
        h22 += w; h23 += wu3; h33 += wu3 * u3;
        g0 += u0 * y; g1 += u1 * y; g2 += y; g3 += u3 * y;
        yy += y * y / w;
        angle += inc.absAlpha[i];
    }
    out = {{h00, h01, h02, h03, h11, h12, h13, h22, h23, h33}, {g0, g1, g2, g3}, yy, angle};
}

// sin and cos of a batch of angles; a plain loop over arrays so that it vectorises, cloned
// for AVX2 machines at load time.
__attribute__((target_clones("arch=x86-64-v3", "default")))
void sinCosBatch(const double* x, double* s, double* c, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) sinCos(x[i], s[i], c[i]);
}

struct ActiveSet {
    int cols[kColumns];
    int k = 0;
};

ActiveSet activeColumns(const EstimatorOptions& o) {
    ActiveSet a;
    a.cols[a.k++] = 0;
    a.cols[a.k++] = 1;
    if (o.biasTerm) a.cols[a.k++] = 2;
    if (o.driftTerm) a.cols[a.k++] = 3;
    return a;
}

Eigen::MatrixXd symmetric(const std::array<double, 10>& m, const ActiveSet& a) {
    Eigen::MatrixXd out(a.k, a.k);
    for (int i = 0; i < a.k; ++i)
        for (int j = 0; j < a.k; ++j) out(i, j) = m[static_cast<std::size_t>(tri(a.cols[i], a.cols[j]))];
    return out;
}

Eigen::VectorXd vec(const std::array<double, 4>& v, const ActiveSet& a) {
    Eigen::VectorXd out(a.k);
    for (int i = 0; i < a.k; ++i) out(i) = v[static_cast<std::size_t>(a.cols[i])];
    return out;
}

// Mean squared block residual and mean block duration of one block family.
struct BlockMoments {
    double meanSquare = 0.0, meanTime = 0.0, blocks = 0.0;
};

BlockMoments blockMoments(const NoiseSums& n, const ActiveSet& a, const Eigen::VectorXd& x) {
    BlockMoments m;
    if (n.blocks <= 0) return m;
    const Eigen::MatrixXd g = symmetric(n.gg, a);
    const Eigen::VectorXd gy = vec(n.gy, a);
    const double sumSquares = n.yy - 2.0 * x.dot(gy) + x.dot(g * x);
    m.meanSquare = std::max(0.0, sumSquares) / n.blocks;
    m.meanTime = n.time / n.blocks;
    m.blocks = n.blocks;
    return m;
}

}  // namespace

NormalSums& NormalSums::operator+=(const NormalSums& o) {
    for (std::size_t i = 0; i < hh.size(); ++i) hh[i] += o.hh[i];
    for (std::size_t i = 0; i < hy.size(); ++i) hy[i] += o.hy[i];
    yy += o.yy; count += o.count; time += o.time; angle += o.angle;
    return *this;
}

NormalSums& NormalSums::operator-=(const NormalSums& o) {
    for (std::size_t i = 0; i < hh.size(); ++i) hh[i] -= o.hh[i];
    for (std::size_t i = 0; i < hy.size(); ++i) hy[i] -= o.hy[i];
    yy -= o.yy; count -= o.count; time -= o.time; angle -= o.angle;
    return *this;
}

NoiseSums& NoiseSums::operator+=(const NoiseSums& o) {
    for (std::size_t i = 0; i < gg.size(); ++i) gg[i] += o.gg[i];
    for (std::size_t i = 0; i < gy.size(); ++i) gy[i] += o.gy[i];
    yy += o.yy; time += o.time; blocks += o.blocks;
    return *this;
}

void DirectionSums::mergeLater(const DirectionSums& later) {
    const std::size_t cap = static_cast<std::size_t>(taperLength);
    // Boundary buffers: an edge buffer left short by the end of this chunk continues with
    // the first increments of the later one; a later buffer left short by the start of its
    // chunk continues backwards into this one's last increments.
    if (cap > 0) {
        const std::vector<RawIncrement> myTrail = trail();
        fillUpTo(lead, later.lead, cap);
        if (crossed) fillUpTo(leadCross, later.lead, cap);
        else if (later.crossed) leadCross = later.leadCross;
        if (later.crossed)
            trailCross = later.trailCross.size() < static_cast<std::size_t>(ringCapacity)
                             ? lastOf(myTrail, later.trailCross, static_cast<std::size_t>(ringCapacity))
                             : later.trailCross;
        const std::size_t ringCap = static_cast<std::size_t>(ringCapacity);
        ring = lastOf(myTrail, later.trail(), ringCap);
        ringNext = ring.size() % ringCap;
    }
    if (later.crossed) {
        if (!crossed) {
            atFirstCrossing = total;
            atFirstCrossing += later.atFirstCrossing;
            crossed = true;
        }
        atLastCrossing = total;
        atLastCrossing += later.atLastCrossing;
    }
    total += later.total;
    shortBlocks += later.shortBlocks;
    longBlocks += later.longBlocks;
}

std::size_t DirectionSums::retract(std::size_t n) {
    // The newest increments are the end of the ring; their contributions come off the total
    // (and off an edge buffer still being filled, which then holds the same increments). The
    // ring is laid out again in order and short, as while it first fills, so that the
    // trailing taper never sees an increment that was taken back.
    const std::size_t cap = static_cast<std::size_t>(taperLength);
    std::vector<RawIncrement> kept = trail();
    std::size_t done = 0;
    while (done < n && !kept.empty() && total.count > 0) {
        const RawIncrement r = kept.back();
        kept.pop_back();
        const double u[4] = {r.c, r.s, 1.0, r.tau};
        addOuter(total.hh, u, -r.dt);
        for (int i = 0; i < 4; ++i) total.hy[static_cast<std::size_t>(i)] -= u[i] * r.y;
        total.yy -= r.y * r.y / r.dt;
        total.count -= 1.0;
        total.time -= r.dt;
        // total.angle keeps them: |d alpha| is not stored, and the guard is < 0.005 turn.
        if (!lead.empty() && lead.size() < cap && static_cast<double>(lead.size()) > total.count) lead.pop_back();
        if (crossed && !leadCross.empty() && leadCross.size() < cap) leadCross.pop_back();
        ++done;
    }
    ring = std::move(kept);
    ringNext = ring.size() % std::max<std::size_t>(static_cast<std::size_t>(ringCapacity), 1);
    return done;
}

std::vector<RawIncrement> DirectionSums::trail() const {
    std::vector<RawIncrement> out;
    out.reserve(ring.size());
    const std::size_t cap = static_cast<std::size_t>(ringCapacity);
    if (ring.size() < cap) return ring;  // not wrapped yet: already oldest first
    for (std::size_t i = 0; i < ring.size(); ++i) out.push_back(ring[(ringNext + i) % ring.size()]);
    return out;
}

void DirectionSums::pushIncrements(const IncrementBatch& inc, std::size_t from, std::size_t to) {
    const std::size_t cap = static_cast<std::size_t>(taperLength);
    if (cap == 0 || from >= to) return;
    auto raw = [&](std::size_t k) { return RawIncrement{inc.c[k], inc.s[k], inc.tau[k], inc.y[k], inc.dt[k]}; };
    // The edge buffers fill once and are then left alone: test their size per run, not per
    // increment.
    for (std::size_t k = from; k < to && lead.size() < cap; ++k) lead.push_back(raw(k));
    if (crossed)
        for (std::size_t k = from; k < to && leadCross.size() < cap; ++k) leadCross.push_back(raw(k));
    // Only the last `ringCap` increments can stay in the ring.
    const std::size_t ringCap = static_cast<std::size_t>(ringCapacity);
    std::size_t k = to - std::min(to - from, ringCap);
    const bool filling = ring.size() < ringCap;
    for (; k < to && ring.size() < ringCap; ++k) ring.push_back(raw(k));
    if (ring.size() < ringCap) return;  // trail() reads a ring that is not yet full in order
    if (filling) ringNext = 0;          // just filled: the oldest entry is the first
    for (; k < to; ++k) {
        ring[ringNext] = raw(k);
        if (++ringNext == ringCap) ringNext = 0;  // no modulo: a division per sample is costly
    }
}

NormalSums DirectionSums::taperedWindow(bool wholeTurns) const {
    NormalSums w = window(wholeTurns);
    if (taperLength <= 0) return w;
    // Short data get a proportionally shorter ramp, leaving at least half untapered.
    const std::size_t m = std::min(static_cast<std::size_t>(taperLength), static_cast<std::size_t>(w.count / 4));
    if (m < 2) return w;
    const std::vector<RawIncrement> end = wholeTurns ? trailCross : trail();
    applyTaper(w, wholeTurns ? leadCross : lead, m, false);
    applyTaper(w, end, m, true);
    return w;
}

NormalSums DirectionSums::window(bool wholeTurns) const {
    if (!wholeTurns) return total;
    if (!crossed) return {};
    NormalSums w = atLastCrossing;
    w -= atFirstCrossing;
    return w;
}

Estimator::Estimator(const Site& site, const Instrument& instrument, const EstimatorOptions& options)
    : instrument_(instrument), options_(options) {
    sinTheta_ = std::sin(instrument.tilt_rad);
    verticalEarth_ = kEarthRate * std::sin(site.latitude_rad) * sinTheta_;
    horizontalScale_ = kEarthRate * std::cos(site.latitude_rad) * std::cos(instrument.tilt_rad);
    taper_ = options.noiseBlockSamples > 0 ? options.noiseBlockSamples
                                           : std::max(64, static_cast<int>(std::lround(instrument.sample_rate_hz)));
    longBlock_.length = taper_ / instrument.sample_rate_hz;
    shortBlock_.length = longBlock_.length / 8.0;
    options_.deadBandRate_rad_s = std::max(options_.deadBandRate_rad_s, 1e-6);
    compensating_ = !options_.compensation.empty();
    // The boundary taper: long enough to average the end terms of the pulse quantisation
    // down ~sqrt(12*n)-fold, short against a turn so that the window stays flat for the
    // encoder's harmonics (a ramp of length tau leaks them by ~tau/T; 0.1 s keeps that at a
    // few arcsec on a 3-minute reversal of the paper's eq. 12 turntable, where 1 s cost 40").
    pos_.taperLength = neg_.taperLength = std::max(16, taper_ / 10);
    // The ring also holds what an acceleration onset may take back, so that a full taper's
    // worth remains after a retraction.
    pos_.ringCapacity = neg_.ringCapacity =
        pos_.taperLength + static_cast<int>(std::ceil(kAccelerationGuard_s * instrument.sample_rate_hz)) + 1;
}

void Estimator::setReferenceAngle(double rad) {
    reference_ = rad;
    referenceSet_ = true;
}

void Estimator::setTimeOrigin(double seconds) {
    origin_ = seconds;
    originSet_ = true;
}

double Estimator::boundary(const BlockState& b, std::int64_t k) const {
    // Block k starts at origin + (k + jitter(k)) * length, jitter in [-1/4, 1/4): lengths
    // vary in [length/2, 3*length/2]. The telescoped quantisation term of a block depends on
    // its length through frac(samples * pulses-per-sample); varying the length averages it
    // to the same value in both families. A hash of k (not a running sequence) keeps the
    // layout the same however a file is cut into chunks.
    std::uint64_t h = static_cast<std::uint64_t>(k) * 0x9E3779B97F4A7C15ull + (b.length < longBlock_.length ? 1 : 2);
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 29;
    const double jitter = static_cast<double>(h >> 11) * 0x1.0p-53 * 0.5 - 0.25;
    return origin_ + (static_cast<double>(k) + jitter) * b.length;
}

void Estimator::moveBlockTo(BlockState& b, double t) {
    auto k = static_cast<std::int64_t>(std::floor((t - origin_) / b.length));
    while (boundary(b, k) > t) --k;
    while (boundary(b, k + 1) <= t) ++k;
    b.end = boundary(b, k + 1);
}

void Estimator::addBlock(BlockState& block, NoiseSums& sums) {
    addOuter(sums.gg, block.h.data(), 1.0);
    for (std::size_t i = 0; i < 4; ++i) sums.gy[i] += block.h[i] * block.y;
    sums.yy += block.y * block.y;
    sums.time += block.t;
    sums.blocks += 1.0;
    block.h = {};
    block.y = block.t = 0.0;
    block.n = 0;
}

void Estimator::closeBlocks() {
    if (blockDirection_ == 0) return;
    DirectionSums& d = blockDirection_ > 0 ? pos_ : neg_;
    if (shortBlock_.n > 0) addBlock(shortBlock_, d.shortBlocks);
    if (longBlock_.n > 0) addBlock(longBlock_, d.longBlocks);
    blockDirection_ = 0;
}

void Estimator::updateTurnBounds() {
    // Steps are below half a turn, so the bounds move by at most one turn per step.
    while (turnAngle_ > turnAbove_) turnAbove_ += kTwoPi;
    while (turnAngle_ <= turnAbove_ - kTwoPi) turnAbove_ -= kTwoPi;
    while (turnAngle_ < turnBelow_) turnBelow_ -= kTwoPi;
    while (turnAngle_ >= turnBelow_ + kTwoPi) turnBelow_ += kTwoPi;
}


// Stage 1 of add(): increments (regressors, pre-processed Y) of a batch of epochs whose
// cos/sin (compensated) and f are known.
void Estimator::buildIncrements(const Epoch* e, const double* c, const double* s, const double* f,
                                std::size_t n, IncrementBatch& inc) {
    inc.n = 0;
    for (std::size_t i = 0; i < n; ++i) {
        ++epochs_;
        if (!havePrev_ || e[i].restart) {
            if (!referenceSet_) setReferenceAngle(e[i].angle_rad);
            if (!originSet_) setTimeOrigin(e[i].time_s);
            if (havePrev_) {
                // After a restart only the absolute encoder angle carries over; the pending
                // increments are accumulated first so that no block spans the outage, and the
                // acceleration test starts afresh (the table may now turn the other way).
                accumulate(inc);
                inc.n = 0;
                closeBlocks();
                fastRate_ = slowRate_ = 0.0;
                accelerating_ = false;
                lastDirection_ = 0;
            }
            double rel = std::fmod(e[i].angle_rad - reference_, kTwoPi);
            if (rel < 0) rel += kTwoPi;
            turnAngle_ = rel;
            turnBelow_ = 0.0;                       // largest multiple of 2pi <= rel
            turnAbove_ = rel == 0.0 ? 0.0 : kTwoPi;  // smallest multiple of 2pi >= rel
            havePrev_ = true;
        } else {
            const double dt = e[i].time_s - prevTime_;
            double dMeasured = e[i].angle_rad - prevAngle_;
            // Wrapped angles (a CSV in [0, 360)) jump by a turn; unwrapped ones never do.
            // Branch rather than round every sample: rounding is a library call on
            // baseline x86-64.
            if (std::abs(dMeasured) > kPi) dMeasured = std::remainder(dMeasured, kTwoPi);
            if (dt > 0.0) {
                const std::size_t k = inc.n++;
                const double dAlpha = dMeasured - (f[i] - prevF_);
                const double inv = 1.0 / dAlpha;
                inc.c[k] = (s[i] - prevSin_) * inv;
                inc.s[k] = (c[i] - prevCos_) * inv;
                inc.tau[k] = (0.5 * (e[i].time_s + prevTime_) - origin_) * (1.0 / kDriftTimeScale);
                inc.y[k] = static_cast<double>(e[i].pulses) * instrument_.scale_factor_rad - dAlpha * sinTheta_ -
                           verticalEarth_ * dt;
                inc.dt[k] = dt;
                inc.absAlpha[k] = std::abs(dAlpha);
                inc.measured[k] = dMeasured;
                inc.time[k] = e[i].time_s;
            } else {
                ++excluded_;  // time must advance; the readers already refuse such files
            }
        }
        prevAngle_ = e[i].angle_rad;
        prevTime_ = e[i].time_s;
        prevCos_ = c[i];
        prevSin_ = s[i];
        prevF_ = f[i];
    }
}

// Stage 2: classify each increment (direction or dead band; reference crossing) and add
// runs of like increments with register accumulators.
void Estimator::accumulate(const IncrementBatch& inc) {
    signed char direction[kBatch];
    bool crossing[kBatch];
    const double deadBand = options_.deadBandRate_rad_s;
    for (std::size_t i = 0; i < inc.n; ++i) {
        const double above = turnAbove_, below = turnBelow_;
        turnAngle_ += inc.measured[i];
        updateTurnBounds();
        const double rate = inc.measured[i] / inc.dt[i];
        // Two smoothed rates (0.05 s and 0.5 s): they part while the table accelerates.
        if (fastRate_ == 0.0 && slowRate_ == 0.0) fastRate_ = slowRate_ = rate;
        fastRate_ += std::min(1.0, inc.dt[i] * 20.0) * (rate - fastRate_);
        slowRate_ += std::min(1.0, inc.dt[i] * 2.0) * (rate - slowRate_);
        const bool slow = std::abs(rate) < deadBand;
        const bool accelerating = options_.excludeAcceleration && std::abs(fastRate_ - slowRate_) > 0.02 * std::abs(slowRate_);
        direction[i] = slow || accelerating ? 0 : (rate > 0 ? 1 : -1);
        if (accelerating && !accelerating_ && lastDirection_ != 0) {
            // The smoothed rates part only some tens of ms into a ramp: take back the
            // increments of that lead-in too, those of this batch and those already added.
            const std::size_t guard = std::max<std::size_t>(1, static_cast<std::size_t>(kAccelerationGuard_s / inc.dt[i]));
            std::size_t back = 0;
            for (std::size_t j = i; j > 0 && back < guard; --j, ++back) {
                if (direction[j - 1] != 0) ++excluded_;
                direction[j - 1] = 0;
                crossing[j - 1] = false;
            }
            if (back < guard) excluded_ += (lastDirection_ > 0 ? pos_ : neg_).retract(guard - back);
        }
        accelerating_ = accelerating;
        if (direction[i] != 0) lastDirection_ = direction[i];
        // A multiple of 2pi in [before, after) going up, or in (after, before] going down.
        crossing[i] = direction[i] > 0 ? turnAngle_ > above : (direction[i] < 0 && turnAngle_ < below);
    }
    std::size_t i = 0;
    while (i < inc.n) {
        if (direction[i] == 0) {
            ++excluded_;
            closeBlocks();
            ++i;
            continue;
        }
        const int dir = direction[i];
        if (blockDirection_ != dir) {
            closeBlocks();
            blockDirection_ = dir;
        }
        DirectionSums& d = dir > 0 ? pos_ : neg_;
        // Close blocks whose time is up, and open the ones this increment falls in.
        for (BlockState* b : {&shortBlock_, &longBlock_}) {
            if (b->n > 0 && inc.time[i] >= b->end) addBlock(*b, b == &shortBlock_ ? d.shortBlocks : d.longBlocks);
            if (b->n == 0) moveBlockTo(*b, inc.time[i]);
        }
        const double blockEnd = std::min(shortBlock_.end, longBlock_.end);
        std::size_t j = i;
        while (j < inc.n && direction[j] == dir && inc.time[j] < blockEnd) {
            if (crossing[j++]) break;
        }
        SegmentSums seg;
        accumulateSegment(inc, i, j, seg);
        NormalSums& t = d.total;
        for (std::size_t k = 0; k < 10; ++k) t.hh[k] += seg.hh[k];
        for (std::size_t k = 0; k < 4; ++k) t.hy[k] += seg.hy[k];
        t.yy += seg.yy;
        t.count += static_cast<double>(j - i);
        t.time += seg.hh[7];
        t.angle += seg.angle;
        // The block sums H_B = sum dt*u and Y_B = sum Y are columns of the normal sums
        // (u2 = 1), so they come for free.
        for (BlockState* b : {&shortBlock_, &longBlock_}) {
            b->h[0] += seg.hh[2];
            b->h[1] += seg.hh[5];
            b->h[2] += seg.hh[7];
            b->h[3] += seg.hh[8];
            b->y += seg.hy[2];
            b->t += seg.hh[7];
            b->n += static_cast<int>(j - i);
        }
        d.pushIncrements(inc, i, j);
        if (crossing[j - 1]) {
            if (!d.crossed) {
                d.atFirstCrossing = d.total;
                d.crossed = true;
            }
            d.atLastCrossing = d.total;
            d.trailCross = d.trail();
        }
        i = j;
    }
}


void Estimator::add(std::span<const Epoch> epochs) {
    flush();
    process(epochs);
}


void Estimator::flush() {
    if (pendingCount_ == 0) return;
    const std::size_t n = pendingCount_;
    pendingCount_ = 0;
    process(std::span<const Epoch>(pending_.data(), n));
}

__attribute__((target_clones("arch=x86-64-v3", "default")))
void Estimator::process(std::span<const Epoch> epochs) {
    double angle[kBatch], s[kBatch], c[kBatch], f[kBatch];
    IncrementBatch inc;
    for (std::size_t start = 0; start < epochs.size(); start += kBatch) {
        const std::size_t n = std::min(kBatch, epochs.size() - start);
        const Epoch* e = epochs.data() + start;
        for (std::size_t i = 0; i < n; ++i) angle[i] = e[i].angle_rad;
        sinCosBatch(angle, s, c, n);
        if (compensating_) {
            options_.compensation.evaluate(c, s, f, n);
            correctForError(c, s, f, n);
        } else {
            std::fill(f, f + n, 0.0);
        }
        buildIncrements(e, c, s, f, n, inc);
        accumulate(inc);
    }
}


void Estimator::mergeLater(const Estimator& later) {
    Estimator flushedLater = later;
    flushedLater.flush();
    flushedLater.closeBlocks();
    flush();
    closeBlocks();
    pos_.mergeLater(flushedLater.pos_);
    neg_.mergeLater(flushedLater.neg_);
    epochs_ += later.epochs_;
    excluded_ += later.excluded_;
    // Continue from the later estimator's last epoch, so that streaming can go on.
    havePrev_ = later.havePrev_;
    prevAngle_ = later.prevAngle_;
    prevTime_ = later.prevTime_;
    prevCos_ = later.prevCos_;
    prevSin_ = later.prevSin_;
    prevF_ = later.prevF_;
    turnAngle_ = later.turnAngle_;
    turnAbove_ = later.turnAbove_;
    fastRate_ = later.fastRate_;
    slowRate_ = later.slowRate_;
    turnBelow_ = later.turnBelow_;
}

DirectionFit Estimator::solve(const DirectionSums& d) const {
    DirectionFit fit;
    const NormalSums w = d.taperedWindow(options_.wholeTurns);
    fit.samples = w.count;
    fit.duration_s = w.time;
    fit.turns = w.angle / kTwoPi;
    const ActiveSet active = activeColumns(options_);
    if (w.count < 4.0 * active.k) {
        fit.problem = options_.wholeTurns && d.total.angle >= kPi / 2 ? "less than one whole turn" : "too few samples";
        return fit;
    }
    if (fit.turns < 0.25) {
        fit.problem = "the table turned less than a quarter turn";
        return fit;
    }
    const Eigen::MatrixXd a = symmetric(w.hh, active);
    const Eigen::VectorXd b = vec(w.hy, active);
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-13)) {
        fit.problem = "the angle coverage does not determine the azimuth (singular normal equations)";
        return fit;
    }
    const Eigen::VectorXd x = ldlt.solve(b);
    const Eigen::MatrixXd aInv = ldlt.solve(Eigen::MatrixXd::Identity(active.k, active.k));

    const double x0 = x(0), x1 = x(1);
    fit.x[0] = x0;
    fit.x[1] = x1;
    const double norm2 = x0 * x0 + x1 * x1;
    double phi = std::atan2(x1, x0);
    if (phi < 0) phi += kTwoPi;
    fit.azimuth_rad = phi >= kTwoPi ? 0.0 : phi;
    fit.earthRateRatio = std::sqrt(norm2) / horizontalScale_;
    for (int i = 2; i < active.k; ++i) {
        if (active.cols[i] == 2) fit.bias_rad_s = x(i);
        if (active.cols[i] == 3) fit.drift_rad_s2 = x(i) / kDriftTimeScale;
    }
    const double weightedResidual = std::max(0.0, w.yy - x.dot(b));
    fit.residualRms_rad = std::sqrt(weightedResidual / w.count * (w.time / w.count));

    // White-noise level from the two block families (see the header comment).
    const BlockMoments shortM = blockMoments(d.shortBlocks, active, x);
    const BlockMoments longM = blockMoments(d.longBlocks, active, x);
    double n2 = -1.0;
    bool fromResiduals = false;
    if (longM.blocks >= 8 && shortM.blocks >= 8 && longM.meanTime > 1.5 * shortM.meanTime) {
        const double dT = longM.meanTime - shortM.meanTime;
        n2 = (longM.meanSquare - shortM.meanSquare) / dT;
        const double seLong = longM.meanSquare * std::sqrt(2.0 / longM.blocks);
        const double seShort = shortM.meanSquare * std::sqrt(2.0 / shortM.blocks);
        const double se = std::hypot(seLong, seShort) / dT;
        fromResiduals = n2 > 2.0 * se;
    }
    if (fromResiduals) {
        fit.noiseSource = DirectionFit::NoiseSource::Residuals;
    } else if (options_.fallbackArw_rad_sqrt_s > 0) {
        n2 = options_.fallbackArw_rad_sqrt_s * options_.fallbackArw_rad_sqrt_s;
        fit.noiseSource = DirectionFit::NoiseSource::Instrument;
    } else {
        // Attribute all of the long-block variance to white noise: an upper bound.
        const double t = longM.blocks > 0 ? longM.meanTime : w.time / w.count;
        const double ms = longM.blocks > 0 ? longM.meanSquare : weightedResidual / w.count * (w.time / w.count);
        n2 = ms / t;
        fit.noiseSource = DirectionFit::NoiseSource::Bound;
    }
    fit.noiseArw_rad_sqrt_s = std::sqrt(std::max(0.0, n2));
    const double c00 = n2 * aInv(0, 0), c01 = n2 * aInv(0, 1), c11 = n2 * aInv(1, 1);
    fit.cov[0][0] = c00;
    fit.cov[0][1] = fit.cov[1][0] = c01;
    fit.cov[1][1] = c11;
    const double varPhi = (x1 * x1 * c00 - 2.0 * x0 * x1 * c01 + x0 * x0 * c11) / (norm2 * norm2);
    fit.sigma_rad = std::sqrt(std::max(0.0, varPhi));
    if (!(norm2 > 0) || !std::isfinite(fit.sigma_rad)) {
        fit.problem = "no Earth-rate signal in the data";
        return fit;
    }
    fit.valid = true;
    return fit;
}

FindResult Estimator::result() const {
    Estimator flushed = *this;
    flushed.flush();
    flushed.closeBlocks();
    FindResult r;
    r.positive = flushed.solve(flushed.pos_);
    r.negative = flushed.solve(flushed.neg_);
    r.excludedIncrements = excluded_;
    const DirectionFit& p = r.positive;
    const DirectionFit& n = r.negative;
    // A reversal session has real data in both directions; a few increments of the other
    // sense (spin-up overshoot, a jolt) do not make one.
    const bool both = p.valid && n.valid && std::min(p.turns, n.turns) >= 0.25 * std::max(p.turns, n.turns);
    if (both) {
        FindResult combined = combineDirections(p, n);
        combined.positive = p;
        combined.negative = n;
        combined.excludedIncrements = excluded_;
        return combined;
    }
    const DirectionFit* main = nullptr;
    if (p.valid && (!n.valid || p.samples >= n.samples)) main = &p;
    else if (n.valid) main = &n;
    if (!main) {
        const DirectionFit& bigger = p.samples >= n.samples ? p : n;
        r.problem = bigger.problem.empty() ? "no usable data" : bigger.problem;
        r.samples = bigger.samples;
        return r;
    }
    r.valid = true;
    r.azimuth_rad = main->azimuth_rad;
    r.sigma_rad = main->sigma_rad;
    r.earthRateRatio = main->earthRateRatio;
    r.samples = main->samples;
    r.turns = main->turns;
    r.residualRms_rad = main->residualRms_rad;
    r.noiseArw_rad_sqrt_s = main->noiseArw_rad_sqrt_s;
    return r;
}

FindResult estimate(std::span<const Epoch> epochs, const Site& site, const Instrument& instrument,
                    const EstimatorOptions& options) {
    Estimator est(site, instrument, options);
    est.add(epochs);
    return est.result();
}

}  // namespace nf
