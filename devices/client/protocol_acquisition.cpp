#include "devices/client/protocol_acquisition.h"

#include "core/constants.h"
#include "devices/logging.h"

namespace nf::devices {

using protocol::FrameType;

ProtocolAcquisition::ProtocolAcquisition(Link* link, QObject* parent)
    : Acquisition(parent), link_(link), commands_(link, &replyTimer_, lcBoard) {
    link_->setParent(this);
    decoder_.setControlHandler([this](const protocol::ControlFrame& f) { onControl(f); });
    connect(&replyTimer_, &QTimer::timeout, this, &ProtocolAcquisition::onTimeout);
    stallTimer_.setSingleShot(true);
    stallTimer_.setInterval(500);
    connect(&stallTimer_, &QTimer::timeout, this, &ProtocolAcquisition::onStall);
    connect(link_, &Link::readyRead, this, &ProtocolAcquisition::onReadyRead);
    connect(link_, &Link::disconnected, this, &ProtocolAcquisition::onLinkLost);
    samples_.reserve(4096);
}

void ProtocolAcquisition::connectDevice() {
    QString error;
    if (!link_->open(&error)) {
        emit errorOccurred(QStringLiteral("acquisition board: %1").arg(error));
        return;
    }
    decoder_.reset();
    lastSample_.reset();
    connecting_ = true;
    haveIdentity_ = haveConfig_ = false;
    enqueue("ID?", Expect::Identity);
    enqueue("CONFIG?", Expect::Config);
}

void ProtocolAcquisition::disconnectDevice() {
    commands_.clear();
    stallTimer_.stop();
    if (streaming_) {
        link_->write("STOP\n");
        streaming_ = false;
        emit streamingChanged(false);
    }
    link_->close();
    if (connected_) {
        connected_ = false;
        emit disconnected(QStringLiteral("acquisition board disconnected"));
    }
}

void ProtocolAcquisition::startStreaming() { enqueue("START", Expect::Ack); }
void ProtocolAcquisition::stopStreaming() { enqueue("STOP", Expect::Ack); }

LinkStatistics ProtocolAcquisition::statistics() const { return linkStatisticsOf(decoder_.stats()); }

// Our frame is the built-in profile: the last sample, encoded again (exactly, the wire form
// round-trips), is read back field by field as any profile's frame is.
std::vector<protocol::DecodedField> ProtocolAcquisition::lastFrameFields() const {
    if (!lastSample_) return {};
    std::uint8_t frame[protocol::kSampleFrameBytes];
    protocol::encodeSampleFrame(*lastSample_, frame);
    protocol::ProfileFrameDecoder decoder(protocol::builtinFrameProfile());
    std::vector<Sample> one;
    decoder.feed(frame, sizeof frame, one);
    return decoder.lastFrameFields();
}

void ProtocolAcquisition::enqueue(const QByteArray& text, Expect expect) {
    if (!link_->isOpen()) {
        emit errorOccurred(QStringLiteral("acquisition board: not connected (%1)").arg(QString::fromLatin1(text)));
        return;
    }
    commands_.enqueue({text, expect, 0});
}

void ProtocolAcquisition::complete(Expect got) {
    if (!commands_.inFlight() || commands_.current().expect != got) return;  // late duplicate
    const Command c = commands_.complete();
    if (c.text == "START" && !streaming_) {
        streaming_ = true;
        stalled_ = false;
        stallTimer_.start();
        emit streamingChanged(true);
    } else if (c.text == "STOP" && streaming_) {
        streaming_ = false;
        stallTimer_.stop();
        emit streamingChanged(false);
    }
    if (connecting_ && haveIdentity_ && haveConfig_) {
        connecting_ = false;
        connected_ = true;
        emit connected(info_);
    }
    commands_.sendNext();
}

void ProtocolAcquisition::onReadyRead() {
    const QByteArray bytes = link_->readAll();
    if (bytes.isEmpty()) return;
    samples_.clear();
    const protocol::GyroDecoderStats before = decoder_.stats();
    decoder_.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size()),
                  samples_);
    if (lcBoard().isDebugEnabled()) logChunk(before);
    if (!samples_.empty()) {
        lastSample_ = samples_.back();
        if (streaming_) stallTimer_.start();  // data arrived: re-arm the stall watch
        stalled_ = false;
        emit samplesReceived(QVector<Sample>(samples_.begin(), samples_.end()));
    }
}

// What a field engineer needs to follow the stream: the sample frames of each chunk, and
// every decoder fault as it happens (the totals are in statistics()).
void ProtocolAcquisition::logChunk(const protocol::GyroDecoderStats& before) const {
    const protocol::GyroDecoderStats& now = decoder_.stats();
    if (!samples_.empty())
        qCDebug(lcBoard) << "received" << samples_.size() << "sample frames, sequence" << samples_.front().sequence
                         << "to" << samples_.back().sequence;
    if (now.crcErrors != before.crcErrors || now.badVersion != before.badVersion || now.badLength != before.badLength ||
        now.resyncs != before.resyncs || now.sequenceGaps != before.sequenceGaps ||
        now.sequenceRegressions != before.sequenceRegressions)
        qCDebug(lcBoard) << "decoder faults in this chunk: CRC errors" << now.crcErrors - before.crcErrors
                         << ", bad version" << now.badVersion - before.badVersion << ", bad length"
                         << now.badLength - before.badLength << ", resyncs" << now.resyncs - before.resyncs
                         << ", bytes discarded" << now.discardedBytes - before.discardedBytes << ", sequence gaps"
                         << now.sequenceGaps - before.sequenceGaps << "(" << now.lostFrames - before.lostFrames
                         << "frames lost), regressions" << now.sequenceRegressions - before.sequenceRegressions;
}

void ProtocolAcquisition::onControl(const protocol::ControlFrame& f) {
    qCDebug(lcBoard).nospace() << "received control frame type 0x" << Qt::hex << static_cast<int>(f.type) << Qt::dec
                               << ", " << f.payload.size() << " payload bytes";
    switch (f.type) {
    case FrameType::Identity:
        info_.identity = QString::fromUtf8(reinterpret_cast<const char*>(f.payload.data()),
                                           static_cast<qsizetype>(f.payload.size()));
        haveIdentity_ = true;
        complete(Expect::Identity);
        break;
    case FrameType::Config:
        if (const auto c = protocol::decodeConfigPayload(f.payload)) {
            info_.countsPerTurn = c->countsPerTurn;
            info_.scaleFactor_rad = c->scaleFactorArcsecPerPulse * kArcsecToRad;
            info_.sampleRate_hz = c->sampleRateHz;
            haveConfig_ = true;
            complete(Expect::Config);
        } else {
            emit errorOccurred(QStringLiteral("acquisition board: malformed configuration reply"));
        }
        break;
    case FrameType::Ack: complete(Expect::Ack); break;
    case FrameType::Error: {
        const auto e = protocol::decodeErrorPayload(f.payload);
        const QString command = commands_.inFlight() ? QString::fromLatin1(commands_.current().text) : QString();
        emit errorOccurred(
            QStringLiteral("acquisition board refused '%1': error %2 %3")
                .arg(command)
                .arg(e ? e->code : 0)
                .arg(e ? QString::fromUtf8(e->text.data(), static_cast<qsizetype>(e->text.size())) : QString()));
        if (commands_.inFlight()) {
            commands_.complete();
            commands_.sendNext();
        }
        break;
    }
    default:
        emit errorOccurred(QStringLiteral("acquisition board: unknown frame type 0x%1")
                               .arg(static_cast<int>(f.type), 2, 16, QLatin1Char('0')));
        break;
    }
}

void ProtocolAcquisition::onTimeout() {
    Command failed;
    if (commands_.retry(&failed)) return;  // resent once
    const QString command = QString::fromLatin1(failed.text);
    connecting_ = false;
    emit errorOccurred(QStringLiteral("acquisition board not answering: no reply to '%1' within %2 ms (tried twice)")
                           .arg(command)
                           .arg(commands_.timeout()));
}

void ProtocolAcquisition::onStall() {
    if (!streaming_ || stalled_) return;
    stalled_ = true;
    qCDebug(lcBoard) << "stream stalled after" << decoder_.stats().sampleFrames << "sample frames";
    emit errorOccurred(QStringLiteral("acquisition board stalled: no samples for %1 ms").arg(stallTimer_.interval()));
}

void ProtocolAcquisition::onLinkLost(const QString& reason) {
    commands_.clear();
    stallTimer_.stop();
    connecting_ = false;
    if (streaming_) {
        streaming_ = false;
        emit streamingChanged(false);
    }
    const bool was = connected_;
    connected_ = false;
    emit errorOccurred(QStringLiteral("acquisition board: %1").arg(reason));
    if (was) emit disconnected(reason);
}

}  // namespace nf::devices
