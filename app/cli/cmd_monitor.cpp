// northfinder-cli monitor: decoded frames and link statistics of an acquisition board, live.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.h"
#include "commands.h"
#include "live_loop.h"
#include "turntable_monitor.h"
#include "devices/client/profile_acquisition.h"
#include "devices/client/protocol_acquisition.h"
#include "devices/link/serial_link.h"

namespace {

// One line of a profile board's last frame: each field in its unit, its wire value after it.
void printFields(const std::vector<nf::protocol::DecodedField>& fields) {
    for (const nf::protocol::DecodedField& f : fields) {
        const std::string name(nf::protocol::quantityName(f.quantity));
        std::printf("%s %.10g", name.c_str(), f.value);
        if (f.raw != f.value) std::printf(" (raw %.17g)", f.raw);
        std::printf("  ");
    }
    std::printf("\n");
}

}  // namespace

namespace nf::cli {
int runMonitor(const QStringList& args) {
    QCommandLineParser p;
    p.addOption(QCommandLineOption("gyro", "Serial port or device path of the acquisition board.", "port"));
    p.addOption(QCommandLineOption("baud", "Baud rate (default 921600).", "N"));
    p.addOption(QCommandLineOption(
        "gyro-profile", "The board's frame profile (JSON); prints every field of the frames it describes.", "file"));
    p.addOption(QCommandLineOption("every", "Print every Nth sample (default 1000).", "N"));
    p.addOption(QCommandLineOption("duration", "Stop after this long (default: until interrupted).", "s"));
    addTurntableMonitorOptions(p);
    if (!parseOrHelp(p, "monitor", args, "Print decoded frames and link statistics of an acquisition board.")) return 0;
    if (!p.isSet("gyro")) throw UsageError{"--gyro PORT is required"};
    const qint32 baud = readBaud(p, "baud", 921600);
    const double every = p.isSet("every") ? readNumber(p, "every") : 1000.0;
    if (!(every >= 1)) throw UsageError{"--every: must be >= 1"};
    const double duration = p.isSet("duration") ? readNumber(p, "duration") : -1.0;

    const devices::GyroProfile profile = readGyroProfileOption(p);
    auto* link = new devices::SerialLink(p.value("gyro"), baud);
    std::unique_ptr<devices::Acquisition> owned;
    if (profile.path.isEmpty()) owned = std::make_unique<devices::ProtocolAcquisition>(link);
    else owned = std::make_unique<devices::ProfileAcquisition>(link, profile);
    devices::Acquisition& board = *owned;
    if (!profile.path.isEmpty())
        std::printf("profile: %s (%s), sha256 %s\n", profile.name.toUtf8().constData(),
                    profile.path.toUtf8().constData(), profile.sha256.toLatin1().constData());
    int exitCode = 0;
    quint64 seen = 0;
    QObject::connect(&board, &devices::Acquisition::errorOccurred, [&](const QString& m) {
        std::fprintf(stderr, "northfinder-cli monitor: %s\n", m.toUtf8().constData());
        if (!board.isConnected()) {
            exitCode = 1;
            QCoreApplication::quit();
        }
    });
    QObject::connect(&board, &devices::Acquisition::disconnected, [&](const QString&) {
        exitCode = 1;
        QCoreApplication::quit();
    });
    QObject::connect(&board, &devices::Acquisition::connected, [&](const devices::BoardInfo& info) {
        std::printf("board: %s, %u counts/turn, %.4f\"/pulse, %.1f Hz\n", info.identity.toUtf8().constData(),
                    info.countsPerTurn, info.scaleFactor_rad * 206264.80624709636, info.sampleRate_hz);
        board.startStreaming();
    });
    QObject::connect(&board, &devices::Acquisition::samplesReceived, [&](const QVector<Sample>& samples) {
        if (!profile.path.isEmpty()) {
            // A board being brought up: its fields as it sent them (the last frame of the batch).
            const quint64 before = seen;
            seen += static_cast<quint64>(samples.size());
            if (before == 0 || before / static_cast<quint64>(every) != seen / static_cast<quint64>(every))
                printFields(board.lastFrameFields());
            return;
        }
        for (const Sample& s : samples) {
            if (seen++ % static_cast<quint64>(every) != 0) continue;
            std::printf("seq %10u  t %10u us  gyro %10u  enc %10u  flags %04x  %.2f C\n", s.sequence, s.time_us,
                        s.gyro_count, s.encoder_count, s.flags, static_cast<double>(s.temperature_c));
        }
    });
    QTimer stats;
    QObject::connect(&stats, &QTimer::timeout, [&] {
        const devices::LinkStatistics l = board.statistics();
        std::printf("link: %llu frames, %llu CRC errors, %llu resyncs, %llu gaps (%llu lost), %llu bytes discarded\n",
                    static_cast<unsigned long long>(l.frames), static_cast<unsigned long long>(l.crcErrors),
                    static_cast<unsigned long long>(l.resyncs), static_cast<unsigned long long>(l.sequenceGaps),
                    static_cast<unsigned long long>(l.lostFrames), static_cast<unsigned long long>(l.discardedBytes));
        std::fflush(stdout);
    });
    stats.start(1000);
    if (duration > 0) QTimer::singleShot(static_cast<int>(duration * 1000), [] { QCoreApplication::quit(); });
    QTimer::singleShot(0, &board, [&] { board.connectDevice(); });
    const std::unique_ptr<devices::Turntable> turntable = startTurntableMonitor(p, exitCode);
    runUntilFinishedOrInterrupted();
    if (board.isStreaming()) board.stopStreaming();
    return exitCode;
}

}  // namespace nf::cli
