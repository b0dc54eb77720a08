#include "app/archive/schema.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlQuery>
#include <QUuid>
#include <QVariant>

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "app/archive/column_values.h"
#include "app/archive/dialect.h"
#include "app/archive/logging.h"
#include "app/archive/result_uuid.h"
#include "app/archive/sql_helpers.h"

namespace nf::archive {
namespace {

// Written once when the archive is created, before any migration: identifies it as an
// archive whatever its schema version (a file also by its SQLite application id).
const QStringList kBootstrap = {
    QStringLiteral("CREATE TABLE nf_meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL)"),
};

const QStringList kSchemaV1 = {
    QStringLiteral(R"(CREATE TABLE sessions (
        id {id},
        uuid TEXT NOT NULL UNIQUE,
        created_utc TEXT NOT NULL,
        finished_utc TEXT,
        state TEXT NOT NULL CHECK (state IN ('Running', 'Done', 'Failed', 'Aborted', 'Interrupted')),
        failure_reason TEXT NOT NULL DEFAULT '',
        source TEXT NOT NULL DEFAULT '',
        site_name TEXT NOT NULL,
        latitude_rad {real} NOT NULL,
        station_id TEXT NOT NULL DEFAULT '',
        operator TEXT NOT NULL DEFAULT '',
        notes TEXT NOT NULL DEFAULT '',
        plan_json TEXT NOT NULL,
        instrument_json TEXT NOT NULL,
        calibration_name TEXT NOT NULL DEFAULT '',
        calibration_sha256 TEXT NOT NULL DEFAULT '',
        calibration_json TEXT NOT NULL DEFAULT '',
        turntable_identity TEXT NOT NULL DEFAULT '',
        board_identity TEXT NOT NULL DEFAULT '',
        owner_host TEXT,
        owner_pid {int},
        owner_token TEXT))"),
    QStringLiteral("CREATE INDEX sessions_by_time ON sessions (created_utc)"),
    QStringLiteral(R"(CREATE TABLE results (
        id {id},
        session_id {int} NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
        created_utc TEXT NOT NULL,
        label TEXT NOT NULL,
        options_json TEXT NOT NULL,
        compensated {int} NOT NULL CHECK (compensated IN (0, 1)),
        azimuth_rad {real} NOT NULL,
        sigma_rad {real} NOT NULL,
        earth_rate_ratio {real} NOT NULL,
        residual_rms_rad {real} NOT NULL,
        samples {int} NOT NULL,
        turns {real} NOT NULL,
        dropped_samples {int} NOT NULL,
        rate_stability {real} NOT NULL,
        tilt_rad {real} NOT NULL,
        uncompensated_azimuth_rad {real},
        uncompensated_sigma_rad {real}))"),
    QStringLiteral("CREATE INDEX results_by_session ON results (session_id, id)"),
    QStringLiteral(R"(CREATE TABLE chunks (
        id {id},
        session_id {int} NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
        chunk_index {int} NOT NULL CHECK (chunk_index >= 0),
        first_sample {int} NOT NULL CHECK (first_sample >= 0),
        sample_count {int} NOT NULL CHECK (sample_count BETWEEN 1 AND 4096),
        crc32 {int} NOT NULL CHECK (crc32 BETWEEN 0 AND 4294967295),
        payload {blob} NOT NULL CHECK ({is-blob:payload} AND length(payload) = 32 * sample_count),
        UNIQUE (session_id, chunk_index)))"),
    // The database itself keeps the promises, whoever writes to it (dialect.h writes the triggers).
    QStringLiteral(
        R"(CREATE TRIGGER results_never_overwritten BEFORE UPDATE ON results {raise:results are never overwritten: add a new result})"),
    QStringLiteral(
        R"(CREATE TRIGGER chunks_never_modified BEFORE UPDATE ON chunks {raise:recorded samples are never modified})"),
    QStringLiteral(R"(CREATE TRIGGER chunks_only_while_running BEFORE INSERT ON chunks
        WHEN (SELECT state FROM sessions WHERE id = NEW.session_id) {is-not} 'Running' {raise:samples can only be added to a Running session})"),
    QStringLiteral(R"(CREATE TRIGGER sessions_final_state BEFORE UPDATE OF state ON sessions
        WHEN OLD.state <> 'Running' AND NEW.state <> OLD.state {raise:a finished session keeps its state})"),
};

// Orientation jobs: the payload is the job file of survey/job_json, so a job has one
// definition; the columns beside it are what the list shows without parsing it.
const QStringList kSchemaV2 = {
    QStringLiteral(R"(CREATE TABLE jobs (
        id {id},
        uuid TEXT NOT NULL UNIQUE,
        name TEXT NOT NULL,
        created_utc TEXT NOT NULL,
        modified_utc TEXT NOT NULL,
        job_json TEXT NOT NULL))"),
    QStringLiteral("CREATE INDEX jobs_by_name ON jobs (name)"),
};

// The archive browser's filters and sorts run in the database (session_query.h): indexes on
// what they select by, each with the creation time second so that a filtered list comes out
// newest first without a sort (the date itself was indexed by step 1); and each session's
// latest result with its figures, so that sorting by azimuth reads that index alone. Text
// columns only where PostgreSQL's limit on an index row (about 2.7 kB) cannot be reached:
// not the notes.
const QStringList kSchemaV3 = {
    QStringLiteral("CREATE INDEX sessions_by_instrument ON sessions (board_identity, created_utc)"),
    QStringLiteral("CREATE INDEX sessions_by_station ON sessions (station_id, created_utc)"),
    QStringLiteral("CREATE INDEX sessions_by_state ON sessions (state, created_utc)"),
    QStringLiteral("CREATE INDEX results_latest ON results (session_id, id, azimuth_rad, sigma_rad, compensated)"),
};

// A stable UUID on every result (result_uuid.h), so that push and pull match results by it.
// A filled table cannot take a NOT NULL column without a default in SQLite (and a default would
// have to be a constant), nor can a rebuilt table keep PostgreSQL's identity sequence simply: the
// column is added nullable, filled, and then the database keeps it NOT NULL and UNIQUE itself,
// by a unique index and a trigger refusing a result without one (in both dialects alike). The
// fill is an UPDATE, which the "never overwritten" trigger refuses: it is dropped for the step
// and made again, in the step's transaction, so no other program ever sees the table without it.
const QStringList kSchemaV4Before = {
    QStringLiteral("DROP TRIGGER results_never_overwritten ON results"),
    QStringLiteral("ALTER TABLE results ADD COLUMN uuid TEXT"),
};
const QStringList kSchemaV4After = {
    QStringLiteral("CREATE UNIQUE INDEX results_by_uuid ON results (uuid)"),
    QStringLiteral(
        R"(CREATE TRIGGER results_have_a_uuid BEFORE INSERT ON results WHEN NEW.uuid IS NULL {raise:a result needs its uuid})"),
    QStringLiteral(
        R"(CREATE TRIGGER results_never_overwritten BEFORE UPDATE ON results {raise:results are never overwritten: add a new result})"),
};

[[nodiscard]] QString runPortable(QSqlDatabase& db, const QStringList& statements) {
    for (const QString& portable : statements)
        for (const QString& sql : dialectStatements(portable, dialectOf(db)))
            if (QString e = exec(db, sql); !e.isEmpty())
                return e + QStringLiteral(" (in: ") + sql.simplified().left(80) + QStringLiteral(")");
    return {};
}

// The results stored before the step get the UUIDs derived from what they are: the same on a
// laptop and on the server it pushed them to, each migrated on its own.
[[nodiscard]] QString fillResultUuids(QSqlDatabase& db) {
    // Read whole before the first UPDATE: a server's driver cannot run a statement while the
    // rows of another are still coming.
    std::vector<std::pair<QVariant, QString>> uuids;
    {
        QSqlQuery rows(db);
        rows.setForwardOnly(true);
        if (!rows.exec(QStringLiteral("SELECT r.id, s.uuid, r.created_utc, r.label, r.options_json, r.azimuth_rad, "
                                      "r.sigma_rad FROM results r JOIN sessions s ON s.id = r.session_id "
                                      "ORDER BY r.session_id, r.id")))
            return sqlMessage(rows.lastError());
        std::optional<DerivedResultUuids> derived;
        QString session;
        while (rows.next()) {
            if (!derived || rows.value(1).toString() != session) {
                session = rows.value(1).toString();
                derived.emplace(session);
            }
            uuids.emplace_back(rows.value(0), derived->next(rows.value(2).toString(), rows.value(3).toString(),
                                                            rows.value(4).toString(), rows.value(5).toDouble(),
                                                            rows.value(6).toDouble()));
        }
        if (rows.lastError().isValid()) return sqlMessage(rows.lastError());
    }
    QSqlQuery set(db);
    if (!set.prepare(QStringLiteral("UPDATE results SET uuid = ? WHERE id = ?"))) return sqlMessage(set.lastError());
    for (const auto& [id, uuid] : uuids) {
        set.bindValue(0, uuid);
        set.bindValue(1, id);
        if (!set.exec()) return sqlMessage(set.lastError());
    }
    return {};
}

Migration resultUuidStep() {
    Migration m;
    m.version = 4;
    m.description = QStringLiteral("a uuid on every result");
    m.apply = [](QSqlDatabase& db) -> QString {
        if (QString e = runPortable(db, kSchemaV4Before); !e.isEmpty()) return e;
        if (QString e = fillResultUuids(db); !e.isEmpty()) return e;
        return runPortable(db, kSchemaV4After);
    };
    return m;
}


// Each session's latest result's figures on its own row, kept by the database at every new
// result, so that sorting by one reads an index in order: the first page of 100 000 sessions
// by azimuth is a page of that index, not a lookup per session and a sort. -1 where a session
// has no result (before every azimuth and sigma, which are >= 0; the browser's order).
// The figures are a copy of what the results hold: an archive without them is still read
// (session_query.cpp computes them then).
QString latestFigure(const char* column, const char* none) {
    return QStringLiteral(
               "COALESCE((SELECT r.%1 FROM results r WHERE r.session_id = sessions.id ORDER BY r.id DESC "
               "LIMIT 1), %2)")
        .arg(QLatin1String(column), QLatin1String(none));
}

const QStringList kSchemaLatestFigures = {
    QStringLiteral("ALTER TABLE sessions ADD COLUMN latest_azimuth_rad {real} NOT NULL DEFAULT -1.0"),
    QStringLiteral("ALTER TABLE sessions ADD COLUMN latest_sigma_rad {real} NOT NULL DEFAULT -1.0"),
    QStringLiteral("ALTER TABLE sessions ADD COLUMN latest_compensated {int} NOT NULL DEFAULT -1"),
    QStringLiteral("UPDATE sessions SET latest_azimuth_rad = %1, latest_sigma_rad = %2, latest_compensated = %3")
        .arg(latestFigure("azimuth_rad", "-1.0"), latestFigure("sigma_rad", "-1.0"), latestFigure("compensated", "-1")),
    QStringLiteral("CREATE INDEX sessions_by_latest_azimuth ON sessions (latest_azimuth_rad, id)"),
    QStringLiteral("CREATE INDEX sessions_by_latest_sigma ON sessions (latest_sigma_rad, id)"),
    QStringLiteral("CREATE INDEX sessions_by_latest_compensated ON sessions (latest_compensated, id)"),
    // A result is the latest when no result of its session has a larger id (ids only grow).
    QStringLiteral(R"(CREATE TRIGGER results_latest_on_session AFTER INSERT ON results {do:UPDATE sessions
        SET latest_azimuth_rad = NEW.azimuth_rad, latest_sigma_rad = NEW.sigma_rad, latest_compensated = NEW.compensated
        WHERE id = NEW.session_id AND NOT EXISTS (SELECT 1 FROM results WHERE session_id = NEW.session_id AND id > NEW.id)})"),
};

}  // namespace

QStringList bootstrapStatements(Dialect d) {
    QStringList statements;
    if (d == Dialect::Sqlite) statements << QStringLiteral("PRAGMA application_id = %1").arg(Archive::kApplicationId);
    return statements + kBootstrap;
}

QString writeMetaRows(QSqlDatabase& db) {
    QSqlQuery q(db);
    q.prepare(QStringLiteral("INSERT INTO nf_meta (key, value) VALUES (?, ?)"));
    const std::pair<QString, QString> rows[] = {
        {QStringLiteral("application"), kArchiveApplicationName},
        {QStringLiteral("created_utc"), toDbTime(nowUtc())},
        {QStringLiteral("created_by"), QCoreApplication::applicationName()},
    };
    for (const auto& [key, value] : rows) {
        q.addBindValue(key);
        q.addBindValue(value);
        if (!q.exec()) return sqlMessage(q.lastError());
    }
    return {};
}

QString newerSchemaMessage(const QString& where, int version, int known) {
    return QStringLiteral(
               "archive %1 has schema version %2, but this program knows versions up to %3: it "
               "was written by a newer northfinder and is not opened (nothing was changed)")
        .arg(where)
        .arg(version)
        .arg(known);
}

QString validateMigrations(const std::vector<Migration>& m) {
    if (m.empty()) return QStringLiteral("internal error: the archive has no schema");
    for (std::size_t i = 0; i < m.size(); ++i)
        if (m[i].version != static_cast<int>(i) + 1 || !m[i].apply)
            return QStringLiteral("internal error: schema step %1 has version %2, expected %3")
                .arg(i)
                .arg(m[i].version)
                .arg(i + 1);
    return {};
}

Migration sqlMigration(int version, const QString& description, const QStringList& statements) {
    Migration m;
    m.version = version;
    m.description = description;
    m.apply = [statements](QSqlDatabase& db) -> QString { return runPortable(db, statements); };
    return m;
}

const std::vector<Migration>& Archive::schemaMigrations() {
    static const std::vector<Migration> steps = [] {
        std::vector<Migration> m = {
            sqlMigration(1, QStringLiteral("sessions, results and raw recording chunks"), kSchemaV1),
            sqlMigration(2, QStringLiteral("orientation jobs"), kSchemaV2),
            sqlMigration(3, QStringLiteral("indexes for the archive browser's filters"), kSchemaV3),
            resultUuidStep(),
            sqlMigration(5, QStringLiteral("each session's latest result's figures, for the browser's sorts"),
                         kSchemaLatestFigures),
        };
        m[1].keepsOlderReadable = true;  // a version-1 archive's sessions read as they are
        // Indexes change no table: every query gives the same rows without them, only slower,
        // so a version-2 archive is read as it is.
        m[2].keepsOlderReadable = true;
        // A reader derives a missing result uuid exactly as the step would (result_uuid.h).
        m[3].keepsOlderReadable = true;
        // The latest figures are a copy the queries can do without (session_query.cpp).
        m[4].keepsOlderReadable = true;
        return m;
    }();
    return steps;
}

QString Archive::readOnlyVersionProblem(const QString& where, int version) const {
    // Steps that only add tables or indexes, or a column the readers can do without, leave what
    // an older archive holds readable as it is.
    bool readable = version >= 1 && version <= migrations_.back().version;
    for (std::size_t i = static_cast<std::size_t>(std::max(version, 0)); readable && i < migrations_.size(); ++i)
        readable = migrations_[i].keepsOlderReadable;
    if (readable) return {};
    return QStringLiteral(
               "archive %1 has schema version %2, older than this program's %3: store a session in it "
               "once to upgrade it (reading does not change it)")
        .arg(where)
        .arg(version)
        .arg(migrations_.back().version);
}

int Archive::schemaVersion() { return schemaMigrations().back().version; }

QString Archive::createNew(const QString& path) {
    qCDebug(lcArchive).noquote() << "creating a new archive at" << path;
    const QFileInfo info(path);
    const QString dir = info.absolutePath();
    if (!QDir().mkpath(dir)) return QStringLiteral("cannot create the directory %1").arg(dir);
    // Built under a temporary name and renamed into place complete: a process killed while
    // creating leaves no half-made archive (which the next start would have to refuse).
    const QString temp = path + QStringLiteral(".creating-") + QUuid::createUuid().toString(QUuid::Id128).left(12);
    const auto removeTemp = [&] {
        for (const char* suffix : {"", "-wal", "-shm", "-journal"}) QFile::remove(temp + QLatin1String(suffix));
    };
    QString error = withConnection(
        connection_ + QStringLiteral("-create"), temp, connectOptions(false), [&](QSqlDatabase& db) -> QString {
            QVariant mode;
            if (QString e = scalar(db, QStringLiteral("PRAGMA journal_mode = WAL"), mode); !e.isEmpty()) return e;
            {
                WriteTransaction tx(db);
                if (!tx.ok()) return tx.error();
                for (const QString& sql : bootstrapStatements(Dialect::Sqlite))
                    if (QString e = exec(db, sql); !e.isEmpty()) return e;
                if (QString e = writeMetaRows(db); !e.isEmpty()) return e;
                if (QString e = tx.commit(); !e.isEmpty()) return e;
            }
            return migrate(db, path);
        });
    if (!error.isEmpty()) {
        removeTemp();
        return QStringLiteral("cannot create the archive %1: %2").arg(path, error);
    }
    if (!QFile::rename(temp, path)) {
        removeTemp();
        // Another process created it in the meantime: open that one.
        if (QFileInfo::exists(path)) return {};
        return QStringLiteral("cannot create the archive %1: renaming %2 failed").arg(path, temp);
    }
    return {};
}

QString Archive::migrate(QSqlDatabase& db, const QString& path) {
    const int known = migrations_.back().version;
    const Dialect dialect = dialectOf(db);
    for (;;) {
        int version = 0;
        if (QString e = readSchemaVersion(db, version); !e.isEmpty()) return e;
        if (version == known) return {};
        WriteTransaction tx(db);
        if (!tx.ok()) return QStringLiteral("cannot migrate %1: %2").arg(path, tx.error());
        if (QString e = lockForMigration(db); !e.isEmpty()) return QStringLiteral("cannot migrate %1: %2").arg(path, e);
        // Read again under the write lock: another process may have migrated meanwhile.
        if (QString e = readSchemaVersion(db, version); !e.isEmpty()) return e;
        if (version == known) return tx.commit();
        if (version > known || version < 0)
            return QStringLiteral("archive %1 has schema version %2, but this program knows versions up to %3")
                .arg(path)
                .arg(version)
                .arg(known);
        const Migration& step = migrations_[static_cast<std::size_t>(version)];
        qCDebug(lcArchive).noquote() << "migrating" << path << "from schema version" << version << "to" << step.version
                                     << "(" + step.description + ")";
        QString e = step.apply(db);
        // PostgreSQL checks every foreign key as the rows are written; SQLite is asked after the step.
        if (e.isEmpty() && dialect == Dialect::Sqlite) {
            QSqlQuery fk(db);
            if (!fk.exec(QStringLiteral("PRAGMA foreign_key_check"))) e = sqlMessage(fk.lastError());
            else if (fk.next())
                e = QStringLiteral("the step leaves rows of table %1 without their parent").arg(fk.value(0).toString());
        }
        if (e.isEmpty()) e = writeSchemaVersion(db, step.version);
        if (e.isEmpty()) e = tx.commit();
        if (!e.isEmpty())
            return QStringLiteral(
                       "archive %1: the migration from schema version %2 to %3 (%4) failed, the archive "
                       "stays at version %2: %5")
                .arg(path)
                .arg(version)
                .arg(step.version)
                .arg(step.description, e);
    }
}

}  // namespace nf::archive
