// The session controller: runs one north-finding session on the devices as an explicit state
// machine (Idle, Preparing, SpinningUp, Settling, Acquiring, Reversing, SpinningDown,
// Computing, Done, Failed, Aborted). Durations and the settling test use the board's own time
// (its sequence counter and clock), so a session runs the same in real time and in
// accelerated simulation. Abort and device faults stop the table and keep what was acquired.
#pragma once

#include <QObject>
#include <QTimer>
#include <QVector>

#include <memory>
#include <optional>

#include "app/session/session_plan.h"
#include "app/session/table_run.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/increment_guard.h"
#include "core/turntable_harmonics.h"
#include "devices/acquisition.h"
#include "devices/turntable.h"

namespace nf::session {

enum class SessionState {
    Idle,
    Preparing,
    SpinningUp,
    Settling,
    Acquiring,
    Reversing,
    SpinningDown,
    Computing,
    Done,
    Failed,
    Aborted
};
QString stateName(SessionState state);
bool isFinal(SessionState state);

struct SessionOutcome {
    SessionState state = SessionState::Idle;
    QString reason;            ///< why it failed or was aborted
    FindResult result;         ///< the chosen one: compensated if the plan asks for it
    bool compensated = false;  ///< `result` is compensated
    /// With a calibration loaded, the other one (uncompensated when `result` is compensated,
    /// and vice versa), as the paper's Table 1 shows both.
    std::optional<FindResult> alternate;
    Instrument instrument;  ///< as used (board configuration merged in)
    quint64 samples = 0;    ///< samples recorded
    LinkGapStats link;
    double acquired_s = 0.0;
    double rateStability = 0.0;  ///< rms relative rate deviation while acquiring
    QualityVerdict quality;      ///< the quality gate's verdict on the estimate
    /// The estimate the quality gate refused (its figures, for the lights); `result` is then
    /// invalid and `reason` says why.
    std::optional<FindResult> rejected;
    /// Encoder harmonics k >= 2 in the residuals of `result`'s data: an uncalibrated turntable.
    TurntableHarmonicsVerdict harmonics;
    /// The controller reported the table at rest after the final STOP. When false, `reason`
    /// says loudly that it could not be confirmed (TableStopper::notAtRestText).
    bool tableAtRest = false;
};

class SessionController : public QObject {
    Q_OBJECT
public:
    /// The devices must outlive the controller; they should be connected before start().
    SessionController(devices::Turntable* turntable, devices::Acquisition* acquisition, const Instrument& instrument,
                      QObject* parent = nullptr);
    ~SessionController() override;

    /// Start a session; "" or why it cannot start (a bad plan, devices not connected, busy).
    [[nodiscard]] QString start(const SessionPlan& plan);
    /// Stop the table and end the session as Aborted, keeping what was acquired.
    void abort();

    SessionState state() const { return state_; }
    const SessionOutcome& outcome() const { return outcome_; }
    /// Every sample recorded so far (acquisition data, in board order), for archiving.
    const std::vector<Sample>& recorded() const { return recorded_; }
    /// Keep every recorded sample in memory (the default). A caller that archives the
    /// samples as they arrive (samplesRecorded) turns it off, so that memory stays bounded
    /// however long the session; recorded() then stays empty.
    void setKeepRecorded(bool keep) { keepRecorded_ = keep; }

signals:
    void stateChanged(nf::session::SessionState state, const QString& detail);
    /// Board time acquired and still to go, s.
    void progress(double acquired_s, double remaining_s);
    void liveEstimate(const nf::FindResult& result);
    /// Samples as they are recorded (the archive writes them as they arrive).
    void samplesRecorded(const QVector<nf::Sample>& samples);
    void finished(const nf::session::SessionOutcome& outcome);
    /// A device fault or refusal that ends the session (it then finishes as Failed).
    void errorOccurred(const QString& message);

private:
    void setState(SessionState s, const QString& detail = {});
    void onSamples(const QVector<Sample>& samples);
    void onSpinningDown(RunEnd end, const QString& reason);
    void onEnded(RunEnd end, const QString& reason, bool atRest);
    void finishAcquisition();
    void compute(RunEnd end);

    devices::Turntable* turntable_;
    devices::Acquisition* acquisition_;
    Instrument instrument_;
    SessionPlan plan_;
    SessionState state_ = SessionState::Idle;
    SessionOutcome outcome_;
    std::unique_ptr<Estimator> estimator_, alternate_;
    std::unique_ptr<EpochBuilder> epochs_;
    std::unique_ptr<IncrementGuard> guard_;  // spans both directions: counts every refusal
    std::unique_ptr<TurntableHarmonicsTest> harmonics_;
    std::vector<Sample> recorded_;
    quint64 recordedCount_ = 0;
    bool keepRecorded_ = true;
    TableRun run_;
    // Acquisition.
    double segmentStart_ = 0.0, acquiredBefore_ = 0.0, nextLive_ = 0.0;
    int segment_ = 0;
    double rateDev2_ = 0.0;
    quint64 rateDevN_ = 0;
};

}  // namespace nf::session

Q_DECLARE_METATYPE(nf::session::SessionOutcome)
