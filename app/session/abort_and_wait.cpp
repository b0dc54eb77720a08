#include "app/session/abort_and_wait.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

namespace nf::session {

void waitWhile(const std::function<bool()>& running, int maxMs) {
    if (!running()) return;
    QEventLoop loop;
    QElapsedTimer waited;
    waited.start();
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (!running() || waited.elapsed() > maxMs) loop.quit();
    });
    poll.start(10);
    loop.exec();
}

}  // namespace nf::session
