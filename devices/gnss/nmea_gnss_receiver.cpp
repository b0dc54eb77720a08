#include "devices/gnss/nmea_gnss_receiver.h"

#include <QGeoPositionInfo>
#include <QIODevice>
#include <QNmeaPositionInfoSource>

#include "core/printable_excerpt.h"
#include "core/units.h"
#include "devices/link/serial_link.h"
#include "devices/logging.h"

namespace nf::devices {

// Checked sentences handed to Qt Positioning, which reads a QIODevice: a sequential device
// whose readyRead() is emitted as each sentence is appended, so Qt reads it at once.
class SentenceFeed : public QIODevice {
public:
    SentenceFeed() { open(QIODevice::ReadOnly | QIODevice::Unbuffered); }
    void append(std::string_view line) {
        buffer_.append(line.data(), static_cast<qsizetype>(line.size()));
        buffer_.append("\r\n");
        emit readyRead();
    }
    bool isSequential() const override { return true; }
    qint64 bytesAvailable() const override { return buffer_.size() + QIODevice::bytesAvailable(); }
    bool canReadLine() const override { return buffer_.contains('\n') || QIODevice::canReadLine(); }

protected:
    qint64 readData(char* data, qint64 maxSize) override {
        const qint64 n = qMin(maxSize, static_cast<qint64>(buffer_.size()));
        std::copy_n(buffer_.constData(), n, data);
        buffer_.remove(0, n);
        return n;
    }
    qint64 writeData(const char*, qint64) override { return -1; }

private:
    QByteArray buffer_;
};

namespace {

QString excerpt(std::string_view line) { return QString::fromStdString(printableExcerpt(line, 60)); }

}  // namespace

NmeaGnssReceiver::NmeaGnssReceiver(std::unique_ptr<Link> link, QObject* parent)
    : GnssReceiver(parent),
      link_(std::move(link)),
      framer_([this](std::string_view line) { onSentence(line); },
              [this](gnss::SentenceFramer::Problem problem, std::size_t bytes) { onFramingProblem(problem, bytes); }) {
    connect(link_.get(), &Link::readyRead, this, &NmeaGnssReceiver::onBytes);
    connect(link_.get(), &Link::disconnected, this, [this](const QString& reason) {
        qCWarning(lcGnss) << "GNSS receiver lost:" << reason;
        close();
        emit disconnected(reason);
    });
}

NmeaGnssReceiver::~NmeaGnssReceiver() { close(); }

bool NmeaGnssReceiver::open(QString* error) {
    close();
    if (!link_->open(error)) return false;
    state_ = {};
    counters_ = {};
    recent_ = {};
    ggaSequence_ = lastNoFixSequence_ = 0;
    fixClock_.invalidate();
    framer_.reset();
    // A new source and feed each time: the source remembers the last epoch it pushed and
    // would ignore a reopened receiver's earlier clock.
    feed_ = std::make_unique<SentenceFeed>();
    source_ = std::make_unique<QNmeaPositionInfoSource>(QNmeaPositionInfoSource::RealTimeMode);
    source_->setDevice(feed_.get());
    source_->setUpdateInterval(0);
    connect(source_.get(), &QGeoPositionInfoSource::positionUpdated, this, &NmeaGnssReceiver::onPosition);
    source_->startUpdates();
    qCInfo(lcGnss) << "GNSS receiver open:" << description();
    emit updated();
    return true;
}

void NmeaGnssReceiver::close() {
    if (source_) source_->stopUpdates();
    source_.reset();
    feed_.reset();
    if (link_->isOpen()) {
        link_->close();
        qCInfo(lcGnss) << "GNSS receiver closed:" << description();
    }
}

bool NmeaGnssReceiver::isOpen() const { return link_->isOpen(); }

QString NmeaGnssReceiver::description() const { return QStringLiteral("NMEA ") + link_->description(); }

GnssState NmeaGnssReceiver::state() const {
    GnssState s = state_;
    if (s.position && fixClock_.isValid()) s.fixAge_s = static_cast<double>(fixClock_.elapsed()) * 1e-3;
    return s;
}

void NmeaGnssReceiver::onBytes() {
    const QByteArray bytes = link_->readAll();
    framer_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

void NmeaGnssReceiver::onFramingProblem(gnss::SentenceFramer::Problem problem, std::size_t bytes) {
    if (problem == gnss::SentenceFramer::Problem::Overlong) {
        ++counters_.overlong;
        noteProblem(QStringLiteral("a line longer than %1 characters").arg(gnss::kMaxSentenceChars));
    } else {
        counters_.garbageBytes += static_cast<long>(bytes);
        noteProblem(QStringLiteral("%1 bytes outside any NMEA sentence").arg(bytes));
    }
}

void NmeaGnssReceiver::noteProblem(const QString& problem) {
    counters_.lastProblem = problem;
    qCDebug(lcGnss) << "GNSS:" << problem;
    emit updated();
}

void NmeaGnssReceiver::onSentence(std::string_view line) {
    if (const gnss::SentenceError e = gnss::checkSentence(line); e != gnss::SentenceError::None) {
        if (e == gnss::SentenceError::BadChecksum) ++counters_.badChecksum;
        else if (e == gnss::SentenceError::NoChecksum) ++counters_.noChecksum;
        else ++counters_.malformed;
        noteProblem(QStringLiteral("%1: %2").arg(QString::fromUtf8(gnss::sentenceErrorText(e)), excerpt(line)));
        return;
    }
    ++counters_.sentences;
    qCDebug(lcGnss) << "NMEA" << excerpt(line);
    if (gnss::sentenceType(line) == "GGA") onGga(line);
    // After our own reading of GGA, so that the position Qt pushes pairs with this epoch.
    if (feed_) feed_->append(line);
}

void NmeaGnssReceiver::onGga(std::string_view line) {
    std::string error;
    const std::optional<gnss::GgaFields> gga = gnss::parseGga(line, &error);
    if (!gga) {
        ++counters_.malformed;
        noteProblem(QStringLiteral("%1: %2").arg(QString::fromStdString(error), excerpt(line)));
        return;
    }
    ++counters_.gga;
    const long sequence = ++ggaSequence_;
    recent_[static_cast<std::size_t>(sequence) % recent_.size()] = {*gga, sequence};
    state_.receiving = true;
    state_.quality = gga->quality;
    state_.satellites = gga->satellites;
    state_.hdop = gga->hdop;
    state_.differentialAge_s = gga->differentialAge_s;
    if (!gnss::isFix(gga->quality)) {
        if (state_.position) qCInfo(lcGnss) << "GNSS fix lost:" << gnss::fixQualityName(gga->quality).data();
        lastNoFixSequence_ = sequence;
        state_.position.reset();
        fixClock_.invalidate();
    }
    emit updated();
}

void NmeaGnssReceiver::onPosition(const QGeoPositionInfo& info) {
    const QTime t = info.timestamp().time();
    if (!t.isValid()) return;
    const int ms = t.msecsSinceStartOfDay();
    for (const GgaRecord& r : recent_) {
        // The epoch's own GGA, with a fix, and no fix lost since: a late position of an epoch
        // before a lost fix is not used.
        if (r.sequence == 0 || r.fields.utcMillisecond != ms) continue;
        if (!gnss::isFix(r.fields.quality) || r.sequence < lastNoFixSequence_) return;
        const QGeoCoordinate c = info.coordinate();
        GnssPosition p;
        p.latitude_rad = units::degToRad(c.latitude());
        p.longitude_rad = units::degToRad(c.longitude());
        if (c.type() == QGeoCoordinate::Coordinate3D) p.mslHeight_m = c.altitude();
        p.geoidSeparation_m = r.fields.geoidSeparation_m;
        if (!state_.position) qCInfo(lcGnss) << "GNSS fix:" << gnss::fixQualityName(r.fields.quality).data();
        state_.position = p;
        fixClock_.start();
        emit updated();
        return;
    }
}

std::unique_ptr<GnssReceiver> makeNmeaGnssReceiver(const QString& port, qint32 baud) {
    return std::make_unique<NmeaGnssReceiver>(std::make_unique<SerialLink>(port, baud));
}

}  // namespace nf::devices
