#include "app/archive/owner_liveness.h"

#include <QCoreApplication>
#include <QFile>
#include <QList>
#include <QSysInfo>

#include <cerrno>

#if defined(Q_OS_UNIX)
#include <signal.h>
#include <sys/types.h>
#endif

namespace nf::archive {
namespace {

#if defined(Q_OS_LINUX)
QString bootId() {
    QFile f(QStringLiteral("/proc/sys/kernel/random/boot_id"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromLatin1(f.readAll().trimmed());
}

/// State (field 3) and start time (field 22) of /proc/PID/stat.
bool processStat(qint64 pid, char& state, QString& startTime) {
    QFile f(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!f.open(QIODevice::ReadOnly)) return false;
    const QByteArray text = f.readAll();
    // The command name (field 2) is in parentheses and may itself contain spaces or ')'.
    const qsizetype close = text.lastIndexOf(')');
    if (close < 0 || close + 2 > text.size()) return false;
    const QList<QByteArray> fields = text.mid(close + 2).split(' ');
    if (fields.size() < 20 || fields[0].isEmpty()) return false;
    state = fields[0].at(0);
    startTime = QString::fromLatin1(fields[19]);
    return true;
}

QString processToken(qint64 pid) {
    char state = '?';
    QString start;
    if (!processStat(pid, state, start)) return {};
    return bootId() + QLatin1Char('/') + start;
}
#endif

}  // namespace

Owner currentOwner() {
    Owner o;
    o.host = QSysInfo::machineHostName();
    o.pid = QCoreApplication::applicationPid();
#if defined(Q_OS_LINUX)
    o.token = processToken(o.pid);
#endif
    return o;
}

bool ownerAlive(const QString& host, qint64 pid, const QString& token) {
    if (pid <= 0) return false;
    // WAL needs memory shared by every user of the file, so an archive is only ever written
    // from one machine at a time: an owner on another host no longer has this file open.
    if (host != QSysInfo::machineHostName()) return false;
#if defined(Q_OS_LINUX)
    char state = '?';
    QString start;
    if (processStat(pid, state, start)) {
        if (state == 'Z' || state == 'X') return false;  // dead, not yet reaped
        return token.isEmpty() || token == bootId() + QLatin1Char('/') + start;
    }
    // /proc may hide other users' processes (hidepid): then only the pid can be asked, and
    // a session must not be taken from a writer that may still be alive.
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
#elif defined(Q_OS_UNIX)
    Q_UNUSED(token);
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
#else
    Q_UNUSED(token);
    return pid == QCoreApplication::applicationPid();
#endif
}

}  // namespace nf::archive
