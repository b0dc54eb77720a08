// What the operator asked for: one north-finding session.
#pragma once

#include <QString>
#include <numbers>

#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/result_quality.h"

namespace nf::session {

struct SessionPlan {
    Site site;
    QString station;            ///< station / mark id
    QString operatorName;
    QString notes;
    double duration_s = 600.0;  ///< acquisition time (both directions together for a reversal)
    double targetSigma_rad = 0.0;  ///< > 0: stop early once the live sigma reaches it
    double tableRate_rad_s = 10.0 * std::numbers::pi / 180.0;
    double acceleration_rad_s2 = 20.0 * std::numbers::pi / 180.0;
    int direction = +1;         ///< first direction: +1 encoder-increasing, -1 the other way
    bool reversal = false;      ///< CW then CCW, combined
    bool wholeTurns = false;
    bool compensate = false;    ///< with `calibration`
    HarmonicSeries calibration; ///< the loaded turntable calibration (may be empty)
    QString calibrationName;
    double settleTolerance = 0.005;  ///< |measured - commanded| / commanded that counts as steady
    double settleTime_s = 2.0;       ///< how long the rate must stay steady
    /// A table that has not settled after this much board time ends the session as Failed
    /// (a drive that cannot hold the rate would otherwise keep the operator waiting); 0: never.
    double settleTimeout_s = 60.0;
    /// The quality gate: a result outside these limits ends the session as Failed.
    QualityLimits quality;
    /// The turntable controller's watchdog (docs/protocol.md §2.3): it stops the table when
    /// it hears no command for this long; the driver keeps it fed while connected. 0: off.
    double turntableWatchdog_s = 3.0;
};

/// "" or what is wrong with the plan, naming the field.
QString validate(const SessionPlan& plan);

}  // namespace nf::session
