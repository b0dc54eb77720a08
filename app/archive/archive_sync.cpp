#include "app/archive/archive_sync.h"

#include <QHash>
#include <QSet>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStringList>
#include <QVariant>

#include <algorithm>
#include <memory>
#include <vector>

#include "app/archive/dialect.h"
#include "app/archive/logging.h"
#include "app/archive/result_uuid.h"
#include "app/archive/sql_helpers.h"

namespace nf::archive {
namespace {

// What a session is, as stored; state, reason and end time are set when its rows are in.
const QStringList kSessionColumns = {
    QStringLiteral("uuid"),
    QStringLiteral("created_utc"),
    QStringLiteral("source"),
    QStringLiteral("site_name"),
    QStringLiteral("latitude_rad"),
    QStringLiteral("station_id"),
    QStringLiteral("operator"),
    QStringLiteral("notes"),
    QStringLiteral("plan_json"),
    QStringLiteral("instrument_json"),
    QStringLiteral("calibration_name"),
    QStringLiteral("calibration_sha256"),
    QStringLiteral("calibration_json"),
    QStringLiteral("turntable_identity"),
    QStringLiteral("board_identity"),
};

const QStringList kResultColumns = {
    QStringLiteral("created_utc"),
    QStringLiteral("label"),
    QStringLiteral("options_json"),
    QStringLiteral("compensated"),
    QStringLiteral("azimuth_rad"),
    QStringLiteral("sigma_rad"),
    QStringLiteral("earth_rate_ratio"),
    QStringLiteral("residual_rms_rad"),
    QStringLiteral("samples"),
    QStringLiteral("turns"),
    QStringLiteral("dropped_samples"),
    QStringLiteral("rate_stability"),
    QStringLiteral("tilt_rad"),
    QStringLiteral("uncompensated_azimuth_rad"),
    QStringLiteral("uncompensated_sigma_rad"),
};

const QStringList kJobColumns = {QStringLiteral("uuid"), QStringLiteral("name"), QStringLiteral("created_utc"),
                                 QStringLiteral("modified_utc"), QStringLiteral("job_json")};

// Chunks per INSERT: 16 chunks of 128 kB make one statement of 2 MB, few round trips without
// holding much in memory.
constexpr int kChunksPerInsert = 16;

QString rowOfPlaceholders(int columns) {
    QStringList marks;
    for (int i = 0; i < columns; ++i) marks << QStringLiteral("?");
    return QLatin1Char('(') + marks.join(QLatin1String(", ")) + QLatin1Char(')');
}

QString multiRowChunkInsert(int rows) {
    QStringList values;
    for (int i = 0; i < rows; ++i) values << rowOfPlaceholders(6);
    return QStringLiteral(
               "INSERT INTO chunks (session_id, chunk_index, first_sample, sample_count, crc32, payload) "
               "VALUES ") +
           values.join(QLatin1String(", "));
}

struct SourceSession {
    qint64 id = 0;
    QString uuid;
    QString state;
    QString label;  ///< created time and site, for the progress lines
};

}  // namespace

QString ArchiveSync::run(const SyncFilter& filter, SyncCounts& counts, const SyncProgress& progress) {
    counts = {};
    if (!from_.isOpen() || !to_.isOpen()) return QStringLiteral("internal error: both archives must be open");
    const auto say = [&](const QString& line) {
        qCDebug(lcArchive).noquote() << line;
        if (progress) progress(line);
    };
    QSqlDatabase src = QSqlDatabase::database(from_.connection_, false);
    QSqlDatabase dst = QSqlDatabase::database(to_.connection_, false);

    std::vector<SourceSession> sessions;
    {
        QSqlQuery q(src);
        q.setForwardOnly(true);
        if (!q.exec(QStringLiteral("SELECT id, uuid, state, board_identity, created_utc, site_name FROM sessions "
                                   "ORDER BY created_utc, id")))
            return QStringLiteral("cannot list the sessions of %1: %2").arg(from_.path(), sqlMessage(q.lastError()));
        while (q.next()) {
            if (!filter.instrument.isEmpty() && !q.value(3).toString().contains(filter.instrument)) continue;
            sessions.push_back({q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(),
                                q.value(4).toString().left(16).replace(QLatin1Char('T'), QLatin1Char(' ')) +
                                    QStringLiteral(", ") + q.value(5).toString()});
        }
    }
    QHash<QString, qint64> there;
    {
        QSqlQuery q(dst);
        q.setForwardOnly(true);
        if (!q.exec(QStringLiteral("SELECT uuid, id FROM sessions")))
            return QStringLiteral("cannot list the sessions of %1: %2").arg(to_.path(), sqlMessage(q.lastError()));
        while (q.next()) there.insert(q.value(0).toString(), q.value(1).toLongLong());
    }

    QStringList uuids;
    const int total = static_cast<int>(sessions.size());
    for (int i = 0; i < total; ++i) {
        const SourceSession& s = sessions[static_cast<std::size_t>(i)];
        uuids << s.uuid;
        const QString which = QStringLiteral("session %1 of %2 (%3, %4)").arg(i + 1).arg(total).arg(s.label, s.uuid);
        if (s.state == QLatin1String("Running")) {
            ++counts.stillRunning;
            say(which + QStringLiteral(": still Running, not sent"));
            continue;
        }
        bool already = there.contains(s.uuid);
        if (!already) {
            const qint64 samplesBefore = counts.samples;
            const int resultsBefore = counts.results;
            if (QString e = copySession(s.id, already, counts); !e.isEmpty()) return which + QStringLiteral(": ") + e;
            if (!already) {
                say(which + QStringLiteral(": %1 samples, %2 results sent")
                                .arg(counts.samples - samplesBefore)
                                .arg(counts.results - resultsBefore));
                continue;
            }
        }
        // There already (perhaps copied a moment ago by another program): only new results.
        ++counts.alreadyThere;
        qint64 toId = there.value(s.uuid, 0);
        if (toId == 0) {
            QSqlQuery q(dst);
            q.prepare(QStringLiteral("SELECT id FROM sessions WHERE uuid = ?"));
            q.addBindValue(s.uuid);
            if (!q.exec() || !q.next()) return which + QStringLiteral(": ") + sqlMessage(q.lastError());
            toId = q.value(0).toLongLong();
        }
        int added = 0;
        if (QString e = addNewResults(s.id, s.uuid, toId, added); !e.isEmpty()) return which + QStringLiteral(": ") + e;
        counts.results += added;
        if (added > 0) say(which + QStringLiteral(": there already, %1 new results sent").arg(added));
    }
    return copyJobs(uuids, filter.instrument.isEmpty(), counts);
}

QString ArchiveSync::copySession(qint64 fromId, bool& alreadyThere, SyncCounts& counts) {
    QSqlDatabase src = QSqlDatabase::database(from_.connection_, false);
    QSqlDatabase dst = QSqlDatabase::database(to_.connection_, false);
    QSqlQuery row(src);
    row.setForwardOnly(true);
    row.prepare(QStringLiteral("SELECT %1, state, failure_reason, finished_utc FROM sessions WHERE id = ?")
                    .arg(kSessionColumns.join(QLatin1String(", "))));
    row.addBindValue(fromId);
    if (!row.exec() || !row.next()) return QStringLiteral("cannot read it: %1").arg(sqlMessage(row.lastError()));
    const int n = static_cast<int>(kSessionColumns.size());

    WriteTransaction tx(dst);
    if (!tx.ok()) return tx.error();
    // Inserted Running, as a recording is: the archive takes chunks only for a Running
    // session; the final state comes with the last row, in the same transaction.
    QSqlQuery ins(dst);
    ins.prepare(QStringLiteral("INSERT INTO sessions (%1, state) VALUES (%2, 'Running') ON CONFLICT (uuid) DO NOTHING "
                               "RETURNING id")
                    .arg(kSessionColumns.join(QLatin1String(", ")), rowOfPlaceholders(n).mid(1).chopped(1)));
    for (int c = 0; c < n; ++c) ins.addBindValue(row.value(c));
    if (!ins.exec()) return QStringLiteral("cannot store it: %1").arg(sqlMessage(ins.lastError()));
    if (!ins.next()) {
        alreadyThere = true;  // another program stored it since the list was read
        return {};
    }
    const qint64 toId = ins.value(0).toLongLong();
    ins.finish();

    std::vector<Archive::StoredChunk> batch;
    qint64 samples = 0;
    QSqlQuery fullBatch(dst);
    fullBatch.prepare(multiRowChunkInsert(kChunksPerInsert));
    const auto writeBatch = [&]() -> QString {
        if (batch.empty()) return {};
        QSqlQuery partial(dst);
        QSqlQuery& q = batch.size() == kChunksPerInsert ? fullBatch : partial;
        if (&q == &partial) q.prepare(multiRowChunkInsert(static_cast<int>(batch.size())));
        int i = 0;
        for (const Archive::StoredChunk& c : batch) {
            q.bindValue(i++, toId);
            q.bindValue(i++, c.index);
            q.bindValue(i++, c.firstSample);
            q.bindValue(i++, c.sampleCount);
            q.bindValue(i++, static_cast<qint64>(c.crc));
            q.bindValue(i++, c.payload);
            samples += c.sampleCount;
        }
        const bool ok = q.exec();
        const QString error = ok ? QString() : sqlMessage(q.lastError());
        q.finish();
        batch.clear();
        return ok ? QString() : QStringLiteral("cannot store its samples: %1").arg(error);
    };
    QString e = from_.forEachStoredChunk(fromId, [&](const Archive::StoredChunk& c) {
        batch.push_back(c);
        return batch.size() == kChunksPerInsert ? writeBatch() : QString();
    });
    if (e.isEmpty()) e = writeBatch();
    if (!e.isEmpty()) return e;

    int results = 0;
    if (QString re = copyNewResults(fromId, row.value(0).toString(), toId, results); !re.isEmpty()) return re;

    QSqlQuery fin(dst);
    fin.prepare(QStringLiteral("UPDATE sessions SET state = ?, failure_reason = ?, finished_utc = ? WHERE id = ?"));
    fin.addBindValue(row.value(n));
    fin.addBindValue(row.value(n + 1));
    fin.addBindValue(row.value(n + 2));
    fin.addBindValue(toId);
    if (!fin.exec()) return QStringLiteral("cannot store its state: %1").arg(sqlMessage(fin.lastError()));
    fin.finish();
    if (QString ce = tx.commit(); !ce.isEmpty()) return ce;
    ++counts.sessions;
    counts.samples += samples;
    counts.results += results;
    return {};
}

QString ArchiveSync::addNewResults(qint64 fromId, const QString& sessionUuid, qint64 toId, int& added) {
    QSqlDatabase dst = QSqlDatabase::database(to_.connection_, false);
    WriteTransaction tx(dst);
    if (!tx.ok()) return tx.error();
    // The session's row lock makes a second program wait here and then see these results.
    QSqlQuery lock(dst);
    lock.prepare(QStringLiteral("SELECT id FROM sessions WHERE id = ?%1").arg(forUpdate(dialectOf(dst))));
    lock.addBindValue(toId);
    if (!lock.exec()) return QStringLiteral("cannot read its results: %1").arg(sqlMessage(lock.lastError()));
    lock.finish();
    if (QString e = copyNewResults(fromId, sessionUuid, toId, added); !e.isEmpty()) return e;
    return tx.commit();
}

QString ArchiveSync::copyNewResults(qint64 fromId, const QString& sessionUuid, qint64 toId, int& added) {
    added = 0;
    QSqlDatabase src = QSqlDatabase::database(from_.connection_, false);
    QSqlDatabase dst = QSqlDatabase::database(to_.connection_, false);
    const QString columns = kResultColumns.join(QLatin1String(", "));
    const int n = static_cast<int>(kResultColumns.size());
    // Matched by uuid alone: a result is never changed, and one stored before schema step 4 has
    // the uuid derived from what it is on both sides (result_uuid.h).
    QSet<QString> have;
    {
        QSqlQuery q(dst);
        q.setForwardOnly(true);
        q.prepare(QStringLiteral("SELECT uuid FROM results WHERE session_id = ?"));
        q.addBindValue(toId);
        if (!q.exec()) return QStringLiteral("cannot read its results: %1").arg(sqlMessage(q.lastError()));
        while (q.next()) have.insert(q.value(0).toString());
    }
    QSqlQuery q(src);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT %1%2 FROM results WHERE session_id = ? ORDER BY id")
                  .arg(columns, from_.resultUuids_ ? QStringLiteral(", uuid") : QString()));
    q.addBindValue(fromId);
    if (!q.exec()) return QStringLiteral("cannot read its results: %1").arg(sqlMessage(q.lastError()));
    DerivedResultUuids derived(sessionUuid);  // a source read as it is from before step 4
    QSqlQuery ins(dst);
    // Another program adding the same result meanwhile is not a duplicate (the unique uuid).
    ins.prepare(QStringLiteral("INSERT INTO results (session_id, %1, uuid) VALUES (?, %2, ?) ON CONFLICT (uuid) DO "
                               "NOTHING")
                    .arg(columns, rowOfPlaceholders(n).mid(1).chopped(1)));
    while (q.next()) {
        const QString uuid = from_.resultUuids_
                                 ? q.value(n).toString()
                                 : derived.next(q.value(0).toString(), q.value(1).toString(), q.value(2).toString(),
                                                q.value(4).toDouble(), q.value(5).toDouble());
        if (have.contains(uuid)) continue;
        ins.addBindValue(toId);
        for (int c = 0; c < n; ++c) ins.addBindValue(q.value(c));
        ins.addBindValue(uuid);
        if (!ins.exec()) return QStringLiteral("cannot store a result: %1").arg(sqlMessage(ins.lastError()));
        added += ins.numRowsAffected() > 0 ? 1 : 0;
    }
    return {};
}

QString ArchiveSync::copyJobs(const QStringList& sessionUuids, bool all, SyncCounts& counts) {
    QSqlDatabase src = QSqlDatabase::database(from_.connection_, false);
    QSqlDatabase dst = QSqlDatabase::database(to_.connection_, false);
    bool hasJobs = false;
    // A version-1 file read as it is has no jobs table.
    if (QString e = tableExists(src, QStringLiteral("jobs"), hasJobs); !e.isEmpty() || !hasJobs) return e;
    const QString columns = kJobColumns.join(QLatin1String(", "));
    QSqlQuery q(src);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT %1 FROM jobs ORDER BY id").arg(columns)))
        return QStringLiteral("cannot read the jobs of %1: %2").arg(from_.path(), sqlMessage(q.lastError()));
    // A job saved again since (a later modified time) replaces the older copy; never the reverse.
    QSqlQuery up(dst);
    up.prepare(QStringLiteral("INSERT INTO jobs (%1) VALUES %2 ON CONFLICT (uuid) DO UPDATE SET name = excluded.name, "
                              "modified_utc = excluded.modified_utc, job_json = excluded.job_json WHERE "
                              "jobs.modified_utc < excluded.modified_utc")
                   .arg(columns, rowOfPlaceholders(static_cast<int>(kJobColumns.size()))));
    while (q.next()) {
        // A job travels with the sessions it names (its runs keep their session uuids).
        const QString json = q.value(4).toString();
        if (!all &&
            std::none_of(sessionUuids.begin(), sessionUuids.end(), [&](const QString& u) { return json.contains(u); }))
            continue;
        for (int c = 0; c < kJobColumns.size(); ++c) up.addBindValue(q.value(c));
        if (!up.exec())
            return QStringLiteral("cannot store job %1 (%2): %3")
                .arg(q.value(0).toString(), q.value(1).toString(), sqlMessage(up.lastError()));
        counts.jobs += up.numRowsAffected() > 0 ? 1 : 0;
    }
    return {};
}

}  // namespace nf::archive
