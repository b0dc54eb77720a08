// Live signal buffers, against an independent computation: counters synthesized here from
// the analytic table motion and gyro signal (eq. 1 integrated in closed form), started near
// their 32-bit wrap, with dropped frames; the plotted rates, angle, time, residual and
// convergence are checked against the closed forms, and memory against one hour at 1 kHz.
#include <gtest/gtest.h>

#include <malloc.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "app/presentation/live_signals.h"
#include "core/constants.h"

namespace nf::op {
namespace {

constexpr double kRate = 10.0 * kDegToRad;  // table rate
constexpr double kLat = 30.0 * kDegToRad;

LiveSignalsConfig config(double window = 60.0) {
    LiveSignalsConfig c;
    c.site.latitude_rad = kLat;
    c.instrument.tilt_rad = 30.0 * kDegToRad;
    c.instrument.table_rate_rad_s = kRate;
    c.window_s = window;
    return c;
}

// The board, by hand: at sample i (t = i ms) the encoder has counted round(E0 + Omega*t)
// and the gyro floor(integral of eq. (1) / Q) pulses. Counters, clock and sequence start
// just below their 32-bit wrap.
struct Board {
    Instrument ins;
    double azimuth = 0.0;    // true phi
    bool earth = true;       // include the Earth rate
    double gyroExtra = 0.0;  // a constant extra input rate (for a plain rate test)
    std::uint32_t seq0 = 0xFFFFFF00u, time0 = 0xFFFFF000u, gyro0 = 0xFFFFFFF0u;
    std::int64_t encoder0 = -100;  // 0xFFFFFF9C: the raw count wraps to 0 at once
    double counts(double t) const { return kRate * t * static_cast<double>(ins.counts_per_turn) / kTwoPi; }
    double alpha(double t) const {  // the encoder's angle (unwrapped), rad
        return (static_cast<double>(encoder0) + std::round(counts(t))) * kTwoPi /
               static_cast<double>(ins.counts_per_turn);
    }
    double trueAlpha(double t) const {
        return static_cast<double>(encoder0) * kTwoPi / static_cast<double>(ins.counts_per_turn) + kRate * t;
    }
    double gyroAngle(double t) const {  // integral of the input rate from 0 to t
        const double st = std::sin(ins.tilt_rad), ct = std::cos(ins.tilt_rad);
        double a = (kRate * st + gyroExtra) * t;
        if (earth) {
            a += kEarthRate * std::sin(kLat) * st * t;
            a += kEarthRate * std::cos(kLat) * ct *
                 (std::sin(trueAlpha(t) + azimuth) - std::sin(trueAlpha(0) + azimuth)) / kRate;
        }
        return a;
    }
    Sample at(std::uint64_t i) const {
        const double t = static_cast<double>(i) * 1e-3;
        Sample s;
        s.sequence = seq0 + static_cast<std::uint32_t>(i);
        s.time_us = time0 + static_cast<std::uint32_t>(i * 1000u);
        s.encoder_count = static_cast<std::uint32_t>(encoder0 + static_cast<std::int64_t>(std::round(counts(t))));
        s.gyro_count = gyro0 + static_cast<std::uint32_t>(
                                   static_cast<std::int64_t>(std::floor(gyroAngle(t) / ins.scale_factor_rad)));
        return s;
    }
    std::vector<Sample> range(std::uint64_t from, std::uint64_t to) const {
        std::vector<Sample> out;
        out.reserve(to - from);
        for (std::uint64_t i = from; i < to; ++i) out.push_back(at(i));
        return out;
    }
};

// A fit as the estimator would report it: Earth-rate vector W*(cos phi, sin phi).
FindResult fitWith(double phi, double sigma = 1e-3) {
    FindResult r;
    r.valid = true;
    r.azimuth_rad = phi;
    r.sigma_rad = sigma;
    r.positive.valid = true;
    const double w = kEarthRate * std::cos(kLat) * std::cos(30.0 * kDegToRad);
    r.positive.x[0] = w * std::cos(phi);
    r.positive.x[1] = w * std::sin(phi);
    r.positive.azimuth_rad = phi;
    r.positive.sigma_rad = sigma;
    return r;
}

TEST(LiveSignals, RatesAngleAndTimeMatchTheCountersAcrossWrapAndDroppedFrames) {
    LiveSignals live;
    ASSERT_EQ(live.reset(config()), "");
    Board board;
    board.ins = live.config().instrument;
    board.earth = false;
    board.gyroExtra = 0.3 * kDegToRad;  // rate = Omega*sin(theta) + 0.3 deg/s, constant
    // 20 s; every 37th frame lost and a run of 25 (the sequence counter says so).
    std::vector<Sample> samples;
    std::vector<std::uint64_t> kept;
    for (std::uint64_t i = 0; i <= 20000; ++i) {
        if ((i % 37 == 5) || (i >= 7000 && i < 7025)) continue;
        samples.push_back(board.at(i));
        kept.push_back(i);
    }
    // Delivered in uneven batches, as a serial link would.
    for (std::size_t k = 0; k < samples.size();) {
        const std::size_t n = std::min<std::size_t>(samples.size() - k, 1 + (k * 7) % 53);
        live.addSamples(std::span<const Sample>(samples).subspan(k, n));
        k += n;
    }
    EXPECT_EQ(live.link().dropped, 20001u - samples.size());
    // Board time from the first sample, across the clock's wrap (at ~4.1 s).
    // (The epoch builder's clock is absolute, ~4.3e6 s here: ns resolution.)
    EXPECT_NEAR(live.latestTime(), 20.0, 1e-8);

    const double q = board.ins.scale_factor_rad;
    const double radPerCount = kTwoPi / static_cast<double>(board.ins.counts_per_turn);
    const double gyroRate = kRate * std::sin(board.ins.tilt_rad) + board.gyroExtra;

    const SeriesView g = live.gyroRate(), r = live.tableRate(), a = live.tableAngle();
    ASSERT_EQ(g.size(), r.size());
    // One block per ~10 ms (11 ms when a lost frame straddles the end, 26 ms+ at the outage).
    EXPECT_GT(g.size(), 1800u);
    EXPECT_LE(g.size(), 2000u);
    double sumG = 0.0, sumT = 0.0;
    for (std::size_t k = 0; k < g.size(); ++k) {
        if (k > 0) {
            ASSERT_GT(g.t[k], g.t[k - 1]);
        }
        // A block spans at most 10 ms plus one lost frame, or the 26 ms outage; its mean
        // rate is off by less than one pulse (one count) over its span, which is >= 9 ms.
        ASSERT_NEAR(g.y[k], gyroRate, q / 0.009) << "block " << k;
        ASSERT_NEAR(r.y[k], kRate, radPerCount / 0.009) << "block " << k;
        sumG += g.y[k];
        sumT += r.y[k];
    }
    EXPECT_NEAR(sumG / static_cast<double>(g.size()), gyroRate, 0.02 * q / 0.01);
    EXPECT_NEAR(sumT / static_cast<double>(g.size()), kRate, 0.02 * radPerCount / 0.01);

    // Angle points sit at sample instants (whole ms of board time), wrapped, and equal the
    // encoder reading there.
    ASSERT_EQ(a.size(), g.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        const double ms = a.t[k] * 1e3;
        ASSERT_NEAR(ms, std::round(ms), 1e-5);
        const double expected = std::fmod(board.alpha(a.t[k]), kTwoPi);
        ASSERT_GE(a.y[k], 0.0);
        ASSERT_LT(a.y[k], kTwoPi);
        ASSERT_NEAR(std::remainder(a.y[k] - expected, kTwoPi), 0.0, 1e-9) << "t " << a.t[k];
        // Blocks are contiguous (each starts where the last ended): rate points sit at the
        // mid-times, between the angle points.
        if (k > 0) {
            ASSERT_NEAR(g.t[k], 0.5 * (a.t[k - 1] + a.t[k]), 1e-8) << "block " << k;
        }
    }
}

TEST(LiveSignals, WindowIsBoundedAndScrolls) {
    LiveSignals live;
    ASSERT_EQ(live.reset(config(10.0)), "");
    Board board;
    board.ins = live.config().instrument;
    live.addSamples(board.range(0, 25001));
    EXPECT_NEAR(live.latestTime(), 25.0, 1e-8);
    for (const SeriesView& v : {live.gyroRate(), live.tableAngle(), live.tableRate()}) {
        ASSERT_FALSE(v.empty());
        EXPECT_GE(v.t.front(), 15.0);
        EXPECT_LT(v.t.front(), 15.02);  // full: the window reaches back 10 s
        EXPECT_NEAR(static_cast<double>(v.size()), 1000.0, 1.0);
    }
}

TEST(LiveSignals, ResidualIsTheSignalTheFitLeavesOut) {
    LiveSignals live;
    ASSERT_EQ(live.reset(config(30.0)), "");
    Board board;
    board.ins = live.config().instrument;
    board.azimuth = 226.54 * kDegToRad;
    live.addSamples(board.range(0, 45001));
    EXPECT_TRUE(live.residual().empty());  // no fit yet
    // A fit 90 degrees off: the residual is W*(cos(a + phi) - cos(a + phi_fit)), which the
    // 1 s block means integrate in closed form.
    const double off = board.azimuth + 90.0 * kDegToRad;
    live.addEstimate(fitWith(off));
    const double w = kEarthRate * std::cos(kLat) * std::cos(board.ins.tilt_rad);
    const auto blockMean = [&](double mid, double phiFit) {
        const double a0 = board.trueAlpha(mid - 0.5), a1 = board.trueAlpha(mid + 0.5);
        return w / kRate *
               ((std::sin(a1 + board.azimuth) - std::sin(a0 + board.azimuth)) -
                (std::sin(a1 + phiFit) - std::sin(a0 + phiFit)));
    };
    // Quantisation over a 1 s block: under one pulse of the gyro, and one encoder count
    // (times sin(theta) < 1) in the table-rate term taken out.
    const double tol = board.ins.scale_factor_rad + kTwoPi / static_cast<double>(board.ins.counts_per_turn);
    const double q = board.ins.scale_factor_rad;
    SeriesView res = live.residual();
    // The window is 30 s: 30 whole blocks (a partial one at the end).
    ASSERT_GE(res.size(), 30u);
    ASSERT_LE(res.size(), 31u);
    EXPECT_GE(res.t.front(), 15.0);
    double peak = 0.0;
    for (std::size_t k = 0; k + 1 < res.size(); ++k) {
        // One pulse of quantisation over a 1 s block at most, and the encoder's count.
        ASSERT_NEAR(res.y[k], blockMean(res.t[k], off), tol) << "t " << res.t[k];
        peak = std::max(peak, std::abs(res.y[k]));
    }
    EXPECT_GT(peak, 0.9 * w);  // the test has teeth: the residual carries the whole signal

    // The right fit 0.1 s later waits (at most ~2 Hz of refits)...
    live.addSamples(board.range(45001, 45101));
    live.addEstimate(fitWith(board.azimuth));
    res = live.residual();
    EXPECT_GT(std::abs(res.y[res.size() / 2]), 10.0 * q);
    // ...and is applied once 0.5 s of board time has passed: only quantisation is left.
    live.addSamples(board.range(45101, 45601));
    res = live.residual();
    ASSERT_GE(res.size(), 30u);
    for (std::size_t k = 0; k + 1 < res.size(); ++k) ASSERT_LT(std::abs(res.y[k]), tol) << "t " << res.t[k];

    // New samples extend the residual with the same fit, without a new estimate.
    const double lastBefore = res.t[res.size() - 1];
    live.addSamples(board.range(45601, 48601));
    res = live.residual();
    EXPECT_GT(res.t[res.size() - 1], lastBefore + 2.5);
    EXPECT_GE(res.t.front(), live.latestTime() - 30.0);
}

TEST(LiveSignals, ConvergenceIsContinuousThinnedAndEndsAtTheLatest) {
    LiveSignals live;
    ASSERT_EQ(live.reset(config()), "");
    Board board;
    board.ins = live.config().instrument;
    // One sample per estimate, a second apart on the board clock (a break each time).
    const int n = 5000;
    std::vector<double> truthAz(n);
    for (int k = 0; k < n; ++k) {
        Sample s = board.at(static_cast<std::uint64_t>(k) * 1000u);
        s.sequence = board.seq0 + static_cast<std::uint32_t>(k);
        live.addSamples({&s, 1});
        // Hovering about north: 359.9 deg, 0.1 deg alternately.
        truthAz[k] = (k % 2 == 0 ? 359.9 : 0.1) * kDegToRad;
        live.addEstimate(fitWith(truthAz[k], 1.0 / (k + 1)));
    }
    live.addEstimate(FindResult{});  // invalid: ignored
    const ConvergenceView c = live.convergence();
    ASSERT_LE(c.size(), LiveSignals::kConvergenceCapacity);
    ASSERT_GE(c.size(), LiveSignals::kConvergenceCapacity / 2);
    // The latest estimate is the last point, in [0, 2pi).
    EXPECT_NEAR(c.t.back(), n - 1.0, 1e-6);
    EXPECT_NEAR(c.azimuth.back(), truthAz[n - 1], 1e-9);
    EXPECT_DOUBLE_EQ(c.sigma.back(), 1.0 / n);
    // Evenly thinned, in time order, and continuous across north (no 360 deg jumps).
    const double step = c.t[1] - c.t[0];
    EXPECT_GE(step, 2.0);
    for (std::size_t k = 1; k < c.size(); ++k) {
        ASSERT_GT(c.t[k], c.t[k - 1]);
        if (k + 1 < c.size()) {
            ASSERT_NEAR(c.t[k] - c.t[k - 1], step, 1e-6);
        }
        ASSERT_LT(std::abs(c.azimuth[k] - c.azimuth[k - 1]), 1.0 * kDegToRad);
        // Each point is the estimate made at its time (t = k s is the k-th estimate).
        const auto index = static_cast<std::size_t>(std::lround(c.t[k]));
        ASSERT_NEAR(std::remainder(c.azimuth[k] - truthAz[index], kTwoPi), 0.0, 1e-9);
        ASSERT_DOUBLE_EQ(c.sigma[k], 1.0 / (index + 1));
    }
}

TEST(LiveSignals, BadConfigIsRefusedAndChangesNothing) {
    LiveSignals live;
    ASSERT_EQ(live.reset(config()), "");
    Board board;
    board.ins = live.config().instrument;
    live.addSamples(board.range(0, 2001));
    const std::size_t before = live.gyroRate().size();
    LiveSignalsConfig bad = config(0.0);
    const std::string e = live.reset(bad);
    EXPECT_NE(e.find("window"), std::string::npos) << e;
    bad = config(60.0);
    bad.instrument.sample_rate_hz = -1.0;
    EXPECT_FALSE(live.reset(bad).empty());
    bad = config(60.0);
    bad.residualBlock_s = 0.0;
    EXPECT_NE(live.reset(bad).find("residual"), std::string::npos);
    EXPECT_EQ(live.gyroRate().size(), before);
    EXPECT_NEAR(live.latestTime(), 2.0, 1e-8);
    EXPECT_DOUBLE_EQ(live.config().window_s, 60.0);
}

TEST(LiveSignals, OneHourAtOneKilohertzStaysBounded) {
    LiveSignals live;
    ASSERT_EQ(live.reset(config()), "");
    Board board;
    board.ins = live.config().instrument;
    board.azimuth = 1.0;
    const std::uint64_t total = 3'600'000;
    const std::uint64_t batch = 100;  // 10 Hz of 100-sample batches
    std::size_t full = 0, highest = 0;
    [[maybe_unused]] std::size_t heapFull = 0;
    std::vector<Sample> chunk(batch);
    for (std::uint64_t i = 0; i < total; i += batch) {
        for (std::uint64_t k = 0; k < batch; ++k) chunk[k] = board.at(i + k);
        live.addSamples(chunk);
        // A live estimate every 30 s keeps the residual path busy (every refit is O(window)).
        if ((i + batch) % 30000 == 0) live.addEstimate(fitWith(1.0 + 1e-3 * static_cast<double>(i % 7)));
        if (i + batch == 120'000) {  // two windows in: everything has filled
            full = live.memoryBytes();
            heapFull = mallinfo2().uordblks;
        }
        if (i + batch > 120'000) highest = std::max(highest, live.memoryBytes());
    }
    EXPECT_NEAR(live.latestTime(), 3599.999, 1e-8);
    // The window's epochs alone are 60 s * 1 kHz * 32 bytes: the figure is real...
    EXPECT_GT(full, 60'000u * sizeof(Epoch));
    // ...well under 20 MB, and it does not grow over the hour.
    EXPECT_LT(highest, 20'000'000u);
    EXPECT_LE(highest, full + 4096);
#ifndef NF_SANITIZED
    // Independently of memoryBytes(): the heap did not grow either (the sanitizers replace
    // the allocator, so this is checked in normal builds).
    EXPECT_LT(static_cast<double>(mallinfo2().uordblks) - static_cast<double>(heapFull), 256.0 * 1024.0);
#endif
    EXPECT_NEAR(static_cast<double>(live.gyroRate().size()), 6000.0, 2.0);
    EXPECT_EQ(live.convergence().size(), 120u);
}

}  // namespace
}  // namespace nf::op
