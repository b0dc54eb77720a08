// The whole serial path over real pseudo-terminals: `northfinder-cli emulate` serves both
// instruments, the real serial drivers talk to them, the estimator runs on what arrives.
#include <gtest/gtest.h>

#include <QDir>
#include <QJsonDocument>
#include <QJsonArray>
#include <QJsonObject>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <cmath>
#include <random>

#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "devices/client/protocol_acquisition.h"
#include "devices/client/protocol_turntable.h"
#include "devices/link/serial_link.h"
#include "emulator_process.h"
#include "qt_wait.h"
#include "session.h"

namespace nf::devices {
namespace {

using test::waitFor;

// The emulator with this file's instrument (azimuth 123°, ARW 0.003°/√h) and `extra`.
class Emulator : public test::EmulatorProcess {
public:
    explicit Emulator(const QStringList& extra)
        : EmulatorProcess(protocolTestInstrument() + extra) {}
};

struct Client {
    ProtocolTurntable turntable;
    ProtocolAcquisition board;
    QVector<Sample> samples;
    QStringList errors;
    bool turntableUp = false, boardUp = false, boardGone = false;
    Client(const QString& tt, const QString& gy, qint32 gyroBaud = 921600)
        : turntable(new SerialLink(tt, 115200)), board(new SerialLink(gy, gyroBaud)) {
        QObject::connect(&board, &Acquisition::samplesReceived, [this](const QVector<Sample>& v) { samples += v; });
        QObject::connect(&board, &Acquisition::errorOccurred, [this](const QString& m) { errors << m; });
        QObject::connect(&turntable, &Turntable::errorOccurred, [this](const QString& m) { errors << m; });
        QObject::connect(&turntable, &Turntable::connected, [this](const QString&) { turntableUp = true; });
        QObject::connect(&board, &Acquisition::connected, [this](const BoardInfo&) { boardUp = true; });
        QObject::connect(&board, &Acquisition::disconnected, [this](const QString&) { boardGone = true; });
    }
    bool connectBoth() {
        turntable.connectDevice();
        board.connectDevice();
        return waitFor([this] { return turntableUp && boardUp; }, 3000);
    }
};

TEST(PtyEndToEnd, ShortSessionGivesTheSimulatedAzimuthWithin3Sigma) {
    Emulator emu({"--time-scale", "10"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    Client c(emu.turntable(), emu.gyro());
    ASSERT_TRUE(c.connectBoth()) << c.errors.join("; ").toStdString();
    c.turntable.setAcceleration(20.0 * kDegToRad);
    c.turntable.setRate(10.0 * kDegToRad);
    // Settle: 1 s of simulated time is 0.1 s here.
    waitFor([] { return false; }, 300);
    c.board.startStreaming();
    ASSERT_TRUE(waitFor([&] { return c.samples.size() >= 60000; }, 15000)) << c.samples.size();
    c.board.stopStreaming();
    waitFor([&] { return !c.board.isStreaming(); }, 1000);
    EXPECT_EQ(c.board.statistics().lostFrames, 0u);
    EXPECT_EQ(c.board.statistics().crcErrors, 0u);

    const SimulationConfig truth = test::paperSession(123.0, 60);
    EpochBuilder builder(truth.instrument.counts_per_turn);
    const std::vector<Epoch> epochs = builder.convert(std::vector<Sample>(c.samples.begin(), c.samples.end()));
    const FindResult r = estimate(epochs, truth.site, truth.instrument, {});
    ASSERT_TRUE(r.valid) << r.problem;
    EXPECT_LT(std::abs(test::azimuthError(r, truth)), 3.0 * r.sigma_rad)
        << "error " << test::arcsec(test::azimuthError(r, truth)) << "\" sigma " << test::arcsec(r.sigma_rad);
}

TEST(PtyEndToEnd, UnplugIsReportedWithin1sKeepsTheSamplesAndReconnectWorks) {
    Emulator emu({"--unplug-after", "1.5", "--replug-after", "1.0"});
    ASSERT_TRUE(emu.ready());
    Client c(emu.turntable(), emu.gyro());
    ASSERT_TRUE(c.connectBoth());
    c.board.startStreaming();
    ASSERT_TRUE(waitFor([&] { return emu.output().contains("unplugged"); }, 5000));
    QElapsedTimer sinceUnplug;
    sinceUnplug.start();
    ASSERT_TRUE(waitFor([&] { return c.boardGone; }, 1000)) << c.errors.join("; ").toStdString();
    EXPECT_LT(sinceUnplug.elapsed(), 1000);
    EXPECT_TRUE(c.errors.join(" ").contains("device disconnected")) << c.errors.join("; ").toStdString();
    const qsizetype kept = c.samples.size();
    EXPECT_GT(kept, 500);  // what arrived before the unplug is still there

    // Plugged back in: the same driver object connects again, no restart needed.
    ASSERT_TRUE(waitFor([&] { return emu.output().contains("replugged"); }, 3000));
    c.boardUp = false;
    c.board.connectDevice();
    ASSERT_TRUE(waitFor([&] { return c.boardUp; }, 3000)) << c.errors.join("; ").toStdString();
    c.board.startStreaming();
    ASSERT_TRUE(waitFor([&] { return c.samples.size() > kept + 200; }, 3000));
}

TEST(PtyEndToEnd, StalledTurntableGivesATimeoutNotAHang) {
    Emulator emu({"--stall-turntable-after", "0.5"});
    ASSERT_TRUE(emu.ready());
    Client c(emu.turntable(), emu.gyro());
    ASSERT_TRUE(c.connectBoth());
    waitFor([] { return false; }, 700);
    QElapsedTimer t;
    t.start();
    c.turntable.queryStatus();
    ASSERT_TRUE(waitFor([&] { return c.errors.join(" ").contains("not answering"); }, 3000))
        << c.errors.join("; ").toStdString();
    EXPECT_LT(t.elapsed(), 2000);  // 500 ms timeout, one retry
}

TEST(PtyEndToEnd, LiveFindThroughTheSessionControllerAgainstTheEmulator) {
    Emulator emu({"--time-scale", "10"});
    ASSERT_TRUE(emu.ready());
    QProcess find;
    QTemporaryDir store;
    const QString db = store.filePath("a.sqlite");
    find.start(QString(NF_BIN_DIR) + "/northfinder-cli",
               {"find", "--turntable", emu.turntable(), "--gyro", emu.gyro(), "--latitude", "30", "--duration", "60",
                "--json", "--archive", db});
    ASSERT_TRUE(find.waitForStarted(5000));
    ASSERT_TRUE(waitFor([&] { return find.state() == QProcess::NotRunning; }, 30000));
    const QByteArray err = find.readAllStandardError();
    ASSERT_EQ(find.exitCode(), 0) << err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(find.readAllStandardOutput()).object();
    EXPECT_EQ(j["state"].toString(), "Done");
    EXPECT_TRUE(err.contains("[Acquiring]")) << err.toStdString();  // progress goes to stderr
    const double errorDeg = std::remainder(j["azimuth_deg"].toDouble() - 123.0, 360.0);
    EXPECT_LT(std::abs(errorDeg), 3.0 * j["sigma_deg"].toDouble()) << errorDeg;
    EXPECT_NEAR(j["acquired_s"].toDouble(), 60.0, 0.5);
    // Stored, with its raw samples, as a Done session.
    EXPECT_TRUE(err.contains("stored as session 1")) << err.toStdString();
    QProcess show;
    show.start(QString(NF_BIN_DIR) + "/northfinder-cli", {"archive", "show", "1", "--archive", db});
    ASSERT_TRUE(show.waitForFinished(10000));
    const QJsonObject s = QJsonDocument::fromJson(show.readAllStandardOutput()).object();
    EXPECT_EQ(s["state"].toString(), "Done");
    EXPECT_GE(s["samples"].toInt(), 60000);
    EXPECT_EQ(s["results"].toArray().size(), 1);
}

// An archive that refuses the samples mid-session (a file-size limit, as a full disk would):
// the session still ends at rest with its result, the problem is reported once (not once per
// block of samples), and the command fails, since the archive did not keep the run whole.
TEST(PtyEndToEnd, LiveFindWhoseArchiveRefusesSamplesReportsItOnceAndFails) {
    Emulator emu({"--time-scale", "10"});
    ASSERT_TRUE(emu.ready());
    QProcess find;
    QTemporaryDir store;
    find.setChildProcessModifier([] {
        const rlimit limit{256 * 1024, 256 * 1024};  // 60 s at 1 kHz is about 1.9 MB of samples
        setrlimit(RLIMIT_FSIZE, &limit);
    });
    find.start(QString(NF_BIN_DIR) + "/northfinder-cli",
               {"find", "--turntable", emu.turntable(), "--gyro", emu.gyro(), "--latitude", "30", "--duration", "60",
                "--json", "--archive", store.filePath("a.sqlite")});
    ASSERT_TRUE(find.waitForStarted(5000));
    ASSERT_TRUE(waitFor([&] { return find.state() == QProcess::NotRunning; }, 30000));
    const QString err = QString::fromUtf8(find.readAllStandardError());
    EXPECT_EQ(find.exitCode(), 1) << err.toStdString();
    EXPECT_EQ(err.count(QStringLiteral("northfinder-cli find: archive: ")), 1) << err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(find.readAllStandardOutput()).object();
    EXPECT_EQ(j["state"].toString(), "Done");
}

TEST(PtyEndToEnd, LiveCalibrationAgainstTheEmulatorRecoversTheEncoderErrorAndArchivesBothRuns) {
    // The paper's eq. 12 turntable, first two harmonics, a quiet gyro, 10x real time.
    Emulator emu({"--time-scale", "10", "--arw", "0.0003", "--encoder-harmonic", "1:-2.2607:-0.8042",
                  "--encoder-harmonic", "2:0.0953:-1.6863"});
    ASSERT_TRUE(emu.ready());
    QTemporaryDir store;
    const QString db = store.filePath("a.sqlite"), out = store.filePath("cal.json");
    QProcess cal;
    cal.start(QString(NF_BIN_DIR) + "/northfinder-cli",
              {"calibrate", "--turntable", emu.turntable(), "--gyro", emu.gyro(), "--turns", "2", "--latitude", "30",
               "--order", "4", "--archive", db, "--out", out, "--json"});
    ASSERT_TRUE(cal.waitForStarted(5000));
    ASSERT_TRUE(waitFor([&] { return cal.state() == QProcess::NotRunning; }, 50000));
    const QByteArray err = cal.readAllStandardError();
    ASSERT_EQ(cal.exitCode(), 0) << err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(cal.readAllStandardOutput()).object();
    ASSERT_TRUE(j["valid"].toBool()) << err.toStdString();
    const QJsonArray h = j["harmonics"].toArray();
    ASSERT_GE(h.size(), 2);
    const double truth[2][2] = {{-2.2607, -0.8042}, {0.0953, -1.6863}};
    for (int k = 0; k < 2; ++k) {
        const QJsonObject hk = h[k].toObject();
        EXPECT_LT(std::abs(hk["sin_arcsec"].toDouble() - truth[k][0]), 4.0 * hk["sin_sigma_arcsec"].toDouble()) << k;
        EXPECT_LT(std::abs(hk["cos_arcsec"].toDouble() - truth[k][1]), 4.0 * hk["cos_sigma_arcsec"].toDouble()) << k;
        EXPECT_LT(hk["sin_sigma_arcsec"].toDouble(), 0.3) << k;
    }
    EXPECT_EQ(j["source_sessions"].toArray().size(), 2);
    EXPECT_TRUE(QFile::exists(out));
    QProcess list;
    list.start(QString(NF_BIN_DIR) + "/northfinder-cli", {"archive", "list", "--archive", db});
    ASSERT_TRUE(list.waitForFinished(10000));
    const QString listed = QString::fromUtf8(list.readAllStandardOutput());
    const QStringList rows = listed.split('\n', Qt::SkipEmptyParts);
    EXPECT_EQ(rows.size(), 2) << listed.toStdString();  // both runs, each a Done session
    for (const QString& row : rows) EXPECT_TRUE(row.contains("Done")) << row.toStdString();
}

TEST(PtyEndToEnd, TwentyKilohertzStreamArrivesWithoutGaps) {
    Emulator emu({"--sample-rate", "20000"});
    ASSERT_TRUE(emu.ready());
    Client c(emu.turntable(), emu.gyro(), 4000000);
    ASSERT_TRUE(c.connectBoth());
    EXPECT_NEAR(c.board.info().sampleRate_hz, 20000.0, 1e-9);
    c.board.startStreaming();
    ASSERT_TRUE(waitFor([&] { return c.samples.size() >= 60000; }, 10000)) << c.samples.size();
    const LinkStatistics s = c.board.statistics();
    EXPECT_EQ(s.lostFrames, 0u);
    EXPECT_EQ(s.sequenceGaps, 0u);
    EXPECT_EQ(s.crcErrors, 0u);
    for (qsizetype i = 1; i < c.samples.size(); ++i)
        ASSERT_EQ(c.samples[i].sequence - c.samples[i - 1].sequence, 1u) << i;
}

}  // namespace
}  // namespace nf::devices

namespace nf::devices {
namespace {

// The turntable's state as the emulator's controller reports it, asked over its pty.
QString emulatedTableState(const QString& turntablePort) {
    ProtocolTurntable tt(new SerialLink(turntablePort, 115200));
    bool up = false, answered = false;
    QObject::connect(&tt, &Turntable::connected, [&](const QString&) { up = true; });
    QObject::connect(&tt, &Turntable::statusChanged, [&](const TurntableStatus&) { answered = true; });
    tt.connectDevice();
    if (!waitFor([&] { return up; }, 3000)) return "no answer";
    tt.queryStatus();
    if (!waitFor([&] { return answered; }, 3000)) return "no status";
    return stateName(tt.status().state) + (tt.status().rate_rad_s == 0.0 ? QString() : QStringLiteral(" turning"));
}

// The hostile test's case: the board unplugged at a random moment of a live `find`, then
// STAT? to the emulator: idle every time. The controller's watchdog is off here, so it is the
// program's own STOP that is checked (the watchdog is the next test).
TEST(PtyEndToEnd, BoardUnpluggedAtRandomMomentsOfALiveFindLeavesTheTableIdle) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> moment(0.3, 2.5);  // s: spin-up to the end of acquiring
    for (int trial = 0; trial < 5; ++trial) {
        const double unplugAt = moment(rng);
        Emulator emu({"--time-scale", "10", "--unplug-after", QString::number(unplugAt)});
        ASSERT_TRUE(emu.ready());
        QProcess find;
        find.start(QString(NF_BIN_DIR) + "/northfinder-cli",
                   {"find", "--turntable", emu.turntable(), "--gyro", emu.gyro(), "--latitude", "30", "--duration",
                    "30", "--turntable-watchdog", "0"});
        ASSERT_TRUE(find.waitForStarted(5000));
        ASSERT_TRUE(waitFor([&] { return find.state() == QProcess::NotRunning; }, 30000));
        const QByteArray err = find.readAllStandardError();
        EXPECT_NE(find.exitCode(), 0) << trial << ": " << err.toStdString();
        EXPECT_EQ(emulatedTableState(emu.turntable()), "idle")
            << "trial " << trial << " unplug at " << unplugAt << " s: " << err.toStdString();
    }
}

// The field case of a slow controller: every reply comes 700 ms after its command, past the
// driver's 500 ms timeout, over a real pty. Each command is sent twice; the first reply
// answers it and the second must be dropped as late, never taken as the next command's
// answer (which once shifted every later reply by one: "unexpected reply to STOP: ID ...").
TEST(PtyEndToEnd, SlowTurntableRepliesAreNeverMatchedToTheWrongCommand) {
    Emulator emu({"--reply-delay", "700"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    QStringList completed, late, errors;
    TurntableStatus status;
    {
        ProtocolTurntable tt(new SerialLink(emu.turntable(), 115200));
        QObject::connect(&tt, &Turntable::commandCompleted, [&](const QString& c) { completed << c; });
        QObject::connect(&tt, &Turntable::lateReplyDropped, [&](const QString& l) { late << l; });
        QObject::connect(&tt, &Turntable::errorOccurred, [&](const QString& m) { errors << m; });
        QObject::connect(&tt, &Turntable::statusChanged, [&](const TurntableStatus& s) { status = s; });
        // One command at a time, as a session sends them (a STOP would drop queued ones).
        const auto step = [&](auto&& send, qsizetype done) {
            send();
            return waitFor([&] { return completed.size() == done || !errors.isEmpty(); }, 3000);
        };
        ASSERT_TRUE(step([&] { tt.connectDevice(); }, 1)) << errors.join("; ").toStdString();
        ASSERT_TRUE(step([&] { tt.setRate(10.0 * kDegToRad); }, 2)) << completed.join(", ").toStdString();
        ASSERT_TRUE(step([&] { tt.queryStatus(); }, 3)) << completed.join(", ").toStdString();
        ASSERT_TRUE(step([&] { tt.stop(); }, 4)) << completed.join(", ").toStdString();
        EXPECT_TRUE(errors.isEmpty()) << errors.join("; ").toStdString();
        EXPECT_EQ(completed, (QStringList{"ID?", "RATE 10.000", "STAT?", "STOP"}));
        EXPECT_TRUE(tt.isConnected());
        // The STAT? reply is the status line, not the OK owed to RATE: it says the table turns.
        using State = TurntableStatus::State;
        EXPECT_TRUE(status.state == State::Accelerating || status.state == State::Running)
            << stateName(status.state).toStdString();
        EXPECT_GT(status.rate_rad_s, 0.0);
        // The four second replies, each dropped in its turn: ID, OK, STAT, OK.
        ASSERT_TRUE(waitFor([&] { return late.size() == 4; }, 2000)) << late.join("; ").toStdString();
        EXPECT_TRUE(late[0].startsWith("ID")) << late[0].toStdString();
        EXPECT_EQ(late[1], "OK");
        EXPECT_TRUE(late[2].startsWith("STAT")) << late[2].toStdString();
        EXPECT_EQ(late[3], "OK");
    }
    // Left at rest: the STOP was obeyed (asked through a fresh connection, just as slow).
    waitFor([] { return false; }, 500);
    EXPECT_EQ(emulatedTableState(emu.turntable()), "idle");
}

// kill -9 cannot be caught: the controller's watchdog stops the table once the host is silent.
TEST(PtyEndToEnd, KilledProgramIsCaughtByTheControllerWatchdog) {
    Emulator emu({"--time-scale", "10"});
    ASSERT_TRUE(emu.ready());
    QProcess find;
    find.start(QString(NF_BIN_DIR) + "/northfinder-cli",
               {"find", "--turntable", emu.turntable(), "--gyro", emu.gyro(), "--latitude", "30", "--duration", "60",
                "--turntable-watchdog", "1"});
    ASSERT_TRUE(find.waitForStarted(5000));
    QByteArray err;
    ASSERT_TRUE(waitFor(
        [&] {
            err += find.readAllStandardError();
            return err.contains("[Acquiring]");
        },
        10000));
    find.kill();
    ASSERT_TRUE(find.waitForFinished(3000));
    waitFor([] { return false; }, 2500);  // 1 s of silence, then the braking
    EXPECT_EQ(emulatedTableState(emu.turntable()), "idle");
}

}  // namespace
}  // namespace nf::devices
