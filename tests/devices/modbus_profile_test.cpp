// Turntable profiles: the shipped ones load, every kind of bad profile gets a message naming
// the field and the problem, and register values encode to the words the Modbus spec and
// IEEE 754 give (checked against hand-written words, not against the decoder).
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>
#include <functional>
#include <random>

#include "core/constants.h"
#include "devices/modbus/turntable_profile.h"

namespace nf::devices {
namespace {

const QString kProfiles = QStringLiteral(NF_TEST_DATA_DIR "/../../resources/profiles");

QJsonObject reg(int address, const char* type = "u16") { return {{"address", address}, {"type", type}}; }

// A small valid profile; each bad case changes one thing.
QJsonObject validProfile() {
    QJsonObject status = reg(10);
    status["table"] = "input";
    status["bits"] = QJsonObject{{"moving", 0}, {"at_speed", 1}, {"fault", 2}};
    QJsonObject run = reg(1);
    run["start"] = 1;
    run["stop"] = 0;
    QJsonObject rate = reg(2, "i32");
    rate["scale"] = 1e-3;
    return {{"format", "northfinder-turntable-profile"},
            {"version", 1},
            {"name", "test drive"},
            {"serial", QJsonObject{{"slave_id", 3}, {"baud", 19200}, {"parity", "odd"}, {"stop_bits", 2}}},
            {"timing", QJsonObject{{"poll_period_ms", 50}, {"response_timeout_ms", 80}, {"retries", 1}}},
            {"registers", QJsonObject{{"run", run}, {"rate_setpoint", rate}, {"status", status}}}};
}

QByteArray text(const QJsonObject& o) { return QJsonDocument(o).toJson(); }

// Change registers.<key> by `edit`.
QJsonObject withRegister(const QString& key, const std::function<void(QJsonObject&)>& edit) {
    QJsonObject p = validProfile();
    QJsonObject regs = p["registers"].toObject();
    QJsonObject r = regs[key].toObject();
    edit(r);
    regs[key] = r;
    p["registers"] = regs;
    return p;
}

QJsonObject withSection(const QString& key, const QString& field, const QJsonValue& value) {
    QJsonObject p = validProfile();
    QJsonObject s = p[key].toObject();
    if (value.isUndefined()) s.remove(field);
    else s[field] = value;
    p[key] = s;
    return p;
}

TEST(TurntableProfile, ValidProfileGivesEveryField) {
    TurntableProfile p;
    ASSERT_EQ(parseTurntableProfile(text(validProfile()), p), "");
    EXPECT_EQ(p.name, "test drive");
    EXPECT_EQ(p.slaveId, 3);
    EXPECT_EQ(p.baud, 19200);
    EXPECT_EQ(p.parity, TurntableProfile::Parity::Odd);
    EXPECT_EQ(p.stopBits, 2);
    EXPECT_EQ(p.pollPeriodMs, 50);
    EXPECT_EQ(p.responseTimeoutMs, 80);
    EXPECT_EQ(p.retries, 1);
    EXPECT_EQ(p.rateSetpoint.address, 2);
    EXPECT_EQ(p.rateSetpoint.type, RegisterType::I32);
    EXPECT_EQ(p.rateSetpoint.scale, 1e-3);
    EXPECT_EQ(p.status.table, RegisterTable::Input);
    EXPECT_FALSE(p.enable.reg.present());
    EXPECT_FALSE(p.direction.reg.present());
    EXPECT_FALSE(p.position.present());
    EXPECT_EQ(p.registers().size(), 3);
}

TEST(TurntableProfile, EachShippedProfileLoads) {
    const QStringList files = QDir(kProfiles).entryList({"turntable-*.json"}, QDir::Files);
    ASSERT_GE(files.size(), 2) << kProfiles.toStdString();
    for (const QString& f : files) {
        TurntableProfile p;
        EXPECT_EQ(loadTurntableProfile(kProfiles + '/' + f, p), "") << f.toStdString();
        EXPECT_FALSE(p.name.isEmpty()) << f.toStdString();
        EXPECT_TRUE(p.status.present() && p.run.reg.present() && p.rateSetpoint.present()) << f.toStdString();
        EXPECT_EQ(turntableProfileSha256(kProfiles + '/' + f).size(), 64) << f.toStdString();
    }
}

TEST(TurntableProfile, Sha256IsTheStandardDigestOfTheFile) {
    QTemporaryDir dir;
    QFile f(dir.filePath("abc.json"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("abc");
    f.close();
    // FIPS 180-2, appendix B.1.
    EXPECT_EQ(turntableProfileSha256(f.fileName()), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(turntableProfileSha256(dir.filePath("missing.json")), "");
}

// The identity stored with each session is the digest of the very bytes the profile was read
// from (the FIPS digest of the file above); a profile parsed from text has no file and none.
TEST(TurntableProfile, ALoadedProfileCarriesTheDigestOfItsFile) {
    const QString path = kProfiles + "/turntable-nf-servo.json";
    TurntableProfile p;
    ASSERT_EQ(loadTurntableProfile(path, p), "");
    EXPECT_EQ(p.sha256, turntableProfileSha256(path));
    EXPECT_EQ(p.sha256.size(), 64);
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    TurntableProfile parsed;
    ASSERT_EQ(parseTurntableProfile(f.readAll(), parsed), "");
    EXPECT_EQ(parsed.name, p.name);
    EXPECT_TRUE(parsed.sha256.isEmpty());
}

TEST(TurntableProfile, UnreadableFileIsNamed) {
    TurntableProfile p;
    const QString e = loadTurntableProfile("/nonexistent/turntable.json", p);
    EXPECT_TRUE(e.startsWith("/nonexistent/turntable.json: cannot read")) << e.toStdString();
}

struct BadCase {
    const char* what;
    QJsonObject profile;
    const char* message;  // a part of the expected message
};

TEST(TurntableProfile, EachKindOfBadProfileIsNamedAndLeavesTheOutputAlone) {
    const QJsonObject base = validProfile();
    QJsonObject noRegs = base;
    noRegs.remove("registers");
    QJsonObject noName = base;
    noName["name"] = "  ";
    QJsonObject typo = base;
    typo["timming"] = QJsonObject{};
    const std::vector<BadCase> cases = {
        {"format",
         [&] {
             QJsonObject p = base;
             p["format"] = "something-else";
             return p;
         }(),
         "format: must be \"northfinder-turntable-profile\""},
        {"version",
         [&] {
             QJsonObject p = base;
             p["version"] = 2;
             return p;
         }(),
         "version: 2 is not supported"},
        {"name", noName, "name: missing or empty"},
        {"unknown top key", typo, "timming: unknown key"},
        {"missing registers", noRegs, "registers: missing"},
        {"slave id 0", withSection("serial", "slave_id", 0), "serial.slave_id: 0 is outside 1 to 247"},
        {"slave id 248", withSection("serial", "slave_id", 248), "serial.slave_id: 248 is outside 1 to 247"},
        {"slave id missing", withSection("serial", "slave_id", QJsonValue::Undefined), "serial.slave_id: missing"},
        {"baud fraction", withSection("serial", "baud", 9600.5), "serial.baud: must be a whole number"},
        {"baud text", withSection("serial", "baud", "fast"), "serial.baud: must be a whole number"},
        {"parity", withSection("serial", "parity", "mark"), "serial.parity: 'mark' is not one of: none, even, odd"},
        {"stop bits", withSection("serial", "stop_bits", 3), "serial.stop_bits: 3 is outside 1 to 2"},
        {"timeout", withSection("timing", "response_timeout_ms", 5), "timing.response_timeout_ms: 5 is outside"},
        {"retries", withSection("timing", "retries", -1), "timing.retries: -1 is outside 0 to 10"},
        {"poll", withSection("timing", "poll_period_ms", 100000), "timing.poll_period_ms: 100000 is outside"},
        {"unknown type", withRegister("rate_setpoint", [](QJsonObject& r) { r["type"] = "u64"; }),
         "registers.rate_setpoint.type: 'u64' is not one of: u16, i16, u32, i32, float32"},
        {"address missing", withRegister("run", [](QJsonObject& r) { r.remove("address"); }),
         "registers.run.address: missing"},
        {"address range", withRegister("run", [](QJsonObject& r) { r["address"] = 65536; }),
         "registers.run.address: 65536 is outside 0 to 65535"},
        {"runs past the end", withRegister("rate_setpoint", [](QJsonObject& r) { r["address"] = 65535; }),
         "registers.rate_setpoint.address: the i32 register at 65535 runs past address 65535"},
        {"word order", withRegister("rate_setpoint", [](QJsonObject& r) { r["word_order"] = "middle"; }),
         "registers.rate_setpoint.word_order: 'middle' is not one of: high_first, low_first"},
        {"word order of a 16-bit register", withRegister("run", [](QJsonObject& r) { r["word_order"] = "low_first"; }),
         "registers.run.word_order: a u16 register is one word and has no word order"},
        {"zero scale", withRegister("rate_setpoint", [](QJsonObject& r) { r["scale"] = 0; }),
         "registers.rate_setpoint.scale: must not be zero"},
        {"scale text", withRegister("rate_setpoint", [](QJsonObject& r) { r["scale"] = "0.001"; }),
         "registers.rate_setpoint.scale: must be a finite number"},
        {"float switch", withRegister("run", [](QJsonObject& r) { r["type"] = "float32"; }),
         "registers.run.type: must be an integer type"},
        {"switch value range", withRegister("run", [](QJsonObject& r) { r["start"] = 70000; }),
         "registers.run.start: 70000 is outside 0 to 65535"},
        {"switch values equal", withRegister("run", [](QJsonObject& r) { r["start"] = 0; }),
         "registers.run: 'start' and 'stop' must differ"},
        {"written input register", withRegister("run", [](QJsonObject& r) { r["table"] = "input"; }),
         "registers.run.table: a register that is written must be a holding register"},
        {"scale on a status word", withRegister("status", [](QJsonObject& r) { r["scale"] = 2; }),
         "registers.status.scale: unknown key"},
        {"unsigned signed rate", withRegister("rate_setpoint", [](QJsonObject& r) { r["type"] = "u32"; }),
         "registers.rate_setpoint.type: an unsigned u32 cannot carry a negative rate"},
        {"bit beyond the word",
         withRegister("status",
                      [](QJsonObject& r) {
                          r["bits"] = QJsonObject{{"moving", 0}, {"at_speed", 1}, {"fault", 16}};
                      }),
         "registers.status.bits.fault: must be a bit number 0 to 15 of the 16-bit status word"},
        {"bit twice",
         withRegister("status",
                      [](QJsonObject& r) {
                          r["bits"] = QJsonObject{{"moving", 0}, {"at_speed", 0}, {"fault", 2}};
                      }),
         "registers.status.bits.at_speed: bit 0 is already 'moving'"},
        {"bit missing",
         withRegister("status",
                      [](QJsonObject& r) {
                          r["bits"] = QJsonObject{{"moving", 0}, {"at_speed", 1}};
                      }),
         "registers.status.bits.fault: missing"},
        {"overlap", withRegister("run", [](QJsonObject& r) { r["address"] = 3; }),
         "overlaps registers.run (holding register 3)"},
        {"unknown register", withRegister("spin", [](QJsonObject& r) { r = reg(30); }), "registers.spin: unknown key"},
    };
    for (const BadCase& c : cases) {
        TurntableProfile p;
        p.name = "untouched";
        const QString e = parseTurntableProfile(text(c.profile), p);
        EXPECT_TRUE(e.contains(QString::fromUtf8(c.message))) << c.what << ": got '" << e.toStdString() << "'";
        EXPECT_EQ(p.name, "untouched") << c.what;
    }
    TurntableProfile p;
    EXPECT_TRUE(parseTurntableProfile("{\"format\": ", p).startsWith("not JSON: ")) << "truncated";
    EXPECT_EQ(parseTurntableProfile("[1, 2]", p), "not a JSON object");
}

// Bytes flipped anywhere in a valid profile: every result is either a profile or a message,
// and a refused one leaves the output as it was (the parser never half-writes it).
TEST(TurntableProfile, MutatedProfilesAreParsedOrRefusedWithoutHarm) {
    const QByteArray valid = text(validProfile());
    std::mt19937 rng(16);
    std::uniform_int_distribution<qsizetype> at(0, valid.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    int refused = 0;
    for (int i = 0; i < 3000; ++i) {
        QByteArray mutated = valid;
        for (int k = 0; k < 1 + i % 4; ++k) mutated[at(rng)] = static_cast<char>(byte(rng));
        TurntableProfile p;
        p.name = "untouched";
        const QString e = parseTurntableProfile(mutated, p);
        if (e.isEmpty()) {
            EXPECT_FALSE(p.name.isEmpty());
            EXPECT_TRUE(p.slaveId >= 1 && p.slaveId <= 247);
        } else {
            ++refused;
            EXPECT_EQ(p.name, "untouched") << e.toStdString();
        }
    }
    EXPECT_GT(refused, 2000);  // most mutations break it
}

RegisterSpec spec(RegisterType type, WordOrder order = WordOrder::HighFirst, double scale = 1.0, double offset = 0.0) {
    RegisterSpec r;
    r.name = "x";
    r.address = 0;
    r.type = type;
    r.wordOrder = order;
    r.scale = scale;
    r.offset = offset;
    return r;
}

TEST(RegisterEncoding, IntegerTypesGiveTheirTwosComplementWordsInTheStatedOrder) {
    using W = QVector<quint16>;
    EXPECT_EQ(registerWords(spec(RegisterType::U16), 65535.0), W{0xFFFF});
    EXPECT_EQ(registerWords(spec(RegisterType::I16), -1.0), W{0xFFFF});
    EXPECT_EQ(registerWords(spec(RegisterType::I16), -32768.0), W{0x8000});
    EXPECT_EQ(registerWords(spec(RegisterType::U32), 305419896.0), (W{0x1234, 0x5678}));  // 0x12345678
    EXPECT_EQ(registerWords(spec(RegisterType::U32, WordOrder::LowFirst), 305419896.0), (W{0x5678, 0x1234}));
    EXPECT_EQ(registerWords(spec(RegisterType::I32), -2.0), (W{0xFFFF, 0xFFFE}));
    EXPECT_EQ(registerWords(spec(RegisterType::I32, WordOrder::LowFirst), -2.0), (W{0xFFFE, 0xFFFF}));
    // Out of the type's range: refused, not wrapped.
    EXPECT_FALSE(registerWords(spec(RegisterType::U16), 65536.0));
    EXPECT_FALSE(registerWords(spec(RegisterType::U16), -1.0));
    EXPECT_FALSE(registerWords(spec(RegisterType::I16), 32768.0));
    EXPECT_FALSE(registerWords(spec(RegisterType::I32), 2147483648.0));
    EXPECT_FALSE(registerWords(spec(RegisterType::U32), std::nan("")));
    // And back.
    EXPECT_EQ(registerValue(spec(RegisterType::I16), {0xFFFF}), -1.0);
    EXPECT_EQ(registerValue(spec(RegisterType::U32, WordOrder::LowFirst), {0x5678, 0x1234}), 305419896.0);
    EXPECT_EQ(registerValue(spec(RegisterType::I32), {0x8000, 0x0000}), -2147483648.0);
}

TEST(RegisterEncoding, Float32IsIeee754SinglePrecision) {
    using W = QVector<quint16>;
    // 1.5 = 0x3FC00000, -2.0 = 0xC0000000, 0.1f = 0x3DCCCCCD (IEEE 754 binary32).
    EXPECT_EQ(registerWords(spec(RegisterType::Float32), 1.5), (W{0x3FC0, 0x0000}));
    EXPECT_EQ(registerWords(spec(RegisterType::Float32, WordOrder::LowFirst), -2.0), (W{0x0000, 0xC000}));
    EXPECT_EQ(registerWords(spec(RegisterType::Float32), 0.1), (W{0x3DCC, 0xCCCD}));
    EXPECT_EQ(registerValue(spec(RegisterType::Float32), {0x3FC0, 0x0000}), 1.5);
    EXPECT_FALSE(registerWords(spec(RegisterType::Float32), 1e39));
}

TEST(RegisterEncoding, ScaleAndOffsetConvertToSi) {
    // 10 deg/s in a register of 0.001 deg/s counts is 10000 counts.
    const RegisterSpec rate = spec(RegisterType::I32, WordOrder::HighFirst, 1e-3 * kDegToRad);
    EXPECT_EQ(registerWords(rate, 10.0 * kDegToRad), (QVector<quint16>{0x0000, 0x2710}));
    EXPECT_NEAR(registerValue(rate, {0xFFFF, 0xD8F0}), -10.0 * kDegToRad, 1e-15);  // -10000 counts
    // A temperature-like offset: si = raw * 0.5 + 100.
    const RegisterSpec shifted = spec(RegisterType::U16, WordOrder::HighFirst, 0.5, 100.0);
    EXPECT_EQ(registerWords(shifted, 150.0), QVector<quint16>{100});
    EXPECT_EQ(registerValue(shifted, {100}), 150.0);
    // Integer registers round to the nearest count.
    EXPECT_EQ(registerWords(spec(RegisterType::U16, WordOrder::HighFirst, 0.01), 0.026), QVector<quint16>{3});
}

TEST(RegisterEncoding, RawSwitchValuesFitTheirType) {
    EXPECT_EQ(rawWords(spec(RegisterType::U16), 7), QVector<quint16>{7});
    EXPECT_FALSE(rawWords(spec(RegisterType::U16), -1));
    EXPECT_EQ(registerRaw(spec(RegisterType::I16), {0xFFF9}), -7);
    EXPECT_EQ(registerRaw(spec(RegisterType::U32, WordOrder::LowFirst), {0x0000, 0x0002}), 0x20000);
}

}  // namespace
}  // namespace nf::devices
