// Qt helpers for tests: one QCoreApplication for the process, and waiting on a condition
// while the event loop runs (never a bare sleep).
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>

#include <functional>

namespace nf::test {

inline QCoreApplication& qtApp() {
    static int argc = 1;
    static char name[] = "nf-test";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app = QCoreApplication::instance() ? QCoreApplication::instance()
                                                                : new QCoreApplication(argc, argv);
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

}  // namespace nf::test
