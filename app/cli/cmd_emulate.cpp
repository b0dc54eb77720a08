// northfinder-cli emulate: both instruments on pseudo-terminals, from the simulator, speaking
// the real protocols in real time (or accelerated), until interrupted. The machinery is
// devices::Emulator; this file reads the options and runs it.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <cstdio>

#include "cli_common.h"
#include "commands.h"
#include "devices/emulator/emulator.h"
#include "live_loop.h"

namespace nf::cli {
namespace {

double optionalNumber(const QCommandLineParser& p, const char* name, double fallback) {
    return p.isSet(name) ? readNumber(p, name) : fallback;
}

}  // namespace

int runEmulate(const QStringList& args) {
    QCommandLineParser p;
    p.addOption(QCommandLineOption("turntable-link", "Symlink to create for the turntable's pty.", "path"));
    p.addOption(QCommandLineOption("gyro-link", "Symlink to create for the acquisition board's pty.", "path"));
    p.addOption(QCommandLineOption("time-scale", "Simulated seconds per second (default 1: real time).", "x"));
    p.addOption(QCommandLineOption("drop", "Fraction of frames lost (default 0).", "fraction"));
    p.addOption(QCommandLineOption("corrupt", "Fraction of frames with a flipped bit (default 0).", "fraction"));
    p.addOption(QCommandLineOption("garbage", "Chance per frame of a burst of garbage (default 0).", "fraction"));
    p.addOption(QCommandLineOption("reply-delay", "Turntable reply delay (default 0).", "ms"));
    p.addOption(QCommandLineOption("unplug-after", "Remove the board's pty after this long (wall clock).", "s"));
    p.addOption(QCommandLineOption("replug-after", "Recreate it this long after unplugging.", "s"));
    p.addOption(QCommandLineOption("stall-board-after", "The board stops sending after this long.", "s"));
    p.addOption(QCommandLineOption("stall-turntable-after", "The turntable stops answering after this long.", "s"));
    p.addOption(QCommandLineOption("turntable-fault-after", "A drive fault after this long.", "s"));
    p.addOption(QCommandLineOption("turntable-refuse", "The controller refuses motion commands (local mode)."));
    p.addOption(QCommandLineOption("exit-after", "Stop after this long (default: until interrupted).", "s"));
    addSiteOptions(p);
    addInstrumentOptions(p);
    addSimulationOptions(p);
    if (!parseOrHelp(p, "emulate", args, "Serve both instruments on pseudo-terminals from the simulator.")) return 0;
    if (!p.isSet("turntable-link") || !p.isSet("gyro-link"))
        throw UsageError{"--turntable-link and --gyro-link are required"};
    for (const char* o : {"duration", "reverse", "start-at-rest"})
        if (p.isSet(o))
            throw UsageError{QStringLiteral("--%1 does not apply: the table does what the controller is told").arg(o)};

    const SimulationConfig config = readSimulationConfig(p, /*calibrationIsTruth=*/false);
    const double timeScale = optionalNumber(p, "time-scale", 1.0);
    if (!(timeScale > 0 && timeScale <= 1000)) throw UsageError{"--time-scale: must be in (0, 1000]"};

    devices::EmulatorOptions o;
    o.turntableLink = p.value("turntable-link");
    o.gyroLink = p.value("gyro-link");
    o.timeScale = timeScale;
    o.boardFaults.dropFraction = optionalNumber(p, "drop", 0.0);
    o.boardFaults.corruptFraction = optionalNumber(p, "corrupt", 0.0);
    o.boardFaults.garbageFraction = optionalNumber(p, "garbage", 0.0);
    for (double f : {o.boardFaults.dropFraction, o.boardFaults.corruptFraction, o.boardFaults.garbageFraction})
        if (!(f >= 0 && f <= 1)) throw UsageError{"--drop, --corrupt, --garbage: fractions in [0, 1]"};
    o.replyDelay_s = optionalNumber(p, "reply-delay", 0.0) * 1e-3;
    o.turntableRefuses = p.isSet("turntable-refuse");
    // Scheduled faults, in wall-clock seconds from the start (read before the event loop runs:
    // nothing may throw from inside it).
    o.replugAfter_s = optionalNumber(p, "replug-after", -1.0);
    auto after = [&](const char* option) {
        if (!p.isSet(option)) return -1.0;
        const double s = readNumber(p, option);
        if (!(s >= 0)) throw UsageError{QStringLiteral("--%1: must be >= 0").arg(option)};
        return s;
    };
    o.unplugAfter_s = after("unplug-after");
    o.stallBoardAfter_s = after("stall-board-after");
    o.stallTurntableAfter_s = after("stall-turntable-after");
    o.turntableFaultAfter_s = after("turntable-fault-after");
    o.exitAfter_s = after("exit-after");

    devices::Emulator emulator(config, o);
    if (QString e = emulator.start(); !e.isEmpty()) return failure("emulate", e);
    auto print = [](const QString& line) {
        std::printf("%s\n", line.toUtf8().constData());
        std::fflush(stdout);
    };
    print(QStringLiteral("turntable: %1 -> %2").arg(o.turntableLink, emulator.turntablePty()));
    print(QStringLiteral("gyro: %1 -> %2").arg(o.gyroLink, emulator.gyroPty()));
    QObject::connect(&emulator, &devices::Emulator::status, print);
    QObject::connect(&emulator, &devices::Emulator::problem,
                     [](const QString& m) { std::fprintf(stderr, "%s\n", m.toUtf8().constData()); });
    QObject::connect(&emulator, &devices::Emulator::finished, [] { requestInterrupt(); });

    runUntilFinishedOrInterrupted();
    emulator.stop();
    return 0;
}

}  // namespace nf::cli
