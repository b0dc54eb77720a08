#include "devices/device_factory.h"

#include "devices/client/profile_acquisition.h"
#include "devices/client/protocol_acquisition.h"
#include "devices/gyro_profile.h"
#include "devices/client/protocol_turntable.h"
#include "devices/link/serial_link.h"
#include "devices/modbus/modbus_turntable.h"
#include "devices/simulated/simulated_instrument.h"

namespace nf::devices {

Devices::Devices() = default;
Devices::~Devices() {
    // The drivers hold the simulated links; drop them before the instrument behind them.
    turntable.reset();
    acquisition.reset();
    simulated.reset();
}
Devices::Devices(Devices&&) noexcept = default;
Devices& Devices::operator=(Devices&&) noexcept = default;

QString createDevices(const DeviceSettings& s, Devices& out) {
    out = Devices();
    GyroProfile profile;
    if (!s.gyroProfile.isEmpty())
        if (QString e = loadGyroProfile(s.gyroProfile, profile); !e.isEmpty()) return e;
    // The board's driver: ours, or one of the profile's kind, over the given link.
    const auto board = [&](Link* link) -> std::unique_ptr<Acquisition> {
        if (s.gyroProfile.isEmpty()) return std::make_unique<ProtocolAcquisition>(link);
        return std::make_unique<ProfileAcquisition>(link, profile);
    };
    if (s.backend == DeviceSettings::Backend::Serial) {
        if (s.turntablePort.isEmpty()) return QStringLiteral("no turntable port chosen");
        if (s.gyroPort.isEmpty()) return QStringLiteral("no acquisition board port chosen");
        if (s.turntablePort == s.gyroPort)
            return QStringLiteral("the turntable and the board cannot share %1").arg(s.gyroPort);
        if (s.turntableBaud <= 0 || s.gyroBaud <= 0) return QStringLiteral("baud rates must be positive");
        if (!s.turntableProfile.isEmpty()) {
            TurntableProfile profile;
            if (QString e = loadTurntableProfile(s.turntableProfile, profile); !e.isEmpty())
                return QStringLiteral("turntable profile %1").arg(e);
            out.turntable = std::make_unique<ModbusTurntable>(s.turntablePort, profile);
        } else {
            out.turntable = std::make_unique<ProtocolTurntable>(new SerialLink(s.turntablePort, s.turntableBaud));
        }
        out.acquisition = board(new SerialLink(s.gyroPort, s.gyroBaud));
        return {};
    }
    if (std::string e = validate(s.simulation); !e.empty()) return QString::fromStdString(e);
    if (!(s.timeScale > 0 && s.timeScale <= 1000)) return QStringLiteral("time scale must be in (0, 1000]");
    out.simulated = std::make_unique<SimulatedInstrument>(s.simulation, s.timeScale);
    if (!s.gyroProfile.isEmpty()) out.simulated->world().board().setFrameProfile(profile.frame);
    out.turntable = std::make_unique<ProtocolTurntable>(out.simulated->takeTurntableLink());
    out.acquisition = board(out.simulated->takeBoardLink());
    return {};
}

}  // namespace nf::devices
