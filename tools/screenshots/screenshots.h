// northfinder-screenshots DIR: drives the real main window on the simulator (accelerated,
// in a temporary archive and settings file) and saves what a person sees at each step as PNG:
// idle, running, done, the archive browser, the calibration, connection, settings and GNSS
// position dialogs, the calibration wizard, the error budget, the gyro characterisation and
// the orientation job's dock.
#pragma once

#include <QString>

namespace nf::gui {

/// 0 on success; prints what failed otherwise.
int renderScreenshots(const QString& directory, const QString& calibrationFile);

}  // namespace nf::gui
