// What the GUI costs while a session runs: the GUI thread's CPU during a 60-second live
// session at 1 kHz in real time (the figure docs/performance.md records), and the memory of a
// one-hour session (accelerated), which must not grow with the session's length.
//
// Everything of the program runs on the GUI thread here, the simulated instrument included,
// so the CPU figure is an upper bound of what the widgets cost with real hardware.
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <cstdio>
#include <fstream>
#include <functional>

#include "live_window.h"
#include "ui/main_window.h"
#include "ui/session_panel.h"

namespace nf::ui {
namespace {

using test::waitBlocking;

double residentMegabytes() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * 4096.0 / (1024.0 * 1024.0);
}

std::unique_ptr<MainWindow> makeWindow(QTemporaryDir& dir, double timeScale) {
    return test::openLiveWindow(dir, timeScale, /*simEncoderError=*/true);
}

TEST(GuiPerformance, GuiThreadStaysBelow15PercentDuringA60SecondLiveSessionAt1kHz) {
    QTemporaryDir dir;
    auto w = makeWindow(dir, 1.0);
    const test::LiveMeasure m = test::measureLiveSession(*w, 60.0, 0, &test::threadCpuSeconds);
    ASSERT_TRUE(w->station().lastOutcome().has_value());
    std::printf(
        "GUI thread CPU: %.1f %% of one core over %.1f s of acquisition at 1 kHz "
        "(%d plot refreshes, %.1f Hz; %llu samples)\n",
        m.percent(), m.wall_s, m.refreshes, m.refreshHz(),
        static_cast<unsigned long long>(w->station().lastOutcome()->samples));
    EXPECT_GE(m.refreshHz(), 20.0);  // the plots kept up at >= 20 Hz
    EXPECT_NEAR(m.wall_s, 60.0, 5.0);
#ifdef NF_SANITIZED
    std::printf("(sanitizer build: the 15 %% limit applies to the release build only)\n");
#else
    EXPECT_LT(m.percent(), 15.0);
#endif
}

TEST(GuiPerformance, MemoryStaysBoundedOverAOneHourSession) {
    QTemporaryDir dir;
    auto w = makeWindow(dir, 150.0);
    w->sessionPanel()->setDuration(3600.0);
    w->findButton()->click();
    double at10 = 0.0, at60 = 0.0, peak = 0.0;
    std::size_t live10 = 0;
    QObject::connect(&w->station(), &op::Station::progress, [&](double acquired, double) {
        const double rss = residentMegabytes();
        peak = std::max(peak, rss);
        if (acquired >= 600.0 && at10 == 0.0) {
            at10 = rss;
            live10 = w->station().live().memoryBytes();
        }
        if (acquired >= 3590.0) at60 = rss;
    });
    ASSERT_TRUE(
        waitBlocking([&] { return !w->station().isRunning() && w->station().lastOutcome().has_value(); }, 240000));
    ASSERT_EQ(w->station().lastOutcome()->state, session::SessionState::Done)
        << w->station().lastOutcome()->reason.toStdString();
    ASSERT_GT(at10, 0.0);
    ASSERT_GT(at60, 0.0);
    std::printf(
        "resident memory: %.1f MB after 10 min, %.1f MB after 60 min (peak %.1f MB); "
        "live buffers %.1f MB; %llu samples archived\n",
        at10, at60, peak, static_cast<double>(w->station().live().memoryBytes()) / 1048576.0,
        static_cast<unsigned long long>(w->station().lastOutcome()->samples));
    // A session that kept its samples would grow by 32 B x 3.0 M = 92 MB over the last 50 min.
    // The live buffers are fixed by the window; a few bytes of small containers (the residual
    // fit's partial block, the convergence thinning) may move, nothing that scales with time.
    const std::size_t live60 = w->station().live().memoryBytes();
    EXPECT_LT(live60 > live10 ? live60 - live10 : 0, std::size_t{64 * 1024}) << live10 << " -> " << live60;
#ifndef NF_SANITIZED
    EXPECT_LT(at60 - at10, 25.0);
#endif
}

}  // namespace
}  // namespace nf::ui
