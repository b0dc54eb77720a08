// Every end of a session leaves the table at rest, confirmed by the controller before the
// session reports its end (the CLI and the GUI may exit the moment it does): the board
// unplugged at random moments, aborts at random moments, a normal finish, the calibration
// procedure; and when the turntable itself is gone, a loud outcome and the controller's own
// watchdog stopping the table.
#include <gtest/gtest.h>

#include <random>

#include "app/session/calibration_controller.h"
#include "app/session/session_controller.h"
#include "devices/device_factory.h"
#include "devices/simulated/simulated_instrument.h"
#include "qt_wait.h"
#include "simulated_devices.h"
#include "session.h"

namespace nf::session {
namespace {

using test::waitFor;

// What the simulated controller was doing at the instant the session reported its end.
struct AtEnd {
    bool seen = false;
    double rate = -1.0;
    devicesim::TurntableState state = devicesim::TurntableState::Fault;
};

struct Rig {
    devices::Devices d;
    std::unique_ptr<SessionController> controller;
    SessionOutcome outcome;
    AtEnd atEnd;

    Rig(const SimulationConfig& truth, double timeScale) {
        test::connectSimulated(truth, timeScale, d);
        Instrument profile = truth.instrument;
        profile.arw_rad_sqrt_s = truth.gyro.arw_rad_sqrt_s;
        controller = std::make_unique<SessionController>(d.turntable.get(), d.acquisition.get(), profile);
        QObject::connect(controller.get(), &SessionController::finished, [this](const SessionOutcome& o) {
            outcome = o;
            atEnd = {true, table().trueRate(), table().state()};
        });
    }
    devicesim::TurntableModel& table() { return d.simulated->world().turntable(); }
};

SessionPlan planFor(const SimulationConfig& truth, double duration) {
    SessionPlan p;
    p.site = truth.site;
    p.duration_s = duration;
    return p;
}

void expectAtRestAtTheEnd(const Rig& rig, const std::string& trial) {
    ASSERT_TRUE(rig.atEnd.seen) << trial;
    EXPECT_EQ(rig.atEnd.rate, 0.0) << trial << ": " << rig.outcome.reason.toStdString();
    EXPECT_EQ(rig.atEnd.state, devicesim::TurntableState::Idle) << trial;
    EXPECT_TRUE(rig.outcome.tableAtRest) << trial;
}

TEST(TableSafety, BoardUnpluggedAtFiftyRandomMomentsEndsWithTheTableAtRest) {
    const SimulationConfig truth = test::paperSession(77.0, 1);
    std::mt19937 rng(20261217);
    std::uniform_int_distribution<int> momentMs(0, 160);  // spin-up, settling, acquiring, spin-down
    int failed = 0;
    for (int trial = 0; trial < 50; ++trial) {
        Rig rig(truth, 200.0);
        ASSERT_EQ(rig.controller->start(planFor(truth, 20)), QString());
        waitFor([] { return false; }, momentMs(rng));
        const bool endedBefore = rig.atEnd.seen;
        rig.d.simulated->unplugBoard();
        ASSERT_TRUE(waitFor([&] { return rig.atEnd.seen; }, 10000)) << "trial " << trial;
        expectAtRestAtTheEnd(rig, "trial " + std::to_string(trial));
        if (!endedBefore && rig.outcome.state == SessionState::Failed) ++failed;
    }
    EXPECT_GE(failed, 25);  // most unplugs land inside the session, not after it
}

TEST(TableSafety, AbortAtRandomMomentsAndANormalFinishEndWithTheTableAtRest) {
    const SimulationConfig truth = test::paperSession(77.0, 1);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> momentMs(0, 120);
    for (int trial = 0; trial < 10; ++trial) {
        Rig rig(truth, 200.0);
        SessionPlan plan = planFor(truth, 20);
        plan.reversal = trial % 2 == 1;
        ASSERT_EQ(rig.controller->start(plan), QString());
        waitFor([] { return false; }, momentMs(rng));
        rig.controller->abort();
        ASSERT_TRUE(waitFor([&] { return rig.atEnd.seen; }, 10000));
        expectAtRestAtTheEnd(rig, "abort " + std::to_string(trial));
    }
    Rig rig(truth, 200.0);
    ASSERT_EQ(rig.controller->start(planFor(truth, 20)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.atEnd.seen; }, 10000));
    EXPECT_EQ(rig.outcome.state, SessionState::Done) << rig.outcome.reason.toStdString();
    expectAtRestAtTheEnd(rig, "finish");
}

TEST(TableSafety, ADriveFaultEndsOnceTheTableHasCoastedToRest) {
    const SimulationConfig truth = test::paperSession(77.0, 1);
    Rig rig(truth, 100.0);
    ASSERT_EQ(rig.controller->start(planFor(truth, 60)), QString());
    ASSERT_TRUE(waitFor([&] { return rig.controller->state() == SessionState::Acquiring; }, 5000));
    rig.table().injectFault(devicesim::TurntableFault::Drive);
    ASSERT_TRUE(waitFor([&] { return rig.atEnd.seen; }, 10000));
    EXPECT_EQ(rig.outcome.state, SessionState::Failed);
    EXPECT_EQ(rig.atEnd.rate, 0.0);
    EXPECT_TRUE(rig.outcome.tableAtRest) << rig.outcome.reason.toStdString();
}

TEST(TableSafety, AGoneTurntableIsReportedLoudlyAndItsWatchdogStopsTheTable) {
    const SimulationConfig truth = test::paperSession(77.0, 1);
    Rig rig(truth, 20.0);
    SessionPlan plan = planFor(truth, 120);
    plan.turntableWatchdog_s = 0.5;
    ASSERT_EQ(rig.controller->start(plan), QString());
    ASSERT_TRUE(waitFor([&] { return rig.controller->state() == SessionState::Acquiring; }, 5000));
    // Fed by the driver, the watchdog does not trip during a session however long.
    waitFor([] { return false; }, 1500);
    EXPECT_EQ(rig.controller->state(), SessionState::Acquiring);
    EXPECT_FALSE(rig.table().watchdogTripped());
    rig.d.simulated->unplugTurntable();
    ASSERT_TRUE(waitFor([&] { return rig.atEnd.seen; }, 5000));
    EXPECT_EQ(rig.outcome.state, SessionState::Failed);
    EXPECT_FALSE(rig.outcome.tableAtRest);
    EXPECT_TRUE(rig.outcome.reason.contains("could not be confirmed at rest")) << rig.outcome.reason.toStdString();
    EXPECT_TRUE(rig.outcome.reason.contains("stop it by hand")) << rig.outcome.reason.toStdString();
    // Nobody can tell it any more; after 0.5 s of silence the controller stops by itself.
    EXPECT_TRUE(waitFor([&] { return rig.table().trueRate() == 0.0; }, 3000));
    EXPECT_TRUE(rig.table().watchdogTripped());
}

TEST(TableSafety, CalibrationEndsWithTheTableAtRestWhenTheBoardIsUnplugged) {
    const SimulationConfig truth = test::paperSession(77.0, 1);
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> momentMs(0, 150);
    for (int trial = 0; trial < 5; ++trial) {
        test::qtApp();
        devices::DeviceSettings s;
        s.simulation = truth;
        s.timeScale = 200.0;
        devices::Devices d;
        ASSERT_EQ(devices::createDevices(s, d), QString());
        bool tt = false, board = false;
        QObject::connect(d.turntable.get(), &devices::Turntable::connected, [&](const QString&) { tt = true; });
        QObject::connect(d.acquisition.get(), &devices::Acquisition::connected,
                         [&](const devices::BoardInfo&) { board = true; });
        d.turntable->connectDevice();
        d.acquisition->connectDevice();
        ASSERT_TRUE(waitFor([&] { return tt && board; }, 3000));
        CalibrationController controller(d.turntable.get(), d.acquisition.get(), truth.instrument);
        AtEnd atEnd;
        CalibrationOutcome outcome;
        QObject::connect(&controller, &CalibrationController::finished, [&](const CalibrationOutcome& o) {
            outcome = o;
            atEnd = {true, d.simulated->world().turntable().trueRate(), d.simulated->world().turntable().state()};
        });
        CalibrationPlan plan;
        plan.site = truth.site;
        plan.turns = 4;
        plan.fit.minTurns = 2;
        ASSERT_EQ(controller.start(plan), QString());
        waitFor([] { return false; }, momentMs(rng));
        d.simulated->unplugBoard();
        ASSERT_TRUE(waitFor([&] { return atEnd.seen; }, 10000));
        EXPECT_EQ(atEnd.rate, 0.0) << trial << " " << outcome.reason.toStdString();
        EXPECT_TRUE(outcome.tableAtRest) << trial;
    }
}

}  // namespace
}  // namespace nf::session
