// The steps every screenshot takes: wait for the window to reach a state, let it settle, save
// what it shows as PNG.
#pragma once

#include <QString>

#include <functional>

class QWidget;

namespace nf::gui {

/// Process events until `done` (true) or `timeoutMs` passed (false).
bool waitUntil(const std::function<bool()>& done, int timeoutMs);
/// Process events for `ms` (layouts and the plots' last refresh land).
void settle(int ms);
/// Save `w` as DIR/NAME after a short settle; says what it wrote, or why it could not.
bool save(QWidget* w, const QString& dir, const QString& name);

}  // namespace nf::gui
