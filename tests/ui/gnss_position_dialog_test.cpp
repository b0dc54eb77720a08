// The "Position from GNSS…" dialog offscreen over a fake receiver: Accept only with a usable
// fix, the port remembered, failures shown and nothing taken; and the settings dialog's site
// taking the accepted position.
#include "ui/gnss_position_dialog.h"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>

#include "core/units.h"
#include "gui_app.h"
#include "ui/job_station_fields.h"
#include "ui/settings_dialog.h"

namespace nf::ui {
namespace {

using devices::GnssPosition;
using devices::GnssState;

class FakeReceiver : public devices::GnssReceiver {
public:
    bool refuseOpen = false;
    GnssState s;
    devices::GnssCounters c;
    bool open(QString* error) override {
        if (refuseOpen) {
            *error = QStringLiteral("/dev/ttyFAKE: no such device");
            return false;
        }
        return open_ = true;
    }
    void close() override { open_ = false; }
    bool isOpen() const override { return open_; }
    GnssState state() const override { return s; }
    devices::GnssCounters counters() const override { return c; }
    QString description() const override { return QStringLiteral("fake"); }
    void say(const GnssState& state) {
        s = state;
        emit updated();
    }

private:
    bool open_ = false;
};

GnssState fixAt(double latDeg, double lonDeg) {
    GnssState s;
    s.receiving = true;
    s.quality = gnss::FixQuality::RtkFixed;
    s.satellites = 14;
    s.hdop = 0.7;
    GnssPosition p;
    p.latitude_rad = units::degToRad(latDeg);
    p.longitude_rad = units::degToRad(lonDeg);
    p.mslHeight_m = 40.0;
    p.geoidSeparation_m = -12.5;
    s.position = p;
    s.fixAge_s = 0.4;
    return s;
}

class GnssPositionDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        test::guiApp();
        ASSERT_TRUE(dir_.isValid());
        settings_ = std::make_unique<op::AppSettings>(dir_.filePath("settings.ini"));
    }
    devices::GnssReceiverFactory factory() {
        return [this](const QString& port, qint32 baud) {
            opened_ << QStringLiteral("%1@%2").arg(port).arg(baud);
            auto r = std::make_unique<FakeReceiver>();
            r->refuseOpen = refuseOpen_;
            fake_ = r.get();
            return r;
        };
    }
    template <class W>
    W* child(QWidget& d, const char* name) {
        auto* w = d.findChild<W*>(QString::fromLatin1(name));
        EXPECT_NE(w, nullptr) << name;
        return w;
    }
    void openOn(GnssPositionDialog& d, const QString& port, const QString& baud) {
        child<QComboBox>(d, "gnssPort")->setCurrentText(port);
        child<QComboBox>(d, "gnssBaud")->setCurrentText(baud);
        child<QPushButton>(d, "gnssOpen")->click();
    }
    QTemporaryDir dir_;
    std::unique_ptr<op::AppSettings> settings_;
    QStringList opened_;
    FakeReceiver* fake_ = nullptr;
    bool refuseOpen_ = false;
};

TEST_F(GnssPositionDialogTest, WithoutAFixAcceptStaysDisabledAndNoPositionShows) {
    GnssPositionDialog d(*settings_, factory());
    EXPECT_FALSE(d.acceptButton()->isEnabled());
    openOn(d, "/dev/ttyFAKE", "9600");
    ASSERT_NE(fake_, nullptr);
    GnssState noFix;
    noFix.receiving = true;
    noFix.satellites = 3;
    fake_->say(noFix);
    EXPECT_EQ(child<QLabel>(d, "gnssQuality")->text(), "no fix");
    EXPECT_EQ(child<QLabel>(d, "gnssSatellites")->text(), "3");
    EXPECT_EQ(child<QLabel>(d, "gnssLatitude")->text(), QStringLiteral("–"));
    EXPECT_FALSE(d.acceptButton()->isEnabled());
    // A position without a fix (a receiver's stale one) is not offered either.
    GnssState stale = fixAt(30.5, 114.3);
    stale.quality = gnss::FixQuality::None;
    fake_->say(stale);
    EXPECT_FALSE(d.acceptButton()->isEnabled());
    EXPECT_EQ(child<QLabel>(d, "gnssLatitude")->text(), QStringLiteral("–"));
}

TEST_F(GnssPositionDialogTest, AFixIsShownAndAcceptedWithTheEllipsoidalHeight) {
    GnssPositionDialog d(*settings_, factory());
    openOn(d, "/dev/ttyFAKE", "9600");
    fake_->say(fixAt(30.5, 114.3));
    EXPECT_EQ(child<QLabel>(d, "gnssQuality")->text(), "RTK fixed");
    EXPECT_EQ(child<QLabel>(d, "gnssSatellites")->text(), "14");
    EXPECT_EQ(child<QLabel>(d, "gnssHdop")->text(), "0.7");
    EXPECT_TRUE(child<QLabel>(d, "gnssLatitude")->text().startsWith(QStringLiteral("30.50000000°")));
    EXPECT_TRUE(child<QLabel>(d, "gnssHeight")->text().startsWith("27.50 m ellipsoidal"));
    ASSERT_TRUE(d.acceptButton()->isEnabled());
    d.acceptButton()->click();
    EXPECT_EQ(d.result(), QDialog::Accepted);
    ASSERT_TRUE(d.acceptedPosition());
    EXPECT_DOUBLE_EQ(units::radToDeg(d.acceptedPosition()->latitude_rad), 30.5);
    EXPECT_DOUBLE_EQ(*GnssPositionDialog::siteHeight(*d.acceptedPosition()), 40.0 - 12.5);  // h = H + N
}

TEST_F(GnssPositionDialogTest, WithoutGeoidSeparationTheSiteTakesTheSeaLevelHeight) {
    GnssPosition p;
    p.mslHeight_m = 40.0;
    EXPECT_DOUBLE_EQ(*GnssPositionDialog::siteHeight(p), 40.0);
    EXPECT_FALSE(GnssPositionDialog::siteHeight(GnssPosition{}));
}

TEST_F(GnssPositionDialogTest, LosingOrAgingTheFixDisablesAccept) {
    GnssPositionDialog d(*settings_, factory());
    openOn(d, "/dev/ttyFAKE", "9600");
    fake_->say(fixAt(30.5, 114.3));
    ASSERT_TRUE(d.acceptButton()->isEnabled());
    GnssState old = fixAt(30.5, 114.3);
    old.fixAge_s = devices::kMaxGnssFixAge_s + 1.0;
    fake_->say(old);
    EXPECT_FALSE(d.acceptButton()->isEnabled());
    fake_->say(fixAt(30.5, 114.3));
    GnssState lost;
    lost.receiving = true;
    fake_->say(lost);
    EXPECT_FALSE(d.acceptButton()->isEnabled());
    d.accept();  // even called directly, nothing is taken
    EXPECT_FALSE(d.acceptedPosition());
}

TEST_F(GnssPositionDialogTest, ThePortAndBaudAreRememberedOnceOpened) {
    {
        GnssPositionDialog d(*settings_, factory());
        openOn(d, "/dev/ttyGNSS", "38400");
    }
    EXPECT_EQ(opened_, QStringList{"/dev/ttyGNSS@38400"});
    EXPECT_EQ(settings_->gnssPort(), (op::GnssPortChoice{"/dev/ttyGNSS", 38400}));
    GnssPositionDialog again(*settings_, factory());
    EXPECT_EQ(child<QComboBox>(again, "gnssPort")->currentText(), "/dev/ttyGNSS");
    EXPECT_EQ(child<QComboBox>(again, "gnssBaud")->currentText(), "38400");
}

TEST_F(GnssPositionDialogTest, APortThatWillNotOpenOrABadBaudIsSaidAndNothingIsRemembered) {
    refuseOpen_ = true;
    GnssPositionDialog d(*settings_, factory());
    openOn(d, "/dev/ttyFAKE", "9600");
    EXPECT_TRUE(child<QLabel>(d, "gnssStatus")->text().contains("/dev/ttyFAKE: no such device"));
    EXPECT_FALSE(d.acceptButton()->isEnabled());
    openOn(d, "/dev/ttyFAKE", "96k");
    EXPECT_TRUE(child<QLabel>(d, "gnssStatus")->text().contains("'96k'"));
    EXPECT_EQ(opened_.size(), 1);  // the bad baud rate never reached a port
    EXPECT_EQ(settings_->gnssPort(), op::GnssPortChoice{});
}

TEST_F(GnssPositionDialogTest, TheSettingsDialogsSiteTakesTheAcceptedPosition) {
    SettingsDialog s(*settings_);
    s.setGnssReceiverFactory(factory());
    ASSERT_NE(s.gnssButton(), nullptr);
    s.gnssButton()->click();
    auto* d = s.findChild<GnssPositionDialog*>();
    ASSERT_NE(d, nullptr);
    openOn(*d, "/dev/ttyFAKE", "9600");
    fake_->say(fixAt(-33.8568, 151.2153));
    d->acceptButton()->click();
    EXPECT_DOUBLE_EQ(child<QLineEdit>(s, "latitude")->text().toDouble(), -33.8568);
    EXPECT_DOUBLE_EQ(child<QLineEdit>(s, "longitude")->text().toDouble(), 151.2153);
    EXPECT_DOUBLE_EQ(child<QDoubleSpinBox>(s, "height")->value(), 27.5);
    EXPECT_TRUE(s.firstError().isEmpty()) << s.firstError().toStdString();
}

TEST_F(GnssPositionDialogTest, AJobStationTakesTheAcceptedPosition) {
    StationFields f;
    f.setRole(QStringLiteral("Station"));
    f.nameEdit()->setText(QStringLiteral("K1"));
    f.offerGnss(*settings_, factory());
    ASSERT_NE(f.gnssButton(), nullptr);

    // Without a fix nothing can be accepted and the station keeps no position.
    f.gnssButton()->click();
    auto* d = f.findChild<GnssPositionDialog*>();
    ASSERT_NE(d, nullptr);
    openOn(*d, "/dev/ttyFAKE", "9600");
    GnssState noFix = fixAt(-33.8568, 151.2153);
    noFix.quality = gnss::FixQuality::None;
    fake_->say(noFix);
    EXPECT_FALSE(d->acceptButton()->isEnabled());
    d->reject();
    EXPECT_FALSE(f.hasPosition());

    // With a fix: latitude, longitude and the ellipsoidal height (40 m + (−12.5 m) geoid).
    f.gnssButton()->click();
    d = f.findChild<GnssPositionDialog*>();
    ASSERT_NE(d, nullptr);
    openOn(*d, "/dev/ttyFAKE", "9600");
    fake_->say(fixAt(-33.8568, 151.2153));
    d->acceptButton()->click();
    EXPECT_TRUE(f.hasPosition());
    runs::StationEntry e;
    ASSERT_EQ(f.read(e).toStdString(), std::string("Station CRS code: enter a code such as EPSG:4547."))
        << "a position needs its map grid";
    f.crsEdit()->setText(QStringLiteral("EPSG:32756"));
    ASSERT_EQ(f.read(e), QString());
    ASSERT_TRUE(e.geodetic.has_value());
    EXPECT_NEAR(units::radToDeg(e.geodetic->latitude_rad), -33.8568, 1e-9);
    EXPECT_NEAR(units::radToDeg(e.geodetic->longitude_rad), 151.2153, 1e-9);
    EXPECT_DOUBLE_EQ(e.geodetic->height_m, 27.5);
}

}  // namespace
}  // namespace nf::ui
