// For an owner about to go away mid-session (the program closing, the devices being torn
// down, a wizard closed, the CLI interrupted): abort, then let the event loop run until the
// controller has ended, i.e. the table is confirmed at rest or reported not to be
// (TableStopper), so that the STOP has gone out before the devices disappear.
#pragma once

#include <functional>

namespace nf::session {

/// Longer than the stopper's own wait for rest, which then ends the session by itself.
inline constexpr int kAbortWaitMs = 35000;

/// `Controller`: SessionController or CalibrationController. Started and not yet ended.
template <class Controller>
bool isRunning(const Controller& controller) {
    return !isFinal(controller.state()) && controller.state() != decltype(controller.state()){};
}

/// Let the event loop run while `running()` holds, for at most `maxMs`.
void waitWhile(const std::function<bool()>& running, int maxMs = kAbortWaitMs);

template <class Controller>
void abortAndWait(Controller& controller, int maxMs = kAbortWaitMs) {
    if (!isRunning(controller)) return;
    controller.abort();
    waitWhile([&] { return isRunning(controller); }, maxMs);
}

}  // namespace nf::session
