// The operator's settings: a typed wrapper over QSettings (organization "NorthFinder",
// application "northfinder"). Values are stored in the units a person reads in the file
// (degrees, arcsec/pulse, deg/sqrt(h), deg/s) and converted to SI here. Every getter
// validates what it reads: a missing, unparsable or out-of-range value gives the default, so
// a hand-edited or corrupted settings file can never put an impossible value into a session.
// Setters refuse invalid values with a message naming the field and store nothing then.
#pragma once

#include "core/result_quality.h"

#include <QString>

#include <memory>
#include <optional>

#include "app/archive/office_uri.h"
#include "app/settings/stored_characterisation.h"
#include "core/params.h"
#include "core/units.h"
#include "devices/device_factory.h"

class QSettings;

namespace nf::op {

struct SiteSettings {
    QString name;
    double latitude_rad = 30.0 * nf::kDegToRad;  ///< the design brief's reference latitude
    double longitude_rad = 0.0;                  ///< east positive, [-180, 180] deg
    double height_m = 0.0;                       ///< ellipsoidal height, [-1000, 10000] m
    bool operator==(const SiteSettings&) const = default;
};

struct DeviceChoice {
    nf::devices::DeviceSettings::Backend backend = nf::devices::DeviceSettings::Backend::Simulated;
    QString turntablePort;
    qint32 turntableBaud = 115200;
    QString gyroPort;
    qint32 gyroBaud = 921600;  ///< 1 kHz frames need >= 460800 baud
    /// The board's frame profile and the turntable's device profile (files; "" = built-in).
    /// Paths only: a file that has gone is reported when the devices are created.
    QString gyroProfile;
    QString turntableProfile;
    // The simulator's truth (what a demonstration session should find).
    double simAzimuth_rad = 226.540 * nf::kDegToRad;          ///< the paper's reference azimuth
    double simArw_rad_sqrt_s = 0.003 * nf::kDegToRad / 60.0;  ///< 0.003 deg/sqrt(h)
    bool simEncoderError = false;  ///< the paper's eq. 12 encoder error (and its calibration) on the simulated table
    double simTimeScale = 1.0;     ///< simulated seconds per wall second, [0.1, 1000]
    bool operator==(const DeviceChoice&) const = default;
};

/// The GNSS receiver's port of the "Position from GNSS" dialog, remembered between uses.
struct GnssPortChoice {
    QString port;
    qint32 baud = 9600;
    bool operator==(const GnssPortChoice&) const = default;
};

struct SessionDefaults {
    double duration_s = 600.0;
    bool reversal = false;
    bool compensation = false;
    bool operator==(const SessionDefaults&) const = default;
};

enum class InstrumentField { Tilt, ScaleFactor, Arw, CountsPerTurn, SampleRate, TableRate };

/// "" or the message about one instrument field alone (the other fields at their defaults),
/// so a dialog can show each error next to its field.
[[nodiscard]] QString validateInstrumentField(InstrumentField field, const nf::Instrument& candidate);
/// "" or what is wrong with the site, naming the field.
[[nodiscard]] QString validate(const SiteSettings& site);
[[nodiscard]] QString validate(const DeviceChoice& devices);
[[nodiscard]] QString validate(const SessionDefaults& defaults);
/// "" or why `path` cannot be the archive location (empty, or not an absolute path).
[[nodiscard]] QString validateArchivePath(const QString& path);

class AppSettings {
public:
    /// The user's settings (QSettings("NorthFinder", "northfinder"), native format).
    AppSettings();
    /// Settings in an INI file: tests and portable installs.
    explicit AppSettings(const QString& iniPath);
    ~AppSettings();
    AppSettings(const AppSettings&) = delete;
    AppSettings& operator=(const AppSettings&) = delete;

    static constexpr const char* kOrganization = "NorthFinder";
    static constexpr const char* kApplication = "northfinder";

    /// The display units offered to the operator: deg, DMS, mil (6400), mil6000, gon.
    nf::units::AngleUnit angleUnit() const;
    [[nodiscard]] QString setAngleUnit(nf::units::AngleUnit unit);

    /// "system", "en" or "zh_CN".
    QString language() const;
    [[nodiscard]] QString setLanguage(const QString& language);

    /// Whether the live plots draw their lines with OpenGL. Off by default: under a software
    /// OpenGL (llvmpipe: VMs, remote desktops, many laptops) it cost a core per plot thread
    /// and left stale tick labels on screen; raster plots cost a few percent of one core.
    bool openGlPlots() const;
    void setOpenGlPlots(bool on);

    SiteSettings defaultSite() const;
    [[nodiscard]] QString setDefaultSite(const SiteSettings& site);

    /// The profile of a new installation: the library's defaults (the paper's instrument) with
    /// an ARW of 0.003 deg/sqrt(h), the design brief's example figure and the simulator's
    /// default gyro, so the planner shows an expected sigma from the first start.
    static nf::Instrument defaultInstrument();
    nf::Instrument instrument() const;
    [[nodiscard]] QString setInstrument(const nf::Instrument& instrument);

    /// The stored gyro characterisation (app/settings/stored_characterisation.h); nullopt when
    /// none was stored or the stored one is incomplete or invalid.
    std::optional<StoredCharacterisation> characterisation() const;
    [[nodiscard]] QString setCharacterisation(const StoredCharacterisation& characterisation);
    void clearCharacterisation();

    /// The archive file; defaultArchivePath() unless the operator chose another.
    QString archivePath() const;
    /// Archive::defaultPath(): QStandardPaths::AppDataLocation + "/archive.sqlite".
    static QString defaultArchivePath();
    [[nodiscard]] QString setArchivePath(const QString& path);

    /// The office archive's server (host, port, database, user); never a password, which libpq
    /// reads from ~/.pgpass. Empty fields when none was set.
    nf::archive::OfficeConnection officeConnection() const;
    /// "" or what is wrong with the fields (nothing is stored then).
    [[nodiscard]] QString setOfficeConnection(const nf::archive::OfficeConnection& office);
    /// No office archive any more.
    void clearOfficeConnection();

    QString lastCalibrationPath() const;
    void setLastCalibrationPath(const QString& path);
    QString lastExportFolder() const;
    void setLastExportFolder(const QString& folder);

    DeviceChoice devices() const;
    [[nodiscard]] QString setDevices(const DeviceChoice& devices);

    GnssPortChoice gnssPort() const;
    [[nodiscard]] QString setGnssPort(const GnssPortChoice& gnss);

    /// The quality gate's limits (quality/...): what makes a result invalid and a light red.
    nf::QualityLimits qualityLimits() const;
    [[nodiscard]] QString setQualityLimits(const nf::QualityLimits& limits);

    SessionDefaults sessionDefaults() const;
    [[nodiscard]] QString setSessionDefaults(const SessionDefaults& defaults);

    /// Write pending changes to storage now (QSettings also does it on destruction).
    void sync();
    /// The underlying store (tests corrupt values through it).
    QSettings& store() { return *settings_; }

private:
    double number(const char* key, double fallback, double lo, double hi) const;
    std::unique_ptr<QSettings> settings_;
};

}  // namespace nf::op
