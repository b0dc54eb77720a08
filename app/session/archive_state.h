// The archive's final state of a session that ended in a given controller state: Done and
// Aborted as they are, everything else Failed. One mapping for the GUI and the CLI.
#pragma once

#include "app/archive/records.h"
#include "app/session/calibration_controller.h"
#include "app/session/session_controller.h"

namespace nf::op {

archive::SessionState archiveStateOf(session::SessionState state);
archive::SessionState archiveStateOf(session::CalibrationState state);

}  // namespace nf::op
