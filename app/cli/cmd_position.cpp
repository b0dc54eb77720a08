// northfinder-cli position: wait for a fix from a GNSS receiver (NMEA 0183 on a serial port)
// and print its position, fix quality and satellites; exit 1 when none comes in time. The
// receiver is devices::NmeaGnssReceiver; this file reads the options and prints.
#include <QCommandLineParser>
#include <QJsonObject>
#include <QTimer>

#include "cli_common.h"
#include "commands.h"
#include "gnss_fix.h"
#include "core/units.h"
#include "devices/gnss/nmea_gnss_receiver.h"
#include "live_loop.h"

namespace nf::cli {
namespace {

QString number(double v, int decimals) { return QString::number(v, 'f', decimals); }

QJsonObject positionJson(const devices::GnssState& s, const devices::GnssPosition& p, const QString& device) {
    QJsonObject o;
    o["device"] = device;
    o["latitude_deg"] = units::radToDeg(p.latitude_rad);
    o["longitude_deg"] = units::radToDeg(p.longitude_rad);
    const std::optional<double> h = p.ellipsoidalHeight_m();
    o["height_m"] = h ? QJsonValue(*h) : QJsonValue(p.mslHeight_m ? QJsonValue(*p.mslHeight_m) : QJsonValue());
    o["height_reference"] = h ? "ellipsoid" : (p.mslHeight_m ? "mean sea level" : "none");
    o["msl_height_m"] = p.mslHeight_m ? QJsonValue(*p.mslHeight_m) : QJsonValue();
    o["geoid_separation_m"] = p.geoidSeparation_m ? QJsonValue(*p.geoidSeparation_m) : QJsonValue();
    o["fix_quality"] = static_cast<int>(s.quality);
    o["fix_quality_name"] = QString::fromUtf8(gnss::fixQualityName(s.quality));
    o["satellites"] = s.satellites;
    o["hdop"] = s.hdop ? QJsonValue(*s.hdop) : QJsonValue();
    o["differential_age_s"] = s.differentialAge_s ? QJsonValue(*s.differentialAge_s) : QJsonValue();
    o["fix_age_s"] = s.fixAge_s ? QJsonValue(*s.fixAge_s) : QJsonValue();
    return o;
}

QString positionText(const devices::GnssState& s, const devices::GnssPosition& p) {
    QString height = QStringLiteral("unknown (GGA has no altitude)");
    if (const std::optional<double> h = p.ellipsoidalHeight_m())
        height = QStringLiteral("%1 m ellipsoidal (%2 m above mean sea level + geoid separation %3 m)")
                     .arg(number(*h, 3), number(*p.mslHeight_m, 3), number(*p.geoidSeparation_m, 3));
    else if (p.mslHeight_m)
        height = QStringLiteral("%1 m above mean sea level (no geoid separation sent: not ellipsoidal)")
                     .arg(number(*p.mslHeight_m, 3));
    return QStringLiteral(
               "latitude:   %1° (%2)\nlongitude:  %3°\nheight:     %4\nfix:        %5, %6 satellites, "
               "HDOP %7")
        .arg(number(units::radToDeg(p.latitude_rad), 8),
             QString::fromStdString(units::formatLatitude(p.latitude_rad, 3)),
             number(units::radToDeg(p.longitude_rad), 8), height, QString::fromUtf8(gnss::fixQualityName(s.quality)),
             QString::number(s.satellites), s.hdop ? number(*s.hdop, 1) : QStringLiteral("-"));
}

// Why no position came: what the receiver said last and what was refused.
QString noFixReason(const devices::GnssState& s, const devices::GnssCounters& c) {
    QString why;
    if (!s.receiving)
        why = c.sentences > 0 ? QStringLiteral("sentences arrive, but no valid GGA")
                              : QStringLiteral("no valid NMEA sentence (is the baud rate right?)");
    else if (!gnss::isFix(s.quality))
        why = QStringLiteral("the receiver reports %1 with %2 satellites")
                  .arg(QString::fromUtf8(gnss::fixQualityName(s.quality)), QString::number(s.satellites));
    else why = QStringLiteral("GGA reports a fix but no dated position came (does the receiver send RMC or ZDA?)");
    if (c.problems() > 0)
        why += QStringLiteral(
                   "; refused: %1 bad checksums, %2 without checksum, %3 over-long, %4 malformed, %5 "
                   "garbage bytes (last: %6)")
                   .arg(c.badChecksum)
                   .arg(c.noChecksum)
                   .arg(c.overlong)
                   .arg(c.malformed)
                   .arg(c.garbageBytes)
                   .arg(c.lastProblem);
    return why;
}

}  // namespace

QString waitForGnssFix(const QString& port, qint32 baud, double timeout_s, devices::GnssState& state) {
    std::unique_ptr<devices::GnssReceiver> receiver = devices::makeNmeaGnssReceiver(port, baud);
    QString error;
    if (!receiver->open(&error)) return error;
    bool fixed = false;
    QString message;
    QObject::connect(receiver.get(), &devices::GnssReceiver::updated, [&] {
        if (fixed || !receiver->state().usablePosition()) return;
        fixed = true;
        requestInterrupt();
    });
    QObject::connect(receiver.get(), &devices::GnssReceiver::disconnected, [&](const QString& reason) {
        message = QStringLiteral("%1 lost: %2").arg(port, reason);
        requestInterrupt();
    });
    QTimer::singleShot(static_cast<int>(timeout_s * 1000), [] { requestInterrupt(); });
    runUntilFinishedOrInterrupted();
    const devices::GnssState last = receiver->state();
    const devices::GnssCounters counters = receiver->counters();
    receiver->close();
    if (!fixed || !last.usablePosition()) {
        if (message.isEmpty())
            message = QStringLiteral("no fix from %1 within %2 s: %3")
                          .arg(port, QString::number(timeout_s), noFixReason(last, counters));
        return message;
    }
    state = last;
    return {};
}

int runPosition(const QStringList& args) {
    QCommandLineParser p;
    p.addOption(QCommandLineOption("gnss", "The GNSS receiver's serial port (NMEA 0183).", "port"));
    p.addOption(QCommandLineOption("baud", "Baud rate (default 9600).", "N"));
    p.addOption(QCommandLineOption("timeout", "Give up after this long without a fix (default 30).", "s"));
    p.addOption(QCommandLineOption("json", "Print the position as JSON."));
    if (!parseOrHelp(p, "position", args, "Wait for a fix from a GNSS receiver and print its position.")) return 0;
    if (!p.isSet("gnss")) throw UsageError{"--gnss PORT is required"};
    const qint32 baud = readBaud(p, "baud", 9600);
    const double timeout_s = p.isSet("timeout") ? readNumber(p, "timeout") : 30.0;
    if (!(timeout_s > 0 && timeout_s <= 3600)) throw UsageError{"--timeout: must be in (0, 3600] s"};

    devices::GnssState state;
    if (QString e = waitForGnssFix(p.value("gnss"), baud, timeout_s, state); !e.isEmpty())
        return failure("position", e);
    if (p.isSet("json")) printJson(positionJson(state, *state.position, p.value("gnss")));
    else printLine(positionText(state, *state.position));
    return 0;
}

}  // namespace nf::cli
