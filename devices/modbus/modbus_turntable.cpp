#include "devices/modbus/modbus_turntable.h"

#include <QModbusReply>
#include <QSerialPort>
#include <QVariant>

#include <cmath>

#include "core/constants.h"
#include "devices/link/serial_link.h"
#include "devices/logging.h"

namespace nf::devices {
namespace {

QString exceptionName(QModbusPdu::ExceptionCode code) {
    switch (code) {
    case QModbusPdu::IllegalFunction: return QStringLiteral("illegal function");
    case QModbusPdu::IllegalDataAddress: return QStringLiteral("illegal data address");
    case QModbusPdu::IllegalDataValue: return QStringLiteral("illegal data value");
    case QModbusPdu::ServerDeviceFailure: return QStringLiteral("server device failure");
    case QModbusPdu::Acknowledge: return QStringLiteral("acknowledge");
    case QModbusPdu::ServerDeviceBusy: return QStringLiteral("server device busy");
    case QModbusPdu::NegativeAcknowledge: return QStringLiteral("negative acknowledge");
    case QModbusPdu::MemoryParityError: return QStringLiteral("memory parity error");
    case QModbusPdu::GatewayPathUnavailable: return QStringLiteral("gateway path unavailable");
    case QModbusPdu::GatewayTargetDeviceFailedToRespond: return QStringLiteral("gateway target failed to respond");
    case QModbusPdu::ExtendedException: break;
    }
    return QStringLiteral("unknown exception");
}

QModbusDataUnit::RegisterType unitType(const RegisterSpec& r) {
    return r.table == RegisterTable::Input ? QModbusDataUnit::InputRegisters : QModbusDataUnit::HoldingRegisters;
}

QString rateText(double rad_s) { return QString::number(rad_s * kRadToDeg, 'f', 3); }

const QString kStatusCommand = QStringLiteral("STAT?");

}  // namespace

ModbusTurntable::ModbusTurntable(const QString& port, const TurntableProfile& profile, QObject* parent)
    : Turntable(parent), profile_(profile), port_(port) {
    client_.setConnectionParameter(QModbusDevice::SerialPortNameParameter, serialPortName(port));
    client_.setConnectionParameter(QModbusDevice::SerialBaudRateParameter, profile_.baud);
    client_.setConnectionParameter(QModbusDevice::SerialDataBitsParameter, QSerialPort::Data8);
    const QSerialPort::Parity parity = profile_.parity == TurntableProfile::Parity::None  ? QSerialPort::NoParity
                                       : profile_.parity == TurntableProfile::Parity::Odd ? QSerialPort::OddParity
                                                                                          : QSerialPort::EvenParity;
    client_.setConnectionParameter(QModbusDevice::SerialParityParameter, parity);
    client_.setConnectionParameter(QModbusDevice::SerialStopBitsParameter,
                                   profile_.stopBits == 2 ? QSerialPort::TwoStop : QSerialPort::OneStop);
    client_.setTimeout(profile_.responseTimeoutMs);
    client_.setNumberOfRetries(profile_.retries);
    connect(&client_, &QModbusDevice::stateChanged, this, &ModbusTurntable::onStateChanged);
    connect(&client_, &QModbusDevice::errorOccurred, this, &ModbusTurntable::onClientError);
    poll_.setInterval(profile_.pollPeriodMs);
    connect(&poll_, &QTimer::timeout, this, [this] {
        if (queue_.isEmpty()) queryStatus();
    });
}

ModbusTurntable::~ModbusTurntable() {
    ++generation_;
    client_.disconnect(this);
    // Replies still pending belong to the client, which outlives the members they would
    // touch: they go first, so none can finish into a half-destroyed driver.
    qDeleteAll(client_.findChildren<QModbusReply*>());
    client_.disconnectDevice();
}

QString ModbusTurntable::identity() const {
    return QStringLiteral("%1 (Modbus slave %2 on %3)").arg(profile_.name).arg(profile_.slaveId).arg(port_);
}

void ModbusTurntable::connectDevice() {
    if (connected_ || connecting_) return;
    connecting_ = true;
    ++generation_;
    qCDebug(lcModbus) << "opening" << port_ << "for Modbus slave" << profile_.slaveId << "at" << profile_.baud
                      << "baud";
    if (!client_.connectDevice()) {
        connecting_ = false;
        emit errorOccurred(QStringLiteral("turntable: cannot open %1: %2").arg(port_, client_.errorString()));
        return;
    }
    // The serial client opens at once; the first status read is what proves the drive is there.
    enqueue(statusCommand());
}

void ModbusTurntable::disconnectDevice() {
    poll_.stop();
    queue_.clear();
    inFlight_ = false;
    ++generation_;
    connecting_ = false;
    client_.disconnectDevice();
    if (connected_) {
        connected_ = false;
        emit disconnected(QStringLiteral("turntable disconnected"));
    }
}

QString ModbusTurntable::addWrite(Command& c, const RegisterSpec& reg, double si) {
    const std::optional<QVector<quint16>> words = registerWords(reg, si);
    if (!words)
        return QStringLiteral("turntable: %1 does not fit '%2' (%3, %4)")
            .arg(si, 0, 'g', 6)
            .arg(reg.name, registerPlace(reg), registerTypeName(reg.type));
    c.steps << Step{&reg, *words};
    return {};
}

void ModbusTurntable::addSwitch(Command& c, const SwitchRegister& s, bool first) {
    if (!s.reg.present()) return;
    // The profile parser checked that both values fit the register.
    c.steps << Step{&s.reg, rawWords(s.reg, first ? s.first : s.second).value_or(QVector<quint16>{})};
}

void ModbusTurntable::setRate(double rad_s) {
    Command c{QStringLiteral("RATE %1").arg(rateText(rad_s)), {}, 0};
    addSwitch(c, profile_.enable, true);
    const bool split = profile_.direction.reg.present();
    addSwitch(c, profile_.direction, rad_s >= 0);
    if (QString e = addWrite(c, profile_.rateSetpoint, split ? std::abs(rad_s) : rad_s); !e.isEmpty()) {
        emit errorOccurred(e);
        return;
    }
    addSwitch(c, profile_.run, true);
    commanded_ = rad_s;
    enqueue(c);
}

void ModbusTurntable::setAcceleration(double rad_s2) {
    enqueueOptionalWrite(QStringLiteral("ACC %1").arg(rateText(rad_s2)), profile_.acceleration, rad_s2,
                         "the drive's own ramp applies");
}

void ModbusTurntable::stop() {
    // As with the line driver: whatever waited behind the request in flight was meant for a
    // table that keeps turning; STOP goes next.
    while (queue_.size() > (inFlight_ ? 1 : 0)) queue_.removeLast();
    Command c{QStringLiteral("STOP"), {}, 0};
    addSwitch(c, profile_.run, false);
    commanded_ = 0.0;
    enqueue(c);
}

void ModbusTurntable::home() {
    emit errorOccurred(QStringLiteral("turntable: HOME is not available: the profile '%1' has no positioning registers")
                           .arg(profile_.name));
}

void ModbusTurntable::moveTo(double) {
    emit errorOccurred(QStringLiteral("turntable: POS is not available: the profile '%1' has no positioning registers")
                           .arg(profile_.name));
}

void ModbusTurntable::queryStatus() {
    // A status read already waiting answers this one too: polls must not pile up behind a
    // slow drive.
    for (qsizetype i = inFlight_ ? 1 : 0; i < queue_.size(); ++i)
        if (queue_[i].text == kStatusCommand) return;
    enqueue(statusCommand());
}

void ModbusTurntable::setWatchdog(double seconds) {
    enqueueOptionalWrite(QStringLiteral("WDOG %1").arg(seconds, 0, 'f', 3), profile_.watchdog, seconds,
                         "the drive's own communication timeout applies");
}

void ModbusTurntable::enqueueOptionalWrite(const QString& text, const RegisterSpec& reg, double si,
                                           const char* otherwise) {
    Command c{text, {}, 0};
    if (reg.present()) {
        if (QString e = addWrite(c, reg, si); !e.isEmpty()) {
            emit errorOccurred(e);
            return;
        }
    } else {
        // Still queued, so that it completes in its turn like any other command.
        qCInfo(lcModbus).noquote() << text << ": the profile has no register for it:" << otherwise;
    }
    enqueue(c);
}

ModbusTurntable::Command ModbusTurntable::statusCommand() const {
    Command c{kStatusCommand, {}, 0};
    for (const RegisterSpec* r :
         {&profile_.status, &profile_.rateFeedback, &profile_.position, &profile_.turns, &profile_.faultCode})
        if (r->present()) c.steps << Step{r, {}};
    return c;
}

void ModbusTurntable::enqueue(Command c) {
    if (!connected_ && !connecting_) {
        emit errorOccurred(QStringLiteral("turntable: not connected (%1)").arg(c.text));
        return;
    }
    queue_.enqueue(std::move(c));
    if (!inFlight_) sendNext();
}

QString ModbusTurntable::stepText(const Step& s) const {
    return QStringLiteral("%1 '%2' (%3)")
        .arg(s.words.isEmpty() ? QStringLiteral("reading") : QStringLiteral("writing"), s.reg->name,
             registerPlace(*s.reg));
}

void ModbusTurntable::sendNext() {
    while (!queue_.isEmpty()) {
        Command& c = queue_.head();
        if (c.next < c.steps.size()) break;
        // Every step answered (or none to send: a command the profile has no register for).
        const Command done = queue_.dequeue();
        if (done.text == kStatusCommand) finishStatus();
        emit commandCompleted(done.text);
    }
    inFlight_ = !queue_.isEmpty();
    if (!inFlight_) return;
    const Command& c = queue_.head();
    const Step& s = c.steps[c.next];
    QModbusReply* reply = nullptr;
    if (s.words.isEmpty()) {
        qCDebug(lcModbus) << c.text << ":" << stepText(s);
        reply = client_.sendReadRequest(QModbusDataUnit(unitType(*s.reg), s.reg->address, s.reg->words()),
                                        profile_.slaveId);
    } else {
        qCDebug(lcModbus) << c.text << ":" << stepText(s) << s.words;
        reply = client_.sendWriteRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, s.reg->address, s.words),
                                         profile_.slaveId);
    }
    if (!reply) {
        fail(QStringLiteral("turntable: cannot send '%1': %2").arg(c.text, client_.errorString()), true);
        return;
    }
    const quint64 generation = generation_;
    if (reply->isFinished()) {
        onReplyFinished(reply, generation);
        return;
    }
    connect(reply, &QModbusReply::finished, this, [this, reply, generation] { onReplyFinished(reply, generation); });
}

void ModbusTurntable::onReplyFinished(QModbusReply* reply, quint64 generation) {
    reply->deleteLater();
    if (generation != generation_ || queue_.isEmpty()) return;  // disconnected meanwhile
    Command& c = queue_.head();
    const Step step = c.steps[c.next];
    switch (reply->error()) {
    case QModbusDevice::NoError:
        if (step.words.isEmpty()) read_[step.reg] = reply->result().values();
        ++c.next;
        sendNext();
        return;
    case QModbusDevice::ProtocolError: {
        const auto code = reply->rawResult().exceptionCode();
        const QString message = QStringLiteral("turntable refused '%1': %2: Modbus exception %3 (%4)")
                                    .arg(c.text, stepText(step))
                                    .arg(static_cast<int>(code))
                                    .arg(exceptionName(code));
        const bool wasConnecting = connecting_;
        fail(message, wasConnecting);
        if (wasConnecting) disconnectDevice();
        return;
    }
    case QModbusDevice::TimeoutError: {
        const bool wasConnecting = connecting_;
        const QString message =
            QStringLiteral(
                "turntable not answering: Modbus slave %1 on %2 gave no reply to '%3' (%4) within %5 ms "
                "(%6 tries)%7")
                .arg(profile_.slaveId)
                .arg(port_, c.text, stepText(step))
                .arg(profile_.responseTimeoutMs)
                .arg(profile_.retries + 1)
                .arg(wasConnecting ? QStringLiteral("; is it switched on, on this port, and is its slave id %1?")
                                         .arg(profile_.slaveId)
                                   : QString());
        fail(message, true);
        if (wasConnecting) disconnectDevice();
        return;
    }
    default:
        fail(QStringLiteral("turntable: '%1' failed: %2: %3").arg(c.text, stepText(step), reply->errorString()), true);
        return;
    }
}

void ModbusTurntable::fail(const QString& message, bool dropQueue) {
    qCDebug(lcModbus).noquote() << message;
    if (!queue_.isEmpty()) queue_.dequeue();
    if (dropQueue) queue_.clear();
    read_.clear();
    connecting_ = false;
    emit errorOccurred(message);
    sendNext();
}

void ModbusTurntable::finishStatus() {
    using S = TurntableStatus::State;
    const auto bit = [&](int n) { return (registerRaw(profile_.status, read_.value(&profile_.status)) >> n) & 1; };
    const bool moving = bit(profile_.movingBit), atSpeed = bit(profile_.atSpeedBit), fault = bit(profile_.faultBit);
    TurntableStatus s;
    const bool haveRate = profile_.rateFeedback.present();
    // Without a rate feedback the set-point stands in for the rate while the table moves.
    s.rate_rad_s = haveRate ? registerValue(profile_.rateFeedback, read_.value(&profile_.rateFeedback))
                            : (moving ? commanded_ : 0.0);
    if (profile_.position.present()) {
        s.angle_rad = std::fmod(registerValue(profile_.position, read_.value(&profile_.position)), kTwoPi);
        if (s.angle_rad < 0) s.angle_rad += kTwoPi;
    }
    if (fault) {
        s.state = S::Fault;
        const qint64 code =
            profile_.faultCode.present() ? registerRaw(profile_.faultCode, read_.value(&profile_.faultCode)) : 0;
        s.faults = code != 0 ? static_cast<quint32>(code) : 1u;
    } else if (!moving) {
        s.state = S::Idle;
    } else if (atSpeed && commanded_ != 0.0) {
        s.state = S::Running;
    } else {
        const bool slowing = commanded_ == 0.0 || (haveRate && std::abs(s.rate_rad_s) > std::abs(commanded_)) ||
                             (haveRate && s.rate_rad_s * commanded_ < 0);
        s.state = slowing ? S::Decelerating : S::Accelerating;
    }
    read_.clear();
    status_ = s;
    if (connecting_) {
        connecting_ = false;
        connected_ = true;
        poll_.start();
        qCInfo(lcModbus) << "connected:" << identity();
        emit connected(identity());
    }
    emit statusChanged(status_);
}

void ModbusTurntable::onStateChanged(QModbusDevice::State state) {
    qCDebug(lcModbus) << "client state" << state;
    if (state != QModbusDevice::UnconnectedState || !(connected_ || connecting_)) return;
    // The port went away under us (unplugged adapter): nothing queued can be answered.
    const bool was = connected_;
    poll_.stop();
    queue_.clear();
    inFlight_ = false;
    ++generation_;
    connected_ = connecting_ = false;
    const QString reason = QStringLiteral("turntable: %1 closed: %2").arg(port_, client_.errorString());
    emit errorOccurred(reason);
    if (was) emit disconnected(reason);
}

void ModbusTurntable::onClientError(QModbusDevice::Error error) {
    // Replies carry their own errors (exceptions, timeouts); only the port's are reported here.
    if (error == QModbusDevice::ConnectionError)
        qCWarning(lcModbus) << "serial port error on" << port_ << ":" << client_.errorString();
}

}  // namespace nf::devices
