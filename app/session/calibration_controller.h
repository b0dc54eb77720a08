// The in-situ calibration procedure on the devices (docs/calibration.md, "Procedure"): spin up,
// settle, N whole turns in the first direction, reverse, settle, N whole turns in the other,
// spin down, fit. Whole turns are counted on the encoder; durations and settling use the
// board's own clock, so the procedure runs the same in real time and in accelerated
// simulation. Abort and device faults stop the table and end it cleanly, keeping the data.
#pragma once

#include <QObject>
#include <QTimer>
#include <QVector>

#include <memory>
#include <numbers>
#include <vector>

#include "app/session/table_stopper.h"
#include "core/calibration_fit.h"
#include "core/epoch_builder.h"
#include "devices/acquisition.h"
#include "devices/turntable.h"

namespace nf::session {

enum class CalibrationState { Idle, Preparing, SpinningUp, Settling, Acquiring, Reversing, SpinningDown, Fitting, Done, Failed, Aborted };
QString stateName(CalibrationState state);
bool isFinal(CalibrationState state);

struct CalibrationPlan {
    Site site;
    double tableRate_rad_s = 10.0 * std::numbers::pi / 180.0;
    double acceleration_rad_s2 = 20.0 * std::numbers::pi / 180.0;
    int turns = 10;                  ///< whole turns in each direction
    int firstDirection = +1;         ///< +1: encoder-increasing (CW) first
    CalibrationFitOptions fit;       ///< order, minimum turns, bias warning
    double settleTolerance = 0.005;  ///< |measured - commanded| / commanded that counts as steady
    double settleTime_s = 2.0;
    /// The turntable controller's watchdog, s (see SessionPlan); 0: off.
    double turntableWatchdog_s = 3.0;
};

/// "" or what is wrong with the plan, naming the field.
QString validate(const CalibrationPlan& plan);

struct CalibrationOutcome {
    CalibrationState state = CalibrationState::Idle;
    QString reason;                  ///< why it failed or was aborted
    CalibrationFit fit;              ///< valid only when state is Done
    Instrument instrument;           ///< as used (board configuration merged in)
    double turnsDone[2] = {0, 0};    ///< [0]: first direction, [1]: second
    quint64 samples[2] = {0, 0};
    LinkGapStats link[2];
    /// The controller reported the table at rest after the final STOP (see SessionOutcome).
    bool tableAtRest = false;
};

class CalibrationController : public QObject {
    Q_OBJECT
public:
    /// The devices must outlive the controller and be connected before start().
    CalibrationController(devices::Turntable* turntable, devices::Acquisition* acquisition, const Instrument& instrument,
                          QObject* parent = nullptr);
    ~CalibrationController() override;

    /// "" or why it cannot start (a bad plan, devices not connected, already running).
    QString start(const CalibrationPlan& plan);
    /// Stop the table; the procedure ends as Aborted with what was recorded.
    void abort();

    CalibrationState state() const { return state_; }
    const CalibrationOutcome& outcome() const { return outcome_; }
    /// The samples of each run (index 0: the first direction), for archiving and re-fitting.
    const std::vector<Sample>& recorded(int run) const { return recorded_[run == 0 ? 0 : 1]; }
    /// The accumulated data (re-fit with another order without measuring again).
    const CalibrationAccumulator* data() const { return data_.get(); }

signals:
    void stateChanged(nf::session::CalibrationState state, const QString& detail);
    /// A run starts recording: run 0 or 1, direction +1 / -1 (the archive opens a session).
    void runStarted(int run, int direction);
    /// Whole-turn progress of the current run.
    void progress(int run, double turnsDone, double turnsPlanned);
    void samplesRecorded(int run, const QVector<nf::Sample>& samples);
    void finished(const nf::session::CalibrationOutcome& outcome);
    void errorOccurred(const QString& message);

private:
    void setState(CalibrationState s, const QString& detail = {});
    void onSamples(const QVector<Sample>& samples);
    void onDeviceError(const QString& message);
    void onTurntableStatus(const devices::TurntableStatus& status);
    void onStopped(bool atRest, const QString& problem);
    void beginSettling(double rate);
    void beginRun();
    void spinDown(CalibrationState finalState, const QString& reason);
    void fail(const QString& reason);
    void finish();

    devices::Turntable* turntable_;
    devices::Acquisition* acquisition_;
    Instrument instrument_;
    CalibrationPlan plan_;
    CalibrationState state_ = CalibrationState::Idle;
    CalibrationState finalState_ = CalibrationState::Done;
    CalibrationOutcome outcome_;
    std::unique_ptr<CalibrationAccumulator> data_;
    std::unique_ptr<EpochBuilder> epochs_;
    std::vector<Sample> recorded_[2];
    QTimer statusPoll_;
    TableStopper stopper_;
    QList<QMetaObject::Connection> connections_;
    int run_ = 0;
    double targetRate_ = 0.0;
    // Board clock and encoder (unwrapped counts).
    bool haveClock_ = false, haveEncoder_ = false, haveWindow_ = false;
    quint32 lastTimeUs_ = 0, lastEncoder_ = 0;
    double clock_s_ = 0.0, windowStart_ = 0.0, steadySince_ = -1.0, lastProgress_ = 0.0;
    qint64 encoderCount_ = 0, windowStartCount_ = 0, runStartCount_ = 0;
};

}  // namespace nf::session

Q_DECLARE_METATYPE(nf::session::CalibrationOutcome)
