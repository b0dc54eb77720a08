// Push and pull: copying what one archive lacks from another (a laptop's file and the office
// archive, either way). Records are matched by their stable UUIDs (sessions, results, jobs); a
// result stored before schema step 4 has the UUID derived from what it is, on both sides
// (result_uuid.h). Rules (docs/archive.md "The office archive"):
//   * a session is copied in one transaction with its chunks and results, so a copy cut off
//     mid-way leaves nothing of that session, and the next run copies it whole;
//   * a session still Running is not copied (its recording is not finished);
//   * a session, result or job already there is never copied twice, also when several programs copy at
//     once: the unique uuid with ON CONFLICT DO NOTHING decides, and each transaction waits for
//     at most one other (no deadlock);
//   * the raw chunks travel as stored (their bytes and CRCs), checked on the way.
#pragma once

#include <QMetaType>
#include <QString>

#include <functional>

#include "app/archive/archive.h"

namespace nf::archive {

struct SyncFilter {
    /// Only sessions whose board identity (the instrument, as its acquisition board names
    /// itself) contains this text, and the jobs naming them; empty: everything.
    QString instrument;
};

struct SyncCounts {
    int sessions = 0;      ///< sessions copied
    qint64 samples = 0;    ///< their raw samples
    int results = 0;       ///< results copied (with new sessions or added to ones already there)
    int jobs = 0;          ///< jobs copied or brought up to date
    int alreadyThere = 0;  ///< sessions the other side had
    int stillRunning = 0;  ///< sessions not copied because they are still being recorded
};

}  // namespace nf::archive

Q_DECLARE_METATYPE(nf::archive::SyncCounts)

namespace nf::archive {

/// A line for the person watching ("session 3 of 12 ...").
using SyncProgress = std::function<void(const QString& line)>;

class ArchiveSync {
public:
    /// Both archives open (the source may be read only), on this thread.
    ArchiveSync(Archive& from, Archive& to) : from_(from), to_(to) {}

    /// Copy what `to` lacks. "" or the first error (what was copied before it stays copied).
    [[nodiscard]] QString run(const SyncFilter& filter, SyncCounts& counts, const SyncProgress& progress = {});

private:
    [[nodiscard]] QString copySession(qint64 fromId, bool& alreadyThere, SyncCounts& counts);
    /// The source's results of the session that `to` lacks, in `to`'s open transaction.
    [[nodiscard]] QString copyNewResults(qint64 fromId, const QString& sessionUuid, qint64 toId, int& added);
    /// The same in a transaction of its own, the session's row locked.
    [[nodiscard]] QString addNewResults(qint64 fromId, const QString& sessionUuid, qint64 toId, int& added);
    [[nodiscard]] QString copyJobs(const QStringList& sessionUuids, bool all, SyncCounts& counts);

    Archive& from_;
    Archive& to_;
};

}  // namespace nf::archive
