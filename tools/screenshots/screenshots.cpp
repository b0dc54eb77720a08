#include "tools/screenshots/screenshots.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTabWidget>
#include <QTemporaryDir>

#include <cstdio>
#include <functional>
#include <numbers>

#include "app/settings/app_settings.h"
#include "app/presentation/budget_inputs.h"
#include "app/station/calibration_loader.h"
#include "core/recording/binary_recording.h"
#include "core/simulator.h"
#include "core/units.h"
#include "devices/emulator/gnss_emulator.h"
#include "ui/archive_browser.h"
#include "ui/calibration_dialog.h"
#include "ui/calibration_wizard.h"
#include "ui/characterise_dialog.h"
#include "ui/error_budget_view.h"
#include "ui/gnss_position_dialog.h"
#include "ui/main_window.h"
#include "ui/connection_dialog.h"
#include "ui/session_panel.h"
#include "ui/settings_dialog.h"
#include "tools/screenshots/job_screenshot.h"
#include "tools/screenshots/screenshot_steps.h"

namespace nf::gui {

int renderScreenshots(const QString& directory, const QString& calibrationFile) {
    if (!QDir().mkpath(directory)) {
        std::fprintf(stderr, "northfinder-screenshots: cannot create %s\n", directory.toUtf8().constData());
        return 1;
    }
    // A scratch archive and settings file, so that the user's own are never touched.
    QTemporaryDir scratch;
    const QString settingsPath = scratch.filePath(QStringLiteral("settings.ini"));
    ui::MainWindowOptions options;
    options.archivePath = scratch.filePath(QStringLiteral("archive.sqlite"));
    options.simulatorTimeScale = 20.0;
    op::AppSettings windowSettings(settingsPath);
    {
        // A sample site, so that the pictures show a filled-in session.
        op::AppSettings& s = windowSettings;
        op::SiteSettings site;
        site.name = QStringLiteral("Pillar A");
        site.latitude_rad = 30.0 * std::numbers::pi / 180.0;
        op::SessionDefaults d;
        d.duration_s = 120.0;
        for (const QString& e : {s.setDefaultSite(site), s.setSessionDefaults(d)})
            if (!e.isEmpty()) {
                std::fprintf(stderr, "northfinder-screenshots: %s\n", e.toUtf8().constData());
                return 1;
            }
        // The pictures with a calibration show the paper's turntable, whose calibration it is:
        // the simulator's encoder carries that error (an ideal one, compensated with it,
        // would rightly be flagged).
        if (!calibrationFile.isEmpty()) {
            op::DeviceChoice devices = s.devices();
            devices.simEncoderError = true;
            if (const QString e = s.setDevices(devices); !e.isEmpty()) {
                std::fprintf(stderr, "northfinder-screenshots: %s\n", e.toUtf8().constData());
                return 1;
            }
        }
    }

    op::Station station;
    ui::MainWindow window(station, windowSettings, options);
    window.resize(1400, 900);
    window.show();
    bool ok = true;
    if (!waitUntil([&] { return window.station().linkState() == op::LinkState::Connected; }, 5000)) {
        std::fprintf(stderr, "northfinder-screenshots: the simulator did not connect\n");
        return 1;
    }
    if (!calibrationFile.isEmpty()) {
        op::LoadedCalibration c;
        if (QString e = op::loadCalibration(calibrationFile, op::kDefaultCsvOrder, c); !e.isEmpty()) {
            std::fprintf(stderr, "northfinder-screenshots: %s\n", e.toUtf8().constData());
            return 1;
        }
        window.applyCalibration(c);
    }
    ok &= save(&window, directory, QStringLiteral("main-idle.png"));

    auto runSession = [&](bool grabRunning) {
        window.findButton()->click();
        if (grabRunning) {
            waitUntil([&] { return window.progressBar()->value() > 450; }, 60000);
            ok &= save(&window, directory, QStringLiteral("main-running.png"));
        }
        return waitUntil([&] { return !window.station().isRunning() && window.station().lastOutcome().has_value(); },
                         120000);
    };
    if (!runSession(true)) {
        std::fprintf(stderr, "northfinder-screenshots: the session did not finish\n");
        return 1;
    }
    ok &= save(&window, directory, QStringLiteral("main-done.png"));
    // A 1280x720 laptop screen: the result box is brought into view after a session.
    {
        const QSize size = window.size();
        window.resize(1280, 720);
        settle(200);
        window.showResultBox();
        settle(200);
        ok &= save(&window, directory, QStringLiteral("main-1280x720.png"));
        window.resize(size);
        settle(200);
    }

    // Two more sessions (one with reversal) so that the archive has something to browse.
    window.sessionPanel()->setReversal(true);
    runSession(false);
    window.sessionPanel()->setReversal(false);
    runSession(false);
    window.resize(1400, 1250);  // room for the docked archive below the plots
    window.toggleArchive();
    window.archiveBrowser()->selectSessions({window.station().sessionId()});
    settle(600);
    ok &= save(window.archiveBrowser(), directory, QStringLiteral("archive-browser.png"));
    ok &= save(&window, directory, QStringLiteral("main-archive.png"));

    if (!calibrationFile.isEmpty()) {
        ui::CalibrationDialog dialog(30.0 * std::numbers::pi / 180.0, 30.0 * std::numbers::pi / 180.0,
                                     10.0 * std::numbers::pi / 180.0, &window);
        dialog.resize(980, 720);
        dialog.show();
        dialog.loadFile(calibrationFile);
        ok &= save(&dialog, directory, QStringLiteral("calibration-dialog.png"));
    }
    {
        // After "Test connection" on the simulator: what two seconds of reading showed.
        ui::ConnectionDialog dialog(&window);
        dialog.show();
        bool tested = false;
        QObject::connect(&dialog, &ui::ConnectionDialog::testFinished, [&] { tested = true; });
        dialog.testConnection();
        if (!waitUntil([&] { return tested; }, 15000)) {
            std::fprintf(stderr, "northfinder-screenshots: the connection test did not finish\n");
            ok = false;
        }
        ok &= save(&dialog, directory, QStringLiteral("connection-dialog.png"));
    }
    {
        ui::SettingsDialog dialog(windowSettings, &window);
        dialog.show();
        ok &= save(&dialog, directory, QStringLiteral("settings-dialog.png"));
    }
    {
        // Settings > Archive with the office archive's server filled in (no password field).
        ui::SettingsDialog dialog(windowSettings, &window);
        if (auto* tabs = dialog.findChild<QTabWidget*>()) tabs->setCurrentIndex(tabs->count() - 1);
        const std::pair<const char*, const char*> fields[] = {
            {"officeHost", "office.example.com"}, {"officeDatabase", "northfinder"}, {"officeUser", "field"}};
        for (const auto& [name, text] : fields)
            if (auto* edit = dialog.findChild<QLineEdit*>(QString::fromLatin1(name)))
                edit->setText(QString::fromLatin1(text));
        dialog.resize(640, 600);
        dialog.show();
        ok &= save(&dialog, directory, QStringLiteral("settings-office.png"));
    }
    {
        // Position from GNSS: the real NMEA receiver on the emulator's GNSS pty, with an RTK fix.
        devices::GnssEmulatorOptions gnss;
        gnss.link = scratch.filePath(QStringLiteral("gnss"));
        gnss.receiver.latitude_deg = 30.51;
        gnss.receiver.longitude_deg = 114.305;
        gnss.receiver.mslHeight_m = 23.5;
        gnss.receiver.geoidSeparation_m = -11.2;
        gnss.receiver.quality = gnss::FixQuality::RtkFixed;
        gnss.receiver.satellites = 14;
        gnss.receiver.hdop = 0.7;
        devices::GnssEmulator emulator(gnss);
        ok &= emulator.start().isEmpty() && windowSettings.setGnssPort({gnss.link, 9600}).isEmpty();
        ui::GnssPositionDialog dialog(windowSettings, devices::makeNmeaGnssReceiver, &window);
        dialog.show();
        dialog.openReceiver();
        ok &= waitUntil([&] { return dialog.acceptButton()->isEnabled(); }, 5000);
        ok &= save(&dialog, directory, QStringLiteral("gnss-position-dialog.png"));
    }
    {
        // The calibration wizard's result page after a short run (2 turns each way) on the
        // simulator's eq. 12 turntable.
        ui::CalibrationWizardContext context;
        context.site.latitude_rad = 30.0 * std::numbers::pi / 180.0;
        ui::CalibrationWizard wizard(window.station(), context, &window);
        wizard.resize(1100, 800);
        wizard.setTurns(2);
        wizard.show();
        wizard.next();
        if (waitUntil([&] { return wizard.runFinished(); }, 120000) && wizard.result().valid) {
            wizard.next();
            ok &= save(&wizard, directory, QStringLiteral("calibration-wizard.png"));
        } else {
            std::fprintf(stderr, "northfinder-screenshots: the calibration did not finish: %s\n",
                         wizard.statusText().toUtf8().constData());
            ok = false;
        }
    }
    {
        Site site;
        site.latitude_rad = 30.0 * std::numbers::pi / 180.0;
        const SimulationConfig& sim = window.station().deviceSettings().simulation;
        ui::ErrorBudgetView view(
            op::budgetInputsFor(site, window.station().instrumentProfile(), nullptr, &sim, 600.0, false), QString(),
            &window);
        view.show();
        ok &= save(&view, directory, QStringLiteral("error-budget.png"));
    }
    {
        // The gyro characterisation of an hour on the turning table: a 0.003 deg/sqrt(h) gyro
        // with a rate random walk, so that the plot shows both slopes and its band.
        SimulationConfig c;
        c.site.latitude_rad = 30.0 * std::numbers::pi / 180.0;
        c.duration_s = 3600.0;
        c.gyro.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.003);
        c.gyro.rate_random_walk_rad_s_sqrt_s = units::degPerHourToRadPerSec(2e-3);
        c.seed = 31;
        RecordingHeader h;
        h.source = "simulator";
        h.site = c.site;
        h.instrument = c.instrument;
        const QString recording = scratch.filePath(QStringLiteral("gyro-1h.nfr"));
        if (std::string e = writeBinaryRecording(recording.toStdString(), h, simulate(c)); !e.empty()) {
            std::fprintf(stderr, "northfinder-screenshots: %s\n", e.c_str());
            ok = false;
        } else {
            ui::CharacteriseDialog dialog(windowSettings, &window);
            dialog.resize(1000, 720);
            dialog.show();
            dialog.addFiles({recording});
            bool finished = false;
            QObject::connect(&dialog, &ui::CharacteriseDialog::finished, [&](bool) { finished = true; });
            if (QString e = dialog.run(); e.isEmpty() && waitUntil([&] { return finished; }, 120000) && dialog.shown())
                ok &= save(&dialog, directory, QStringLiteral("characterise-dialog.png"));
            else {
                std::fprintf(stderr, "northfinder-screenshots: the characterisation failed: %s\n",
                             (e.isEmpty() ? dialog.errorText() : e).toUtf8().constData());
                ok = false;
            }
        }
    }
    window.station().disconnectDevices();
    ok &= renderJobScreenshots(directory);
    return ok ? 0 : 1;
}

}  // namespace nf::gui
