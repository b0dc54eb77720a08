// Who is writing a Running session, and whether that process still lives (recoverInterrupted()
// and deleteSession() ask). The owner is kept in the session's row (owner_host, owner_pid,
// owner_token), so every process that opens the archive can judge it without side files.
//
// Not QLockFile: its stale-lock test knows the pid, host, boot and application name but not the
// process start time, so a pid reused by another northfinder process would keep a dead session
// Running; it needs a lock file per session beside the archive, which a process that may only
// read the archive's directory cannot create; and the lock would live outside the database
// transaction in which recoverInterrupted() takes a session over.
#pragma once

#include <QString>

namespace nf::archive {

/// A pid alone is not enough (pids are reused, and a reused pid would keep a dead session
/// Running for ever), so on Linux the owner also carries the boot id and the process start time.
struct Owner {
    QString host;
    qint64 pid = 0;
    QString token;
};

/// This process.
Owner currentOwner();
/// Whether the process recorded as a session's owner may still be writing it.
bool ownerAlive(const QString& host, qint64 pid, const QString& token);

}  // namespace nf::archive
