#include "app/settings/app_settings.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>

#include <cmath>

#include "app/archive/archive.h"
#include "core/constants.h"
#include "qt_wait.h"

namespace {

using nf::op::AppSettings;
using nf::units::AngleUnit;
using nf::units::degToRad;

class AppSettingsTest : public ::testing::Test {
protected:
    void SetUp() override {
        nf::test::qtApp();
        ASSERT_TRUE(dir_.isValid());
        ini_ = dir_.filePath(QStringLiteral("settings.ini"));
    }
    QTemporaryDir dir_;
    QString ini_;
};

TEST_F(AppSettingsTest, EmptyStoreGivesTheDefaults) {
    AppSettings s(ini_);
    EXPECT_EQ(s.angleUnit(), AngleUnit::Degrees);
    EXPECT_EQ(s.language(), QStringLiteral("system"));
    EXPECT_EQ(s.defaultSite(), nf::op::SiteSettings{});
    EXPECT_NEAR(s.defaultSite().latitude_rad, degToRad(30.0), 1e-15);
    const nf::Instrument d = AppSettings::defaultInstrument(), in = s.instrument();
    EXPECT_NEAR(in.tilt_rad, d.tilt_rad, 1e-15);
    EXPECT_NEAR(in.scale_factor_rad, d.scale_factor_rad, 1e-20);
    EXPECT_EQ(in.counts_per_turn, d.counts_per_turn);
    EXPECT_EQ(in.sample_rate_hz, d.sample_rate_hz);
    EXPECT_NEAR(in.table_rate_rad_s, d.table_rate_rad_s, 1e-15);
    EXPECT_EQ(in.arw_rad_sqrt_s, d.arw_rad_sqrt_s);
    EXPECT_EQ(s.archivePath(), nf::archive::Archive::defaultPath());
    EXPECT_TRUE(s.archivePath().endsWith(QStringLiteral("/archive.sqlite")));
    EXPECT_EQ(s.devices(), nf::op::DeviceChoice{});
    EXPECT_EQ(s.devices().backend, nf::devices::DeviceSettings::Backend::Simulated);
    // A new installation's profile knows its gyro's noise: the simulator's default.
    EXPECT_GT(in.arw_rad_sqrt_s, 0.0);
    EXPECT_DOUBLE_EQ(in.arw_rad_sqrt_s, s.devices().simArw_rad_sqrt_s);
    EXPECT_EQ(s.sessionDefaults(), nf::op::SessionDefaults{});
    EXPECT_EQ(s.lastCalibrationPath(), QString());
    EXPECT_EQ(s.lastExportFolder(), QString());
}

TEST_F(AppSettingsTest, EverythingRoundTripsThroughTheFile) {
    nf::op::SiteSettings site{QStringLiteral("Pillar 7 \u5317"), degToRad(-33.25), degToRad(151.5), 42.5};
    nf::Instrument in;
    in.tilt_rad = degToRad(25.0);
    in.scale_factor_rad = nf::units::arcsecToRad(0.5);
    in.arw_rad_sqrt_s = nf::units::degPerSqrtHourToRadPerSqrtSec(0.002);
    in.counts_per_turn = 1 << 20;
    in.sample_rate_hz = 500.0;
    in.table_rate_rad_s = degToRad(6.0);
    nf::op::DeviceChoice dev;
    dev.backend = nf::devices::DeviceSettings::Backend::Serial;
    dev.turntablePort = QStringLiteral("/dev/ttyUSB0");
    dev.turntableBaud = 57600;
    dev.gyroPort = QStringLiteral("/dev/pts/7");
    dev.gyroBaud = 460800;
    dev.gyroProfile = QStringLiteral("/data/profiles/board \u677f.json");  // a path with a space and CJK
    dev.turntableProfile = QStringLiteral("/data/profiles/drive.json");
    dev.simAzimuth_rad = degToRad(12.5);
    dev.simArw_rad_sqrt_s = nf::units::degPerSqrtHourToRadPerSqrtSec(0.0005);
    dev.simEncoderError = true;  // not the default
    dev.simTimeScale = 60.0;     // the simulator speed is remembered
    const nf::op::SessionDefaults session{1200.0, true, true};
    {
        AppSettings s(ini_);
        EXPECT_EQ(s.setAngleUnit(AngleUnit::Gon), QString());
        EXPECT_EQ(s.setLanguage(QStringLiteral("zh_CN")), QString());
        EXPECT_EQ(s.setDefaultSite(site), QString());
        EXPECT_EQ(s.setInstrument(in), QString());
        EXPECT_EQ(s.setArchivePath(dir_.filePath(QStringLiteral("a/../sessions.sqlite"))), QString());
        s.setLastCalibrationPath(QStringLiteral("/data/cal.json"));
        s.setLastExportFolder(QStringLiteral("/data/reports"));
        EXPECT_EQ(s.setDevices(dev), QString());
        EXPECT_EQ(s.setSessionDefaults(session), QString());
        s.sync();
    }
    AppSettings s(ini_);
    EXPECT_EQ(s.angleUnit(), AngleUnit::Gon);
    EXPECT_EQ(s.language(), QStringLiteral("zh_CN"));
    const nf::op::SiteSettings back = s.defaultSite();
    EXPECT_EQ(back.name, site.name);
    EXPECT_NEAR(back.latitude_rad, site.latitude_rad, 1e-15);
    EXPECT_NEAR(back.longitude_rad, site.longitude_rad, 1e-15);
    EXPECT_EQ(back.height_m, 42.5);
    const nf::Instrument ib = s.instrument();
    EXPECT_NEAR(ib.tilt_rad, in.tilt_rad, 1e-15);
    EXPECT_NEAR(ib.scale_factor_rad / in.scale_factor_rad, 1.0, 1e-14);
    EXPECT_NEAR(ib.arw_rad_sqrt_s / in.arw_rad_sqrt_s, 1.0, 1e-14);
    EXPECT_EQ(ib.counts_per_turn, in.counts_per_turn);
    EXPECT_EQ(ib.sample_rate_hz, 500.0);
    EXPECT_NEAR(ib.table_rate_rad_s, in.table_rate_rad_s, 1e-15);
    EXPECT_EQ(s.archivePath(), dir_.filePath(QStringLiteral("sessions.sqlite")));
    EXPECT_EQ(s.lastCalibrationPath(), QStringLiteral("/data/cal.json"));
    EXPECT_EQ(s.lastExportFolder(), QStringLiteral("/data/reports"));
    const nf::op::DeviceChoice db = s.devices();
    EXPECT_EQ(db.backend, dev.backend);
    EXPECT_EQ(db.turntablePort, dev.turntablePort);
    EXPECT_EQ(db.turntableBaud, 57600);
    EXPECT_EQ(db.gyroPort, dev.gyroPort);
    EXPECT_EQ(db.gyroBaud, 460800);
    EXPECT_EQ(db.gyroProfile, dev.gyroProfile);
    EXPECT_EQ(db.turntableProfile, dev.turntableProfile);
    EXPECT_NEAR(db.simAzimuth_rad, dev.simAzimuth_rad, 1e-15);
    EXPECT_NEAR(db.simArw_rad_sqrt_s / dev.simArw_rad_sqrt_s, 1.0, 1e-14);
    EXPECT_TRUE(db.simEncoderError);
    EXPECT_EQ(s.sessionDefaults(), session);

    // The file is for people too: degrees with a '.' decimal point, whatever the locale.
    QFile f(ini_);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    EXPECT_TRUE(text.contains("latitude_deg=-33.25")) << text.toStdString();
    EXPECT_TRUE(text.contains("angle_unit=gon")) << text.toStdString();
}

// Choosing the built-in protocols again ("") replaces remembered profile files: a stale path
// must not come back at the next start.
TEST_F(AppSettingsTest, BuiltInProfilesReplaceRememberedFiles) {
    nf::op::DeviceChoice dev;
    dev.gyroProfile = QStringLiteral("/data/board.json");
    dev.turntableProfile = QStringLiteral("/data/drive.json");
    {
        AppSettings s(ini_);
        ASSERT_EQ(s.setDevices(dev), QString());
        s.sync();
    }
    EXPECT_EQ(AppSettings(ini_).devices().gyroProfile, dev.gyroProfile);
    EXPECT_EQ(AppSettings(ini_).devices().turntableProfile, dev.turntableProfile);
    dev.gyroProfile.clear();
    dev.turntableProfile.clear();
    {
        AppSettings s(ini_);
        ASSERT_EQ(s.setDevices(dev), QString());
        s.sync();
    }
    EXPECT_TRUE(AppSettings(ini_).devices().gyroProfile.isEmpty());
    EXPECT_TRUE(AppSettings(ini_).devices().turntableProfile.isEmpty());
}

TEST_F(AppSettingsTest, BadStoredValuesFallBackToDefaults) {
    {
        QSettings raw(ini_, QSettings::IniFormat);
        raw.setValue("general/angle_unit", "furlong");
        raw.setValue("general/language", "fr");
        raw.setValue("site/latitude_deg", "95");
        raw.setValue("site/longitude_deg", "east");
        raw.setValue("site/height_m", "nan");
        raw.setValue("instrument/tilt_deg", "30,5");  // a decimal comma is not a number here
        raw.setValue("instrument/scale_factor_arcsec_per_pulse", "-1");
        raw.setValue("instrument/counts_per_turn", "12.5");
        raw.setValue("instrument/arw_deg_per_sqrt_h", "inf");
        raw.setValue("archive/path", "relative/archive.sqlite");
        raw.setValue("devices/backend", "usb");
        raw.setValue("devices/gyro_baud", "-9600");
        raw.setValue("simulator/true_azimuth_deg", "360");
        raw.setValue("simulator/encoder_error", "maybe");
        raw.setValue("session/duration_s", "0");
        raw.setValue("session/reversal", "yes please");
        raw.sync();
    }
    AppSettings s(ini_);
    EXPECT_EQ(s.angleUnit(), AngleUnit::Degrees);
    EXPECT_EQ(s.language(), QStringLiteral("system"));
    EXPECT_EQ(s.defaultSite(), nf::op::SiteSettings{});
    const nf::Instrument d = AppSettings::defaultInstrument(), in = s.instrument();
    EXPECT_NEAR(in.tilt_rad, d.tilt_rad, 1e-15);
    EXPECT_NEAR(in.scale_factor_rad, d.scale_factor_rad, 1e-20);
    EXPECT_EQ(in.counts_per_turn, d.counts_per_turn);
    EXPECT_EQ(in.arw_rad_sqrt_s, d.arw_rad_sqrt_s);
    EXPECT_EQ(s.archivePath(), nf::archive::Archive::defaultPath());
    EXPECT_EQ(s.devices(), nf::op::DeviceChoice{});
    EXPECT_EQ(s.sessionDefaults(), nf::op::SessionDefaults{});

    // A unit that exists but is no display unit is refused on read too.
    s.store().setValue("general/angle_unit", "arcsec");
    EXPECT_EQ(s.angleUnit(), AngleUnit::Degrees);
}

TEST_F(AppSettingsTest, FieldsInRangeThatContradictEachOtherGiveTheDefaultInstrument) {
    QSettings raw(ini_, QSettings::IniFormat);
    raw.setValue("instrument/table_rate_deg_s", "360");
    raw.setValue("instrument/sample_rate_hz", "1");  // 360 deg per sample: ambiguous
    raw.sync();
    AppSettings s(ini_);
    EXPECT_EQ(s.instrument().sample_rate_hz, nf::Instrument{}.sample_rate_hz);
    EXPECT_NEAR(s.instrument().table_rate_rad_s, nf::Instrument{}.table_rate_rad_s, 1e-15);
}

TEST_F(AppSettingsTest, SettersRefuseNamingTheFieldAndStoreNothing) {
    AppSettings s(ini_);
    nf::op::SiteSettings site;
    site.latitude_rad = degToRad(90.0);
    EXPECT_NE(s.setDefaultSite(site).indexOf(QStringLiteral("latitude")), -1);
    site.latitude_rad = degToRad(10.0);
    site.longitude_rad = degToRad(200.0);
    EXPECT_EQ(s.setDefaultSite(site), QStringLiteral("longitude: 200 deg is outside [-180, 180] deg"));
    site.longitude_rad = 0.0;
    site.height_m = 1e5;
    EXPECT_NE(s.setDefaultSite(site).indexOf(QStringLiteral("height")), -1);
    EXPECT_NEAR(s.defaultSite().latitude_rad, degToRad(30.0), 1e-15);

    nf::Instrument in;
    in.tilt_rad = degToRad(95.0);
    EXPECT_EQ(s.setInstrument(in), QStringLiteral("tilt: 95 deg is outside [0, 89] deg"));
    EXPECT_NEAR(s.instrument().tilt_rad, nf::Instrument{}.tilt_rad, 1e-15);

    EXPECT_EQ(s.setLanguage(QStringLiteral("fr")),
              QStringLiteral("language: expected \"system\", \"en\" or \"zh_CN\" (found \"fr\")"));
    EXPECT_EQ(s.setArchivePath(QStringLiteral("rel/a.sqlite")),
              QStringLiteral("archive location: must be an absolute path (found \"rel/a.sqlite\")"));
    EXPECT_EQ(s.setArchivePath(QStringLiteral("  ")), QStringLiteral("archive location: empty"));
    EXPECT_NE(s.setAngleUnit(AngleUnit::Radians), QString());
    nf::op::DeviceChoice dev;
    dev.gyroBaud = 0;
    EXPECT_NE(s.setDevices(dev).indexOf(QStringLiteral("gyro baud rate")), -1);
    dev = {};
    dev.simAzimuth_rad = degToRad(360.0);
    EXPECT_NE(s.setDevices(dev).indexOf(QStringLiteral("simulator true azimuth")), -1);
    EXPECT_NE(s.setSessionDefaults({0.5, false, false}).indexOf(QStringLiteral("duration")), -1);
    s.sync();
    EXPECT_FALSE(QFile::exists(ini_) && QFile(ini_).size() > 0);  // nothing was written
}

TEST_F(AppSettingsTest, FieldValidationNamesOnlyThatField) {
    nf::Instrument bad;
    bad.tilt_rad = degToRad(-1.0);
    bad.sample_rate_hz = 0.0;
    EXPECT_EQ(nf::op::validateInstrumentField(nf::op::InstrumentField::Tilt, bad),
              QStringLiteral("tilt: -1 deg is outside [0, 89] deg"));
    EXPECT_NE(nf::op::validateInstrumentField(nf::op::InstrumentField::SampleRate, bad)
                  .indexOf(QStringLiteral("sample rate")),
              -1);
    EXPECT_EQ(nf::op::validateInstrumentField(nf::op::InstrumentField::ScaleFactor, bad), QString());
    EXPECT_EQ(nf::op::validateInstrumentField(nf::op::InstrumentField::CountsPerTurn, bad), QString());
}

TEST_F(AppSettingsTest, DefaultConstructorUsesTheApplicationsOwnStore) {
    // QSettings::setPath redirects the user scope into the temporary directory (hermetic).
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.path());
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir_.path());
    {
        AppSettings s;
        EXPECT_EQ(s.setLanguage(QStringLiteral("en")), QString());
        s.sync();
        EXPECT_TRUE(s.store().fileName().startsWith(dir_.path())) << s.store().fileName().toStdString();
        EXPECT_TRUE(s.store().fileName().contains(QStringLiteral("NorthFinder/northfinder")));
    }
    AppSettings again;
    EXPECT_EQ(again.language(), QStringLiteral("en"));
}

// A file of an earlier version kept the unit under [%General] (QSettings' spelling of a group
// "general"): it is still read, and writing moves it to [display] without a second section.
// The 6000-mil circle is a display unit beside NATO's 6400, stored by its own name.
TEST_F(AppSettingsTest, SixThousandMilCircleIsADisplayUnit) {
    {
        AppSettings s(ini_);
        EXPECT_EQ(s.setAngleUnit(AngleUnit::Mil6000), QString());
        s.sync();
    }
    EXPECT_EQ(AppSettings(ini_).angleUnit(), AngleUnit::Mil6000);
    QFile f(ini_);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(f.readAll()).contains(QStringLiteral("angle_unit=mil6000")));
}

TEST_F(AppSettingsTest, UnitOfAnEarlierVersionIsReadAndMovedOutOfGeneral) {
    {
        QFile f(ini_);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("[%General]\nangle_unit=gon\nlanguage=zh_CN\n");
    }
    {
        AppSettings s(ini_);
        EXPECT_EQ(s.angleUnit(), AngleUnit::Gon);
        EXPECT_EQ(s.language(), QStringLiteral("zh_CN"));
        EXPECT_EQ(s.setAngleUnit(AngleUnit::Mil), QString());
        EXPECT_EQ(s.setLanguage(QStringLiteral("en")), QString());
        s.sync();
    }
    QFile f(ini_);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(f.readAll());
    EXPECT_FALSE(text.contains(QStringLiteral("General"))) << text.toStdString();
    AppSettings s(ini_);
    EXPECT_EQ(s.angleUnit(), AngleUnit::Mil);
    EXPECT_EQ(s.language(), QStringLiteral("en"));
}

}  // namespace

namespace {

TEST_F(AppSettingsTest, QualityLimitsRoundTripAndBadValuesFallBack) {
    AppSettings s(ini_);
    const nf::QualityLimits d = s.qualityLimits();
    EXPECT_DOUBLE_EQ(d.earthRateTolerance, nf::QualityLimits{}.earthRateTolerance);
    nf::QualityLimits l;
    l.earthRateTolerance = 0.3;
    l.residualFactor = 5.0;
    l.sigmaFactor = 4.0;
    EXPECT_EQ(s.setQualityLimits(l), QString());
    EXPECT_DOUBLE_EQ(s.qualityLimits().earthRateTolerance, 0.3);
    EXPECT_DOUBLE_EQ(s.qualityLimits().residualFactor, 5.0);
    EXPECT_DOUBLE_EQ(s.qualityLimits().sigmaFactor, 4.0);
    l.sigmaFactor = 0.5;  // refused, nothing changes
    EXPECT_FALSE(s.setQualityLimits(l).isEmpty());
    EXPECT_DOUBLE_EQ(s.qualityLimits().sigmaFactor, 4.0);
    s.store().setValue("quality/max_earth_rate_error", "banana");
    EXPECT_DOUBLE_EQ(s.qualityLimits().earthRateTolerance, nf::QualityLimits{}.earthRateTolerance);
}

TEST_F(AppSettingsTest, TheSimulatorStartsWithAnIdealEncoder) {
    AppSettings s(ini_);
    EXPECT_FALSE(s.devices().simEncoderError);
}

}  // namespace
