// How a run moves the table: spin-up, settling and the controller's watchdog. Shared by the
// session and the calibration plans, read by the table run (table_run.h).
#pragma once

#include <QString>

#include "core/constants.h"

namespace nf::session {

struct TableRunSettings {
    double acceleration_rad_s2 = 20.0 * kDegToRad;
    double settleTolerance = 0.005;  ///< |measured - commanded| / commanded that counts as steady
    double settleTime_s = 2.0;       ///< how long the rate must stay steady, board time
    /// A table that has not settled after this much board time ends the run as Failed (a drive
    /// that cannot hold the rate would otherwise keep the operator waiting); 0: never.
    double settleTimeout_s = 0.0;
    /// The turntable controller's watchdog (docs/protocol.md §2.3): it stops the table when
    /// it hears no command for this long; the driver keeps it fed while connected. 0: off.
    double turntableWatchdog_s = 3.0;
};

/// "" or what is wrong with the settings, naming the field.
[[nodiscard]] QString validate(const TableRunSettings& settings);

}  // namespace nf::session
