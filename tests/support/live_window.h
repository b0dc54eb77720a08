// A real main window on the simulator, for the tests that measure what the GUI costs during a
// live session (gui_perf: the GUI thread offscreen; gui_xcb: the whole process on xcb): the
// window, the clocks and the measured acquisition in one place.
#pragma once

#include <gtest/gtest.h>

#include <QPushButton>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <ctime>
#include <memory>

#include "app/settings/app_settings.h"
#include "gui_app.h"
#include "owning_main_window.h"
#include "qt_wait.h"
#include "ui/live_plots_panel.h"
#include "ui/main_window.h"
#include "ui/session_panel.h"

namespace nf::test {

inline double wallSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// CPU of the calling thread only.
inline double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// utime + stime of the whole process, every thread (the simulated instrument, Qt's, any
/// driver's) included.
inline double processCpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto s = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
    };
    return s(u.ru_utime) + s(u.ru_stime);
}

/// A 1400×900 main window on the simulator (settings and archive in `dir`), shown and connected.
/// `simEncoderError`: the simulated table has the paper's periodic encoder error.
inline std::unique_ptr<ui::MainWindow> openLiveWindow(QTemporaryDir& dir, double timeScale,
                                                      bool simEncoderError = false) {
    guiApp();
    const QString ini = dir.filePath("settings.ini");
    if (simEncoderError) {
        op::AppSettings s(ini);
        op::DeviceChoice d;
        d.simEncoderError = true;
        EXPECT_EQ(s.setDevices(d), QString());
    }
    ui::MainWindowOptions o;
    o.archivePath = dir.filePath("archive.sqlite");
    o.simulatorTimeScale = timeScale;
    auto w = std::make_unique<OwningMainWindow>(ini, o);
    w->resize(1400, 900);
    w->show();
    EXPECT_TRUE(waitBlocking([&] { return w->station().linkState() == op::LinkState::Connected; }, 5000));
    return w;
}

struct LiveMeasure {
    double cpu_s = 0.0;   ///< of the clock the test chose
    double wall_s = 0.0;  ///< of the acquisition measured
    int refreshes = 0;    ///< plot refreshes in it
    double percent() const { return 100.0 * cpu_s / wall_s; }
    double refreshHz() const { return refreshes / wall_s; }
};

/// Starts Find North with `duration_s`, waits `settleMs` into the acquisition (past the first
/// fits and the first layout of every plot), then measures `cpuSeconds` until the acquisition
/// ends, and waits for the session to finish with an outcome. The event loop proper waits, not a
/// spinning processEvents(): that would burn the CPU measured.
inline LiveMeasure measureLiveSession(ui::MainWindow& w, double duration_s, int settleMs, double (*cpuSeconds)()) {
    LiveMeasure m;
    w.sessionPanel()->setDuration(duration_s);
    w.findButton()->click();
    const auto state = [&w] { return w.station().sessionState(); };
    if (!waitBlocking([&] { return state() == session::SessionState::Acquiring; }, 30000)) {
        ADD_FAILURE() << "the session never started acquiring";
        return m;
    }
    if (settleMs > 0) waitBlocking([] { return false; }, settleMs);
    const int refreshes0 = w.plots()->refreshCount();
    const double cpu0 = cpuSeconds(), wall0 = wallSeconds();
    EXPECT_TRUE(waitBlocking([&] { return state() != session::SessionState::Acquiring; }, 90000));
    m.cpu_s = cpuSeconds() - cpu0;
    m.wall_s = wallSeconds() - wall0;
    m.refreshes = w.plots()->refreshCount() - refreshes0;
    EXPECT_TRUE(waitBlocking([&] { return !w.station().isRunning(); }, 30000));
    EXPECT_TRUE(w.station().lastOutcome().has_value());
    return m;
}

}  // namespace nf::test
