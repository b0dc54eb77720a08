// The event loop of every long-running command (find and calibrate on live devices, monitor,
// emulate) with every way out made safe: SIGINT and SIGTERM abort the session under way,
// which stops the table and waits for the controller to confirm rest before the loop ends, or
// quit the loop when none runs; an exception thrown from inside the loop aborts the session
// the same way before it goes on. (kill -9 cannot be caught: the turntable controller's
// watchdog is the net for it, docs/protocol.md §2.3.)
#pragma once

#include <functional>

#include "app/session/abort_and_wait.h"

namespace nf::cli {

struct LiveSession {
    std::function<bool()> running;  ///< a session is under way (started, not yet final); empty: never
    std::function<void()> abort;    ///< ask it to stop the table and end
};

/// The live session of a controller, once `started` says that start() was called.
template <class Controller>
LiveSession liveSessionOf(Controller& controller, const bool& started) {
    return {[&controller, &started] { return started && session::isRunning(controller); },
            [&controller] { controller.abort(); }};
}

/// QCoreApplication::exec() with the handlers above, until the loop quits (the session's end
/// or the command quits it; an interrupt with no session running quits it).
void runUntilFinishedOrInterrupted(const LiveSession& session = {});

/// Interrupt the loop as SIGINT does (a command's own scheduled end).
void requestInterrupt();

}  // namespace nf::cli
