#include "tools/screenshots/screenshot_steps.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QWidget>

#include <cstdio>

namespace nf::gui {

bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    }
    return true;
}

void settle(int ms) {
    waitUntil([] { return false; }, ms);
}

bool save(QWidget* w, const QString& dir, const QString& name) {
    settle(150);  // let layouts and the plots' last refresh land
    const QString path = QDir(dir).filePath(name);
    if (!w->grab().save(path)) {
        std::fprintf(stderr, "northfinder-screenshots: cannot write %s\n", path.toUtf8().constData());
        return false;
    }
    std::fprintf(stderr, "wrote %s\n", path.toUtf8().constData());
    return true;
}

}  // namespace nf::gui
