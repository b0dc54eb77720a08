// The archive record of a run on the table, built in one place for the station, the
// calibration wizard and the CLI: a north-finding session, or one direction of a calibration.
#pragma once

#include <QString>

#include "app/archive/records.h"
#include "app/session/calibration_controller.h"
#include "app/session/session_controller.h"
#include "app/session/session_plan.h"
#include "core/params.h"
#include "devices/acquisition.h"
#include "devices/turntable.h"

namespace nf::runs {

/// Who and what beside the plan: the operator's fields, the loaded calibration, the devices.
struct RecordLabels {
    QString stationId, operatorName, notes;
    archive::CalibrationIdentity calibration;  ///< of the loaded calibration file (empty: none)
    QString turntableIdentity, boardIdentity;
    archive::ProfileIdentity gyroProfile;       ///< the board's frame profile (empty: built-in)
    archive::ProfileIdentity turntableProfile;  ///< the turntable's profile (empty: built-in)
    QString source = QStringLiteral("device");  ///< "device", "simulator"
};

/// The device profiles the devices are read with, as the archive keeps them (empty: the
/// built-in protocols; a null device has none).
archive::ProfileIdentity gyroProfileOf(const devices::Acquisition* board);
archive::ProfileIdentity turntableProfileOf(const devices::Turntable* turntable);

/// The session record of a run: site, plan, instrument (as used) and labels. Empty fields
/// are stored as "", never SQL NULL.
archive::SessionRecord sessionRecordOf(const Site& site, const session::AcquisitionPlan& plan,
                                       const Instrument& instrument, const RecordLabels& labels);

/// The acquisition of one calibration run: N whole turns in `direction` at the plan's rate
/// (its duration is that direction's time).
session::AcquisitionPlan calibrationRunPlan(const session::CalibrationPlan& plan, int direction);

/// The archive notes of a calibration run: "in-situ calibration run (CW): <notes>", the text
/// the archive browser's filter finds them by.
QString calibrationRunNotes(int direction, const QString& notes);

/// The archive result of a finished session: its chosen estimate, the other one beside it
/// when compensated, link losses, rate stability and the mean level tilt.
archive::ResultRecord liveResultOf(const session::SessionOutcome& outcome, double meanTilt_rad);

}  // namespace nf::runs
