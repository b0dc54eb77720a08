// devices::Emulator in process, over its real pseudo-terminals: the turntable pty is framed by
// the same capped responder as the simulated link, and the scheduled faults fire.
#include "devices/emulator/emulator.h"

#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "devices/client/profile_acquisition.h"
#include "devices/gyro_profile.h"
#include "devices/link/serial_link.h"
#include "qt_wait.h"
#include "session.h"

namespace nf::devices {
namespace {

using test::waitFor;

EmulatorOptions optionsIn(const QTemporaryDir& dir) {
    EmulatorOptions o;
    o.turntableLink = dir.filePath("turntable");
    o.gyroLink = dir.filePath("gyro");
    o.timeScale = 10.0;
    return o;
}

TEST(Emulator, OverlongTurntableLineIsRefusedOnceAndTheNextLineIsServed) {
    test::qtApp();
    QTemporaryDir dir;
    const EmulatorOptions o = optionsIn(dir);
    devices::Emulator emulator(test::paperSession(123.0, 1), o);
    ASSERT_EQ(emulator.start(), QString());
    SerialLink link(o.turntableLink, 115200);
    QString error;
    ASSERT_TRUE(link.open(&error)) << error.toStdString();
    QByteArray got;
    QObject::connect(&link, &Link::readyRead, [&] { got += link.readAll(); });
    // More than the old emulator's 4096-byte buffer, which answered the tail as a command.
    link.write(QByteArray(10000, 'A') + "\nSTAT?\n");
    ASSERT_TRUE(waitFor([&] { return got.count('\n') >= 2; }, 3000)) << got.toStdString();
    waitFor([] { return false; }, 200);  // and nothing else comes
    const QList<QByteArray> lines = got.split('\n');
    ASSERT_EQ(got.count('\n'), 2) << got.toStdString();
    EXPECT_EQ(lines[0], "ERR 2 bad argument: line longer than 256 bytes\r");
    EXPECT_TRUE(lines[1].startsWith("STAT IDLE 0.000 ")) << lines[1].toStdString();
}

// A board of another kind (the example frame profile) on a real pty, read by the profile
// driver: its start line starts the stream, the frames decode without a CRC error, its stop
// line stops it.
TEST(Emulator, ABoardOfAFrameProfileStreamsOverThePty) {
    test::qtApp();
    QTemporaryDir dir;
    EmulatorOptions o = optionsIn(dir);
    GyroProfile profile;
    ASSERT_EQ(
        loadGyroProfile(QStringLiteral(NF_TEST_DATA_DIR "/../../resources/profiles/board-example-be.json"), profile),
        QString());
    o.gyroProfile = std::make_shared<const protocol::FrameProfile>(profile.frame);
    devices::Emulator emulator(test::paperSession(123.0, 1), o);
    ASSERT_EQ(emulator.start(), QString());
    ProfileAcquisition board(new SerialLink(o.gyroLink, 921600), profile);
    bool connected = false;
    quint64 samples = 0;
    QObject::connect(&board, &Acquisition::connected, [&](const BoardInfo& info) {
        connected = true;
        EXPECT_EQ(info.profileName, QStringLiteral("example big-endian board"));
        EXPECT_EQ(info.countsPerTurn, 8388608u);
    });
    QObject::connect(&board, &Acquisition::samplesReceived, [&](const QVector<Sample>& v) { samples += v.size(); });
    board.connectDevice();
    ASSERT_TRUE(waitFor([&] { return connected; }, 2000));
    waitFor([] { return false; }, 200);
    EXPECT_EQ(board.statistics().frames, 0u) << "the board waits for its start line";
    board.startStreaming();
    ASSERT_TRUE(waitFor([&] { return samples > 2000; }, 5000)) << samples;  // 10x: 10 kHz
    board.stopStreaming();
    waitFor([] { return false; }, 300);
    const quint64 stopped = board.statistics().frames;
    waitFor([] { return false; }, 300);
    EXPECT_EQ(board.statistics().frames, stopped) << "the stop line stops the stream";
    EXPECT_EQ(board.statistics().crcErrors, 0u);
    EXPECT_EQ(board.statistics().lostFrames, 0u);
    EXPECT_FALSE(board.lastFrameFields().empty());
}

TEST(Emulator, RefusesALinkPathThatIsAFileAndChangesNothing) {
    test::qtApp();
    QTemporaryDir dir;
    EmulatorOptions o = optionsIn(dir);
    QFile file(o.gyroLink);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.close();
    devices::Emulator emulator(test::paperSession(123.0, 1), o);
    const QString e = emulator.start();
    EXPECT_TRUE(e.contains(o.gyroLink) && e.contains("not a symlink")) << e.toStdString();
    EXPECT_FALSE(QFileInfo(o.turntableLink).isSymLink());  // the first pty is not left behind
    EXPECT_TRUE(QFileInfo(o.gyroLink).isFile());
}

TEST(Emulator, ScheduledFaultsFireOnTheWallClock) {
    test::qtApp();
    QTemporaryDir dir;
    EmulatorOptions o = optionsIn(dir);
    o.unplugAfter_s = 0.1;
    o.replugAfter_s = 0.1;
    o.turntableFaultAfter_s = 0.1;
    o.exitAfter_s = 0.4;
    devices::Emulator emulator(test::paperSession(123.0, 1), o);
    QStringList status;
    bool finished = false;
    QObject::connect(&emulator, &Emulator::status, [&](const QString& s) { status << s; });
    QObject::connect(&emulator, &Emulator::finished, [&] { finished = true; });
    ASSERT_EQ(emulator.start(), QString());
    ASSERT_TRUE(waitFor([&] { return finished; }, 3000));
    ASSERT_EQ(status.size(), 2) << status.join("; ").toStdString();
    EXPECT_EQ(status[0], "gyro: unplugged");
    EXPECT_EQ(status[1], "gyro: replugged -> " + emulator.gyroPty());
    EXPECT_TRUE(QFileInfo(o.gyroLink).isSymLink());
    EXPECT_EQ(emulator.world().turntable().state(), devicesim::TurntableState::Fault);
}

}  // namespace
}  // namespace nf::devices
