#include "app/session/calibration_controller.h"

#include <cmath>

#include "core/constants.h"

namespace nf::session {
namespace {

constexpr double kRateWindow_s = 0.2;    // board time over which the encoder rate is measured
constexpr double kProgressEvery_s = 1.0;
constexpr int kStatusPollMs = 200;

}  // namespace

QString stateName(CalibrationState s) {
    switch (s) {
    case CalibrationState::Idle: return QStringLiteral("Idle");
    case CalibrationState::Preparing: return QStringLiteral("Preparing");
    case CalibrationState::SpinningUp: return QStringLiteral("SpinningUp");
    case CalibrationState::Settling: return QStringLiteral("Settling");
    case CalibrationState::Acquiring: return QStringLiteral("Acquiring");
    case CalibrationState::Reversing: return QStringLiteral("Reversing");
    case CalibrationState::SpinningDown: return QStringLiteral("SpinningDown");
    case CalibrationState::Fitting: return QStringLiteral("Fitting");
    case CalibrationState::Done: return QStringLiteral("Done");
    case CalibrationState::Failed: return QStringLiteral("Failed");
    case CalibrationState::Aborted: return QStringLiteral("Aborted");
    }
    return QStringLiteral("Idle");
}

bool isFinal(CalibrationState s) {
    return s == CalibrationState::Done || s == CalibrationState::Failed || s == CalibrationState::Aborted;
}

QString validate(const CalibrationPlan& p) {
    if (std::string e = nf::validate(p.site); !e.empty()) return QString::fromStdString(e);
    if (!(p.tableRate_rad_s > 0.01 * kDegToRad && p.tableRate_rad_s <= 60.0 * kDegToRad))
        return QStringLiteral("table rate: must be in (0.01, 60] deg/s");
    if (!(p.acceleration_rad_s2 > 0)) return QStringLiteral("acceleration: must be positive");
    if (p.turns < 1 || p.turns > 100000) return QStringLiteral("turns: must be a whole number from 1 to 100000 per direction");
    if (p.turns < p.fit.minTurns)
        return QStringLiteral("turns: %1 per direction is fewer than the fit needs (%2)").arg(p.turns).arg(p.fit.minTurns);
    if (p.firstDirection != 1 && p.firstDirection != -1) return QStringLiteral("first direction: +1 or -1");
    if (p.fit.order < 1 || p.fit.order > 64) return QStringLiteral("order: must be from 1 to 64");
    if (!(p.settleTolerance > 0 && p.settleTolerance < 0.5)) return QStringLiteral("settle tolerance: (0, 0.5)");
    if (!(p.settleTime_s >= 0)) return QStringLiteral("settle time: must be >= 0");
    if (!(p.turntableWatchdog_s == 0 || (p.turntableWatchdog_s >= 0.5 && p.turntableWatchdog_s <= 3600)))
        return QStringLiteral("turntable watchdog: 0 (off) or 0.5 to 3600 s");
    return {};
}

CalibrationController::CalibrationController(devices::Turntable* turntable, devices::Acquisition* acquisition,
                                             const Instrument& instrument, QObject* parent)
    : QObject(parent), turntable_(turntable), acquisition_(acquisition), instrument_(instrument), stopper_(turntable) {
    statusPoll_.setInterval(kStatusPollMs);
    connect(&statusPoll_, &QTimer::timeout, this, [this] { turntable_->queryStatus(); });
    connect(&stopper_, &TableStopper::finished, this, &CalibrationController::onStopped);
}

CalibrationController::~CalibrationController() {
    for (const auto& c : connections_) disconnect(c);
}

QString CalibrationController::start(const CalibrationPlan& plan) {
    if (state_ != CalibrationState::Idle && !isFinal(state_)) return QStringLiteral("a calibration is already running");
    if (QString e = validate(plan); !e.isEmpty()) return e;
    if (!turntable_->isConnected()) return QStringLiteral("the turntable is not connected");
    if (!acquisition_->isConnected()) return QStringLiteral("the acquisition board is not connected");

    plan_ = plan;
    outcome_ = CalibrationOutcome();
    for (auto& r : recorded_) r.clear();
    haveClock_ = haveEncoder_ = haveWindow_ = false;
    clock_s_ = 0.0;
    run_ = 0;
    const devices::BoardInfo board = acquisition_->info();
    if (board.countsPerTurn > 0) instrument_.counts_per_turn = board.countsPerTurn;
    if (board.scaleFactor_rad > 0) instrument_.scale_factor_rad = board.scaleFactor_rad;
    if (board.sampleRate_hz > 0) instrument_.sample_rate_hz = board.sampleRate_hz;
    instrument_.table_rate_rad_s = plan.tableRate_rad_s;
    outcome_.instrument = instrument_;
    data_ = std::make_unique<CalibrationAccumulator>(plan.site, instrument_);

    for (const auto& c : connections_) disconnect(c);
    connections_.clear();
    connections_ << connect(acquisition_, &devices::Acquisition::samplesReceived, this, &CalibrationController::onSamples);
    connections_ << connect(acquisition_, &devices::Acquisition::errorOccurred, this, &CalibrationController::onDeviceError);
    connections_ << connect(acquisition_, &devices::Acquisition::disconnected, this, &CalibrationController::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::errorOccurred, this, &CalibrationController::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::disconnected, this, &CalibrationController::onDeviceError);
    connections_ << connect(turntable_, &devices::Turntable::statusChanged, this, &CalibrationController::onTurntableStatus);

    setState(CalibrationState::Preparing);
    // The controller stops the table by itself if this program dies or hangs.
    if (plan.turntableWatchdog_s > 0) turntable_->setWatchdog(plan.turntableWatchdog_s);
    turntable_->setAcceleration(plan.acceleration_rad_s2);
    acquisition_->startStreaming();
    setState(CalibrationState::SpinningUp);
    const double rate = plan.firstDirection * plan.tableRate_rad_s;
    turntable_->setRate(rate);
    beginSettling(rate);
    statusPoll_.start();  // a controller fault is only seen in its status
    return {};
}

void CalibrationController::setState(CalibrationState s, const QString& detail) {
    if (s == state_ && detail.isEmpty()) return;
    state_ = s;
    emit stateChanged(s, detail);
}

void CalibrationController::beginSettling(double rate) {
    targetRate_ = rate;
    steadySince_ = -1.0;
    haveWindow_ = false;
}

void CalibrationController::beginRun() {
    runStartCount_ = encoderCount_;
    lastProgress_ = clock_s_;
    epochs_ = std::make_unique<EpochBuilder>(instrument_.counts_per_turn);
    data_->beginRecording();  // no increment spans the reversal
    setState(CalibrationState::Acquiring, run_ == 0 ? QStringLiteral("first direction") : QStringLiteral("second direction"));
    emit runStarted(run_, run_ == 0 ? plan_.firstDirection : -plan_.firstDirection);
}

void CalibrationController::onSamples(const QVector<Sample>& samples) {
    if (state_ == CalibrationState::Idle || isFinal(state_) || state_ == CalibrationState::SpinningDown ||
        state_ == CalibrationState::Fitting)
        return;
    const double radPerCount = kTwoPi / static_cast<double>(instrument_.counts_per_turn);
    const double countsPlanned = static_cast<double>(plan_.turns) * static_cast<double>(instrument_.counts_per_turn);
    QVector<Sample> recordedNow;
    for (const Sample& s : samples) {
        if (!haveClock_) {
            haveClock_ = true;
        } else {
            clock_s_ += static_cast<double>(static_cast<quint32>(s.time_us - lastTimeUs_)) * 1e-6;
        }
        lastTimeUs_ = s.time_us;
        const double t = clock_s_;
        encoderCount_ = haveEncoder_ ? encoderCount_ + static_cast<qint32>(s.encoder_count - lastEncoder_)
                                     : static_cast<qint32>(s.encoder_count);
        haveEncoder_ = true;
        lastEncoder_ = s.encoder_count;

        if (state_ != CalibrationState::Acquiring) {
            // Settling: the encoder rate over short windows of board time.
            if (!haveWindow_) {
                haveWindow_ = true;
                windowStart_ = t;
                windowStartCount_ = encoderCount_;
            } else if (t - windowStart_ >= kRateWindow_s) {
                const double rate = static_cast<double>(encoderCount_ - windowStartCount_) * radPerCount / (t - windowStart_);
                const double deviation = std::abs(rate - targetRate_) / std::abs(targetRate_);
                windowStart_ = t;
                windowStartCount_ = encoderCount_;
                if (state_ == CalibrationState::SpinningUp && rate * targetRate_ > 0 && deviation < 0.1)
                    setState(CalibrationState::Settling);
                if (deviation <= plan_.settleTolerance) {
                    if (steadySince_ < 0) steadySince_ = t;
                    if (t - steadySince_ >= plan_.settleTime_s) beginRun();
                } else {
                    steadySince_ = -1.0;
                }
            }
            if (state_ != CalibrationState::Acquiring) continue;
        }

        recorded_[run_].push_back(s);
        recordedNow.push_back(s);
        ++outcome_.samples[run_];
        Epoch e;
        if (epochs_->push(s, e)) data_->add(e);
        const double done = std::abs(static_cast<double>(encoderCount_ - runStartCount_));
        outcome_.turnsDone[run_] = done / static_cast<double>(instrument_.counts_per_turn);
        if (t - lastProgress_ >= kProgressEvery_s) {
            lastProgress_ = t;
            emit progress(run_, outcome_.turnsDone[run_], plan_.turns);
        }
        if (done >= countsPlanned) {
            emit progress(run_, outcome_.turnsDone[run_], plan_.turns);
            outcome_.link[run_] = epochs_->stats();
            if (!recordedNow.isEmpty()) emit samplesRecorded(run_, recordedNow);
            recordedNow.clear();
            if (run_ == 0) {
                run_ = 1;
                setState(CalibrationState::Reversing);
                const double rate = -plan_.firstDirection * plan_.tableRate_rad_s;
                turntable_->setRate(rate);
                beginSettling(rate);
            } else {
                spinDown(CalibrationState::Done, {});
                return;
            }
        }
    }
    if (!recordedNow.isEmpty()) emit samplesRecorded(run_, recordedNow);
}

void CalibrationController::spinDown(CalibrationState finalState, const QString& reason) {
    finalState_ = finalState;
    outcome_.reason = reason;
    if (epochs_) outcome_.link[run_] = epochs_->stats();
    setState(CalibrationState::SpinningDown, reason);
    statusPoll_.stop();  // the stopper polls now
    if (acquisition_->isConnected()) acquisition_->stopStreaming();  // also a START not yet acknowledged
    stopper_.begin();
}

void CalibrationController::onStopped(bool atRest, const QString& problem) {
    if (state_ != CalibrationState::SpinningDown) return;
    outcome_.tableAtRest = atRest;
    if (!atRest) {
        outcome_.reason = TableStopper::withNotAtRest(outcome_.reason, problem);
        if (finalState_ == CalibrationState::Done) finalState_ = CalibrationState::Failed;
    }
    finish();
}

void CalibrationController::onTurntableStatus(const devices::TurntableStatus& status) {
    if (status.state == devices::TurntableStatus::State::Fault && state_ != CalibrationState::SpinningDown &&
        !isFinal(state_) && state_ != CalibrationState::Idle) {
        fail(QStringLiteral("turntable fault (status bits %1)").arg(status.faults, 0, 16));
        return;
    }
}

void CalibrationController::finish() {
    statusPoll_.stop();
    for (const auto& c : connections_) disconnect(c);
    connections_.clear();
    CalibrationState final = finalState_;
    if (final == CalibrationState::Done) {
        setState(CalibrationState::Fitting);
        outcome_.fit = fitCalibration(*data_, plan_.fit);
        if (!outcome_.fit.valid) {
            final = CalibrationState::Failed;
            outcome_.reason = QStringLiteral("the fit was refused: %1").arg(QString::fromStdString(outcome_.fit.problem));
        }
    }
    outcome_.state = final;
    setState(final, outcome_.reason);
    emit finished(outcome_);
}

void CalibrationController::abort() {
    if (state_ == CalibrationState::Idle || isFinal(state_) || state_ == CalibrationState::Fitting) return;
    if (state_ == CalibrationState::SpinningDown) {
        finalState_ = CalibrationState::Aborted;
        outcome_.reason = QStringLiteral("aborted by the operator");
        return;
    }
    spinDown(CalibrationState::Aborted, QStringLiteral("aborted by the operator"));
}

void CalibrationController::onDeviceError(const QString& message) {
    if (state_ == CalibrationState::Idle || isFinal(state_) || state_ == CalibrationState::Fitting) return;
    // While spinning down the stopper deals with the turntable.
    if (state_ == CalibrationState::SpinningDown) return;
    fail(message);
}

void CalibrationController::fail(const QString& reason) {
    // The procedure ends once the table is at rest, or known not to be (TableStopper).
    if (epochs_) outcome_.link[run_] = epochs_->stats();
    emit errorOccurred(reason);
    spinDown(CalibrationState::Failed, reason);
}

}  // namespace nf::session
