#include "app/session/table_stopper.h"

namespace nf::session {
namespace {

constexpr int kPollMs = 50;
// A STOP refused or lost (a reply timeout) is sent again, a few times, while waiting.
constexpr int kMaxStops = 3;

}  // namespace

TableStopper::TableStopper(devices::Turntable* turntable, QObject* parent) : QObject(parent), turntable_(turntable) {
    poll_.setInterval(kPollMs);
    connect(&poll_, &QTimer::timeout, this, [this] { turntable_->queryStatus(); });
    timeout_.setSingleShot(true);
    connect(&timeout_, &QTimer::timeout, this, [this] {
        end(false,
            lastProblem_.isEmpty()
                ? QStringLiteral("the turntable did not report rest within %1 s").arg(timeoutMs_ / 1000.0)
                : QStringLiteral("no rest reported within %1 s; last: %2").arg(timeoutMs_ / 1000.0).arg(lastProblem_));
    });
}

QString TableStopper::notAtRestText(const QString& problem) {
    return QStringLiteral("the table could not be confirmed at rest (%1): check it and stop it by hand").arg(problem);
}

QString TableStopper::withNotAtRest(const QString& reason, const QString& problem) {
    const QString warning = notAtRestText(problem);
    return reason.isEmpty() ? warning : reason + QStringLiteral("; ") + warning;
}

void TableStopper::begin() {
    if (active_) return;
    active_ = true;
    stopAcknowledged_ = false;
    stopsSent_ = 0;
    lastProblem_.clear();
    if (!turntable_->isConnected()) {
        end(false, QStringLiteral("the turntable is not connected"));
        return;
    }
    connections_ << connect(turntable_, &devices::Turntable::statusChanged, this, &TableStopper::onStatus);
    connections_ << connect(turntable_, &devices::Turntable::commandCompleted, this, &TableStopper::onCompleted);
    connections_ << connect(turntable_, &devices::Turntable::errorOccurred, this, &TableStopper::onError);
    connections_ << connect(turntable_, &devices::Turntable::disconnected, this, &TableStopper::onLinkLost);
    ++stopsSent_;
    turntable_->stop();
    poll_.start();
    timeout_.start(timeoutMs_);
}

void TableStopper::onCompleted(const QString& command) {
    // Statuses answered after the STOP's acknowledgement describe the table after it: a status
    // in flight before it may still say IDLE from before the table started.
    if (command.startsWith(QLatin1String("STOP"))) stopAcknowledged_ = true;
}

void TableStopper::onStatus(const devices::TurntableStatus& status) {
    using S = devices::TurntableStatus::State;
    // A faulted drive coasts down and refuses STOP until it is at rest: rest is rest.
    const bool coastedToRest = status.state == S::Fault && status.rate_rad_s == 0.0;
    if ((stopAcknowledged_ && status.state == S::Idle) || coastedToRest) end(true, {});
}

void TableStopper::onError(const QString& message) {
    lastProblem_ = message;
    if (!turntable_->isConnected()) {
        end(false, message);
        return;
    }
    if (stopsSent_ < kMaxStops && !stopAcknowledged_) {
        ++stopsSent_;
        turntable_->stop();
    }
}

void TableStopper::onLinkLost(const QString& reason) { end(false, reason); }

void TableStopper::end(bool atRest, const QString& problem) {
    if (!active_) return;
    active_ = false;
    poll_.stop();
    timeout_.stop();
    for (const auto& c : connections_) disconnect(c);
    connections_.clear();
    emit finished(atRest, problem);
}

}  // namespace nf::session
