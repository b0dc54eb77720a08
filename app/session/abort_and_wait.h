// For an owner about to go away mid-session (the program closing, the devices being torn
// down, a wizard closed): abort, then let the event loop run until the controller has ended,
// i.e. the table is confirmed at rest or reported not to be (TableStopper), so that the STOP
// has gone out before the devices disappear.
#pragma once

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

namespace nf::session {

/// Longer than the stopper's own wait for rest, which then ends the session by itself.
inline constexpr int kAbortWaitMs = 35000;

/// `Controller`: SessionController or CalibrationController.
template <class Controller>
void abortAndWait(Controller& controller, int maxMs = kAbortWaitMs) {
    auto running = [&] { return !isFinal(controller.state()) && controller.state() != decltype(controller.state()){}; };
    if (!running()) return;
    controller.abort();
    QEventLoop loop;
    QElapsedTimer waited;
    waited.start();
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (!running() || waited.elapsed() > maxMs) loop.quit();
    });
    poll.start(10);
    if (running()) loop.exec();
}

}  // namespace nf::session
