// What the operator asked for: one north-finding session.
#pragma once

#include <QString>

#include "app/session/table_run_settings.h"
#include "core/constants.h"
#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/result_quality.h"

namespace nf::session {

/// What a session acquires: the part of the plan the archive keeps with the session (its
/// `plan` column). `duration_s` is the acquisition time of the whole session: for a reversal
/// both directions together, each direction getting half of it (docs/design.md, conventions).
struct AcquisitionPlan {
    double duration_s = 0.0;       ///< acquisition time, both directions together for a reversal
    double sigmaTarget_rad = 0.0;  ///< > 0: stop early once the live sigma reaches it; 0: run the full duration
    double tableRate_rad_s = 0.0;  ///< |Omega|
    int direction = +1;            ///< first direction: +1 encoder-increasing, -1 the other way
    bool reversal = false;         ///< CW then CCW, combined
    bool wholeTurns = false;
    bool compensation = false;     ///< encoder compensation with the loaded calibration
    bool operator==(const AcquisitionPlan&) const = default;
};

/// The whole plan of a session as the operator set it up: the acquisition, how the table
/// moves, and what the controller needs beside them.
struct SessionPlan : AcquisitionPlan, TableRunSettings {
    SessionPlan() {
        duration_s = 600.0;
        tableRate_rad_s = 10.0 * kDegToRad;
        settleTimeout_s = 60.0;
    }
    Site site;
    QString station;            ///< station / mark id
    QString operatorName;
    QString notes;
    HarmonicSeries calibration; ///< the loaded turntable calibration (may be empty); used when `compensation`
    QString calibrationName;
    /// The quality gate: a result outside these limits ends the session as Failed.
    QualityLimits quality;
};

/// "" or what is wrong with the plan, naming the field.
[[nodiscard]] QString validate(const SessionPlan& plan);

}  // namespace nf::session
