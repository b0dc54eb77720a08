// northfinder-cli emulate: both instruments on pseudo-terminals, from the simulator, speaking
// the real protocols in real time (or accelerated), until interrupted; and/or a GNSS receiver
// writing NMEA at a given position. The machinery is devices::Emulator and
// devices::GnssEmulator; this file reads the options and runs them.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <cstdio>
#include <cmath>
#include <memory>
#include <optional>

#include "cli_common.h"
#include "commands.h"
#include "core/strict_number.h"
#include "core/units.h"
#include "devices/emulator/emulator.h"
#include "devices/emulator/gnss_emulator.h"
#include "live_loop.h"

namespace nf::cli {
namespace {

double optionalNumber(const QCommandLineParser& p, const char* name, double fallback) {
    return p.isSet(name) ? readNumber(p, name) : fallback;
}

// --position LAT,LON,H: latitude and longitude in any form the site accepts, H in metres.
void readPosition(const QCommandLineParser& p, devices::GnssEmulatorOptions& o) {
    const QStringList parts = p.value("position").split(',');
    if (parts.size() != 3) throw UsageError{"--position: expected LAT,LON,H (e.g. 30.5,114.3,25)"};
    const units::ParseResult lat = units::parseLatitude(parts[0].trimmed().toStdString());
    if (!lat.ok()) throw UsageError{"--position: latitude: " + QString::fromStdString(lat.error)};
    const units::ParseResult lon = units::parseLongitude(parts[1].trimmed().toStdString());
    if (!lon.ok()) throw UsageError{"--position: longitude: " + QString::fromStdString(lon.error)};
    const std::optional<double> h = parseFiniteNumber(parts[2].trimmed().toStdString());
    if (!h || *h < -1000.0 || *h > 10000.0)
        throw UsageError{QStringLiteral("--position: height '%1' is not a number in [-1000, 10000] m").arg(parts[2])};
    gnss::ReceiverReport& r = o.receiver;
    r.latitude_deg = units::radToDeg(lat.value);
    r.longitude_deg = units::radToDeg(lon.value);
    if (!(std::abs(r.latitude_deg) <= 90.0)) throw UsageError{"--position: latitude beyond 90 degrees"};
    if (!(std::abs(r.longitude_deg) <= 180.0)) throw UsageError{"--position: longitude beyond 180 degrees"};
    r.mslHeight_m = *h;
}

devices::GnssEmulatorOptions readGnssOptions(const QCommandLineParser& p, double timeScale) {
    if (!p.isSet("position")) throw UsageError{"--gnss-link needs --position LAT,LON,H"};
    devices::GnssEmulatorOptions o;
    o.link = p.value("gnss-link");
    o.timeScale = timeScale;
    readPosition(p, o);
    if (p.isSet("geoid-separation")) {
        o.receiver.geoidSeparation_m = readNumber(p, "geoid-separation");
        if (!(std::abs(*o.receiver.geoidSeparation_m) <= 200.0))
            throw UsageError{"--geoid-separation: must be in [-200, 200] m"};
    }
    if (p.isSet("gnss-quality")) {
        const double q = readNumber(p, "gnss-quality");
        if (!(q >= 0 && q <= 8 && q == std::floor(q))) throw UsageError{"--gnss-quality: a whole number 0 to 8"};
        o.receiver.quality = static_cast<gnss::FixQuality>(static_cast<int>(q));
        if (!gnss::isFix(o.receiver.quality)) o.receiver.satellites = 3;  // too few for a fix
    }
    o.garbage = p.isSet("gnss-garbage");
    return o;
}

}  // namespace

int runEmulate(const QStringList& args) {
    QCommandLineParser p;
    p.addOption(QCommandLineOption("turntable-link", "Symlink to create for the turntable's pty.", "path"));
    p.addOption(QCommandLineOption("gyro-link", "Symlink to create for the acquisition board's pty.", "path"));
    p.addOption(QCommandLineOption("gyro-profile", "Serve a board of this frame profile's kind (JSON file).", "file"));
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
    p.addOption(QCommandLineOption("turntable-modbus",
                                   "Serve the turntable as a Modbus RTU drive with this register map "
                                   "(turntable profile, JSON) instead of the line protocol.",
                                   "profile"));
    p.addOption(QCommandLineOption("exit-after", "Stop after this long (default: until interrupted).", "s"));
    p.addOption(QCommandLineOption("gnss-link", "Symlink to create for a GNSS receiver's pty (NMEA 0183).", "path"));
    p.addOption(QCommandLineOption("position",
                                   "The GNSS receiver's position: latitude, longitude, height above mean "
                                   "sea level (m); also the simulated site's latitude.",
                                   "lat,lon,h"));
    p.addOption(QCommandLineOption("geoid-separation", "GGA geoid separation (default: not sent).", "m"));
    p.addOption(QCommandLineOption("gnss-quality", "GGA fix quality, 0 (no fix) to 8 (default 1: GPS).", "q"));
    p.addOption(
        QCommandLineOption("gnss-garbage", "Garbage, bad checksums and over-long lines around every GNSS epoch."));
    addSiteOptions(p);
    addInstrumentOptions(p);
    addSimulationOptions(p);
    if (!parseOrHelp(p, "emulate", args,
                     "Serve both instruments (and a GNSS receiver) on pseudo-terminals from the simulator."))
        return 0;
    const bool instruments = p.isSet("turntable-link") || p.isSet("gyro-link");
    if (instruments && !(p.isSet("turntable-link") && p.isSet("gyro-link")))
        throw UsageError{"--turntable-link and --gyro-link go together"};
    if (!instruments && !p.isSet("gnss-link"))
        throw UsageError{"--turntable-link and --gyro-link, or --gnss-link, are required"};
    for (const char* o : {"position", "geoid-separation", "gnss-quality", "gnss-garbage"})
        if (p.isSet(o) && !p.isSet("gnss-link")) throw UsageError{QStringLiteral("--%1 needs --gnss-link").arg(o)};
    for (const char* o : {"duration", "reverse", "start-at-rest"})
        if (p.isSet(o))
            throw UsageError{QStringLiteral("--%1 does not apply: the table does what the controller is told").arg(o)};

    SimulationConfig config = readSimulationConfig(p, /*calibrationIsTruth=*/false);
    const double timeScale = optionalNumber(p, "time-scale", 1.0);
    if (!(timeScale > 0 && timeScale <= 1000)) throw UsageError{"--time-scale: must be in (0, 1000]"};
    std::optional<devices::GnssEmulatorOptions> gnssOptions;
    if (p.isSet("gnss-link")) {
        gnssOptions = readGnssOptions(p, timeScale);
        // One world: the gyro senses the Earth's rate at the latitude the receiver reports.
        if (!p.isSet("latitude")) {
            config.site.latitude_rad = units::degToRad(gnssOptions->receiver.latitude_deg);
            if (const std::string e = validate(config.site); !e.empty())
                throw UsageError{"--position: " + QString::fromStdString(e)};
        }
    }

    devices::EmulatorOptions o;
    o.turntableLink = p.value("turntable-link");
    o.gyroLink = p.value("gyro-link");
    if (p.isSet("gyro-profile"))
        o.gyroProfile = std::make_shared<const protocol::FrameProfile>(readGyroProfileOption(p).frame);
    o.timeScale = timeScale;
    o.boardFaults.dropFraction = optionalNumber(p, "drop", 0.0);
    o.boardFaults.corruptFraction = optionalNumber(p, "corrupt", 0.0);
    o.boardFaults.garbageFraction = optionalNumber(p, "garbage", 0.0);
    for (double f : {o.boardFaults.dropFraction, o.boardFaults.corruptFraction, o.boardFaults.garbageFraction})
        if (!(f >= 0 && f <= 1)) throw UsageError{"--drop, --corrupt, --garbage: fractions in [0, 1]"};
    o.replyDelay_s = optionalNumber(p, "reply-delay", 0.0) * 1e-3;
    o.turntableRefuses = p.isSet("turntable-refuse");
    if (p.isSet("turntable-modbus")) {
        if (!instruments) throw UsageError{"--turntable-modbus needs --turntable-link and --gyro-link"};
        if (p.isSet("reply-delay"))
            throw UsageError{"--reply-delay applies to the line protocol only, not with --turntable-modbus"};
        devices::TurntableProfile profile;
        if (QString e = devices::loadTurntableProfile(p.value("turntable-modbus"), profile); !e.isEmpty())
            throw UsageError{"--turntable-modbus: " + e};
        o.turntableModbus = profile;
    }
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

    auto print = [](const QString& line) {
        std::printf("%s\n", line.toUtf8().constData());
        std::fflush(stdout);
    };
    std::unique_ptr<devices::Emulator> emulator;
    if (instruments) {
        emulator = std::make_unique<devices::Emulator>(config, o);
        if (QString e = emulator->start(); !e.isEmpty()) return failure("emulate", e);
        print(QStringLiteral("turntable: %1 -> %2").arg(o.turntableLink, emulator->turntablePty()));
        if (o.turntableModbus)
            print(QStringLiteral("turntable: Modbus RTU slave %1, %2 baud (%3)")
                      .arg(o.turntableModbus->slaveId)
                      .arg(o.turntableModbus->baud)
                      .arg(o.turntableModbus->name));
        print(QStringLiteral("gyro: %1 -> %2").arg(o.gyroLink, emulator->gyroPty()));
        QObject::connect(emulator.get(), &devices::Emulator::status, print);
        QObject::connect(emulator.get(), &devices::Emulator::problem,
                         [](const QString& m) { std::fprintf(stderr, "%s\n", m.toUtf8().constData()); });
        QObject::connect(emulator.get(), &devices::Emulator::finished, [] { requestInterrupt(); });
    } else if (o.exitAfter_s >= 0) {
        QTimer::singleShot(static_cast<int>(o.exitAfter_s * 1000), [] { requestInterrupt(); });
    }
    std::unique_ptr<devices::GnssEmulator> gnss;
    if (gnssOptions) {
        gnss = std::make_unique<devices::GnssEmulator>(*gnssOptions);
        if (QString e = gnss->start(); !e.isEmpty()) return failure("emulate", e);
        print(QStringLiteral("gnss: %1 -> %2").arg(gnssOptions->link, gnss->ptyPath()));
    }

    runUntilFinishedOrInterrupted();
    if (emulator) {
        // What the table was doing when the emulator ended: tests read it to see a session
        // leave the table at rest even when the controller had stopped answering.
        const devicesim::TurntableModel& table = emulator->world().turntable();
        print(QStringLiteral("turntable at exit: %1, %2 deg/s")
                  .arg(QString::fromStdString(std::string(devicesim::turntableStateName(table.state()))))
                  .arg(units::radToDeg(table.trueRate()), 0, 'f', 3));
        emulator->stop();
    }
    if (gnss) gnss->stop();
    return 0;
}

}  // namespace nf::cli
