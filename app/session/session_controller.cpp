#include "app/session/session_controller.h"

#include <QElapsedTimer>

#include <cmath>

#include "core/constants.h"

namespace nf::session {
namespace {

constexpr double kRateWindow_s = 0.2;    // board time over which the encoder rate is measured
constexpr double kLiveEvery_s = 1.0;     // live estimate cadence, board time
constexpr int kStatusPollMs = 200;

}  // namespace

QString stateName(SessionState s) {
    switch (s) {
    case SessionState::Idle: return QStringLiteral("Idle");
    case SessionState::Preparing: return QStringLiteral("Preparing");
    case SessionState::SpinningUp: return QStringLiteral("SpinningUp");
    case SessionState::Settling: return QStringLiteral("Settling");
    case SessionState::Acquiring: return QStringLiteral("Acquiring");
    case SessionState::Reversing: return QStringLiteral("Reversing");
    case SessionState::SpinningDown: return QStringLiteral("SpinningDown");
    case SessionState::Computing: return QStringLiteral("Computing");
    case SessionState::Done: return QStringLiteral("Done");
    case SessionState::Failed: return QStringLiteral("Failed");
    case SessionState::Aborted: return QStringLiteral("Aborted");
    }
    return QStringLiteral("Idle");
}

bool isFinal(SessionState s) {
    return s == SessionState::Done || s == SessionState::Failed || s == SessionState::Aborted;
}

QString validate(const SessionPlan& p) {
    if (std::string e = nf::validate(p.site); !e.empty()) return QString::fromStdString(e);
    if (std::string e = nf::validate(p.quality); !e.empty()) return QString::fromStdString(e);
    if (!(p.duration_s >= 1.0 && p.duration_s <= 86400.0)) return QStringLiteral("duration: must be 1 s to 24 h");
    if (!(p.tableRate_rad_s > 0.01 * kDegToRad && p.tableRate_rad_s <= 60.0 * kDegToRad))
        return QStringLiteral("table rate: must be in (0.01, 60] deg/s");
    if (!(p.acceleration_rad_s2 > 0)) return QStringLiteral("acceleration: must be positive");
    if (p.direction != 1 && p.direction != -1) return QStringLiteral("direction: +1 or -1");
    if (p.compensate && p.calibration.empty()) return QStringLiteral("compensation: no calibration is loaded");
    if (!(p.settleTolerance > 0 && p.settleTolerance < 0.5)) return QStringLiteral("settle tolerance: (0, 0.5)");
    if (!(p.settleTime_s >= 0)) return QStringLiteral("settle time: must be >= 0");
    if (!(p.settleTimeout_s >= 0)) return QStringLiteral("settle timeout: must be >= 0");
    if (p.settleTimeout_s > 0 && p.settleTimeout_s <= p.settleTime_s)
        return QStringLiteral("settle timeout: must be longer than the settle time");
    if (!(p.targetSigma_rad >= 0)) return QStringLiteral("target sigma: must be >= 0");
    if (!(p.turntableWatchdog_s == 0 || (p.turntableWatchdog_s >= 0.5 && p.turntableWatchdog_s <= 3600)))
        return QStringLiteral("turntable watchdog: 0 (off) or 0.5 to 3600 s");
    return {};
}

SessionController::SessionController(devices::Turntable* turntable, devices::Acquisition* acquisition,
                                     const Instrument& instrument, QObject* parent)
    : QObject(parent), turntable_(turntable), acquisition_(acquisition), instrument_(instrument), stopper_(turntable) {
    statusPoll_.setInterval(kStatusPollMs);
    connect(&statusPoll_, &QTimer::timeout, this, [this] { turntable_->queryStatus(); });
    connect(&stopper_, &TableStopper::finished, this, &SessionController::onStopped);
}

SessionController::~SessionController() {
    for (const auto& c : connections_) disconnect(c);
}

QString SessionController::start(const SessionPlan& plan) {
    if (state_ != SessionState::Idle && !isFinal(state_)) return QStringLiteral("a session is already running");
    if (QString e = validate(plan); !e.isEmpty()) return e;
    if (!turntable_->isConnected()) return QStringLiteral("the turntable is not connected");
    if (!acquisition_->isConnected()) return QStringLiteral("the acquisition board is not connected");

    plan_ = plan;
    outcome_ = SessionOutcome();
    recorded_.clear();
    recordedCount_ = 0;
    haveClock_ = haveEncoder_ = haveWindow_ = false;
    clock_s_ = 0.0;
    segment_ = 0;
    acquiredBefore_ = 0.0;
    rateDev2_ = 0.0;
    rateDevN_ = 0;

    // The board knows its own configuration better than the profile.
    const devices::BoardInfo board = acquisition_->info();
    if (board.countsPerTurn > 0) instrument_.counts_per_turn = board.countsPerTurn;
    if (board.scaleFactor_rad > 0) instrument_.scale_factor_rad = board.scaleFactor_rad;
    if (board.sampleRate_hz > 0) instrument_.sample_rate_hz = board.sampleRate_hz;
    instrument_.table_rate_rad_s = plan.tableRate_rad_s;
    outcome_.instrument = instrument_;

    EstimatorOptions options;
    options.wholeTurns = plan.wholeTurns;
    options.fallbackArw_rad_sqrt_s = instrument_.arw_rad_sqrt_s;
    if (plan.compensate) options.compensation = plan.calibration;
    estimator_ = std::make_unique<Estimator>(plan.site, instrument_, options);
    guard_ = std::make_unique<IncrementGuard>(instrument_);
    harmonics_ = std::make_unique<TurntableHarmonicsTest>(instrument_, plan.site,
                                                          plan.compensate ? plan.calibration : HarmonicSeries());
    outcome_.compensated = plan.compensate;
    alternate_.reset();
    if (!plan.calibration.empty()) {
        options.compensation = plan.compensate ? HarmonicSeries() : plan.calibration;
        alternate_ = std::make_unique<Estimator>(plan.site, instrument_, options);
    }

    for (const auto& c : connections_) disconnect(c);
    connections_.clear();
    connections_ << connect(acquisition_, &devices::Acquisition::samplesReceived, this, &SessionController::onSamples);
    connections_ << connect(acquisition_, &devices::Acquisition::errorOccurred, this, &SessionController::onDeviceError);
    connections_ << connect(acquisition_, &devices::Acquisition::disconnected, this, &SessionController::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::errorOccurred, this, &SessionController::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::disconnected, this, &SessionController::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::statusChanged, this, &SessionController::onTurntableStatus);

    setState(SessionState::Preparing);
    // A STOP at rest clears a fault the controller latched in an earlier session (docs/
    // protocol.md); at rest without a fault it changes nothing. A table still coasting down
    // refuses it, and the session fails with that reason instead of starting on a moving table.
    turntable_->stop();
    // The controller stops the table by itself if this program dies or hangs; the driver
    // feeds it while connected.
    if (plan.turntableWatchdog_s > 0) turntable_->setWatchdog(plan.turntableWatchdog_s);
    turntable_->setAcceleration(plan.acceleration_rad_s2);
    acquisition_->startStreaming();
    setState(SessionState::SpinningUp);
    const double rate = plan.direction * plan.tableRate_rad_s;
    turntable_->setRate(rate);
    beginSettling(rate);
    statusPoll_.start();  // a controller fault is only seen in its status
    return {};
}

void SessionController::setState(SessionState s, const QString& detail) {
    if (s == state_ && detail.isEmpty()) return;
    state_ = s;
    emit stateChanged(s, detail);
}

void SessionController::beginSettling(double targetRate) {
    targetRate_ = targetRate;
    settleStart_ = haveClock_ ? clock_s_ : 0.0;
    steadySince_ = -1.0;
    haveWindow_ = false;
}

double SessionController::boardTime(const Sample& s) {
    if (!haveClock_) {
        haveClock_ = true;
        lastTimeUs_ = s.time_us;
        return clock_s_;
    }
    clock_s_ += static_cast<double>(static_cast<quint32>(s.time_us - lastTimeUs_)) * 1e-6;
    lastTimeUs_ = s.time_us;
    return clock_s_;
}

void SessionController::onSamples(const QVector<Sample>& samples) {
    if (isFinal(state_) || state_ == SessionState::Idle || state_ == SessionState::Computing) return;
    const double radPerCount = kTwoPi / static_cast<double>(instrument_.counts_per_turn);
    QVector<Sample> recordedNow;
    QString unsettled;
    for (const Sample& s : samples) {
        const double t = boardTime(s);
        if ((state_ == SessionState::SpinningUp || state_ == SessionState::Settling || state_ == SessionState::Reversing) &&
            plan_.settleTimeout_s > 0 && t - settleStart_ > plan_.settleTimeout_s) {
            unsettled = QStringLiteral("the table did not settle at %1 deg/s within %2 s (check the drive and its load)")
                            .arg(targetRate_ * kRadToDeg, 0, 'f', 2)
                            .arg(plan_.settleTimeout_s, 0, 'f', 0);
            break;
        }
        if (!haveEncoder_) {
            haveEncoder_ = true;
            encoderCount_ = static_cast<qint32>(s.encoder_count);
        } else {
            encoderCount_ += static_cast<qint32>(s.encoder_count - lastEncoder_);
        }
        lastEncoder_ = s.encoder_count;

        // The encoder rate over short windows of board time: the settling test, and the
        // rate stability while acquiring.
        if (!haveWindow_) {
            haveWindow_ = true;
            windowStart_ = t;
            windowStartCount_ = encoderCount_;
        } else if (t - windowStart_ >= kRateWindow_s) {
            const double rate = static_cast<double>(encoderCount_ - windowStartCount_) * radPerCount / (t - windowStart_);
            const double deviation = std::abs(rate - targetRate_) / std::abs(targetRate_);
            windowStart_ = t;
            windowStartCount_ = encoderCount_;
            if (state_ == SessionState::SpinningUp || state_ == SessionState::Settling || state_ == SessionState::Reversing) {
                if (state_ == SessionState::SpinningUp && rate * targetRate_ > 0 && deviation < 0.1)
                    setState(SessionState::Settling);
                if (deviation <= plan_.settleTolerance) {
                    if (steadySince_ < 0) steadySince_ = t;
                    if (t - steadySince_ >= plan_.settleTime_s) {
                        segmentStart_ = t;
                        nextLive_ = t + kLiveEvery_s;
                        epochs_ = std::make_unique<EpochBuilder>(instrument_.counts_per_turn);
                        guard_->reset();
                        setState(SessionState::Acquiring, segment_ == 0 ? QString() : QStringLiteral("second direction"));
                    }
                } else {
                    steadySince_ = -1.0;
                }
            } else if (state_ == SessionState::Acquiring) {
                rateDev2_ += deviation * deviation;
                ++rateDevN_;
            }
        }
        if (state_ != SessionState::Acquiring) continue;

        // Acquiring: record, estimate, and watch the clock.
        if (keepRecorded_) recorded_.push_back(s);
        ++recordedCount_;
        recordedNow.push_back(s);
        Epoch e;
        const bool segmentStart = epochs_->stats().samples == 0;
        if (epochs_->push(s, e)) {
            // A new direction is a new stream: no increment spans the reversal.
            e.restart = segmentStart && segment_ > 0;
            // One corrupt (CRC-valid) frame must not reach the fit: it becomes a gap.
            guard_->check(e);
            estimator_->add(e);
            harmonics_->add(std::span<const Epoch>(&e, 1));
            if (alternate_) alternate_->add(e);
        }
        const double acquired = acquiredBefore_ + (t - segmentStart_);
        const double segmentLength = plan_.reversal ? plan_.duration_s / 2 : plan_.duration_s;
        if (t >= nextLive_) {
            nextLive_ = t + kLiveEvery_s;
            const FindResult live = estimator_->result();
            emit progress(acquired, std::max(0.0, plan_.duration_s - acquired));
            if (live.valid) {
                emit liveEstimate(live);
                if (plan_.targetSigma_rad > 0 && live.turns >= 1.0 && live.sigma_rad <= plan_.targetSigma_rad &&
                    (!plan_.reversal || segment_ == 1)) {
                    outcome_.acquired_s = acquired;
                    finishAcquisition();
                    break;
                }
            }
        }
        if (t - segmentStart_ >= segmentLength) {
            outcome_.acquired_s = acquired;
            if (plan_.reversal && segment_ == 0) {
                segment_ = 1;
                acquiredBefore_ = acquired;
                setState(SessionState::Reversing);
                const double rate = -plan_.direction * plan_.tableRate_rad_s;
                turntable_->setRate(rate);
                beginSettling(rate);
            } else {
                finishAcquisition();
                break;
            }
        }
    }
    if (!recordedNow.isEmpty()) emit samplesRecorded(recordedNow);
    if (!unsettled.isEmpty()) fail(unsettled);
}

void SessionController::finishAcquisition() {
    outcome_.samples = recordedCount_;
    spinDown(SessionState::Done, {});
}

void SessionController::spinDown(SessionState finalState, const QString& reason) {
    finalState_ = finalState;
    outcome_.reason = reason;
    setState(SessionState::SpinningDown, reason);
    statusPoll_.stop();  // the stopper polls now
    if (acquisition_->isConnected()) acquisition_->stopStreaming();  // also a START not yet acknowledged
    stopper_.begin();
}

void SessionController::onTurntableStatus(const devices::TurntableStatus& status) {
    if (status.state == devices::TurntableStatus::State::Fault && state_ != SessionState::SpinningDown &&
        !isFinal(state_) && state_ != SessionState::Idle) {
        fail(QStringLiteral("turntable fault (status bits %1)").arg(status.faults, 0, 16));
    }
}

void SessionController::onStopped(bool atRest, const QString& problem) {
    if (state_ != SessionState::SpinningDown) return;
    outcome_.tableAtRest = atRest;
    if (!atRest) {
        outcome_.reason = TableStopper::withNotAtRest(outcome_.reason, problem);
        // A session whose table may still turn did not end well, whatever the data say.
        if (finalState_ == SessionState::Done) finalState_ = SessionState::Failed;
    }
    compute();
}

void SessionController::compute() {
    setState(SessionState::Computing);
    outcome_.samples = recordedCount_;
    if (epochs_) outcome_.link = epochs_->stats();
    if (guard_) outcome_.link.implausible = guard_->refused();
    if (harmonics_) outcome_.harmonics = harmonics_->result();
    if (rateDevN_ > 0) outcome_.rateStability = std::sqrt(rateDev2_ / static_cast<double>(rateDevN_));
    if (estimator_) outcome_.result = estimator_->result();
    if (alternate_) outcome_.alternate = alternate_->result();
    SessionState final = finalState_;
    outcome_.quality = judgeQuality(outcome_.result, plan_.site, instrument_, plan_.quality);
    if (outcome_.result.valid && !outcome_.quality.valid) {
        outcome_.rejected = outcome_.result;
        applyVerdict(outcome_.result, outcome_.quality);
        // The other estimate (with or without compensation) shares the data: never show it
        // as the trustworthy one.
        if (outcome_.alternate) applyVerdict(*outcome_.alternate, outcome_.quality);
    }
    if (final == SessionState::Done && !outcome_.result.valid) {
        final = SessionState::Failed;
        outcome_.reason = QStringLiteral("no azimuth: %1").arg(QString::fromStdString(outcome_.result.problem));
    }
    outcome_.state = final;
    statusPoll_.stop();
    for (const auto& c : connections_) disconnect(c);
    connections_.clear();
    setState(final, outcome_.reason);
    emit finished(outcome_);
}

void SessionController::abort() {
    if (state_ == SessionState::Idle || isFinal(state_) || state_ == SessionState::Computing) return;
    if (state_ == SessionState::SpinningDown) {
        finalState_ = SessionState::Aborted;
        outcome_.reason = QStringLiteral("aborted by the operator");
        return;
    }
    spinDown(SessionState::Aborted, QStringLiteral("aborted by the operator"));
}

void SessionController::onDeviceError(const QString& message) {
    if (state_ == SessionState::Idle || isFinal(state_) || state_ == SessionState::Computing) return;
    // While spinning down the data are complete and the stopper deals with the turntable.
    if (state_ == SessionState::SpinningDown) return;
    fail(message);
}

void SessionController::fail(const QString& reason) {
    // The session ends, but only once the table is at rest (or known not to be): the devices
    // may be gone, and the stopper says so instead of waiting.
    emit errorOccurred(reason);
    spinDown(SessionState::Failed, reason);
}

}  // namespace nf::session
