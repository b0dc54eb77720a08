// Live plotting: min/max decimation against a brute-force reference, the Qt Charts TimePlot
// offscreen (replace, band, zoom, wheel), the LivePlotsPanel fed by LiveSignals (refreshes
// only on new data, pause, bounded point counts), and the CPU time of a full refresh.
#include <gtest/gtest.h>

#include <QApplication>
#include <QAreaSeries>
#include <QLineSeries>
#include <QChart>
#include <QChartView>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QValueAxis>
#include <QWheelEvent>
#include <QXYSeries>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "app/presentation/live_signals.h"
#include "core/constants.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/simulator.h"
#include "gui_app.h"
#include "ui/live_plots_panel.h"
#include "ui/plot/charts_time_plot.h"
#include "ui/plot/decimate.h"

#ifdef NF_SANITIZED
// fontconfig keeps a few hundred bytes of its configuration until exit, which LeakSanitizer
// reports once text has been laid out; it is the system library's, not ours.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
#endif

namespace nf::ui {
namespace {

QApplication& app() { return test::guiApp(); }

void pump() {
    // Scene changes reach the view through a queued call, the repaint through a posted
    // update request: a few rounds paint everything that is pending.
    for (int i = 0; i < 3; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents);
}

double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

// ---- decimation ---------------------------------------------------------------------------

TEST(Decimate, KeepsEveryColumnsMinAndMaxAndFewPoints) {
    std::mt19937 rng(7);
    std::normal_distribution<double> step(0.0, 1.0);
    const std::size_t n = 100000;
    std::vector<double> x(n), y(n);
    double v = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = 0.001 * static_cast<double>(i) + 0.0003 * std::sin(static_cast<double>(i));  // uneven, ascending
        v += step(rng);
        y[i] = v;
    }
    y[31337] += 1e4;  // one-sample spikes must survive
    y[77777] -= 1e4;
    y[500] = std::numeric_limits<double>::quiet_NaN();  // left out
    const double xMin = 10.0, xMax = 90.0;
    const int pixels = 640;
    const std::vector<std::size_t> kept = decimateMinMaxIndices(x.data(), y.data(), n, xMin, xMax, pixels);
    const QList<QPointF> points = decimateMinMax(x.data(), y.data(), n, xMin, xMax, pixels, 2.0);
    ASSERT_EQ(static_cast<std::size_t>(points.size()), kept.size());
    EXPECT_LE(kept.size(), 4u * pixels + 2u);
    EXPECT_GE(kept.size(), 2u * pixels);
    for (std::size_t k = 0; k < kept.size(); ++k) {
        if (k > 0) {
            ASSERT_GT(kept[k], kept[k - 1]);
        }
        ASSERT_DOUBLE_EQ(points[static_cast<qsizetype>(k)].x(), x[kept[k]]);
        ASSERT_DOUBLE_EQ(points[static_cast<qsizetype>(k)].y(), 2.0 * y[kept[k]]);  // scaled on the way
    }
    // One point beyond each end, so the line reaches the edges.
    EXPECT_LT(x[kept.front()], xMin);
    EXPECT_GT(x[kept.back()], xMax);
    // Brute force: every pixel column's extremes are among the kept points.
    std::vector<double> colMin(pixels, INFINITY), colMax(pixels, -INFINITY);
    for (std::size_t i = 0; i < n; ++i) {
        if (x[i] < xMin || x[i] > xMax || !std::isfinite(y[i])) continue;
        const int c = std::min(pixels - 1, static_cast<int>((x[i] - xMin) / (xMax - xMin) * pixels));
        colMin[c] = std::min(colMin[c], y[i]);
        colMax[c] = std::max(colMax[c], y[i]);
    }
    std::vector<double> keptMin(pixels, INFINITY), keptMax(pixels, -INFINITY);
    for (std::size_t i : kept) {
        if (x[i] < xMin || x[i] > xMax) continue;
        const int c = std::min(pixels - 1, static_cast<int>((x[i] - xMin) / (xMax - xMin) * pixels));
        keptMin[c] = std::min(keptMin[c], y[i]);
        keptMax[c] = std::max(keptMax[c], y[i]);
    }
    for (int c = 0; c < pixels; ++c) {
        ASSERT_EQ(keptMin[c], colMin[c]) << "column " << c;
        ASSERT_EQ(keptMax[c], colMax[c]) << "column " << c;
    }
    EXPECT_NE(std::find(kept.begin(), kept.end(), 31337u), kept.end());
    EXPECT_NE(std::find(kept.begin(), kept.end(), 77777u), kept.end());
}

TEST(Decimate, FewPointsPassUnchangedAndEdgeCasesAreSafe) {
    const double x[] = {0.0, 1.0, 2.0, 3.0, 4.0};
    const double y[] = {5.0, -1.0, 7.0, NAN, 2.0};
    QList<QPointF> p = decimateMinMax(x, y, 5, 0.5, 3.5, 100);
    ASSERT_EQ(p.size(), 4);  // 0 (before), 1, 2, 4 (after); 3 is NaN
    EXPECT_EQ(p[0], QPointF(0.0, 5.0));
    EXPECT_EQ(p[3], QPointF(4.0, 2.0));
    EXPECT_TRUE(decimateMinMax(x, y, 0, 0.0, 1.0, 10).isEmpty());
    EXPECT_TRUE(decimateMinMax(nullptr, nullptr, 5, 0.0, 1.0, 10).isEmpty());
    // A reversed range or no pixels still gives sorted, bounded output.
    EXPECT_LE(decimateMinMax(x, y, 5, 3.0, 1.0, 10).size(), 2);
    EXPECT_LE(decimateMinMax(x, y, 5, 0.0, 4.0, 0).size(), 6);
}

// ---- the Qt Charts plot -------------------------------------------------------------------

QList<QPointF> ramp(int n, double slope) {
    QList<QPointF> p;
    for (int i = 0; i < n; ++i) p.append({static_cast<double>(i), slope * i});
    return p;
}

TEST(ChartsTimePlot, SetPointsReplacesAndBandsAndBadIdsChangeNothing) {
    app();
    ChartsTimePlot plot;
    plot.resize(600, 300);
    plot.show();
    EXPECT_FALSE(plot.usesOpenGL());  // offscreen: raster
    EXPECT_EQ(plot.chart()->animationOptions(), QChart::NoAnimation);
    EXPECT_EQ(plot.addSeries("a", Qt::blue), 0);
    EXPECT_EQ(plot.addSeries("b", Qt::red), 1);
    EXPECT_EQ(plot.addBand("band", Qt::green), 0);
    EXPECT_EQ(plot.chart()->series().size(), 3);
    plot.setXRange(0.0, 100.0);
    plot.setPoints(0, ramp(100, 1.0));
    plot.setPoints(0, ramp(50, 2.0));  // replaces, never appends
    EXPECT_EQ(plot.points(0), ramp(50, 2.0));
    EXPECT_TRUE(plot.points(1).isEmpty());
    // The y axis follows the data.
    EXPECT_LE(plot.yMin(), 0.0);
    EXPECT_GE(plot.yMax(), 98.0);
    EXPECT_LT(plot.yMax(), 200.0);

    plot.setBand(0, ramp(10, -1.0), ramp(10, 1.0));
    EXPECT_EQ(plot.bandLower(0), ramp(10, -1.0));
    EXPECT_EQ(plot.bandUpper(0), ramp(10, 1.0));
    plot.setBand(0, ramp(3, 0.0), ramp(4, 0.0));  // edges of different length: refused
    EXPECT_EQ(plot.bandLower(0).size(), 10);
    plot.setPoints(5, ramp(3, 0.0));  // no such series: refused
    EXPECT_EQ(plot.points(0).size(), 50);
    EXPECT_EQ(plot.chart()->series().size(), 3);

    plot.setYRange(-5.0, 5.0);  // fixed
    plot.setPoints(0, ramp(50, 2.0));
    EXPECT_DOUBLE_EQ(plot.yMin(), -5.0);
    EXPECT_DOUBLE_EQ(plot.yMax(), 5.0);
    pump();
    EXPECT_GT(plot.plotWidth(), 300);
    EXPECT_LE(plot.plotWidth(), 600 * plot.devicePixelRatioF());
}

// The convergence plot gets the same points 24 times of 25 (it changes once per estimate): an
// unchanged series or band must not be replaced, since a replace re-maps the series and repaints
// the whole plot area (it was most of the GUI's CPU on xcb).
TEST(ChartsTimePlot, TheSamePointsAgainAreNotReplaced) {
    app();
    ChartsTimePlot plot;
    plot.resize(600, 300);
    plot.show();
    plot.addSeries("a", Qt::blue);
    plot.addBand("band", Qt::green);
    plot.setXRange(0.0, 100.0);
    auto* line = qobject_cast<QXYSeries*>(plot.chart()->series().at(0));
    auto* area = qobject_cast<QAreaSeries*>(plot.chart()->series().at(1));
    ASSERT_NE(line, nullptr);
    ASSERT_NE(area, nullptr);
    QSignalSpy lineReplaced(line, &QXYSeries::pointsReplaced);
    QSignalSpy lowerReplaced(area->lowerSeries(), &QXYSeries::pointsReplaced);
    plot.setPoints(0, ramp(100, 1.0));
    plot.setPoints(0, ramp(100, 1.0));
    EXPECT_EQ(lineReplaced.count(), 1);
    plot.setPoints(0, ramp(100, 1.5));  // changed: replaced
    EXPECT_EQ(lineReplaced.count(), 2);
    EXPECT_EQ(plot.points(0), ramp(100, 1.5));
    plot.setBand(0, ramp(10, -1.0), ramp(10, 1.0));
    plot.setBand(0, ramp(10, -1.0), ramp(10, 1.0));
    EXPECT_EQ(lowerReplaced.count(), 1);
    plot.setBand(0, ramp(10, -1.0), ramp(10, 2.0));  // one edge changed: both replaced
    EXPECT_EQ(lowerReplaced.count(), 2);
    EXPECT_EQ(plot.bandUpper(0), ramp(10, 2.0));
}

// A shown plot with one series.
std::unique_ptr<ChartsTimePlot> shownPlot(int width, int height) {
    app();
    auto plot = std::make_unique<ChartsTimePlot>();
    plot->addSeries("a", Qt::blue);
    plot->resize(width, height);
    plot->show();
    return plot;
}

// A narrow plot (the job dock open at 1280x720) gets fewer ticks, not labels run together; the
// axes are laid out again when the plot is resized.
TEST(ChartsTimePlot, TickIntervalsFollowThePlotsSize) {
    auto plot = shownPlot(900, 400);
    pump();
    plot->setXRange(0.0, 100.0);
    plot->setYRange(0.0, 10.0);
    auto* x = qobject_cast<QValueAxis*>(plot->chart()->axes(Qt::Horizontal).value(0));
    auto* y = qobject_cast<QValueAxis*>(plot->chart()->axes(Qt::Vertical).value(0));
    ASSERT_NE(x, nullptr);
    ASSERT_NE(y, nullptr);
    const auto intervals = [](const QValueAxis* a) { return (a->max() - a->min()) / a->tickInterval(); };
    EXPECT_GE(intervals(x), 5.0);  // 900 px: 10 s steps
    EXPECT_GE(intervals(y), 5.0);
    plot->resize(160, 120);
    pump();
    EXPECT_LE(intervals(x), 3.0);  // 160 px: at most three labels across
    EXPECT_GE(intervals(x), 1.0);
    EXPECT_LE(intervals(y), 3.0);
    EXPECT_DOUBLE_EQ(x->min(), 0.0);  // the range itself is unchanged
    EXPECT_DOUBLE_EQ(x->max(), 100.0);
    plot->resize(900, 400);
    pump();
    EXPECT_GE(intervals(x), 5.0);
}

TEST(ChartsTimePlot, ZoomAboutTheCentreHoldsUntilReset) {
    auto plot = shownPlot(600, 300);
    QSignalSpy zoomed(plot.get(), &TimePlot::zoomChanged);
    plot->setXRange(0.0, 100.0);
    EXPECT_FALSE(plot->isZoomed());
    plot->zoomX(2.0);
    EXPECT_TRUE(plot->isZoomed());
    EXPECT_DOUBLE_EQ(plot->visibleXMin(), 25.0);
    EXPECT_DOUBLE_EQ(plot->visibleXMax(), 75.0);
    // Data scrolling on does not move a zoomed axis.
    plot->setXRange(10.0, 110.0);
    EXPECT_DOUBLE_EQ(plot->visibleXMin(), 25.0);
    plot->zoomX(-1.0);  // refused
    EXPECT_DOUBLE_EQ(plot->visibleXMax(), 75.0);
    plot->resetZoom();
    EXPECT_FALSE(plot->isZoomed());
    EXPECT_DOUBLE_EQ(plot->visibleXMin(), 10.0);
    EXPECT_DOUBLE_EQ(plot->visibleXMax(), 110.0);
    EXPECT_EQ(zoomed.count(), 2);

    // The mouse wheel zooms the time axis the same way (one notch: 1.25x).
    auto* view = plot->findChild<QChartView*>();
    ASSERT_NE(view, nullptr);
    const QPointF at(300, 150);
    QWheelEvent wheel(at, view->mapToGlobal(at.toPoint()), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(view->viewport(), &wheel);
    EXPECT_TRUE(plot->isZoomed());
    EXPECT_NEAR(plot->visibleXMax() - plot->visibleXMin(), 100.0 / 1.25, 1e-9);
    EXPECT_EQ(zoomed.count(), 3);
}

// ---- the panel ----------------------------------------------------------------------------

struct Session {
    SimulationConfig sim;
    std::vector<Sample> samples;
    op::LiveSignals live;
    Estimator estimator;
    EpochBuilder builder;
    std::size_t fed = 0;
    double nextEstimate = 1.0;
    double liveMs = 0.0;  // CPU time spent in LiveSignals (the GUI thread's share of ingest)

    explicit Session(double seconds)
        : sim(config(seconds)),
          samples(simulate(sim)),
          estimator(sim.site, sim.instrument, {}),
          builder(sim.instrument.counts_per_turn) {
        op::LiveSignalsConfig c;
        c.site = sim.site;
        c.instrument = sim.instrument;
        c.window_s = 60.0;
        EXPECT_EQ(live.reset(c), "");
    }
    static SimulationConfig config(double seconds) {
        SimulationConfig c;
        c.site.latitude_rad = 30.0 * kDegToRad;
        c.azimuth_rad = 123.4 * kDegToRad;
        c.duration_s = seconds;
        c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
        return c;
    }
    /// Feed the next `seconds` of samples, with a live estimate every second (as the session
    /// controller does). Returns false at the end of the recording.
    bool feed(double seconds) {
        const auto n = std::min(samples.size() - fed, static_cast<std::size_t>(std::lround(seconds * 1000.0)));
        if (n == 0) return false;
        const std::span<const Sample> batch(samples.data() + fed, n);
        fed += n;
        double t0 = threadCpuMs();
        live.addSamples(batch);
        liveMs += threadCpuMs() - t0;
        Epoch e;
        for (const Sample& s : batch)
            if (builder.push(s, e)) estimator.add(e);
        if (live.latestTime() >= nextEstimate) {
            nextEstimate += 1.0;
            const FindResult r = estimator.result();
            t0 = threadCpuMs();
            live.addEstimate(r);
            liveMs += threadCpuMs() - t0;
        }
        return true;
    }
};

TEST(LivePlotsPanel, RefreshesOnNewDataOnlyPausesAndStaysBounded) {
    app();
    Session s(90.0);
    LivePlotsPanel panel;
    panel.resize(1000, 800);
    panel.show();
    panel.setSource(&s.live);
    panel.start();
    EXPECT_TRUE(panel.isRunning());
    // A few simulated seconds, 100 ms at a time, each shown by the 25 Hz timer.
    for (int i = 0; i < 30; ++i) {
        ASSERT_TRUE(s.feed(0.1));
        const int before = panel.refreshCount();
        QElapsedTimer t;
        t.start();
        while (panel.refreshCount() == before && t.elapsed() < 2000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        ASSERT_GT(panel.refreshCount(), before) << "no refresh for new data";
    }
    // Nothing new: the timer does no work.
    const int idle = panel.refreshCount();
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 200) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    EXPECT_EQ(panel.refreshCount(), idle);

    // The plots show the data in display units: the gyro senses Omega*sin(theta) = 5 deg/s
    // (+ Earth rate, 0.003 deg/s), the table turns at 10 deg/s.
    auto* gyro = static_cast<ChartsTimePlot*>(panel.plot(LivePlotsPanel::Plot::GyroRate));
    auto* rate = static_cast<ChartsTimePlot*>(panel.plot(LivePlotsPanel::Plot::TableRate));
    auto* angle = static_cast<ChartsTimePlot*>(panel.plot(LivePlotsPanel::Plot::TableAngle));
    auto* conv = static_cast<ChartsTimePlot*>(panel.plot(LivePlotsPanel::Plot::Convergence));
    const QList<QPointF> g = gyro->points(0);
    ASSERT_GT(g.size(), 200);
    double mean = 0.0;
    for (const QPointF& p : g) mean += p.y() / static_cast<double>(g.size());
    EXPECT_NEAR(mean, 5.0, 0.02);
    for (const QPointF& p : rate->points(0)) ASSERT_NEAR(p.y(), 10.0, 0.05);
    for (const QPointF& p : angle->points(0)) {
        ASSERT_GE(p.y(), 0.0);
        ASSERT_LT(p.y(), 360.0);
    }
    EXPECT_DOUBLE_EQ(gyro->visibleXMin(), 0.0);  // not full yet: [0, window]
    EXPECT_DOUBLE_EQ(gyro->visibleXMax(), 60.0);
    // The estimator needs a quarter turn (9 s) for a first azimuth.
    EXPECT_TRUE(conv->points(0).isEmpty());
    ASSERT_TRUE(s.feed(8.0));
    panel.refreshNow();
    const QList<QPointF> az = conv->points(0);
    ASSERT_FALSE(az.isEmpty());
    ASSERT_EQ(conv->bandLower(0).size(), az.size());
    for (qsizetype k = 0; k < az.size(); ++k) {
        // The band is the azimuth +- its sigma, in degrees.
        EXPECT_NEAR(conv->bandUpper(0)[k].y() - az[k].y(), az[k].y() - conv->bandLower(0)[k].y(), 1e-9);
        EXPECT_GT(conv->bandUpper(0)[k].y(), az[k].y());
    }
    EXPECT_NEAR(az.back().y(), 123.4, 5.0);
    EXPECT_LE(conv->yMin(), az.back().y());
    EXPECT_GE(conv->yMax(), az.back().y());

    // Paused: new data is not shown, the frozen data stays.
    panel.setPaused(true);
    const QList<QPointF> frozen = gyro->points(0);
    const int paused = panel.refreshCount();
    ASSERT_TRUE(s.feed(1.0));
    t.restart();
    while (t.elapsed() < 150) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    EXPECT_EQ(panel.refreshCount(), paused);
    EXPECT_EQ(gyro->points(0), frozen);
    // Zooming a paused plot re-decimates the frozen data for the new range.
    gyro->zoomX(4.0);
    EXPECT_EQ(gyro->points(0).back().x(), frozen.back().x());
    gyro->resetZoom();
    panel.setPaused(false);
    EXPECT_GT(gyro->points(0).back().x(), frozen.back().x() + 0.9);

    // Fill past the window: it scrolls, and every plot stays within its pixel budget.
    while (s.feed(1.0)) {
    }
    panel.refreshNow();
    // The axis scrolls in steps of 5 % of the window: the latest sample is in the last one.
    EXPECT_GE(gyro->visibleXMax(), s.live.latestTime());
    EXPECT_LT(gyro->visibleXMax(), s.live.latestTime() + 3.0 + 1e-9);
    EXPECT_NEAR(gyro->visibleXMax() - gyro->visibleXMin(), 60.0, 1e-9);
    EXPECT_NEAR(gyro->points(0).back().x(), s.live.latestTime(), 0.011);
    for (int i = 0; i < LivePlotsPanel::kPlotCount; ++i) {
        auto* p = static_cast<ChartsTimePlot*>(panel.plot(static_cast<LivePlotsPanel::Plot>(i)));
        EXPECT_LE(p->points(0).size(), 4 * p->plotWidth() / 2 + 2) << "plot " << i;
    }
    EXPECT_GT(gyro->points(0).size(), gyro->plotWidth() / 2);  // decimated, not thinned to nothing
    panel.setWindow(-1.0);                                     // refused
    EXPECT_DOUBLE_EQ(panel.window(), 60.0);
    panel.setWindow(20.0);
    EXPECT_NEAR(gyro->visibleXMax() - gyro->visibleXMin(), 20.0, 1e-9);
    EXPECT_GE(gyro->points(0).front().x(), gyro->visibleXMin() - 0.011);
    panel.stop();
    EXPECT_FALSE(panel.isRunning());
}

TEST(LivePlotsPanel, RefreshOfAFullWindowAtOneKilohertzIsCheap) {
    app();
    Session s(75.0);
    while (s.live.latestTime() < 62.0) s.feed(0.1);
    LivePlotsPanel panel;
    panel.resize(1280, 900);
    panel.show();
    panel.setSource(&s.live);
    pump();
    // Count real paints, so the figure includes drawing.
    struct PaintCounter : QObject {
        int paints = 0;
        bool eventFilter(QObject*, QEvent* e) override {
            if (e->type() == QEvent::Paint) ++paints;
            return false;
        }
    } counter;
    for (auto* view : panel.findChildren<QChartView*>()) view->viewport()->installEventFilter(&counter);

    const int n = 100;
    double updateMs = 0.0, paintMs = 0.0;
    const double liveBefore = s.liveMs;
    for (int i = 0; i < n; ++i) {
        s.feed(0.04);  // one 25 Hz period of data
        const double t1 = threadCpuMs();
        panel.refreshNow();
        const double t2 = threadCpuMs();
        pump();
        const double t3 = threadCpuMs();
        updateMs += t2 - t1;
        paintMs += t3 - t2;
    }
    const double perRefresh = (updateMs + paintMs) / n;
    const double perSecondOfData = (s.liveMs - liveBefore) / (n * 0.04);
    std::printf(
        "live plots: %.2f ms CPU per refresh of all %d plots (%.2f update + %.2f paint, %d paints); "
        "LiveSignals %.2f ms CPU per second of 1 kHz data; %.1f %% of a core at %d Hz\n",
        perRefresh, LivePlotsPanel::kPlotCount, updateMs / n, paintMs / n, counter.paints, perSecondOfData,
        (perRefresh * LivePlotsPanel::kRefreshHz + perSecondOfData) / 10.0, LivePlotsPanel::kRefreshHz);
    EXPECT_GE(counter.paints, n * LivePlotsPanel::kPlotCount / 2);  // the loop really drew
#if defined(NDEBUG) && !defined(NF_SANITIZED)
    EXPECT_LT(perRefresh, 6.0) << "the GUI thread budget (15 % at 25 Hz) needs < 6 ms per refresh";
#endif
}

}  // namespace
}  // namespace nf::ui
