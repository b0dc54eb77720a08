// The in-situ calibration procedure on the devices (docs/calibration.md, "Procedure"): spin up,
// settle, N whole turns in the first direction, reverse, settle, N whole turns in the other,
// spin down, fit. Whole turns are counted on the encoder; durations and settling use the
// board's own clock, so the procedure runs the same in real time and in accelerated
// simulation. Abort and device faults stop the table and end it cleanly, keeping the data.
#pragma once

#include <QObject>
#include <QVector>

#include <memory>
#include <numbers>
#include <vector>

#include "app/session/table_run.h"
#include "core/calibration_fit.h"
#include "core/constants.h"
#include "core/epoch_builder.h"
#include "devices/acquisition.h"
#include "devices/turntable.h"

namespace nf::session {

enum class CalibrationState {
    Idle,
    Preparing,
    SpinningUp,
    Settling,
    Acquiring,
    Reversing,
    SpinningDown,
    Fitting,
    Done,
    Failed,
    Aborted
};
QString stateName(CalibrationState state);
bool isFinal(CalibrationState state);

/// The calibration procedure as the operator set it up; how the table moves is the
/// TableRunSettings (never a settle timeout unless one is set).
struct CalibrationPlan : TableRunSettings {
    Site site;
    double tableRate_rad_s = 10.0 * kDegToRad;
    int turns = 10;             ///< whole turns in each direction
    int firstDirection = +1;    ///< +1: encoder-increasing (CW) first
    CalibrationFitOptions fit;  ///< order, minimum turns, bias warning
};

/// "" or what is wrong with the plan, naming the field.
[[nodiscard]] QString validate(const CalibrationPlan& plan);

struct CalibrationOutcome {
    CalibrationState state = CalibrationState::Idle;
    QString reason;                ///< why it failed or was aborted
    CalibrationFit fit;            ///< valid only when state is Done
    Instrument instrument;         ///< as used (board configuration merged in)
    double turnsDone[2] = {0, 0};  ///< [0]: first direction, [1]: second
    quint64 samples[2] = {0, 0};
    LinkGapStats link[2];
    /// The controller reported the table at rest after the final STOP (see SessionOutcome).
    bool tableAtRest = false;
};

class CalibrationController : public QObject {
    Q_OBJECT
public:
    /// The devices must outlive the controller and be connected before start().
    CalibrationController(devices::Turntable* turntable, devices::Acquisition* acquisition,
                          const Instrument& instrument, QObject* parent = nullptr);
    ~CalibrationController() override;

    /// "" or why it cannot start (a bad plan, devices not connected, already running).
    [[nodiscard]] QString start(const CalibrationPlan& plan);
    /// Stop the table; the procedure ends as Aborted with what was recorded.
    void abort();

    CalibrationState state() const { return state_; }
    const CalibrationOutcome& outcome() const { return outcome_; }
    /// The samples of each run (index 0: the first direction), for archiving and re-fitting.
    const std::vector<Sample>& recorded(int run) const { return recorded_[run == 0 ? 0 : 1]; }
    /// Keep every recorded sample in memory (the default). A caller that archives them as
    /// they arrive (samplesRecorded) turns it off: memory stays bounded, recorded() empty.
    void setKeepRecorded(bool keep) { keepRecorded_ = keep; }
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
    void onSpinningDown(RunEnd end, const QString& reason);
    void onEnded(RunEnd end, const QString& reason, bool atRest);
    void beginRun(double t, qint64 encoder);
    void finish(RunEnd end);

    devices::Turntable* turntable_;
    devices::Acquisition* acquisition_;
    Instrument instrument_;
    CalibrationPlan plan_;
    CalibrationState state_ = CalibrationState::Idle;
    CalibrationOutcome outcome_;
    std::unique_ptr<CalibrationAccumulator> data_;
    std::unique_ptr<EpochBuilder> epochs_;
    std::vector<Sample> recorded_[2];
    bool keepRecorded_ = true;
    TableRun table_;
    int run_ = 0;
    double lastProgress_ = 0.0;
    qint64 runStartCount_ = 0;
};

}  // namespace nf::session

Q_DECLARE_METATYPE(nf::session::CalibrationOutcome)
