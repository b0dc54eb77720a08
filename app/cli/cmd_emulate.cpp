// northfinder-cli emulate: both instruments on pseudo-terminals, from the simulator, speaking
// the real protocols in real time (or accelerated), until interrupted.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli_common.h"
#include "commands.h"
#include "live_loop.h"
#include "core/units.h"
#include "devices/pty/pty_endpoint.h"
#include "devices/sim/simulated_world.h"

namespace nf::cli {
namespace {

// The controller's side of the turntable pty: command lines in, reply lines out after the
// model's reply delay, none while it is stalled.
class TurntablePort : public QObject {
public:
    TurntablePort(devices::PtyEndpoint& pty, devicesim::TurntableModel& model, double timeScale)
        : pty_(pty), model_(model), timeScale_(timeScale) {
        connect(&pty_, &devices::PtyEndpoint::received, this, [this](const QByteArray& b) { onBytes(b); });
    }

private:
    void onBytes(const QByteArray& bytes) {
        buffer_ += bytes;
        int nl;
        while ((nl = buffer_.indexOf('\n')) >= 0) {
            const QByteArray line = buffer_.left(nl);
            buffer_.remove(0, nl + 1);
            if (model_.stalled()) continue;
            const QByteArray reply = QByteArray::fromStdString(model_.handleLine(line.toStdString())) + "\r\n";
            const int ms = static_cast<int>(std::lround(model_.replyDelay() * 1000.0 / timeScale_));
            QTimer::singleShot(ms, this, [this, reply] { pty_.write(reply); });
        }
        if (buffer_.size() > 4096) buffer_.clear();  // no line end in sight: a babbling host
    }
    devices::PtyEndpoint& pty_;
    devicesim::TurntableModel& model_;
    double timeScale_;
    QByteArray buffer_;
};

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
    if (!parseOrHelp(p, "emulate", args, "Serve both instruments on pseudo-terminals from the simulator."))
        return 0;
    if (!p.isSet("turntable-link") || !p.isSet("gyro-link")) throw UsageError{"--turntable-link and --gyro-link are required"};
    for (const char* o : {"duration", "reverse", "start-at-rest"})
        if (p.isSet(o)) throw UsageError{QStringLiteral("--%1 does not apply: the table does what the controller is told").arg(o)};

    const SimulationConfig config = readSimulationConfig(p, /*calibrationIsTruth=*/false);
    const double timeScale = optionalNumber(p, "time-scale", 1.0);
    if (!(timeScale > 0 && timeScale <= 1000)) throw UsageError{"--time-scale: must be in (0, 1000]"};

    devicesim::SimulatedWorld world(config);
    devicesim::BoardFaults& faults = world.board().faults();
    faults.dropFraction = optionalNumber(p, "drop", 0.0);
    faults.corruptFraction = optionalNumber(p, "corrupt", 0.0);
    faults.garbageFraction = optionalNumber(p, "garbage", 0.0);
    for (double f : {faults.dropFraction, faults.corruptFraction, faults.garbageFraction})
        if (!(f >= 0 && f <= 1)) throw UsageError{"--drop, --corrupt, --garbage: fractions in [0, 1]"};
    world.turntable().setReplyDelay(optionalNumber(p, "reply-delay", 0.0) * 1e-3);
    world.turntable().setRefuseCommands(p.isSet("turntable-refuse"));

    devices::PtyEndpoint turntablePty, boardPty;
    const QString boardLink = p.value("gyro-link");
    if (QString e = turntablePty.open(p.value("turntable-link")); !e.isEmpty()) return failure("emulate", e);
    if (QString e = boardPty.open(boardLink); !e.isEmpty()) return failure("emulate", e);
    TurntablePort turntablePort(turntablePty, world.turntable(), timeScale);
    std::vector<std::uint8_t> out;
    QObject::connect(&boardPty, &devices::PtyEndpoint::received, [&](const QByteArray& b) {
        out.clear();
        world.board().receive(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(b.constData()),
                                                            static_cast<std::size_t>(b.size())),
                              out);
        if (!out.empty() && !faults.stalled)
            boardPty.write(QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size())));
    });
    std::printf("turntable: %s -> %s\ngyro: %s -> %s\n", p.value("turntable-link").toUtf8().constData(),
                turntablePty.slavePath().toUtf8().constData(), boardLink.toUtf8().constData(),
                boardPty.slavePath().toUtf8().constData());
    std::fflush(stdout);

    QElapsedTimer wall;
    wall.start();
    qint64 last = 0;
    QTimer tick;
    tick.setTimerType(Qt::PreciseTimer);
    tick.setInterval(2);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        const qint64 now = wall.nsecsElapsed();
        const double dt = std::min(0.25, static_cast<double>(now - last) * 1e-9);
        last = now;
        out.clear();
        world.advance(dt * timeScale, out);
        world.turntable().hearNothingFor(dt);  // the controller's watchdog counts real time
        if (!out.empty() && boardPty.isOpen())
            boardPty.write(QByteArray(reinterpret_cast<const char*>(out.data()), static_cast<qsizetype>(out.size())));
    });
    tick.start();

    // Scheduled faults, in wall-clock seconds from the start (read before the event loop runs:
    // nothing may throw from inside it).
    const double replugAfter = optionalNumber(p, "replug-after", -1.0);
    auto at = [&](const char* option, auto action) {
        if (!p.isSet(option)) return;
        const double s = readNumber(p, option);
        if (!(s >= 0)) throw UsageError{QStringLiteral("--%1: must be >= 0").arg(option)};
        QTimer::singleShot(static_cast<int>(s * 1000), action);
    };
    at("unplug-after", [&] {
        boardPty.close();
        std::printf("gyro: unplugged\n");
        std::fflush(stdout);
        if (replugAfter >= 0) {
            QTimer::singleShot(static_cast<int>(replugAfter * 1000), [&] {
                if (QString e = boardPty.open(boardLink); !e.isEmpty()) std::fprintf(stderr, "replug: %s\n", e.toUtf8().constData());
                std::printf("gyro: replugged -> %s\n", boardPty.slavePath().toUtf8().constData());
                std::fflush(stdout);
            });
        }
    });
    at("stall-board-after", [&] { faults.stalled = true; });
    at("stall-turntable-after", [&] { world.turntable().setStalled(true); });
    at("turntable-fault-after", [&] { world.turntable().injectFault(devicesim::TurntableFault::Drive); });
    at("exit-after", [] { requestInterrupt(); });

    runUntilFinishedOrInterrupted();
    turntablePty.close();
    boardPty.close();
    return 0;
}

}  // namespace nf::cli
