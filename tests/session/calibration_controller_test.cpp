// The calibration procedure on the simulated instrument, in accelerated time: a whole run that
// recovers the paper's eq. 12 turntable, abort and device faults that end it cleanly keeping
// the data, and refused plans.
#include <gtest/gtest.h>

#include <cmath>

#include "app/session/calibration_controller.h"
#include "devices/device_factory.h"
#include "devices/simulated/simulated_instrument.h"
#include "qt_wait.h"
#include "simulated_devices.h"
#include "session.h"

namespace nf::session {
namespace {

using test::waitFor;

struct Rig {
    devices::Devices d;
    std::unique_ptr<CalibrationController> controller;
    QList<CalibrationState> states;
    QList<int> runs;
    bool finished = false;

    Rig(const SimulationConfig& truth, double timeScale) {
        test::connectSimulated(truth, timeScale, d);
        controller = std::make_unique<CalibrationController>(d.turntable.get(), d.acquisition.get(), truth.instrument);
        QObject::connect(controller.get(), &CalibrationController::stateChanged,
                         [this](CalibrationState st, const QString&) { states << st; });
        QObject::connect(controller.get(), &CalibrationController::runStarted, [this](int, int dir) { runs << dir; });
        QObject::connect(controller.get(), &CalibrationController::finished,
                         [this](const CalibrationOutcome&) { finished = true; });
    }
    double tableRate() { return d.simulated->world().turntable().trueRate(); }
};

SimulationConfig quietEq12() {
    SimulationConfig truth = test::paperSession(226.54, 1);
    truth.table.periodic = test::paperEq12();
    truth.gyro.arw_rad_sqrt_s = 0.00003 * kDegToRad / 60.0;
    return truth;
}

CalibrationPlan planFor(const SimulationConfig& truth, int turns) {
    CalibrationPlan p;
    p.site = truth.site;
    p.turns = turns;
    return p;
}

TEST(CalibrationController, WholeProcedureRecoversTheTurntableError) {
    const SimulationConfig truth = quietEq12();
    Rig rig(truth, 400.0);
    int progress = 0;
    QObject::connect(rig.controller.get(), &CalibrationController::progress, [&](int, double, double) { ++progress; });
    quint64 streamed[2] = {0, 0};
    QObject::connect(rig.controller.get(), &CalibrationController::samplesRecorded,
                     [&](int run, const QVector<Sample>& v) { streamed[run] += static_cast<quint64>(v.size()); });
    ASSERT_EQ(rig.controller->start(planFor(truth, 3)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 60000));
    const CalibrationOutcome& o = rig.controller->outcome();
    ASSERT_EQ(o.state, CalibrationState::Done) << o.reason.toStdString();
    ASSERT_TRUE(o.fit.valid);
    const QList<CalibrationState> expected{
        CalibrationState::Preparing,    CalibrationState::SpinningUp, CalibrationState::Settling,
        CalibrationState::Acquiring,    CalibrationState::Reversing,  CalibrationState::Acquiring,
        CalibrationState::SpinningDown, CalibrationState::Fitting,    CalibrationState::Done};
    EXPECT_EQ(rig.states, expected);
    EXPECT_EQ(rig.runs, (QList<int>{+1, -1}));
    EXPECT_GT(progress, 100);
    for (int run = 0; run < 2; ++run) {
        EXPECT_NEAR(o.turnsDone[run], 3.0, 0.01);
        EXPECT_EQ(streamed[run], rig.controller->recorded(run).size());
        EXPECT_EQ(o.samples[run], rig.controller->recorded(run).size());
    }
    EXPECT_NEAR(o.fit.positive.turns, 3.0, 0.05);
    EXPECT_NEAR(o.fit.negative.turns, 3.0, 0.05);
    const HarmonicSeries eq12 = test::paperEq12();
    for (int k = 1; k <= 5; ++k) {
        EXPECT_NEAR(test::arcsec(o.fit.harmonics[static_cast<std::size_t>(k - 1)].sin),
                    test::arcsec(eq12.harmonics()[static_cast<std::size_t>(k - 1)].sin), 0.03)
            << k;
        EXPECT_NEAR(test::arcsec(o.fit.harmonics[static_cast<std::size_t>(k - 1)].cos),
                    test::arcsec(eq12.harmonics()[static_cast<std::size_t>(k - 1)].cos), 0.03)
            << k;
    }
    EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 3000));
}

class CalibrationAbortIn : public ::testing::TestWithParam<CalibrationState> {};

TEST_P(CalibrationAbortIn, StopsTheTableAndKeepsTheData) {
    const CalibrationState when = GetParam();
    const SimulationConfig truth = quietEq12();
    Rig rig(truth, 40.0);
    ASSERT_EQ(rig.controller->start(planFor(truth, 2)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.controller->state() == when; }, 20000)) << stateName(when).toStdString();
    if (when == CalibrationState::Acquiring) waitFor([] { return false; }, 200);
    const std::size_t before = rig.controller->recorded(0).size();
    rig.controller->abort();
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 10000));
    EXPECT_EQ(rig.controller->outcome().state, CalibrationState::Aborted);
    EXPECT_FALSE(rig.controller->outcome().fit.valid);
    EXPECT_GE(rig.controller->recorded(0).size(), before);
    if (when == CalibrationState::Acquiring || when == CalibrationState::Reversing) {
        EXPECT_GT(rig.controller->recorded(0).size(), 0u);
    }
    EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 5000));
    EXPECT_FALSE(rig.d.acquisition->isStreaming());
}

INSTANTIATE_TEST_SUITE_P(EveryState, CalibrationAbortIn,
                         ::testing::Values(CalibrationState::SpinningUp, CalibrationState::Settling,
                                           CalibrationState::Acquiring, CalibrationState::Reversing),
                         [](const auto& info) { return stateName(info.param).toStdString(); });

class CalibrationFaultIn : public ::testing::TestWithParam<std::tuple<CalibrationState, test::DeviceFault>> {};

TEST_P(CalibrationFaultIn, EndsAsFailedWithTheReasonAndKeepsTheData) {
    const auto [when, fault] = GetParam();
    const SimulationConfig truth = quietEq12();
    Rig rig(truth, 40.0);
    ASSERT_EQ(rig.controller->start(planFor(truth, 2)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.controller->state() == when; }, 20000));
    const std::size_t before = rig.controller->recorded(0).size();
    const QString expected = test::injectDeviceFault(*rig.d.simulated, fault);
    ASSERT_TRUE(waitFor([&] { return rig.finished; }, 10000));
    const CalibrationOutcome& o = rig.controller->outcome();
    EXPECT_EQ(o.state, CalibrationState::Failed);
    EXPECT_TRUE(o.reason.contains(expected)) << o.reason.toStdString();
    EXPECT_GE(rig.controller->recorded(0).size(), before);
    EXPECT_TRUE(waitFor([&] { return rig.tableRate() == 0.0; }, 5000));
}

std::string faultName(const ::testing::TestParamInfo<std::tuple<CalibrationState, test::DeviceFault>>& info) {
    return stateName(std::get<0>(info.param)).toStdString() + test::deviceFaultName(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(SomeStates, CalibrationFaultIn,
                         ::testing::Combine(::testing::Values(CalibrationState::Acquiring, CalibrationState::Reversing),
                                            ::testing::Values(test::DeviceFault::BoardUnplugged,
                                                              test::DeviceFault::DriveFault,
                                                              test::DeviceFault::BoardStalled)),
                         faultName);

TEST(CalibrationController, RefusesBadPlansAndMissingDevices) {
    const SimulationConfig truth = quietEq12();
    Rig rig(truth, 40.0);
    CalibrationPlan p = planFor(truth, 0);
    EXPECT_TRUE(rig.controller->start(p).contains("turns")) << rig.controller->start(p).toStdString();
    p = planFor(truth, 2);
    p.fit.minTurns = 3;
    EXPECT_TRUE(rig.controller->start(p).contains("fewer than the fit needs"));
    p = planFor(truth, 2);
    p.fit.order = 65;
    EXPECT_TRUE(rig.controller->start(p).contains("order"));
    rig.d.acquisition->disconnectDevice();
    EXPECT_TRUE(rig.controller->start(planFor(truth, 2)).contains("not connected"));
    EXPECT_EQ(rig.controller->state(), CalibrationState::Idle);
}

}  // namespace
}  // namespace nf::session
