#include "live_loop.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <atomic>
#include <csignal>
#include <cstdio>

namespace nf::cli {
namespace {

std::atomic<bool> abortRequested{false};
void onSignal(int) { abortRequested = true; }

// Longer than the stopper's own wait for rest, which then reports on its own.
constexpr int kSafeStopMs = 35000;

}  // namespace

void runLiveLoop(const LiveSession& session) {
    abortRequested = false;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    QTimer watch;
    QObject::connect(&watch, &QTimer::timeout, [&] {
        if (!abortRequested) return;
        abortRequested = false;
        if (session.running()) session.abort();  // the session's end quits the loop
        else QCoreApplication::quit();
    });
    watch.start(50);
    try {
        QCoreApplication::exec();
    } catch (...) {
        if (session.running()) {
            std::fprintf(stderr, "northfinder-cli: an internal error ended the session; stopping the table\n");
            session.abort();
            QEventLoop loop;
            QElapsedTimer waited;
            waited.start();
            QTimer poll;
            QObject::connect(&poll, &QTimer::timeout, [&] {
                if (!session.running() || waited.elapsed() > kSafeStopMs) loop.quit();
            });
            poll.start(20);
            loop.exec();
        }
        throw;
    }
}

}  // namespace nf::cli
