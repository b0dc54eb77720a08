// The job's dialogs read their fields and hand the entry on; a text they cannot read gives a
// message naming its field, and then nothing is handed on and the dialog stays open. What
// they hand on is what was typed, converted from the unit chosen.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLineEdit>

#include "gui_app.h"
#include "survey_sample_job.h"
#include "ui/job_angle_field.h"
#include "ui/job_beta_dialog.h"
#include "ui/job_line_dialog.h"
#include "ui/job_new_dialog.h"

namespace nf::ui {
namespace {

using test::deg;
using test::sec;

TEST(JobLineDialog, AKnownEdgeWithoutAnAzimuthIsRefusedAndNothingIsAdded) {
    test::guiApp();
    int applied = 0;
    JobLineDialog d(true, [&](const LineEntry&) {
        ++applied;
        return QString();
    });
    d.show();
    d.nameEdit()->setText(QStringLiteral("K1-K2"));
    d.stationFields()->nameEdit()->setText(QStringLiteral("K1"));
    d.targetFields()->nameEdit()->setText(QStringLiteral("K2"));
    d.tryAccept();
    EXPECT_EQ(d.errorText(), QStringLiteral("Grid azimuth α₀: a known edge needs its grid azimuth."));
    EXPECT_EQ(applied, 0);
    EXPECT_TRUE(d.isVisible());
}

TEST(JobLineDialog, ReadsTheAzimuthInItsUnitAndThePositions) {
    test::guiApp();
    std::optional<LineEntry> got;
    JobLineDialog d(true, [&](const LineEntry& e) {
        got = e;
        return QString();
    });
    d.show();
    d.nameEdit()->setText(QStringLiteral("K1-K2"));
    d.azimuthField()->setUnit(units::AngleUnit::Gon);
    d.azimuthField()->edit()->setText(QStringLiteral("100"));
    d.sigmaField()->setUnit(units::AngleUnit::Arcsec);
    d.sigmaField()->edit()->setText(QStringLiteral("3"));
    StationFields* s = d.stationFields();
    s->nameEdit()->setText(QStringLiteral("K1"));
    s->setMode(StationFields::Mode::Geodetic);
    s->latitudeEdit()->setText(QStringLiteral("30°N"));
    s->longitudeEdit()->setText(QStringLiteral("114.7E"));
    s->heightEdit()->setText(QStringLiteral("25"));
    s->crsEdit()->setText(QStringLiteral("EPSG:4547"));
    StationFields* t = d.targetFields();
    t->nameEdit()->setText(QStringLiteral("K2"));
    t->setMode(StationFields::Mode::Grid);
    t->setGridKind(StationFields::GridKind::CentralMeridian);
    t->eastingEdit()->setText(QStringLiteral("500100"));
    t->northingEdit()->setText(QStringLiteral("3320000"));
    t->centralMeridianEdit()->setText(QStringLiteral("114E"));
    d.tryAccept();
    EXPECT_EQ(d.errorText(), QString());
    ASSERT_TRUE(got);
    EXPECT_EQ(got->line.name, "K1-K2");
    EXPECT_EQ(got->line.station, "K1");
    EXPECT_EQ(got->line.target, "K2");
    EXPECT_TRUE(got->line.knownEdge);
    EXPECT_NEAR(*got->line.gridAzimuth_rad, deg(90.0), 1e-12);  // 100 gon
    EXPECT_NEAR(got->line.gridAzimuthSigma_rad, sec(3.0), 1e-15);
    ASSERT_TRUE(got->station.geodetic);
    EXPECT_NEAR(got->station.geodetic->latitude_rad, deg(30.0), 1e-12);
    EXPECT_NEAR(got->station.geodetic->longitude_rad, deg(114.7), 1e-12);
    EXPECT_DOUBLE_EQ(got->station.geodetic->height_m, 25.0);
    ASSERT_TRUE(got->station.grid);
    EXPECT_EQ(got->station.grid->crs, QStringLiteral("EPSG:4547"));
    ASSERT_TRUE(got->target.easting_m);
    EXPECT_DOUBLE_EQ(*got->target.easting_m, 500100.0);
    ASSERT_TRUE(got->target.grid);
    EXPECT_NEAR(*got->target.grid->centralMeridian_rad, deg(114.0), 1e-12);
    EXPECT_FALSE(d.isVisible());
}

TEST(JobLineDialog, UnreadableCoordinatesNameTheirField) {
    test::guiApp();
    int applied = 0;
    JobLineDialog d(false, [&](const LineEntry&) {
        ++applied;
        return QString();
    });
    d.nameEdit()->setText(QStringLiteral("P1-P2"));
    StationFields* s = d.stationFields();
    s->nameEdit()->setText(QStringLiteral("P1"));
    d.targetFields()->nameEdit()->setText(QStringLiteral("P2"));
    s->setMode(StationFields::Mode::Geodetic);
    s->latitudeEdit()->setText(QStringLiteral("30W"));  // a longitude's hemisphere
    s->longitudeEdit()->setText(QStringLiteral("114E"));
    d.tryAccept();
    EXPECT_TRUE(d.errorText().startsWith(QStringLiteral("Station latitude: "))) << d.errorText().toStdString();
    s->latitudeEdit()->setText(QStringLiteral("30N"));
    s->setMode(StationFields::Mode::Grid);
    s->eastingEdit()->setText(QStringLiteral("500,100"));
    d.tryAccept();
    EXPECT_TRUE(d.errorText().startsWith(QStringLiteral("Station easting: not a number")))
        << d.errorText().toStdString();
    s->eastingEdit()->setText(QStringLiteral("500100"));
    s->northingEdit()->setText(QStringLiteral("3320000"));
    d.tryAccept();
    EXPECT_EQ(d.errorText(), QStringLiteral("Station CRS code: enter a code such as EPSG:4547."));
    EXPECT_EQ(applied, 0);
}

TEST(JobLineDialog, WhatTheApplicationRefusesIsShownAndTheDialogStaysOpen) {
    test::guiApp();
    JobLineDialog d(false, [](const LineEntry&) { return QStringLiteral("line \"P1-P2\" exists already"); });
    d.show();
    d.nameEdit()->setText(QStringLiteral("P1-P2"));
    d.stationFields()->nameEdit()->setText(QStringLiteral("P1"));
    d.targetFields()->nameEdit()->setText(QStringLiteral("P2"));
    d.tryAccept();
    EXPECT_EQ(d.errorText(), QStringLiteral("line \"P1-P2\" exists already"));
    EXPECT_TRUE(d.isVisible());
}

TEST(JobBetaDialog, ReadsBetaInAnyUnitAndRefusesWhatItCannotRead) {
    test::guiApp();
    std::optional<BetaEntry> got;
    JobBetaDialog d(QStringLiteral("known edge K1-K2 (before): run 1 of 3"), QStringLiteral("20°"),
                    [&](const BetaEntry& e) {
                        got = e;
                        return QString();
                    });
    d.show();
    d.tryAccept();
    EXPECT_EQ(d.errorText(), QStringLiteral("β: enter the angle to the target."));
    d.betaField()->setUnit(units::AngleUnit::Mil6000);
    d.betaField()->edit()->setText(QStringLiteral("1500 mil"));  // the other mil circle
    d.tryAccept();
    EXPECT_TRUE(d.errorText().startsWith(QStringLiteral("β: "))) << d.errorText().toStdString();
    EXPECT_TRUE(d.errorText().contains(QStringLiteral("mil6000"))) << d.errorText().toStdString();
    EXPECT_FALSE(got);
    d.betaField()->edit()->setText(QStringLiteral("1500"));
    d.sigmaField()->edit()->setText(QStringLiteral("2.5"));
    d.tryAccept();
    ASSERT_TRUE(got);
    EXPECT_NEAR(got->beta_rad, deg(90.0), 1e-12);  // 1500 of 6000
    EXPECT_NEAR(got->sigma_rad, sec(2.5), 1e-15);
}

TEST(JobNewDialog, ReadsTheProcedureAndTheCustomLimits) {
    test::guiApp();
    std::optional<NewJobEntry> got;
    JobNewDialog d(QStringLiteral("NF-1"), [&](const NewJobEntry& e) {
        got = e;
        return QString();
    });
    d.tryAccept();
    EXPECT_EQ(d.errorText(), QStringLiteral("Job name: enter a name."));
    d.nameEdit()->setText(QStringLiteral("Tunnel 3"));
    d.procedureEdit()->setText(QStringLiteral("3-2"));
    d.tryAccept();
    EXPECT_TRUE(d.errorText().startsWith(QStringLiteral("Procedure: "))) << d.errorText().toStdString();
    d.procedureEdit()->setText(QStringLiteral("2-2-2"));
    d.presetBox()->setCurrentIndex(d.presetBox()->findData(static_cast<int>(survey::TolerancePreset::Custom)));
    d.tryAccept();
    EXPECT_EQ(d.errorText(), QStringLiteral("Run spread limit: empty"));
    EXPECT_FALSE(got);
    const double limits[] = {10.0, 8.0, 15.0, 20.0};
    for (int i = 0; i < 4; ++i) d.limitField(i)->edit()->setText(QString::number(limits[i]));
    d.unitBox()->setCurrentIndex(d.unitBox()->findData(static_cast<int>(survey::ProjectUnit::Mil6000)));
    d.tryAccept();
    ASSERT_TRUE(got);
    EXPECT_EQ(got->name, "Tunnel 3");
    EXPECT_EQ(got->instrument, "NF-1");
    EXPECT_EQ(survey::procedureText(got->procedure), "2-2-2");
    EXPECT_EQ(got->preset, survey::TolerancePreset::Custom);
    EXPECT_NEAR(got->customLimits.orientationMeanError_rad, sec(8.0), 1e-15);
    EXPECT_NEAR(got->customLimits.independentOrientations_rad, sec(20.0), 1e-15);
    EXPECT_EQ(got->unit, survey::ProjectUnit::Mil6000);
}

}  // namespace
}  // namespace nf::ui
