#include "app/archive/column_values.h"

#include <QJsonDocument>

#include "app/archive/logging.h"
#include "core/recording/header_json.h"

namespace nf::archive {

// One fixed format, so that the text sorts in time order (listSessions orders by it).
QString toDbTime(const QDateTime& t) { return t.toUTC().toString(Qt::ISODateWithMs); }
QDateTime fromDbTime(const QVariant& v) {
    if (v.isNull()) return {};
    QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
    return t.isValid() ? t.toUTC() : QDateTime();
}
QDateTime nowUtc() { return QDateTime::currentDateTimeUtc(); }

// Qt binds a null QString as SQL NULL, which the NOT NULL text columns refuse; a
// default-constructed QString in a record means "empty".
QString text(const QString& s) { return s.isNull() ? QStringLiteral("") : s; }

QString jsonText(const QJsonObject& o) { return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)); }

// Missing keys take the default: a row written by an older program simply lacks them.
QJsonObject parseObject(const QString& text) {
    const QJsonDocument d = QJsonDocument::fromJson(text.toUtf8());
    return d.isObject() ? d.object() : QJsonObject();
}

QString planToJson(const AcquisitionPlan& p) {
    return jsonText(QJsonObject{{QStringLiteral("duration_s"), p.duration_s},
                                {QStringLiteral("sigma_target_rad"), p.sigmaTarget_rad},
                                {QStringLiteral("table_rate_rad_s"), p.tableRate_rad_s},
                                {QStringLiteral("direction"), p.direction},
                                {QStringLiteral("reversal"), p.reversal},
                                {QStringLiteral("whole_turns"), p.wholeTurns},
                                {QStringLiteral("compensation"), p.compensation}});
}

AcquisitionPlan planFromJson(const QString& text) {
    const QJsonObject o = parseObject(text);
    AcquisitionPlan p;
    p.duration_s = o.value(QLatin1String("duration_s")).toDouble(p.duration_s);
    p.sigmaTarget_rad = o.value(QLatin1String("sigma_target_rad")).toDouble(p.sigmaTarget_rad);
    p.tableRate_rad_s = o.value(QLatin1String("table_rate_rad_s")).toDouble(p.tableRate_rad_s);
    p.direction = o.value(QLatin1String("direction")).toInt(p.direction);
    p.reversal = o.value(QLatin1String("reversal")).toBool(p.reversal);
    p.wholeTurns = o.value(QLatin1String("whole_turns")).toBool(p.wholeTurns);
    p.compensation = o.value(QLatin1String("compensation")).toBool(p.compensation);
    return p;
}

Instrument instrumentFromColumn(const QString& text) {
    Instrument in;
    // A damaged column reads as the default instrument (as a missing key takes its default):
    // the session stays listable and its samples exportable.
    if (const std::string e = instrumentFromJson(text.toStdString(), in); !e.empty())
        qCWarning(lcArchive).noquote() << "the instrument_json column is damaged, the default instrument is shown:"
                                       << QString::fromStdString(e);
    return in;
}

namespace {

constexpr QLatin1String kGyroProfileKey("gyro_profile");
constexpr QLatin1String kTurntableProfileKey("turntable_profile");

ProfileIdentity profileFromColumn(const QString& text, QLatin1String key) {
    const QJsonObject p = parseObject(text).value(key).toObject();
    return {p.value(QLatin1String("name")).toString(), p.value(QLatin1String("sha256")).toString()};
}

}  // namespace

QString instrumentColumn(const Instrument& instrument, const ProfileIdentity& gyroProfile,
                         const ProfileIdentity& turntableProfile) {
    const QString core = QString::fromStdString(instrumentToJson(instrument));
    if (gyroProfile.isEmpty() && turntableProfile.isEmpty()) return core;
    QJsonObject o = parseObject(core);
    for (const auto& [key, p] :
         {std::pair{kGyroProfileKey, gyroProfile}, std::pair{kTurntableProfileKey, turntableProfile}})
        if (!p.isEmpty())
            o.insert(key, QJsonObject{{QStringLiteral("name"), p.name}, {QStringLiteral("sha256"), p.sha256}});
    return jsonText(o);
}

ProfileIdentity gyroProfileFromColumn(const QString& text) { return profileFromColumn(text, kGyroProfileKey); }

ProfileIdentity turntableProfileFromColumn(const QString& text) {
    return profileFromColumn(text, kTurntableProfileKey);
}

QVariant optionalReal(const std::optional<double>& v) {
    return v ? QVariant(*v) : QVariant(QMetaType::fromType<double>());
}
std::optional<double> realOrNull(const QVariant& v) {
    if (v.isNull()) return std::nullopt;
    return v.toDouble();
}

}  // namespace nf::archive
