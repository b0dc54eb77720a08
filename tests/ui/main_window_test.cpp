// The main window on the simulator in accelerated time, driven the way an operator drives it:
// Find North to Done (the result within 3 sigma of the simulated truth, the session in the
// archive), Abort, an unplugged board mid-session (a dialog, Failed, data kept), and unit
// switching (the result text converts back to the same azimuth in every unit).
#include <gtest/gtest.h>

#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

#include "app/operator/app_settings.h"
#include "devices/simulated/simulated_instrument.h"
#include "gui_app.h"
#include "ui/main_window.h"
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
        {
            op::AppSettings s(ini);
            op::DeviceChoice d;
            d.simAzimuth_rad = azimuthDeg * kDegToRad;
            d.simArw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
            d.simEncoderError = false;
            EXPECT_EQ(s.setDevices(d), QString());
            Instrument profile = s.instrument();
            profile.arw_rad_sqrt_s = d.simArw_rad_sqrt_s;
            EXPECT_EQ(s.setInstrument(profile), QString());
            op::SessionDefaults defaults;
            defaults.duration_s = 300.0;
            EXPECT_EQ(s.setSessionDefaults(defaults), QString());
        }
        truth_rad = azimuthDeg * kDegToRad;
        MainWindowOptions o;
        o.settingsPath = ini;
        o.archivePath = dir.filePath("archive.sqlite");
        o.simulatorTimeScale = timeScale;
        window = std::make_unique<MainWindow>(o);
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
    EXPECT_TRUE(g.window->resultPanel()->sigmaText().contains("″") || g.window->resultPanel()->sigmaText().contains("\""));

    ASSERT_GT(g.archivedId, 0);
    const auto sessions = g.window->station().archive()->listSessions();
    ASSERT_EQ(sessions.size(), 1);
    EXPECT_EQ(sessions[0].state, archive::SessionState::Done);
    ASSERT_TRUE(sessions[0].azimuth_rad.has_value());
    EXPECT_DOUBLE_EQ(*sessions[0].azimuth_rad, g.outcome->result.azimuth_rad);
    // The QA lights were judged.
    const auto checks = g.window->resultPanel()->checks();
    ASSERT_EQ(checks.size(), 6);  // earth rate, residuals, encoder noise, dropped, table rate, tilt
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
    ASSERT_TRUE(g.outcome->result.valid);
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
    EXPECT_EQ(texts[0], texts[4]);  // back to degrees: the same text as before
}

}  // namespace
}  // namespace nf::ui
