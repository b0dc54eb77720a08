// The gyro acquisition board as the application sees it: identity and configuration,
// start/stop, decoded sample batches and link statistics, errors as signals.
#pragma once

#include <QObject>
#include <QString>
#include <QVector>

#include <vector>

#include "core/sample.h"
#include "devices/protocol/profile_decoder.h"

namespace nf::devices {

struct BoardInfo {
    QString identity;
    quint32 countsPerTurn = 0;
    double scaleFactor_rad = 0.0;  ///< rad per pulse
    double sampleRate_hz = 0.0;
    /// The frame profile the board is read with (empty: the built-in frame).
    QString profileName, profileSha256;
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

/// A board decoder's counters as the application sees them: the one mapping for every board
/// driver. A text line's only integrity check is its syntax, so a malformed line counts as a
/// CRC error.
inline LinkStatistics linkStatisticsOf(const protocol::GyroDecoderStats& s) {
    LinkStatistics l;
    l.bytes = s.bytes;
    l.frames = s.sampleFrames;
    l.crcErrors = s.crcErrors + s.malformed;
    l.resyncs = s.resyncs;
    l.discardedBytes = s.discardedBytes;
    l.sequenceGaps = s.sequenceGaps;
    l.lostFrames = s.lostFrames;
    return l;
}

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
    /// The fields of the last sample frame received, raw and in their units, for a person
    /// bringing up a board (empty before the first).
    virtual std::vector<protocol::DecodedField> lastFrameFields() const = 0;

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
