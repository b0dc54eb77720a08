#include "live_loop.h"

#include <QCoreApplication>
#include <QTimer>

#include <atomic>
#include <csignal>
#include <cstdio>

namespace nf::cli {
namespace {

std::atomic<bool> interruptRequested{false};
void onSignal(int) { interruptRequested = true; }

}  // namespace

void requestInterrupt() { interruptRequested = true; }

void runUntilFinishedOrInterrupted(const LiveSession& session) {
    const auto running = [&session] { return session.running && session.running(); };
    interruptRequested = false;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QTimer watch;
    QObject::connect(&watch, &QTimer::timeout, [&] {
        if (!interruptRequested) return;
        interruptRequested = false;
        if (running()) session.abort();  // the session's end quits the loop
        else QCoreApplication::quit();
    });
    watch.start(50);
    try {
        QCoreApplication::exec();
    } catch (...) {
        if (running()) {
            std::fprintf(stderr, "northfinder-cli: an internal error ended the session; stopping the table\n");
            session.abort();
            session::waitWhile(running);
        }
        throw;
    }
}

}  // namespace nf::cli
