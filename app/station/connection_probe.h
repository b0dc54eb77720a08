// "Test connection": opens the devices a choice describes, reads the board for a while
// (two seconds) without moving the table, and reports what came: frames per second, checksum
// errors, lost frames, the fields of the last frame, the turntable's identity and status.
// Used before any session, so that a lab bringing up its own board sees at once whether the
// ports, baud rates and profiles are right.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <vector>

#include "devices/device_factory.h"

namespace nf::op {

struct ConnectionProbeResult {
    QStringList errors;  ///< what went wrong, in order (empty: both devices answered)
    QString boardIdentity;
    bool boardConnected = false;
    double seconds = 0.0;  ///< how long the board streamed
    quint64 frames = 0, crcErrors = 0, lostFrames = 0, resyncs = 0;
    double framesPerSecond() const { return seconds > 0 ? static_cast<double>(frames) / seconds : 0.0; }
    std::vector<protocol::DecodedField> lastFrame;
    QString turntableIdentity;
    bool turntableConnected = false;
    bool haveTurntableStatus = false;
    devices::TurntableStatus turntableStatus;
};

class ConnectionProbe : public QObject {
    Q_OBJECT
public:
    explicit ConnectionProbe(QObject* parent = nullptr);
    ~ConnectionProbe() override;

    /// Read for this long once the board streams (default 2000 ms).
    void setDuration(int ms) { duration_ms_ = ms; }
    /// Start; finished() follows (also on a settings error, at once from the event loop).
    void start(const devices::DeviceSettings& settings);
    bool running() const { return running_; }

signals:
    void finished(const nf::op::ConnectionProbeResult& result);

private:
    void boardStreaming(bool on);
    void finish();

    devices::Devices devices_;
    ConnectionProbeResult result_;
    QTimer reading_, deadline_;
    QElapsedTimer clock_;
    quint64 framesAtStart_ = 0;
    int duration_ms_ = 2000;
    bool running_ = false;
};

}  // namespace nf::op

Q_DECLARE_METATYPE(nf::op::ConnectionProbeResult)
