#include "devices/emulator/gnss_emulator.h"

#include <QDateTime>

#include <algorithm>
#include <cmath>

#include "devices/logging.h"

namespace nf::devices {

namespace {

// Nobody reading the pty: drop epochs like a receiver does instead of queueing them forever.
constexpr qsizetype kMaxPendingBytes = 64 * 1024;

QByteArray line(const std::string& sentence) { return QByteArray::fromStdString(sentence) + "\r\n"; }

}  // namespace

GnssEmulator::GnssEmulator(const GnssEmulatorOptions& options, QObject* parent) : QObject(parent), options_(options) {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(std::max(1, static_cast<int>(std::lround(1000.0 / options_.timeScale))));
    connect(&timer_, &QTimer::timeout, this, &GnssEmulator::epoch);
}

GnssEmulator::~GnssEmulator() { stop(); }

QString GnssEmulator::start() {
    if (QString e = pty_.open(options_.link); !e.isEmpty()) return e;
    const QDateTime now = QDateTime::currentDateTimeUtc();
    gnss::ReceiverReport& r = options_.receiver;
    r.secondsOfDay = now.time().msecsSinceStartOfDay() / 1000;
    r.year = now.date().year();
    r.month = now.date().month();
    r.day = now.date().day();
    qCInfo(lcSim) << "emulator serving: GNSS" << options_.link << "->" << ptyPath();
    timer_.start();
    QTimer::singleShot(0, this, &GnssEmulator::epoch);
    return {};
}

void GnssEmulator::stop() {
    timer_.stop();
    pty_.close();
}

QByteArray GnssEmulator::garbage() {
    // What a bad cable or a wrong baud rate gives, and sentences that must be refused: each
    // claims a fix a degree away, so a test sees at once if one was believed.
    gnss::ReceiverReport wrong = options_.receiver;
    wrong.latitude_deg = std::clamp(wrong.latitude_deg + 1.0, -89.0, 89.0);
    wrong.quality = gnss::FixQuality::Gps;
    std::string badChecksum = gnss::formatGga(wrong);
    badChecksum.back() = badChecksum.back() == '0' ? '1' : '0';
    std::string noChecksum = gnss::formatGga(wrong);
    noChecksum.resize(noChecksum.rfind('*'));
    QByteArray bytes;
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 24; ++i) {
        const char c = static_cast<char>(byte(random_));
        if (c != '$' && c != '\n') bytes += c;  // random bytes only: no accidental sentence start
    }
    bytes += "\r\n" + line(badChecksum) + line(noChecksum);
    bytes += "$GPGGA," + QByteArray(200, '9') + "\r\n";
    return bytes;
}

void GnssEmulator::epoch() {
    if (!pty_.isOpen() || pty_.pending() > kMaxPendingBytes) return;
    QByteArray bytes;
    if (options_.garbage) bytes += garbage();
    // RMC first: Qt Positioning dates the epoch's GGA with it.
    gnss::ReceiverReport& r = options_.receiver;
    bytes += line(gnss::formatRmc(r)) + line(gnss::formatGga(r));
    pty_.write(bytes);
    r.secondsOfDay += 1.0;
    if (r.secondsOfDay >= 86400.0) {
        r.secondsOfDay -= 86400.0;
        const QDate next = QDate(r.year, r.month, r.day).addDays(1);
        r.year = next.year();
        r.month = next.month();
        r.day = next.day();
    }
}

}  // namespace nf::devices
