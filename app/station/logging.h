// The logging category of the station and the recording of its runs
// (QT_LOGGING_RULES="nf.station.debug=true"; docs/logging-runs.md). Warnings by default.
#pragma once

#include <QLoggingCategory>

namespace nf::runs {

/// Device connect and disconnect, and the archive recording of sessions and calibration runs.
Q_DECLARE_LOGGING_CATEGORY(lcStation)

}  // namespace nf::runs
