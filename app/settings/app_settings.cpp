#include "app/settings/app_settings.h"

#include <QDir>
#include <QSettings>
#include <QVariant>

#include <algorithm>
#include <cmath>
#include <string_view>

#include "app/archive/archive.h"

namespace nf::op {
namespace {

using nf::units::AngleUnit;
using Backend = nf::devices::DeviceSettings::Backend;

// Keys, in the units a person reads in the file.
// Not "general/...": QSettings' INI format reserves the section [General] for keys without a
// group and writes a group "general" as [%General], which it reads back as "General/". A
// store then held both spellings, wrote two [%General] sections, and a restart read the
// stale one (a unit chosen with Ctrl+4 came back as degrees).
constexpr const char* kAngleUnit = "display/angle_unit";
constexpr const char* kLanguage = "display/language";
// Where earlier versions kept them (read when the new key is missing, removed on write).
constexpr const char* kLegacyGroups[] = {"general/", "General/"};

QVariant withLegacy(const QSettings& s, const char* key) {
    const QString k = QLatin1String(key);
    if (s.contains(k)) return s.value(k);
    const QString leaf = k.section(QLatin1Char('/'), 1);
    for (const char* g : kLegacyGroups)
        if (s.contains(QLatin1String(g) + leaf)) return s.value(QLatin1String(g) + leaf);
    return {};
}

void setWithoutLegacy(QSettings& s, const char* key, const QVariant& value) {
    const QString leaf = QString::fromLatin1(key).section(QLatin1Char('/'), 1);
    for (const char* g : kLegacyGroups) s.remove(QLatin1String(g) + leaf);
    s.setValue(QLatin1String(key), value);
}
constexpr const char* kOpenGlPlots = "display/opengl_plots";
constexpr const char* kSiteName = "site/name";
constexpr const char* kSiteLatitude = "site/latitude_deg";
constexpr const char* kSiteLongitude = "site/longitude_deg";
constexpr const char* kSiteHeight = "site/height_m";
constexpr const char* kTilt = "instrument/tilt_deg";
constexpr const char* kScaleFactor = "instrument/scale_factor_arcsec_per_pulse";
constexpr const char* kArw = "instrument/arw_deg_per_sqrt_h";
constexpr const char* kCounts = "instrument/counts_per_turn";
constexpr const char* kSampleRate = "instrument/sample_rate_hz";
constexpr const char* kTableRate = "instrument/table_rate_deg_s";
constexpr const char* kArchivePath = "archive/path";
constexpr const char* kOfficeHost = "office/host";
constexpr const char* kOfficePort = "office/port";
constexpr const char* kOfficeDatabase = "office/database";
constexpr const char* kOfficeUser = "office/user";
constexpr const char* kLastCalibration = "paths/last_calibration";
// The same key as ui/export_dialogs.h kLastExportFolderKey (the save dialogs write it).
constexpr const char* kLastExport = "export/lastFolder";
constexpr const char* kBackend = "devices/backend";
constexpr const char* kTurntablePort = "devices/turntable_port";
constexpr const char* kTurntableBaud = "devices/turntable_baud";
constexpr const char* kGyroPort = "devices/gyro_port";
constexpr const char* kGyroBaud = "devices/gyro_baud";
constexpr const char* kGyroProfile = "devices/gyro_profile";
constexpr const char* kTurntableProfile = "devices/turntable_profile";
constexpr const char* kGnssPort = "gnss/port";
constexpr const char* kGnssBaud = "gnss/baud";
constexpr const char* kSimAzimuth = "simulator/true_azimuth_deg";
constexpr const char* kSimArw = "simulator/arw_deg_per_sqrt_h";
constexpr const char* kMaxEarthRateError = "quality/max_earth_rate_error";
constexpr const char* kMaxResidualFactor = "quality/max_residual_factor";
constexpr const char* kMaxSigmaFactor = "quality/max_sigma_factor";
constexpr const char* kSimEncoderError = "simulator/encoder_error";
constexpr const char* kSimTimeScale = "simulator/time_scale";
constexpr const char* kDuration = "session/duration_s";
constexpr const char* kReversal = "session/reversal";
constexpr const char* kCompensation = "session/compensation";

constexpr qint32 kMaxBaud = 12'000'000;

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

QString outOfRange(const QString& field, double v, double lo, double hi, const QString& unit) {
    if (!std::isfinite(v)) return field + QStringLiteral(": not a finite number");
    return QStringLiteral("%1: %2 %3 is outside [%4, %5] %3").arg(field).arg(v).arg(unit).arg(lo).arg(hi);
}

// QVariant::toBool() calls any non-empty text except "0"/"false" true; a typo must not.
bool flag(const QSettings& s, const char* key, bool fallback) {
    const QVariant v = s.value(QLatin1String(key));
    if (!v.isValid()) return fallback;
    if (v.typeId() == QMetaType::Bool) return v.toBool();
    const QString t = v.toString().trimmed().toLower();
    if (t == QLatin1String("true") || t == QLatin1String("1")) return true;
    if (t == QLatin1String("false") || t == QLatin1String("0")) return false;
    return fallback;
}

qint64 integer(const QSettings& s, const char* key, qint64 fallback, qint64 lo, qint64 hi) {
    const QVariant v = s.value(QLatin1String(key));
    if (!v.isValid()) return fallback;
    bool ok = false;
    const qint64 n = v.toString().trimmed().toLongLong(&ok);
    return ok && n >= lo && n <= hi ? n : fallback;
}

bool displayUnit(AngleUnit u) {
    return u == AngleUnit::Degrees || u == AngleUnit::Dms || u == AngleUnit::Mil || u == AngleUnit::Mil6000 ||
           u == AngleUnit::Gon;
}

bool knownLanguage(const QString& l) {
    return l == QLatin1String("system") || l == QLatin1String("en") || l == QLatin1String("zh_CN");
}

}  // namespace

QString validateInstrumentField(InstrumentField field, const nf::Instrument& c) {
    nf::Instrument one;  // defaults are valid, so only the copied field can fail
    switch (field) {
    case InstrumentField::Tilt: one.tilt_rad = c.tilt_rad; break;
    case InstrumentField::ScaleFactor: one.scale_factor_rad = c.scale_factor_rad; break;
    case InstrumentField::Arw: one.arw_rad_sqrt_s = c.arw_rad_sqrt_s; break;
    case InstrumentField::CountsPerTurn: one.counts_per_turn = c.counts_per_turn; break;
    case InstrumentField::SampleRate: one.sample_rate_hz = c.sample_rate_hz; break;
    case InstrumentField::TableRate: one.table_rate_rad_s = c.table_rate_rad_s; break;
    }
    return fromStd(nf::validate(one));
}

QString validate(const SiteSettings& site) {
    nf::Site s;
    s.latitude_rad = site.latitude_rad;
    if (std::string e = nf::validate(s); !e.empty()) return fromStd(e);
    const double lonDeg = nf::units::radToDeg(site.longitude_rad);
    if (!within(lonDeg, -180.0, 180.0))
        return outOfRange(QStringLiteral("longitude"), lonDeg, -180, 180, QStringLiteral("deg"));
    if (!within(site.height_m, -1000.0, 10000.0))
        return outOfRange(QStringLiteral("height"), site.height_m, -1000, 10000, QStringLiteral("m"));
    return {};
}

QString validate(const DeviceChoice& d) {
    if (d.turntableBaud <= 0 || d.turntableBaud > kMaxBaud)
        return outOfRange(QStringLiteral("turntable baud rate"), d.turntableBaud, 1, kMaxBaud, QStringLiteral("Bd"));
    if (d.gyroBaud <= 0 || d.gyroBaud > kMaxBaud)
        return outOfRange(QStringLiteral("gyro baud rate"), d.gyroBaud, 1, kMaxBaud, QStringLiteral("Bd"));
    const double azDeg = nf::units::radToDeg(d.simAzimuth_rad);
    if (!(std::isfinite(azDeg) && azDeg >= 0.0 && azDeg < 360.0))
        return std::isfinite(azDeg)
                   ? QStringLiteral("simulator true azimuth: %1 deg is outside [0, 360) deg").arg(azDeg)
                   : QStringLiteral("simulator true azimuth: not a finite number");
    const double arw = nf::units::radPerSqrtSecToDegPerSqrtHour(d.simArw_rad_sqrt_s);
    if (!within(arw, 0.0, 10.0))
        return outOfRange(QStringLiteral("simulator ARW"), arw, 0, 10, QStringLiteral("deg/sqrt(h)"));
    if (!within(d.simTimeScale, 0.1, 1000.0))
        return outOfRange(QStringLiteral("simulator speed"), d.simTimeScale, 0.1, 1000, QStringLiteral("x real time"));
    return {};
}

QString validate(const SessionDefaults& d) {
    if (!within(d.duration_s, 1.0, 86400.0))
        return outOfRange(QStringLiteral("duration"), d.duration_s, 1, 86400, QStringLiteral("s"));
    return {};
}

AppSettings::AppSettings()
    : settings_(std::make_unique<QSettings>(QString::fromLatin1(kOrganization), QString::fromLatin1(kApplication))) {}

AppSettings::AppSettings(const QString& iniPath)
    : settings_(std::make_unique<QSettings>(iniPath, QSettings::IniFormat)) {}

AppSettings::~AppSettings() = default;

double AppSettings::number(const char* key, double fallback, double lo, double hi) const {
    const QVariant v = settings_->value(QLatin1String(key));
    if (!v.isValid()) return fallback;
    bool ok = true;
    // QString::toDouble is C-locale whatever the desktop's language.
    const double d = v.typeId() == QMetaType::Double ? v.toDouble() : v.toString().trimmed().toDouble(&ok);
    return ok && within(d, lo, hi) ? d : fallback;
}

AngleUnit AppSettings::angleUnit() const {
    const std::string text = withLegacy(*settings_, kAngleUnit).toString().toStdString();
    const auto u = nf::units::parseAngleUnit(text);
    return u && displayUnit(*u) ? *u : AngleUnit::Degrees;
}

QString AppSettings::setAngleUnit(AngleUnit unit) {
    if (!displayUnit(unit)) return QStringLiteral("angle unit: only deg, dms, mil and gon are display units");
    setWithoutLegacy(*settings_, kAngleUnit,
                     QString::fromLatin1(nf::units::angleUnitName(unit).data(),
                                         static_cast<qsizetype>(nf::units::angleUnitName(unit).size())));
    return {};
}

QString AppSettings::language() const {
    const QString l = withLegacy(*settings_, kLanguage).toString();
    return knownLanguage(l) ? l : QStringLiteral("system");
}

QString AppSettings::setLanguage(const QString& language) {
    if (!knownLanguage(language))
        return QStringLiteral("language: expected \"system\", \"en\" or \"zh_CN\" (found \"%1\")").arg(language);
    setWithoutLegacy(*settings_, kLanguage, language);
    return {};
}

bool AppSettings::openGlPlots() const { return flag(*settings_, kOpenGlPlots, false); }

void AppSettings::setOpenGlPlots(bool on) { settings_->setValue(QLatin1String(kOpenGlPlots), on); }

SiteSettings AppSettings::defaultSite() const {
    const SiteSettings d;
    SiteSettings s;
    s.name = settings_->value(QLatin1String(kSiteName), d.name).toString();
    s.latitude_rad = nf::units::degToRad(number(kSiteLatitude, nf::units::radToDeg(d.latitude_rad), -89.0, 89.0));
    s.longitude_rad = nf::units::degToRad(number(kSiteLongitude, 0.0, -180.0, 180.0));
    s.height_m = number(kSiteHeight, d.height_m, -1000.0, 10000.0);
    return s;
}

QString AppSettings::setDefaultSite(const SiteSettings& site) {
    if (QString e = validate(site); !e.isEmpty()) return e;
    settings_->setValue(QLatin1String(kSiteName), site.name);
    settings_->setValue(QLatin1String(kSiteLatitude), nf::units::radToDeg(site.latitude_rad));
    settings_->setValue(QLatin1String(kSiteLongitude), nf::units::radToDeg(site.longitude_rad));
    settings_->setValue(QLatin1String(kSiteHeight), site.height_m);
    return {};
}

nf::QualityLimits AppSettings::qualityLimits() const {
    const nf::QualityLimits d;
    nf::QualityLimits l;
    // number() falls back to the default for a value out of these ranges (those of validate()).
    l.earthRateTolerance = number(kMaxEarthRateError, d.earthRateTolerance, 0.001, 0.999);
    l.residualFactor = number(kMaxResidualFactor, d.residualFactor, 1.001, 1000.0);
    l.sigmaFactor = number(kMaxSigmaFactor, d.sigmaFactor, 1.001, 1000.0);
    l.earthRateWarning = std::min(d.earthRateWarning, l.earthRateTolerance / 2);
    l.residualWarning = std::min(d.residualWarning, (1.0 + l.residualFactor) / 2);
    l.sigmaWarning = std::min(d.sigmaWarning, (1.0 + l.sigmaFactor) / 2);
    return l;
}

QString AppSettings::setQualityLimits(const nf::QualityLimits& limits) {
    if (std::string e = nf::validate(limits); !e.empty()) return QString::fromStdString(e);
    settings_->setValue(QLatin1String(kMaxEarthRateError), limits.earthRateTolerance);
    settings_->setValue(QLatin1String(kMaxResidualFactor), limits.residualFactor);
    settings_->setValue(QLatin1String(kMaxSigmaFactor), limits.sigmaFactor);
    return {};
}

nf::Instrument AppSettings::defaultInstrument() {
    nf::Instrument d;
    d.arw_rad_sqrt_s = nf::units::degPerSqrtHourToRadPerSqrtSec(0.003);
    return d;
}

nf::Instrument AppSettings::instrument() const {
    using namespace nf::units;
    const nf::Instrument d = defaultInstrument();
    nf::Instrument in;
    in.tilt_rad = degToRad(number(kTilt, radToDeg(d.tilt_rad), 0.0, 89.0));
    in.scale_factor_rad = arcsecToRad(number(kScaleFactor, radToArcsec(d.scale_factor_rad), 1e-6, 1e3));
    in.arw_rad_sqrt_s =
        degPerSqrtHourToRadPerSqrtSec(number(kArw, radPerSqrtSecToDegPerSqrtHour(d.arw_rad_sqrt_s), 0.0, 10.0));
    in.counts_per_turn = integer(*settings_, kCounts, d.counts_per_turn, 360, qint64{1} << 31);
    in.sample_rate_hz = number(kSampleRate, d.sample_rate_hz, 1.0, 100000.0);
    in.table_rate_rad_s = degPerSecToRadPerSec(number(kTableRate, radToDeg(d.table_rate_rad_s), 0.01, 360.0));
    // Each field is in range; a combination (rate / sample rate) may still be refused.
    return nf::validate(in).empty() ? in : d;
}

QString AppSettings::setInstrument(const nf::Instrument& in) {
    using namespace nf::units;
    if (std::string e = nf::validate(in); !e.empty()) return fromStd(e);
    settings_->setValue(QLatin1String(kTilt), radToDeg(in.tilt_rad));
    settings_->setValue(QLatin1String(kScaleFactor), radToArcsec(in.scale_factor_rad));
    settings_->setValue(QLatin1String(kArw), radPerSqrtSecToDegPerSqrtHour(in.arw_rad_sqrt_s));
    settings_->setValue(QLatin1String(kCounts), static_cast<qlonglong>(in.counts_per_turn));
    settings_->setValue(QLatin1String(kSampleRate), in.sample_rate_hz);
    settings_->setValue(QLatin1String(kTableRate), radToDeg(in.table_rate_rad_s));
    return {};
}

QString AppSettings::archivePath() const {
    const QString p = settings_->value(QLatin1String(kArchivePath)).toString();
    return !p.isEmpty() && QDir::isAbsolutePath(p) ? p : nf::archive::Archive::defaultPath();
}

QString AppSettings::defaultArchivePath() { return nf::archive::Archive::defaultPath(); }

QString validateArchivePath(const QString& path) {
    if (path.trimmed().isEmpty()) return QStringLiteral("archive location: empty");
    if (!QDir::isAbsolutePath(path))
        return QStringLiteral("archive location: must be an absolute path (found \"%1\")").arg(path);
    return {};
}

QString AppSettings::setArchivePath(const QString& path) {
    if (QString e = validateArchivePath(path); !e.isEmpty()) return e;
    settings_->setValue(QLatin1String(kArchivePath), QDir::cleanPath(path));
    return {};
}

nf::archive::OfficeConnection AppSettings::officeConnection() const {
    nf::archive::OfficeConnection c;
    c.host = settings_->value(QLatin1String(kOfficeHost)).toString();
    bool ok = false;
    const int port = settings_->value(QLatin1String(kOfficePort)).toInt(&ok);
    if (ok && port >= 1 && port <= 65535) c.port = port;
    c.database = settings_->value(QLatin1String(kOfficeDatabase)).toString();
    c.user = settings_->value(QLatin1String(kOfficeUser)).toString();
    return c;
}

QString AppSettings::setOfficeConnection(const nf::archive::OfficeConnection& office) {
    if (QString e = nf::archive::validateOfficeConnection(office); !e.isEmpty())
        return QStringLiteral("office archive: %1").arg(e);
    settings_->setValue(QLatin1String(kOfficeHost), office.host);
    settings_->setValue(QLatin1String(kOfficePort), office.port);
    settings_->setValue(QLatin1String(kOfficeDatabase), office.database);
    settings_->setValue(QLatin1String(kOfficeUser), office.user);
    return {};
}

void AppSettings::clearOfficeConnection() {
    for (const char* key : {kOfficeHost, kOfficePort, kOfficeDatabase, kOfficeUser})
        settings_->remove(QLatin1String(key));
}

QString AppSettings::lastCalibrationPath() const {
    return settings_->value(QLatin1String(kLastCalibration)).toString();
}
void AppSettings::setLastCalibrationPath(const QString& path) {
    settings_->setValue(QLatin1String(kLastCalibration), path);
}
QString AppSettings::lastExportFolder() const { return settings_->value(QLatin1String(kLastExport)).toString(); }
void AppSettings::setLastExportFolder(const QString& folder) {
    settings_->setValue(QLatin1String(kLastExport), folder);
}

DeviceChoice AppSettings::devices() const {
    using namespace nf::units;
    const DeviceChoice d;
    DeviceChoice c;
    const QString backend = settings_->value(QLatin1String(kBackend)).toString();
    c.backend = backend == QLatin1String("serial") ? Backend::Serial : Backend::Simulated;
    c.turntablePort = settings_->value(QLatin1String(kTurntablePort)).toString();
    c.gyroPort = settings_->value(QLatin1String(kGyroPort)).toString();
    c.turntableBaud = static_cast<qint32>(integer(*settings_, kTurntableBaud, d.turntableBaud, 1, kMaxBaud));
    c.gyroBaud = static_cast<qint32>(integer(*settings_, kGyroBaud, d.gyroBaud, 1, kMaxBaud));
    c.gyroProfile = settings_->value(QLatin1String(kGyroProfile)).toString();
    c.turntableProfile = settings_->value(QLatin1String(kTurntableProfile)).toString();
    const double az = number(kSimAzimuth, radToDeg(d.simAzimuth_rad), 0.0, 360.0);
    c.simAzimuth_rad = az < 360.0 ? degToRad(az) : d.simAzimuth_rad;
    c.simArw_rad_sqrt_s =
        degPerSqrtHourToRadPerSqrtSec(number(kSimArw, radPerSqrtSecToDegPerSqrtHour(d.simArw_rad_sqrt_s), 0.0, 10.0));
    c.simEncoderError = flag(*settings_, kSimEncoderError, d.simEncoderError);
    c.simTimeScale = number(kSimTimeScale, d.simTimeScale, 0.1, 1000.0);
    return c;
}

QString AppSettings::setDevices(const DeviceChoice& c) {
    using namespace nf::units;
    if (QString e = validate(c); !e.isEmpty()) return e;
    settings_->setValue(QLatin1String(kBackend),
                        c.backend == Backend::Serial ? QStringLiteral("serial") : QStringLiteral("simulator"));
    settings_->setValue(QLatin1String(kTurntablePort), c.turntablePort);
    settings_->setValue(QLatin1String(kTurntableBaud), c.turntableBaud);
    settings_->setValue(QLatin1String(kGyroPort), c.gyroPort);
    settings_->setValue(QLatin1String(kGyroBaud), c.gyroBaud);
    settings_->setValue(QLatin1String(kGyroProfile), c.gyroProfile);
    settings_->setValue(QLatin1String(kTurntableProfile), c.turntableProfile);
    settings_->setValue(QLatin1String(kSimAzimuth), radToDeg(c.simAzimuth_rad));
    settings_->setValue(QLatin1String(kSimArw), radPerSqrtSecToDegPerSqrtHour(c.simArw_rad_sqrt_s));
    settings_->setValue(QLatin1String(kSimEncoderError), c.simEncoderError);
    settings_->setValue(QLatin1String(kSimTimeScale), c.simTimeScale);
    return {};
}

GnssPortChoice AppSettings::gnssPort() const {
    const GnssPortChoice d;
    return {settings_->value(QLatin1String(kGnssPort)).toString(),
            static_cast<qint32>(integer(*settings_, kGnssBaud, d.baud, 1, kMaxBaud))};
}

QString AppSettings::setGnssPort(const GnssPortChoice& g) {
    if (g.baud <= 0 || g.baud > kMaxBaud)
        return outOfRange(QStringLiteral("GNSS baud rate"), g.baud, 1, kMaxBaud, QStringLiteral("Bd"));
    settings_->setValue(QLatin1String(kGnssPort), g.port);
    settings_->setValue(QLatin1String(kGnssBaud), g.baud);
    return {};
}

SessionDefaults AppSettings::sessionDefaults() const {
    const SessionDefaults d;
    SessionDefaults s;
    s.duration_s = number(kDuration, d.duration_s, 1.0, 86400.0);
    s.reversal = flag(*settings_, kReversal, d.reversal);
    s.compensation = flag(*settings_, kCompensation, d.compensation);
    return s;
}

QString AppSettings::setSessionDefaults(const SessionDefaults& s) {
    if (QString e = validate(s); !e.isEmpty()) return e;
    settings_->setValue(QLatin1String(kDuration), s.duration_s);
    settings_->setValue(QLatin1String(kReversal), s.reversal);
    settings_->setValue(QLatin1String(kCompensation), s.compensation);
    return {};
}

void AppSettings::sync() { settings_->sync(); }

}  // namespace nf::op
