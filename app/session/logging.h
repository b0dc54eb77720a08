// The logging categories of the runs on the table (QT_LOGGING_RULES="nf.session.debug=true";
// docs/logging-runs.md). Warnings are shown by default; debug lines trace the run.
#pragma once

#include <QLoggingCategory>

namespace nf::session {

/// The table run and the session controller: states, settling, abort and failure reasons.
Q_DECLARE_LOGGING_CATEGORY(lcSession)
/// The calibration controller: its states, runs and fit.
Q_DECLARE_LOGGING_CATEGORY(lcCalibration)

}  // namespace nf::session
