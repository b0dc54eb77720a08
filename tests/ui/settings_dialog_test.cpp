// The settings dialog offscreen: it shows what AppSettings holds, checks every entry as it is
// typed (errors next to the field, OK disabled), writes on OK and says what changed.
#include "ui/settings_dialog.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>

#include <cmath>

#include "core/units.h"

namespace nf::ui {
namespace {

QApplication& app() {
    static int argc = 1;
    static char name[] = "settings_dialog_test";
    static char* argv[] = {name, nullptr};
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication* a = new QApplication(argc, argv);
    return *a;
}

class SettingsDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        app();
        ASSERT_TRUE(dir_.isValid());
        ini_ = dir_.filePath(QStringLiteral("settings.ini"));
    }
    QLineEdit* edit(SettingsDialog& d, const char* name) {
        auto* e = d.findChild<QLineEdit*>(QString::fromLatin1(name));
        EXPECT_NE(e, nullptr) << name;
        return e;
    }
    QLabel* message(SettingsDialog& d, const char* name) {
        auto* l = d.findChild<QLabel*>(QString::fromLatin1(name));
        EXPECT_NE(l, nullptr) << name;
        return l;
    }
    QTemporaryDir dir_;
    QString ini_;
};

TEST_F(SettingsDialogTest, ShowsTheStoredValues) {
    nf::op::AppSettings settings(ini_);
    nf::op::SiteSettings site{QStringLiteral("Pillar 7"), units::degToRad(-33.25), units::degToRad(151.5), 42.0};
    ASSERT_EQ(settings.setDefaultSite(site), QString());
    SettingsDialog d(settings);
    EXPECT_EQ(edit(d, "siteName")->text(), QStringLiteral("Pillar 7"));
    EXPECT_EQ(edit(d, "latitude")->text(), QStringLiteral("-33.25"));
    EXPECT_EQ(edit(d, "longitude")->text(), QStringLiteral("151.5"));
    EXPECT_EQ(d.findChild<QDoubleSpinBox*>(QStringLiteral("height"))->value(), 42.0);
    EXPECT_EQ(edit(d, "tilt")->text(), QStringLiteral("30"));
    EXPECT_EQ(edit(d, "scaleFactor")->text(), QStringLiteral("0.466"));
    EXPECT_EQ(edit(d, "countsPerTurn")->text(), QStringLiteral("16777216"));
    EXPECT_EQ(edit(d, "sampleRate")->text(), QStringLiteral("1000"));
    EXPECT_EQ(edit(d, "tableRate")->text(), QStringLiteral("10"));
    EXPECT_EQ(edit(d, "archivePath")->text(), nf::op::AppSettings::defaultArchivePath());
    EXPECT_TRUE(d.okButton()->isEnabled());
    EXPECT_EQ(d.firstError(), QString());
    // The latitude is read back in DMS so the operator sees how it was understood.
    EXPECT_EQ(message(d, "latitudeError")->text(),
              QString::fromStdString(units::formatLatitude(units::degToRad(-33.25))));
}

TEST_F(SettingsDialogTest, BadEntriesShowNextToTheFieldAndDisableOk) {
    nf::op::AppSettings settings(ini_);
    SettingsDialog d(settings);
    d.show();

    edit(d, "latitude")->setText(QStringLiteral("95"));
    EXPECT_FALSE(d.okButton()->isEnabled());
    EXPECT_TRUE(message(d, "latitudeError")->text().startsWith(QStringLiteral("latitude: 95 deg is outside")))
        << message(d, "latitudeError")->text().toStdString();
    EXPECT_FALSE(message(d, "latitudeError")->isHidden());
    edit(d, "latitude")->setText(QStringLiteral("thirty"));
    EXPECT_FALSE(d.okButton()->isEnabled());
    EXPECT_FALSE(message(d, "latitudeError")->text().isEmpty());
    edit(d, "latitude")->setText(QStringLiteral("30\u00b030'00\"N"));
    EXPECT_TRUE(d.okButton()->isEnabled()) << d.firstError().toStdString();
    EXPECT_EQ(message(d, "latitudeError")->text(),
              QString::fromStdString(units::formatLatitude(units::degToRad(30.5))));

    edit(d, "tilt")->setText(QStringLiteral("95"));
    EXPECT_EQ(message(d, "tiltError")->text(), QStringLiteral("tilt: 95 deg is outside [0, 89] deg"));
    EXPECT_FALSE(d.okButton()->isEnabled());
    edit(d, "tilt")->setText(QStringLiteral("30"));
    edit(d, "countsPerTurn")->setText(QStringLiteral("12.5"));
    EXPECT_FALSE(message(d, "countsPerTurnError")->text().isEmpty());
    EXPECT_FALSE(d.okButton()->isEnabled());
    edit(d, "countsPerTurn")->setText(QStringLiteral("100"));
    EXPECT_TRUE(message(d, "countsPerTurnError")->text().contains(QStringLiteral("encoder counts per turn")));
    edit(d, "countsPerTurn")->setText(QStringLiteral("1048576"));
    edit(d, "scaleFactor")->setText(QStringLiteral("0,466"));  // a decimal comma
    EXPECT_FALSE(message(d, "scaleFactorError")->text().isEmpty());
    edit(d, "scaleFactor")->setText(QStringLiteral("0.466"));
    EXPECT_TRUE(d.okButton()->isEnabled()) << d.firstError().toStdString();

    // Fields valid alone, impossible together: the combined message, OK disabled.
    edit(d, "tableRate")->setText(QStringLiteral("360"));
    edit(d, "sampleRate")->setText(QStringLiteral("1"));
    EXPECT_TRUE(message(d, "instrumentError")->text().contains(QStringLiteral("sample rate")))
        << message(d, "instrumentError")->text().toStdString();
    EXPECT_FALSE(d.okButton()->isEnabled());
    edit(d, "sampleRate")->setText(QStringLiteral("1000"));
    EXPECT_TRUE(message(d, "instrumentError")->text().isEmpty());

    edit(d, "archivePath")->setText(QStringLiteral("relative/archive.sqlite"));
    EXPECT_TRUE(message(d, "archivePathError")->text().contains(QStringLiteral("absolute path")));
    EXPECT_FALSE(d.okButton()->isEnabled());

    // OK is refused while an entry is bad, and nothing is written.
    d.accept();
    EXPECT_TRUE(d.isVisible());
    EXPECT_FALSE(d.changes().any());
    nf::op::AppSettings reread(ini_);
    EXPECT_NEAR(reread.defaultSite().latitude_rad, units::degToRad(30.0), 1e-15);

    d.findChild<QTabWidget*>()->setCurrentIndex(2);
    edit(d, "tilt")->setText(QStringLiteral("95"));
    const QString png = QString::fromStdString(testing::TempDir()) + QStringLiteral("nf_settings_dialog_errors.png");
    EXPECT_TRUE(d.grab().save(png));
}

TEST_F(SettingsDialogTest, OkWritesAndReportsWhatChanged) {
    nf::op::AppSettings settings(ini_);
    SettingsDialog d(settings);
    QSignalSpy language(&d, &SettingsDialog::languageChanged);
    QSignalSpy unit(&d, &SettingsDialog::angleUnitChanged);
    QSignalSpy archive(&d, &SettingsDialog::archivePathChanged);
    QSignalSpy site(&d, &SettingsDialog::siteChanged);
    QSignalSpy instrument(&d, &SettingsDialog::instrumentChanged);

    auto* unitBox = d.findChild<QComboBox*>(QStringLiteral("angleUnit"));
    unitBox->setCurrentIndex(unitBox->findData(static_cast<int>(units::AngleUnit::Mil)));
    auto* languageBox = d.findChild<QComboBox*>(QStringLiteral("language"));
    languageBox->setCurrentIndex(languageBox->findData(QStringLiteral("zh_CN")));
    edit(d, "siteName")->setText(QStringLiteral("Roof"));
    edit(d, "latitude")->setText(QStringLiteral("45 30 0 S"));
    edit(d, "longitude")->setText(QStringLiteral("120W"));
    const QString archivePath = dir_.filePath(QStringLiteral("elsewhere.sqlite"));
    edit(d, "archivePath")->setText(archivePath);
    ASSERT_TRUE(d.okButton()->isEnabled()) << d.firstError().toStdString();
    d.okButton()->click();

    EXPECT_EQ(d.result(), QDialog::Accepted);
    EXPECT_TRUE(d.changes().language);
    EXPECT_TRUE(d.changes().angleUnit);
    EXPECT_TRUE(d.changes().site);
    EXPECT_TRUE(d.changes().archivePath);
    EXPECT_FALSE(d.changes().instrument);
    ASSERT_EQ(language.count(), 1);
    EXPECT_EQ(language.at(0).at(0).toString(), QStringLiteral("zh_CN"));
    ASSERT_EQ(unit.count(), 1);
    EXPECT_EQ(unit.at(0).at(0).value<units::AngleUnit>(), units::AngleUnit::Mil);
    ASSERT_EQ(archive.count(), 1);
    EXPECT_EQ(archive.at(0).at(0).toString(), archivePath);
    EXPECT_EQ(site.count(), 1);
    EXPECT_EQ(instrument.count(), 0);

    nf::op::AppSettings reread(ini_);
    EXPECT_EQ(reread.angleUnit(), units::AngleUnit::Mil);
    EXPECT_EQ(reread.language(), QStringLiteral("zh_CN"));
    EXPECT_EQ(reread.defaultSite().name, QStringLiteral("Roof"));
    EXPECT_NEAR(reread.defaultSite().latitude_rad, units::degToRad(-45.5), 1e-12);
    EXPECT_NEAR(reread.defaultSite().longitude_rad, units::degToRad(-120.0), 1e-12);
    EXPECT_EQ(reread.archivePath(), archivePath);
}

TEST_F(SettingsDialogTest, InstrumentChangeAndNoChange) {
    nf::op::AppSettings settings(ini_);
    {
        SettingsDialog d(settings);
        d.okButton()->click();  // nothing edited: nothing changed
        EXPECT_EQ(d.result(), QDialog::Accepted);
        EXPECT_FALSE(d.changes().any());
    }
    SettingsDialog d(settings);
    QSignalSpy instrument(&d, &SettingsDialog::instrumentChanged);
    edit(d, "tilt")->setText(QStringLiteral("25\u00b030'"));
    edit(d, "arw")->setText(QStringLiteral("0.0005"));
    d.okButton()->click();
    EXPECT_TRUE(d.changes().instrument);
    EXPECT_FALSE(d.changes().site);
    EXPECT_EQ(instrument.count(), 1);
    EXPECT_NEAR(settings.instrument().tilt_rad, units::degToRad(25.5), 1e-12);
    EXPECT_NEAR(settings.instrument().arw_rad_sqrt_s, units::degPerSqrtHourToRadPerSqrtSec(0.0005), 1e-18);
}

TEST_F(SettingsDialogTest, CancelWritesNothing) {
    nf::op::AppSettings settings(ini_);
    SettingsDialog d(settings);
    edit(d, "latitude")->setText(QStringLiteral("10"));
    d.reject();
    EXPECT_FALSE(d.changes().any());
    EXPECT_NEAR(settings.defaultSite().latitude_rad, units::degToRad(30.0), 1e-15);
}

TEST_F(SettingsDialogTest, TabsRender) {
    nf::op::AppSettings settings(ini_);
    SettingsDialog d(settings);
    d.show();
    auto* tabs = d.findChild<QTabWidget*>();
    ASSERT_EQ(tabs->count(), 4);
    for (int i = 0; i < tabs->count(); ++i) {
        tabs->setCurrentIndex(i);
        const QString png =
            QString::fromStdString(testing::TempDir()) + QStringLiteral("nf_settings_dialog_tab%1.png").arg(i);
        EXPECT_TRUE(d.grab().save(png));
    }
}

}  // namespace
}  // namespace nf::ui
