// The simulated backend end to end, in process and in accelerated time: the real drivers and
// the real frame decoder over the simulated links, and the estimator on what arrives.
#include <gtest/gtest.h>

#include <cmath>

#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "devices/device_factory.h"
#include "devices/sim/simulated_world.h"
#include "devices/simulated/simulated_instrument.h"
#include "qt_wait.h"
#include "session.h"

namespace nf::devices {
namespace {

using test::waitFor;

struct Rig {
    Devices d;
    QVector<Sample> samples;
    QStringList errors;
    bool turntableUp = false, boardUp = false;

    explicit Rig(double timeScale, const SimulationConfig& config = test::paperSession(123.0, 1)) {
        test::qtApp();
        DeviceSettings s;
        s.backend = DeviceSettings::Backend::Simulated;
        s.simulation = config;
        s.timeScale = timeScale;
        EXPECT_EQ(createDevices(s, d), QString());
        QObject::connect(d.acquisition.get(), &Acquisition::samplesReceived,
                         [this](const QVector<Sample>& v) { samples += v; });
        QObject::connect(d.acquisition.get(), &Acquisition::errorOccurred, [this](const QString& m) { errors << m; });
        QObject::connect(d.turntable.get(), &Turntable::errorOccurred, [this](const QString& m) { errors << m; });
        QObject::connect(d.turntable.get(), &Turntable::connected, [this](const QString&) { turntableUp = true; });
        QObject::connect(d.acquisition.get(), &Acquisition::connected, [this](const BoardInfo&) { boardUp = true; });
        d.turntable->connectDevice();
        d.acquisition->connectDevice();
        EXPECT_TRUE(waitFor([this] { return turntableUp && boardUp; }, 3000)) << errors.join("; ").toStdString();
    }
};

// A stalled event loop in accelerated time: the simulation runs slower, it does not leap. A
// 0.25 s stall at 300x once moved the world by 75 s at once, past the table's 60 s to settle.
TEST(SimulatedWorld, AStallInAcceleratedTimeIsNotALeap) {
    devicesim::SimulatedWorld world(test::paperSession(123.0, 1));
    std::vector<std::uint8_t> frames;
    world.advanceWall(0.005, 300.0, frames);  // an ordinary 5 ms tick: 1.5 s, as scaled
    EXPECT_DOUBLE_EQ(world.time(), 1.5);
    world.advanceWall(0.25, 300.0, frames);  // a stall
    EXPECT_DOUBLE_EQ(world.time(), 1.5 + devicesim::SimulatedWorld::kMaxSimulatedStep_s);
    EXPECT_LE(devicesim::SimulatedWorld::kMaxSimulatedStep_s, 5.0);
    world.advanceWall(10.0, 1.0, frames);  // real time: the wall step is cut as before
    EXPECT_DOUBLE_EQ(world.time(),
                     1.5 + devicesim::SimulatedWorld::kMaxSimulatedStep_s + devicesim::SimulatedWorld::kMaxWallStep_s);
}

TEST(SimulatedBackend, ConnectsAndReportsIdentityAndConfiguration) {
    Rig rig(10.0);
    EXPECT_TRUE(rig.d.turntable->identity().startsWith("NF-TT"));
    const BoardInfo info = rig.d.acquisition->info();
    EXPECT_TRUE(info.identity.startsWith("NF-ACQ"));
    EXPECT_EQ(info.countsPerTurn, 1u << 24);
    EXPECT_NEAR(info.sampleRate_hz, 1000.0, 1e-9);
    EXPECT_NEAR(info.scaleFactor_rad * kRadToArcsec, 0.466, 1e-9);
}

TEST(SimulatedBackend, TenMinuteSessionInSecondsGivesTheSimulatedAzimuth) {
    SimulationConfig c = test::paperSession(123.0, 1);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    Rig rig(300.0, c);  // 300x: ten simulated minutes in about two seconds
    rig.d.turntable->setAcceleration(20.0 * kDegToRad);
    rig.d.turntable->setRate(10.0 * kDegToRad);
    ASSERT_TRUE(
        waitFor([&] { return rig.d.simulated->world().turntable().trueRate() >= 10.0 * kDegToRad - 1e-9; }, 2000));
    rig.d.acquisition->startStreaming();
    ASSERT_TRUE(waitFor([&] { return rig.samples.size() >= 600000; }, 20000)) << rig.samples.size();
    rig.d.acquisition->stopStreaming();
    ASSERT_TRUE(waitFor([&] { return !rig.d.acquisition->isStreaming(); }, 2000));
    EXPECT_TRUE(rig.errors.isEmpty()) << rig.errors.join("; ").toStdString();
    const LinkStatistics stats = rig.d.acquisition->statistics();
    EXPECT_EQ(stats.crcErrors, 0u);
    EXPECT_EQ(stats.lostFrames, 0u);

    EpochBuilder builder(c.instrument.counts_per_turn);
    const std::vector<Epoch> epochs = builder.convert(std::vector<Sample>(rig.samples.begin(), rig.samples.end()));
    const FindResult r = estimate(epochs, c.site, c.instrument, {});
    ASSERT_TRUE(r.valid) << r.problem;
    EXPECT_LT(std::abs(test::azimuthError(r, c)), 3.0 * r.sigma_rad);
    EXPECT_NEAR(r.sigma_rad * kRadToArcsec, 190.0, 0.15 * 190.0);  // Cramer-Rao for 10 minutes
    EXPECT_NEAR(r.earthRateRatio, 1.0, 0.1);
}

TEST(SimulatedBackend, FaultKnobsAreSeenByTheDecoder) {
    Rig rig(20.0);
    rig.d.simulated->boardFaults().dropFraction = 0.01;
    rig.d.simulated->boardFaults().corruptFraction = 0.01;
    rig.d.simulated->boardFaults().garbageFraction = 0.01;
    rig.d.acquisition->startStreaming();
    ASSERT_TRUE(waitFor([&] { return rig.samples.size() >= 20000; }, 10000));
    const LinkStatistics s = rig.d.acquisition->statistics();
    EXPECT_GT(s.crcErrors, 50u);
    EXPECT_GT(s.lostFrames, 300u);  // dropped and corrupted frames both leave gaps
    EXPECT_GT(s.resyncs, 50u);
    // Every sample that arrives is one the board sent intact.
    for (qsizetype i = 1; i < rig.samples.size(); ++i) ASSERT_NE(rig.samples[i].sequence, rig.samples[i - 1].sequence);
}

TEST(SimulatedBackend, UnplugEndsTheStreamWithAClearErrorAndKeepsTheSamples) {
    Rig rig(10.0);
    bool gone = false;
    QObject::connect(rig.d.acquisition.get(), &Acquisition::disconnected, [&](const QString&) { gone = true; });
    rig.d.acquisition->startStreaming();
    ASSERT_TRUE(waitFor([&] { return rig.samples.size() >= 2000; }, 5000));
    const qsizetype before = rig.samples.size();
    rig.d.simulated->unplugBoard();
    ASSERT_TRUE(waitFor([&] { return gone; }, 1000));
    EXPECT_FALSE(rig.d.acquisition->isStreaming());
    EXPECT_GE(rig.samples.size(), before);
    ASSERT_FALSE(rig.errors.isEmpty());
    EXPECT_TRUE(rig.errors.last().contains("device disconnected")) << rig.errors.last().toStdString();
}

TEST(SimulatedBackend, StalledBoardAndSilentTurntableAreReportedNotHung) {
    Rig rig(10.0);
    rig.d.acquisition->startStreaming();
    ASSERT_TRUE(waitFor([&] { return rig.samples.size() >= 1000; }, 5000));
    rig.d.simulated->boardFaults().stalled = true;
    ASSERT_TRUE(waitFor([&] { return rig.errors.join(" ").contains("stalled"); }, 1500))
        << rig.errors.join("; ").toStdString();

    rig.d.simulated->world().turntable().setStalled(true);
    rig.d.turntable->queryStatus();
    ASSERT_TRUE(waitFor([&] { return rig.errors.join(" ").contains("not answering"); }, 2000))
        << rig.errors.join("; ").toStdString();
}

TEST(SimulatedBackend, RefusalsAndFaultsComeBackAsErrors) {
    Rig rig(10.0);
    rig.d.turntable->setRate(500.0 * kDegToRad);  // beyond the controller's maximum
    ASSERT_TRUE(waitFor([&] { return !rig.errors.isEmpty(); }, 1000));
    EXPECT_TRUE(rig.errors.last().contains("refused")) << rig.errors.last().toStdString();
    rig.d.turntable->queryStatus();
    ASSERT_TRUE(waitFor([&] { return rig.d.turntable->status().state != TurntableStatus::State::Unknown; }, 1000));
    EXPECT_EQ(rig.d.turntable->status().state, TurntableStatus::State::Idle);
}

}  // namespace
}  // namespace nf::devices
