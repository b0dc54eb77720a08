// A main window that owns its settings and station, as main() does for the real program: the
// GUI tests build one in a line. The settings and the station are bases constructed before the
// window and destroyed after it (base-from-member).
#pragma once

#include <QString>

#include "app/settings/app_settings.h"
#include "app/station/station.h"
#include "ui/main_window.h"

namespace nf::test {

struct StationAndSettings {
    explicit StationAndSettings(const QString& settingsPath) : ownSettings(settingsPath) {}
    op::AppSettings ownSettings;
    op::Station ownStation;
};

class OwningMainWindow : private StationAndSettings, public ui::MainWindow {
public:
    OwningMainWindow(const QString& settingsPath, const ui::MainWindowOptions& options)
        : StationAndSettings(settingsPath), ui::MainWindow(ownStation, ownSettings, options) {}
};

}  // namespace nf::test
