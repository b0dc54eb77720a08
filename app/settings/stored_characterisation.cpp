#include "app/settings/stored_characterisation.h"

#include <QRegularExpression>
#include <QSettings>

#include <cmath>
#include <optional>
#include <utility>

#include "app/settings/app_settings.h"
#include "core/units.h"

namespace nf::op {
namespace {

// A figure's keys are "<group>/<name>" and "<group>/<name>_low", "_high", "_resolved".
constexpr const char* kGroup = "characterisation";
constexpr const char* kArw = "arw_deg_per_sqrt_h";
constexpr const char* kBias = "bias_instability_deg_h";
constexpr const char* kRrw = "rate_random_walk_deg_h_per_sqrt_s";
constexpr const char* kDuration = "duration_s";
constexpr const char* kDate = "date_utc";
constexpr const char* kSha = "sha256";

// rad/s (and rad/sqrt(s), rad/s/sqrt(s)) per unit of the file.
const double kArwUnit = nf::units::degPerSqrtHourToRadPerSqrtSec(1.0);
const double kBiasUnit = nf::units::degPerHourToRadPerSec(1.0);

QString figureProblem(const char* name, const nf::NoiseFigure& f) {
    if (!std::isfinite(f.value) || !std::isfinite(f.low) || !std::isfinite(f.high))
        return QStringLiteral("characterisation %1: not a finite number").arg(QLatin1String(name));
    if (!(0.0 <= f.low && f.low <= f.value && f.value <= f.high))
        return QStringLiteral("characterisation %1: the interval [%2, %3] does not hold the value %4 (or is negative)")
            .arg(QLatin1String(name))
            .arg(f.low)
            .arg(f.high)
            .arg(f.value);
    return {};
}

void writeFigure(QSettings& s, const char* name, const nf::NoiseFigure& f, double unit) {
    const QString k = QStringLiteral("%1/%2").arg(QLatin1String(kGroup), QLatin1String(name));
    s.setValue(k, f.value / unit);
    s.setValue(k + QStringLiteral("_low"), f.low / unit);
    s.setValue(k + QStringLiteral("_high"), f.high / unit);
    s.setValue(k + QStringLiteral("_resolved"), f.resolved);
}

// False when a key is missing or not a number.
bool readFigure(const QSettings& s, const char* name, nf::NoiseFigure& f, double unit) {
    const QString k = QStringLiteral("%1/%2").arg(QLatin1String(kGroup), QLatin1String(name));
    bool ok[3] = {};
    f.value = s.value(k).toDouble(&ok[0]) * unit;
    f.low = s.value(k + QStringLiteral("_low")).toDouble(&ok[1]) * unit;
    f.high = s.value(k + QStringLiteral("_high")).toDouble(&ok[2]) * unit;
    f.resolved = s.value(k + QStringLiteral("_resolved")).toBool();
    return ok[0] && ok[1] && ok[2];
}

QString key(const char* name) { return QStringLiteral("%1/%2").arg(QLatin1String(kGroup), QLatin1String(name)); }

}  // namespace

QString validate(const StoredCharacterisation& c) {
    for (const auto& [name, f] :
         {std::pair{kArw, c.fit.arw}, std::pair{kBias, c.fit.biasInstability}, std::pair{kRrw, c.fit.rateRandomWalk}})
        if (QString e = figureProblem(name, f); !e.isEmpty()) return e;
    if (!(c.fit.arw.high > 0))
        return QStringLiteral("characterisation %1: no positive value or upper bound").arg(QLatin1String(kArw));
    if (!(c.duration_s > 0) || !std::isfinite(c.duration_s))
        return QStringLiteral("characterisation duration: must be positive (found %1 s)").arg(c.duration_s);
    if (!c.date.isValid()) return QStringLiteral("characterisation date: missing or not a date");
    static const QRegularExpression hex(QStringLiteral("^[0-9a-f]{64}$"));
    if (!hex.match(c.sha256).hasMatch())
        return QStringLiteral("characterisation sha256: expected 64 lower-case hex digits (found \"%1\")")
            .arg(c.sha256);
    return {};
}

std::optional<StoredCharacterisation> AppSettings::characterisation() const {
    const QSettings& s = *settings_;
    StoredCharacterisation c;
    if (!readFigure(s, kArw, c.fit.arw, kArwUnit) || !readFigure(s, kBias, c.fit.biasInstability, kBiasUnit) ||
        !readFigure(s, kRrw, c.fit.rateRandomWalk, kBiasUnit))
        return std::nullopt;
    bool ok = false;
    c.duration_s = s.value(key(kDuration)).toDouble(&ok);
    c.date = QDateTime::fromString(s.value(key(kDate)).toString(), Qt::ISODate);
    c.sha256 = s.value(key(kSha)).toString();
    // A record edited by hand into something impossible is no record: the profile's typed ARW
    // then counts, as before any characterisation.
    if (!ok || !validate(c).isEmpty()) return std::nullopt;
    return c;
}

QString AppSettings::setCharacterisation(const StoredCharacterisation& c) {
    if (QString e = validate(c); !e.isEmpty()) return e;
    QSettings& s = *settings_;
    s.remove(QLatin1String(kGroup));
    writeFigure(s, kArw, c.fit.arw, kArwUnit);
    writeFigure(s, kBias, c.fit.biasInstability, kBiasUnit);
    writeFigure(s, kRrw, c.fit.rateRandomWalk, kBiasUnit);
    s.setValue(key(kDuration), c.duration_s);
    s.setValue(key(kDate), c.date.toUTC().toString(Qt::ISODate));
    s.setValue(key(kSha), c.sha256);
    return {};
}

void AppSettings::clearCharacterisation() { settings_->remove(QLatin1String(kGroup)); }

}  // namespace nf::op
