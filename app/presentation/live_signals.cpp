#include "app/presentation/live_signals.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/units.h"

namespace nf::op {

namespace {

constexpr std::size_t kFeedChunk = 4096;  // epochs handed to the residual series at a time
static_assert(LiveSignals::kConvergenceCapacity % 2 == 0, "thinning keeps every other point");

std::string validateConfig(const LiveSignalsConfig& c) {
    if (std::string e = validate(c.site); !e.empty()) return e;
    if (std::string e = validate(c.instrument); !e.empty()) return e;
    if (!(c.window_s >= LiveSignals::kMinWindow_s && c.window_s <= LiveSignals::kMaxWindow_s))
        return "live plot window: must be in [" + std::to_string(LiveSignals::kMinWindow_s) + ", " +
               std::to_string(LiveSignals::kMaxWindow_s) + "] s";
    if (!(c.rateBlock_s > 0.0 && c.rateBlock_s <= 1.0)) return "live rate block: must be in (0, 1] s";
    if (!(c.residualBlock_s > 0.0 && c.residualBlock_s <= c.window_s))
        return "live residual block: must be in (0, window] s";
    return {};
}

}  // namespace

LiveFrame LiveSnapshot::frame() const {
    LiveFrame f;
    f.gyroRate = {rateT, gyroRate};
    f.tableRate = {rateT, tableRate};
    f.tableAngle = {angleT, angle};
    f.residual = {residualT, residual};
    f.convergence = {convT, convAzimuth, convSigma};
    f.latest_s = latest_s;
    f.window_s = window_s;
    return f;
}

void LiveSignals::Buffer::trimBefore(double time) {
    const auto v = t.view();
    const auto n = static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), time) - v.begin());
    t.popFront(n);
    y.popFront(n);
}

LiveSignals::LiveSignals() { reset(config_); }
LiveSignals::~LiveSignals() = default;

std::string LiveSignals::reset(const LiveSignalsConfig& config) {
    if (std::string e = validateConfig(config); !e.empty()) return e;
    config_ = config;
    builder_ = EpochBuilder(config.instrument.counts_per_turn);
    const double rate = config.instrument.sample_rate_hz;
    residualIncrements_ = std::max(1, static_cast<int>(std::lround(config.residualBlock_s * rate)));
    started_ = false;
    t0_ = latest_ = 0.0;
    prev_ = {};
    ++revision_;
    blockStart_ = blockDt_ = blockAngle_ = 0.0;
    blockPulses_ = 0;

    // Capacities from the window: 5 % over nominal in case the board clock runs fast, plus
    // a few points for the partial blocks at breaks.
    const auto blocks = static_cast<std::size_t>(std::ceil(1.05 * config.window_s / config.rateBlock_s)) + 16;
    gyro_.reset(blocks);
    tableRateY_.reset(blocks);
    angle_.reset(blocks);
    epochs_.reset(static_cast<std::size_t>(std::ceil(1.05 * config.window_s * rate)) + 16);
    std::vector<Epoch>().swap(fresh_);
    fresh_.reserve(kFeedChunk);

    series_.reset();
    fit_ = {};
    pending_.reset();
    lastRefit_ = 0.0;
    seriesPoints_ = 0;
    std::vector<double>().swap(residualT_);
    std::vector<double>().swap(residualY_);
    const auto residualPoints = static_cast<std::size_t>(std::ceil(config.window_s / config.residualBlock_s)) + 4;
    residualT_.reserve(residualPoints);
    residualY_.reserve(residualPoints);

    std::vector<double>().swap(convT_);
    std::vector<double>().swap(convAz_);
    std::vector<double>().swap(convSigma_);
    for (auto* v : {&convT_, &convAz_, &convSigma_}) v->reserve(kConvergenceCapacity + 1);
    estimates_ = 0;
    stride_ = 1;
    tailTemporary_ = false;
    return {};
}

void LiveSignals::closeRateBlock(const Epoch& end) {
    if (blockDt_ <= 0.0) return;
    const double mid = 0.5 * (blockStart_ + end.time_s) - t0_;
    gyro_.push(mid, static_cast<double>(blockPulses_) * config_.instrument.scale_factor_rad / blockDt_);
    tableRateY_.push_back(blockAngle_ / blockDt_);
    angle_.push(end.time_s - t0_, units::wrapTwoPi(end.angle_rad));
    blockDt_ = blockAngle_ = 0.0;
    blockPulses_ = 0;
}

void LiveSignals::addSamples(std::span<const Sample> samples) {
    if (samples.empty()) return;
    // A block closes once it spans the nominal block length (half an interval early, so
    // that rounding of the board clock cannot push it to one more increment).
    const double closeAt = config_.rateBlock_s - 0.5 / config_.instrument.sample_rate_hz;
    bool any = false;
    for (const Sample& s : samples) {
        Epoch e;
        if (!builder_.push(s, e)) continue;
        any = true;
        if (!started_) {
            started_ = true;
            t0_ = e.time_s;
        } else {
            const double dt = e.time_s - prev_.time_s;
            if (e.restart || dt > kBreak_s) {
                // Not bridged: the block so far is closed at the last epoch before the break.
                closeRateBlock(prev_);
                e.restart = true;
            } else {
                if (blockDt_ == 0.0) blockStart_ = prev_.time_s;
                blockDt_ += dt;
                blockAngle_ += e.angle_rad - prev_.angle_rad;
                blockPulses_ += e.pulses;
                if (blockDt_ >= closeAt) closeRateBlock(e);
            }
        }
        prev_ = e;
        latest_ = e.time_s - t0_;
        epochs_.push_back(e);
        if (series_) {
            fresh_.push_back(e);
            if (fresh_.size() == kFeedChunk) feedResiduals();
        }
    }
    if (!any) return;
    ++revision_;

    const double from = latest_ - config_.window_s;
    const std::size_t before = gyro_.t.size();
    gyro_.trimBefore(from);
    tableRateY_.popFront(before - gyro_.t.size());
    angle_.trimBefore(from);
    std::size_t old = 0;
    while (old < epochs_.size() && epochs_[old].time_s - t0_ < from) ++old;
    epochs_.popFront(old);

    if (pending_ && latest_ - lastRefit_ >= kMinRefit_s) {
        const FindResult r = *pending_;
        refit(r);
    } else if (series_ && latest_ - lastRefit_ >= config_.window_s) {
        // No new estimate for a whole window: refit with the same one, which also bounds
        // what the residual series has accumulated.
        const FindResult r = fit_;
        refit(r);
    } else if (series_) {
        feedResiduals();
        rebuildResidualView();
    }
}

void LiveSignals::feedResiduals() {
    if (!series_ || fresh_.empty()) return;
    series_->add(fresh_);
    fresh_.clear();
}

void LiveSignals::refit(const FindResult& result) {
    fit_ = result;
    pending_.reset();
    fresh_.clear();
    // The fit's drift column counts from the estimator's time origin, its first epoch: the
    // first sample here, when fed the session's recorded samples.
    series_ = std::make_unique<ResidualSeries>(config_.site, config_.instrument, config_.options, result, t0_,
                                               residualIncrements_);
    // The window's epochs are contiguous in the buffer: one pass, O(window).
    series_->add(epochs_.view());
    lastRefit_ = latest_;
    rebuildResidualView();
}

void LiveSignals::rebuildResidualView() {
    const std::vector<ResidualPoint> points = series_->points();
    seriesPoints_ = points.size();
    residualT_.clear();
    residualY_.clear();
    const double from = latest_ - config_.window_s;
    for (const ResidualPoint& p : points) {
        const double t = p.time_s - t0_;
        if (t < from) continue;
        residualT_.push_back(t);
        residualY_.push_back(p.residual_rad_s);
    }
}

void LiveSignals::addEstimate(const FindResult& result) {
    if (!result.valid || !started_) return;
    addConvergencePoint(result.azimuth_rad, result.sigma_rad);
    ++revision_;
    if (!series_ || latest_ - lastRefit_ >= kMinRefit_s) {
        refit(result);
    } else {
        pending_ = result;
    }
}

void LiveSignals::addConvergencePoint(double azimuth, double sigma) {
    if (tailTemporary_) {
        convT_.pop_back();
        convAz_.pop_back();
        convSigma_.pop_back();
        tailTemporary_ = false;
    }
    // Continuous across 0/360: each azimuth is taken nearest the previous one.
    double a = units::wrapTwoPi(azimuth);
    if (!convAz_.empty()) a = convAz_.back() + std::remainder(a - convAz_.back(), kTwoPi);
    const bool onStride = estimates_ % stride_ == 0;
    ++estimates_;
    convT_.push_back(latest_);
    convAz_.push_back(a);
    convSigma_.push_back(sigma);
    tailTemporary_ = !onStride;
    // Keep the latest in [0, 2pi) by shifting the whole (continuous) series by a turn.
    if (a < 0.0 || a >= kTwoPi) {
        const double shift = units::wrapTwoPi(a) - a;
        for (double& v : convAz_) v += shift;
    }
    const std::size_t permanent = convT_.size() - (tailTemporary_ ? 1 : 0);
    if (permanent >= kConvergenceCapacity) {
        const double lastT = convT_.back(), lastAz = convAz_.back(), lastSigma = convSigma_.back();
        // Keep the even ones (estimates at multiples of 2*stride), and the temporary tail.
        std::size_t out = 0;
        for (std::size_t i = 0; i < convT_.size(); ++i) {
            if (i < permanent && i % 2 != 0) continue;
            convT_[out] = convT_[i];
            convAz_[out] = convAz_[i];
            convSigma_[out] = convSigma_[i];
            ++out;
        }
        convT_.resize(out);
        convAz_.resize(out);
        convSigma_.resize(out);
        stride_ *= 2;
        // The capacity is even, so a permanent latest point was odd-indexed and has gone:
        // it stays visible as the temporary tail.
        if (!tailTemporary_) {
            convT_.push_back(lastT);
            convAz_.push_back(lastAz);
            convSigma_.push_back(lastSigma);
            tailTemporary_ = true;
        }
    }
}

SeriesView LiveSignals::gyroRate() const { return gyro_.view(); }
SeriesView LiveSignals::tableRate() const { return {gyro_.t.view(), tableRateY_.view()}; }
SeriesView LiveSignals::tableAngle() const { return angle_.view(); }
SeriesView LiveSignals::residual() const { return {residualT_, residualY_}; }
ConvergenceView LiveSignals::convergence() const { return {convT_, convAz_, convSigma_}; }

LiveFrame LiveSignals::frame() const {
    LiveFrame f;
    f.gyroRate = gyroRate();
    f.tableAngle = tableAngle();
    f.tableRate = tableRate();
    f.residual = residual();
    f.convergence = convergence();
    f.latest_s = latest_;
    f.window_s = config_.window_s;
    return f;
}

LiveSnapshot LiveSignals::snapshot() const {
    auto copy = [](std::span<const double> s) { return std::vector<double>(s.begin(), s.end()); };
    LiveSnapshot s;
    s.rateT = copy(gyro_.t.view());
    s.gyroRate = copy(gyro_.y.view());
    s.tableRate = copy(tableRateY_.view());
    s.angleT = copy(angle_.t.view());
    s.angle = copy(angle_.y.view());
    s.residualT = residualT_;
    s.residual = residualY_;
    s.convT = convT_;
    s.convAzimuth = convAz_;
    s.convSigma = convSigma_;
    s.latest_s = latest_;
    s.window_s = config_.window_s;
    return s;
}

std::size_t LiveSignals::memoryBytes() const {
    auto vec = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    std::size_t bytes = sizeof(*this) + gyro_.memoryBytes() + tableRateY_.memoryBytes() + angle_.memoryBytes() +
                        epochs_.memoryBytes() + vec(fresh_) + vec(residualT_) + vec(residualY_) + vec(convT_) +
                        vec(convAz_) + vec(convSigma_);
    // The residual series keeps its closed points (a vector, at most twice its size).
    if (series_) bytes += sizeof(ResidualSeries) + 2 * seriesPoints_ * sizeof(ResidualPoint);
    return bytes;
}

}  // namespace nf::op
