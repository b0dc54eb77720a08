// The connection dialog offscreen: a device profile per device (built-in or a file, a bad
// file named and refused), and "Test connection" on the simulated instrument, with the
// built-in frame and with the example board's profile (the simulated board becomes one).
#include "ui/connection_dialog.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "app/settings/app_settings.h"
#include "gui_app.h"
#include "owning_main_window.h"
#include "qt_wait.h"
#include "ui/main_window.h"

namespace nf::ui {
namespace {

const QString kExample = QStringLiteral(NF_TEST_DATA_DIR "/../../resources/profiles/board-example-be.json");
const QString kServo = QStringLiteral(NF_TEST_DATA_DIR "/../../resources/profiles/turntable-nf-servo.json");

QString label(ConnectionDialog& d, const char* name) { return d.findChild<QLabel*>(QLatin1String(name))->text(); }
QPushButton* button(ConnectionDialog& d, const char* name) { return d.findChild<QPushButton*>(QLatin1String(name)); }

QString runTest(ConnectionDialog& d) {
    QSignalSpy done(&d, &ConnectionDialog::testFinished);
    button(d, "testConnection")->click();
    EXPECT_FALSE(button(d, "testConnection")->isEnabled()) << "one test at a time";
    EXPECT_TRUE(done.wait(15000));
    return d.testReport();
}

TEST(ConnectionDialog, ProfilesAreShownWithNameAndHashAndKeptInTheChoice) {
    test::guiApp();
    ConnectionDialog d;
    EXPECT_TRUE(label(d, "gyroProfileLabel").startsWith(QStringLiteral("Built-in frame")));
    EXPECT_TRUE(label(d, "turntableProfileLabel").startsWith(QStringLiteral("Built-in line protocol")));
    ConnectionChoice c;
    c.gyroProfile = kExample;
    c.turntableProfile = kServo;
    d.setChoice(c);
    EXPECT_TRUE(label(d, "gyroProfileLabel").contains(QStringLiteral("example big-endian board")));
    EXPECT_TRUE(label(d, "gyroProfileLabel").contains(QStringLiteral("SHA-256")));
    EXPECT_TRUE(label(d, "turntableProfileLabel").startsWith(QStringLiteral("NF servo drive (Modbus RTU")))
        << label(d, "turntableProfileLabel").toStdString();
    EXPECT_TRUE(label(d, "turntableProfileLabel").contains(QStringLiteral("turntable-nf-servo.json")));
    EXPECT_TRUE(label(d, "turntableProfileLabel").contains(QStringLiteral("SHA-256")));
    EXPECT_EQ(d.choice().gyroProfile, kExample);
    EXPECT_EQ(d.choice().turntableProfile, kServo);
    button(d, "gyroProfileBuiltin")->click();
    EXPECT_TRUE(d.choice().gyroProfile.isEmpty());
    EXPECT_EQ(d.choice().turntableProfile, kServo);
}

TEST(ConnectionDialog, AMissingTurntableProfileIsNamedAndRefused) {
    test::guiApp();
    ConnectionDialog d;
    ConnectionChoice c;
    c.turntableProfile = QStringLiteral("/somewhere/drive.json");
    d.setChoice(c);
    EXPECT_EQ(label(d, "turntableProfileLabel"), QStringLiteral("drive.json"));
    QDialogButtonBox* buttons = d.findChild<QDialogButtonBox*>();
    ASSERT_NE(buttons, nullptr);
    EXPECT_FALSE(buttons->button(QDialogButtonBox::Ok)->isEnabled());
    EXPECT_FALSE(button(d, "testConnection")->isEnabled());
    QStringList shown;
    for (QLabel* l : d.findChildren<QLabel*>()) shown << l->text();
    EXPECT_TRUE(shown.join('\n').contains(QStringLiteral("drive.json"))) << shown.join('\n').toStdString();
}

TEST(ConnectionDialog, ASerialChoiceCarriesTheTurntableProfileToTheDevices) {
    ConnectionChoice c;
    c.simulator = false;
    c.turntablePort = QStringLiteral("/dev/ttyUSB0");
    c.gyroPort = QStringLiteral("/dev/ttyUSB1");
    c.turntableProfile = kServo;
    EXPECT_EQ(deviceSettingsFor(c, {}, {}).turntableProfile, kServo);
    // The simulator has no register map: the profile stays out of a simulated connection.
    c.simulator = true;
    EXPECT_TRUE(deviceSettingsFor(c, {}, {}).turntableProfile.isEmpty());
}

TEST(ConnectionDialog, ABadGyroProfileIsNamedAndRefused) {
    test::guiApp();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.json"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "northfinder-frame-profile", "version": 1, "name": "x"})");
    f.close();
    ConnectionDialog d;
    ConnectionChoice c;
    c.gyroProfile = path;
    d.setChoice(c);
    QDialogButtonBox* buttons = d.findChild<QDialogButtonBox*>();
    ASSERT_NE(buttons, nullptr);
    EXPECT_FALSE(buttons->button(QDialogButtonBox::Ok)->isEnabled());
    EXPECT_FALSE(button(d, "testConnection")->isEnabled());
    const QStringList shown = [&] {
        QStringList t;
        for (QLabel* l : d.findChildren<QLabel*>()) t << l->text();
        return t;
    }();
    EXPECT_TRUE(shown.join('\n').contains(QStringLiteral("bad.json: missing \"framing\"")))
        << shown.join('\n').toStdString();
    button(d, "gyroProfileBuiltin")->click();
    EXPECT_TRUE(buttons->button(QDialogButtonBox::Ok)->isEnabled());
}

TEST(ConnectionDialog, TestConnectionReadsTheSimulatedInstrument) {
    test::guiApp();
    ConnectionDialog d;
    d.setTestDuration(700);
    d.setChoice(ConnectionChoice{});  // the simulator, the built-in frame
    const QString report = runTest(d);
    EXPECT_TRUE(report.contains(QStringLiteral("frames/s; 0 CRC errors, 0 frames lost"))) << report.toStdString();
    EXPECT_TRUE(report.contains(QStringLiteral("Last frame: sequence = "))) << report.toStdString();
    EXPECT_TRUE(report.contains(QStringLiteral("temperature = "))) << report.toStdString();
    EXPECT_TRUE(report.contains(QStringLiteral("Turntable: "))) << report.toStdString();
    EXPECT_FALSE(report.contains(QStringLiteral("not connected"))) << report.toStdString();
    EXPECT_TRUE(button(d, "testConnection")->isEnabled());
}

TEST(ConnectionDialog, TestConnectionReadsABoardOfTheChosenProfile) {
    test::guiApp();
    ConnectionDialog d;
    d.setTestDuration(700);
    ConnectionChoice c;
    c.gyroProfile = kExample;
    d.setChoice(c);
    const QString report = runTest(d);
    EXPECT_TRUE(report.contains(QStringLiteral("example big-endian board (frame profile "))) << report.toStdString();
    EXPECT_TRUE(report.contains(QStringLiteral("0 CRC errors"))) << report.toStdString();
    EXPECT_TRUE(report.contains(QStringLiteral("encoder_count = "))) << report.toStdString();
    EXPECT_TRUE(report.contains(QStringLiteral("gyro_increment = "))) << report.toStdString();
    // About 1000 frames/s for 0.7 s: the rate shows the board streamed at its profile's rate.
    const qsizetype at = report.indexOf(QStringLiteral(" frames/s"));
    ASSERT_GT(at, 0);
    const double fps =
        report.mid(report.lastIndexOf(' ', at - 1) + 1, at - report.lastIndexOf(' ', at - 1) - 1).toDouble();
    EXPECT_GT(fps, 500);
    EXPECT_LT(fps, 1500);
    // NF_SCREENSHOT=FILE.png: the documentation's picture of the dialog after a test.
    if (const QString shot = qEnvironmentVariable("NF_SCREENSHOT"); !shot.isEmpty()) {
        d.show();
        test::waitFor([] { return false; }, 200);
        EXPECT_TRUE(d.grab().save(shot));
    }
}

// The profiles chosen in the dialog are remembered: accepting it stores both paths in the
// settings, and the next start shows them in the dialog again.
TEST(ConnectionDialog, ChosenProfilesAreRememberedInTheSettingsAcrossARestart) {
    test::guiApp();
    QTemporaryDir dir;
    const QString ini = dir.filePath("settings.ini");
    MainWindowOptions o;
    o.archivePath = dir.filePath("archive.sqlite");
    o.simulatorTimeScale = 300.0;
    {
        test::OwningMainWindow w(ini, o);
        w.openConnectionDialog();
        auto* d = w.findChild<ConnectionDialog*>();
        ASSERT_NE(d, nullptr);
        ConnectionChoice c = d->choice();
        EXPECT_TRUE(c.gyroProfile.isEmpty() && c.turntableProfile.isEmpty());
        c.gyroProfile = kExample;
        c.turntableProfile = kServo;
        d->setChoice(c);
        d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        const op::DeviceChoice stored = op::AppSettings(ini).devices();
        EXPECT_EQ(stored.gyroProfile, kExample);
        EXPECT_EQ(stored.turntableProfile, kServo);
        // The simulated board became a board of the chosen profile.
        EXPECT_TRUE(test::waitFor([&] { return w.station().linkState() == op::LinkState::Connected; }, 5000));
        EXPECT_EQ(w.station().gyroProfile().name, QStringLiteral("example big-endian board"));
        w.close();
    }
    o.autoConnectSimulator = false;
    test::OwningMainWindow w(ini, o);
    w.openConnectionDialog();
    auto* d = w.findChild<ConnectionDialog*>();
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->choice().gyroProfile, kExample);
    EXPECT_EQ(d->choice().turntableProfile, kServo);
    EXPECT_TRUE(label(*d, "gyroProfileLabel").contains(QStringLiteral("example big-endian board")));
    EXPECT_TRUE(label(*d, "turntableProfileLabel").startsWith(QStringLiteral("NF servo drive (Modbus RTU")));
}

}  // namespace
}  // namespace nf::ui
