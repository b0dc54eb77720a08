#include "devices/client/protocol_turntable.h"

#include <QStringList>

#include <charconv>
#include <cmath>

#include "core/constants.h"

namespace nf::devices {
namespace {

constexpr int kMaxLine = 256;

QByteArray number(double v, int decimals) { return QByteArray::number(v, 'f', decimals); }

bool parseDouble(const QByteArray& text, double& out) {
    const char* b = text.constData();
    const char* e = b + text.size();
    const auto r = std::from_chars(b, e, out);
    return r.ec == std::errc() && r.ptr == e && std::isfinite(out);
}

TurntableStatus::State parseState(const QByteArray& s, bool& ok) {
    using S = TurntableStatus::State;
    ok = true;
    if (s == "IDLE") return S::Idle;
    if (s == "ACCEL") return S::Accelerating;
    if (s == "RUN") return S::Running;
    if (s == "DECEL") return S::Decelerating;
    if (s == "HOMING") return S::Homing;
    if (s == "MOVING") return S::Moving;
    if (s == "FAULT") return S::Fault;
    ok = false;
    return S::Unknown;
}

}  // namespace

QString stateName(TurntableStatus::State state) {
    using S = TurntableStatus::State;
    switch (state) {
    case S::Idle: return QStringLiteral("idle");
    case S::Accelerating: return QStringLiteral("accelerating");
    case S::Running: return QStringLiteral("running");
    case S::Decelerating: return QStringLiteral("decelerating");
    case S::Homing: return QStringLiteral("homing");
    case S::Moving: return QStringLiteral("moving");
    case S::Fault: return QStringLiteral("fault");
    case S::Unknown: break;
    }
    return QStringLiteral("unknown");
}

ProtocolTurntable::ProtocolTurntable(Link* link, QObject* parent) : Turntable(parent), link_(link) {
    link_->setParent(this);
    replyTimer_.setSingleShot(true);
    connect(&replyTimer_, &QTimer::timeout, this, &ProtocolTurntable::onTimeout);
    connect(link_, &Link::readyRead, this, &ProtocolTurntable::onReadyRead);
    connect(link_, &Link::disconnected, this, &ProtocolTurntable::onLinkLost);
}

void ProtocolTurntable::connectDevice() {
    QString error;
    if (!link_->open(&error)) {
        emit errorOccurred(QStringLiteral("turntable: %1").arg(error));
        return;
    }
    connecting_ = true;
    enqueue("ID?", Expect::Identity);
}

void ProtocolTurntable::disconnectDevice() {
    replyTimer_.stop();
    queue_.clear();
    inFlight_ = false;
    link_->close();
    if (connected_) {
        connected_ = false;
        emit disconnected(QStringLiteral("turntable disconnected"));
    }
}

void ProtocolTurntable::setRate(double rad_s) { enqueue("RATE " + number(rad_s * kRadToDeg, 4), Expect::Ok); }
void ProtocolTurntable::setAcceleration(double rad_s2) { enqueue("ACC " + number(rad_s2 * kRadToDeg, 4), Expect::Ok); }
void ProtocolTurntable::stop() { enqueue("STOP", Expect::Ok); }
void ProtocolTurntable::home() { enqueue("HOME", Expect::Ok); }
void ProtocolTurntable::moveTo(double rad) {
    double deg = std::fmod(rad * kRadToDeg, 360.0);
    if (deg < 0) deg += 360.0;
    if (deg >= 360.0) deg = 0.0;
    enqueue("POS " + number(deg, 4), Expect::Ok);
}
void ProtocolTurntable::queryStatus() { enqueue("STAT?", Expect::Status); }

void ProtocolTurntable::enqueue(const QByteArray& text, Expect expect) {
    if (!link_->isOpen()) {
        emit errorOccurred(QStringLiteral("turntable: not connected (%1)").arg(QString::fromLatin1(text)));
        return;
    }
    queue_.enqueue({text, expect, 0});
    if (!inFlight_) sendNext();
}

void ProtocolTurntable::sendNext() {
    if (queue_.isEmpty()) {
        inFlight_ = false;
        return;
    }
    inFlight_ = true;
    Command& c = queue_.head();
    ++c.attempts;
    link_->write(c.text + "\n");
    replyTimer_.start(replyTimeoutMs_);
}

void ProtocolTurntable::onReadyRead() {
    lineBuffer_ += link_->readAll();
    int nl;
    while ((nl = lineBuffer_.indexOf('\n')) >= 0) {
        QByteArray line = lineBuffer_.left(nl);
        lineBuffer_.remove(0, nl + 1);
        if (line.endsWith('\r')) line.chop(1);
        handleLine(line.trimmed());
    }
    if (lineBuffer_.size() > kMaxLine) {
        lineBuffer_.clear();
        emit errorOccurred(QStringLiteral("turntable: reply longer than %1 bytes discarded").arg(kMaxLine));
    }
}

void ProtocolTurntable::handleLine(const QByteArray& line) {
    if (line.isEmpty()) return;
    if (!inFlight_ || queue_.isEmpty()) {
        emit errorOccurred(QStringLiteral("turntable: unsolicited reply '%1'").arg(QString::fromLatin1(line.left(80))));
        return;
    }
    replyTimer_.stop();
    const Command c = queue_.dequeue();
    const QString command = QString::fromLatin1(c.text);
    if (line.startsWith("ERR ")) {
        // "ERR <code> <text>": the device refused the command.
        emit errorOccurred(QStringLiteral("turntable refused '%1': %2").arg(command, QString::fromLatin1(line.mid(4))));
        if (connecting_) connecting_ = false;
    } else if (c.expect == Expect::Ok && line == "OK") {
        emit commandCompleted(command);
    } else if (c.expect == Expect::Identity && line.startsWith("ID ")) {
        identity_ = QString::fromLatin1(line.mid(3)).trimmed();
        if (connecting_) {
            connecting_ = false;
            connected_ = true;
            emit connected(identity_);
        }
        emit commandCompleted(command);
    } else if (c.expect == Expect::Status && line.startsWith("STAT ")) {
        const QList<QByteArray> f = line.mid(5).simplified().split(' ');
        bool stateOk = false;
        double rate = 0, angle = 0;
        bool faultsOk = false;
        const TurntableStatus::State state = f.size() == 4 ? parseState(f[0], stateOk) : TurntableStatus::State::Unknown;
        const quint32 faults = f.size() == 4 ? f[3].toUInt(&faultsOk, 16) : 0;
        if (f.size() == 4 && stateOk && parseDouble(f[1], rate) && parseDouble(f[2], angle) && faultsOk) {
            status_ = {state, rate * kDegToRad, angle * kDegToRad, faults};
            emit statusChanged(status_);
            emit commandCompleted(command);
        } else {
            emit errorOccurred(QStringLiteral("turntable: malformed status reply '%1'").arg(QString::fromLatin1(line.left(80))));
        }
    } else {
        emit errorOccurred(QStringLiteral("turntable: unknown reply '%1' to '%2'")
                               .arg(QString::fromLatin1(line.left(80)), command));
    }
    sendNext();
}

void ProtocolTurntable::onTimeout() {
    if (queue_.isEmpty()) return;
    Command& c = queue_.head();
    if (c.attempts < 2) {  // one retry
        sendNext();
        return;
    }
    const QString command = QString::fromLatin1(c.text);
    queue_.clear();
    inFlight_ = false;
    const bool wasConnecting = connecting_;
    connecting_ = false;
    emit errorOccurred(QStringLiteral("turntable not answering: no reply to '%1' within %2 ms (tried twice)%3")
                           .arg(command)
                           .arg(replyTimeoutMs_)
                           .arg(wasConnecting ? QStringLiteral("; is it switched on and on this port?") : QString()));
}

void ProtocolTurntable::onLinkLost(const QString& reason) {
    replyTimer_.stop();
    queue_.clear();
    inFlight_ = false;
    connecting_ = false;
    const bool was = connected_;
    connected_ = false;
    emit errorOccurred(QStringLiteral("turntable: %1").arg(reason));
    if (was) emit disconnected(reason);
}

}  // namespace nf::devices
