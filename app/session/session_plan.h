// What the operator asked for: one north-finding session.
#pragma once

#include <QString>
#include <numbers>

#include "app/session/table_run_settings.h"
#include "core/acquisition_plan.h"
#include "core/constants.h"
#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/result_quality.h"

namespace nf::session {

/// The acquisition part of a plan is core's (core/acquisition_plan.h): the archive stores it.
using AcquisitionPlan = nf::AcquisitionPlan;

/// The whole plan of a session as the operator set it up: the acquisition, how the table
/// moves, and what the controller needs beside them.
struct SessionPlan : AcquisitionPlan, TableRunSettings {
    SessionPlan() {
        duration_s = 600.0;
        tableRate_rad_s = 10.0 * kDegToRad;
        settleTimeout_s = 60.0;
    }
    Site site;
    QString station;  ///< station / mark id
    QString operatorName;
    QString notes;
    HarmonicSeries calibration;  ///< the loaded turntable calibration (may be empty); used when `compensation`
    QString calibrationName;
    /// The quality gate: a result outside these limits ends the session as Failed.
    QualityLimits quality;
};

/// "" or what is wrong with the plan, naming the field.
[[nodiscard]] QString validate(const SessionPlan& plan);

}  // namespace nf::session
