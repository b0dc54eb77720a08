# ui: Qt Widgets and Qt Charts only (windows, panels, plots, dialogs); no serial, SQL or physics.
# Built by the GUI issue; nothing here yet.
