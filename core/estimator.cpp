#include "core/estimator.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/constants.h"
#include "core/fast_trig.h"
#include "core/reversal.h"

namespace nf {

using namespace detail;

namespace {

constexpr double kDriftTimeScale = 1000.0;  // s; keeps the drift column O(1)
constexpr std::size_t kBatch = IncrementBatch::kCapacity;
// How far before the detected onset of a ramp increments are taken back: the smoothed rates
// part some tens of ms after the table starts to accelerate.
constexpr double kAccelerationGuard_s = 0.08;
// How many epochs ahead process() prefetches (a few kB, beyond what the hardware fetches).
constexpr std::size_t kPrefetchAhead = 128;

// Fixed-size Eigen types of the active columns (2 to 4 of them): no allocation in solve().
using ActiveMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kColumns, kColumns>;
using ActiveVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kColumns, 1>;

// m += w*u*u' over the columns u = (c, s, 1, tau).
inline void addOuter(PackedMatrix& m, const double* u, double w) {
    for (std::size_t i = 0; i < kColumns; ++i)
        for (std::size_t j = i; j < kColumns; ++j) m[packedIndex(i, j)] += w * u[i] * u[j];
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
        const double u[kColumns] = {r.c, r.s, 1.0, r.tau};
        addOuter(n.hh, u, -drop * r.dt);
        for (std::size_t i = 0; i < kColumns; ++i) n.hy[i] -= drop * u[i] * r.y;
        n.yy -= drop * r.y * r.y / r.dt;
    }
}

// Taper one end of an unbroken run (a ramp of m, when m >= 2) and note it as the fit weights it.
void taperEnd(NormalSums& n, const std::vector<RawIncrement>& edge, std::size_t m, bool fromEnd,
              std::vector<TaperedEnd>* ends) {
    if (edge.empty()) return;
    const bool ramp = m >= 2;
    if (ramp) applyTaper(n, edge, m, fromEnd);
    if (ends) ends->push_back({fromEnd ? edge.back() : edge.front(), ramp ? 1.0 / static_cast<double>(m) : 1.0});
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
__attribute__((target_clones("arch=x86-64-v3", "default"))) void accumulateSegment(const IncrementBatch& inc,
                                                                                   std::size_t from, std::size_t to,
                                                                                   SegmentSums& out) {
    double h00 = 0, h01 = 0, h02 = 0, h03 = 0, h11 = 0, h12 = 0, h13 = 0, h22 = 0, h23 = 0, h33 = 0;
    double g0 = 0, g1 = 0, g2 = 0, g3 = 0, yy = 0, angle = 0;
#pragma omp simd reduction(+ : h00, h01, h02, h03, h11, h12, h13, h22, h23, h33, g0, g1, g2, g3, yy, angle)
    for (std::size_t i = from; i < to; ++i) {
        const double w = inc.dt[i], u0 = inc.c[i], u1 = inc.s[i], u3 = inc.tau[i], y = inc.y[i];
        const double wu0 = w * u0, wu1 = w * u1, wu3 = w * u3;
        h00 += wu0 * u0;
        h01 += wu0 * u1;
        h02 += wu0;
        h03 += wu0 * u3;
        h11 += wu1 * u1;
        h12 += wu1;
        h13 += wu1 * u3;
        h22 += w;
        h23 += wu3;
        h33 += wu3 * u3;
        g0 += u0 * y;
        g1 += u1 * y;
        g2 += y;
        g3 += u3 * y;
        yy += y * y / w;
        angle += inc.absAlpha[i];
    }
    out = {{h00, h01, h02, h03, h11, h12, h13, h22, h23, h33}, {g0, g1, g2, g3}, yy, angle};
}

// sin and cos of a batch of angles; a plain loop over arrays so that it vectorises, cloned
// for AVX2 machines at load time.
__attribute__((target_clones("arch=x86-64-v3", "default"))) void sinCosBatch(const double* x, double* s, double* c,
                                                                             std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) sinCos(x[i], s[i], c[i]);
}

// The columns the options fit, in order: always kCos and kSin (positions 0 and 1).
struct ActiveSet {
    Column cols[kColumns];
    int k = 0;
};

ActiveSet activeColumns(const EstimatorOptions& o) {
    ActiveSet a;
    a.cols[a.k++] = kCos;
    a.cols[a.k++] = kSin;
    if (o.biasTerm) a.cols[a.k++] = kBias;
    if (o.driftTerm) a.cols[a.k++] = kDrift;
    return a;
}

ActiveMatrix symmetric(const PackedMatrix& m, const ActiveSet& a) {
    ActiveMatrix out(a.k, a.k);
    for (int i = 0; i < a.k; ++i)
        for (int j = 0; j < a.k; ++j) out(i, j) = m[packedIndex(a.cols[i], a.cols[j])];
    return out;
}

// a'b as a plain loop: Eigen's vectorised dot over a vector of at most 4 makes GCC 12 warn
// of reads past its end on paths that never run (-Warray-bounds).
double dot(const ActiveVector& a, const ActiveVector& b) {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i) sum += a(i) * b(i);
    return sum;
}

ActiveVector vec(const std::array<double, kColumns>& v, const ActiveSet& a) {
    ActiveVector out(a.k);
    for (int i = 0; i < a.k; ++i) out(i) = v[a.cols[i]];
    return out;
}

// Mean squared block residual and mean block duration of one block family.
struct BlockMoments {
    double meanSquare = 0.0, meanTime = 0.0, meanWhite = 0.0, meanKink = 0.0, blocks = 0.0;
};

BlockMoments blockMoments(const NoiseSums& n, const ActiveSet& a, const ActiveVector& x, const ActiveMatrix& aInv) {
    BlockMoments m;
    if (n.blocks <= 0) return m;
    const ActiveMatrix g = symmetric(n.gg, a);
    const ActiveVector gy = vec(n.gy, a);
    const double sumSquares = n.yy - 2.0 * dot(x, gy) + dot(x, g * x);
    m.meanSquare = std::max(0.0, sumSquares) / n.blocks;
    // The windows are sums of residuals about the fitted X, which took up part of the same
    // rate noise: of N^2*sum(g^2*dt) a window keeps N^2*(sum(g^2*dt) - G'*A^-1*G) (G = sum
    // g*dt*u, A^-1 = Cov(X)/N^2). Left out, that is 9 % of N^2 in 120 s for the pairs and the
    // fours, and more for wider windows.
    m.meanTime = (n.time - (aInv * g).trace()) / n.blocks;
    m.meanWhite = n.white / n.blocks;
    m.meanKink = n.kink / n.blocks;
    m.blocks = n.blocks;
    return m;
}

// The noise levels in one direction's residuals: white rate noise N^2 (rad^2/s), a white
// reading error S of the cumulative angles (rad^2 per reading) and a bounded one R (the
// variance of a running sum whose differences are the reading errors, rad^2).
struct NoiseLevels {
    double rate = -1.0, white = 0.0, bounded = 0.0;
    bool resolved = false;  ///< the rate level was measured, significantly above zero
};

// Each family's mean square is m = N^2*t + S*v + R*k (t = sum(g^2*dt), v = sum(dg^2), k =
// sum(d2g^2), exact per window): three widths give the three levels. A white-only model
// (two widths) takes the bounded error, which the narrow windows see most (k falls as the
// width squared, v as the width), for less rate noise: 16 % low for the paper-grade gyro on a
// 2^16 encoder (docs/algorithm.md, section 8).
NoiseLevels noiseLevels(const std::array<BlockMoments, kTriangleWidths.size()>& m) {
    NoiseLevels out;
    if (m[0].blocks < 8 || m[1].blocks < 6 || m[2].blocks < 4) return out;
    Eigen::Matrix3d a;
    Eigen::Vector3d y;
    for (int f = 0; f < 3; ++f) {
        const BlockMoments& b = m[static_cast<std::size_t>(f)];
        a.row(f) << b.meanTime, b.meanWhite, b.meanKink;
        y(f) = b.meanSquare;
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
    if (!lu.isInvertible()) return out;
    const Eigen::Matrix3d inv = lu.inverse();
    const Eigen::Vector3d levels = inv * y;
    out.rate = levels(0);
    out.white = std::max(0.0, levels(1));
    out.bounded = std::max(0.0, levels(2));
    // Standard errors of the mean squares: chi-square, inflated for the overlap of
    // neighbouring windows (2*sum of the squared correlations of a triangle at whole-block
    // lags: 2.25, 4.32 and 8.63 for two, four and eight blocks; the families' mutual
    // correlation is left out, which overstates the error of the difference they form).
    constexpr std::array<double, 3> overlap = {2.25, 4.32, 8.63};
    double var = 0.0;
    for (std::size_t f = 0; f < 3; ++f) {
        const double se = m[f].meanSquare * std::sqrt(overlap[f] / m[f].blocks);
        var += inv(0, static_cast<Eigen::Index>(f)) * inv(0, static_cast<Eigen::Index>(f)) * se * se;
    }
    out.resolved = out.rate > 2.0 * std::sqrt(var);
    return out;
}

// The reading errors' levels when the rate level is given (the instrument's figure or the
// bound): from the two narrowest families, which see them most.
NoiseLevels readingLevels(const std::array<BlockMoments, kTriangleWidths.size()>& m, double rate) {
    NoiseLevels out;
    out.rate = rate;
    const BlockMoments &p = m[0], &q = m[1];
    if (p.blocks <= 0 || p.meanWhite <= 0) return out;
    const double rp = p.meanSquare - rate * p.meanTime, rq = q.meanSquare - rate * q.meanTime;
    const double det = p.meanWhite * q.meanKink - q.meanWhite * p.meanKink;
    if (q.blocks > 0 && det > 0) {
        out.white = (rp * q.meanKink - rq * p.meanKink) / det;
        out.bounded = (p.meanWhite * rq - q.meanWhite * rp) / det;
    }
    if (!(q.blocks > 0 && det > 0) || out.white < 0 || out.bounded < 0) {
        // One level only: all of it as white (the costlier at the ends).
        out.white = std::max(0.0, rp / p.meanWhite);
        out.bounded = 0.0;
    }
    return out;
}

}  // namespace

namespace detail {

NormalSums& NormalSums::operator+=(const NormalSums& o) {
    for (std::size_t i = 0; i < hh.size(); ++i) hh[i] += o.hh[i];
    for (std::size_t i = 0; i < hy.size(); ++i) hy[i] += o.hy[i];
    yy += o.yy;
    count += o.count;
    time += o.time;
    angle += o.angle;
    return *this;
}

NormalSums& NormalSums::operator-=(const NormalSums& o) {
    for (std::size_t i = 0; i < hh.size(); ++i) hh[i] -= o.hh[i];
    for (std::size_t i = 0; i < hy.size(); ++i) hy[i] -= o.hy[i];
    yy -= o.yy;
    count -= o.count;
    time -= o.time;
    angle -= o.angle;
    return *this;
}

NoiseSums& NoiseSums::operator+=(const NoiseSums& o) {
    for (std::size_t i = 0; i < gg.size(); ++i) gg[i] += o.gg[i];
    for (std::size_t i = 0; i < gy.size(); ++i) gy[i] += o.gy[i];
    yy += o.yy;
    time += o.time;
    white += o.white;
    kink += o.kink;
    blocks += o.blocks;
    return *this;
}

void DirectionSums::mergeLater(const DirectionSums& later) {
    const std::size_t cap = static_cast<std::size_t>(taperLength);
    const bool mine = total.count > 0, theirs = later.total.count > 0;
    // The later chunk starts with this one's last epoch: its first run continues this one's
    // last, unless a break came between them (then the join is a seam).
    const bool continues = mine && theirs && open && later.cleanStart;
    const std::size_t seamOffset = seams.size() + (mine && theirs && !continues && seams.size() < kMostSeams ? 1 : 0);
    // Boundary buffers: an edge buffer left short by the end of this chunk continues with
    // the first increments of the later one; a later buffer left short by the start of its
    // chunk continues backwards into this one's last increments.
    if (cap > 0) {
        const std::vector<RawIncrement> myTrail = trail();
        if (mine && theirs && !continues) {
            if (!seams.empty() && seams.back().afterRun < 0) seams.back().afterRun = run;
            if (seams.size() < kMostSeams) {
                Seam joint;
                joint.before = lastOf({}, myTrail, std::min(cap, static_cast<std::size_t>(run)));
                joint.beforeRun = run;
                joint.after = later.lead;
                joint.afterRun = later.seams.empty() ? -1.0 : later.seams.front().beforeRun;
                seams.push_back(std::move(joint));
            }
        } else if (!mine || seams.empty()) {
            fillUpTo(lead, later.lead, cap);
        } else if (seams.back().afterRun < 0) {
            fillUpTo(seams.back().after, later.lead, cap);
        }
        for (std::size_t k = 0; k < later.seams.size() && seams.size() < kMostSeams; ++k) {
            Seam s = later.seams[k];
            if (k == 0 && continues) {
                // The later's first seam ends a run that began in this chunk.
                s.beforeRun += run;
                s.before = lastOf(myTrail, s.before, std::min(cap, static_cast<std::size_t>(s.beforeRun)));
                if (!seams.empty() && seams.back().afterRun < 0) seams.back().afterRun = s.beforeRun;
            }
            seams.push_back(std::move(s));
        }
        if (crossed) fillUpTo(leadCross, later.lead, cap);
        else if (later.crossed) leadCross = later.leadCross;
        if (later.crossed)
            trailCross = later.trailCross.size() < static_cast<std::size_t>(ringCapacity)
                             ? lastOf(myTrail, later.trailCross, static_cast<std::size_t>(ringCapacity))
                             : later.trailCross;
        ring.assign(lastOf(myTrail, later.trail(), static_cast<std::size_t>(ringCapacity)));
    }
    if (later.crossed) {
        if (!crossed) {
            atFirstCrossing = total;
            atFirstCrossing += later.atFirstCrossing;
            seamsAtFirstCrossing = seamOffset + later.seamsAtFirstCrossing;
            crossed = true;
        }
        atLastCrossing = total;
        atLastCrossing += later.atLastCrossing;
        seamsAtLastCrossing = seamOffset + later.seamsAtLastCrossing;
    }
    // The run now going on: the later's last, which began here if nothing broke it.
    if (theirs) run = continues && later.seams.empty() ? run + later.run : later.run;
    if (!mine) cleanStart = later.cleanStart && !broken;
    open = theirs ? later.open : open && !later.broken;
    broken = broken || later.broken;
    total += later.total;
    for (std::size_t f = 0; f < triangles.size(); ++f) triangles[f] += later.triangles[f];
    angleSecondDiffSq += later.angleSecondDiffSq;
    angleSecondDiffs += later.angleSecondDiffs;
}

std::size_t DirectionSums::retract(std::size_t n) {
    // The newest increments are the end of the ring; their contributions come off the total
    // (and off an edge buffer still being filled, which then holds the same increments). The
    // ring is laid out again in order and short, as while it first fills, so that the
    // trailing taper never sees an increment that was taken back.
    const std::size_t cap = static_cast<std::size_t>(taperLength);
    std::vector<RawIncrement> kept = trail();
    std::size_t done = 0;
    // Only the current run: what came before its start was not part of the ramp.
    while (done < n && !kept.empty() && total.count > 0 && run > 0) {
        const RawIncrement r = kept.back();
        kept.pop_back();
        const double u[kColumns] = {r.c, r.s, 1.0, r.tau};
        addOuter(total.hh, u, -r.dt);
        for (std::size_t i = 0; i < kColumns; ++i) total.hy[i] -= u[i] * r.y;
        total.yy -= r.y * r.y / r.dt;
        total.count -= 1.0;
        total.time -= r.dt;
        // total.angle keeps them: |d alpha| is not stored, and the guard is < 0.005 turn.
        run -= 1.0;
        // The buffer that holds the first increments of the run loses them too.
        // (None does when the run began past the last seam that could be kept.)
        if (seams.empty() || seams.back().afterRun < 0) {
            std::vector<RawIncrement>& first = seams.empty() ? lead : seams.back().after;
            if (static_cast<double>(first.size()) > run) first.pop_back();
        }
        if (crossed && !leadCross.empty() && leadCross.size() < cap) leadCross.pop_back();
        ++done;
    }
    ring.assign(kept);
    return done;
}

std::vector<RawIncrement> DirectionSums::trail() const { return ring.inOrder(); }

void IncrementRing::push(const IncrementBatch& inc, std::size_t from, std::size_t to) {
    if (capacity_ == 0) return;
    if (columns_[kC].empty())
        for (std::vector<double>& column : columns_) column.resize(capacity_);
    // Only the last `capacity_` increments can stay.
    std::size_t k = to - std::min(to - from, capacity_);
    size_ = std::min(capacity_, size_ + (to - k));
    const double* sources[kFields] = {inc.c, inc.s, inc.tau, inc.y, inc.dt};
    // Up to the ring's end in one stretch, then on from its start.
    while (k < to) {
        const std::size_t stretch = std::min(to - k, capacity_ - next_);
        for (std::size_t f = 0; f < kFields; ++f)
            std::copy(sources[f] + k, sources[f] + k + stretch, columns_[f].data() + next_);
        k += stretch;
        next_ += stretch;
        if (next_ == capacity_) next_ = 0;
    }
}

std::vector<RawIncrement> IncrementRing::inOrder() const {
    std::vector<RawIncrement> out(size_);
    std::size_t i = 0;
    auto append = [&](std::size_t from, std::size_t to) {
        for (std::size_t j = from; j < to; ++j)
            out[i++] = {columns_[kC][j], columns_[kS][j], columns_[kTau][j], columns_[kY][j], columns_[kDt][j]};
    };
    // Not yet full: the entries from 0 are already oldest first (next_ == size_).
    if (size_ < capacity_) {
        append(0, size_);
    } else {
        append(next_, capacity_);
        append(0, next_);
    }
    return out;
}

void IncrementRing::assign(const std::vector<RawIncrement>& increments) {
    for (std::vector<double>& column : columns_) column.resize(capacity_);
    size_ = std::min(increments.size(), capacity_);
    for (std::size_t j = 0; j < size_; ++j) {
        const RawIncrement& r = increments[j];
        columns_[kC][j] = r.c;
        columns_[kS][j] = r.s;
        columns_[kTau][j] = r.tau;
        columns_[kY][j] = r.y;
        columns_[kDt][j] = r.dt;
    }
    next_ = capacity_ > 0 ? size_ % capacity_ : 0;
}

void DirectionSums::startRun() {
    if (open) return;
    open = true;
    if (total.count <= 0) {
        cleanStart = !broken;
        run = 0.0;
        return;
    }
    // Data resume after a break: the run that ended is the seam's before side.
    if (!seams.empty() && seams.back().afterRun < 0) seams.back().afterRun = run;
    const std::size_t cap = static_cast<std::size_t>(taperLength);
    if (cap > 0 && seams.size() < kMostSeams) {
        Seam seam;
        seam.before = lastOf({}, trail(), std::min(cap, static_cast<std::size_t>(run)));
        seam.beforeRun = run;
        seams.push_back(std::move(seam));
    }
    run = 0.0;
}

void DirectionSums::pushIncrements(const IncrementBatch& inc, std::size_t from, std::size_t to) {
    const std::size_t cap = static_cast<std::size_t>(taperLength);
    if (from >= to) return;
    run += static_cast<double>(to - from);
    if (cap == 0) return;
    auto raw = [&](std::size_t k) { return RawIncrement{inc.c[k], inc.s[k], inc.tau[k], inc.y[k], inc.dt[k]}; };
    // The edge buffers fill once and are then left alone: test their size per run, not per
    // increment. The lead holds the first run's first increments, a seam's after side the
    // first of the run that follows it.
    std::vector<RawIncrement>& first = seams.empty() ? lead : seams.back().after;
    if (seams.empty() || seams.back().afterRun < 0)
        for (std::size_t k = from; k < to && first.size() < cap; ++k) first.push_back(raw(k));
    if (crossed)
        for (std::size_t k = from; k < to && leadCross.size() < cap; ++k) leadCross.push_back(raw(k));
    ring.push(inc, from, to);
}

NormalSums DirectionSums::taperedWindow(bool wholeTurns, std::size_t taper, std::vector<TaperedEnd>* ends) const {
    NormalSums w = window(wholeTurns);
    if (ends) ends->clear();
    if (taperLength <= 0) return w;
    // Short data get a proportionally shorter ramp, leaving at least half untapered; so does
    // a short run between two boundaries.
    const std::size_t m =
        std::min({taper, static_cast<std::size_t>(taperLength), static_cast<std::size_t>(w.count / 4)});
    auto within = [m](double runLength, std::size_t buffered) {
        return std::min({m, static_cast<std::size_t>(std::max(0.0, runLength) / 2), buffered});
    };
    const std::vector<RawIncrement>& first = wholeTurns ? leadCross : lead;
    const std::vector<RawIncrement> last = wholeTurns ? trailCross : trail();
    const double firstRun = wholeTurns || seams.empty() ? w.count : seams.front().beforeRun;
    const double lastRun = wholeTurns || seams.empty() ? w.count : run;
    taperEnd(w, first, within(firstRun, first.size()), false, ends);
    taperEnd(w, last, within(lastRun, last.size()), true, ends);
    const std::size_t from = wholeTurns ? seamsAtFirstCrossing : 0,
                      to = wholeTurns ? seamsAtLastCrossing : seams.size();
    for (std::size_t k = from; k < to && k < seams.size(); ++k) {
        const Seam& seam = seams[k];
        taperEnd(w, seam.before, within(seam.beforeRun, seam.before.size()), true, ends);
        taperEnd(w, seam.after, within(seam.afterRun < 0 ? run : seam.afterRun, seam.after.size()), false, ends);
    }
    return w;
}

NormalSums DirectionSums::window(bool wholeTurns) const {
    if (!wholeTurns) return total;
    if (!crossed) return {};
    NormalSums w = atLastCrossing;
    w -= atFirstCrossing;
    return w;
}

}  // namespace detail

Estimator::Estimator(const Site& site, const Instrument& instrument, const EstimatorOptions& options)
    : instrument_(instrument), options_(options) {
    sinTheta_ = std::sin(instrument.tilt_rad);
    verticalEarth_ = kEarthRate * std::sin(site.latitude_rad) * sinTheta_;
    horizontalScale_ = kEarthRate * std::cos(site.latitude_rad) * std::cos(instrument.tilt_rad);
    taper_ = options.noiseBlockSamples > 0 ? options.noiseBlockSamples
                                           : std::max(64, static_cast<int>(std::lround(instrument.sample_rate_hz)));
    block_.length = taper_ / instrument.sample_rate_hz;
    options_.deadBandRate_rad_s = std::max(options_.deadBandRate_rad_s, 1e-6);
    compensating_ = !options_.compensation.empty();
    // The boundary taper: long enough to average the end terms of the pulse quantisation
    // down ~sqrt(12*n)-fold, short against a turn so that the window stays flat for the
    // encoder's harmonics (a ramp of length tau leaks them by ~tau/T; 0.1 s keeps that at a
    // few arcsec on a 3-minute reversal of the paper's eq. 12 turntable, where 1 s cost 40").
    minTaper_ = std::max(16, taper_ / 10);
    pos_.taperLength = neg_.taperLength = kLongestTaperFactor * minTaper_;
    // The ring also holds what an acceleration onset may take back, so that a full taper's
    // worth remains after a retraction.
    pos_.ringCapacity = neg_.ringCapacity =
        pos_.taperLength + static_cast<int>(std::ceil(kAccelerationGuard_s * instrument.sample_rate_hz)) + 1;
    pos_.ring = neg_.ring = IncrementRing(static_cast<std::size_t>(pos_.ringCapacity));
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
    (void)b;
    std::uint64_t h = static_cast<std::uint64_t>(k) * 0x9E3779B97F4A7C15ull + 2;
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

namespace {

// One weighted window sum d = sum(coef_k * form_k) into (sign +1) or out of (-1) the noise
// statistics.
void addWindow(NoiseSums& sums, const double* coefS, const double* coefR, const BlockForm* const* forms, int count,
               double time, double white, double kink, double sign) {
    double z = 0.0;
    double g[4] = {0, 0, 0, 0};
    for (int k = 0; k < count; ++k) {
        z += coefS[k] * forms[k]->sy + coefR[k] * forms[k]->ry;
        for (std::size_t i = 0; i < 4; ++i) g[i] += coefS[k] * forms[k]->sh[i] + coefR[k] * forms[k]->rh[i];
    }
    addOuter(sums.gg, g, sign);
    for (std::size_t i = 0; i < 4; ++i) sums.gy[i] += sign * g[i] * z;
    sums.yy += sign * z * z;
    sums.time += sign * time;
    sums.white += sign * white;
    sums.kink += sign * kink;
    sums.blocks += sign;
}

// Triangle over `width` blocks: g rises linearly from 0 to 1 through the first half of the
// blocks and falls back through the second, g = a_k + (b_k - a_k)*p in block k (p in [0, 1]
// through the block), i.e. coefficient a_k on its plain sum S and b_k - a_k on R. What each
// noise contributes, per block of T_k and n_k increments: white rate noise
// sum(g^2*dt) = T_k*(a^2 + a*b + b^2)/3; a white reading error sum(dg^2) = (b - a)^2/n_k;
// a bounded one the squared changes of the slope (b - a)/n_k at the window's ends and between
// blocks (for two blocks of n: 1/n, 1/n, 1/n^2 * (1 + 4 + 1)).
void addTriangle(NoiseSums& sums, const BlockForm* const* forms, int width, double sign) {
    double cs[kWidestTriangle], cr[kWidestTriangle];
    const double half = 0.5 * width;
    double time = 0.0, white = 0.0, kink = 0.0, slope = 0.0;
    for (int k = 0; k < width; ++k) {
        const bool rising = k < width / 2;
        cs[k] = rising ? k / half : (width - k) / half;
        cr[k] = rising ? 1.0 / half : -1.0 / half;
        const double a = cs[k], b = cs[k] + cr[k];
        time += forms[k]->time * (a * a + a * b + b * b) / 3.0;
        white += cr[k] * cr[k] / forms[k]->count;
        const double next = cr[k] / forms[k]->count;
        kink += (next - slope) * (next - slope);
        slope = next;
    }
    kink += slope * slope;
    addWindow(sums, cs, cr, forms, width, time, white, kink, sign);
}

}  // namespace

BlockForm Estimator::formOf(const BlockState& block) const {
    // The block as affine forms of X: plain sum S and the sum R weighted by p = (t - start)/T.
    BlockForm f;
    const double span = block.t, offset = block.start - origin_;
    f.sy = block.y;
    f.sh = block.h;
    f.ry = (kDriftTimeScale * block.yt - offset * block.y) / span;
    for (std::size_t i = 0; i < 4; ++i) f.rh[i] = (kDriftTimeScale * block.ht[i] - offset * block.h[i]) / span;
    f.time = span;
    f.count = static_cast<double>(block.n);
    return f;
}

void Estimator::addForm(const BlockForm& f, DirectionSums& sums, int minWidth) {
    const BlockForm* forms[kWidestTriangle];
    for (int k = 0; k < recentCount_; ++k) forms[k] = &recent_[static_cast<std::size_t>(k)];
    forms[recentCount_] = &f;
    for (std::size_t family = 0; family < kTriangleWidths.size(); ++family) {
        const int width = kTriangleWidths[family];
        if (width >= minWidth && recentCount_ >= width - 1)
            addTriangle(sums.triangles[family], forms + recentCount_ + 1 - width, width, 1.0);
    }
    if (recentCount_ == static_cast<int>(kRecent)) {
        std::copy(recent_.begin() + 1, recent_.end(), recent_.begin());
        recent_.back() = f;
    } else {
        recent_[static_cast<std::size_t>(recentCount_++)] = f;
    }
}

void Estimator::addBlock(BlockState& block, DirectionSums& sums) {
    const bool usable = block.n >= 2 && block.t > 0;
    const BlockForm f = usable ? formOf(block) : BlockForm{};
    // The first blocks of an unbroken start, kept so that a merge can join this estimator's
    // first block with the earlier chunk's last one (see mergeLater()).
    if (headOpen_) {
        if (!haveFirstBlock_) {
            firstBlock_ = block;
            firstBlockDirection_ = blockDirection_;
            haveFirstBlock_ = true;
        } else if (headCount_ < static_cast<int>(kRecent)) {
            head_[static_cast<std::size_t>(headCount_++)] = f;
        }
        if (!usable || headCount_ == static_cast<int>(kRecent)) headOpen_ = false;
    }
    const double end = block.end, length = block.length;
    block = BlockState{};
    block.end = end;
    block.length = length;
    if (!usable) {
        recentCount_ = 0;
        return;
    }
    addForm(f, sums, 2);
}

void Estimator::closeBlocks() {
    if (blockDirection_ == 0) return;
    DirectionSums& d = blockDirection_ > 0 ? pos_ : neg_;
    // A block cut short by a break still counts with its neighbour before it; none spans
    // the break.
    if (block_.n > 0) addBlock(block_, d);
    recentCount_ = 0;
    headOpen_ = false;
    blockDirection_ = 0;
}

namespace {

struct IncrementModel {
    double sinTheta, verticalEarth, origin;
};

// An epoch as an end of an increment: its time and cos, sin of its (compensated) angle.
struct IncrementEnd {
    double time, cos, sin;
};

// Increment k from epoch a to epoch b, whose measured angles differ by dMeasured and
// compensated ones by dAlpha: its regressors and pre-processed Y (see core/estimator.h).
// Branch-free, so that the loop of cleanRunIncrements() vectorises.
__attribute__((always_inline)) inline void setIncrement(IncrementBatch& inc, std::size_t k, const IncrementModel& m,
                                                        const IncrementEnd& a, const IncrementEnd& b, double dMeasured,
                                                        double dAlpha, double pulseAngle) {
    const double dt = b.time - a.time;
    // No step read: the limits d(sin)/da and d(cos)/da, selected rather than branched on.
    const bool step = dAlpha != 0.0;
    const double inv = 1.0 / (step ? dAlpha : 1.0);
    inc.c[k] = step ? (b.sin - a.sin) * inv : b.cos;
    inc.s[k] = step ? (b.cos - a.cos) * inv : -b.sin;
    inc.tau[k] = (0.5 * (b.time + a.time) - m.origin) * (1.0 / kDriftTimeScale);
    inc.y[k] = pulseAngle - dAlpha * m.sinTheta - m.verticalEarth * dt;
    inc.dt[k] = dt;
    inc.absAlpha[k] = __builtin_fabs(dAlpha);
    inc.measured[k] = dMeasured;
    inc.time[k] = b.time;
}

// The increments of a batch that continues the previous epoch without a restart, as one
// loop over arrays (the common case, vectorised); false if any of them is not clean: time
// stalls or steps back, or the angle jumps by more than half a turn (a wrapped angle, once a
// turn). Entry 0 of each array is the epoch before the batch.
// Without no-trapping-math GCC will not turn the selects around the division into blends
// (it keeps the division from running where the source would not); nothing here enables
// floating-point traps, and the values are the same. __builtin_fabs, because std::abs is not
// inlined into a function with its own optimisation options.
__attribute__((target_clones("arch=x86-64-v3", "default"), optimize("no-trapping-math"))) bool cleanRunIncrements(
    const double* __restrict time, const double* __restrict angle, const double* __restrict pulseAngle,
    const double* __restrict c, const double* __restrict s, const double* __restrict f, std::size_t n,
    const IncrementModel& m, IncrementBatch& __restrict inc) {
    int bad = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const double dMeasured = angle[k + 1] - angle[k];
        const double dAlpha = dMeasured - (f[k + 1] - f[k]);
        setIncrement(inc, k, m, {time[k], c[k], s[k]}, {time[k + 1], c[k + 1], s[k + 1]}, dMeasured, dAlpha,
                     pulseAngle[k + 1]);
        bad |= (time[k + 1] - time[k] > 0.0 ? 0 : 1) | (__builtin_fabs(dMeasured) > kPi ? 1 : 0);
    }
    inc.n = n;
    return bad == 0;
}

}  // namespace

bool Estimator::cleanIncrements(const EpochArrays& e, IncrementBatch& inc) {
    // Entry 0 of the arrays is the epoch before the batch.
    if (!cleanRunIncrements(e.time, e.angle, e.pulseAngle, e.c, e.s, e.f, e.n, {sinTheta_, verticalEarth_, origin_},
                            inc))
        return false;
    epochs_ += e.n;
    prevAngle_ = e.angle[e.n];
    prevTime_ = e.time[e.n];
    prevCos_ = e.c[e.n];
    prevSin_ = e.s[e.n];
    prevF_ = e.f[e.n];
    return true;
}

// Stage 1 of add(): increments (regressors, pre-processed Y) of a batch of epochs whose
// cos/sin (compensated) and f are known.
void Estimator::buildIncrements(const EpochArrays& e, const bool* restart, IncrementBatch& inc) {
    inc.n = 0;
    for (std::size_t i = 1; i <= e.n; ++i) {
        ++epochs_;
        const double angle = e.angle[i], time = e.time[i];
        if (!havePrev_ || restart[i]) {
            if (!referenceSet_) setReferenceAngle(angle);
            if (!originSet_) setTimeOrigin(time);
            if (havePrev_) {
                // After a restart only the absolute encoder angle carries over; the pending
                // increments are accumulated first so that no block spans the outage, and the
                // acceleration test starts afresh (the table may now turn the other way).
                accumulate(inc);
                inc.n = 0;
                if (blockDirection_ == 0 && !haveFirstBlock_) headOpen_ = false;
                closeBlocks();
                pos_.breakRun();
                neg_.breakRun();
                classifier_.fastRate = classifier_.slowRate = 0.0;
                classifier_.rateSamples = 0;
                classifier_.lastKeptDt = 0.0;
                classifier_.accelerating = false;
                classifier_.lastDirection = 0;
            }
            double rel = std::fmod(angle - reference_, kTwoPi);
            if (rel < 0) rel += kTwoPi;
            classifier_.turnAngle = rel;
            classifier_.turnBelow = 0.0;                        // largest multiple of 2pi <= rel
            classifier_.turnAbove = rel == 0.0 ? 0.0 : kTwoPi;  // smallest multiple of 2pi >= rel
            havePrev_ = true;
        } else {
            const double dt = time - prevTime_;
            double dMeasured = angle - prevAngle_;
            // Wrapped angles (a CSV in [0, 360)) jump by a turn; unwrapped ones never do.
            // Branch rather than round every sample: rounding is a library call on
            // baseline x86-64.
            if (std::abs(dMeasured) > kPi) dMeasured = std::remainder(dMeasured, kTwoPi);
            if (dt > 0.0) {
                const double dAlpha = dMeasured - (e.f[i] - prevF_);
                setIncrement(inc, inc.n++, {sinTheta_, verticalEarth_, origin_}, {prevTime_, prevCos_, prevSin_},
                             {time, e.c[i], e.s[i]}, dMeasured, dAlpha, e.pulseAngle[i]);
            } else {
                ++excluded_;  // time must advance; the readers already refuse such files
                // The increment is lost, so the reading errors no longer telescope across it.
                accumulate(inc);
                inc.n = 0;
                pos_.breakRun();
                neg_.breakRun();
            }
        }
        prevAngle_ = angle;
        prevTime_ = time;
        prevCos_ = e.c[i];
        prevSin_ = e.s[i];
        prevF_ = e.f[i];
    }
}

namespace {

// The multiples of 2pi bracketing the unwrapped angle: below <= angle < below + 2pi, above - 2pi < angle <= above.
// Steps are below half a turn, so the bounds move by at most one turn per step.
inline void updateTurnBounds(double angle, double& below, double& above) {
    while (angle > above) above += kTwoPi;
    while (angle <= above - kTwoPi) above -= kTwoPi;
    while (angle < below) below -= kTwoPi;
    while (angle >= below + kTwoPi) below += kTwoPi;
}

// The per-increment inputs of the smoothed rates (0.05 s and 0.5 s, weights w), as a loop
// over arrays (vectorised): what each step keeps (1 - w) and adds (w * rate), so that the
// recurrence is one multiply-add per step.
struct Smoothing {
    double fastKeep[kBatch], fastAdd[kBatch], slowKeep[kBatch], slowAdd[kBatch];
};

// min(1, w) written out (std::min is not inlined into smoothingInputs(), which has its own
// optimisation options); a NaN gives 1, as std::min(1.0, w) does.
__attribute__((always_inline)) inline double atMostOne(double w) { return w < 1.0 ? w : 1.0; }
__attribute__((always_inline)) inline double fastWeight(double dt) { return atMostOne(dt * 20.0); }
__attribute__((always_inline)) inline double slowWeight(double dt) { return atMostOne(dt * 2.0); }

// no-trapping-math lets GCC turn the minimum (atMostOne) into a blend and vectorise the loop,
// as in cleanRunIncrements(); the values are the same.
__attribute__((target_clones("arch=x86-64-v3", "default"), optimize("no-trapping-math"))) void smoothingInputs(
    const IncrementBatch& inc, Smoothing& out) {
    for (std::size_t i = 0; i < inc.n; ++i) {
        const double rate = inc.measured[i] / inc.dt[i];
        const double fast = fastWeight(inc.dt[i]), slow = slowWeight(inc.dt[i]);
        out.fastKeep[i] = 1.0 - fast;
        out.fastAdd[i] = fast * rate;
        out.slowKeep[i] = 1.0 - slow;
        out.slowAdd[i] = slow * rate;
    }
}

}  // namespace

// Stage 2: classify each increment (direction or dead band; reference crossing) and add
// runs of like increments with register accumulators. Cloned for AVX2 machines: the
// recurrences are then one fused multiply-add per step.
__attribute__((target_clones("arch=x86-64-v3", "default"))) void Estimator::accumulate(const IncrementBatch& inc) {
    signed char direction[kBatch];
    bool crossing[kBatch];
    Smoothing sm;
    smoothingInputs(inc, sm);
    const double deadBand = options_.deadBandRate_rad_s;
    const bool excludeAcceleration = options_.excludeAcceleration;
    // The classification is a recurrence through the smoothed rates and the turn angle. It
    // runs on local copies of that state, which stay in registers: the members would be
    // stored and reloaded every increment, since a store to the byte arrays may alias them.
    ClassifierState st = classifier_;
    double posDiffSq = pos_.angleSecondDiffSq, posDiffs = pos_.angleSecondDiffs;
    double negDiffSq = neg_.angleSecondDiffSq, negDiffs = neg_.angleSecondDiffs;
    for (std::size_t i = 0; i < inc.n; ++i) {
        const double above = st.turnAbove, below = st.turnBelow;
        st.turnAngle += inc.measured[i];
        updateTurnBounds(st.turnAngle, st.turnBelow, st.turnAbove);
        // Two smoothed rates (0.05 s and 0.5 s): they part while the table accelerates. Until
        // their own weights take over they are the plain mean of the rates so far, so that
        // neither starts from one reading's noise (that would look like a ramp).
        double fastKeep = sm.fastKeep[i], fastAdd = sm.fastAdd[i], slowKeep = sm.slowKeep[i], slowAdd = sm.slowAdd[i];
        if (st.rateSamples < kRateWarmup) {
            const double k = 1.0 / static_cast<double>(++st.rateSamples);
            const double fast = std::max(fastWeight(inc.dt[i]), k), slow = std::max(slowWeight(inc.dt[i]), k);
            const double rate = inc.measured[i] / inc.dt[i];
            fastKeep = 1.0 - fast;
            fastAdd = fast * rate;
            slowKeep = 1.0 - slow;
            slowAdd = slow * rate;
        }
        st.fastRate = fastKeep * st.fastRate + fastAdd;
        st.slowRate = slowKeep * st.slowRate + slowAdd;
        // The dead band and the direction follow the smoothed rate: one reading's noise (5" on a
        // 36" step) must not cut the data, and a coarse encoder may read no step at all.
        const bool slow = std::abs(st.fastRate) < deadBand;
        // The smoothed rates differ by noise too: white readings of sigma_e give the
        // difference a spread of about (20 - 2)/s * sigma_e (sigma_e^2 = 1/6 of the second
        // difference's variance). The threshold stays well clear of it (8 of that spread), so
        // a steady table with a noisy or coarse encoder is never taken for an accelerating one.
        // (The floor's square root is taken only when the 2 % test fires: it costs a few ns.)
        const double parting = std::abs(st.fastRate - st.slowRate);
        const bool accelerating = excludeAcceleration && parting > 0.02 * std::abs(st.slowRate) &&
                                  parting > 8.0 * 18.0 * std::sqrt(st.secondDiffVar * (1.0 / 6.0));
        direction[i] = slow || accelerating ? 0 : (st.fastRate > 0 ? 1 : -1);
        if (direction[i] != 0 && st.lastKeptDt > 0.0 && std::abs(inc.dt[i] - st.lastKeptDt) < 1e-6 * st.lastKeptDt) {
            const double d2 = inc.measured[i] - st.lastKeptMeasured;
            if (direction[i] > 0) {
                posDiffSq += d2 * d2;
                posDiffs += 1.0;
            } else {
                negDiffSq += d2 * d2;
                negDiffs += 1.0;
            }
            double weight = slowWeight(inc.dt[i]);
            if (st.secondDiffSamples < kRateWarmup)
                weight = std::max(weight, 1.0 / static_cast<double>(++st.secondDiffSamples));
            st.secondDiffVar = (1.0 - weight) * st.secondDiffVar + weight * (d2 * d2);
        }
        st.lastKeptMeasured = inc.measured[i];
        st.lastKeptDt = direction[i] != 0 ? inc.dt[i] : 0.0;
        if (accelerating && !st.accelerating && st.lastDirection != 0) {
            // The smoothed rates part only some tens of ms into a ramp: take back the
            // increments of that lead-in too, those of this batch and those already added.
            const std::size_t guard =
                std::max<std::size_t>(1, static_cast<std::size_t>(kAccelerationGuard_s / inc.dt[i]));
            std::size_t back = 0;
            for (std::size_t j = i; j > 0 && back < guard; --j, ++back) {
                if (direction[j - 1] != 0) ++excluded_;
                direction[j - 1] = 0;
                crossing[j - 1] = false;
            }
            if (back < guard) excluded_ += (st.lastDirection > 0 ? pos_ : neg_).retract(guard - back);
        }
        st.accelerating = accelerating;
        if (direction[i] != 0) st.lastDirection = direction[i];
        // A multiple of 2pi in [before, after) going up, or in (after, before] going down.
        crossing[i] = direction[i] > 0 ? st.turnAngle > above : (direction[i] < 0 && st.turnAngle < below);
    }
    classifier_ = st;
    pos_.angleSecondDiffSq = posDiffSq;
    pos_.angleSecondDiffs = posDiffs;
    neg_.angleSecondDiffSq = negDiffSq;
    neg_.angleSecondDiffs = negDiffs;
    std::size_t i = 0;
    while (i < inc.n) {
        if (direction[i] == 0) {
            ++excluded_;
            if (blockDirection_ == 0 && !haveFirstBlock_) headOpen_ = false;  // not a clean start
            closeBlocks();
            pos_.breakRun();
            neg_.breakRun();
            ++i;
            continue;
        }
        const int dir = direction[i];
        if (blockDirection_ != dir) {
            closeBlocks();
            blockDirection_ = dir;
        }
        DirectionSums& d = dir > 0 ? pos_ : neg_;
        (dir > 0 ? neg_ : pos_).breakRun();
        d.startRun();
        // Close blocks whose time is up, and open the ones this increment falls in.
        // Close the block whose time is up, and open the one this increment falls in.
        if (block_.n > 0 && inc.time[i] >= block_.end) addBlock(block_, d);
        if (block_.n == 0) {
            moveBlockTo(block_, inc.time[i]);
            block_.start = inc.time[i] - inc.dt[i];
        }
        // The run ends at the block's end, a change of direction or just after a crossing.
        // Times rise through a batch (an increment is made only when time advances), so the
        // block's end is found by bisection rather than tested at every increment.
        const std::size_t blockLimit =
            static_cast<std::size_t>(std::lower_bound(inc.time + i, inc.time + inc.n, block_.end) - inc.time);
        std::size_t j = i;
        while (j < blockLimit && direction[j] == dir && !crossing[j]) ++j;
        if (j < blockLimit && direction[j] == dir) ++j;  // a crossing: it ends the run
        SegmentSums seg;
        accumulateSegment(inc, i, j, seg);
        NormalSums& t = d.total;
        for (std::size_t k = 0; k < t.hh.size(); ++k) t.hh[k] += seg.hh[k];
        for (std::size_t k = 0; k < kColumns; ++k) t.hy[k] += seg.hy[k];
        t.yy += seg.yy;
        t.count += static_cast<double>(j - i);
        t.time += seg.hh[packedIndex(kBias, kBias)];  // sum dt
        t.angle += seg.angle;
        // The block sums H_B = sum dt*u and Y_B = sum Y are the bias column of the normal
        // sums (u[kBias] = 1), and the time-weighted ones the drift column (u[kDrift] = tau),
        // so they come for free.
        for (std::size_t k = 0; k < kColumns; ++k) {
            block_.h[k] += seg.hh[packedIndex(k, kBias)];
            block_.ht[k] += seg.hh[packedIndex(k, kDrift)];
        }
        block_.y += seg.hy[kBias];
        block_.yt += seg.hy[kDrift];
        block_.t += seg.hh[packedIndex(kBias, kBias)];
        block_.n += static_cast<int>(j - i);
        d.pushIncrements(inc, i, j);
        if (crossing[j - 1]) {
            if (!d.crossed) {
                d.atFirstCrossing = d.total;
                d.seamsAtFirstCrossing = d.seams.size();
                d.crossed = true;
            }
            d.atLastCrossing = d.total;
            d.seamsAtLastCrossing = d.seams.size();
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
    // Batch b's entry 0 is the last epoch of batch b - 1, already processed.
    for (std::size_t start = 0; start < n; start += kBatch)
        processBatch(pending_.time + start, pending_.angle + start, pending_.pulseAngle + start,
                     pending_.restart + start, std::min(kBatch, n - start));
}

void Estimator::process(std::span<const Epoch> epochs) {
    double angle[kBatch + 1], time[kBatch + 1], pulseAngle[kBatch + 1];
    bool restart[kBatch + 1];
    for (std::size_t start = 0; start < epochs.size(); start += kBatch) {
        const std::size_t n = std::min(kBatch, epochs.size() - start);
        const Epoch* e = epochs.data() + start;
        for (std::size_t i = 0; i < n; ++i) {
            // The epochs are read once, in order, from memory: ask for them ahead of time.
            __builtin_prefetch(e + i + kPrefetchAhead);
            angle[i + 1] = e[i].angle_rad;
            time[i + 1] = e[i].time_s;
            pulseAngle[i + 1] = static_cast<double>(e[i].pulses) * instrument_.scale_factor_rad;
            restart[i + 1] = e[i].restart;
        }
        processBatch(time, angle, pulseAngle, restart, n);
    }
}

__attribute__((target_clones("arch=x86-64-v3", "default"))) void Estimator::processBatch(double* time, double* angle,
                                                                                         const double* pulseAngle,
                                                                                         const bool* restartFlags,
                                                                                         std::size_t n) {
    double s[kBatch + 1], c[kBatch + 1], f[kBatch + 1];
    // Whether any epoch restarts: an OR over bytes, which vectorises (a search would not).
    unsigned char anyRestart = 0;
    for (std::size_t i = 1; i <= n; ++i) anyRestart |= static_cast<unsigned char>(restartFlags[i]);
    sinCosBatch(angle + 1, s + 1, c + 1, n);
    if (compensating_) {
        options_.compensation.evaluate(c + 1, s + 1, f + 1, n);
        correctForError(c + 1, s + 1, f + 1, n);
    } else {
        std::fill(f + 1, f + 1 + n, 0.0);
    }
    angle[0] = prevAngle_;
    time[0] = prevTime_;
    c[0] = prevCos_;
    s[0] = prevSin_;
    f[0] = prevF_;
    const EpochArrays arrays{time, angle, pulseAngle, c, s, f, n};
    IncrementBatch inc;
    if (!havePrev_ || anyRestart || !cleanIncrements(arrays, inc)) buildIncrements(arrays, restartFlags, inc);
    accumulate(inc);
}

void Estimator::joinSeam(Estimator& later) {
    // A chunk seam cuts one noise block in two: this estimator's open last block and the
    // later one's first. Join them, so that the triangles across the seam are counted as in
    // one pass: take the later's windows over its partial first block back out, and form the
    // windows over the joined block with the blocks on either side.
    if (blockDirection_ == 0 || block_.n == 0 || !later.haveFirstBlock_ ||
        later.firstBlockDirection_ != blockDirection_ || later.firstBlock_.end != block_.end)
        return;
    DirectionSums& mine = blockDirection_ > 0 ? pos_ : neg_;
    DirectionSums& theirs = blockDirection_ > 0 ? later.pos_ : later.neg_;
    const BlockState& first = later.firstBlock_;
    if (first.n >= 2 && first.t > 0) {
        const BlockForm f0 = later.formOf(first);
        const BlockForm* forms[kWidestTriangle] = {&f0};
        for (int k = 0; k < later.headCount_; ++k) forms[k + 1] = &later.head_[static_cast<std::size_t>(k)];
        for (std::size_t family = 0; family < kTriangleWidths.size(); ++family)
            if (later.headCount_ >= kTriangleWidths[family] - 1)
                addTriangle(theirs.triangles[family], forms, kTriangleWidths[family], -1.0);
    }
    for (std::size_t i = 0; i < 4; ++i) {
        block_.h[i] += first.h[i];
        block_.ht[i] += first.ht[i];
    }
    block_.y += first.y;
    block_.yt += first.yt;
    block_.t += first.t;
    block_.n += first.n;
    const bool headOpen = headOpen_;
    headOpen_ = false;  // the joined block is not this estimator's first
    addBlock(block_, mine);
    headOpen_ = headOpen;
    // Windows ending on the later's next blocks that reach back across the seam: those ending
    // on its j-th block after the joined one are at least j + 2 blocks wide.
    for (int j = 0; j < later.headCount_ && recentCount_ > 0; ++j)
        addForm(later.head_[static_cast<std::size_t>(j)], mine, j + 2);
}

void Estimator::mergeLater(const Estimator& later) {
    Estimator flushedLater = later;
    flushedLater.flush();
    flush();
    joinSeam(flushedLater);
    closeBlocks();
    pos_.mergeLater(flushedLater.pos_);
    neg_.mergeLater(flushedLater.neg_);
    // Go on with the later's open block (closed by result() or the next merge's seam).
    block_ = flushedLater.block_;
    blockDirection_ = flushedLater.blockDirection_;
    recent_ = flushedLater.recent_;
    recentCount_ = flushedLater.recentCount_;
    epochs_ += later.epochs_;
    excluded_ += later.excluded_;
    // Continue from the later estimator's last epoch, so that streaming can go on.
    havePrev_ = later.havePrev_;
    prevAngle_ = later.prevAngle_;
    prevTime_ = later.prevTime_;
    prevCos_ = later.prevCos_;
    prevSin_ = later.prevSin_;
    prevF_ = later.prevF_;
    // (The acceleration flag and the last direction stay this estimator's, as they always have.)
    const bool accelerating = classifier_.accelerating;
    const int lastDirection = classifier_.lastDirection;
    classifier_ = later.classifier_;
    classifier_.accelerating = accelerating;
    classifier_.lastDirection = lastDirection;
}

double boundaryTaperIncrements(double shortest, double longest, double scaleFactor, double tilt, double encoderNoise) {
    // The ramp was sized for the pulse quantisation (Q^2/12 per reading); a reading noise on
    // the angle adds (sin(theta)*sigma_e)^2 to the ends' error. Lengthening the ramp in
    // proportion keeps their cost the same, up to twice the noise block: a longer ramp leaks
    // more of the encoder's higher harmonics (~ramp/T), but below the noise it saves.
    const double q2 = scaleFactor * scaleFactor / 12.0;
    const double e = std::sin(tilt) * encoderNoise;
    return std::clamp(shortest * (1.0 + e * e / q2), shortest, std::max(shortest, longest));
}

std::size_t Estimator::taperFor(double encoderNoise_rad) const {
    return static_cast<std::size_t>(boundaryTaperIncrements(minTaper_, pos_.taperLength, instrument_.scale_factor_rad,
                                                            instrument_.tilt_rad, encoderNoise_rad));
}

DirectionFit Estimator::solve(const DirectionSums& d) const {
    DirectionFit fit;
    if (d.angleSecondDiffs > 0) fit.encoderNoise_rad = std::sqrt(d.angleSecondDiffSq / (6.0 * d.angleSecondDiffs));
    std::vector<TaperedEnd> runEnds;
    const NormalSums w = d.taperedWindow(options_.wholeTurns, taperFor(fit.encoderNoise_rad), &runEnds);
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
    const ActiveMatrix a = symmetric(w.hh, active);
    const ActiveVector b = vec(w.hy, active);
    const Eigen::LDLT<ActiveMatrix> ldlt(a);
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-13)) {
        fit.problem = "the angle coverage does not determine the azimuth (singular normal equations)";
        return fit;
    }
    const ActiveVector x = ldlt.solve(b);
    const ActiveMatrix aInv = ldlt.solve(ActiveMatrix::Identity(active.k, active.k));

    const double x0 = x(0), x1 = x(1);
    fit.x = {x0, x1};
    const double norm2 = x0 * x0 + x1 * x1;
    double phi = std::atan2(x1, x0);
    if (phi < 0) phi += kTwoPi;
    fit.azimuth_rad = phi >= kTwoPi ? 0.0 : phi;
    fit.earthRateRatio = std::sqrt(norm2) / horizontalScale_;
    for (int i = 2; i < active.k; ++i) {
        if (active.cols[i] == kBias) fit.bias_rad_s = x(i);
        if (active.cols[i] == kDrift) fit.drift_rad_s2 = x(i) / kDriftTimeScale;
    }
    const double weightedResidual = std::max(0.0, w.yy - dot(x, b));
    fit.residualRms_rad = std::sqrt(weightedResidual / w.count * (w.time / w.count));

    // Noise levels from the three triangle widths (see the header comment and noiseLevels()).
    std::array<BlockMoments, kTriangleWidths.size()> moments;
    for (std::size_t f = 0; f < moments.size(); ++f) moments[f] = blockMoments(d.triangles[f], active, x, aInv);
    NoiseLevels levels = noiseLevels(moments);
    if (levels.resolved) {
        fit.noiseSource = DirectionFit::NoiseSource::Residuals;
    } else if (options_.fallbackArw_rad_sqrt_s > 0) {
        levels = readingLevels(moments, options_.fallbackArw_rad_sqrt_s * options_.fallbackArw_rad_sqrt_s);
        fit.noiseSource = DirectionFit::NoiseSource::Instrument;
    } else {
        // Attribute all of the widest windows' variance to white rate noise: an upper bound.
        const BlockMoments* m = nullptr;
        for (const BlockMoments& f : moments)
            if (f.blocks > 0 && f.meanTime > 0) m = &f;
        levels = readingLevels(moments, m ? m->meanSquare / m->meanTime : weightedResidual / w.count);
        fit.noiseSource = DirectionFit::NoiseSource::Bound;
    }
    const double n2 = std::max(0.0, levels.rate);
    fit.noiseArw_rad_sqrt_s = std::sqrt(n2);
    // The reading errors' share of Cov(X): A^-1*B*A^-1 with B = sum of the squared steps of
    // w*u (the weighted regressors) times the white level, plus the squared steps of their
    // differences times the bounded one. At each end of a run (the two ends, both sides of
    // each seam) u*u' times 1/m for a ramp of m (1 untapered) and 2/m^2 (2); inside
    // ~ d alpha^2/2 per increment on c and s for the white level (the bounded one's share
    // there is of order d alpha^4).
    ActiveMatrix ends = ActiveMatrix::Zero(active.k, active.k);
    const double inner = w.count > 0 ? 0.5 * w.angle * w.angle / w.count : 0.0;
    ends(0, 0) += levels.white * inner;
    ends(1, 1) += levels.white * inner;
    for (const TaperedEnd& e : runEnds) {
        const double u[kColumns] = {e.edge.c, e.edge.s, 1.0, e.edge.tau};
        const double level = levels.white * e.weight + levels.bounded * 2.0 * e.weight * e.weight;
        for (int i = 0; i < active.k; ++i)
            for (int j = 0; j < active.k; ++j) ends(i, j) += level * u[active.cols[i]] * u[active.cols[j]];
    }
    const ActiveMatrix readCov = aInv * ends * aInv;
    const double c00 = n2 * aInv(0, 0) + readCov(0, 0), c01 = n2 * aInv(0, 1) + readCov(0, 1),
                 c11 = n2 * aInv(1, 1) + readCov(1, 1);
    fit.cov << c00, c01, c01, c11;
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
        combined.encoderNoise_rad = std::hypot(p.encoderNoise_rad, n.encoderNoise_rad) / std::sqrt(2.0);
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
    r.encoderNoise_rad = main->encoderNoise_rad;
    return r;
}

FindResult estimate(std::span<const Epoch> epochs, const Site& site, const Instrument& instrument,
                    const EstimatorOptions& options) {
    Estimator est(site, instrument, options);
    est.add(epochs);
    return est.result();
}

}  // namespace nf
