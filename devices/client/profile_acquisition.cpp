#include "devices/client/profile_acquisition.h"

#include "core/constants.h"
#include "devices/logging.h"

namespace nf::devices {

ProfileAcquisition::ProfileAcquisition(Link* link, GyroProfile profile, QObject* parent)
    : Acquisition(parent), link_(link), profile_(std::move(profile)), decoder_(profile_.frame) {
    link_->setParent(this);
    stallTimer_.setSingleShot(true);
    stallTimer_.setInterval(500);
    connect(&stallTimer_, &QTimer::timeout, this, &ProfileAcquisition::onStall);
    connect(link_, &Link::readyRead, this, &ProfileAcquisition::onReadyRead);
    connect(link_, &Link::disconnected, this, &ProfileAcquisition::onLinkLost);
    info_.identity = QStringLiteral("%1 (frame profile %2)").arg(profile_.name, profile_.sha256.left(12));
    info_.countsPerTurn = profile_.frame.countsPerTurn;
    info_.scaleFactor_rad = profile_.frame.scaleFactorArcsecPerPulse * kArcsecToRad;
    info_.sampleRate_hz = profile_.frame.sampleRateHz;
    info_.profileName = profile_.name;
    info_.profileSha256 = profile_.sha256;
    samples_.reserve(4096);
}

// Such a board answers no identity query: it is "connected" once its port is open.
void ProfileAcquisition::connectDevice() {
    QString error;
    if (!link_->open(&error)) {
        emit errorOccurred(QStringLiteral("acquisition board: %1").arg(error));
        return;
    }
    decoder_.reset();
    qCDebug(lcBoard) << "board of profile" << profile_.name << "on" << link_->description();
    QMetaObject::invokeMethod(
        this,
        [this] {
            if (!link_->isOpen() || connected_) return;
            connected_ = true;
            emit connected(info_);
        },
        Qt::QueuedConnection);
}

void ProfileAcquisition::disconnectDevice() {
    stallTimer_.stop();
    if (streaming_) {
        sendLine(profile_.frame.stopCommand);
        streaming_ = false;
        emit streamingChanged(false);
    }
    link_->close();
    if (connected_) {
        connected_ = false;
        emit disconnected(QStringLiteral("acquisition board disconnected"));
    }
}

void ProfileAcquisition::startStreaming() {
    if (!link_->isOpen()) {
        emit errorOccurred(QStringLiteral("acquisition board: not connected (start)"));
        return;
    }
    sendLine(profile_.frame.startCommand);
    if (streaming_) return;
    streaming_ = true;
    stalled_ = false;
    stallTimer_.start();
    emit streamingChanged(true);
}

void ProfileAcquisition::stopStreaming() {
    sendLine(profile_.frame.stopCommand);
    if (!streaming_) return;
    streaming_ = false;
    stallTimer_.stop();
    emit streamingChanged(false);
}

void ProfileAcquisition::sendLine(const std::string& line) {
    if (!line.empty() && link_->isOpen()) link_->write(QByteArray::fromStdString(line + "\n"));
}

LinkStatistics ProfileAcquisition::statistics() const { return linkStatisticsOf(decoder_.stats()); }

void ProfileAcquisition::onReadyRead() {
    const QByteArray bytes = link_->readAll();
    if (bytes.isEmpty()) return;
    samples_.clear();
    decoder_.feed(reinterpret_cast<const std::uint8_t*>(bytes.constData()), static_cast<std::size_t>(bytes.size()),
                  samples_);
    // A board that streams whether asked or not: only the samples of a started stream count.
    if (samples_.empty() || !streaming_) return;
    stallTimer_.start();
    stalled_ = false;
    emit samplesReceived(QVector<Sample>(samples_.begin(), samples_.end()));
}

void ProfileAcquisition::onStall() {
    if (!streaming_ || stalled_) return;
    stalled_ = true;
    emit errorOccurred(QStringLiteral("acquisition board stalled: no samples for %1 ms").arg(stallTimer_.interval()));
}

void ProfileAcquisition::onLinkLost(const QString& reason) {
    stallTimer_.stop();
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
