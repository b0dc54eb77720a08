// The orientation job's screenshot: a simulated 3-2-3 job run in its own window (a quiet gyro
// with an instrument constant of 45″, one-minute sessions, accelerated), the job dock beside
// Find North once the procedure is complete.
#pragma once

#include <QString>

namespace nf::gui {

/// Writes job-dock.png (1400x900) and job-dock-1280x720.png into `directory`; false on failure.
bool renderJobScreenshots(const QString& directory);

}  // namespace nf::gui
