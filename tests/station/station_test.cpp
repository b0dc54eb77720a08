// The station on the simulated instrument in accelerated time: a whole session is found
// within 3 sigma and archived with its samples and result; abort and an unplugged board end
// the session cleanly with the data kept; memory does not grow with the session.
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <cmath>

#include "app/settings/app_settings.h"
#include "app/station/simulator_presets.h"
#include "app/station/station.h"
#include "devices/simulated/simulated_instrument.h"
#include "qt_wait.h"
#include "session.h"

namespace nf::op {
namespace {

using test::waitFor;

struct Bench {
    QTemporaryDir dir;
    Station station;
    SimulationConfig truth;
    std::optional<session::SessionOutcome> outcome;
    qint64 archivedId = 0;
    QStringList errors;

    explicit Bench(double timeScale, double azimuthDeg = 123.4) {
        test::qtApp();
        EXPECT_EQ(station.openArchive(dir.filePath("archive.sqlite")), QString());
        truth = test::paperSession(azimuthDeg, 1);
        truth.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
        Instrument profile = truth.instrument;
        profile.arw_rad_sqrt_s = truth.gyro.arw_rad_sqrt_s;
        station.setInstrumentProfile(profile);
        devices::DeviceSettings s;
        s.simulation = truth;
        s.timeScale = timeScale;
        EXPECT_EQ(station.connectDevices(s), QString());
        EXPECT_TRUE(waitFor([&] { return station.linkState() == LinkState::Connected; }, 3000));
        QObject::connect(&station, &Station::sessionFinished, [this](const session::SessionOutcome& o, qint64 id) {
            outcome = o;
            archivedId = id;
        });
        QObject::connect(&station, &Station::deviceError, [this](const QString& m) { errors << m; });
    }
    session::SessionPlan plan(double duration) const {
        session::SessionPlan p;
        p.site = truth.site;
        p.site.name = "bench";
        p.duration_s = duration;
        p.station = "M1";
        return p;
    }
};

TEST(Station, SessionIsFoundWithin3SigmaAndArchived) {
    Bench b(300.0);
    ASSERT_EQ(b.station.startSession(b.plan(300)), QString());
    EXPECT_TRUE(b.station.isRunning());
    ASSERT_TRUE(waitFor([&] { return b.outcome.has_value(); }, 30000));
    ASSERT_EQ(b.outcome->state, session::SessionState::Done) << b.outcome->reason.toStdString();
    EXPECT_LT(std::abs(test::azimuthError(b.outcome->result, b.truth)), 3.0 * b.outcome->result.sigma_rad);
    // The controller kept no samples in memory: the archive has them.
    ASSERT_GT(b.archivedId, 0);
    auto rec = b.station.archive()->session(b.archivedId);
    ASSERT_TRUE(rec.has_value());
    EXPECT_EQ(rec->state, archive::SessionState::Done);
    EXPECT_EQ(rec->stationId, "M1");
    EXPECT_EQ(rec->source, "simulator");
    EXPECT_EQ(static_cast<quint64>(rec->sampleCount), b.outcome->samples);
    EXPECT_GT(rec->sampleCount, 290000);
    const auto results = b.station.archive()->results(b.archivedId);
    ASSERT_EQ(results.size(), 1);
    EXPECT_DOUBLE_EQ(results[0].azimuth_rad, b.outcome->result.azimuth_rad);
    // The live buffers saw the session too.
    EXPECT_TRUE(b.station.live().hasData());
    EXPECT_GT(b.station.live().convergence().size(), 100u);
}

TEST(Station, AbortEndsTheSessionAndKeepsItsData) {
    Bench b(50.0);
    ASSERT_EQ(b.station.startSession(b.plan(600)), QString());
    ASSERT_TRUE(waitFor([&] { return b.station.sessionState() == session::SessionState::Acquiring; }, 10000));
    waitFor([] { return false; }, 300);
    b.station.abortSession();
    ASSERT_TRUE(waitFor([&] { return b.outcome.has_value(); }, 10000));
    EXPECT_EQ(b.outcome->state, session::SessionState::Aborted);
    auto rec = b.station.archive()->session(b.archivedId);
    ASSERT_TRUE(rec.has_value());
    EXPECT_EQ(rec->state, archive::SessionState::Aborted);
    EXPECT_GT(rec->sampleCount, 0);
    std::vector<Sample> samples;
    EXPECT_EQ(b.station.archive()->readSamples(b.archivedId, samples), QString());
    EXPECT_EQ(samples.size(), static_cast<std::size_t>(rec->sampleCount));
}

TEST(Station, UnpluggedBoardFailsTheSessionWithAnErrorAndKeepsTheData) {
    Bench b(50.0);
    ASSERT_EQ(b.station.startSession(b.plan(600)), QString());
    ASSERT_TRUE(waitFor([&] { return b.station.sessionState() == session::SessionState::Acquiring; }, 10000));
    waitFor([] { return false; }, 300);
    b.station.simulated()->unplugBoard();
    ASSERT_TRUE(waitFor([&] { return b.outcome.has_value(); }, 10000));
    EXPECT_EQ(b.outcome->state, session::SessionState::Failed);
    ASSERT_FALSE(b.errors.isEmpty());
    EXPECT_TRUE(b.errors.front().contains("disconnected")) << b.errors.front().toStdString();
    auto rec = b.station.archive()->session(b.archivedId);
    ASSERT_TRUE(rec.has_value());
    EXPECT_EQ(rec->state, archive::SessionState::Failed);
    EXPECT_GT(rec->sampleCount, 0);
    EXPECT_EQ(b.station.linkState(), LinkState::Disconnected);
}

TEST(Station, RefusesToStartWhenNotConnectedOrBusy) {
    test::qtApp();
    Station s;
    session::SessionPlan p;
    p.site.latitude_rad = 0.5;
    EXPECT_FALSE(s.startSession(p).isEmpty());
    Bench b(50.0);
    ASSERT_EQ(b.station.startSession(b.plan(600)), QString());
    EXPECT_FALSE(b.station.startSession(b.plan(600)).isEmpty());
    EXPECT_FALSE(b.station.connectDevices({}).isEmpty());
    b.station.abortSession();
    ASSERT_TRUE(waitFor([&] { return b.outcome.has_value(); }, 10000));
}

// Issue 11: a fresh start + Find North gave 227.115 deg +/- 369.6" against the truth
// 226.54 deg, all lights green (the simulator carried eq. 12, no calibration was loaded).
struct FreshStation {
    QTemporaryDir dir;
    Station station;
    std::optional<session::SessionOutcome> outcome;
    SimulationConfig simulation;

    FreshStation(const SimulatorChoice& choice, double latitudeDeg = 30.0) {
        test::qtApp();
        EXPECT_EQ(station.openArchive(dir.filePath("archive.sqlite")), QString());
        station.setInstrumentProfile(AppSettings::defaultInstrument());
        Site site;
        site.latitude_rad = latitudeDeg * kDegToRad;
        devices::DeviceSettings s;
        s.simulation = simulationFor(choice, site, station.instrumentProfile());
        simulation = s.simulation;
        s.timeScale = 300.0;
        EXPECT_EQ(station.connectDevices(s), QString());
        EXPECT_TRUE(waitFor([&] { return station.linkState() == LinkState::Connected; }, 3000));
        QObject::connect(&station, &Station::sessionFinished,
                         [this](const session::SessionOutcome& o, qint64) { outcome = o; });
    }
    void find(session::SessionPlan plan) {
        ASSERT_EQ(station.startSession(plan), QString());
        ASSERT_TRUE(waitFor([&] { return outcome.has_value(); }, 60000));
    }
};

session::SessionPlan defaultPlan(double latitudeDeg = 30.0) {
    session::SessionPlan p;
    p.site.latitude_rad = latitudeDeg * kDegToRad;
    p.duration_s = SessionDefaults{}.duration_s;
    return p;
}

TEST(Station, FreshDefaultsFindNorthWithin3SigmaOfTheTruth) {
    FreshStation f{SimulatorChoice{}, SiteSettings{}.latitude_rad * kRadToDeg};
    f.find(defaultPlan(SiteSettings{}.latitude_rad * kRadToDeg));
    ASSERT_EQ(f.outcome->state, session::SessionState::Done) << f.outcome->reason.toStdString();
    const double error = std::remainder(f.outcome->result.azimuth_rad - SimulatorChoice{}.azimuth_rad, kTwoPi);
    EXPECT_LT(std::abs(error), 3.0 * f.outcome->result.sigma_rad)
        << test::arcsec(error) << "\" off, sigma " << test::arcsec(f.outcome->result.sigma_rad);
    EXPECT_TRUE(f.outcome->quality.valid) << f.outcome->quality.reason;
}

TEST(Station, ThePapersTurntablePresetWithItsCalibrationIsWithin3Sigma) {
    SimulatorChoice choice;
    choice.paperEncoderError = true;
    FreshStation f{choice};
    session::SessionPlan p = defaultPlan();
    const LoadedCalibration cal = paperTurntableCalibration();
    EXPECT_EQ(cal.cal.series.harmonics().size(), paperTurntableError().harmonics().size());
    p.calibration = cal.cal.series;
    p.compensation = true;
    f.find(p);
    ASSERT_EQ(f.outcome->state, session::SessionState::Done) << f.outcome->reason.toStdString();
    const double error = std::remainder(f.outcome->result.azimuth_rad - choice.azimuth_rad, kTwoPi);
    EXPECT_LT(std::abs(error), 3.0 * f.outcome->result.sigma_rad) << test::arcsec(error);
    // The uncompensated twin shows what the preset's error does (about 0.5 deg here).
    ASSERT_TRUE(f.outcome->alternate && f.outcome->alternate->valid);
    EXPECT_GT(std::abs(std::remainder(f.outcome->alternate->azimuth_rad - choice.azimuth_rad, kTwoPi)),
              0.3 * kDegToRad);
}

TEST(Station, TheSimulatorFollowsTheSessionsLatitude) {
    FreshStation f{SimulatorChoice{}, 30.0};
    f.find(defaultPlan(50.0));  // typed after connecting at 30 deg
    ASSERT_EQ(f.outcome->state, session::SessionState::Done) << f.outcome->reason.toStdString();
    EXPECT_NEAR(f.outcome->result.earthRateRatio, 1.0, 0.05);  // was cos 30 / cos 50 = 1.35
    EXPECT_DOUBLE_EQ(f.station.deviceSettings().simulation.site.latitude_rad, 50.0 * kDegToRad);
}

TEST(Station, SimulatorPresetCarriesThePapersTurntableError) {
    SimulatorChoice c;
    EXPECT_FALSE(c.paperEncoderError);  // an ideal encoder out of the box
    c.paperEncoderError = true;
    Site site;
    site.latitude_rad = 0.5;
    const SimulationConfig cfg = simulationFor(c, site, Instrument{});
    EXPECT_EQ(cfg.table.periodic.harmonics().size(), 5u);
    EXPECT_NEAR(cfg.table.periodic.harmonics()[0].sin, -2.2607 * kArcsecToRad, 1e-15);
    EXPECT_DOUBLE_EQ(cfg.azimuth_rad, c.azimuth_rad);
    c.paperEncoderError = false;
    EXPECT_TRUE(simulationFor(c, site, Instrument{}).table.periodic.empty());
}

}  // namespace
}  // namespace nf::op

namespace nf::op {
namespace {

// Two serial ports that do not exist: one message naming both, no "disconnected" for ports
// that never opened, and a station that connects to the simulator afterwards.
TEST(Station, AbsentPortsGiveOneMessageNamingBothAndTheStationRecovers) {
    test::qtApp();
    Station station;
    QStringList errors;
    QList<LinkState> states;
    QObject::connect(&station, &Station::deviceError, [&](const QString& m) { errors << m; });
    QObject::connect(&station, &Station::linkStateChanged, [&](LinkState s, const QString&) { states << s; });
    devices::DeviceSettings s;
    s.backend = devices::DeviceSettings::Backend::Serial;
    s.turntablePort = QStringLiteral("/dev/ttyNF-absent-9");
    s.gyroPort = QStringLiteral("/dev/ttyNF-absent-8");
    EXPECT_EQ(station.connectDevices(s), QString());
    test::waitFor([] { return false; }, 300);  // anything late would arrive now
    ASSERT_EQ(errors.size(), 1) << errors.join(QStringLiteral(" | ")).toStdString();
    EXPECT_TRUE(errors.front().contains(QStringLiteral("/dev/ttyNF-absent-9"))) << errors.front().toStdString();
    EXPECT_TRUE(errors.front().contains(QStringLiteral("/dev/ttyNF-absent-8"))) << errors.front().toStdString();
    EXPECT_FALSE(errors.front().contains(QStringLiteral("disconnected"))) << errors.front().toStdString();
    EXPECT_EQ(station.linkState(), LinkState::Disconnected);
    ASSERT_FALSE(states.isEmpty());
    EXPECT_EQ(states.back(), LinkState::Disconnected);

    devices::DeviceSettings sim;
    sim.simulation = test::paperSession(10.0, 1);
    sim.timeScale = 50.0;
    EXPECT_EQ(station.connectDevices(sim), QString());
    EXPECT_TRUE(test::waitFor([&] { return station.linkState() == LinkState::Connected; }, 3000));
    EXPECT_EQ(errors.size(), 1);
}

}  // namespace
}  // namespace nf::op
