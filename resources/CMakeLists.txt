# resources: icons, .qrc, the .desktop file. Filled by the GUI and packaging issues.
