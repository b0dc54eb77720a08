// northfinder-cli: simulate sessions, find north from recordings, analyse error budgets.
#include <QCoreApplication>
#include <QGuiApplication>

#include <csignal>
#include <cstring>
#include <memory>

#include <cstdio>

#include "app/cli/cli_common.h"
#include "app/cli/commands.h"

namespace {

const char* kUsage =
    "Usage: northfinder-cli COMMAND [options]\n"
    "\n"
    "Commands:\n"
    "  simulate   simulate a north-finding session and write a recording (.nfr or .csv)\n"
    "  find       find north from a recording (or two, CW and CCW), or from --simulate\n"
    "  analyze    predicted azimuth bias of an encoder error (bias), Cramer-Rao sigma (crlb)\n"
    "  emulate    serve a simulated turntable, acquisition board and GNSS receiver on pseudo-terminals\n"
    "  monitor    print decoded frames and link statistics of an acquisition board\n"
    "  archive    list, show, reprocess and export archived sessions; push to and pull from the office archive\n"
    "  calibrate  calibrate the turntable's periodic angle error with the gyro (CW and CCW turns)\n"
    "  characterize  Allan deviation of the gyro and its ARW, bias instability, rate random walk\n"
    "  convergence  meridian convergence, scale factor and grid coordinates of a point (PROJ)\n"
    "  position   wait for a fix from a GNSS receiver (NMEA) and print its position\n"
    "  job        orientation jobs: new, add-station, add-line, run, decide, show, report\n"
    "\n"
    "Run 'northfinder-cli COMMAND --help' for the options of a command.\n"
    "Angles accept decimal degrees or DMS (30°15'20\", 30:15:20, 30.25N).\n";

}  // namespace

int main(int argc, char** argv) {
    // Past a file-size limit a write then fails with EFBIG, which is reported ("File too
    // large") with nothing partial left behind, instead of the signal killing the process.
    std::signal(SIGXFSZ, SIG_IGN);
    // A PDF report needs fonts and a paint engine, i.e. a QGuiApplication; headless is fine.
    bool needsGui = false;
    for (int i = 1; i < argc; ++i)
        needsGui = needsGui || std::strcmp(argv[i], "--pdf") == 0 || std::strcmp(argv[i], "--plot") == 0;
    if (needsGui && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    std::unique_ptr<QCoreApplication> appHolder(needsGui ? new QGuiApplication(argc, argv)
                                                         : new QCoreApplication(argc, argv));
    QCoreApplication::setApplicationName("northfinder-cli");
    QCoreApplication::setApplicationVersion(NF_VERSION);
    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::fputs(kUsage, args.isEmpty() ? stderr : stdout);
        return args.isEmpty() ? 2 : 0;
    }
    if (args[0] == "--version" || args[0] == "-v") {
        std::printf("northfinder-cli %s\n", NF_VERSION);
        return 0;
    }
    const QString command = args.takeFirst();
    try {
        if (command == "simulate") return nf::cli::runSimulate(args);
        if (command == "find") return nf::cli::runFind(args);
        if (command == "analyze" || command == "analyse") return nf::cli::runAnalyze(args);
        if (command == "emulate") return nf::cli::runEmulate(args);
        if (command == "monitor") return nf::cli::runMonitor(args);
        if (command == "archive") return nf::cli::runArchive(args);
        if (command == "calibrate") return nf::cli::runCalibrate(args);
        if (command == "characterize" || command == "characterise") return nf::cli::runCharacterize(args);
        if (command == "convergence") return nf::cli::runConvergence(args);
        if (command == "position") return nf::cli::runPosition(args);
        if (command == "job") return nf::cli::runJob(args);
        std::fprintf(stderr, "northfinder-cli: unknown command '%s' (try --help)\n", command.toUtf8().constData());
        return 2;
    } catch (const nf::cli::UsageError& e) {
        std::fprintf(stderr, "northfinder-cli %s: %s\n", command.toUtf8().constData(), e.message.toUtf8().constData());
        return 2;
    }
}
