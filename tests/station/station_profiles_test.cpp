// The device profiles a session ran with are archived with it: a station on the emulator's
// ptys with a board of the example frame profile and a Modbus turntable of a turntable profile
// records both by name and SHA-256 (the hash checked against sha256sum, not our own code), and
// the session's JSON report names them; a station on the built-in protocols records none and
// its report says so.
#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

#include "app/report/report.h"
#include "app/station/station.h"
#include "emulator_process.h"
#include "qt_wait.h"
#include "session.h"
#include "shipped_profiles.h"

namespace nf::op {
namespace {

using test::sha256sum;
using test::waitFor;

const QString kExample = test::shippedProfile("board-example-be.json");
const QString kServo = test::shippedProfile("turntable-nf-servo.json");

struct Recorded {
    std::optional<session::SessionOutcome> outcome;
    qint64 id = 0;
};

// One 30 s session on the connected station; the archived record.
std::optional<archive::SessionRecord> runSession(Station& station, Recorded& r) {
    QObject::connect(&station, &Station::sessionFinished, [&r](const session::SessionOutcome& o, qint64 id) {
        r.outcome = o;
        r.id = id;
    });
    session::SessionPlan plan;
    plan.site.latitude_rad = 30.0 * kDegToRad;
    plan.duration_s = 30.0;
    EXPECT_EQ(station.startSession(plan), QString());
    if (!waitFor([&] { return r.outcome.has_value(); }, 40000)) return std::nullopt;
    EXPECT_EQ(r.outcome->state, session::SessionState::Done) << r.outcome->reason.toStdString();
    return station.archive()->session(r.id);
}

QJsonObject reportedInstrument(const archive::SessionRecord& s) {
    report::ReportSession rs;
    rs.session = s;
    return QJsonDocument::fromJson(report::sessionJson(rs)).object()["instrument"].toObject();
}

TEST(StationProfiles, ASessionOnProfiledDevicesArchivesBothProfilesByNameAndHash) {
    test::EmulatorProcess emu(
        test::EmulatorProcess::protocolTestInstrument() +
        QStringList{"--time-scale", "10", "--gyro-profile", kExample, "--turntable-modbus", kServo});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    QTemporaryDir dir;
    Station station;
    ASSERT_EQ(station.openArchive(dir.filePath("archive.sqlite")), QString());
    devices::DeviceSettings s;
    s.backend = devices::DeviceSettings::Backend::Serial;
    s.turntablePort = emu.turntable();
    s.gyroPort = emu.gyro();
    s.gyroProfile = kExample;
    s.turntableProfile = kServo;
    ASSERT_EQ(station.connectDevices(s), QString());
    ASSERT_TRUE(waitFor([&] { return station.linkState() == LinkState::Connected; }, 5000));
    Recorded r;
    const std::optional<archive::SessionRecord> rec = runSession(station, r);
    ASSERT_TRUE(rec.has_value());
    // The example board's frames gave a sound azimuth (the emulator's truth is 123 deg).
    EXPECT_LT(std::abs(std::remainder(r.outcome->result.azimuth_rad * kRadToDeg - 123.0, 360.0)),
              3.0 * r.outcome->result.sigma_rad * kRadToDeg);
    EXPECT_EQ(rec->gyroProfile.name, QStringLiteral("example big-endian board"));
    EXPECT_EQ(rec->gyroProfile.sha256, sha256sum(kExample));
    EXPECT_EQ(rec->turntableProfile.name, QStringLiteral("NF servo drive (Modbus RTU, integer registers)"));
    EXPECT_EQ(rec->turntableProfile.sha256, sha256sum(kServo));
    EXPECT_EQ(rec->gyroProfile.sha256.size(), 64);
    const QJsonObject inst = reportedInstrument(*rec);
    EXPECT_EQ(inst["gyro_profile"].toObject()["sha256"].toString(), sha256sum(kExample));
    EXPECT_EQ(inst["turntable_profile"].toObject()["name"].toString(), rec->turntableProfile.name);
    EXPECT_EQ(inst["turntable_profile"].toObject()["sha256"].toString(), sha256sum(kServo));
}

TEST(StationProfiles, ASessionOnTheBuiltInProtocolsRecordsTheBuiltInOnes) {
    test::qtApp();
    QTemporaryDir dir;
    Station station;
    ASSERT_EQ(station.openArchive(dir.filePath("archive.sqlite")), QString());
    devices::DeviceSettings s;
    s.simulation = test::paperSession(123.0, 30.0);
    s.timeScale = 100.0;
    station.setInstrumentProfile(s.simulation.instrument);
    ASSERT_EQ(station.connectDevices(s), QString());
    ASSERT_TRUE(waitFor([&] { return station.linkState() == LinkState::Connected; }, 5000));
    Recorded r;
    const std::optional<archive::SessionRecord> rec = runSession(station, r);
    ASSERT_TRUE(rec.has_value());
    EXPECT_TRUE(rec->gyroProfile.isEmpty());
    EXPECT_TRUE(rec->turntableProfile.isEmpty());
    const QJsonObject inst = reportedInstrument(*rec);
    EXPECT_EQ(inst["gyro_profile"].toObject(), (QJsonObject{{"builtin", true}}));
    EXPECT_EQ(inst["turntable_profile"].toObject(), (QJsonObject{{"builtin", true}}));
}

}  // namespace
}  // namespace nf::op
