// The station: the instrument the operator works with (turntable + gyro board, serial or
// simulated), the session running on it and the archive recording it. Everything the main
// window shows comes from here as signals; nothing here knows about widgets, so the whole
// operator workflow is testable without a window.
//
// Samples go to the archive as they arrive (a crash loses at most about a second) and to the
// live signal buffers of the plots; the controller keeps none in memory, so a session of any
// length runs in bounded memory.
#pragma once

#include <QMap>
#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>

#include "app/archive/archive.h"
#include "app/archive/result_from_find.h"
#include "app/presentation/live_signals.h"
#include "app/station/session_recorder.h"
#include "app/session/session_controller.h"
#include "devices/device_factory.h"

namespace nf::devices {
class SimulatedInstrument;
}

namespace nf::op {

enum class LinkState { Disconnected, Connecting, Connected };

/// What the operator typed beside the plan, for the archive.
struct SessionLabels {
    archive::CalibrationIdentity calibration;  ///< of the loaded calibration file (empty: none)
};

class Station : public QObject {
    Q_OBJECT
public:
    explicit Station(QObject* parent = nullptr);
    ~Station() override;

    // ---- archive ------------------------------------------------------------------------
    /// Open (or create) the archive; interrupted sessions of earlier runs are recovered.
    /// "" or why it was refused (sessions then run unarchived, and the caller says so).
    [[nodiscard]] QString openArchive(const QString& path);
    archive::Archive* archive() { return archive_.get(); }
    bool archiveOpen() const;

    // ---- devices ------------------------------------------------------------------------
    /// The operator's instrument profile (tilt, ARW, ...); the board's own configuration
    /// (counts per turn, scale factor, sample rate) overrides it once connected.
    void setInstrumentProfile(const Instrument& instrument) { profile_ = instrument; }
    const Instrument& instrumentProfile() const { return profile_; }
    Instrument effectiveInstrument() const;

    /// Create the devices and start connecting: linkStateChanged(Connected) or deviceError()
    /// follow. Returns "" or what is wrong with the settings (nothing is opened then).
    [[nodiscard]] QString connectDevices(const devices::DeviceSettings& settings);
    void disconnectDevices();
    LinkState linkState() const { return linkState_; }
    const devices::DeviceSettings& deviceSettings() const { return settings_; }
    /// The simulated instrument (truth and fault knobs) when the backend is the simulator.
    devices::SimulatedInstrument* simulated() const;
    devices::LinkStatistics statistics() const;
    QString turntableIdentity() const;
    /// The connected devices, for another procedure on the same instrument (the calibration
    /// wizard); null when disconnected. Mark the station busy while using them.
    devices::Turntable* turntable() const { return devices_.turntable.get(); }
    devices::Acquisition* acquisition() const { return devices_.acquisition.get(); }
    /// Another procedure owns the devices: isRunning() is true, Find North and reconnecting
    /// are refused, and device errors are left to that procedure.
    void setBusy(bool busy) { busy_ = busy; }
    QString boardIdentity() const;
    /// The frame profile the board is read with (empty: the built-in frame).
    archive::ProfileIdentity gyroProfile() const;
    /// The turntable profile the drive is commanded with (empty: the built-in line protocol).
    archive::ProfileIdentity turntableProfile() const;

    // ---- sessions -----------------------------------------------------------------------
    /// "" or why the session cannot start (not connected, a bad plan, one already running).
    [[nodiscard]] QString startSession(const session::SessionPlan& plan, const SessionLabels& labels = {});
    void abortSession();
    bool isRunning() const;
    session::SessionState sessionState() const;
    const session::SessionPlan& currentPlan() const { return plan_; }
    const LiveSignals& live() const { return live_; }
    /// The archive id of the running (or last) session; 0 when it is not archived.
    qint64 sessionId() const { return recorder_.id(); }
    const std::optional<session::SessionOutcome>& lastOutcome() const { return lastOutcome_; }
    /// Mean level tilt the board reported over the acquired samples (rad), a QA figure.
    double meanTilt() const { return recorder_.meanTilt(); }

signals:
    void linkStateChanged(nf::op::LinkState state, const QString& detail);
    /// Link counters, twice a second while connected.
    void statisticsChanged(const nf::devices::LinkStatistics& statistics);
    void sessionStateChanged(nf::session::SessionState state, const QString& detail);
    void progress(double acquired_s, double remaining_s);
    void liveEstimate(const nf::FindResult& result);
    /// New samples are in live().
    void samplesArrived();
    /// The session ended (Done, Failed or Aborted); archiveId 0 when it was not archived.
    void sessionFinished(const nf::session::SessionOutcome& outcome, qint64 archiveId);
    /// A device fault or refusal, before or during a session: the GUI shows it in a dialog.
    void deviceError(const QString& message);
    /// The archive refused a write (the session goes on; its data may be incomplete).
    void archiveError(const QString& message);

private:
    void setLinkState(LinkState state, const QString& detail = {});
    void onDeviceConnected();
    void onDeviceLost(const QString& reason);
    void failConnection();
    void onFinished(const session::SessionOutcome& outcome);
    void teardownDevices();
    bool sessionRunning() const;

    std::unique_ptr<archive::Archive> archive_;
    Instrument profile_;
    devices::DeviceSettings settings_;
    devices::Devices devices_;
    LinkState linkState_ = LinkState::Disconnected;
    bool turntableUp_ = false, boardUp_ = false;
    bool busy_ = false;
    bool openingDevices_ = false;       // inside connectDevices(): errors are collected
    QMap<int, QString> connectErrors_;  // of the attempt under way: 0 turntable, 1 board
    quint64 attempt_ = 0;               // connection attempts made (a late teardown checks it)
    std::unique_ptr<session::SessionController> controller_;
    session::SessionPlan plan_;
    runs::SessionRecorder recorder_;  // the running (or last) session's archive recording
    std::optional<session::SessionOutcome> lastOutcome_;
    LiveSignals live_;
    QTimer statsTimer_;
};

QString linkStateName(LinkState state);

}  // namespace nf::op

Q_DECLARE_METATYPE(nf::op::LinkState)
