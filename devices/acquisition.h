// The gyro acquisition board as the application sees it: identity and configuration,
// start/stop, decoded sample batches and link statistics, errors as signals.
#pragma once

#include <QObject>
#include <QString>
#include <QVector>

#include "core/sample.h"

namespace nf::devices {

struct BoardInfo {
    QString identity;
    quint32 countsPerTurn = 0;
    double scaleFactor_rad = 0.0;  ///< rad per pulse
    double sampleRate_hz = 0.0;
};

struct LinkStatistics {
    quint64 bytes = 0;
    quint64 frames = 0;  ///< sample frames decoded
    quint64 crcErrors = 0;
    quint64 resyncs = 0;
    quint64 discardedBytes = 0;
    quint64 sequenceGaps = 0;  ///< separate gaps in the sequence counter
    quint64 lostFrames = 0;    ///< frames missing according to the sequence counter
};

class Acquisition : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~Acquisition() override = default;

    /// Open the link, query identity and configuration: connected() or errorOccurred().
    virtual void connectDevice() = 0;
    virtual void disconnectDevice() = 0;
    virtual bool isConnected() const = 0;
    virtual BoardInfo info() const = 0;

    virtual void startStreaming() = 0;
    virtual void stopStreaming() = 0;
    virtual bool isStreaming() const = 0;
    virtual LinkStatistics statistics() const = 0;

signals:
    void connected(const nf::devices::BoardInfo& info);
    void disconnected(const QString& reason);
    void streamingChanged(bool streaming);
    /// Decoded samples in board order; timed by the board's sequence counter and clock.
    void samplesReceived(const QVector<nf::Sample>& samples);
    void errorOccurred(const QString& message);
};

}  // namespace nf::devices

Q_DECLARE_METATYPE(nf::devices::BoardInfo)
Q_DECLARE_METATYPE(nf::devices::LinkStatistics)
