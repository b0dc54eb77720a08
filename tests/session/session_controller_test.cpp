// The session controller on the simulated instrument, in accelerated time: a whole session,
// a reversal, compensation, and abort and device faults in every state.
#include <gtest/gtest.h>

#include <cmath>

#include "app/session/session_controller.h"
#include "devices/device_factory.h"
#include "devices/simulated/simulated_instrument.h"
#include "qt_wait.h"
#include "simulated_devices.h"
#include "session.h"

namespace nf::session {
namespace {

using devices::Devices;
using test::waitFor;

struct Rig {
    Devices d;
    std::unique_ptr<SessionController> controller;
    QList<SessionState> states;
    bool finished = false;

    Rig(const SimulationConfig& truth, double timeScale) {
        test::connectSimulated(truth, timeScale, d);
        Instrument profile = truth.instrument;
        profile.arw_rad_sqrt_s = truth.gyro.arw_rad_sqrt_s;
        controller = std::make_unique<SessionController>(d.turntable.get(), d.acquisition.get(), profile);
        QObject::connect(controller.get(), &SessionController::stateChanged,
                         [this](SessionState st, const QString&) { states << st; });
        QObject::connect(controller.get(), &SessionController::finished,
                         [this](const SessionOutcome&) { finished = true; });
    }
    double tableRate() { return d.simulated->world().turntable().trueRate(); }
};

SessionPlan planFor(const SimulationConfig& truth, double duration) {
    SessionPlan p;
    p.site = truth.site;
    p.duration_s = duration;
    return p;
}

TEST(SessionController, FullSimulatedSessionReachesDoneWithTheRightAzimuth) {
    SimulationConfig truth = test::paperSession(123.0, 1);
    truth.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    Rig rig(truth, 300.0);
    int live = 0;
    QObject::connect(rig.controller.get(), &SessionController::liveEstimate, [&](const FindResult&) { ++live; });
    ASSERT_EQ(rig.controller->start(planFor(truth, 600)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 30000));
    const SessionOutcome& o = rig.controller->outcome();
    ASSERT_EQ(o.state, SessionState::Done) << o.reason.toStdString();
    ASSERT_TRUE(o.result.valid);
    EXPECT_LT(std::abs(test::azimuthError(o.result, truth)), 3.0 * o.result.sigma_rad);
    EXPECT_NEAR(o.acquired_s, 600.0, 0.5);
    EXPECT_GT(live, 100);
    // The states in order.
    const QList<SessionState> expected{SessionState::Preparing, SessionState::SpinningUp,   SessionState::Settling,
                                       SessionState::Acquiring, SessionState::SpinningDown, SessionState::Computing,
                                       SessionState::Done};
    EXPECT_EQ(rig.states, expected);
    EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 3000));  // left at rest
}

// Issue 12 D1: one CRC-valid frame with a corrupt gyro counter gave 346.86 deg +/- 9.78 deg
// (truth 226.54 deg), "Done". Now each is a counted gap and the azimuth stays right.
TEST(SessionController, CorruptButCrcValidFramesAreGapsNotAWrongAzimuth) {
    SimulationConfig truth = test::paperSession(226.54, 1);
    truth.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    Rig rig(truth, 300.0);
    rig.d.simulated->boardFaults().gyroSpikeFraction = 2e-5;  // about a dozen in 10 minutes
    SessionOutcome o;
    QObject::connect(rig.controller.get(), &SessionController::finished, [&](const SessionOutcome& out) { o = out; });
    ASSERT_EQ(rig.controller->start(planFor(truth, 600)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 30000));
    ASSERT_EQ(o.state, SessionState::Done) << o.reason.toStdString();
    EXPECT_GE(o.link.implausible, 2u);
    EXPECT_EQ(o.link.implausible % 2, 0u);  // the jump to each corrupt value and the one back
    EXPECT_LT(std::abs(test::azimuthError(o.result, truth)), 3.0 * o.result.sigma_rad);
    EXPECT_NEAR(o.result.earthRateRatio, 1.0, 0.05);
}

// The quality gate ends a session whose model does not fit as Failed, with the reason, and
// keeps the refused estimate's figures.
TEST(SessionController, AResultOutsideTheQualityLimitsFailsTheSession) {
    SimulationConfig truth = test::paperSession(226.54, 1);
    truth.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    Rig rig(truth, 300.0);
    SessionOutcome o;
    QObject::connect(rig.controller.get(), &SessionController::finished, [&](const SessionOutcome& out) { o = out; });
    SessionPlan plan = planFor(truth, 300);
    plan.site.latitude_rad = 55.0 * kDegToRad;  // not where the instrument is: ratio 1.5
    ASSERT_EQ(rig.controller->start(plan), QString());
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 30000));
    EXPECT_EQ(o.state, SessionState::Failed);
    EXPECT_TRUE(o.reason.contains("Earth-rate ratio")) << o.reason.toStdString();
    EXPECT_FALSE(o.result.valid);
    ASSERT_TRUE(o.rejected.has_value());
    EXPECT_GT(o.rejected->earthRateRatio, 1.3);
    EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 3000));
}

TEST(SessionController, ReversalCancelsTheEncoderFirstHarmonicWithoutCalibration) {
    SimulationConfig truth = test::paperSession(226.54, 1);
    truth.table.periodic = test::paperEq12();
    Rig rig(truth, 300.0);
    SessionPlan plan = planFor(truth, 360);
    plan.reversal = true;
    ASSERT_EQ(rig.controller->start(plan), QString());
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 30000));
    const SessionOutcome& o = rig.controller->outcome();
    ASSERT_EQ(o.state, SessionState::Done) << o.reason.toStdString();
    EXPECT_TRUE(o.result.reversal);
    EXPECT_TRUE(rig.states.contains(SessionState::Reversing));
    EXPECT_LT(std::abs(test::arcsec(test::azimuthError(o.result, truth))), 20.0)
        << "positive " << o.result.positive.azimuth_rad * kRadToDeg << " (" << o.result.positive.turns << " turns, "
        << o.result.positive.samples << ") negative " << o.result.negative.azimuth_rad * kRadToDeg << " ("
        << o.result.negative.turns << " turns, " << o.result.negative.samples << "), excluded "
        << o.result.excludedIncrements;
}

TEST(SessionController, CompensationGivesBothResults) {
    SimulationConfig truth = test::paperSession(226.54, 1);
    truth.table.periodic = test::paperEq12();
    Rig rig(truth, 300.0);
    SessionPlan plan = planFor(truth, 180);
    plan.compensation = true;
    plan.calibration = test::paperEq12();
    ASSERT_EQ(rig.controller->start(plan), QString());
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 30000));
    const SessionOutcome& o = rig.controller->outcome();
    ASSERT_EQ(o.state, SessionState::Done) << o.reason.toStdString();
    ASSERT_TRUE(o.alternate.has_value());
    EXPECT_TRUE(o.compensated);
    EXPECT_LT(std::abs(test::arcsec(test::azimuthError(o.result, truth))), 10.0);
    EXPECT_GT(std::abs(test::azimuthError(*o.alternate, truth)) * kRadToDeg, 0.4);
}

class AbortIn : public ::testing::TestWithParam<SessionState> {};

TEST_P(AbortIn, StopsTheTableAndKeepsTheData) {
    const SessionState when = GetParam();
    SimulationConfig truth = test::paperSession(50.0, 1);
    Rig rig(truth, 20.0);
    SessionPlan plan = planFor(truth, 60);
    plan.reversal = true;
    ASSERT_EQ(rig.controller->start(plan), QString());
    ASSERT_TRUE(waitFor([&] { return rig.controller->state() == when; }, 20000)) << stateName(when).toStdString();
    if (when == SessionState::Acquiring) waitFor([] { return false; }, 200);
    const std::size_t before = rig.controller->recorded().size();
    rig.controller->abort();
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 10000));
    EXPECT_EQ(rig.controller->outcome().state, SessionState::Aborted);
    EXPECT_GE(rig.controller->recorded().size(), before);
    if (when == SessionState::Acquiring || when == SessionState::Reversing) {
        EXPECT_GT(rig.controller->recorded().size(), 0u);
    }
    EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 5000));
    EXPECT_FALSE(rig.d.acquisition->isStreaming());
}

INSTANTIATE_TEST_SUITE_P(EveryState, AbortIn,
                         ::testing::Values(SessionState::SpinningUp, SessionState::Settling, SessionState::Acquiring,
                                           SessionState::Reversing),
                         [](const auto& info) { return stateName(info.param).toStdString(); });

class FaultIn : public ::testing::TestWithParam<std::tuple<SessionState, test::DeviceFault>> {};

TEST_P(FaultIn, EndsAsFailedWithTheReasonAndKeepsTheData) {
    const auto [when, fault] = GetParam();
    SimulationConfig truth = test::paperSession(50.0, 1);
    Rig rig(truth, 20.0);
    SessionPlan plan = planFor(truth, 60);
    plan.reversal = true;
    ASSERT_EQ(rig.controller->start(plan), QString());
    ASSERT_TRUE(waitFor([&] { return rig.controller->state() == when; }, 20000));
    if (when == SessionState::Acquiring) waitFor([] { return false; }, 200);
    const std::size_t before = rig.controller->recorded().size();
    const QString expected = test::injectDeviceFault(*rig.d.simulated, fault);
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 10000));
    const SessionOutcome& o = rig.controller->outcome();
    EXPECT_EQ(o.state, SessionState::Failed);
    EXPECT_TRUE(o.reason.contains(expected)) << o.reason.toStdString();
    EXPECT_GE(rig.controller->recorded().size(), before);
    // The table is left at rest: stopped by the controller, or coasting down after a drive
    // fault. (An unplugged controller cannot be told; the simulated one keeps turning.)
    if (fault != test::DeviceFault::TurntableUnplugged) {
        EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 5000));
    }
}

std::string faultName(const ::testing::TestParamInfo<std::tuple<SessionState, test::DeviceFault>>& info) {
    return stateName(std::get<0>(info.param)).toStdString() + test::deviceFaultName(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(
    EveryState, FaultIn,
    ::testing::Combine(::testing::Values(SessionState::SpinningUp, SessionState::Settling, SessionState::Acquiring,
                                         SessionState::Reversing),
                       ::testing::Values(test::DeviceFault::BoardUnplugged, test::DeviceFault::DriveFault,
                                         test::DeviceFault::BoardStalled, test::DeviceFault::TurntableUnplugged)),
    faultName);

TEST(SessionController, ATableThatNeverSettlesFailsAfterTheSettleTimeout) {
    SimulationConfig truth = test::paperSession(80.0, 1);
    Rig rig(truth, 50.0);
    SessionPlan plan = planFor(truth, 60);
    // A steadiness no drive reaches: one encoder count in a 0.2 s window is already 1e-5.
    plan.settleTolerance = 1e-7;
    plan.settleTimeout_s = 15.0;
    ASSERT_EQ(rig.controller->start(plan), QString());
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 20000));
    const SessionOutcome& o = rig.controller->outcome();
    EXPECT_EQ(o.state, SessionState::Failed);
    EXPECT_TRUE(o.reason.contains("did not settle")) << o.reason.toStdString();
    EXPECT_FALSE(rig.states.contains(SessionState::Acquiring));
    EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 5000));
    plan.settleTimeout_s = 1.0;  // not longer than the settle time
    EXPECT_FALSE(validate(plan).isEmpty());
}

TEST(SessionController, AFaultLatchedInOneSessionIsClearedWhenTheNextStarts) {
    SimulationConfig truth = test::paperSession(80.0, 1);
    Rig rig(truth, 50.0);
    ASSERT_EQ(rig.controller->start(planFor(truth, 60)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.controller->state() == SessionState::Acquiring; }, 20000));
    rig.d.simulated->world().turntable().injectFault(devicesim::TurntableFault::Drive);
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 10000));
    ASSERT_EQ(rig.controller->outcome().state, SessionState::Failed);
    ASSERT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 10000));  // coasted down, fault latched
    rig.finished = false;
    ASSERT_EQ(rig.controller->start(planFor(truth, 60)), QString());
    EXPECT_TRUE(waitFor([&] { return rig.controller->state() == SessionState::Acquiring || rig.finished; }, 20000));
    EXPECT_EQ(rig.controller->state(), SessionState::Acquiring) << rig.controller->outcome().reason.toStdString();
    rig.controller->abort();
    EXPECT_TRUE(waitFor([&] { return rig.finished; }, 10000));
}

// Issue 14: the controller unwrapped the board clock itself, and a frame whose time_us went
// back (a repeated or reordered frame with a valid CRC) made
// static_cast<quint32>(s.time_us - lastTimeUs_) jump by about 4295 s: a 60 s session ended at
// once with "4295 s acquired". The run's clock is now the EpochBuilder's, which refuses it.
TEST(SessionController, ARepeatedOrBackwardBoardTimeDoesNotJumpTheClock) {
    SimulationConfig truth = test::paperSession(80.0, 1);
    Rig rig(truth, 50.0);
    ASSERT_EQ(rig.controller->start(planFor(truth, 60)), QString());
    int injected = 0;
    int acquiredBatches = 0;
    devices::Acquisition* board = rig.d.acquisition.get();
    QObject::connect(board, &devices::Acquisition::samplesReceived, [&](const QVector<Sample>& v) {
        if (injected > 0 || v.isEmpty() || rig.controller->state() != SessionState::Acquiring) return;
        if (++acquiredBatches < 5) return;  // well inside the acquisition
        injected = 2;
        Sample repeated = v.back();
        Sample backward = v.back();
        backward.time_us -= 1000;
        emit board->samplesReceived(QVector<Sample>{repeated, backward});
    });
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 20000));
    ASSERT_EQ(injected, 2);
    const SessionOutcome& o = rig.controller->outcome();
    EXPECT_EQ(o.state, SessionState::Done) << o.reason.toStdString();
    EXPECT_NEAR(o.acquired_s, 60.0, 0.5);
    EXPECT_GT(o.samples, static_cast<quint64>(59.0 * truth.instrument.sample_rate_hz));
}

TEST(SessionController, RefusesToStartWithoutDevicesOrWithABadPlan) {
    SimulationConfig truth = test::paperSession(50.0, 1);
    Rig rig(truth, 20.0);
    SessionPlan bad = planFor(truth, 0.5);
    EXPECT_TRUE(rig.controller->start(bad).contains("duration"));
    SessionPlan comp = planFor(truth, 60);
    comp.compensation = true;
    EXPECT_TRUE(rig.controller->start(comp).contains("calibration"));
    rig.d.acquisition->disconnectDevice();
    EXPECT_TRUE(rig.controller->start(planFor(truth, 60)).contains("not connected"));
}

}  // namespace
}  // namespace nf::session
