// The Modbus RTU turntable end to end over real pseudo-terminals: `northfinder-cli emulate
// --turntable-modbus PROFILE` serves the simulated table through Qt's QModbusRtuSerialServer
// (the independent counterpart: framing, CRC, addressing and exception replies are Qt's, not
// ours), and ModbusTurntable or a whole `northfinder-cli find` talks to it. Accelerated
// simulated time keeps each case to a few seconds.
#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QModbusReply>
#include <QModbusRtuSerialClient>
#include <QProcess>
#include <QSerialPort>
#include <QTemporaryDir>

#include <cmath>

#include "core/constants.h"
#include "devices/link/serial_link.h"
#include "devices/modbus/modbus_turntable.h"
#include "devices/modbus/turntable_profile.h"
#include "emulator_process.h"
#include "qt_wait.h"

namespace nf::devices {
namespace {

using test::waitFor;

const QString kProfiles = QStringLiteral(NF_TEST_DATA_DIR "/../../resources/profiles");
const QString kServo = kProfiles + "/turntable-nf-servo.json";
const QString kFloatRpm = kProfiles + "/turntable-float-rpm.json";
const QString kCli = QStringLiteral(NF_BIN_DIR "/northfinder-cli");

// `emulate` with the turntable a Modbus drive of the profile.
class ModbusEmulator : public test::EmulatorProcess {
public:
    ModbusEmulator(const QString& profile, const QStringList& extra)
        : EmulatorProcess(protocolTestInstrument() + QStringList{"--turntable-modbus", profile} + extra) {}
};

TurntableProfile loaded(const QString& path) {
    TurntableProfile p;
    EXPECT_EQ(loadTurntableProfile(path, p), "");
    return p;
}

// A driver with everything it says recorded.
struct Driver {
    ModbusTurntable table;
    QStringList errors, completed;
    bool up = false;
    Driver(const QString& port, const TurntableProfile& profile) : table(port, profile) {
        QObject::connect(&table, &Turntable::errorOccurred, [this](const QString& m) { errors << m; });
        QObject::connect(&table, &Turntable::commandCompleted, [this](const QString& c) { completed << c; });
        QObject::connect(&table, &Turntable::connected, [this](const QString&) { up = true; });
    }
    bool connect() {
        table.connectDevice();
        return waitFor([this] { return up || !errors.isEmpty(); }, 3000) && up;
    }
    QString problems() const { return errors.join("; "); }
};

struct CliRun {
    int exitCode = -1;
    QString out, err;
};

CliRun runCli(const QStringList& args, int timeoutMs) {
    test::qtApp();  // before the QProcess, which needs the application to see its child end
    QProcess p;
    p.start(kCli, args);
    CliRun r;
    if (!p.waitForStarted(5000) || !waitFor([&] { return p.state() == QProcess::NotRunning; }, timeoutMs)) {
        p.kill();
        p.waitForFinished(2000);
        r.err = "did not finish: " + QString::fromUtf8(p.readAllStandardError());
        return r;
    }
    r.exitCode = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

QJsonObject archivedSession(const QString& db, int id) {
    const CliRun show = runCli({"archive", "show", QString::number(id), "--archive", db}, 10000);
    return QJsonDocument::fromJson(show.out.toUtf8()).object();
}

// A whole live Find North through the session controller, the table a Modbus drive: the
// azimuth comes out within 3 sigma and the session is archived with its samples and the
// drive named by its profile.
TEST(ModbusPty, WholeFindSessionOverTheModbusTurntable) {
    ModbusEmulator emu(kServo, {"--time-scale", "10"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    QTemporaryDir store;
    const QString db = store.filePath("a.sqlite");
    const CliRun find = runCli({"find", "--turntable", emu.turntable(), "--turntable-profile", kServo, "--gyro",
                                emu.gyro(), "--latitude", "30", "--duration", "60", "--json", "--archive", db},
                               40000);
    ASSERT_EQ(find.exitCode, 0) << find.err.toStdString();
    const QJsonObject j = QJsonDocument::fromJson(find.out.toUtf8()).object();
    EXPECT_EQ(j["state"].toString(), "Done");
    const double errorDeg = std::remainder(j["azimuth_deg"].toDouble() - 123.0, 360.0);
    EXPECT_LT(std::abs(errorDeg), 3.0 * j["sigma_deg"].toDouble()) << errorDeg;
    EXPECT_NEAR(j["acquired_s"].toDouble(), 60.0, 0.5);
    const QJsonObject s = archivedSession(db, 1);
    EXPECT_EQ(s["state"].toString(), "Done");
    EXPECT_GE(s["samples"].toInt(), 60000);
    EXPECT_TRUE(QJsonDocument(s).toJson().contains("NF servo drive (Modbus RTU, integer registers)"))
        << QJsonDocument(s).toJson().toStdString();
    // Left at rest by the session's own STOP.
    EXPECT_TRUE(emu.end().contains("turntable at exit: IDLE, 0.000 deg/s")) << emu.output().toStdString();
}

// The other shipped profile (float32 rpm, low word first, 32-bit status word, no enable or
// direction register, another slave id and framing): the rate read back through Qt's server
// is the rate commanded, and the position turns.
TEST(ModbusPty, FloatRpmDriveRunsAtTheCommandedRateAndStops) {
    ModbusEmulator emu(kFloatRpm, {"--time-scale", "10"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    Driver d(emu.turntable(), loaded(kFloatRpm));
    ASSERT_TRUE(d.connect()) << d.problems().toStdString();
    EXPECT_EQ(d.table.identity(),
              "Generic servo drive (float32 rpm, low word first) (Modbus slave 17 on " + emu.turntable() + ")");
    EXPECT_EQ(d.table.status().state, TurntableStatus::State::Idle);
    d.table.setRate(-12.0 * kDegToRad);
    // 12 deg/s at the model's 10 deg/s^2 is 1.2 s simulated, 0.12 s here.
    ASSERT_TRUE(waitFor([&] { return d.table.status().state == TurntableStatus::State::Running; }, 3000))
        << stateName(d.table.status().state).toStdString() << " " << d.problems().toStdString();
    EXPECT_NEAR(d.table.status().rate_rad_s, -12.0 * kDegToRad, 1e-5);  // float32 rpm
    const double a0 = d.table.status().angle_rad;
    ASSERT_TRUE(waitFor([&] { return std::abs(std::remainder(d.table.status().angle_rad - a0, kTwoPi)) > 0.1; }, 3000));
    d.table.stop();
    ASSERT_TRUE(waitFor([&] { return d.table.status().state == TurntableStatus::State::Idle; }, 3000))
        << stateName(d.table.status().state).toStdString();
    EXPECT_EQ(d.table.status().rate_rad_s, 0.0);
    EXPECT_TRUE(d.errors.isEmpty()) << d.problems().toStdString();
    EXPECT_TRUE(d.completed.contains("RATE -12.000") && d.completed.contains("STOP"))
        << d.completed.join(", ").toStdString();
}

// With a direction register the set-point is the magnitude and the direction register the
// sign: a negative rate turns the table backwards (the i32 rate feedback says so), and a
// drive fault shows as FAULT with the drive's fault code.
TEST(ModbusPty, DirectionRegisterReversesAndADriveFaultIsReportedWithItsCode) {
    ModbusEmulator emu(kServo, {"--time-scale", "10", "--turntable-fault-after", "1.5"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    Driver d(emu.turntable(), loaded(kServo));
    ASSERT_TRUE(d.connect()) << d.problems().toStdString();
    d.table.setRate(-10.0 * kDegToRad);
    ASSERT_TRUE(waitFor([&] { return d.table.status().state == TurntableStatus::State::Running; }, 1400))
        << stateName(d.table.status().state).toStdString() << " " << d.problems().toStdString();
    EXPECT_NEAR(d.table.status().rate_rad_s, -10.0 * kDegToRad, 1e-3 * kDegToRad);  // 0.001 deg/s counts
    ASSERT_TRUE(waitFor([&] { return d.table.status().state == TurntableStatus::State::Fault; }, 3000))
        << stateName(d.table.status().state).toStdString();
    EXPECT_EQ(d.table.status().faults, 1u);  // the model's drive-fault bit, read from fault_code
    EXPECT_TRUE(d.errors.isEmpty()) << d.problems().toStdString();
}

// Refusals are Modbus exceptions, and the message names the command, the register and the
// exception: a drive in local mode refuses the start; a value the drive cannot take is an
// illegal data value.
TEST(ModbusPty, RefusedCommandsNameTheRegisterAndTheException) {
    ModbusEmulator emu(kServo, {"--turntable-refuse"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    Driver d(emu.turntable(), loaded(kServo));
    ASSERT_TRUE(d.connect()) << d.problems().toStdString();
    d.table.setRate(10.0 * kDegToRad);
    ASSERT_TRUE(waitFor([&] { return !d.errors.isEmpty(); }, 3000));
    EXPECT_EQ(d.errors.value(0),
              "turntable refused 'RATE 10.000': writing 'run' (holding register 1): "
              "Modbus exception 4 (server device failure)");
    // 1e-4 deg/s^2 is 0 counts of 0.001 deg/s^2: below what the drive accepts.
    d.table.setAcceleration(1e-4 * kDegToRad);
    ASSERT_TRUE(waitFor([&] { return d.errors.size() == 2; }, 3000)) << d.problems().toStdString();
    EXPECT_EQ(d.errors.value(1),
              "turntable refused 'ACC 0.000': writing 'acceleration' (holding register 5): "
              "Modbus exception 3 (illegal data value)");
    // Still connected and answering; the table never moved.
    EXPECT_TRUE(d.table.isConnected());
    d.table.queryStatus();
    ASSERT_TRUE(waitFor([&] { return d.completed.count("STAT?") >= 2; }, 3000));
    EXPECT_EQ(d.table.status().state, TurntableStatus::State::Idle);
}

// A drive that stops answering mid-session: after the profile's timeout and retries the
// session ends (Failed, its samples archived), and the drive's communication watchdog, which
// the session armed, brings the table to rest. (The session waits its 30 s for the drive to
// confirm rest before giving up on it: this case takes about 35 s.)
TEST(ModbusPty, SilentSlaveEndsTheSessionCleanlyWithItsDataAndTheTableAtRest) {
    ModbusEmulator emu(kServo, {"--time-scale", "10", "--stall-turntable-after", "4"});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    QTemporaryDir store;
    const QString db = store.filePath("a.sqlite");
    const CliRun find =
        runCli({"find", "--turntable", emu.turntable(), "--turntable-profile", kServo, "--gyro", emu.gyro(),
                "--latitude", "30", "--duration", "600", "--turntable-watchdog", "1", "--json", "--archive", db},
               60000);
    EXPECT_NE(find.exitCode, 0) << find.err.toStdString();
    EXPECT_TRUE(find.err.contains("[Acquiring]")) << find.err.toStdString();  // it failed mid-acquisition
    EXPECT_TRUE(find.err.contains("turntable not answering: Modbus slave 1 on " + emu.turntable()))
        << find.err.toStdString();
    EXPECT_TRUE(find.err.contains("within 100 ms (3 tries)")) << find.err.toStdString();
    const QJsonObject s = archivedSession(db, 1);
    EXPECT_EQ(s["state"].toString(), "Failed") << QJsonDocument(s).toJson().toStdString();
    EXPECT_GT(s["samples"].toInt(), 1000);  // what came before the silence is kept
    // 1 s of silence, then the drive brakes at 10 deg/s^2 (simulated, 10x).
    waitFor([] { return false; }, 2500);
    EXPECT_TRUE(emu.end().contains("turntable at exit: IDLE, 0.000 deg/s")) << emu.output().toStdString();
}

// A profile with the wrong slave id: Qt's server ignores requests for another address, so the
// connect times out with a message that asks about the slave id, and nothing is connected.
TEST(ModbusPty, WrongSlaveIdIsReportedOnConnect) {
    ModbusEmulator emu(kServo, {});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    TurntableProfile wrong = loaded(kServo);
    wrong.slaveId = 9;
    Driver d(emu.turntable(), wrong);
    QElapsedTimer t;
    t.start();
    EXPECT_FALSE(d.connect());
    EXPECT_LT(t.elapsed(), 2000);  // 3 tries of 100 ms
    EXPECT_FALSE(d.table.isConnected());
    ASSERT_EQ(d.errors.size(), 1) << d.problems().toStdString();
    EXPECT_EQ(d.errors[0], "turntable not answering: Modbus slave 9 on " + emu.turntable() +
                               " gave no reply to 'STAT?' (reading 'status' (input register 0)) within 100 ms "
                               "(3 tries); is it switched on, on this port, and is its slave id 9?");
    // The right id on the same port then connects: nothing was left half-open.
    Driver right(emu.turntable(), loaded(kServo));
    EXPECT_TRUE(right.connect()) << right.problems().toStdString();
}

// A profile whose status register the drive does not have: the drive's "illegal data
// address" names the register, and nothing stays connected.
TEST(ModbusPty, RegisterTheDriveDoesNotHaveIsNamedOnConnect) {
    ModbusEmulator emu(kServo, {});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    TurntableProfile wrong = loaded(kServo);
    wrong.status.address = 40;  // the served map's input registers end at 6
    Driver d(emu.turntable(), wrong);
    EXPECT_FALSE(d.connect());
    EXPECT_FALSE(d.table.isConnected());
    EXPECT_EQ(d.errors.value(0),
              "turntable refused 'STAT?': reading 'status' (input register 40): "
              "Modbus exception 2 (illegal data address)");
}

// The simulated drive through a bare Qt client (not our driver): a switch register takes only
// its two values, a register outside the map is an illegal address, and a write it accepts
// reads back.
TEST(ModbusPty, SimulatedDriveAnswersABareClientAsTheProfileSays) {
    ModbusEmulator emu(kServo, {});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    const TurntableProfile profile = loaded(kServo);
    QModbusRtuSerialClient client;
    client.setConnectionParameter(QModbusDevice::SerialPortNameParameter, serialPortName(emu.turntable()));
    client.setConnectionParameter(QModbusDevice::SerialBaudRateParameter, profile.baud);
    client.setConnectionParameter(QModbusDevice::SerialParityParameter, QSerialPort::EvenParity);
    client.setTimeout(300);
    ASSERT_TRUE(client.connectDevice()) << client.errorString().toStdString();
    const auto finish = [](QModbusReply* r) {
        waitFor([r] { return r->isFinished(); }, 3000);
        r->deleteLater();
        return r;
    };
    // run = 5: neither start (1) nor stop (0).
    QModbusReply* bad = finish(client.sendWriteRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 1, {5}), 1));
    EXPECT_EQ(bad->error(), QModbusDevice::ProtocolError);
    EXPECT_EQ(bad->rawResult().exceptionCode(), QModbusPdu::IllegalDataValue);
    QModbusReply* beyond = finish(client.sendReadRequest(QModbusDataUnit(QModbusDataUnit::InputRegisters, 7, 1), 1));
    EXPECT_EQ(beyond->rawResult().exceptionCode(), QModbusPdu::IllegalDataAddress);
    // 20 deg/s = 20000 counts of 0.001 deg/s, high word first.
    QModbusReply* set =
        finish(client.sendWriteRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 3, {0x0000, 0x4E20}), 1));
    EXPECT_EQ(set->error(), QModbusDevice::NoError) << set->errorString().toStdString();
    QModbusReply* back = finish(client.sendReadRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 3, 2), 1));
    ASSERT_EQ(back->error(), QModbusDevice::NoError) << back->errorString().toStdString();
    EXPECT_EQ(back->result().values(), (QVector<quint16>{0x0000, 0x4E20}));
    QModbusReply* status = finish(client.sendReadRequest(QModbusDataUnit(QModbusDataUnit::InputRegisters, 0, 1), 1));
    EXPECT_EQ(status->result().values(), QVector<quint16>{0});  // not enabled, not started: at rest
    client.disconnectDevice();
}

// `monitor` brings up a drive on its own: identity, then its status each second.
TEST(ModbusPty, MonitorPrintsTheDriveStatus) {
    ModbusEmulator emu(kServo, {});
    ASSERT_TRUE(emu.ready()) << emu.output().toStdString();
    const CliRun monitor = runCli({"monitor", "--gyro", emu.gyro(), "--turntable", emu.turntable(),
                                   "--turntable-profile", kServo, "--duration", "2.5"},
                                  10000);
    EXPECT_EQ(monitor.exitCode, 0) << monitor.err.toStdString();
    EXPECT_TRUE(monitor.out.contains("turntable: NF servo drive (Modbus RTU, integer registers) (Modbus slave 1 on " +
                                     emu.turntable() + ")"))
        << monitor.out.toStdString();
    EXPECT_TRUE(monitor.out.contains("turntable: idle  rate     0.000 deg/s")) << monitor.out.toStdString();
}

// Bad profiles on the command line are refused before anything is opened, naming the file
// and the field.
TEST(ModbusPty, BadProfileOptionsAreRefusedWithTheFieldNamed) {
    QTemporaryDir dir;
    QFile bad(dir.filePath("bad.json"));
    ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
    QByteArray text = [] {
        QFile f(kServo);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }();
    text.replace("\"slave_id\": 1", "\"slave_id\": 0");
    bad.write(text);
    bad.close();
    const CliRun emulate = runCli({"emulate", "--turntable-link", dir.filePath("tt"), "--gyro-link", dir.filePath("gy"),
                                   "--turntable-modbus", bad.fileName()},
                                  10000);
    EXPECT_EQ(emulate.exitCode, 2);
    EXPECT_TRUE(emulate.err.contains(bad.fileName() + ": serial.slave_id: 0 is outside 1 to 247"))
        << emulate.err.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath("tt")));
    const QStringList others[] = {
        {"calibrate", "--turntable", dir.filePath("tt"), "--turntable-profile", bad.fileName(), "--gyro",
         dir.filePath("gy"), "--latitude", "30", "--turns", "1", "--out", dir.filePath("cal.json")},
        {"monitor", "--gyro", dir.filePath("gy"), "--turntable", dir.filePath("tt"), "--turntable-profile",
         bad.fileName()}};
    for (const QStringList& args : others) {
        const CliRun r = runCli(args, 10000);
        EXPECT_EQ(r.exitCode, 2) << args[0].toStdString() << ": " << r.err.toStdString();
        EXPECT_TRUE(r.err.contains("turntable profile " + bad.fileName() + ": serial.slave_id: 0 is outside 1 to 247"))
            << args[0].toStdString() << ": " << r.err.toStdString();
    }
    const CliRun delayed = runCli({"emulate", "--turntable-link", dir.filePath("tt"), "--gyro-link", dir.filePath("gy"),
                                   "--turntable-modbus", kServo, "--reply-delay", "100"},
                                  10000);
    EXPECT_EQ(delayed.exitCode, 2);
    EXPECT_TRUE(delayed.err.contains("--reply-delay applies to the line protocol only")) << delayed.err.toStdString();
    const CliRun find = runCli({"find", "--turntable", dir.filePath("tt"), "--turntable-profile", bad.fileName(),
                                "--gyro", dir.filePath("gy"), "--latitude", "30"},
                               10000);
    EXPECT_EQ(find.exitCode, 2) << find.err.toStdString();
    EXPECT_TRUE(find.err.contains("turntable profile " + bad.fileName() + ": serial.slave_id: 0 is outside 1 to 247"))
        << find.err.toStdString();
}

}  // namespace
}  // namespace nf::devices
