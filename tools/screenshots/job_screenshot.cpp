#include "tools/screenshots/job_screenshot.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QTemporaryDir>

#include <cstdio>
#include <functional>

#include "app/settings/app_settings.h"
#include "app/station/orientation_job.h"
#include "app/station/station.h"
#include "core/units.h"
#include "ui/job_angle_field.h"
#include "ui/job_beta_dialog.h"
#include "ui/job_menu.h"
#include "ui/main_window.h"
#include "tools/screenshots/screenshot_steps.h"

namespace nf::gui {
namespace {

bool complain(const QString& what) {
    std::fprintf(stderr, "northfinder-screenshots: job: %s\n", what.toUtf8().constData());
    return false;
}

}  // namespace

bool renderJobScreenshots(const QString& directory) {
    if (!QDir().mkpath(directory)) return complain(QStringLiteral("cannot create %1").arg(directory));
    // The simulator's reference direction points at T; the known edge is given α₀ = T + β₀ +
    // 45″ − γ₀, so the job finds an instrument constant of 45″.
    const double t = units::degToRad(123.456), beta0 = units::degToRad(10.0), betaLine = units::degToRad(200.0);
    const double gamma = units::degToRad(21.0 / 60.0 + 0.05 / 3600.0);  // 30° N, 114.7° E on EPSG:4547

    QTemporaryDir scratch;
    const QString ini = scratch.filePath(QStringLiteral("settings.ini"));
    op::AppSettings settings(ini);
    op::DeviceChoice d;
    d.simAzimuth_rad = t;
    d.simArw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.00002);
    Instrument profile = settings.instrument();
    profile.arw_rad_sqrt_s = d.simArw_rad_sqrt_s;
    op::SessionDefaults defaults;
    defaults.duration_s = 60.0;
    op::SiteSettings site;
    site.name = QStringLiteral("K1");
    site.latitude_rad = units::degToRad(30.0);
    for (const QString& e : {settings.setDevices(d), settings.setInstrument(profile),
                             settings.setSessionDefaults(defaults), settings.setDefaultSite(site)})
        if (!e.isEmpty()) return complain(e);

    ui::MainWindowOptions options;
    options.archivePath = scratch.filePath(QStringLiteral("archive.sqlite"));
    options.simulatorTimeScale = 200.0;
    op::Station station;
    ui::MainWindow window(station, settings, options);
    window.resize(1400, 900);
    window.show();
    if (!waitUntil([&] { return station.linkState() == op::LinkState::Connected; }, 5000))
        return complain(QStringLiteral("the simulator did not connect"));

    runs::OrientationJob& job = window.jobMenu()->job();
    runs::JobSettings js;
    js.name = QStringLiteral("Tunnel 3 baseline");
    js.instrument = QStringLiteral("NF-1 (simulated)");
    runs::StationEntry at;
    at.geodetic = survey::GeodeticPosition{units::degToRad(30.0), units::degToRad(114.7), 25.0};
    runs::GridChoice grid;
    grid.crs = QStringLiteral("EPSG:4547");
    at.grid = grid;
    survey::Line known{.name = "K1-K2",
                       .station = "K1",
                       .target = "K2",
                       .knownEdge = true,
                       .gridAzimuth_rad = units::wrapTwoPi(t + beta0 + units::arcsecToRad(45.0) - gamma),
                       .gridAzimuthSigma_rad = units::arcsecToRad(1.0)};
    survey::Line orient{.name = "P1-P2", .station = "P1", .target = "P2", .gridAzimuth_rad = std::nullopt};
    QStringList errors = {job.create(js)};
    for (const char* name : {"K1", "K2", "P1", "P2"}) {
        runs::StationEntry s = name[1] == '1' ? at : runs::StationEntry{};
        s.name = QLatin1String(name);
        errors << job.addStation(s);
    }
    errors << job.addLine(known) << job.addLine(orient);
    for (const QString& e : errors)
        if (!e.isEmpty()) return complain(e);

    // 3-2-3: Find North, then β in the dialog each run asks.
    for (int run = 0; run < 8; ++run) {
        const bool onLine = job.nextStep().line == "P1-P2";
        window.findNorth();
        if (!waitUntil([&] { return window.jobMenu()->betaDialog() != nullptr; }, 120000))
            return complain(QStringLiteral("run %1 did not end: %2").arg(run + 1).arg(window.stateText()));
        ui::JobBetaDialog* b = window.jobMenu()->betaDialog();
        b->betaField()->edit()->setText(QString::number(units::radToDeg(onLine ? betaLine : beta0), 'f', 8));
        b->sigmaField()->edit()->setText(QStringLiteral("1"));
        b->tryAccept();
        if (!b->errorText().isEmpty()) return complain(b->errorText());
        waitUntil([&] { return window.jobMenu()->betaDialog() == nullptr; }, 5000);
    }
    bool ok = save(&window, directory, QStringLiteral("job-dock.png"));
    window.resize(1280, 720);
    ok &= save(&window, directory, QStringLiteral("job-dock-1280x720.png"));
    station.disconnectDevices();
    return ok;
}

}  // namespace nf::gui
