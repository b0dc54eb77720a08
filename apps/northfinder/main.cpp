// northfinder: the operator GUI. main() builds the settings and the station (devices,
// session, archive) and shows the main window over them; the window owns neither.
//   northfinder                       the main window (settings remembered between runs)
// (The documentation's screenshots come from tools/screenshots: northfinder-screenshots.)
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>

#include <cstdio>
#include <memory>

#include "app/settings/app_settings.h"
#include "app/settings/translation_loader.h"
#include "resources/app_icon.h"
#include "ui/main_window.h"
#include "ui/plot/charts_time_plot.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QString::fromLatin1(nf::op::AppSettings::kOrganization));
    QCoreApplication::setApplicationName(QString::fromLatin1(nf::op::AppSettings::kApplication));
    QCoreApplication::setApplicationVersion(QStringLiteral(NF_VERSION));
    QGuiApplication::setApplicationDisplayName(QStringLiteral("North Finder"));
    QGuiApplication::setDesktopFileName(QStringLiteral("northfinder"));
    QApplication::setWindowIcon(nf::res::applicationIcon());

    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Operator software of a ring-laser-gyro north finder."));
    p.addHelpOption();
    p.addVersionOption();
    p.addOption({QStringLiteral("archive"), QStringLiteral("Session archive file (default: the one in Settings)."),
                 QStringLiteral("file")});
    p.addOption(
        {QStringLiteral("settings"), QStringLiteral("Use this INI file for the settings."), QStringLiteral("file")});
    p.addOption({QStringLiteral("time-scale"),
                 QStringLiteral("Run the simulator this many times faster than real time."), QStringLiteral("x")});
    p.addOption({QStringLiteral("language"),
                 QStringLiteral("User-interface language: en or zh_CN (default: Settings)."), QStringLiteral("code")});
    p.process(app);

    nf::ui::MainWindowOptions options;
    options.archivePath = p.value(QStringLiteral("archive"));
    const QString settingsPath = p.value(QStringLiteral("settings"));
    if (p.isSet(QStringLiteral("time-scale"))) {
        bool ok = false;
        const double x = p.value(QStringLiteral("time-scale")).toDouble(&ok);
        if (!ok || !(x >= 0.1 && x <= 1000.0)) {
            std::fprintf(stderr, "northfinder: --time-scale: expected a number from 0.1 to 1000\n");
            return 2;
        }
        options.simulatorTimeScale = x;
    }
    const auto settings = settingsPath.isEmpty() ? std::make_unique<nf::op::AppSettings>()
                                                 : std::make_unique<nf::op::AppSettings>(settingsPath);
    QString language = p.value(QStringLiteral("language"));
    if (language.isEmpty()) language = settings->language();
    nf::ui::ChartsTimePlot::setOpenGlRequested(settings->openGlPlots());
    QString error;
    if (!nf::op::applyLanguage(language, &error))
        std::fprintf(stderr, "northfinder: language %s: %s\n", language.toUtf8().constData(),
                     error.toUtf8().constData());

    nf::op::Station station;
    nf::ui::MainWindow window(station, *settings, options);
    window.show();
    return app.exec();
}
