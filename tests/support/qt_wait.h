// Qt helpers for tests: one QCoreApplication for the process, and waiting on a condition
// while the event loop runs (never a bare sleep).
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <functional>

namespace nf::test {

inline QCoreApplication& qtApp() {
    static int argc = 1;
    static char name[] = "nf-test";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app =
        QCoreApplication::instance() ? QCoreApplication::instance() : new QCoreApplication(argc, argv);
    return *app;
}

/// Process events until `done()` or `timeoutMs`; returns done().
inline bool waitFor(const std::function<bool()>& done, int timeoutMs) {
    qtApp();
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs) return done();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    return true;
}

/// The same, blocking in the event loop proper between checks (every 50 ms) instead of
/// spinning processEvents(), which would itself burn the CPU that a CPU test measures.
inline bool waitBlocking(const std::function<bool()>& done, int timeoutMs) {
    QEventLoop loop;
    QTimer check, limit;
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (done()) loop.quit();
    });
    QObject::connect(&limit, &QTimer::timeout, &loop, &QEventLoop::quit);
    check.start(50);
    limit.setSingleShot(true);
    limit.start(timeoutMs);
    if (!done()) loop.exec();
    return done();
}

}  // namespace nf::test
