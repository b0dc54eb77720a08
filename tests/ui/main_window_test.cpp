// The main window on the simulator in accelerated time, driven the way an operator drives it:
// Find North to Done (the result within 3 sigma of the simulated truth, the session in the
// archive), Abort, an unplugged board mid-session (a dialog, Failed, data kept), and unit
// switching (the result text converts back to the same azimuth in every unit).
#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QRegularExpression>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "app/settings/app_settings.h"
#include "app/station/calibration_loader.h"
#include "devices/simulated/simulated_instrument.h"
#include "gui_app.h"
#include "ui/archive_browser.h"
#include "ui/connection_dialog.h"
#include "ui/help_actions.h"
#include "ui/live_plots_panel.h"
#include "owning_main_window.h"
#include "simulator_settings.h"
#include "ui/main_window.h"
#include "ui/plot/charts_time_plot.h"
#include "ui/result_panel.h"
#include "ui/session_panel.h"

namespace nf::ui {
namespace {

using test::waitFor;

struct Gui {
    QTemporaryDir dir;
    std::unique_ptr<MainWindow> window;
    std::optional<session::SessionOutcome> outcome;
    qint64 archivedId = 0;
    double truth_rad = 0.0;

    explicit Gui(double timeScale, double azimuthDeg = 123.456) {
        test::guiApp();
        const QString ini = dir.filePath("settings.ini");
        test::writeSimulatorSettings(ini, azimuthDeg * kDegToRad, 0.003 * kDegToRad / 60.0, 300.0);
        truth_rad = azimuthDeg * kDegToRad;
        MainWindowOptions o;
        o.archivePath = dir.filePath("archive.sqlite");
        o.simulatorTimeScale = timeScale;
        window = std::make_unique<test::OwningMainWindow>(ini, o);
        window->show();
        QObject::connect(&window->station(), &op::Station::sessionFinished,
                         [this](const session::SessionOutcome& out, qint64 id) {
                             outcome = out;
                             archivedId = id;
                         });
        EXPECT_TRUE(waitFor([&] { return window->station().linkState() == op::LinkState::Connected; }, 5000));
    }
    void clickFind() { QTest::mouseClick(window->findButton(), Qt::LeftButton); }
    QMessageBox* errorBox() const { return window->findChild<QMessageBox*>(QStringLiteral("errorBox")); }
};

TEST(MainWindow, StartsOnTheSimulatorReadyToFindNorth) {
    Gui g(300.0);
    EXPECT_EQ(g.window->findButton()->text(), "Find North");
    EXPECT_TRUE(g.window->findButton()->isEnabled());
    EXPECT_FALSE(g.window->sessionPanel()->expectedSigmaText().isEmpty());
}

TEST(MainWindow, FindNorthReachesDoneWithin3SigmaAndArchivesTheSession) {
    Gui g(300.0);
    g.clickFind();
    EXPECT_EQ(g.window->findButton()->text(), "Abort");
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 60000));
    ASSERT_EQ(g.outcome->state, session::SessionState::Done) << g.outcome->reason.toStdString();
    EXPECT_EQ(g.window->findButton()->text(), "Find North");
    EXPECT_EQ(g.window->progressBar()->value(), 1000);

    // What the operator reads, parsed back, is within 3 sigma of the simulated azimuth.
    g.window->setAngleUnit(units::AngleUnit::Degrees);
    const units::ParseResult shown = units::parseAngle(g.window->resultPanel()->azimuthText().toStdString());
    ASSERT_TRUE(shown.ok()) << shown.error;
    const double error = std::remainder(shown.value - g.truth_rad, kTwoPi);
    EXPECT_LT(std::abs(error), 3.0 * g.outcome->result.sigma_rad)
        << "shown " << g.window->resultPanel()->azimuthText().toStdString();
    EXPECT_TRUE(g.window->resultPanel()->sigmaText().contains("″") ||
                g.window->resultPanel()->sigmaText().contains("\""));

    ASSERT_GT(g.archivedId, 0);
    const auto sessions = g.window->station().archive()->listSessions();
    ASSERT_EQ(sessions.size(), 1);
    EXPECT_EQ(sessions[0].state, archive::SessionState::Done);
    ASSERT_TRUE(sessions[0].azimuth_rad.has_value());
    EXPECT_DOUBLE_EQ(*sessions[0].azimuth_rad, g.outcome->result.azimuth_rad);
    // The QA lights were judged.
    const auto checks = g.window->resultPanel()->checks();
    ASSERT_EQ(checks.size(), 10);
    EXPECT_EQ(checks[0].level, op::QaLevel::Good) << checks[0].advice.toStdString();
}

TEST(MainWindow, AbortEndsTheSessionAsAbortedAndKeepsItsData) {
    Gui g(30.0);
    g.clickFind();
    ASSERT_TRUE(waitFor([&] { return g.window->station().sessionState() == session::SessionState::Acquiring; }, 20000));
    waitFor([] { return false; }, 500);
    g.clickFind();  // the same button is Abort now
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 20000));
    EXPECT_EQ(g.outcome->state, session::SessionState::Aborted);
    EXPECT_TRUE(g.window->stateText().contains("Aborted")) << g.window->stateText().toStdString();
    const auto rec = g.window->station().archive()->session(g.archivedId);
    ASSERT_TRUE(rec.has_value());
    EXPECT_EQ(rec->state, archive::SessionState::Aborted);
    EXPECT_GT(rec->sampleCount, 0);
    EXPECT_EQ(g.errorBox(), nullptr);  // an abort is not an error
}

TEST(MainWindow, UnpluggedBoardShowsADialogFailsTheSessionAndKeepsTheData) {
    Gui g(30.0);
    g.clickFind();
    ASSERT_TRUE(waitFor([&] { return g.window->station().sessionState() == session::SessionState::Acquiring; }, 20000));
    waitFor([] { return false; }, 500);
    g.window->station().simulated()->unplugBoard();
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 20000));
    EXPECT_EQ(g.outcome->state, session::SessionState::Failed);
    QMessageBox* box = g.errorBox();
    ASSERT_NE(box, nullptr);
    EXPECT_TRUE(box->isVisible());
    EXPECT_TRUE(box->text().contains("disconnected")) << box->text().toStdString();
    EXPECT_TRUE(g.window->stateText().contains("Failed")) << g.window->stateText().toStdString();
    const auto rec = g.window->station().archive()->session(g.archivedId);
    ASSERT_TRUE(rec.has_value());
    EXPECT_EQ(rec->state, archive::SessionState::Failed);
    EXPECT_GT(rec->sampleCount, 0);
    EXPECT_EQ(g.window->findButton()->text(), "Find North");
}

TEST(MainWindow, SwitchingUnitsShowsTheSameAzimuthInEveryUnit) {
    Gui g(300.0);
    g.clickFind();
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 60000));
    ASSERT_TRUE(g.outcome->result.valid) << g.outcome->reason.toStdString();
    const double az = g.outcome->result.azimuth_rad;
    struct U {
        units::AngleUnit unit;
        const char* marker;
        double resolution_rad;
    };
    const std::vector<U> all = {{units::AngleUnit::Degrees, "°", 1e-5 * kDegToRad},
                                {units::AngleUnit::Dms, "'", 0.1 * kArcsecToRad},
                                {units::AngleUnit::Mil, "mil", 1e-3 * kTwoPi / 6400},
                                {units::AngleUnit::Gon, "gon", 1e-5 * kTwoPi / 400},
                                {units::AngleUnit::Mil6000, "mil6000", 1e-3 * kTwoPi / 6000},
                                {units::AngleUnit::Degrees, "°", 1e-5 * kDegToRad}};
    QStringList texts;
    for (const U& u : all) {
        g.window->setAngleUnit(u.unit);
        const QString text = g.window->resultPanel()->azimuthText();
        texts << text;
        EXPECT_TRUE(text.contains(QString::fromUtf8(u.marker))) << text.toStdString();
        std::string number = text.toStdString();
        for (const char* suffix : {" mil", " gon"})
            if (auto at = number.find(suffix); at != std::string::npos) number.erase(at);
        const units::ParseResult back = units::parseAngle(number, u.unit);
        ASSERT_TRUE(back.ok()) << text.toStdString() << ": " << back.error;
        EXPECT_LE(std::abs(std::remainder(back.value - az, kTwoPi)), u.resolution_rad) << text.toStdString();
    }
    EXPECT_NE(texts[0], texts[1]);
    EXPECT_EQ(texts[0], texts[5]);  // back to degrees: the same text as before
}

// Two serial ports that do not exist: one message naming both; Find North afterwards does not
// hang on "Connecting…"; the simulator then connects and a session starts.
TEST(MainWindow, AbsentPortsShowOneMessageAndTheWindowRecovers) {
    Gui g(300.0);
    int shown = 0;
    QString text;
    QObject::connect(g.window.get(), &MainWindow::errorShown, [&](const QString& t) {
        ++shown;
        text = t;
    });
    ConnectionChoice serial;
    serial.simulator = false;
    serial.turntablePort = QStringLiteral("/dev/ttyNF-absent-9");
    serial.gyroPort = QStringLiteral("/dev/ttyNF-absent-8");
    g.window->connectInstrument(serial);
    waitFor([] { return false; }, 300);
    EXPECT_EQ(shown, 1) << text.toStdString();
    EXPECT_TRUE(text.contains("/dev/ttyNF-absent-9") && text.contains("/dev/ttyNF-absent-8")) << text.toStdString();
    EXPECT_FALSE(text.contains("disconnected")) << text.toStdString();
    EXPECT_TRUE(g.window->resultPanel()->statusText().contains("connect the instrument"));
    g.window->findNorth();  // reconnects to the same absent ports
    waitFor([] { return false; }, 300);
    EXPECT_EQ(shown, 2);
    EXPECT_FALSE(g.window->stateText().contains(QStringLiteral("Connecting"))) << g.window->stateText().toStdString();
    EXPECT_EQ(g.window->station().linkState(), op::LinkState::Disconnected);

    ConnectionChoice sim;
    g.window->connectInstrument(sim);
    ASSERT_TRUE(waitFor([&] { return g.window->station().linkState() == op::LinkState::Connected; }, 5000));
    // Connected: the hint no longer asks to connect.
    EXPECT_FALSE(g.window->resultPanel()->statusText().contains("connect the instrument"))
        << g.window->resultPanel()->statusText().toStdString();
    g.clickFind();
    EXPECT_TRUE(waitFor([&] { return g.window->station().isRunning(); }, 5000)) << g.window->stateText().toStdString();
    g.window->abortSession();
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 30000));
}

// The unit chosen with its shortcut (Ctrl+4: gon) and the simulator speed come back after a
// restart, and the settings file keeps one section per group.
TEST(MainWindow, UnitAndSimulatorSpeedSurviveARestart) {
    QString ini;
    QTemporaryDir keep;
    {
        Gui g(300.0);
        ini = keep.filePath("settings.ini");
        QFile::copy(g.dir.filePath("settings.ini"), ini);
    }
    {
        MainWindowOptions o;
        o.archivePath = keep.filePath("archive.sqlite");
        test::OwningMainWindow w(ini, o);
        w.show();
        ConnectionChoice sim;
        sim.simulation.timeScale = 60.0;
        w.connectInstrument(sim);
        for (QAction* a : w.findChildren<QAction*>())
            if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::Key_4)) a->trigger();
        EXPECT_EQ(w.angleUnit(), units::AngleUnit::Gon);
        w.close();
    }
    QFile f(ini);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString file = QString::fromUtf8(f.readAll());
    EXPECT_LE(file.count(QStringLiteral("[%General]")), 1) << file.toStdString();
    MainWindowOptions o;
    o.archivePath = keep.filePath("archive.sqlite");
    o.autoConnectSimulator = false;
    test::OwningMainWindow w(ini, o);
    EXPECT_EQ(w.angleUnit(), units::AngleUnit::Gon) << file.toStdString();
    EXPECT_EQ(w.resultPanel()->angleUnit(), units::AngleUnit::Gon);
    EXPECT_EQ(op::AppSettings(ini).devices().simTimeScale, 60.0);
}

// The live convergence plot follows the chosen unit (it stayed in degrees while the result
// showed gon).
TEST(MainWindow, ConvergencePlotFollowsTheUnit) {
    Gui g(300.0);
    g.clickFind();
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 60000));
    ASSERT_TRUE(g.outcome->result.valid) << g.outcome->reason.toStdString();
    auto* plot = qobject_cast<ChartsTimePlot*>(g.window->plots()->plot(LivePlotsPanel::Plot::Convergence));
    ASSERT_NE(plot, nullptr);
    const double az = units::wrapTwoPi(g.outcome->result.azimuth_rad);
    for (const auto& [unit, perRad] :
         {std::pair{units::AngleUnit::Gon, 200.0 / kPi}, std::pair{units::AngleUnit::Mil, 3200.0 / kPi},
          std::pair{units::AngleUnit::Mil6000, 3000.0 / kPi}, std::pair{units::AngleUnit::Degrees, 180.0 / kPi}}) {
        g.window->setAngleUnit(unit);
        const QList<QPointF> points = plot->points(0);
        ASSERT_FALSE(points.isEmpty());
        // The latest estimate is the final one (to its own sigma); the axis brackets it.
        EXPECT_NEAR(points.last().y(), az * perRad, 4.0 * g.outcome->result.sigma_rad * perRad);
        EXPECT_LT(plot->yMin(), points.last().y());
        EXPECT_GT(plot->yMax(), points.last().y());
    }
}

// Help: the manual is found (next to the program or in the source tree) and the shortcut
// list is read from the window's actions.
TEST(MainWindow, HelpFindsTheManualAndListsTheShortcuts) {
    Gui g(300.0);
    EXPECT_FALSE(manualPath().isEmpty()) << manualCandidates().join(", ").toStdString();
    const QStringList lines = shortcutLines(g.window.get());
    const QString all = lines.join('\n');
    for (const char* expected : {"F5\tFind North", "Ctrl+4\t", "Ctrl+K\tConnect", "\tManual"})
        EXPECT_TRUE(all.contains(QString::fromUtf8(expected))) << expected << " not in\n" << all.toStdString();
}

// A 1280x720 laptop screen: after a session the result, its sigma and every quality light are
// on screen without scrolling, with the archive docked the window still fits, and the state
// text after Abort is not cut off. NF_SCREENSHOT_DIR=dir keeps the pictures.
TEST(MainWindow, FitsA1280x720ScreenWithResultSigmaAndEveryLightVisible) {
    Gui g(300.0);
    MainWindow& w = *g.window;
    w.resize(1280, 720);
    QCoreApplication::processEvents();
    g.clickFind();
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 60000));
    QCoreApplication::processEvents();
    const auto visibleInWindow = [&w](const QWidget* child) {
        // The part of the child the window shows: clipped by every scroll area on the way.
        const QRect inWindow(child->mapTo(&w, QPoint(0, 0)), child->size());
        return child->isVisible() && !child->visibleRegion().isEmpty() &&
               child->visibleRegion().boundingRect().size() == child->size() &&
               QRect(QPoint(0, 0), w.size()).contains(inWindow);
    };
    const QStringList names = {"azimuth", "sigma"};
    for (const QString& n : names) {
        const QLabel* l = w.resultPanel()->findChild<QLabel*>(n);
        ASSERT_NE(l, nullptr) << n.toStdString();
        EXPECT_TRUE(visibleInWindow(l)) << n.toStdString() << " is not fully on screen at 1280x720";
    }
    const QList<QLabel*> lights =
        w.resultPanel()->findChildren<QLabel*>(QRegularExpression(QStringLiteral("^qaLight")));
    ASSERT_GE(lights.size(), 5);
    for (const QLabel* l : lights)
        EXPECT_TRUE(visibleInWindow(l)) << l->objectName().toStdString() << " needs scrolling";
    const QString dir = qEnvironmentVariable("NF_SCREENSHOT_DIR");
    if (!dir.isEmpty()) w.grab().save(dir + "/main-window-1280x720.png");

    // The archive docked: the window's minimum height still fits the screen.
    w.archiveBrowser()->parentWidget()->show();
    QCoreApplication::processEvents();
    EXPECT_LE(w.minimumSizeHint().height(), 720);
    EXPECT_LE(w.minimumSize().height(), 720);
    w.resize(1280, 720);
    QCoreApplication::processEvents();
    EXPECT_LE(w.height(), 720);
    if (!dir.isEmpty()) w.grab().save(dir + "/main-window-1280x720-archive.png");
    w.archiveBrowser()->parentWidget()->hide();

    // After Abort the whole state text is readable (word-wrapped, not cut).
    g.outcome.reset();
    g.clickFind();
    ASSERT_TRUE(waitFor([&] { return w.station().sessionState() == session::SessionState::Acquiring; }, 30000));
    w.abortSession();
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 30000));
    QCoreApplication::processEvents();
    const QLabel* state = w.findChild<QLabel*>(QStringLiteral("sessionState"));
    ASSERT_NE(state, nullptr);
    EXPECT_TRUE(visibleInWindow(state));
    EXPECT_GE(state->height(), state->heightForWidth(state->width())) << state->text().toStdString();
    const QLabel* sigma = w.resultPanel()->findChild<QLabel*>(QStringLiteral("sigma"));
    EXPECT_GE(sigma->height(), sigma->heightForWidth(sigma->width())) << sigma->text().toStdString();
    EXPECT_TRUE(visibleInWindow(sigma));
}

// An aborted compensated session keeps, in its archive record, the calibration it was
// compensated with (its report said "Calibration: none" while the window showed a compensated
// value).
TEST(MainWindow, AbortedCompensatedSessionRecordsItsCalibration) {
    Gui g(50.0);
    op::LoadedCalibration cal;
    ASSERT_EQ(op::loadCalibration(QStringLiteral(NF_TEST_DATA_DIR "/paper_eq12.json"), op::kDefaultCsvOrder, cal),
              QString());
    g.window->applyCalibration(cal);
    g.window->sessionPanel()->setCompensation(true);
    g.clickFind();
    ASSERT_TRUE(waitFor([&] { return g.window->station().sessionState() == session::SessionState::Acquiring; }, 30000));
    ASSERT_TRUE(waitFor([&] { return g.window->resultPanel()->azimuthText() != QStringLiteral("—"); }, 30000));
    g.window->abortSession();
    ASSERT_TRUE(waitFor([&] { return g.outcome.has_value(); }, 30000));
    EXPECT_EQ(g.outcome->state, session::SessionState::Aborted);
    ASSERT_GT(g.archivedId, 0);
    const auto rec = g.window->station().archive()->session(g.archivedId);
    ASSERT_TRUE(rec.has_value());
    EXPECT_TRUE(rec->plan.compensation);
    EXPECT_FALSE(rec->calibration.sha256.isEmpty());
    EXPECT_EQ(rec->calibration.name, cal.identity().name);
}

}  // namespace
}  // namespace nf::ui
