#include "devices/client/protocol_turntable.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "devices/logging.h"

namespace nf::devices {
namespace {

using protocol::TurntableCommandKind;
using protocol::TurntableReplyKind;

TurntableStatus::State fromWire(protocol::TurntableState s) {
    using S = TurntableStatus::State;
    using W = protocol::TurntableState;
    switch (s) {
    case W::Idle: return S::Idle;
    case W::Accel: return S::Accelerating;
    case W::Run: return S::Running;
    case W::Decel: return S::Decelerating;
    case W::Homing: return S::Homing;
    case W::Moving: return S::Moving;
    case W::Fault: return S::Fault;
    }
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

ProtocolTurntable::ProtocolTurntable(Link* link, QObject* parent)
    : Turntable(parent), link_(link), commands_(link, &replyTimer_, lcTurntable) {
    link_->setParent(this);
    commands_.setMatchReplies(true);
    connect(&replyTimer_, &QTimer::timeout, this, &ProtocolTurntable::onTimeout);
    connect(&keepAlive_, &QTimer::timeout, this, &ProtocolTurntable::feedWatchdog);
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
    enqueue(TurntableCommandKind::Identify);
}

void ProtocolTurntable::disconnectDevice() {
    keepAlive_.stop();
    commands_.reset();
    lines_.clear();
    link_->close();
    if (connected_) {
        connected_ = false;
        emit disconnected(QStringLiteral("turntable disconnected"));
    }
}

void ProtocolTurntable::setRate(double rad_s) { enqueue(TurntableCommandKind::SetRate, rad_s * kRadToDeg); }
void ProtocolTurntable::setAcceleration(double rad_s2) {
    enqueue(TurntableCommandKind::SetAcceleration, rad_s2 * kRadToDeg);
}
void ProtocolTurntable::stop() {
    // Whatever was queued behind the command in flight was meant for a table that keeps
    // turning: STOP goes next, not after it.
    commands_.dropQueued();
    enqueue(TurntableCommandKind::Stop);
}
void ProtocolTurntable::home() { enqueue(TurntableCommandKind::Home); }
void ProtocolTurntable::moveTo(double rad) {
    double deg = std::fmod(rad * kRadToDeg, 360.0);
    if (deg < 0) deg += 360.0;
    if (deg >= 360.0) deg = 0.0;
    enqueue(TurntableCommandKind::MoveTo, deg);
}
void ProtocolTurntable::queryStatus() { enqueue(TurntableCommandKind::QueryStatus); }

void ProtocolTurntable::setWatchdog(double seconds) {
    enqueue(TurntableCommandKind::Watchdog, seconds);
    keepAlive_.stop();
    if (seconds > 0) {
        // A line at least every quarter of the watchdog time keeps the controller from
        // stopping the table; any command counts, so a query only goes when the link is quiet.
        keepAlive_.start(std::max(20, static_cast<int>(seconds * 1000.0 / 4.0)));
    }
}

void ProtocolTurntable::feedWatchdog() {
    if (link_->isOpen() && !commands_.inFlight()) queryStatus();
}

void ProtocolTurntable::enqueue(protocol::TurntableCommandKind kind, double value) {
    const protocol::TurntableCommand command{kind, value};
    const QByteArray text = QByteArray::fromStdString(protocol::formatTurntableCommand(command));
    if (!link_->isOpen()) {
        emit errorOccurred(QStringLiteral("turntable: not connected (%1)").arg(QString::fromLatin1(text)));
        return;
    }
    commands_.enqueue({command, text, 0});
}

void ProtocolTurntable::onReadyRead() {
    const QByteArray bytes = link_->readAll();
    // The protocol's one line framing: an over-long reply arrives cut, so that the reply
    // parser refuses it as a whole (and it still counts as the reply it is).
    lines_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                [this](std::string_view line) {
                    handleLine(QByteArray(line.data(), static_cast<qsizetype>(line.size())).trimmed());
                });
}

void ProtocolTurntable::handleLine(const QByteArray& line) {
    if (line.isEmpty()) return;
    qCDebug(lcTurntable) << "received" << line;
    switch (commands_.matchReply()) {
    case CommandQueue<Command>::ReplyMatch::Current: break;
    case CommandQueue<Command>::ReplyMatch::Late:
        // The answer to a command that already timed out: it must not answer the next one.
        emit lateReplyDropped(QString::fromLatin1(line.left(80)));
        return;
    case CommandQueue<Command>::ReplyMatch::Unsolicited:
        emit errorOccurred(QStringLiteral("turntable: unsolicited reply '%1'").arg(QString::fromLatin1(line.left(80))));
        return;
    }
    const Command c = commands_.complete();
    const QString command = QString::fromLatin1(c.text);
    const protocol::TurntableReply reply = protocol::parseTurntableReply(line.toStdString(), c.command.kind);
    switch (reply.kind) {
    case TurntableReplyKind::Ok:
    case TurntableReplyKind::LastError: emit commandCompleted(command); break;
    case TurntableReplyKind::Identity:
        identity_ = QString::fromStdString(reply.identity);
        if (connecting_) {
            connecting_ = false;
            connected_ = true;
            emit connected(identity_);
        }
        emit commandCompleted(command);
        break;
    case TurntableReplyKind::Status:
        status_ = {fromWire(reply.status.state), reply.status.rateDegPerS * kDegToRad,
                   reply.status.angleDeg * kDegToRad, reply.status.faults};
        emit statusChanged(status_);
        emit commandCompleted(command);
        break;
    case TurntableReplyKind::Error:
        connecting_ = false;
        emit errorOccurred(QStringLiteral("turntable refused '%1': error %2 %3")
                               .arg(command)
                               .arg(reply.errorCode)
                               .arg(QString::fromStdString(reply.errorText)));
        break;
    case TurntableReplyKind::Unknown:
        emit errorOccurred(
            QStringLiteral("turntable: unknown reply to '%1': %2").arg(command, QString::fromStdString(reply.problem)));
        break;
    }
    commands_.sendNext();
}

void ProtocolTurntable::onTimeout() {
    Command failed;
    if (commands_.retry(&failed)) return;  // resent once
    const QString command = QString::fromLatin1(failed.text);
    const bool wasConnecting = connecting_;
    connecting_ = false;
    emit errorOccurred(QStringLiteral("turntable not answering: no reply to '%1' within %2 ms (tried twice)%3")
                           .arg(command)
                           .arg(commands_.timeout())
                           .arg(wasConnecting ? QStringLiteral("; is it switched on and on this port?") : QString()));
}

void ProtocolTurntable::onLinkLost(const QString& reason) {
    keepAlive_.stop();
    commands_.reset();
    lines_.clear();
    connecting_ = false;
    const bool was = connected_;
    connected_ = false;
    qCDebug(lcTurntable) << "link lost:" << reason;
    emit errorOccurred(QStringLiteral("turntable: %1").arg(reason));
    if (was) emit disconnected(reason);
}

}  // namespace nf::devices
