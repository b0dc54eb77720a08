#include "devices/pty/pty_endpoint.h"

#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace nf::devices {

PtyEndpoint::PtyEndpoint(QObject* parent) : QObject(parent) {}

PtyEndpoint::~PtyEndpoint() { close(); }

QString PtyEndpoint::open(const QString& linkPath) {
    close();
    int master = -1, slave = -1;
    char name[256] = {};
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
        return QStringLiteral("openpty failed: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
    // Raw: no echo, no line discipline, 8-bit clean (binary frames pass untouched).
    termios tio{};
    ::tcgetattr(slave, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(slave, TCSANOW, &tio);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);

    if (!linkPath.isEmpty()) {
        const QFileInfo existing(linkPath);
        if (existing.exists() && !existing.isSymLink()) {
            ::close(master);
            ::close(slave);
            return QStringLiteral("%1 exists and is not a symlink; not replacing it").arg(linkPath);
        }
        QFile::remove(linkPath);
        if (!QFile::link(QString::fromLocal8Bit(name), linkPath)) {
            ::close(master);
            ::close(slave);
            return QStringLiteral("cannot create the symlink %1").arg(linkPath);
        }
    }
    master_ = master;
    slaveKeep_ = slave;
    slave_ = QString::fromLocal8Bit(name);
    link_ = linkPath;
    readNotifier_ = std::make_unique<QSocketNotifier>(master_, QSocketNotifier::Read);
    connect(readNotifier_.get(), &QSocketNotifier::activated, this, &PtyEndpoint::onReadable);
    writeNotifier_ = std::make_unique<QSocketNotifier>(master_, QSocketNotifier::Write);
    writeNotifier_->setEnabled(false);
    connect(writeNotifier_.get(), &QSocketNotifier::activated, this, &PtyEndpoint::onWritable);
    return {};
}

void PtyEndpoint::close() {
    readNotifier_.reset();
    writeNotifier_.reset();
    if (!link_.isEmpty() && QFileInfo(link_).isSymLink()) QFile::remove(link_);
    if (master_ >= 0) ::close(master_);
    if (slaveKeep_ >= 0) ::close(slaveKeep_);
    master_ = slaveKeep_ = -1;
    out_.clear();
}

void PtyEndpoint::write(const QByteArray& bytes) {
    if (master_ < 0) return;
    // Nobody reading (the application closed the port): keep the newest few MiB, as a
    // device's transmit FIFO would overflow, rather than grow without bound.
    constexpr qsizetype kMaxPending = 4 << 20;
    if (out_.size() + bytes.size() > kMaxPending) out_.clear();
    out_ += bytes;
    drain();
}

void PtyEndpoint::drain() {
    while (!out_.isEmpty()) {
        const ssize_t n = ::write(master_, out_.constData(), static_cast<size_t>(out_.size()));
        if (n > 0) {
            out_.remove(0, n);
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        break;  // EAGAIN: the kernel buffer is full; wait until writable
    }
    if (writeNotifier_) writeNotifier_->setEnabled(!out_.isEmpty());
}

void PtyEndpoint::onWritable() { drain(); }

void PtyEndpoint::onReadable() {
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(master_, buf, sizeof buf);
        if (n > 0) {
            emit received(QByteArray(buf, static_cast<qsizetype>(n)));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        break;  // EAGAIN, or EIO while no client has the slave open
    }
}

}  // namespace nf::devices
