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

}  // namespace nf::test
