// northfinder-screenshots: renders the documentation's screenshots (docs/screenshots) from the
// real main window on the simulator, in a scratch archive and settings file.
//   northfinder-screenshots DIR [--calibration FILE] [--language en|zh_CN] [--job-only]
#include <QApplication>
#include <QCommandLineParser>

#include <cstdio>

#include "app/settings/translation_loader.h"
#include "tools/screenshots/job_screenshot.h"
#include "tools/screenshots/screenshots.h"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("northfinder-screenshots"));
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral("Render the documentation's screenshots of North Finder into DIR."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("DIR"), QStringLiteral("Folder the PNG files are written to."));
    p.addOption({QStringLiteral("calibration"),
                 QStringLiteral("Calibration file the screenshots load (default: none)."), QStringLiteral("file")});
    p.addOption({QStringLiteral("job-only"), QStringLiteral("Render only the orientation job's screenshots.")});
    p.addOption({QStringLiteral("language"), QStringLiteral("User-interface language: en or zh_CN (default: en)."),
                 QStringLiteral("code")});
    p.process(app);
    if (p.positionalArguments().size() != 1) {
        std::fprintf(stderr, "northfinder-screenshots: expected one folder (see --help)\n");
        return 2;
    }
    const QString language =
        p.isSet(QStringLiteral("language")) ? p.value(QStringLiteral("language")) : QStringLiteral("en");
    QString error;
    if (!nf::op::applyLanguage(language, &error)) {
        std::fprintf(stderr, "northfinder-screenshots: language %s: %s\n", language.toUtf8().constData(),
                     error.toUtf8().constData());
        return 2;
    }
    if (p.isSet(QStringLiteral("job-only")))
        return nf::gui::renderJobScreenshots(p.positionalArguments().front()) ? 0 : 1;
    return nf::gui::renderScreenshots(p.positionalArguments().front(), p.value(QStringLiteral("calibration")));
}
