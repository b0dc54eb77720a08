#include "app/session/calibration_controller.h"

#include <cmath>

#include "app/session/logging.h"
#include "core/constants.h"

namespace nf::session {
namespace {

constexpr double kProgressEvery_s = 1.0;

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
    if (p.turns < 1 || p.turns > 100000)
        return QStringLiteral("turns: must be a whole number from 1 to 100000 per direction");
    if (p.turns < p.fit.minTurns)
        return QStringLiteral("turns: %1 per direction is fewer than the fit needs (%2)")
            .arg(p.turns)
            .arg(p.fit.minTurns);
    if (p.firstDirection != 1 && p.firstDirection != -1) return QStringLiteral("first direction: +1 or -1");
    if (p.fit.order < 1 || p.fit.order > 64) return QStringLiteral("order: must be from 1 to 64");
    return validate(static_cast<const TableRunSettings&>(p));
}

CalibrationController::CalibrationController(devices::Turntable* turntable, devices::Acquisition* acquisition,
                                             const Instrument& instrument, QObject* parent)
    : QObject(parent),
      turntable_(turntable),
      acquisition_(acquisition),
      instrument_(instrument),
      table_(turntable, acquisition) {
    connect(&table_, &TableRun::samplesArrived, this, &CalibrationController::onSamples);
    connect(&table_, &TableRun::errorOccurred, this, &CalibrationController::errorOccurred);
    connect(&table_, &TableRun::spinningDown, this, &CalibrationController::onSpinningDown);
    connect(&table_, &TableRun::ended, this, &CalibrationController::onEnded);
}

CalibrationController::~CalibrationController() = default;

QString CalibrationController::start(const CalibrationPlan& plan) {
    if (state_ != CalibrationState::Idle && !isFinal(state_)) return QStringLiteral("a calibration is already running");
    if (QString e = validate(plan); !e.isEmpty()) return e;
    if (QString e = devicesReady(*turntable_, *acquisition_); !e.isEmpty()) return e;

    plan_ = plan;
    outcome_ = CalibrationOutcome();
    for (auto& r : recorded_) r.clear();
    run_ = 0;
    epochs_.reset();
    instrument_ = withBoardConfiguration(instrument_, acquisition_->info());
    instrument_.table_rate_rad_s = plan.tableRate_rad_s;
    outcome_.instrument = instrument_;
    data_ = std::make_unique<CalibrationAccumulator>(plan.site, instrument_);

    qCDebug(lcCalibration) << "calibration: start," << plan.turns << "turns each way at"
                           << plan.firstDirection * plan.tableRate_rad_s * kRadToDeg << "deg/s, order"
                           << plan.fit.order;
    setState(CalibrationState::Preparing);
    setState(CalibrationState::SpinningUp);
    table_.start(plan, instrument_.counts_per_turn, plan.firstDirection * plan.tableRate_rad_s, /*stopFirst=*/false);
    return {};
}

void CalibrationController::setState(CalibrationState s, const QString& detail) {
    if (s == state_ && detail.isEmpty()) return;
    state_ = s;
    qCDebug(lcCalibration) << "calibration state" << stateName(s) << detail;
    emit stateChanged(s, detail);
}

void CalibrationController::beginRun(double t, qint64 encoder) {
    runStartCount_ = encoder;
    lastProgress_ = t;
    epochs_ = std::make_unique<EpochBuilder>(instrument_.counts_per_turn);
    data_->beginRecording();  // no increment spans the reversal
    qCDebug(lcCalibration) << "calibration: run" << run_ + 1 << "records from board time" << t << "s";
    setState(CalibrationState::Acquiring,
             run_ == 0 ? QStringLiteral("first direction") : QStringLiteral("second direction"));
    emit runStarted(run_, run_ == 0 ? plan_.firstDirection : -plan_.firstDirection);
}

void CalibrationController::onSamples(const QVector<Sample>& samples) {
    if (state_ == CalibrationState::Idle || isFinal(state_) || state_ == CalibrationState::SpinningDown ||
        state_ == CalibrationState::Fitting)
        return;
    const double countsPlanned = static_cast<double>(plan_.turns) * static_cast<double>(instrument_.counts_per_turn);
    QVector<Sample> recordedNow;
    for (const Sample& s : samples) {
        const TableRun::Step step = table_.step(s);
        const double t = step.t;
        if (state_ != CalibrationState::Acquiring) {
            if (step.nearRate && state_ == CalibrationState::SpinningUp) setState(CalibrationState::Settling);
            if (step.settled) beginRun(t, step.encoder);
            if (state_ != CalibrationState::Acquiring) continue;
        }

        if (keepRecorded_) recorded_[run_].push_back(s);
        recordedNow.push_back(s);
        ++outcome_.samples[run_];
        Epoch e;
        if (epochs_->push(s, e)) data_->add(e);
        const double done = std::abs(static_cast<double>(step.encoder - runStartCount_));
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
                table_.settleAt(-plan_.firstDirection * plan_.tableRate_rad_s);
            } else {
                table_.finish();
                return;
            }
        }
    }
    if (!recordedNow.isEmpty()) emit samplesRecorded(run_, recordedNow);
}

void CalibrationController::onSpinningDown(RunEnd, const QString& reason) {
    outcome_.reason = reason;
    if (epochs_) outcome_.link[run_] = epochs_->stats();
    setState(CalibrationState::SpinningDown, reason);
}

void CalibrationController::onEnded(RunEnd end, const QString& reason, bool atRest) {
    outcome_.tableAtRest = atRest;
    outcome_.reason = reason;
    finish(end);
}

void CalibrationController::finish(RunEnd end) {
    CalibrationState final = end == RunEnd::Done      ? CalibrationState::Done
                             : end == RunEnd::Aborted ? CalibrationState::Aborted
                                                      : CalibrationState::Failed;
    if (final == CalibrationState::Done) {
        setState(CalibrationState::Fitting);
        outcome_.fit = fitCalibration(*data_, plan_.fit);
        if (!outcome_.fit.valid) {
            final = CalibrationState::Failed;
            outcome_.reason =
                QStringLiteral("the fit was refused: %1").arg(QString::fromStdString(outcome_.fit.problem));
        }
    }
    outcome_.state = final;
    if (final != CalibrationState::Done) qCDebug(lcCalibration) << "calibration" << stateName(final) << outcome_.reason;
    setState(final, outcome_.reason);
    emit finished(outcome_);
}

void CalibrationController::abort() {
    if (state_ == CalibrationState::Idle || isFinal(state_) || state_ == CalibrationState::Fitting) return;
    table_.abort();
    if (state_ == CalibrationState::SpinningDown) outcome_.reason = TableRun::abortReason();
}

}  // namespace nf::session
