// JSON and CSV exports, and the repeatability figures.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QFile>

#include <charconv>
#include <cmath>

#include "app/report/report.h"
#include "core/atomic_file.h"
#include "core/constants.h"
#include "core/units.h"

namespace nf::report {
namespace {

// C-locale shortest round-trip text for a double (never a comma, whatever the locale).
QByteArray num(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return QByteArray(buf, static_cast<qsizetype>(r.ptr - buf));
}

// Fixed decimals, C locale: degrees to 1e-9 (3.6 uas), arcsec to 1e-3.
QByteArray fixed(double v, int decimals) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
    return QByteArray(buf, static_cast<qsizetype>(r.ptr - buf));
}

// RFC 4180: quote when the field holds a comma, quote, CR or LF; double the quotes.
QByteArray csvField(const QString& text) {
    QByteArray f = text.toUtf8();
    if (f.contains(',') || f.contains('"') || f.contains('\n') || f.contains('\r')) {
        f.replace("\"", "\"\"");
        f = '"' + f + '"';
    }
    return f;
}

// A device profile by name and hash; the built-in protocol says so rather than leaving the key out.
QJsonObject profileObject(const archive::ProfileIdentity& p) {
    if (p.isEmpty()) return QJsonObject{{"builtin", true}};
    return QJsonObject{{"name", p.name}, {"sha256", p.sha256}};
}

QJsonObject resultObject(const archive::ResultRecord& r) {
    QJsonObject o;
    o["id"] = r.id;
    o["created_utc"] = r.createdUtc.toString(Qt::ISODateWithMs);
    o["label"] = r.label;
    o["options"] = QJsonDocument::fromJson(r.optionsJson.toUtf8()).object();
    o["compensated"] = r.compensated;
    o["azimuth_deg"] = units::radToDeg(r.azimuth_rad);
    o["azimuth_dms"] = QString::fromStdString(units::formatAngle(r.azimuth_rad, units::AngleUnit::Dms, 2));
    o["azimuth_mil"] = units::radToMil(r.azimuth_rad);
    o["azimuth_mil6000"] = units::radToMil6000(r.azimuth_rad);
    o["sigma_arcsec"] = units::radToArcsec(r.sigma_rad);
    o["earth_rate_ratio"] = r.earthRateRatio;
    o["residual_rms_arcsec"] = units::radToArcsec(r.residualRms_rad);
    o["samples"] = static_cast<double>(r.samples);
    o["turns"] = r.turns;
    o["dropped_samples"] = static_cast<double>(r.droppedSamples);
    o["rate_stability"] = r.rateStability;
    o["tilt_arcsec"] = units::radToArcsec(r.tilt_rad);
    if (r.uncompensatedAzimuth_rad) o["uncompensated_azimuth_deg"] = units::radToDeg(*r.uncompensatedAzimuth_rad);
    if (r.uncompensatedSigma_rad) o["uncompensated_sigma_arcsec"] = units::radToArcsec(*r.uncompensatedSigma_rad);
    return o;
}

}  // namespace

Repeatability repeatability(const QList<ReportSession>& sessions) {
    Repeatability r;
    std::vector<double> az;
    for (const ReportSession& s : sessions)
        if (!s.results.isEmpty()) az.push_back(s.results.last().azimuth_rad);
    r.sessions = static_cast<int>(az.size());
    if (az.empty()) return r;
    // Circular mean, then deviations wrapped around it (azimuths near 0/360 stay together).
    double c = 0, s = 0;
    for (double a : az) {
        c += std::cos(a);
        s += std::sin(a);
    }
    r.mean_rad = units::wrapTwoPi(std::atan2(s, c));
    double sum2 = 0, lo = 0, hi = 0;
    for (double a : az) {
        const double d = units::wrapPi(a - r.mean_rad);
        sum2 += d * d;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    r.std_rad = az.size() > 1 ? std::sqrt(sum2 / static_cast<double>(az.size() - 1)) : 0.0;
    r.spread_rad = hi - lo;
    return r;
}

QByteArray sessionJson(const ReportSession& rs) {
    const archive::SessionRecord& s = rs.session;
    QJsonObject o;
    o["format"] = "northfinder-session";
    o["version"] = 1;
    o["id"] = s.id;
    o["uuid"] = s.uuid;
    o["created_utc"] = s.createdUtc.toString(Qt::ISODateWithMs);
    if (s.finishedUtc.isValid()) o["finished_utc"] = s.finishedUtc.toString(Qt::ISODateWithMs);
    o["state"] = archive::stateName(s.state);
    if (!s.failureReason.isEmpty()) o["reason"] = s.failureReason;
    o["site"] = s.siteName;
    o["latitude_deg"] = units::radToDeg(s.latitude_rad);
    o["station"] = s.stationId;
    o["operator"] = s.operatorName;
    o["notes"] = s.notes;
    QJsonObject plan;
    plan["duration_s"] = s.plan.duration_s;
    plan["table_rate_deg_s"] = units::radToDeg(s.plan.tableRate_rad_s);
    plan["direction"] = s.plan.direction;
    plan["reversal"] = s.plan.reversal;
    plan["whole_turns"] = s.plan.wholeTurns;
    plan["compensation"] = s.plan.compensation;
    o["plan"] = plan;
    if (rs.harmonics) {
        // Significant: the residuals carry the turntable's angle error (an uncalibrated turntable).
        QJsonObject h;
        h["tested"] = rs.harmonics->tested;
        h["significant"] = rs.harmonics->significant;
        h["statistic"] = rs.harmonics->statistic;
        h["threshold"] = rs.harmonics->threshold;
        h["false_alarm"] = rs.harmonics->falseAlarm;
        h["strongest_order"] = rs.harmonics->strongestOrder;
        h["strongest_amplitude_arcsec"] = units::radToArcsec(rs.harmonics->strongestAmplitude_rad);
        o["turntable_harmonics"] = h;
    }
    QJsonObject inst;
    inst["tilt_deg"] = units::radToDeg(s.instrument.tilt_rad);
    inst["scale_factor_arcsec_per_pulse"] = units::radToArcsec(s.instrument.scale_factor_rad);
    inst["sample_rate_hz"] = s.instrument.sample_rate_hz;
    inst["counts_per_turn"] = static_cast<double>(s.instrument.counts_per_turn);
    inst["turntable"] = s.turntableIdentity;
    inst["board"] = s.boardIdentity;
    inst["gyro_profile"] = profileObject(s.gyroProfile);
    inst["turntable_profile"] = profileObject(s.turntableProfile);
    o["instrument"] = inst;
    QJsonObject cal;
    cal["name"] = s.calibration.name;
    cal["sha256"] = s.calibration.sha256;
    o["calibration"] = cal;
    o["samples"] = static_cast<double>(s.sampleCount);
    QJsonArray results;
    for (const archive::ResultRecord& r : rs.results) results.append(resultObject(r));
    o["results"] = results;
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

QByteArray sessionsCsv(const QList<ReportSession>& sessions) {
    QByteArray out =
        "id,created_utc,site,station,operator,state,latitude_deg,compensated,azimuth_deg,sigma_arcsec,"
        "earth_rate_ratio,samples,dropped_samples\r\n";
    for (const ReportSession& rs : sessions) {
        const archive::SessionRecord& s = rs.session;
        out += QByteArray::number(s.id) + ',' + csvField(s.createdUtc.toString(Qt::ISODateWithMs)) + ',' +
               csvField(s.siteName) + ',' + csvField(s.stationId) + ',' + csvField(s.operatorName) + ',' +
               csvField(archive::stateName(s.state)) + ',' + fixed(units::radToDeg(s.latitude_rad), 9) + ',';
        if (rs.results.isEmpty()) {
            out += ",,,,,\r\n";
            continue;
        }
        const archive::ResultRecord& r = rs.results.last();
        out += QByteArray(r.compensated ? "true" : "false") + ',' + fixed(units::radToDeg(r.azimuth_rad), 9) + ',' +
               fixed(units::radToArcsec(r.sigma_rad), 3) + ',' + fixed(r.earthRateRatio, 6) + ',' +
               QByteArray::number(r.samples) + ',' + QByteArray::number(r.droppedSamples) + "\r\n";
    }
    return out;
}

QByteArray samplesCsv(std::span<const Sample> samples) {
    QByteArray out = "sequence,time_us,gyro_count,encoder_count,flags,temperature_c,tilt_x_rad,tilt_y_rad\r\n";
    out.reserve(static_cast<qsizetype>(samples.size() * 64 + 100));
    for (const Sample& s : samples) {
        out += QByteArray::number(s.sequence) + ',' + QByteArray::number(s.time_us) + ',' +
               QByteArray::number(s.gyro_count) + ',' + QByteArray::number(s.encoder_count) + ',' +
               QByteArray::number(s.flags) + ',' + num(static_cast<double>(s.temperature_c)) + ',' +
               num(static_cast<double>(s.tilt_x_rad)) + ',' + num(static_cast<double>(s.tilt_y_rad)) + "\r\n";
    }
    return out;
}

QString writeFile(const QString& path, const QByteArray& bytes) {
    const std::string e =
        writeFileAtomically(QFile::encodeName(path).toStdString(),
                            std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
    return QString::fromLocal8Bit(e.c_str());
}

}  // namespace nf::report
