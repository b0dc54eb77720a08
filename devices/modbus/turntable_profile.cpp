#include "devices/modbus/turntable_profile.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace nf::devices {
namespace {

constexpr auto kFormat = "northfinder-turntable-profile";
constexpr int kVersion = 1;

// A problem found while reading: the dotted path of the field and what is wrong with it.
struct Problem {
    QString text;
};

QString join(const QString& path, const QString& key) { return path.isEmpty() ? key : path + '.' + key; }

// Typos must not pass silently (a misspelt "word_order" would leave the default in force).
void refuseUnknownKeys(const QJsonObject& o, const QString& path, const QStringList& allowed) {
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!allowed.contains(it.key()))
            throw Problem{QStringLiteral("%1: unknown key (expected one of: %2)")
                              .arg(join(path, it.key()), allowed.join(QStringLiteral(", ")))};
}

QJsonObject objectAt(const QJsonObject& o, const QString& path, const QString& key, bool required) {
    if (!o.contains(key)) {
        if (required) throw Problem{QStringLiteral("%1: missing").arg(join(path, key))};
        return {};
    }
    if (!o.value(key).isObject()) throw Problem{QStringLiteral("%1: must be an object").arg(join(path, key))};
    return o.value(key).toObject();
}

double numberAt(const QJsonObject& o, const QString& path, const QString& key, double fallback) {
    if (!o.contains(key)) return fallback;
    const QJsonValue v = o.value(key);
    if (!v.isDouble() || !std::isfinite(v.toDouble()))
        throw Problem{QStringLiteral("%1: must be a finite number").arg(join(path, key))};
    return v.toDouble();
}

qint64 integerAt(const QJsonObject& o, const QString& path, const QString& key, std::optional<qint64> fallback,
                 qint64 lo, qint64 hi) {
    if (!o.contains(key)) {
        if (!fallback) throw Problem{QStringLiteral("%1: missing").arg(join(path, key))};
        return *fallback;
    }
    const QJsonValue v = o.value(key);
    const double d = v.toDouble();
    if (!v.isDouble() || d != std::floor(d) || !std::isfinite(d))
        throw Problem{QStringLiteral("%1: must be a whole number").arg(join(path, key))};
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
        throw Problem{
            QStringLiteral("%1: %2 is outside %3 to %4").arg(join(path, key)).arg(d, 0, 'g', 12).arg(lo).arg(hi)};
    return static_cast<qint64>(d);
}

QString choiceAt(const QJsonObject& o, const QString& path, const QString& key, const QStringList& choices,
                 const QString& fallback) {
    if (!o.contains(key)) return fallback;
    const QJsonValue v = o.value(key);
    if (!v.isString() || !choices.contains(v.toString()))
        throw Problem{QStringLiteral("%1: '%2' is not one of: %3")
                          .arg(join(path, key), v.isString() ? v.toString() : QStringLiteral("(not a string)"),
                               choices.join(QStringLiteral(", ")))};
    return v.toString();
}

const QStringList kTypeNames{"u16", "i16", "u32", "i32", "float32"};

bool isInteger(RegisterType t) { return t != RegisterType::Float32; }
bool isSigned(RegisterType t) { return t == RegisterType::I16 || t == RegisterType::I32 || t == RegisterType::Float32; }

// Range of the raw integers a type holds.
std::pair<qint64, qint64> rawRange(RegisterType t) {
    switch (t) {
    case RegisterType::U16: return {0, 0xFFFF};
    case RegisterType::I16: return {-0x8000, 0x7FFF};
    case RegisterType::U32: return {0, 0xFFFFFFFFll};
    case RegisterType::I32: return {-0x80000000ll, 0x7FFFFFFF};
    case RegisterType::Float32: break;
    }
    // Integers a float32 holds exactly.
    return {-(1ll << 24), 1ll << 24};
}

enum class Use { Written, Read };
enum class Kind { Number, Integer };  // Number: scale and offset apply

// The keys every register has, and the ones its kind adds.
RegisterSpec readRegister(const QJsonObject& o, const QString& path, Use use, Kind kind, QStringList extraKeys) {
    QStringList allowed{"address", "type", "word_order", "table"};
    if (kind == Kind::Number)
        allowed << "scale"
                << "offset";
    allowed += extraKeys;
    refuseUnknownKeys(o, path, allowed);
    RegisterSpec r;
    r.name = path.section('.', 1, 1);
    r.address = static_cast<int>(integerAt(o, path, "address", std::nullopt, 0, 0xFFFF));
    r.type = static_cast<RegisterType>(kTypeNames.indexOf(choiceAt(o, path, "type", kTypeNames, "u16")));
    if (kind == Kind::Integer && !isInteger(r.type))
        throw Problem{
            QStringLiteral("%1: must be an integer type (u16, i16, u32, i32), not float32").arg(join(path, "type"))};
    if (o.contains("word_order") && r.words() == 1)
        throw Problem{QStringLiteral("%1: a %2 register is one word and has no word order")
                          .arg(join(path, "word_order"), registerTypeName(r.type))};
    r.wordOrder = choiceAt(o, path, "word_order", {"high_first", "low_first"}, "high_first") == "low_first"
                      ? WordOrder::LowFirst
                      : WordOrder::HighFirst;
    r.table = choiceAt(o, path, "table", {"holding", "input"}, "holding") == "input" ? RegisterTable::Input
                                                                                     : RegisterTable::Holding;
    if (use == Use::Written && r.table == RegisterTable::Input)
        throw Problem{
            QStringLiteral("%1: a register that is written must be a holding register").arg(join(path, "table"))};
    if (r.address + r.words() > 0x10000)
        throw Problem{QStringLiteral("%1: the %2 register at %3 runs past address 65535")
                          .arg(join(path, "address"), registerTypeName(r.type))
                          .arg(r.address)};
    r.scale = numberAt(o, path, "scale", 1.0);
    if (r.scale == 0.0) throw Problem{QStringLiteral("%1: must not be zero").arg(join(path, "scale"))};
    r.offset = numberAt(o, path, "offset", 0.0);
    return r;
}

RegisterSpec optionalNumber(const QJsonObject& regs, const QString& key, Use use) {
    const QJsonObject o = objectAt(regs, "registers", key, false);
    if (o.isEmpty() && !regs.contains(key)) return {};
    return readRegister(o, join("registers", key), use, Kind::Number, {});
}

SwitchRegister readSwitch(const QJsonObject& regs, const QString& key, bool required, const QString& first,
                          const QString& second, qint64 firstDefault, qint64 secondDefault) {
    if (!required && !regs.contains(key)) return {};
    const QString path = join("registers", key);
    const QJsonObject o = objectAt(regs, "registers", key, true);
    SwitchRegister s;
    s.reg = readRegister(o, path, Use::Written, Kind::Integer, {first, second});
    const auto [lo, hi] = rawRange(s.reg.type);
    s.first = integerAt(o, path, first, firstDefault, lo, hi);
    s.second = integerAt(o, path, second, secondDefault, lo, hi);
    if (s.first == s.second)
        throw Problem{QStringLiteral("%1: '%2' and '%3' must differ (both %4)").arg(path, first, second).arg(s.first)};
    return s;
}

void readStatusBits(const QJsonObject& status, TurntableProfile& p) {
    const QString path = "registers.status.bits";
    const QJsonObject bits = objectAt(status, "registers.status", "bits", true);
    refuseUnknownKeys(bits, path, {"moving", "at_speed", "fault"});
    const int width = 16 * p.status.words();
    int* targets[] = {&p.movingBit, &p.atSpeedBit, &p.faultBit};
    const char* names[] = {"moving", "at_speed", "fault"};
    for (int i = 0; i < 3; ++i) {
        const QJsonValue v = bits.value(names[i]);
        if (!bits.contains(names[i])) throw Problem{QStringLiteral("%1.%2: missing").arg(path, names[i])};
        const double d = v.toDouble();
        if (!v.isDouble() || d != std::floor(d) || d < 0 || d >= width)
            throw Problem{QStringLiteral("%1.%2: must be a bit number 0 to %3 of the %4-bit status word")
                              .arg(path, names[i])
                              .arg(width - 1)
                              .arg(width)};
        *targets[i] = static_cast<int>(d);
        for (int j = 0; j < i; ++j)
            if (*targets[j] == *targets[i])
                throw Problem{QStringLiteral("%1.%2: bit %3 is already '%4'").arg(path, names[i]).arg(d).arg(names[j])};
    }
}

void checkOverlaps(const TurntableProfile& p) {
    const QVector<const RegisterSpec*> regs = p.registers();
    for (qsizetype i = 0; i < regs.size(); ++i)
        for (qsizetype j = 0; j < i; ++j) {
            const RegisterSpec& a = *regs[i];
            const RegisterSpec& b = *regs[j];
            if (a.table != b.table) continue;
            if (a.address < b.address + b.words() && b.address < a.address + a.words())
                throw Problem{QStringLiteral("registers.%1: %2 overlaps registers.%3 (%4)")
                                  .arg(a.name, registerPlace(a), b.name, registerPlace(b))};
        }
}

TurntableProfile parse(const QByteArray& json) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError)
        throw Problem{QStringLiteral("not JSON: %1 at byte %2").arg(error.errorString()).arg(error.offset)};
    if (!doc.isObject()) throw Problem{QStringLiteral("not a JSON object")};
    const QJsonObject root = doc.object();
    if (root.value("format").toString() != QLatin1String(kFormat))
        throw Problem{QStringLiteral("format: must be \"%1\"").arg(kFormat)};
    if (!root.value("version").isDouble() || root.value("version").toDouble() != kVersion)
        throw Problem{QStringLiteral("version: %1 is not supported (this program reads version %2)")
                          .arg(root.value("version").toVariant().toString())
                          .arg(kVersion)};
    refuseUnknownKeys(root, {}, {"format", "version", "name", "description", "serial", "timing", "registers"});

    TurntableProfile p;
    p.name = root.value("name").toString().trimmed();
    if (p.name.isEmpty()) throw Problem{QStringLiteral("name: missing or empty")};
    if (root.contains("description") && !root.value("description").isString())
        throw Problem{QStringLiteral("description: must be a string")};

    const QJsonObject serial = objectAt(root, {}, "serial", true);
    refuseUnknownKeys(serial, "serial", {"slave_id", "baud", "parity", "stop_bits"});
    p.slaveId = static_cast<int>(integerAt(serial, "serial", "slave_id", std::nullopt, 1, 247));
    p.baud = static_cast<qint32>(integerAt(serial, "serial", "baud", std::nullopt, 1200, 4000000));
    const QString parity = choiceAt(serial, "serial", "parity", {"none", "even", "odd"}, "even");
    p.parity = parity == "none"  ? TurntableProfile::Parity::None
               : parity == "odd" ? TurntableProfile::Parity::Odd
                                 : TurntableProfile::Parity::Even;
    p.stopBits = static_cast<int>(integerAt(serial, "serial", "stop_bits", 1, 1, 2));

    const QJsonObject timing = objectAt(root, {}, "timing", false);
    refuseUnknownKeys(timing, "timing", {"poll_period_ms", "response_timeout_ms", "retries"});
    p.pollPeriodMs = static_cast<int>(integerAt(timing, "timing", "poll_period_ms", 100, 10, 10000));
    p.responseTimeoutMs = static_cast<int>(integerAt(timing, "timing", "response_timeout_ms", 200, 10, 10000));
    p.retries = static_cast<int>(integerAt(timing, "timing", "retries", 2, 0, 10));

    const QJsonObject regs = objectAt(root, {}, "registers", true);
    refuseUnknownKeys(regs, "registers",
                      {"enable", "run", "direction", "rate_setpoint", "acceleration", "watchdog", "status",
                       "rate_feedback", "position", "turns", "fault_code"});
    p.enable = readSwitch(regs, "enable", false, "on", "off", 1, 0);
    p.run = readSwitch(regs, "run", true, "start", "stop", 1, 0);
    p.direction = readSwitch(regs, "direction", false, "positive", "negative", 0, 1);
    p.rateSetpoint = readRegister(objectAt(regs, "registers", "rate_setpoint", true), "registers.rate_setpoint",
                                  Use::Written, Kind::Number, {});
    if (!p.direction.reg.present() && !isSigned(p.rateSetpoint.type))
        throw Problem{QStringLiteral("registers.rate_setpoint.type: an unsigned %1 cannot carry a negative rate; "
                                     "use a signed type or give a 'direction' register")
                          .arg(registerTypeName(p.rateSetpoint.type))};
    p.acceleration = optionalNumber(regs, "acceleration", Use::Written);
    p.watchdog = optionalNumber(regs, "watchdog", Use::Written);
    const QJsonObject status = objectAt(regs, "registers", "status", true);
    p.status = readRegister(status, "registers.status", Use::Read, Kind::Integer, {"bits"});
    readStatusBits(status, p);
    p.rateFeedback = optionalNumber(regs, "rate_feedback", Use::Read);
    p.position = optionalNumber(regs, "position", Use::Read);
    if (regs.contains("turns")) {
        p.turns =
            readRegister(objectAt(regs, "registers", "turns", true), "registers.turns", Use::Read, Kind::Integer, {});
    }
    if (regs.contains("fault_code")) {
        p.faultCode = readRegister(objectAt(regs, "registers", "fault_code", true), "registers.fault_code", Use::Read,
                                   Kind::Integer, {});
    }
    checkOverlaps(p);
    return p;
}

}  // namespace

int RegisterSpec::words() const { return type == RegisterType::U16 || type == RegisterType::I16 ? 1 : 2; }

QVector<const RegisterSpec*> TurntableProfile::registers() const {
    QVector<const RegisterSpec*> out;
    for (const RegisterSpec* r : {&enable.reg, &run.reg, &direction.reg, &rateSetpoint, &acceleration, &watchdog,
                                  &status, &rateFeedback, &position, &turns, &faultCode})
        if (r->present()) out << r;
    return out;
}

QString parseTurntableProfile(const QByteArray& json, TurntableProfile& out) {
    try {
        out = parse(json);
        return {};
    } catch (const Problem& p) {
        return p.text;
    }
}

QString loadTurntableProfile(const QString& path, TurntableProfile& out) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return QStringLiteral("%1: cannot read: %2").arg(path, f.errorString());
    // A profile is a page of JSON: anything much larger is not one.
    constexpr qint64 kMaxBytes = 1 << 20;
    if (f.size() > kMaxBytes) return QStringLiteral("%1: larger than 1 MiB, not a turntable profile").arg(path);
    const QByteArray bytes = f.readAll();
    TurntableProfile p;
    if (QString e = parseTurntableProfile(bytes, p); !e.isEmpty()) return QStringLiteral("%1: %2").arg(path, e);
    // The hash of the very bytes parsed: the file may change between two reads.
    p.sha256 = QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
    out = std::move(p);
    return {};
}

QString turntableProfileSha256(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QCryptographicHash hash(QCryptographicHash::Sha256);
    if (!hash.addData(&f)) return {};
    return QString::fromLatin1(hash.result().toHex());
}

namespace {

QVector<quint16> toWords(const RegisterSpec& reg, quint32 bits) {
    if (reg.words() == 1) return {static_cast<quint16>(bits)};
    const auto high = static_cast<quint16>(bits >> 16), low = static_cast<quint16>(bits & 0xFFFF);
    return reg.wordOrder == WordOrder::HighFirst ? QVector<quint16>{high, low} : QVector<quint16>{low, high};
}

quint32 fromWords(const RegisterSpec& reg, const QVector<quint16>& w) {
    if (reg.words() == 1) return w.value(0);
    const quint32 a = w.value(0), b = w.value(1);
    return reg.wordOrder == WordOrder::HighFirst ? (a << 16 | b) : (b << 16 | a);
}

}  // namespace

std::optional<QVector<quint16>> rawWords(const RegisterSpec& reg, qint64 raw) {
    const auto [lo, hi] = rawRange(reg.type);
    if (raw < lo || raw > hi) return std::nullopt;
    if (reg.type == RegisterType::Float32) return toWords(reg, std::bit_cast<quint32>(static_cast<float>(raw)));
    return toWords(reg, static_cast<quint32>(raw));
}

std::optional<QVector<quint16>> registerWords(const RegisterSpec& reg, double si) {
    const double raw = (si - reg.offset) / reg.scale;
    if (!std::isfinite(raw)) return std::nullopt;
    if (reg.type == RegisterType::Float32) {
        if (std::abs(raw) > std::numeric_limits<float>::max()) return std::nullopt;
        return toWords(reg, std::bit_cast<quint32>(static_cast<float>(raw)));
    }
    const double rounded = std::round(raw);
    const auto [lo, hi] = rawRange(reg.type);
    if (rounded < static_cast<double>(lo) || rounded > static_cast<double>(hi)) return std::nullopt;
    return rawWords(reg, static_cast<qint64>(rounded));
}

qint64 registerRaw(const RegisterSpec& reg, const QVector<quint16>& words) {
    const quint32 bits = fromWords(reg, words);
    switch (reg.type) {
    case RegisterType::U16:
    case RegisterType::U32: return bits;
    case RegisterType::I16: return static_cast<qint16>(bits);
    case RegisterType::I32: return static_cast<qint32>(bits);
    case RegisterType::Float32: return static_cast<qint64>(std::bit_cast<float>(bits));
    }
    return 0;
}

double registerValue(const RegisterSpec& reg, const QVector<quint16>& words) {
    const double raw = reg.type == RegisterType::Float32 ? std::bit_cast<float>(fromWords(reg, words))
                                                         : static_cast<double>(registerRaw(reg, words));
    return raw * reg.scale + reg.offset;
}

QString registerTypeName(RegisterType type) { return kTypeNames.value(static_cast<int>(type)); }

QString registerPlace(const RegisterSpec& reg) {
    return QStringLiteral("%1 register %2")
        .arg(reg.table == RegisterTable::Input ? QStringLiteral("input") : QStringLiteral("holding"))
        .arg(reg.address);
}

}  // namespace nf::devices
