// Help ▸ Manual and Help ▸ Keyboard shortcuts: where the installed (or, in a build tree, the
// source tree's) user manual is, and the shortcuts read from the window's own actions, so the
// list can never disagree with what the keys do.
#pragma once

#include <QString>
#include <QStringList>

class QWidget;

namespace nf::ui {

/// The manual's candidate locations, most specific first: next to the installed program
/// (share/doc/northfinder/manual.md), then the source tree this build came from.
QStringList manualCandidates();
/// The first candidate that exists, or "" when none does.
QString manualPath();
/// Open the manual in the desktop's viewer, or say where it was looked for.
void openManual(QWidget* parent);

/// "Shortcut<tab>Action" lines of every action of `window` (menus included) that has a
/// shortcut, in menu order, the texts without their '&' mnemonics.
QStringList shortcutLines(const QWidget* window);
void showShortcuts(QWidget* parent);

}  // namespace nf::ui
