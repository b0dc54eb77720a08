// The GNSS path over a real pseudo-terminal: `northfinder-cli emulate --gnss-link` writes
// NMEA, `northfinder-cli position` reads it through the serial port and Qt Positioning. A fix
// gives the emulated position; garbage and no-fix sentences give none; a silent port times out.
#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QFileInfo>
#include <QTemporaryDir>

#include "qt_wait.h"

namespace {

using nf::test::waitFor;

class GnssEmulator {
public:
    explicit GnssEmulator(const QStringList& extra) {
        nf::test::qtApp();
        link_ = dir_.filePath("gnss");
        QStringList args{"emulate", "--gnss-link", link_, "--exit-after", "60"};
        args += extra;
        process_.start(QString(NF_BIN_DIR) + "/northfinder-cli", args);
        ready_ = process_.waitForStarted(5000) && waitFor([this] { return output().contains("gnss: "); }, 5000);
    }
    ~GnssEmulator() {
        process_.terminate();
        if (!process_.waitForFinished(3000)) process_.kill();
    }
    QString output() {
        out_ += QString::fromUtf8(process_.readAllStandardOutput() + process_.readAllStandardError());
        return out_;
    }
    bool ready() const { return ready_; }
    QString link() const { return link_; }

private:
    QTemporaryDir dir_;
    QProcess process_;
    QString link_, out_;
    bool ready_ = false;
};

struct CliRun {
    int code = -1;
    QString out, err;
};

CliRun position(const QStringList& args) {
    QProcess p;
    p.start(QString(NF_BIN_DIR) + "/northfinder-cli", QStringList{"position"} + args);
    CliRun r;
    if (!p.waitForFinished(30000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

TEST(GnssPositionPty, AFixArrivesAndMatchesTheEmulatedPosition) {
    // DMS and a hemisphere letter on the emulator's side, decimals on the receiver's.
    GnssEmulator emu({"--position", "30°30'36\"N,114.305W,23.5", "--geoid-separation", "-11.2", "--gnss-quality", "4",
                      "--time-scale", "5"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    const CliRun r = position({"--gnss", emu.link(), "--timeout", "10", "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString() << r.out.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_NEAR(o["latitude_deg"].toDouble(), 30.51, 1e-7);  // 30°30'36" = 30 + 30/60 + 36/3600
    EXPECT_NEAR(o["longitude_deg"].toDouble(), -114.305, 1e-7);
    EXPECT_NEAR(o["msl_height_m"].toDouble(), 23.5, 1e-3);
    EXPECT_NEAR(o["geoid_separation_m"].toDouble(), -11.2, 1e-9);
    EXPECT_NEAR(o["height_m"].toDouble(), 12.3, 1e-3);  // h = H + N
    EXPECT_EQ(o["height_reference"].toString(), "ellipsoid");
    EXPECT_EQ(o["fix_quality"].toInt(), 4);
    EXPECT_EQ(o["fix_quality_name"].toString(), "RTK fixed");
    EXPECT_EQ(o["satellites"].toInt(), 9);
    EXPECT_NEAR(o["hdop"].toDouble(), 0.9, 1e-9);
}

TEST(GnssPositionPty, GarbageAroundAFixIsRefusedAndTheTruePositionStillComes) {
    GnssEmulator emu({"--position", "-33.8568,151.2153,40", "--gnss-garbage", "--time-scale", "5"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    const CliRun r = position({"--gnss", emu.link(), "--timeout", "10", "--json"});
    ASSERT_EQ(r.code, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    // The refused sentences claim a fix a degree north: never believed.
    EXPECT_NEAR(o["latitude_deg"].toDouble(), -33.8568, 1e-7);
    EXPECT_NEAR(o["longitude_deg"].toDouble(), 151.2153, 1e-7);
    EXPECT_EQ(o["height_reference"].toString(), "mean sea level");
    EXPECT_NEAR(o["height_m"].toDouble(), 40.0, 1e-3);
}

TEST(GnssPositionPty, GarbageAndNoFixSentencesGiveNoPosition) {
    GnssEmulator emu({"--position", "30.5,114.3,20", "--gnss-quality", "0", "--gnss-garbage", "--time-scale", "10"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    const CliRun r = position({"--gnss", emu.link(), "--timeout", "2"});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(r.out.isEmpty()) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains("no fix from " + emu.link() + " within 2 s")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("the receiver reports no fix")) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains("bad checksums")) << r.err.toStdString();
}

TEST(GnssPositionPty, ASilentPortTimesOutWithAClearMessage) {
    // The instrument's turntable pty: a serial port, but no NMEA on it.
    QTemporaryDir dir;
    QProcess emu;
    emu.start(QString(NF_BIN_DIR) + "/northfinder-cli", {"emulate", "--turntable-link", dir.filePath("tt"),
                                                         "--gyro-link", dir.filePath("gy"), "--exit-after", "20"});
    ASSERT_TRUE(emu.waitForStarted(5000));
    ASSERT_TRUE(waitFor([&] { return QFileInfo(dir.filePath("tt")).isSymLink(); }, 5000));
    const CliRun r = position({"--gnss", dir.filePath("tt"), "--timeout", "1"});
    emu.terminate();
    emu.waitForFinished(3000);
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(r.err.contains("within 1 s: no valid NMEA sentence (is the baud rate right?)")) << r.err.toStdString();
}

TEST(GnssPositionPty, BadOptionsAreRefusedNamingThem) {
    const CliRun noPort = position({"--timeout", "1"});
    EXPECT_EQ(noPort.code, 2);
    EXPECT_TRUE(noPort.err.contains("--gnss PORT is required")) << noPort.err.toStdString();
    const CliRun badTimeout = position({"--gnss", "/dev/null", "--timeout", "-1"});
    EXPECT_EQ(badTimeout.code, 2);
    EXPECT_TRUE(badTimeout.err.contains("--timeout")) << badTimeout.err.toStdString();
    const CliRun missing = position({"--gnss", "/nonexistent/gnss", "--timeout", "1"});
    EXPECT_EQ(missing.code, 1);
    EXPECT_TRUE(missing.err.contains("/nonexistent/gnss")) << missing.err.toStdString();
    QProcess e;
    e.start(QString(NF_BIN_DIR) + "/northfinder-cli", {"emulate", "--gnss-link", "/tmp/x", "--position", "95,0,0"});
    ASSERT_TRUE(e.waitForFinished(5000));
    EXPECT_EQ(e.exitCode(), 2);
    EXPECT_TRUE(QString::fromUtf8(e.readAllStandardError()).contains("--position: latitude"));
}

}  // namespace
