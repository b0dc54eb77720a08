// The GUI on a real windowing system: an Xvfb this test starts on a free display, the xcb
// platform, the real main window. Offscreen tests cannot see what a user meets there: the
// plot back end chosen for the platform (OpenGL line series burned two llvmpipe threads, a
// core each, and left stale tick labels on screen), and the CPU of the whole process.
//
//  - the whole-process CPU (utime + stime of every thread, getrusage) during a live 1 kHz
//    session in real time: <= 15 % of one core with the plots refreshing at >= 20 Hz;
//  - the screen: each live plot as the X server shows it (QScreen::grabWindow) against a
//    fresh render of the same chart (QWidget::grab); stale labels differ.
#include <gtest/gtest.h>

#include "qt_wait.h"

#include <QEventLoop>
#include <QGuiApplication>
#include <QChart>
#include <QImage>
#include <QPixmap>
#include <QPushButton>
#include <QScreen>
#include <QTemporaryDir>
#include <QTimer>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gui_app.h"
#include "ui/live_plots_panel.h"
#include "live_window.h"
#include "ui/main_window.h"
#include "ui/plot/charts_time_plot.h"
#include "ui/session_panel.h"

namespace nf::ui {
namespace {

// An Xvfb of our own on the first free display (-displayfd: the server picks it and writes
// it once it accepts connections), ended by its pid at exit.
class XvfbEnvironment : public ::testing::Environment {
public:
    void SetUp() override {
        int fds[2];
        ASSERT_EQ(pipe(fds), 0);
        pid_ = fork();
        ASSERT_GE(pid_, 0);
        if (pid_ == 0) {
            close(fds[0]);
            const std::string fd = std::to_string(fds[1]);
            execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1600x1000x24", "-nolisten", "tcp",
                   "-noreset", static_cast<char*>(nullptr));
            std::perror("Xvfb (the xvfb package)");
            _exit(127);
        }
        close(fds[1]);
        pollfd p{fds[0], POLLIN, 0};
        std::string display;
        char c = 0;
        while (poll(&p, 1, 20000) > 0 && read(fds[0], &c, 1) == 1 && c != '\n') display += c;
        close(fds[0]);
        ASSERT_FALSE(display.empty()) << "Xvfb did not start (is the xvfb package installed?)";
        setenv("DISPLAY", (":" + display).c_str(), 1);
        setenv("QT_QPA_PLATFORM", "xcb", 1);
        unsetenv("NF_NO_OPENGL");  // the default must be raster by itself
    }
    void TearDown() override {
        if (pid_ > 0) {
            kill(pid_, SIGTERM);
            waitpid(pid_, nullptr, 0);
        }
    }

private:
    pid_t pid_ = -1;
};

// The event loop proper, not a spinning processEvents(): that would burn the CPU measured here.
using test::waitBlocking;

void settle(int ms) {
    waitBlocking([] { return false; }, ms);
}

std::unique_ptr<MainWindow> makeWindow(QTemporaryDir& dir, double timeScale = 1.0) {
    return test::openLiveWindow(dir, timeScale);
}

QList<ChartsTimePlot*> livePlots(const MainWindow& w) {
    QList<ChartsTimePlot*> out;
    for (int i = 0; i < LivePlotsPanel::kPlotCount; ++i)
        out.append(qobject_cast<ChartsTimePlot*>(w.plots()->plot(static_cast<LivePlotsPanel::Plot>(i))));
    return out;
}

// Pixels whose colour differs by more than `tolerance` in any channel.
int differingPixels(const QImage& a, const QImage& b, int tolerance = 24) {
    if (a.size() != b.size()) return a.width() * a.height();
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            if (std::abs(qRed(p) - qRed(q)) > tolerance || std::abs(qGreen(p) - qGreen(q)) > tolerance ||
                std::abs(qBlue(p) - qBlue(q)) > tolerance)
                ++n;
        }
    return n;
}

TEST(GuiOnXcb, PlotsAreRasterByDefault) {
    QTemporaryDir dir;
    auto w = makeWindow(dir);
    EXPECT_EQ(QGuiApplication::platformName(), QStringLiteral("xcb"));
    for (ChartsTimePlot* p : livePlots(*w)) {
        ASSERT_NE(p, nullptr);
        EXPECT_FALSE(p->usesOpenGL());
    }
    EXPECT_FALSE(ChartsTimePlot::openGlRequested());
}

TEST(GuiOnXcb, WholeProcessCpuStaysBelow15PercentOfOneCoreDuringA1kHzLiveSession) {
    QTemporaryDir dir;
    auto w = makeWindow(dir);
    const test::LiveMeasure m = test::measureLiveSession(*w, 40.0, 3000, &test::processCpuSeconds);
    std::printf(
        "whole process CPU on xcb (Xvfb): %.1f %% of one core over %.1f s of acquisition at 1 kHz "
        "(%d plot refreshes, %.1f Hz)\n",
        m.percent(), m.wall_s, m.refreshes, m.refreshHz());
    EXPECT_GE(m.refreshHz(), 20.0);
    EXPECT_GT(m.wall_s, 30.0);
#ifdef NF_SANITIZED
    std::printf("(sanitizer build: the 15 %% limit applies to the release build only)\n");
#else
    EXPECT_LE(m.percent(), 15.0);
#endif
}

// What the X server shows of each plot must be what the chart renders now: old tick labels
// left behind by a partial update would be on the screen and not in the fresh render.
TEST(GuiOnXcb, PlotsOnScreenMatchAFreshRenderAfterALiveSession) {
    QTemporaryDir dir;
    // NF_XCB_TEST_OPENGL=1 runs this check on OpenGL series: it shows what the test catches.
    ChartsTimePlot::setOpenGlRequested(qEnvironmentVariableIntValue("NF_XCB_TEST_OPENGL") != 0);
    auto w = makeWindow(dir, 10.0);
    ChartsTimePlot::setOpenGlRequested(false);
    w->sessionPanel()->setDuration(60.0);
    w->findButton()->click();
    // Long enough for the x axes to scroll and the y axes to rescale a few times.
    ASSERT_TRUE(
        waitBlocking([&] { return !w->station().isRunning() && w->station().lastOutcome().has_value(); }, 90000));
    settle(500);
    QScreen* screen = w->screen();
    ASSERT_NE(screen, nullptr);
    // NF_XCB_TEST_KEEP=dir keeps what the X server shows of the whole window, to look at.
    if (!qEnvironmentVariableIsEmpty("NF_XCB_TEST_KEEP"))
        screen->grabWindow(w->winId()).save(qEnvironmentVariable("NF_XCB_TEST_KEEP") + "/window-on-xcb.png");
    for (ChartsTimePlot* p : livePlots(*w)) {
        const QPoint at = p->mapTo(w.get(), QPoint(0, 0));
        const QImage onScreen = screen->grabWindow(w->winId(), at.x(), at.y(), p->width(), p->height())
                                    .toImage()
                                    .convertToFormat(QImage::Format_RGB32);
        const QImage fresh = p->grab().toImage().convertToFormat(QImage::Format_RGB32);
        ASSERT_EQ(onScreen.size(), fresh.size()) << p->chart()->title().toStdString();
        const int differ = differingPixels(onScreen, fresh);
        std::printf("%s (%s): %d of %d pixels differ\n", qPrintable(p->chart()->title()),
                    p->usesOpenGL() ? "OpenGL" : "raster", differ, onScreen.width() * onScreen.height());
        // A stale tick label is some 100 to 300 pixels; antialiased glyph edges match exactly
        // when the same raster engine paints both.
        EXPECT_LT(differ, 40) << p->chart()->title().toStdString() << ": " << differ << " of "
                              << onScreen.width() * onScreen.height() << " pixels differ";
        if (differ >= 40 && !qEnvironmentVariableIsEmpty("NF_XCB_TEST_KEEP")) {
            const QString keep = qEnvironmentVariable("NF_XCB_TEST_KEEP") + "/" + p->objectName();
            onScreen.save(keep + QString::number(reinterpret_cast<quintptr>(p)) + "-screen.png");
            fresh.save(keep + QString::number(reinterpret_cast<quintptr>(p)) + "-fresh.png");
        }
    }
}

}  // namespace
}  // namespace nf::ui

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::AddGlobalTestEnvironment(new nf::ui::XvfbEnvironment);
    return RUN_ALL_TESTS();
}
