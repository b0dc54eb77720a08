#include "devices/emulator/modbus_turntable_server.h"

#include <QSerialPort>
#include <QVariant>

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "devices/logging.h"

namespace nf::devices {
namespace {

using Exception = QModbusPdu::ExceptionCode;

// One past the highest address the profile uses in a table (0: the table is not used).
int tableEnd(const TurntableProfile& p, RegisterTable table) {
    int end = 0;
    for (const RegisterSpec* r : p.registers())
        if (r->table == table) end = std::max(end, r->address + r->words());
    return std::min(end, 0xFFFF);
}

bool touched(const RegisterSpec& r, const QMap<int, quint16>& writes) {
    if (!r.present()) return false;
    for (int i = 0; i < r.words(); ++i)
        if (writes.contains(r.address + i)) return true;
    return false;
}

std::optional<Exception> refusal(const devicesim::TurntableResult& r, const QString& what) {
    if (r.ok()) return std::nullopt;
    qCDebug(lcSim) << "modbus drive: refused" << what << ":" << r.text.c_str();
    return r.code == devicesim::TurntableError::BadArgument ? QModbusPdu::IllegalDataValue
                                                            : QModbusPdu::ServerDeviceFailure;
}

}  // namespace

ModbusTurntableServer::ModbusTurntableServer(devicesim::TurntableModel& model, const TurntableProfile& profile,
                                             QObject* parent)
    : QModbusRtuSerialServer(parent), model_(model), profile_(profile), enabled_(!profile.enable.reg.present()) {
    QModbusDataUnitMap map;
    for (const auto& [table, type] : {std::pair{RegisterTable::Holding, QModbusDataUnit::HoldingRegisters},
                                      std::pair{RegisterTable::Input, QModbusDataUnit::InputRegisters}})
        if (const int end = tableEnd(profile_, table); end > 0)
            map.insert(type, QModbusDataUnit(type, 0, static_cast<quint16>(end)));
    setMap(map);
    // Power-up: drive off, stopped, positive direction.
    for (const auto& [s, first] :
         {std::pair{&profile_.enable, false}, std::pair{&profile_.run, false}, std::pair{&profile_.direction, true}})
        if (s->reg.present()) put(s->reg, rawWords(s->reg, first ? s->first : s->second));
}

QString ModbusTurntableServer::start(const QString& port) {
    setConnectionParameter(QModbusDevice::SerialPortNameParameter, port);
    setConnectionParameter(QModbusDevice::SerialBaudRateParameter, profile_.baud);
    setConnectionParameter(QModbusDevice::SerialDataBitsParameter, QSerialPort::Data8);
    setConnectionParameter(QModbusDevice::SerialParityParameter,
                           profile_.parity == TurntableProfile::Parity::None  ? QSerialPort::NoParity
                           : profile_.parity == TurntableProfile::Parity::Odd ? QSerialPort::OddParity
                                                                              : QSerialPort::EvenParity);
    setConnectionParameter(QModbusDevice::SerialStopBitsParameter,
                           profile_.stopBits == 2 ? QSerialPort::TwoStop : QSerialPort::OneStop);
    setServerAddress(profile_.slaveId);
    if (!connectDevice()) return QStringLiteral("Modbus server on %1: %2").arg(port, errorString());
    return {};
}

QModbusResponse ModbusTurntableServer::processRequest(const QModbusPdu& request) {
    // A hung drive: the request is not even heard (its watchdog keeps counting).
    if (model_.stalled()) return {};
    model_.hearCommand();
    const QByteArray d = request.data();
    const auto word = [&](qsizetype i) {
        return static_cast<quint16>(static_cast<quint8>(d[i]) << 8 | static_cast<quint8>(d[i + 1]));
    };
    Writes writes;
    switch (request.functionCode()) {
    case QModbusPdu::ReadHoldingRegisters:
    case QModbusPdu::ReadInputRegisters: refreshReadRegisters(); break;
    case QModbusPdu::WriteSingleRegister:
        if (d.size() == 4) writes[word(0)] = word(2);
        break;
    case QModbusPdu::WriteMultipleRegisters:
        if (d.size() >= 5 && d.size() == 5 + 2 * word(2))
            for (int i = 0; i < word(2); ++i) writes[word(0) + i] = word(5 + 2 * i);
        break;
    default: break;
    }
    // Writes beyond the map are left to Qt's server, which answers "illegal data address".
    const int end = tableEnd(profile_, RegisterTable::Holding);
    const bool inMap = !writes.isEmpty() && writes.lastKey() < end;
    if (inMap) {
        if (const std::optional<Exception> e = apply(writes)) {
            qCDebug(lcSim) << "modbus drive: exception" << *e << "to" << request;
            return QModbusExceptionResponse(request.functionCode(), *e);
        }
    }
    return QModbusRtuSerialServer::processRequest(request);
}

QVector<quint16> ModbusTurntableServer::wordsAfter(const RegisterSpec& reg, const Writes& writes) const {
    QVector<quint16> words;
    for (int i = 0; i < reg.words(); ++i) {
        quint16 current = 0;
        (void)data(QModbusDataUnit::HoldingRegisters, static_cast<quint16>(reg.address + i), &current);
        words << writes.value(reg.address + i, current);
    }
    return words;
}

double ModbusTurntableServer::signedSetpoint(const Writes& writes) const {
    const double v = registerValue(profile_.rateSetpoint, wordsAfter(profile_.rateSetpoint, writes));
    if (!profile_.direction.reg.present()) return v;
    const bool negative =
        registerRaw(profile_.direction.reg, wordsAfter(profile_.direction.reg, writes)) == profile_.direction.second;
    return negative ? -std::abs(v) : std::abs(v);
}

std::optional<QModbusPdu::ExceptionCode> ModbusTurntableServer::apply(const Writes& writes) {
    // A switch register takes only its two values.
    const auto first = [&](const SwitchRegister& s) -> std::optional<bool> {
        const qint64 raw = registerRaw(s.reg, wordsAfter(s.reg, writes));
        if (raw == s.first) return true;
        if (raw == s.second) return false;
        return std::nullopt;
    };
    for (const SwitchRegister* s : {&profile_.enable, &profile_.run, &profile_.direction})
        if (touched(s->reg, writes) && !first(*s)) return QModbusPdu::IllegalDataValue;

    if (touched(profile_.enable.reg, writes)) {
        enabled_ = *first(profile_.enable);
        // Switching the drive off stops the table (a faulted one coasts on regardless).
        if (!enabled_) (void)model_.stop();
    }
    if (touched(profile_.acceleration, writes))
        if (auto e = refusal(
                model_.setAcceleration(registerValue(profile_.acceleration, wordsAfter(profile_.acceleration, writes))),
                "acceleration"))
            return e;
    if (touched(profile_.watchdog, writes))
        if (auto e =
                refusal(model_.setWatchdog(registerValue(profile_.watchdog, wordsAfter(profile_.watchdog, writes))),
                        "watchdog"))
            return e;
    const bool turning = model_.commandedRate() != 0.0;
    if (touched(profile_.run.reg, writes)) {
        if (!*first(profile_.run)) return refusal(model_.stop(), "stop");
        if (!enabled_) {
            qCDebug(lcSim) << "modbus drive: start refused, the drive is not enabled";
            return QModbusPdu::ServerDeviceFailure;
        }
        return refusal(model_.setRate(signedSetpoint(writes)), "start");
    }
    if ((touched(profile_.rateSetpoint, writes) || touched(profile_.direction.reg, writes)) && turning && enabled_)
        return refusal(model_.setRate(signedSetpoint(writes)), "rate set-point");
    return std::nullopt;
}

void ModbusTurntableServer::put(const RegisterSpec& reg, const std::optional<QVector<quint16>>& words) {
    if (!reg.present() || !words) return;
    const auto type =
        reg.table == RegisterTable::Input ? QModbusDataUnit::InputRegisters : QModbusDataUnit::HoldingRegisters;
    for (int i = 0; i < reg.words(); ++i) setData(type, static_cast<quint16>(reg.address + i), words->at(i));
}

void ModbusTurntableServer::refreshReadRegisters() {
    const qint64 word = (qint64{!model_.atRest()} << profile_.movingBit) |
                        (qint64{model_.state() == devicesim::TurntableState::Run} << profile_.atSpeedBit) |
                        (qint64{model_.faults() != 0} << profile_.faultBit);
    put(profile_.status, rawWords(profile_.status, word));
    put(profile_.rateFeedback, registerWords(profile_.rateFeedback, model_.trueRate()));
    put(profile_.position, registerWords(profile_.position, model_.trueAngle()));
    put(profile_.turns, rawWords(profile_.turns, static_cast<qint64>(std::floor(model_.unwrappedAngle() / kTwoPi))));
    put(profile_.faultCode, rawWords(profile_.faultCode, model_.faults()));
}

}  // namespace nf::devices
