// Controller tests on the in-process simulated instrument: create both devices and connect
// them, in one place, so that each test's rig states only what it checks.
#pragma once

#include <gtest/gtest.h>

#include <QObject>
#include <QString>

#include "devices/device_factory.h"
#include "devices/simulated/simulated_instrument.h"
#include "qt_wait.h"

namespace nf::test {

/// Create the simulated devices of `truth` at `timeScale` (simulated seconds per wall second)
/// into `d` and connect both. Returns false, with a test failure, when that does not succeed
/// within 3 s.
inline bool connectSimulated(const SimulationConfig& truth, double timeScale, devices::Devices& d) {
    qtApp();
    devices::DeviceSettings s;
    s.simulation = truth;
    s.timeScale = timeScale;
    if (const QString e = devices::createDevices(s, d); !e.isEmpty()) {
        ADD_FAILURE() << e.toStdString();
        return false;
    }
    bool tt = false, board = false;
    QObject watch;  // the connections below end with it, so nothing writes to tt/board later
    QObject::connect(d.turntable.get(), &devices::Turntable::connected, &watch, [&](const QString&) { tt = true; });
    QObject::connect(d.acquisition.get(), &devices::Acquisition::connected, &watch,
                     [&](const devices::BoardInfo&) { board = true; });
    d.turntable->connectDevice();
    d.acquisition->connectDevice();
    const bool ok = waitFor([&] { return tt && board; }, 3000);
    EXPECT_TRUE(ok) << "the simulated devices did not connect";
    return ok;
}

/// The device faults the controller tests inject, in the order of their ctest names.
enum class DeviceFault { BoardUnplugged, DriveFault, BoardStalled, TurntableUnplugged };

inline const char* deviceFaultName(DeviceFault fault) {
    static const char* names[] = {"BoardUnplugged", "DriveFault", "BoardStalled", "TurntableUnplugged"};
    return names[static_cast<int>(fault)];
}

/// Inject `fault` into the simulated instrument; returns the word the failed session's or
/// calibration's reason must contain.
inline QString injectDeviceFault(devices::SimulatedInstrument& sim, DeviceFault fault) {
    switch (fault) {
    case DeviceFault::BoardUnplugged: sim.unplugBoard(); return "disconnected";
    case DeviceFault::DriveFault: sim.world().turntable().injectFault(devicesim::TurntableFault::Drive); return "fault";
    case DeviceFault::BoardStalled: sim.boardFaults().stalled = true; return "stalled";
    case DeviceFault::TurntableUnplugged: sim.unplugTurntable(); return "disconnected";
    }
    return {};
}

}  // namespace nf::test
