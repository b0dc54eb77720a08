// `northfinder-cli find`, `calibrate` and `monitor` with device profiles, over real
// pseudo-terminals against `northfinder-cli emulate --gyro-profile --turntable-modbus`: the
// example big-endian board and a Modbus drive run whole sessions, which are archived with both
// profiles by name and SHA-256 (checked with sha256sum); monitor prints the profile's fields;
// a bad profile is refused, naming the field, before anything is opened. Accelerated time.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>

#include "cli_process.h"
#include "emulator_process.h"
#include "qt_wait.h"
#include "shipped_profiles.h"

namespace nf::test {
namespace {

const QString kExample = shippedProfile("board-example-be.json");
const QString kServo = shippedProfile("turntable-nf-servo.json");
const QString kServoName = QStringLiteral("NF servo drive (Modbus RTU, integer registers)");
const QString kExampleName = QStringLiteral("example big-endian board");

// The emulator with a board of the example profile and a drive of the servo profile.
struct ProfiledEmulator : EmulatorProcess {
    ProfiledEmulator()
        : EmulatorProcess(protocolTestInstrument() + QStringList{"--time-scale", "10", "--gyro-profile", kExample,
                                                                 "--turntable-modbus", kServo}) {}
    QStringList links() const {
        return {"--turntable", turntable(), "--turntable-profile", kServo,
                "--gyro",      gyro(),      "--gyro-profile",      kExample};
    }
};

void expectBothProfiles(const QString& db, int id) {
    const QJsonObject s = runCliJson({"archive", "show", QString::number(id), "--archive", db}, 10000);
    const QJsonObject inst = s["instrument"].toObject();
    EXPECT_EQ(inst["gyro_profile"].toObject()["name"].toString(), kExampleName) << id;
    EXPECT_EQ(inst["gyro_profile"].toObject()["sha256"].toString(), sha256sum(kExample)) << id;
    EXPECT_EQ(inst["turntable_profile"].toObject()["name"].toString(), kServoName) << id;
    EXPECT_EQ(inst["turntable_profile"].toObject()["sha256"].toString(), sha256sum(kServo)) << id;
}

TEST(ProfileCli, FindWithTheExampleBoardAndAModbusDriveGivesTheAzimuthAndArchivesBothProfiles) {
    ProfiledEmulator emu;
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    QTemporaryDir store;
    const QString db = store.filePath("a.sqlite");
    const QJsonObject j = runCliJson(QStringList{"find"} + emu.links() +
                                         QStringList{"--latitude", "30", "--duration", "60", "--json", "--archive", db},
                                     40000);
    EXPECT_EQ(j["state"].toString(), "Done");
    const double errorDeg = std::remainder(j["azimuth_deg"].toDouble() - 123.0, 360.0);
    EXPECT_GT(j["sigma_deg"].toDouble(), 0.0);
    EXPECT_LT(std::abs(errorDeg), 3.0 * j["sigma_deg"].toDouble()) << errorDeg;
    EXPECT_NEAR(j["acquired_s"].toDouble(), 60.0, 0.5);
    expectBothProfiles(db, 1);
    EXPECT_TRUE(emu.end().contains("turntable at exit: IDLE, 0.000 deg/s")) << emu.output().toStdString();
}

TEST(ProfileCli, CalibrateWithBothProfilesArchivesBothRunsWithTheirProfiles) {
    ProfiledEmulator emu;
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    QTemporaryDir store;
    const QString db = store.filePath("a.sqlite"), out = store.filePath("cal.json");
    const CliRun r = runCli(
        QStringList{"calibrate"} + emu.links() +
            QStringList{"--turns", "1", "--latitude", "30", "--order", "2", "--archive", db, "--out", out, "--json"},
        50000);
    ASSERT_EQ(r.code, 0) << r.errText();
    const QJsonObject j = QJsonDocument::fromJson(r.out).object();
    EXPECT_EQ(j["source_sessions"].toArray().size(), 2) << r.out.toStdString();
    EXPECT_TRUE(QFile::exists(out));
    expectBothProfiles(db, 1);
    expectBothProfiles(db, 2);
    EXPECT_TRUE(emu.end().contains("turntable at exit: IDLE, 0.000 deg/s")) << emu.output().toStdString();
}

// The tool a lab brings its board up with: every field of the profile in its unit with its
// wire value, and the link's counters.
TEST(ProfileCli, MonitorPrintsTheDecodedFieldsOfTheProfile) {
    EmulatorProcess emu(EmulatorProcess::protocolTestInstrument() + QStringList{"--gyro-profile", kExample});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    const CliRun r = runCli(
        {"monitor", "--gyro", emu.gyro(), "--gyro-profile", kExample, "--every", "500", "--duration", "2.5"}, 10000);
    ASSERT_EQ(r.code, 0) << r.errText();
    const QString out = QString::fromUtf8(r.out);
    EXPECT_TRUE(out.contains("profile: " + kExampleName + " (" + kExample + "), sha256 " + sha256sum(kExample)))
        << out.toStdString();
    // One line per printed frame, the fields in the profile's order.
    const QStringList lines = out.split('\n');
    const auto fieldLine =
        std::find_if(lines.begin(), lines.end(), [](const QString& l) { return l.startsWith("encoder_count "); });
    ASSERT_NE(fieldLine, lines.end()) << out.toStdString();
    QStringList names;
    for (const QString& word : fieldLine->split(' ', Qt::SkipEmptyParts))
        if (!word.isEmpty() && word[0].isLetter() && word != "(raw") names << word;
    EXPECT_EQ(names, (QStringList{"encoder_count", "gyro_increment", "sequence", "time", "flags", "temperature",
                                  "tilt_x", "tilt_y"}))
        << fieldLine->toStdString();
    // A scaled field shows its wire value beside it (time in 10 us counts).
    EXPECT_TRUE(fieldLine->contains(QRegularExpression(R"(time [0-9.e+-]+ \(raw [0-9]+\))")))
        << fieldLine->toStdString();
    EXPECT_TRUE(out.contains(QRegularExpression(R"(link: [1-9][0-9]+ frames, 0 CRC errors)"))) << out.toStdString();
}

// A profile with two fields on the same byte is refused by find, calibrate and monitor, naming
// the field, before any port is opened (the ports here do not exist: opening one would fail
// with another message) and before any archive is created.
TEST(ProfileCli, ABadGyroProfileIsRefusedNamingTheFieldAndNothingIsStarted) {
    QTemporaryDir dir;
    QFile in(kExample);
    ASSERT_TRUE(in.open(QIODevice::ReadOnly));
    QByteArray text = in.readAll();
    const QByteArray temperature = R"("name": "temperature", "offset": 18)";
    ASSERT_TRUE(text.contains(temperature));
    text.replace(temperature, R"("name": "temperature", "offset": 17)");
    const QString bad = dir.filePath("bad.json");
    QFile out(bad);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(text);
    out.close();
    const QString db = dir.filePath("a.sqlite");
    const QStringList absent{"--turntable", dir.filePath("tt"), "--gyro", dir.filePath("gy"), "--gyro-profile", bad};
    for (const QStringList& args :
         {QStringList{"find", "--latitude", "30", "--duration", "10", "--archive", db} + absent,
          QStringList{"calibrate", "--latitude", "30", "--turns", "1", "--archive", db, "--out",
                      dir.filePath("c.json")} +
              absent,
          QStringList{"monitor", "--gyro", dir.filePath("gy"), "--gyro-profile", bad, "--duration", "1"},
          QStringList{"emulate", "--turntable-link", dir.filePath("tt"), "--gyro-link", dir.filePath("gy"),
                      "--gyro-profile", bad}}) {
        const CliRun r = runCli(args, 10000);
        EXPECT_EQ(r.code, 2) << args.join(' ').toStdString() << ": " << r.errText();
        const QString err = QString::fromUtf8(r.err);
        EXPECT_TRUE(err.contains("--gyro-profile: gyro profile " + bad +
                                 ": fields[5] \"temperature\": bytes 17..18 "
                                 "overlap \"flags\""))
            << args[0].toStdString() << ": " << r.errText();
        EXPECT_FALSE(err.contains(dir.filePath("gy") + ":")) << r.errText();  // no port was opened
    }
    EXPECT_FALSE(QFile::exists(db));
    EXPECT_FALSE(QFile::exists(dir.filePath("gy")));  // the emulator made no link
    EXPECT_FALSE(QFile::exists(dir.filePath("c.json")));
}

}  // namespace
}  // namespace nf::test
