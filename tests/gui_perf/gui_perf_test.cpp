// What the GUI costs while a session runs: the GUI thread's CPU during a 60-second live
// session at 1 kHz in real time (the figure docs/performance.md records), and the memory of a
// one-hour session (accelerated), which must not grow with the session's length.
//
// Everything of the program runs on the GUI thread here, the simulated instrument included,
// so the CPU figure is an upper bound of what the widgets cost with real hardware.
#include <gtest/gtest.h>

#include "qt_wait.h"

#include <QPushButton>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>

#include "app/settings/app_settings.h"
#include "gui_app.h"
#include "ui/live_plots_panel.h"
#include "owning_main_window.h"
#include "ui/main_window.h"
#include "ui/session_panel.h"

namespace nf::ui {
namespace {

// The event loop proper, not a spinning processEvents(): that would burn the CPU measured here.
using test::waitBlocking;

double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double wallSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double residentMegabytes() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * 4096.0 / (1024.0 * 1024.0);
}

std::unique_ptr<MainWindow> makeWindow(QTemporaryDir& dir, double timeScale) {
    test::guiApp();
    const QString ini = dir.filePath("settings.ini");
    {
        op::AppSettings s(ini);
        op::DeviceChoice d;
        d.simEncoderError = true;
        EXPECT_EQ(s.setDevices(d), QString());
    }
    MainWindowOptions o;
    o.archivePath = dir.filePath("archive.sqlite");
    o.simulatorTimeScale = timeScale;
    auto w = std::make_unique<test::OwningMainWindow>(ini, o);
    w->resize(1400, 900);
    w->show();
    EXPECT_TRUE(waitBlocking([&] { return w->station().linkState() == op::LinkState::Connected; }, 5000));
    return w;
}

TEST(GuiPerformance, GuiThreadStaysBelow15PercentDuringA60SecondLiveSessionAt1kHz) {
    QTemporaryDir dir;
    auto w = makeWindow(dir, 1.0);
    w->sessionPanel()->setDuration(60.0);
    w->findButton()->click();
    ASSERT_TRUE(waitBlocking([&] { return w->station().sessionState() == session::SessionState::Acquiring; }, 30000));
    const int refreshes0 = w->plots()->refreshCount();
    const double cpu0 = threadCpuSeconds(), wall0 = wallSeconds();
    ASSERT_TRUE(waitBlocking([&] { return w->station().sessionState() != session::SessionState::Acquiring; }, 90000));
    const double cpu = threadCpuSeconds() - cpu0, wall = wallSeconds() - wall0;
    const int refreshes = w->plots()->refreshCount() - refreshes0;
    ASSERT_TRUE(waitBlocking([&] { return !w->station().isRunning(); }, 30000));
    ASSERT_TRUE(w->station().lastOutcome().has_value());
    const double percent = 100.0 * cpu / wall;
    std::printf(
        "GUI thread CPU: %.1f %% of one core over %.1f s of acquisition at 1 kHz "
        "(%d plot refreshes, %.1f Hz; %llu samples)\n",
        percent, wall, refreshes, refreshes / wall,
        static_cast<unsigned long long>(w->station().lastOutcome()->samples));
    EXPECT_GE(refreshes / wall, 20.0);  // the plots kept up at >= 20 Hz
    EXPECT_NEAR(wall, 60.0, 5.0);
#ifdef NF_SANITIZED
    std::printf("(sanitizer build: the 15 %% limit applies to the release build only)\n");
#else
    EXPECT_LT(percent, 15.0);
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
