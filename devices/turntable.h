// The turntable controller as the application sees it: asynchronous commands, status and
// errors as signals. Another vendor's controller is another subclass; the application never
// knows which it has (docs/design.md §5).
#pragma once

#include <QObject>
#include <QString>

namespace nf::devices {

struct TurntableStatus {
    enum class State { Unknown, Idle, Accelerating, Running, Decelerating, Homing, Moving, Fault };
    State state = State::Unknown;
    double rate_rad_s = 0.0;  ///< signed, positive = encoder count increasing
    double angle_rad = 0.0;   ///< [0, 2pi)
    quint32 faults = 0;       ///< controller fault bits
};

QString stateName(TurntableStatus::State state);

class Turntable : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~Turntable() override = default;

    /// Open the link and ask for the identity: connected() or errorOccurred() follows.
    virtual void connectDevice() = 0;
    virtual void disconnectDevice() = 0;
    virtual bool isConnected() const = 0;
    virtual QString identity() const = 0;

    // Commands are queued and sent one at a time; each gets commandCompleted() or
    // errorOccurred(). SI units: rad/s, rad/s^2, rad.
    virtual void setRate(double rad_s) = 0;
    virtual void setAcceleration(double rad_s2) = 0;
    virtual void stop() = 0;
    virtual void home() = 0;
    virtual void moveTo(double rad) = 0;
    virtual void queryStatus() = 0;
    virtual TurntableStatus status() const = 0;
    /// Arm the controller's watchdog (it stops the table when it hears no command for this
    /// long) and keep it fed while connected; 0 disarms it. SI: s.
    virtual void setWatchdog(double seconds) = 0;
    /// The device profile the driver reads the controller with (docs/devices.md), as stored
    /// with each session: its name and the SHA-256 of its file. Empty: the built-in protocol.
    virtual QString profileName() const { return {}; }
    virtual QString profileSha256() const { return {}; }

signals:
    void connected(const QString& identity);
    void disconnected(const QString& reason);
    void statusChanged(const nf::devices::TurntableStatus& status);
    void commandCompleted(const QString& command);
    /// A reply that came after its command had timed out, recognised and dropped.
    void lateReplyDropped(const QString& reply);
    /// A refused command ("ERR 3 …"), a timeout, an unknown reply, or the link failing.
    void errorOccurred(const QString& message);
};

}  // namespace nf::devices
