// The calibration wizard offscreen on the simulated instrument in accelerated time: the
// paper's eq. 12 turntable with a quiet gyro, a few turns each way; the file it writes loads
// back and carries the k = 1 harmonic of eq. 12 within its own reported standard error; both
// runs are in the archive; Abort mid-run stops the table and ends both as Aborted; a wizard
// on a disconnected station refuses to start and stays on the first page.
#include "ui/calibration_wizard.h"

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QCheckBox>
#include <QTableWidget>
#include <QTemporaryDir>

#include <cmath>

#include "app/station/calibration_loader.h"
#include "app/station/simulator_presets.h"
#include "app/station/station.h"
#include "core/calibration_file.h"
#include "core/constants.h"
#include "core/units.h"
#include "devices/simulated/simulated_instrument.h"
#include "gui_app.h"

namespace nf::ui {
namespace {

using test::waitFor;

struct Bench {
    QTemporaryDir dir;
    op::Station station;
    Site site;

    explicit Bench(double timeScale, double arwDegPerSqrtHour = 0.00003) {
        test::guiApp();
        EXPECT_EQ(station.openArchive(dir.filePath("archive.sqlite")), QString());
        site.name = "pillar";
        site.latitude_rad = units::degToRad(30.0);
        Instrument profile;  // the paper's: theta = 30 deg, 10 deg/s
        profile.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(arwDegPerSqrtHour);
        station.setInstrumentProfile(profile);
        op::SimulatorChoice choice;
        choice.arw_rad_sqrt_s = profile.arw_rad_sqrt_s;  // quiet gyro: the fit's sigmas stay tiny
        choice.paperEncoderError = true;
        devices::DeviceSettings s;
        s.simulation = op::simulationFor(choice, site, profile);
        s.timeScale = timeScale;
        EXPECT_EQ(station.connectDevices(s), QString());
        EXPECT_TRUE(waitFor([&] { return station.linkState() == op::LinkState::Connected; }, 3000));
    }
    CalibrationWizardContext context() const {
        CalibrationWizardContext c;
        c.site = site;
        return c;
    }
    double tableRate() { return station.simulated()->world().turntable().trueRate(); }
};

TEST(CalibrationWizard, CompletesAndWritesAFileThatLoadsBackWithEq12) {
    Bench b(400.0);
    // A loaded calibration to compare against: eq. 12 without its 3rd harmonic.
    HarmonicSeries reference = op::paperTurntableError();
    std::vector<Harmonic> hs = reference.harmonics();
    hs.erase(hs.begin() + 2);
    CalibrationWizardContext ctx = b.context();
    ctx.loaded = HarmonicSeries(0.0, hs);
    ctx.loadedName = "old";
    CalibrationWizard w(b.station, ctx);
    w.show();
    w.setTurns(6);  // enough for the k = 1 sigma bound below (sigma falls as 1/sqrt(turns))
    w.setOrder(8);
    w.setBiasLimit(units::arcsecToRad(10.0));
    EXPECT_GT(w.recommendedDuration(), 0.0);
    EXPECT_TRUE(w.recommendationText().contains("Recommended")) << w.recommendationText().toStdString();

    w.next();  // Start
    ASSERT_EQ(w.currentId(), CalibrationWizard::RunningPage) << w.statusText().toStdString();
    EXPECT_TRUE(b.station.isRunning());  // busy: Find North is refused meanwhile
    EXPECT_FALSE(w.button(QWizard::NextButton)->isEnabled());
    ASSERT_TRUE(waitFor([&] { return w.runFinished(); }, 60000));
    const op::CalibrationRunResult& r = w.result();
    ASSERT_TRUE(r.valid) << w.statusText().toStdString();
    EXPECT_FALSE(b.station.isRunning());
    EXPECT_TRUE(w.button(QWizard::NextButton)->isEnabled());

    w.next();
    ASSERT_EQ(w.currentId(), CalibrationWizard::ResultPage);
    EXPECT_EQ(w.harmonicsTable()->rowCount(), 8);
    // The default 10" limit against the reported k = 1 bias sigma: the warning shows exactly then.
    EXPECT_EQ(r.biasAboveLimit, r.firstHarmonicBiasSigma_rad > units::arcsecToRad(10.0));
    EXPECT_EQ(w.resultWarningText().contains("above the limit"), r.biasAboveLimit);
    ASSERT_TRUE(r.comparison.has_value());
    // The only difference from the reference is eq. 12's k = 3 term: its amplitude bounds the
    // largest difference (plus what the fit adds, far below 0.1").
    const double a3 = units::radToArcsec(
        std::hypot(op::paperTurntableError().harmonics()[2].sin, op::paperTurntableError().harmonics()[2].cos));
    EXPECT_NEAR(units::radToArcsec(r.comparison->maxDifference_rad), a3, 0.1);
    w.resize(1100, 800);
    QCoreApplication::processEvents();
    w.grab().save(QStringLiteral("/tmp/calibration-wizard.png"));

    w.next();
    ASSERT_EQ(w.currentId(), CalibrationWizard::SavePage);
    EXPECT_FALSE(w.saveTo(b.dir.filePath("missing-dir/x.json")).isEmpty());  // refused, names the problem
    EXPECT_TRUE(w.savedPath().isEmpty());
    const QString path = b.dir.filePath("cal.json");
    ASSERT_EQ(w.saveTo(path), QString());
    // Offered for loading only within the limit; the operator may still tick it.
    EXPECT_EQ(w.loadAfterSaveBox()->isChecked(), !r.biasAboveLimit);
    w.loadAfterSaveBox()->setChecked(true);
    QString loadRequest;
    QObject::connect(&w, &CalibrationWizard::loadCalibrationRequested, [&](const QString& p) { loadRequest = p; });
    w.button(QWizard::FinishButton)->click();
    EXPECT_EQ(loadRequest, path);

    op::LoadedCalibration loaded;
    ASSERT_EQ(op::loadCalibration(path, op::kDefaultCsvOrder, loaded), QString());
    const HarmonicSeries truth = op::paperTurntableError();
    ASSERT_GE(loaded.cal.series.harmonics().size(), 1u);
    const Harmonic& k1 = loaded.cal.series.harmonics()[0];
    const std::vector<HarmonicSigma>& sigmas = loaded.cal.sigmas;
    ASSERT_FALSE(sigmas.empty());
    ASSERT_EQ(sigmas[0].k, 1);
    // 4 sigma: a 1-in-16000 chance of a false failure for a correct fit. The sigma must be
    // real (not zero) and small enough to make this a test of eq. 12: below 0.05", so that
    // 4 sigma (0.2") is under a tenth of the first harmonic's 2.40" amplitude.
    EXPECT_GT(sigmas[0].sin, 0.0);
    EXPECT_LT(units::radToArcsec(sigmas[0].sin), 0.05);
    EXPECT_NEAR(k1.sin, truth.harmonics()[0].sin, 4.0 * sigmas[0].sin);
    EXPECT_NEAR(k1.cos, truth.harmonics()[0].cos, 4.0 * sigmas[0].cos);

    // Both runs archived, Done, with their samples, and named in the file.
    const std::vector<std::string>& ids = loaded.cal.sourceSessions;
    ASSERT_EQ(ids.size(), 2u);
    for (int run = 0; run < 2; ++run) {
        EXPECT_EQ(ids[static_cast<std::size_t>(run)], std::to_string(r.sessionIds[run]));
        const auto rec = b.station.archive()->session(r.sessionIds[run]);
        ASSERT_TRUE(rec.has_value());
        EXPECT_EQ(rec->state, archive::SessionState::Done);
        EXPECT_EQ(rec->plan.direction, run == 0 ? 1 : -1);
        EXPECT_EQ(static_cast<quint64>(rec->sampleCount), r.outcome.samples[run]);
        EXPECT_TRUE(rec->notes.contains("calibration"));
    }
    EXPECT_TRUE(waitFor([&] { return b.tableRate() == 0.0; }, 3000));
}

// With the defaults (the 0.003 deg/sqrt(h) gyro of a new installation, 10-min sessions) the
// recommendation is a run a person can wait for: the bias limit is half the session's
// expected sigma, so the run lasts twice the session per direction (not 30 hours).
TEST(CalibrationWizard, DefaultRecommendationIsTwiceTheSessionPerDirection) {
    Bench b(400.0, 0.003);
    CalibrationWizardContext ctx = b.context();
    ctx.sessionDuration_s = 600.0;
    CalibrationWizard w(b.station, ctx);
    // Cramer-Rao for 600 s at L = theta = 30 deg, N = 0.003 deg/sqrt(h): 190" (section 4 of
    // docs/algorithm.md); half of it is the limit.
    const double crlb =
        std::sqrt(2.0) * units::degPerSqrtHourToRadPerSqrtSec(0.003) /
        (kEarthRate * std::cos(units::degToRad(30.0)) * std::cos(units::degToRad(30.0)) * std::sqrt(600.0));
    EXPECT_NEAR(w.biasLimit(), 0.5 * crlb, units::arcsecToRad(0.06));  // the spin box keeps 0.1"
    // Half the CRLB needs 4 x 600 s in all: 1200 s per direction, rounded up to whole turns.
    EXPECT_GE(w.recommendedDuration(), 1200.0 - 1e-6);
    EXPECT_LT(w.recommendedDuration(), 1200.0 + 36.0 + 1e-6);
}

// A fit above the bias limit is not offered as the current calibration by default.
TEST(CalibrationWizard, ResultAboveTheLimitIsNotPreselectedForLoading) {
    Bench b(400.0, 0.003);
    CalibrationWizard w(b.station, b.context());
    w.show();
    w.setTurns(3);
    w.setOrder(4);
    w.setBiasLimit(units::arcsecToRad(1.0));  // far below what 3 turns of a 0.003 deg/sqrt(h) gyro give
    w.next();
    ASSERT_EQ(w.currentId(), CalibrationWizard::RunningPage) << w.statusText().toStdString();
    ASSERT_TRUE(waitFor([&] { return w.runFinished(); }, 60000));
    ASSERT_TRUE(w.result().valid) << w.statusText().toStdString();
    ASSERT_TRUE(w.result().biasAboveLimit);
    w.next();
    EXPECT_TRUE(w.resultWarningText().contains("above the limit"));
    EXPECT_FALSE(w.loadAfterSaveBox()->isChecked());
    w.next();
    ASSERT_EQ(w.saveTo(b.dir.filePath("worse.json")), QString());
    QString loadRequest;
    QObject::connect(&w, &CalibrationWizard::loadCalibrationRequested, [&](const QString& p) { loadRequest = p; });
    w.button(QWizard::FinishButton)->click();
    EXPECT_TRUE(loadRequest.isEmpty());
}

TEST(CalibrationWizard, AbortMidRunStopsTheTableAndKeepsTheData) {
    Bench b(40.0);
    CalibrationWizard w(b.station, b.context());
    w.show();
    w.setTurns(50);
    w.next();
    ASSERT_EQ(w.currentId(), CalibrationWizard::RunningPage);
    ASSERT_TRUE(waitFor([&] { return w.result().sessionIds[0] > 0 && b.tableRate() != 0.0; }, 20000));
    waitFor([] { return false; }, 300);  // some samples of run 1
    w.abortRun();
    ASSERT_TRUE(waitFor([&] { return w.runFinished(); }, 10000));
    EXPECT_EQ(w.result().outcome.state, session::CalibrationState::Aborted);
    EXPECT_FALSE(w.result().valid);
    EXPECT_TRUE(w.statusText().contains("Aborted")) << w.statusText().toStdString();
    EXPECT_FALSE(w.button(QWizard::NextButton)->isEnabled());
    EXPECT_FALSE(b.station.isRunning());
    EXPECT_TRUE(waitFor([&] { return b.tableRate() == 0.0; }, 5000));
    const auto rec = b.station.archive()->session(w.result().sessionIds[0]);
    ASSERT_TRUE(rec.has_value());
    EXPECT_EQ(rec->state, archive::SessionState::Aborted);
    EXPECT_GT(rec->sampleCount, 0);
    EXPECT_FALSE(w.saveTo(b.dir.filePath("cal.json")).isEmpty());
    EXPECT_FALSE(QFile::exists(b.dir.filePath("cal.json")));
}

TEST(CalibrationWizard, RefusesToStartWithoutAnInstrument) {
    test::guiApp();
    op::Station station;
    CalibrationWizard w(station, CalibrationWizardContext{});
    w.show();
    EXPECT_FALSE(w.startRun().isEmpty());
    w.next();
    EXPECT_EQ(w.currentId(), CalibrationWizard::ParametersPage);
    EXPECT_FALSE(station.isRunning());
}

}  // namespace
}  // namespace nf::ui
