// An orientation job driven through the main window on the simulator (accelerated, 1-minute
// sessions), as a surveyor drives it: Job ▸ New job, Add known edge, Add line to orient, then
// eight Find North runs of a 3-2-3 procedure, each filed after the β dialog.
//
// The simulated instrument has an instrument constant: the simulator's reference direction
// points at T = 123.456° (true), and the known edge K1-K2 is given the grid azimuth
//     α₀ = T + β₀ + Δc − γ₀,  Δc = 45″, β₀ = 10°,
// with γ₀ = +0°21′00.05″ at 30° N, 114.7° E on EPSG:4547 (docs/surveying.md §2, the series).
// So the job must recover Δ = (α₀ + γ₀) − T − β₀ = Δc, and the edge to orient P1-P2 (same
// position, β = 200°) must come out at α_t = T + Δc + β − γ, each within a bound of its σ.
// The bounds are 3σ: the GUI's simulated board is not repeatable (its noise is seeded from its
// running sample count, which depends on when a session starts), so a 1σ bound would fail one
// run in three by chance and a 2σ bound one in twenty. The repeatable "Δ within σ, α_t within
// 2σ" check, with fixed seeds, is tests/survey/simulated_job_test; here the figures are printed.
#include <gtest/gtest.h>

#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSettings>
#include <QTemporaryDir>

#include <cmath>
#include <cstdio>

#include "app/settings/app_settings.h"
#include "app/station/orientation_job.h"
#include "gui_app.h"
#include "owning_main_window.h"
#include "simulator_settings.h"
#include "ui/job_angle_field.h"
#include "ui/job_beta_dialog.h"
#include "ui/job_dock.h"
#include "ui/job_line_dialog.h"
#include "ui/job_menu.h"
#include "ui/job_new_dialog.h"
#include "ui/main_window.h"

namespace nf::ui {
namespace {

using test::waitFor;

constexpr double kTruthDeg = 123.456;
const double kGamma = units::degToRad(21.0 / 60.0 + 0.05 / 3600.0);  // 0°21′00.05″
const double kConstant = units::arcsecToRad(45.0);
const double kBetaKnown = units::degToRad(10.0);
const double kBetaOrient = units::degToRad(200.0);

struct JobGui {
    QTemporaryDir dir;
    QString ini;
    std::unique_ptr<MainWindow> window;

    JobGui() {
        test::guiApp();
        ini = dir.filePath("settings.ini");
        // A quiet gyro, so that 1-minute runs meet the 15″ class with room (σ_T about 3″).
        test::writeSimulatorSettings(ini, units::degToRad(kTruthDeg), units::degPerSqrtHourToRadPerSqrtSec(0.00002),
                                     60.0);
        op::AppSettings s(ini);
        op::SiteSettings site = s.defaultSite();
        site.latitude_rad = units::degToRad(30.0);
        EXPECT_EQ(s.setDefaultSite(site), QString());
        s.sync();
        open();
    }
    void open() {
        window.reset();
        MainWindowOptions o;
        o.archivePath = dir.filePath("archive.sqlite");
        o.simulatorTimeScale = 200.0;
        window = std::make_unique<test::OwningMainWindow>(ini, o);
        window->show();
        EXPECT_TRUE(waitFor([&] { return window->station().linkState() == op::LinkState::Connected; }, 5000));
    }
    JobMenu* menu() const { return window->jobMenu(); }
    runs::OrientationJob& job() const { return menu()->job(); }
    template <class D>
    D* dialog(const char* name) const {
        D* d = window->findChild<D*>(QLatin1String(name));
        EXPECT_NE(d, nullptr) << name;
        return d;
    }

    void newJob() {
        menu()->newJob();
        auto* d = dialog<JobNewDialog>("newJobDialog");
        d->nameEdit()->setText(QStringLiteral("Tunnel 3 baseline"));
        d->tryAccept();
        EXPECT_EQ(d->errorText(), QString());
    }
    /// The station fields at 30° N, 114.7° E on EPSG:4547.
    static void placeAtPillar(StationFields* f, const QString& latitude = QStringLiteral("30N"),
                              const QString& crs = QStringLiteral("EPSG:4547")) {
        f->setMode(StationFields::Mode::Geodetic);
        f->setGridKind(StationFields::GridKind::CrsCode);
        f->latitudeEdit()->setText(latitude);
        f->longitudeEdit()->setText(QStringLiteral("114.7E"));
        f->heightEdit()->setText(QStringLiteral("25"));
        f->crsEdit()->setText(crs);
    }
    /// Opens the known-edge dialog filled in; the caller may spoil a field, then tryAccept().
    JobLineDialog* knownEdgeDialog() {
        menu()->addKnownEdge();
        auto* d = dialog<JobLineDialog>("knownEdgeDialog");
        d->nameEdit()->setText(QStringLiteral("K1-K2"));
        const double alpha0 = units::degToRad(kTruthDeg) + kBetaKnown + kConstant - kGamma;
        d->azimuthField()->setUnit(units::AngleUnit::Degrees);
        d->azimuthField()->edit()->setText(QString::number(units::radToDeg(alpha0), 'f', 10));
        d->sigmaField()->setUnit(units::AngleUnit::Arcsec);
        d->sigmaField()->edit()->setText(QStringLiteral("1"));
        d->stationFields()->nameEdit()->setText(QStringLiteral("K1"));
        placeAtPillar(d->stationFields());
        d->targetFields()->nameEdit()->setText(QStringLiteral("K2"));
        return d;
    }
    void addLines() {
        JobLineDialog* k = knownEdgeDialog();
        k->tryAccept();
        EXPECT_EQ(k->errorText(), QString());
        menu()->addLineToOrient();
        auto* p = dialog<JobLineDialog>("edgeToOrientDialog");
        p->nameEdit()->setText(QStringLiteral("P1-P2"));
        p->stationFields()->nameEdit()->setText(QStringLiteral("P1"));
        placeAtPillar(p->stationFields());
        p->targetFields()->nameEdit()->setText(QStringLiteral("P2"));
        p->tryAccept();
        EXPECT_EQ(p->errorText(), QString());
    }
    /// Find North, then the β dialog; returns it (open) once the session has ended.
    JobBetaDialog* runUntilBeta() {
        window->findNorth();
        EXPECT_TRUE(waitFor([&] { return menu()->betaDialog() != nullptr; }, 60000))
            << window->stateText().toStdString() << " / " << window->lastError().toStdString();
        return menu()->betaDialog();
    }
    void fileRun(double beta_rad) {
        JobBetaDialog* b = runUntilBeta();
        ASSERT_NE(b, nullptr);
        b->betaField()->setUnit(units::AngleUnit::Degrees);
        b->betaField()->edit()->setText(QString::number(units::radToDeg(beta_rad), 'f', 10));
        b->sigmaField()->setUnit(units::AngleUnit::Arcsec);
        b->sigmaField()->edit()->setText(QStringLiteral("1"));
        b->tryAccept();
        EXPECT_EQ(b->errorText(), QString());
        EXPECT_TRUE(waitFor([&] { return menu()->betaDialog() == nullptr; }, 5000));
    }
};

TEST(JobGui, ASimulated323JobRecoversTheConstantAndOrientsTheLine) {
    JobGui g;
    // Outside a job Find North works alone: no β is asked.
    g.window->findNorth();
    ASSERT_TRUE(waitFor([&] { return !g.window->station().isRunning() && g.window->station().lastOutcome(); }, 60000));
    waitFor([] { return false; }, 100);
    EXPECT_EQ(g.menu()->betaDialog(), nullptr);
    EXPECT_FALSE(g.menu()->dock()->isVisible());

    g.newJob();
    ASSERT_TRUE(g.job().isOpen());
    EXPECT_TRUE(g.menu()->dock()->isVisible());
    EXPECT_TRUE(g.menu()->dock()->nextStepText().contains(QStringLiteral("add a known edge")));
    g.addLines();
    ASSERT_EQ(g.job().job().lines.size(), 2u);
    EXPECT_TRUE(g.menu()->dock()->nextStepText().contains(QStringLiteral("known edge K1-K2 (before): run 1 of 3")));

    for (int i = 0; i < 3; ++i) g.fileRun(kBetaKnown);
    EXPECT_TRUE(g.menu()->dock()->nextStepText().contains(QStringLiteral("edge to orient P1-P2: run 1 of 2")))
        << g.menu()->dock()->nextStepText().toStdString();
    for (int i = 0; i < 2; ++i) g.fileRun(kBetaOrient);
    EXPECT_TRUE(g.menu()->dock()->nextStepText().contains(QStringLiteral("known edge K1-K2 (after): run 1 of 3")));
    for (int i = 0; i < 3; ++i) g.fileRun(kBetaKnown);

    // The dock says complete and shows the lights.
    const op::JobView& v = g.menu()->dock()->view();
    EXPECT_TRUE(v.complete);
    EXPECT_EQ(v.nextStep, QStringLiteral("complete"));
    ASSERT_EQ(v.runs.size(), 8);
    for (const op::JobRunRow& r : v.runs) EXPECT_EQ(r.status, QStringLiteral("used")) << r.id;
    ASSERT_GE(v.checks.size(), 4);
    for (int i = 0; i < v.checks.size(); ++i) {
        EXPECT_TRUE(v.checks[i].pass) << v.checks[i].title.toStdString() << " " << v.checks[i].figure.toStdString()
                                      << " > " << v.checks[i].limit.toStdString();
        EXPECT_NE(g.menu()->dock()->findChild<QLabel*>(QStringLiteral("jobCheckLight%1").arg(i)), nullptr);
    }
    EXPECT_TRUE(v.final.available);
    EXPECT_EQ(v.final.line, QStringLiteral("P1-P2"));

    survey::JobReduction r;
    ASSERT_EQ(g.job().reduction(r), QString());
    // γ of the stations as geodesy computed it agrees with the series' figure.
    ASSERT_TRUE(g.job().job().stations[0].convergence_rad);
    EXPECT_NEAR(*g.job().job().stations[0].convergence_rad, kGamma, units::arcsecToRad(0.01));
    // Δ within 3σ of the simulated constant (see the top).
    ASSERT_TRUE(r.constant.applied.available);
    EXPECT_LT(std::abs(units::wrapPi(r.constant.applied.value_rad - kConstant)), 3.0 * r.constant.applied.sigma_rad)
        << units::radToArcsec(r.constant.applied.value_rad) << "″ ± "
        << units::radToArcsec(r.constant.applied.sigma_rad);
    // The edge to orient within 3σ of the truth.
    ASSERT_EQ(r.orientations.size(), 1u);
    const survey::LineOrientation& o = r.orientations[0];
    ASSERT_TRUE(o.available);
    const double truth = units::wrapTwoPi(units::degToRad(kTruthDeg) + kConstant + kBetaOrient - kGamma);
    EXPECT_LT(std::abs(units::wrapPi(o.grid_rad - truth)), 3.0 * o.sigma_rad)
        << units::radToDeg(o.grid_rad) << "° vs " << units::radToDeg(truth) << "° ± "
        << units::radToArcsec(o.sigma_rad);
    std::printf("instrument constant %.1f\" ± %.1f\" (simulated 45\"); P1-P2 off the truth by %.1f\" (σ %.1f\")\n",
                units::radToArcsec(r.constant.applied.value_rad), units::radToArcsec(r.constant.applied.sigma_rad),
                units::radToArcsec(units::wrapPi(o.grid_rad - truth)), units::radToArcsec(o.sigma_rad));
    // What the dock shows in large type is that azimuth in the job's unit (DMS).
    EXPECT_EQ(v.final.azimuth,
              QString::fromStdString(survey::formatProjectAngle(o.grid_rad, survey::ProjectUnit::Dms)));
    // Each run knows its archived session.
    for (const survey::Run& run : g.job().job().runs) EXPECT_FALSE(run.sessionUuid.empty()) << run.id;

    // Exports: the PDF, CSV, JSON and Gama XML from the open job (Gama names the line by its
    // points; the PDF's text is the report test's, here it must be a PDF at all).
    using report::OrientationFormat;
    for (OrientationFormat k :
         {OrientationFormat::Pdf, OrientationFormat::Csv, OrientationFormat::Json, OrientationFormat::GamaXml}) {
        const QString path = g.dir.filePath(QStringLiteral("report-%1").arg(static_cast<int>(k)));
        EXPECT_EQ(g.menu()->writeReport(k, path), QString());
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        const bool expected = k == OrientationFormat::Pdf       ? text.startsWith("%PDF-") && text.size() > 4000
                              : k == OrientationFormat::GamaXml ? text.contains("to=\"P2\"")
                                                                : text.contains("P1-P2");
        EXPECT_TRUE(expected) << static_cast<int>(k) << text.left(400).toStdString();
    }
}

TEST(JobGui, BadEntriesAreRefusedByTheJobAndChangeNothing) {
    JobGui g;
    g.newJob();
    ASSERT_TRUE(g.job().isOpen());

    // Impossible coordinates.
    JobLineDialog* d = g.knownEdgeDialog();
    JobGui::placeAtPillar(d->stationFields(), QStringLiteral("91N"));
    d->tryAccept();
    EXPECT_TRUE(d->errorText().startsWith(QStringLiteral("station K1: "))) << d->errorText().toStdString();
    EXPECT_TRUE(d->errorText().contains(QStringLiteral("91"))) << d->errorText().toStdString();
    EXPECT_TRUE(d->isVisible());
    EXPECT_TRUE(g.job().job().stations.empty());
    // A CRS code PROJ does not know.
    JobGui::placeAtPillar(d->stationFields(), QStringLiteral("30N"), QStringLiteral("EPSG:9999"));
    d->tryAccept();
    EXPECT_TRUE(d->errorText().contains(QStringLiteral("EPSG:9999"))) << d->errorText().toStdString();
    EXPECT_TRUE(g.job().job().stations.empty());
    // A known edge without an azimuth.
    d->azimuthField()->edit()->clear();
    JobGui::placeAtPillar(d->stationFields());
    d->tryAccept();
    EXPECT_EQ(d->errorText(), QStringLiteral("Grid azimuth α₀: a known edge needs its grid azimuth."));
    EXPECT_TRUE(g.job().job().lines.empty());
    EXPECT_TRUE(g.job().job().stations.empty());
    d->reject();

    // A line whose station exists already, given again with a position: refused, nothing added.
    g.addLines();
    ASSERT_EQ(g.job().job().stations.size(), 4u);
    g.menu()->addLineToOrient();
    auto* again = g.dialog<JobLineDialog>("edgeToOrientDialog");
    again->nameEdit()->setText(QStringLiteral("K1-P9"));
    again->stationFields()->nameEdit()->setText(QStringLiteral("K1"));
    JobGui::placeAtPillar(again->stationFields());
    again->targetFields()->nameEdit()->setText(QStringLiteral("P9"));
    again->tryAccept();
    EXPECT_TRUE(again->errorText().contains(QStringLiteral("K1"))) << again->errorText().toStdString();
    EXPECT_EQ(g.job().job().stations.size(), 4u);
    EXPECT_EQ(g.job().job().lines.size(), 2u);
    again->reject();

    // β out of range: refused, the dialog stays, no run filed; then a good β files it.
    JobBetaDialog* b = g.runUntilBeta();
    ASSERT_NE(b, nullptr);
    b->betaField()->setUnit(units::AngleUnit::Degrees);
    b->betaField()->edit()->setText(QStringLiteral("400"));
    b->tryAccept();
    EXPECT_TRUE(b->errorText().contains(QStringLiteral("β"))) << b->errorText().toStdString();
    EXPECT_TRUE(b->isVisible());
    EXPECT_TRUE(g.job().job().runs.empty());
    b->betaField()->edit()->setText(QStringLiteral("10"));
    b->tryAccept();
    EXPECT_EQ(b->errorText(), QString());
    ASSERT_EQ(g.job().job().runs.size(), 1u);

    // Rejecting from the dock without a reason is refused by the job; with one it is kept.
    const int id = g.job().job().runs[0].id;
    QString shown;
    QObject::connect(g.window.get(), &MainWindow::errorShown, [&](const QString& m) { shown = m; });
    emit g.menu()->dock()->decisionRequested(id, true, QString());
    EXPECT_FALSE(shown.isEmpty());
    EXPECT_FALSE(g.job().job().runs[0].rejected);
    emit g.menu()->dock()->decisionRequested(id, true, QStringLiteral("table bumped"));
    EXPECT_TRUE(g.job().job().runs[0].rejected);
    EXPECT_EQ(g.menu()->dock()->view().runs[0].status, QStringLiteral("rejected: table bumped"));
}

TEST(JobGui, TheLastOpenJobIsOpenedAgainAtStart) {
    JobGui g;
    g.newJob();
    ASSERT_TRUE(g.job().isOpen());
    const qint64 id = g.job().id();
    g.window->close();
    g.open();
    ASSERT_TRUE(g.job().isOpen());
    EXPECT_EQ(g.job().id(), id);
    EXPECT_EQ(g.job().job().name, "Tunnel 3 baseline");
    EXPECT_TRUE(g.menu()->dock()->isVisible());
    // Closed, it stays closed at the next start.
    g.menu()->closeJob();
    EXPECT_FALSE(g.menu()->dock()->isVisible());
    g.window->close();
    g.open();
    EXPECT_FALSE(g.job().isOpen());
}

}  // namespace
}  // namespace nf::ui
