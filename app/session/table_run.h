// One table run on the devices, whatever it is for (a north-finding session, a calibration):
// spin up, settle at the commanded rate (with a timeout), change rate (the reversal), spin
// down through the TableStopper, and end as Done, Failed or Aborted. The board clock and the
// unwrapped encoder come from an EpochBuilder over the whole run, so a frame it refuses
// (repeated or backward sequence or time) moves neither the clock nor the settling test.
// Device faults and the controller's fault status end the run as Failed; an abort as Aborted;
// a table that cannot be confirmed at rest turns Done into Failed and says so in the reason.
#pragma once

#include <QObject>
#include <QTimer>
#include <QVector>

#include <cstdint>
#include <memory>
#include <optional>

#include "app/session/table_run_settings.h"
#include "app/session/table_stopper.h"
#include "core/epoch_builder.h"
#include "core/params.h"
#include "devices/acquisition.h"
#include "devices/turntable.h"

namespace nf::session {

enum class RunEnd { Done, Failed, Aborted };

class TableRun : public QObject {
    Q_OBJECT
public:
    /// What one frame did to the run.
    struct Step {
        double t = 0.0;                         ///< board time since the run's first frame, s
        std::int64_t encoder = 0;               ///< unwrapped encoder count
        bool accepted = false;                  ///< false: the EpochBuilder refused the frame (t and encoder unchanged)
        bool nearRate = false;                  ///< a rate window within 10 % of the commanded rate, same sign
        bool settled = false;                   ///< the table has just become steady
        bool unsettled = false;                 ///< the settle timeout has passed (unsettledReason())
        std::optional<double> steadyDeviation;  ///< a rate window closed while steady: |rate - target| / target
    };

    /// The devices must outlive the run.
    TableRun(devices::Turntable* turntable, devices::Acquisition* acquisition, QObject* parent = nullptr);
    ~TableRun() override;

    /// Take the devices (connected), command the first rate and start streaming. `stopFirst`:
    /// STOP before spinning up, which clears a fault latched in an earlier run (docs/protocol.md).
    void start(const TableRunSettings& settings, std::int64_t countsPerTurn, double rate, bool stopFirst);
    /// Command a new rate (the reversal) and settle on it again.
    void settleAt(double rate);
    /// Feed one frame of samplesArrived(), in order.
    Step step(const Sample& sample);
    /// Why the table did not settle in time (after a Step with `unsettled`).
    QString unsettledReason() const;

    /// Spin down and end Done.
    void finish();
    /// Spin down and end Failed with `reason` (errorOccurred(reason) first).
    void fail(const QString& reason);
    /// Spin down and end Aborted ("aborted by the operator"); while already spinning down,
    /// the end becomes Aborted.
    void abort();

    /// Started and not yet ended.
    bool active() const { return phase_ != Phase::Idle; }
    bool steady() const { return phase_ == Phase::Steady; }
    double time() const { return clock_s_; }
    std::int64_t encoderCount() const { return clock_ ? clock_->encoderCount() : 0; }

    static QString abortReason();

signals:
    /// Samples from the board while the table turns (not after the spin-down began).
    void samplesArrived(const QVector<nf::Sample>& samples);
    /// A fault ends the run; spinningDown() follows.
    void errorOccurred(const QString& message);
    void spinningDown(nf::session::RunEnd end, const QString& reason);
    /// The table is at rest (or known not to be: `atRest` false, `reason` says it loudly);
    /// the devices are released.
    void ended(nf::session::RunEnd end, const QString& reason, bool atRest);

private:
    enum class Phase { Idle, Moving, Steady, SpinningDown };
    void spinDown(RunEnd end, const QString& reason);
    void onSamples(const QVector<Sample>& samples);
    void onDeviceError(const QString& message);
    void onTurntableStatus(const devices::TurntableStatus& status);
    void onStopped(bool atRest, const QString& problem);
    void release();

    devices::Turntable* turntable_;
    devices::Acquisition* acquisition_;
    TableRunSettings settings_;
    Phase phase_ = Phase::Idle;
    RunEnd end_ = RunEnd::Done;
    QString reason_;
    QTimer statusPoll_;
    TableStopper stopper_;
    QList<QMetaObject::Connection> connections_;
    std::unique_ptr<EpochBuilder> clock_;  // spans the whole run: board time and encoder
    double radPerCount_ = 0.0;
    double t0_ = 0.0, clock_s_ = 0.0;
    // Settling: the encoder rate over short windows of board time.
    double targetRate_ = 0.0, settleStart_ = 0.0, steadySince_ = -1.0, windowStart_ = 0.0;
    std::int64_t windowStartCount_ = 0;
    bool haveWindow_ = false;
};

QString runEndName(RunEnd end);

/// "" or why a run cannot start on these devices (one of them not connected).
[[nodiscard]] QString devicesReady(const devices::Turntable& turntable, const devices::Acquisition& acquisition);
/// The instrument as used: the profile, with the board's own configuration (counts per turn,
/// scale factor, sample rate) where the board reports it; the board knows it better.
Instrument withBoardConfiguration(Instrument profile, const devices::BoardInfo& board);

}  // namespace nf::session
