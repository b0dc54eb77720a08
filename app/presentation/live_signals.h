// Live signal buffers for the plots: what the board reports, reduced to a few readable time
// series over a scrolling window, in SI units. Fed on the GUI thread with the samples the
// session records and with its live estimates; the plots read spans of it at their refresh
// rate. Memory is fixed at reset() by the window and the sample rate (ring buffers), so a
// one-hour session costs no more than a one-minute one.
//
// Time is the board's: session time in seconds from the first sample, from the board clock
// differenced across wrap and lost frames by core's EpochBuilder, never host time.
//
// Why block means: at 1 kHz a single increment's gyro rate pulses*Q/dt is dominated by pulse
// quantisation (Q/dt = 0.13 deg/s for Q = 0.466"), far above the Earth-rate signal; a mean over
// a short block (10 ms) telescopes the quantisation to Q/T_B and gives one readable point per
// block. The table rate is averaged over the same blocks from encoder differences. Residuals
// use core's ResidualSeries with 1 s blocks, as the CLI and the report do.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/presentation/sliding_buffer.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/params.h"
#include "core/residuals.h"
#include "core/sample.h"

namespace nf::op {

struct LiveSignalsConfig {
    nf::Site site;
    nf::Instrument instrument;
    nf::EstimatorOptions options;  ///< as the session's estimator uses them (residuals)
    double window_s = 60.0;        ///< scrolling window kept, [kMinWindow_s, kMaxWindow_s]
    double rateBlock_s = 0.01;     ///< block of the gyro and table rate means, (0, 1] s
    double residualBlock_s = 1.0;  ///< block of the residual means, (0, window] s
};

/// One plotted series: session time (s) and value (SI), both in time order, equal length.
struct SeriesView {
    std::span<const double> t, y;
    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
};

/// The azimuth convergence: one point per live estimate, whole session.
struct ConvergenceView {
    std::span<const double> t;        ///< session time of the estimate, s
    std::span<const double> azimuth;  ///< rad, continuous (unwrapped); the latest is in [0, 2pi)
    std::span<const double> sigma;    ///< 1 sigma, rad
    std::size_t size() const { return t.size(); }
    bool empty() const { return t.empty(); }
};

/// Everything the plots read, as views (into LiveSignals or into a LiveSnapshot).
struct LiveFrame {
    SeriesView gyroRate, tableAngle, tableRate, residual;
    ConvergenceView convergence;
    double latest_s = 0.0;  ///< session time of the latest sample
    double window_s = 0.0;
};

/// Owned copies of a frame: what a paused plot keeps showing while new data arrives.
struct LiveSnapshot {
    std::vector<double> rateT, gyroRate, tableRate, angleT, angle, residualT, residual, convT, convAzimuth, convSigma;
    double latest_s = 0.0, window_s = 0.0;
    LiveFrame frame() const;
};

class LiveSignals {
public:
    static constexpr double kMinWindow_s = 1.0;
    /// The window's epochs are kept for the residual refit (32 bytes each): 600 s at 1 kHz
    /// is ~24 MB, the most a plot window should cost.
    static constexpr double kMaxWindow_s = 600.0;
    /// An increment longer than this (a reversal between the session's two runs, a long
    /// link outage) is not bridged: no rate block and no residual spans it.
    static constexpr double kBreak_s = 0.5;
    /// Residuals are refitted at most this often (board time); a later estimate waits.
    static constexpr double kMinRefit_s = 0.5;
    /// Convergence points kept; beyond it every other one is dropped (the latest is always
    /// shown), so a long session is thinned evenly instead of growing.
    static constexpr std::size_t kConvergenceCapacity = 2048;

    LiveSignals();
    ~LiveSignals();
    LiveSignals(const LiveSignals&) = delete;
    LiveSignals& operator=(const LiveSignals&) = delete;

    /// Start a new session: empty buffers sized for the config. Returns "" or, for a bad
    /// config, one line naming the problem (and then nothing changes).
    std::string reset(const LiveSignalsConfig& config);

    /// Board samples in board order (duplicates, out-of-order frames and gaps are handled as
    /// the EpochBuilder does).
    void addSamples(std::span<const nf::Sample> samples);
    /// A live estimate, timed at the latest sample: a convergence point, and the residuals
    /// are refitted with it over the window (at most every kMinRefit_s of board time; a
    /// newer estimate replaces one that is waiting). Invalid results are ignored.
    void addEstimate(const nf::FindResult& result);

    // ---- read side (views valid until the next add or reset) ----------------------------
    SeriesView gyroRate() const;    ///< rad/s, rate-block means
    SeriesView tableAngle() const;  ///< rad, wrapped [0, 2pi), at each rate block's end
    SeriesView tableRate() const;   ///< rad/s, rate-block means of encoder differences
    SeriesView residual() const;    ///< rad/s, residual-block means after the latest fit
    ConvergenceView convergence() const;
    LiveFrame frame() const;
    LiveSnapshot snapshot() const;
    double latestTime() const { return latest_; }
    bool hasData() const { return started_; }
    /// Changes whenever anything readable changes (the plots redraw only then).
    std::uint64_t revision() const { return revision_; }
    const nf::LinkGapStats& link() const { return builder_.stats(); }
    const LiveSignalsConfig& config() const { return config_; }
    /// Whether the residuals reflect an estimate (false until the first valid one).
    bool hasFit() const { return series_ != nullptr; }

    /// Heap and object bytes held: fixed by the config, not by the session length.
    std::size_t memoryBytes() const;

private:
    struct Buffer {  // one time series in a window
        SlidingBuffer<double> t, y;
        void reset(std::size_t capacity) {
            t.reset(capacity);
            y.reset(capacity);
        }
        void push(double time, double value) {
            t.push_back(time);
            y.push_back(value);
        }
        void trimBefore(double time);
        SeriesView view() const { return {t.view(), y.view()}; }
        std::size_t memoryBytes() const { return t.memoryBytes() + y.memoryBytes(); }
    };

    void closeRateBlock(const nf::Epoch& end);
    void feedResiduals();
    void refit(const nf::FindResult& result);
    void rebuildResidualView();
    void addConvergencePoint(double azimuth, double sigma);

    LiveSignalsConfig config_;
    nf::EpochBuilder builder_{1};
    int residualIncrements_ = 1;
    bool started_ = false;
    double t0_ = 0.0;      // epoch time of the first sample (board clock, s)
    double latest_ = 0.0;  // session time of the latest sample
    nf::Epoch prev_{};
    std::uint64_t revision_ = 0;

    // Rate block being accumulated.
    double blockStart_ = 0.0, blockDt_ = 0.0, blockAngle_ = 0.0;
    std::int64_t blockPulses_ = 0;

    Buffer gyro_, angle_;  // gyro_: t shared with tableRateY_
    SlidingBuffer<double> tableRateY_;

    // Residuals: the window's epochs, the series of the latest fit, its points in the window.
    SlidingBuffer<nf::Epoch> epochs_;
    std::vector<nf::Epoch> fresh_;  // epochs since the last feed (bounded: fed in chunks)
    std::unique_ptr<nf::ResidualSeries> series_;
    nf::FindResult fit_;
    std::optional<nf::FindResult> pending_;
    double lastRefit_ = 0.0;
    std::size_t seriesPoints_ = 0;
    std::vector<double> residualT_, residualY_;

    // Convergence (whole session, thinned).
    std::vector<double> convT_, convAz_, convSigma_;
    std::uint64_t estimates_ = 0;  // valid estimates seen
    std::uint64_t stride_ = 1;     // keep every stride-th estimate
    bool tailTemporary_ = false;   // the last point is the latest estimate, off the stride
};

}  // namespace nf::op
