#include "app/session/table_run.h"

#include <cmath>

#include "app/session/logging.h"
#include "core/constants.h"

namespace nf::session {
namespace {

constexpr double kRateWindow_s = 0.2;  // board time over which the encoder rate is measured
constexpr double kNearRate = 0.1;      // spinning up ends within 10 % of the commanded rate
constexpr int kStatusPollMs = 200;

}  // namespace

QString runEndName(RunEnd end) {
    switch (end) {
    case RunEnd::Done: return QStringLiteral("Done");
    case RunEnd::Failed: return QStringLiteral("Failed");
    case RunEnd::Aborted: return QStringLiteral("Aborted");
    }
    return {};
}

QString validate(const TableRunSettings& p) {
    if (!(p.acceleration_rad_s2 > 0)) return QStringLiteral("acceleration: must be positive");
    if (!(p.settleTolerance > 0 && p.settleTolerance < 0.5)) return QStringLiteral("settle tolerance: (0, 0.5)");
    if (!(p.settleTime_s >= 0)) return QStringLiteral("settle time: must be >= 0");
    if (!(p.settleTimeout_s >= 0)) return QStringLiteral("settle timeout: must be >= 0");
    if (p.settleTimeout_s > 0 && p.settleTimeout_s <= p.settleTime_s)
        return QStringLiteral("settle timeout: must be longer than the settle time");
    if (!(p.turntableWatchdog_s == 0 || (p.turntableWatchdog_s >= 0.5 && p.turntableWatchdog_s <= 3600)))
        return QStringLiteral("turntable watchdog: 0 (off) or 0.5 to 3600 s");
    return {};
}

QString devicesReady(const devices::Turntable& turntable, const devices::Acquisition& acquisition) {
    if (!turntable.isConnected()) return QStringLiteral("the turntable is not connected");
    if (!acquisition.isConnected()) return QStringLiteral("the acquisition board is not connected");
    return {};
}

Instrument withBoardConfiguration(Instrument i, const devices::BoardInfo& b) {
    if (b.countsPerTurn > 0) i.counts_per_turn = b.countsPerTurn;
    if (b.scaleFactor_rad > 0) i.scale_factor_rad = b.scaleFactor_rad;
    if (b.sampleRate_hz > 0) i.sample_rate_hz = b.sampleRate_hz;
    return i;
}

QString TableRun::abortReason() { return QStringLiteral("aborted by the operator"); }

TableRun::TableRun(devices::Turntable* turntable, devices::Acquisition* acquisition, QObject* parent)
    : QObject(parent), turntable_(turntable), acquisition_(acquisition), stopper_(turntable) {
    statusPoll_.setInterval(kStatusPollMs);
    connect(&statusPoll_, &QTimer::timeout, this, [this] { turntable_->queryStatus(); });
    connect(&stopper_, &TableStopper::finished, this, &TableRun::onStopped);
}

TableRun::~TableRun() { release(); }

void TableRun::start(const TableRunSettings& settings, std::int64_t countsPerTurn, double rate, bool stopFirst) {
    settings_ = settings;
    end_ = RunEnd::Done;
    reason_.clear();
    clock_ = std::make_unique<EpochBuilder>(countsPerTurn);
    radPerCount_ = kTwoPi / static_cast<double>(countsPerTurn);
    clock_s_ = t0_ = 0.0;

    release();
    connections_ << connect(acquisition_, &devices::Acquisition::samplesReceived, this, &TableRun::onSamples);
    connections_ << connect(acquisition_, &devices::Acquisition::errorOccurred, this, &TableRun::onDeviceError);
    connections_ << connect(acquisition_, &devices::Acquisition::disconnected, this, &TableRun::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::errorOccurred, this, &TableRun::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::disconnected, this, &TableRun::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::statusChanged, this, &TableRun::onTurntableStatus);

    phase_ = Phase::Moving;
    qCDebug(lcSession) << "table run: start at" << rate * kRadToDeg << "deg/s, settle tolerance"
                       << settings.settleTolerance << "for" << settings.settleTime_s << "s, timeout"
                       << settings.settleTimeout_s << "s";
    // A table still coasting down refuses this STOP, and the run fails with that reason
    // instead of starting on a moving table; at rest without a fault it changes nothing.
    if (stopFirst) turntable_->stop();
    // The controller stops the table by itself if this program dies or hangs; the driver
    // feeds it while connected.
    if (settings.turntableWatchdog_s > 0) turntable_->setWatchdog(settings.turntableWatchdog_s);
    turntable_->setAcceleration(settings.acceleration_rad_s2);
    acquisition_->startStreaming();
    settleAt(rate);
    statusPoll_.start();  // a controller fault is only seen in its status
}

void TableRun::settleAt(double rate) {
    turntable_->setRate(rate);
    targetRate_ = rate;
    settleStart_ = clock_s_;
    steadySince_ = -1.0;
    haveWindow_ = false;
    phase_ = Phase::Moving;
    qCDebug(lcSession) << "table run: settling at" << rate * kRadToDeg << "deg/s from board time" << clock_s_ << "s";
}

TableRun::Step TableRun::step(const Sample& s) {
    Step out;
    Epoch e;
    const bool first = clock_->stats().samples == 0;
    out.accepted = clock_->push(s, e);
    if (out.accepted) {
        if (first) t0_ = e.time_s;
        clock_s_ = e.time_s - t0_;
    } else {
        qCDebug(lcSession) << "table run: frame" << s.sequence << "at" << s.time_us
                           << "us refused by the board clock (repeated or backward); time stays at" << clock_s_ << "s";
    }
    out.t = clock_s_;
    out.encoder = clock_->encoderCount();
    if (phase_ != Phase::Moving && phase_ != Phase::Steady) return out;
    const double t = out.t;
    if (phase_ == Phase::Moving && settings_.settleTimeout_s > 0 && t - settleStart_ > settings_.settleTimeout_s) {
        out.unsettled = true;
        return out;
    }
    if (!out.accepted) return out;
    if (!haveWindow_) {
        haveWindow_ = true;
        windowStart_ = t;
        windowStartCount_ = out.encoder;
        return out;
    }
    if (t - windowStart_ < kRateWindow_s) return out;
    const double rate = static_cast<double>(out.encoder - windowStartCount_) * radPerCount_ / (t - windowStart_);
    const double deviation = std::abs(rate - targetRate_) / std::abs(targetRate_);
    windowStart_ = t;
    windowStartCount_ = out.encoder;
    if (phase_ == Phase::Steady) {
        out.steadyDeviation = deviation;
        return out;
    }
    out.nearRate = rate * targetRate_ > 0 && deviation < kNearRate;
    if (deviation <= settings_.settleTolerance) {
        if (steadySince_ < 0) steadySince_ = t;
        if (t - steadySince_ >= settings_.settleTime_s) {
            out.settled = true;
            phase_ = Phase::Steady;
            qCDebug(lcSession) << "table run: settled at" << rate * kRadToDeg << "deg/s after" << t - settleStart_
                               << "s (board time" << t << "s)";
        }
    } else {
        steadySince_ = -1.0;
    }
    return out;
}

QString TableRun::unsettledReason() const {
    return QStringLiteral("the table did not settle at %1 deg/s within %2 s (check the drive and its load)")
        .arg(targetRate_ * kRadToDeg, 0, 'f', 2)
        .arg(settings_.settleTimeout_s, 0, 'f', 0);
}

void TableRun::onSamples(const QVector<Sample>& samples) {
    if (phase_ == Phase::Moving || phase_ == Phase::Steady) emit samplesArrived(samples);
}

void TableRun::finish() {
    if (phase_ == Phase::Moving || phase_ == Phase::Steady) spinDown(RunEnd::Done, {});
}

void TableRun::fail(const QString& reason) {
    if (phase_ != Phase::Moving && phase_ != Phase::Steady) return;
    qCWarning(lcSession) << "table run failed:" << reason;
    // The run ends, but only once the table is at rest (or known not to be): the devices
    // may be gone, and the stopper says so instead of waiting.
    emit errorOccurred(reason);
    spinDown(RunEnd::Failed, reason);
}

void TableRun::abort() {
    if (phase_ == Phase::Idle) return;
    qCDebug(lcSession) << "table run: aborted by the operator";
    if (phase_ == Phase::SpinningDown) {
        end_ = RunEnd::Aborted;
        reason_ = abortReason();
        return;
    }
    spinDown(RunEnd::Aborted, abortReason());
}

void TableRun::spinDown(RunEnd end, const QString& reason) {
    end_ = end;
    reason_ = reason;
    phase_ = Phase::SpinningDown;
    qCDebug(lcSession) << "table run: spinning down, end" << runEndName(end) << reason;
    emit spinningDown(end, reason);
    statusPoll_.stop();                                              // the stopper polls now
    if (acquisition_->isConnected()) acquisition_->stopStreaming();  // also a START not yet acknowledged
    stopper_.begin();
}

void TableRun::onDeviceError(const QString& message) {
    // While spinning down the data are complete and the stopper deals with the turntable.
    if (phase_ == Phase::Moving || phase_ == Phase::Steady) fail(message);
}

void TableRun::onTurntableStatus(const devices::TurntableStatus& status) {
    if (status.state == devices::TurntableStatus::State::Fault && (phase_ == Phase::Moving || phase_ == Phase::Steady))
        fail(QStringLiteral("turntable fault (status bits %1)").arg(status.faults, 0, 16));
}

void TableRun::onStopped(bool atRest, const QString& problem) {
    if (phase_ != Phase::SpinningDown) return;
    if (!atRest) {
        qCWarning(lcSession) << "table run: the table could not be confirmed at rest:" << problem;
        reason_ = TableStopper::withNotAtRest(reason_, problem);
        // A run whose table may still turn did not end well, whatever the data say.
        if (end_ == RunEnd::Done) end_ = RunEnd::Failed;
    } else {
        qCDebug(lcSession) << "table run: at rest";
    }
    phase_ = Phase::Idle;
    statusPoll_.stop();
    release();
    emit ended(end_, reason_, atRest);
}

void TableRun::release() {
    for (const auto& c : connections_) disconnect(c);
    connections_.clear();
}

}  // namespace nf::session
