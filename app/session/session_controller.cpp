#include "app/session/session_controller.h"

#include <cmath>

#include "app/session/logging.h"
#include "core/constants.h"

namespace nf::session {
namespace {

constexpr double kLiveEvery_s = 1.0;  // live estimate cadence, board time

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
    if (p.direction != 1 && p.direction != -1) return QStringLiteral("direction: +1 or -1");
    if (p.compensation && p.calibration.empty()) return QStringLiteral("compensation: no calibration is loaded");
    if (!(p.sigmaTarget_rad >= 0)) return QStringLiteral("target sigma: must be >= 0");
    return validate(static_cast<const TableRunSettings&>(p));
}

SessionController::SessionController(devices::Turntable* turntable, devices::Acquisition* acquisition,
                                     const Instrument& instrument, QObject* parent)
    : QObject(parent),
      turntable_(turntable),
      acquisition_(acquisition),
      instrument_(instrument),
      run_(turntable, acquisition) {
    connect(&run_, &TableRun::samplesArrived, this, &SessionController::onSamples);
    connect(&run_, &TableRun::errorOccurred, this, &SessionController::errorOccurred);
    connect(&run_, &TableRun::spinningDown, this, &SessionController::onSpinningDown);
    connect(&run_, &TableRun::ended, this, &SessionController::onEnded);
}

SessionController::~SessionController() = default;

QString SessionController::start(const SessionPlan& plan) {
    if (state_ != SessionState::Idle && !isFinal(state_)) return QStringLiteral("a session is already running");
    if (QString e = validate(plan); !e.isEmpty()) return e;
    if (QString e = devicesReady(*turntable_, *acquisition_); !e.isEmpty()) return e;

    plan_ = plan;
    outcome_ = SessionOutcome();
    recorded_.clear();
    recordedCount_ = 0;
    segment_ = 0;
    acquiredBefore_ = 0.0;
    rateDev2_ = 0.0;
    rateDevN_ = 0;
    epochs_.reset();

    instrument_ = withBoardConfiguration(instrument_, acquisition_->info());
    instrument_.table_rate_rad_s = plan.tableRate_rad_s;
    outcome_.instrument = instrument_;

    EstimatorOptions options;
    options.wholeTurns = plan.wholeTurns;
    options.fallbackArw_rad_sqrt_s = instrument_.arw_rad_sqrt_s;
    if (plan.compensation) options.compensation = plan.calibration;
    estimator_ = std::make_unique<Estimator>(plan.site, instrument_, options);
    guard_ = std::make_unique<IncrementGuard>(instrument_);
    harmonics_ = std::make_unique<TurntableHarmonicsTest>(instrument_, plan.site,
                                                          plan.compensation ? plan.calibration : HarmonicSeries());
    outcome_.compensated = plan.compensation;
    alternate_.reset();
    if (!plan.calibration.empty()) {
        options.compensation = plan.compensation ? HarmonicSeries() : plan.calibration;
        alternate_ = std::make_unique<Estimator>(plan.site, instrument_, options);
    }

    qCDebug(lcSession) << "session: start," << plan.duration_s << "s"
                       << (plan.reversal ? "with reversal" : "one direction") << "at"
                       << plan.direction * plan.tableRate_rad_s * kRadToDeg << "deg/s"
                       << (plan.compensation ? "compensated" : "");
    setState(SessionState::Preparing);
    setState(SessionState::SpinningUp);
    // A STOP at rest first clears a fault the controller latched in an earlier session.
    run_.start(plan, instrument_.counts_per_turn, plan.direction * plan.tableRate_rad_s, /*stopFirst=*/true);
    return {};
}

void SessionController::setState(SessionState s, const QString& detail) {
    if (s == state_ && detail.isEmpty()) return;
    state_ = s;
    qCDebug(lcSession) << "session state" << stateName(s) << detail;
    emit stateChanged(s, detail);
}

void SessionController::onSamples(const QVector<Sample>& samples) {
    if (state_ == SessionState::SpinningDown || state_ == SessionState::Computing || state_ == SessionState::Idle ||
        isFinal(state_))
        return;
    QVector<Sample> recordedNow;
    QString unsettled;
    for (const Sample& s : samples) {
        const TableRun::Step step = run_.step(s);
        const double t = step.t;
        if (step.unsettled) {
            unsettled = run_.unsettledReason();
            break;
        }
        if (step.nearRate && state_ == SessionState::SpinningUp) setState(SessionState::Settling);
        if (step.settled) {
            segmentStart_ = t;
            nextLive_ = t + kLiveEvery_s;
            epochs_ = std::make_unique<EpochBuilder>(instrument_.counts_per_turn);
            guard_->reset();
            setState(SessionState::Acquiring, segment_ == 0 ? QString() : QStringLiteral("second direction"));
        } else if (step.steadyDeviation && state_ == SessionState::Acquiring) {
            rateDev2_ += *step.steadyDeviation * *step.steadyDeviation;
            ++rateDevN_;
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
                if (plan_.sigmaTarget_rad > 0 && live.turns >= 1.0 && live.sigma_rad <= plan_.sigmaTarget_rad &&
                    (!plan_.reversal || segment_ == 1)) {
                    qCDebug(lcSession) << "session: target sigma reached after" << acquired << "s";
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
                run_.settleAt(-plan_.direction * plan_.tableRate_rad_s);
            } else {
                finishAcquisition();
                break;
            }
        }
    }
    if (!recordedNow.isEmpty()) emit samplesRecorded(recordedNow);
    if (!unsettled.isEmpty()) run_.fail(unsettled);
}

void SessionController::finishAcquisition() {
    outcome_.samples = recordedCount_;
    run_.finish();
}

void SessionController::onSpinningDown(RunEnd, const QString& reason) {
    outcome_.reason = reason;
    setState(SessionState::SpinningDown, reason);
}

void SessionController::onEnded(RunEnd end, const QString& reason, bool atRest) {
    outcome_.tableAtRest = atRest;
    outcome_.reason = reason;
    compute(end);
}

void SessionController::compute(RunEnd end) {
    setState(SessionState::Computing);
    outcome_.samples = recordedCount_;
    if (epochs_) outcome_.link = epochs_->stats();
    if (guard_) outcome_.link.implausible = guard_->refused();
    if (harmonics_) outcome_.harmonics = harmonics_->result();
    if (rateDevN_ > 0) outcome_.rateStability = std::sqrt(rateDev2_ / static_cast<double>(rateDevN_));
    if (estimator_) outcome_.result = estimator_->result();
    if (alternate_) outcome_.alternate = alternate_->result();
    SessionState final = end == RunEnd::Done      ? SessionState::Done
                         : end == RunEnd::Aborted ? SessionState::Aborted
                                                  : SessionState::Failed;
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
    if (final != SessionState::Done) qCDebug(lcSession) << "session" << stateName(final) << outcome_.reason;
    setState(final, outcome_.reason);
    emit finished(outcome_);
}

void SessionController::abort() {
    if (state_ == SessionState::Idle || isFinal(state_) || state_ == SessionState::Computing) return;
    run_.abort();
    if (state_ == SessionState::SpinningDown) outcome_.reason = TableRun::abortReason();
}

}  // namespace nf::session
