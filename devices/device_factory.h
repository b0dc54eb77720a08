// Builds the instrument the settings describe: the serial pair (port names and baud rates)
// or the simulated pair (core simulator parameters, time scale), behind the same Turntable and
// Acquisition interfaces, so the rest of the application never knows which it has.
#pragma once

#include <QString>

#include <memory>

#include "core/simulation_config.h"
#include "devices/acquisition.h"
#include "devices/turntable.h"

namespace nf::devices {

class SimulatedInstrument;

struct DeviceSettings {
    enum class Backend { Serial, Simulated };
    Backend backend = Backend::Simulated;
    QString turntablePort;
    qint32 turntableBaud = 115200;
    /// Path of a turntable profile (JSON, devices/modbus/turntable_profile.h): the turntable is
    /// then a Modbus RTU drive on turntablePort, with the profile's baud rate and framing
    /// (turntableBaud does not apply). Empty: the built-in line protocol. Serial backend only.
    QString turntableProfile;
    QString gyroPort;
    qint32 gyroBaud = 921600;
    /// A frame-profile file for a board that is not ours (docs/devices.md "Writing a frame
    /// profile"); empty: the built-in frame and protocol.
    QString gyroProfile;
    SimulationConfig simulation;  ///< the simulated instrument (truth, errors)
    double timeScale = 1.0;       ///< simulated seconds per wall second
};

struct Devices {
    std::unique_ptr<Turntable> turntable;
    std::unique_ptr<Acquisition> acquisition;
    /// The simulated instrument behind both (fault knobs, truth); null for serial devices.
    std::unique_ptr<SimulatedInstrument> simulated;
    ~Devices();
    Devices();
    Devices(Devices&&) noexcept;
    Devices& operator=(Devices&&) noexcept;
};

/// "" and the devices, or an error naming the setting that is wrong (no device is opened yet:
/// call connectDevice() on each). A gyro profile is read here: its errors name the file.
/// With the simulated backend the simulated board becomes a board of that profile.
[[nodiscard]] QString createDevices(const DeviceSettings& settings, Devices& out);

}  // namespace nf::devices
