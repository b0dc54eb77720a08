// The event loop of a live session (find, calibrate) with every way out made safe: SIGINT and
// SIGTERM abort the session, which stops the table and waits for the controller to confirm
// rest before the loop ends; an exception thrown from inside the loop aborts it the same way
// before it goes on. (kill -9 cannot be caught: the turntable controller's watchdog is the
// net for it, docs/protocol.md §2.3.)
#pragma once

#include <functional>

namespace nf::cli {

struct LiveSession {
    std::function<bool()> running;  ///< a session is under way (started, not yet final)
    std::function<void()> abort;    ///< ask it to stop the table and end
};

/// QCoreApplication::exec() with the handlers above; returns when the loop quits.
void runLiveLoop(const LiveSession& session);

}  // namespace nf::cli
