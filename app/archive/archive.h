// The session archive: one SQLite file (Qt SQL, QSQLITE), or the office archive on a PostgreSQL
// server (QPSQL, the same schema and interface; docs/archive.md "The office archive"), that keeps every measurement session
// with its plan, instrument, calibration identity, results and the whole raw recording.
// Schema, versioning, durability and the refusal rules: docs/archive.md.
//
// Raw samples are written as they arrive, in CRC-protected chunks of at most 4096 samples, at
// least every flushInterval(): a process killed during acquisition loses only the samples
// appended within about that interval, and the next process finds the session still Running
// and marks it Interrupted (recoverInterrupted()).
//
// An Archive belongs to the thread that opens it (Qt SQL connections are per thread). It
// needs a QCoreApplication (the SQLite driver is a plugin). Several Archive objects, in one
// process or several, may have the same file open at once (WAL).
#pragma once

#include <QByteArray>
#include <QList>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "app/archive/records.h"
#include "core/sample.h"

class QSqlDatabase;
class QSqlQuery;

namespace nf::archive {

/// One step of the schema history. Steps run in version order, each in its own transaction
/// together with the version bump, so an archive is always at exactly one version.
struct Migration {
    int version = 0;  ///< the schema version after this step (1 for the first)
    QString description;
    /// Runs inside the step's transaction; returns "" or an error (the step is rolled back).
    std::function<QString(QSqlDatabase&)> apply;
    /// An archive of the version before it is still read as it is (a read-only open cannot
    /// migrate): the step only adds tables or indexes, or a column the readers do without.
    bool keepsOlderReadable = false;
};

/// A step made of SQL statements run in order.
Migration sqlMigration(int version, const QString& description, const QStringList& statements);

struct OpenOptions {
    /// Create a new archive when the file does not exist (otherwise: an error).
    bool createIfMissing = true;
    /// quick_check reads every page and checks the b-tree structure (about as fast as reading
    /// the file); integrity_check also cross-checks every index, which is several times slower.
    enum class Check { Quick, Full } check = Check::Quick;
    /// Read only (listing, showing, exporting): the file must exist, nothing is ever written
    /// (no WAL switch, no migration, no recovery), so an archive the user may only read can
    /// still be read. Its schema must be this program's.
    bool readOnly = false;
};

class Archive : public QObject {
    Q_OBJECT
public:
    explicit Archive(QObject* parent = nullptr);
    /// Tests only: an archive with another schema history (to exercise migrations).
    explicit Archive(std::vector<Migration> migrations, QObject* parent = nullptr);
    ~Archive() override;  ///< close()

    /// QStandardPaths::GenericDataLocation + "/northfinder/archive.sqlite" (~/.local/share/northfinder/
    /// archive.sqlite on Linux), shared by the GUI and the CLI.
    static QString defaultPath();
    /// The schema history this program knows; its last version is schemaVersion().
    static const std::vector<Migration>& schemaMigrations();
    static int schemaVersion();
    /// SHA-256 of `content` as 64 lowercase hex digits (the calibration identity).
    static QString sha256Hex(const QByteArray& content);
    /// SQLite's application_id of an archive ('NFAR').
    static constexpr std::int32_t kApplicationId = 0x4E464152;
    /// Samples per chunk at most (the .nfr block limit, so a chunk is a valid block payload).
    static constexpr int kChunkSamples = 4096;

    /// Open (or create) the archive at `path`, or the office archive (PostgreSQL) that a
    /// postgresql:// URI names (office_uri.h). Returns "" or the reason it was refused; a
    /// refused archive is never written to. Closes a previously open archive first.
    [[nodiscard]] QString open(const QString& path, const OpenOptions& options = {});
    /// Flush buffered samples; sessions of this object still Running become Interrupted
    /// (nobody could finish them any more).
    void close();
    bool isOpen() const;
    /// The file's path, or the office archive's URI.
    QString path() const { return path_; }
    /// The error of the last call ("" when it succeeded).
    const QString& lastError() const { return lastError_; }

    /// Longest time appended samples stay buffered before a chunk is written (default 500 ms,
    /// so that at most about the last second is lost to a kill).
    void setFlushInterval(std::chrono::milliseconds interval);
    std::chrono::milliseconds flushInterval() const { return flushInterval_; }

    /// A new Running session owned by this object. Returns its id (> 0) or -1 (lastError()).
    qint64 createSession(const SessionRecord& session);
    /// Buffer samples of a Running session of this object; whole chunks of 4096 and any
    /// samples older than flushInterval() are written at once, one transaction per chunk.
    /// On a write error the samples stay buffered and the error is returned.
    [[nodiscard]] QString appendSamples(qint64 sessionId, std::span<const Sample> samples);
    /// Write every buffered sample now.
    [[nodiscard]] QString flush();
    /// End a Running session: Done, Failed, Aborted (or Interrupted), with the reason.
    [[nodiscard]] QString finishSession(qint64 sessionId, SessionState state, const QString& reason = {});
    /// Store a result of a session (any state), with a new random uuid unless it has one.
    /// Returns its id (> 0) or -1 (lastError()).
    qint64 addResult(qint64 sessionId, const ResultRecord& result);

    /// Every session, newest first, with its latest result.
    QList<SessionSummary> listSessions();
    /// nullopt when there is no such session (lastError() says so) or on an error.
    std::optional<SessionRecord> session(qint64 sessionId);
    /// The session's results, oldest first.
    QList<ResultRecord> results(qint64 sessionId);
    /// All stored samples of the session in order, each chunk's CRC verified. On an error
    /// `out` is empty and the message names the chunk.
    [[nodiscard]] QString readSamples(qint64 sessionId, std::vector<Sample>& out);
    /// Remove a session with its results and samples (not one that is still being recorded).
    [[nodiscard]] QString deleteSession(qint64 sessionId);
    /// Sessions left Running by a process that no longer exists are marked Interrupted,
    /// their samples kept. Returns their ids (lastError() on an error).
    QList<qint64> recoverInterrupted();
    /// Write the session's raw recording as a .nfr file (core's format).
    [[nodiscard]] QString exportRecording(qint64 sessionId, const QString& path);

signals:
    /// A write started by the flush timer failed (nobody else would hear of it).
    void writeFailed(const QString& message);

private:
    friend class JobRecords;   // the jobs table shares this object's connection
    friend class ArchiveSync;  // push and pull copy rows between two archives' connections
    // So do the browser's filtered, sorted pages.
    friend class SessionQuery;

    struct Recording {
        qint64 nextChunk = 0;
        qint64 nextSample = 0;
        std::vector<Sample> pending;
        std::chrono::steady_clock::time_point pendingSince{};
    };

    QString fail(const QString& message);
    QString succeed();
    [[nodiscard]] QString createNew(const QString& path);
    [[nodiscard]] QString openOffice(const QString& uri, const OpenOptions& options);
    [[nodiscard]] QString identifyOffice(QSqlDatabase& db, const QString& where, const OpenOptions& options);
    [[nodiscard]] QString prepareChunkInsert(QSqlDatabase& db);
    /// The end of every open(): on an error the connection is removed again, otherwise the
    /// archive at `where` is open.
    [[nodiscard]] QString endOpen(const QString& error, const QString& where);
    /// "" when an archive of `version` can be read without migrating it.
    [[nodiscard]] QString readOnlyVersionProblem(const QString& where, int version) const;
    [[nodiscard]] QString inspect(const QString& path, const OpenOptions& options);
    [[nodiscard]] QString inspectOnce(const QString& path, const OpenOptions& options);
    [[nodiscard]] QString inspectSnapshot(QSqlDatabase& db, const QString& path, const OpenOptions& options, int known);
    [[nodiscard]] QString migrate(QSqlDatabase& db, const QString& path);
    [[nodiscard]] QString writeChunk(qint64 sessionId, Recording& rec, const Sample* samples, std::size_t count);
    [[nodiscard]] QString writeDue(qint64 sessionId, Recording& rec, bool force);
    [[nodiscard]] QString flushSession(qint64 sessionId);
    void scheduleFlush();
    /// One chunk as stored: its payload is the CRC'd bytes, checked before the sink sees them.
    struct StoredChunk {
        qint64 index = 0, firstSample = 0, sampleCount = 0;
        std::uint32_t crc = 0;
        QByteArray payload;
    };
    /// Every chunk of the session in order, each checked (index sequence, first sample,
    /// length, CRC); a bad one is an error that names it.
    [[nodiscard]] QString forEachStoredChunk(qint64 sessionId, const std::function<QString(const StoredChunk&)>& sink);
    [[nodiscard]] QString forEachChunk(qint64 sessionId, const std::function<QString(std::span<const Sample>)>& sink);
    std::optional<qint64> storedSampleCount(qint64 sessionId);
    bool sessionExists(qint64 sessionId, QString& error);

    std::vector<Migration> migrations_;
    /// The results table has its uuid column (schema step 4); an older archive read as it is
    /// has not, and its results get the derived UUIDs (result_uuid.h).
    bool resultUuids_ = false;
    /// The sessions table has its copy of the latest result's figures (schema step 5); an older
    /// archive read as it is has not, and its sorts look them up per session (session_query.cpp).
    bool latestFigures_ = false;
    QString connection_;
    QString path_;
    QString lastError_;
    bool open_ = false;
    std::chrono::milliseconds flushInterval_{500};
    std::unordered_map<qint64, Recording> recordings_;  ///< Running sessions this object writes
    std::unique_ptr<QSqlQuery> insertChunk_;
    QByteArray chunkBuffer_;
    QTimer flushTimer_;
};

}  // namespace nf::archive
