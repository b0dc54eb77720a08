#include "devices/client/protocol_acquisition.h"

#include "core/constants.h"

namespace nf::devices {

using protocol::FrameType;

ProtocolAcquisition::ProtocolAcquisition(Link* link, QObject* parent) : Acquisition(parent), link_(link) {
    link_->setParent(this);
    decoder_.setControlHandler([this](const protocol::ControlFrame& f) { onControl(f); });
    replyTimer_.setSingleShot(true);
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
    connecting_ = true;
    haveIdentity_ = haveConfig_ = false;
    enqueue("ID?", Expect::Identity);
    enqueue("CONFIG?", Expect::Config);
}

void ProtocolAcquisition::disconnectDevice() {
    replyTimer_.stop();
    stallTimer_.stop();
    queue_.clear();
    inFlight_ = false;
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

LinkStatistics ProtocolAcquisition::statistics() const {
    const protocol::GyroDecoderStats& s = decoder_.stats();
    LinkStatistics l;
    l.bytes = s.bytes;
    l.frames = s.sampleFrames;
    l.crcErrors = s.crcErrors;
    l.resyncs = s.resyncs;
    l.discardedBytes = s.discardedBytes;
    l.sequenceGaps = s.sequenceGaps;
    l.lostFrames = s.lostFrames;
    return l;
}

void ProtocolAcquisition::enqueue(const QByteArray& text, Expect expect) {
    if (!link_->isOpen()) {
        emit errorOccurred(QStringLiteral("acquisition board: not connected (%1)").arg(QString::fromLatin1(text)));
        return;
    }
    queue_.enqueue({text, expect, 0});
    if (!inFlight_) sendNext();
}

void ProtocolAcquisition::sendNext() {
    if (queue_.isEmpty()) {
        inFlight_ = false;
        return;
    }
    inFlight_ = true;
    Command& c = queue_.head();
    ++c.attempts;
    link_->write(c.text + "\n");
    replyTimer_.start(replyTimeoutMs_);
}

void ProtocolAcquisition::complete(Expect got) {
    if (!inFlight_ || queue_.isEmpty() || queue_.head().expect != got) return;  // late duplicate
    replyTimer_.stop();
    const Command c = queue_.dequeue();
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
    sendNext();
}

void ProtocolAcquisition::onReadyRead() {
    const QByteArray bytes = link_->readAll();
    if (bytes.isEmpty()) return;
    samples_.clear();
    decoder_.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size()),
                  samples_);
    if (!samples_.empty()) {
        if (streaming_) stallTimer_.start();  // data arrived: re-arm the stall watch
        stalled_ = false;
        emit samplesReceived(QVector<Sample>(samples_.begin(), samples_.end()));
    }
}

void ProtocolAcquisition::onControl(const protocol::ControlFrame& f) {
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
    case FrameType::Ack:
        complete(Expect::Ack);
        break;
    case FrameType::Error: {
        const auto e = protocol::decodeErrorPayload(f.payload);
        const QString command = queue_.isEmpty() ? QString() : QString::fromLatin1(queue_.head().text);
        emit errorOccurred(QStringLiteral("acquisition board refused '%1': error %2 %3")
                               .arg(command)
                               .arg(e ? e->code : 0)
                               .arg(e ? QString::fromUtf8(e->text.data(), static_cast<qsizetype>(e->text.size())) : QString()));
        if (inFlight_ && !queue_.isEmpty()) {
            replyTimer_.stop();
            queue_.dequeue();
            sendNext();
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
    if (queue_.isEmpty()) return;
    Command& c = queue_.head();
    if (c.attempts < 2) {  // one retry
        sendNext();
        return;
    }
    const QString command = QString::fromLatin1(c.text);
    queue_.clear();
    inFlight_ = false;
    connecting_ = false;
    emit errorOccurred(QStringLiteral("acquisition board not answering: no reply to '%1' within %2 ms (tried twice)")
                           .arg(command)
                           .arg(replyTimeoutMs_));
}

void ProtocolAcquisition::onStall() {
    if (!streaming_ || stalled_) return;
    stalled_ = true;
    emit errorOccurred(QStringLiteral("acquisition board stalled: no samples for %1 ms").arg(stallTimer_.interval()));
}

void ProtocolAcquisition::onLinkLost(const QString& reason) {
    replyTimer_.stop();
    stallTimer_.stop();
    queue_.clear();
    inFlight_ = false;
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
