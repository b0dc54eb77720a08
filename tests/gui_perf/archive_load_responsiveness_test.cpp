// Opening a long archived session in the archive browser leaves the GUI thread free: a 5 ms
// QTimer on it keeps ticking while the details load in the background, where the synchronous
// load (the same work on the GUI thread, as the browser did before) stalls it for the whole
// read of the samples and the recomputation of the plots. Prints both longest stalls
// (docs/performance.md).
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QTimer>

#include <algorithm>
#include <cstdio>

#include "app/station/reprocess.h"
#include "archive_sessions.h"
#include "gui_app.h"
#include "ui/archive_browser.h"

namespace nf::test {
namespace {

// The longest time between two ticks of a 5 ms timer on the GUI thread.
class StallMeter {
public:
    StallMeter() {
        timer_.setInterval(5);
        QObject::connect(&timer_, &QTimer::timeout, [this] { longest_ = std::max(longest_, clock_.restart()); });
    }
    void start() {
        longest_ = 0;
        clock_.start();
        timer_.start();
    }
    qint64 stopMs() {
        timer_.stop();
        return std::max(longest_, clock_.elapsed());
    }

private:
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 longest_ = 0;
};

TEST(ArchiveLoadResponsiveness, TheGuiThreadKeepsTickingWhileALongSessionLoads) {
    guiApp();
    TempArchive t;
    SimulatedSession s;
    s.durationS = 600.0;  // 600 000 samples: the synchronous load stalls the window measurably
    const qint64 id = storeSimulated(t.archive, s);
    ASSERT_GT(id, 0);
    StallMeter meter;

    // The synchronous path, as the browser ran it before, posted like a selection would be.
    bool syncDone = false;
    report::ReportSession rs;
    QString problem;
    meter.start();
    QTimer::singleShot(20, [&] {
        EXPECT_EQ(op::loadReportSession(t.archive, id, true, rs, &problem), QString());
        syncDone = true;
    });
    ASSERT_TRUE(waitFor([&] { return syncDone; }, 60000));
    waitFor([] { return false; }, 30);
    const qint64 syncStall = meter.stopMs();
    ASSERT_FALSE(rs.convergence.empty());

    ui::ArchiveBrowser browser(&t.archive);
    browser.resize(1280, 760);
    browser.show();
    waitFor([] { return false; }, 200);  // first layout and paint, not part of the load
    QElapsedTimer total;
    total.start();
    meter.start();
    browser.selectSessions({id});
    ASSERT_TRUE(waitFor([&] { return browser.shownSessionId() == id; }, 60000));
    const qint64 loadMs = total.elapsed();
    waitFor([] { return false; }, 30);
    const qint64 asyncStall = meter.stopMs();

    std::printf(
        "600 s session (600000 samples): synchronous load stalls the GUI thread %lld ms; "
        "background load: longest stall %lld ms, details shown after %lld ms\n",
        static_cast<long long>(syncStall), static_cast<long long>(asyncStall), static_cast<long long>(loadMs));
    // Sized so that the old path blocks measurably even on a fast machine.
    EXPECT_GE(syncStall, 100);
    EXPECT_LT(asyncStall, syncStall / 3) << "the GUI thread was blocked while loading";
}

}  // namespace
}  // namespace nf::test
