#include "app/archive/archive.h"

#include <QAbstractEventDispatcher>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QUuid>
#include <QVariant>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <limits>

#include "app/archive/column_values.h"
#include "app/archive/dialect.h"
#include "app/archive/file_inspection.h"
#include "app/archive/logging.h"
#include "app/archive/office_uri.h"
#include "app/archive/owner_liveness.h"
#include "app/archive/result_uuid.h"
#include "app/archive/schema.h"
#include "app/archive/session_query.h"
#include "app/archive/sql_helpers.h"
#include "core/checksum.h"
#include "core/recording/binary_recording.h"
#include "core/recording/header_json.h"
#include "core/recording/sample_record.h"

namespace nf::archive {
namespace {

constexpr std::size_t kSampleBytes = kSampleRecordBytes;

// Several Archive objects may share a thread, and Qt SQL keys connections by name.
std::atomic<quint64> gConnectionCounter{0};

}  // namespace

// ---- construction ---------------------------------------------------------------------------

Archive::Archive(QObject* parent) : Archive(schemaMigrations(), parent) {}

Archive::Archive(std::vector<Migration> migrations, QObject* parent)
    : QObject(parent),
      migrations_(std::move(migrations)),
      connection_(QStringLiteral("nf-archive-%1").arg(gConnectionCounter.fetch_add(1) + 1)) {
    flushTimer_.setSingleShot(true);
    connect(&flushTimer_, &QTimer::timeout, this, [this] {
        if (QString e = flush(); !e.isEmpty()) emit writeFailed(e);
    });
}

Archive::~Archive() { close(); }

QString Archive::defaultPath() {
    // One folder for every program of the project (the GUI and the CLI have different
    // application names, so AppDataLocation would give each its own archive).
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
           QStringLiteral("/northfinder/archive.sqlite");
}

QString Archive::sha256Hex(const QByteArray& content) {
    return QString::fromLatin1(QCryptographicHash::hash(content, QCryptographicHash::Sha256).toHex());
}

QString Archive::fail(const QString& message) {
    // Every refusal and SQL failure of the archive passes here.
    qCDebug(lcArchive).noquote() << "error:" << message;
    lastError_ = message;
    return message;
}

QString Archive::succeed() {
    lastError_.clear();
    return {};
}

bool Archive::isOpen() const { return open_; }

void Archive::setFlushInterval(std::chrono::milliseconds interval) {
    flushInterval_ = std::max(interval, std::chrono::milliseconds(0));
}

// ---- open / create / close ----------------------------------------------------------------------

QString Archive::prepareChunkInsert(QSqlDatabase& db) {
    insertChunk_ = std::make_unique<QSqlQuery>(db);
    if (!insertChunk_->prepare(
            QStringLiteral("INSERT INTO chunks (session_id, chunk_index, first_sample, sample_count, crc32, payload) "
                           "VALUES (?, ?, ?, ?, ?, ?)")))
        return sqlMessage(insertChunk_->lastError());
    return {};
}

QString Archive::open(const QString& path, const OpenOptions& options) {
    close();
    if (isOfficeUri(path)) return openOffice(path, options);
    qCDebug(lcArchive).noquote() << "opening" << path << (options.readOnly ? "read-only" : "read-write")
                                 << (options.check == OpenOptions::Check::Full ? "(full integrity check)"
                                                                               : "(quick check)");
    if (!QCoreApplication::instance())
        return fail(QStringLiteral("the archive needs a QCoreApplication (the SQLite driver is a Qt plugin)"));
    if (!QSqlDatabase::isDriverAvailable(kSqlDriver))
        return fail(QStringLiteral("the Qt SQLite driver (QSQLITE) is not installed"));
    if (path.isEmpty()) return fail(QStringLiteral("no archive path given"));
    if (QString e = validateMigrations(migrations_); !e.isEmpty()) return fail(e);

    if (!QFileInfo::exists(path) && !QFileInfo(path).isSymLink()) {
        if (!options.createIfMissing || options.readOnly)
            return fail(QStringLiteral("no archive at %1: the file does not exist").arg(path));
        if (QString e = createNew(path); !e.isEmpty()) return fail(e);
    }
    // Every check that can refuse the file runs on a read-only connection, so a refused file
    // is never written to (not even a WAL checkpoint when the connection closes).
    if (QString e = inspect(path, options); !e.isEmpty()) return fail(e);

    QString error;
    if (options.readOnly) {
        QSqlDatabase db = QSqlDatabase::addDatabase(kSqlDriver, connection_);
        db.setDatabaseName(readerName(path));
        db.setConnectOptions(connectOptions(true));
        if (!db.open()) error = QStringLiteral("cannot open %1: %2").arg(path, sqlMessage(db.lastError()));
        int version = 0;
        if (error.isEmpty()) error = readSchemaVersion(db, version);
        if (error.isEmpty()) error = readOnlyVersionProblem(path, version);
    } else {
        QSqlDatabase db = QSqlDatabase::addDatabase(kSqlDriver, connection_);
        db.setDatabaseName(path);
        db.setConnectOptions(connectOptions(false));
        if (!db.open()) error = QStringLiteral("cannot open %1: %2").arg(path, sqlMessage(db.lastError()));
        QVariant mode;
        if (error.isEmpty()) error = scalar(db, QStringLiteral("PRAGMA journal_mode = WAL"), mode);
        if (error.isEmpty() && mode.toString().compare(QLatin1String("wal"), Qt::CaseInsensitive) != 0)
            error =
                QStringLiteral("cannot switch %1 to WAL journal mode (it stays in %2 mode)").arg(path, mode.toString());
        // In WAL mode NORMAL makes every commit survive a crash of the process; only a power
        // loss can undo the last commits (never corrupt the file). FULL would add an fsync
        // per chunk, twice a second, for that case alone.
        if (error.isEmpty()) error = exec(db, QStringLiteral("PRAGMA synchronous = NORMAL"));
        if (error.isEmpty()) error = migrate(db, path);
        // After the migrations: a step may rebuild a table, which needs the checks off.
        if (error.isEmpty()) error = exec(db, QStringLiteral("PRAGMA foreign_keys = ON"));
        if (error.isEmpty()) error = prepareChunkInsert(db);
    }
    return endOpen(error, path);
}

QString Archive::endOpen(const QString& error, const QString& where) {
    if (!error.isEmpty()) {
        insertChunk_.reset();
        {
            QSqlDatabase db = QSqlDatabase::database(connection_, false);
            db.close();
        }
        QSqlDatabase::removeDatabase(connection_);
        return fail(error);
    }
    {
        // What a later schema step added, asked once here: an older archive read as it is
        // lacks it, and its readers take the way round (result_uuid.h, session_query.cpp).
        QSqlDatabase db = QSqlDatabase::database(connection_, false);
        QString e = columnExists(db, QStringLiteral("results"), QStringLiteral("uuid"), resultUuids_);
        if (e.isEmpty())
            e = columnExists(db, QStringLiteral("sessions"), QStringLiteral("latest_azimuth_rad"), latestFigures_);
        if (!e.isEmpty()) return endOpen(e, where);
    }
    path_ = where;
    open_ = true;
    qCDebug(lcArchive).noquote() << "opened" << where << "as connection" << connection_;
    return succeed();
}

void Archive::close() {
    if (!open_) return;
    flushTimer_.stop();
    const QString flushError = flush();
    // Nobody can finish these any more; left Running they would only be recovered when a
    // later process opens the archive.
    std::vector<qint64> orphans;
    for (const auto& [id, rec] : recordings_) orphans.push_back(id);
    std::sort(orphans.begin(), orphans.end());
    // A session that cannot be finished here stays Running, and the next process that opens the
    // archive marks it Interrupted (recoverInterrupted()); close() reports the flush error only.
    for (qint64 id : orphans)
        (void)finishSession(id, SessionState::Interrupted,
                            QStringLiteral("interrupted: the archive was closed while the session was still running"));
    recordings_.clear();
    insertChunk_.reset();
    {
        QSqlDatabase db = QSqlDatabase::database(connection_, false);
        db.close();
    }
    QSqlDatabase::removeDatabase(connection_);
    open_ = false;
    path_.clear();
    lastError_ = flushError;
}

// ---- sessions --------------------------------------------------------------------------------------

qint64 Archive::createSession(const SessionRecord& s) {
    if (!open_) {
        fail(QStringLiteral("no archive is open"));
        return -1;
    }
    const Site site{s.siteName.toStdString(), s.latitude_rad};
    if (std::string e = validate(site); !e.empty()) {
        fail(QStringLiteral("session: site: %1").arg(QString::fromStdString(e)));
        return -1;
    }
    if (std::string e = validate(s.instrument); !e.empty()) {
        fail(QStringLiteral("session: instrument: %1").arg(QString::fromStdString(e)));
        return -1;
    }
    const AcquisitionPlan& p = s.plan;
    if (!std::isfinite(p.duration_s) || p.duration_s < 0 || !std::isfinite(p.sigmaTarget_rad) ||
        p.sigmaTarget_rad < 0 || !std::isfinite(p.tableRate_rad_s) || p.tableRate_rad_s < 0) {
        fail(QStringLiteral("session: plan: duration, sigma target and table rate must be finite and >= 0"));
        return -1;
    }
    if (p.direction != 1 && p.direction != -1) {
        fail(QStringLiteral("session: plan: direction must be +1 or -1, not %1").arg(p.direction));
        return -1;
    }
    QString sha = s.calibration.sha256.toLower();
    if (sha.isEmpty() && !s.calibration.json.isEmpty()) sha = sha256Hex(s.calibration.json.toUtf8());
    static const QRegularExpression kHex64(QStringLiteral("^[0-9a-f]{64}$"));
    if (!sha.isEmpty() && !kHex64.match(sha).hasMatch()) {
        fail(
            QStringLiteral("session: calibration SHA-256 must be 64 hex digits, not \"%1\"").arg(s.calibration.sha256));
        return -1;
    }

    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    const Owner owner = currentOwner();
    QSqlQuery q(db);
    q.prepare(QStringLiteral(
        "INSERT INTO sessions (uuid, created_utc, state, source, site_name, latitude_rad, station_id, operator, notes, "
        "plan_json, instrument_json, calibration_name, calibration_sha256, calibration_json, turntable_identity, "
        "board_identity, owner_host, owner_pid, owner_token) "
        "VALUES (?, ?, 'Running', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    q.addBindValue(s.uuid.isEmpty() ? QUuid::createUuid().toString(QUuid::WithoutBraces) : s.uuid);
    q.addBindValue(toDbTime(s.createdUtc.isValid() ? s.createdUtc : nowUtc()));
    q.addBindValue(text(s.source));
    q.addBindValue(text(s.siteName));
    q.addBindValue(s.latitude_rad);
    q.addBindValue(text(s.stationId));
    q.addBindValue(text(s.operatorName));
    q.addBindValue(text(s.notes));
    q.addBindValue(planToJson(s.plan));
    q.addBindValue(instrumentColumn(s.instrument, s.gyroProfile, s.turntableProfile));
    q.addBindValue(text(s.calibration.name));
    q.addBindValue(text(sha));
    q.addBindValue(text(s.calibration.json));
    q.addBindValue(text(s.turntableIdentity));
    q.addBindValue(text(s.boardIdentity));
    q.addBindValue(owner.host);
    q.addBindValue(owner.pid);
    q.addBindValue(owner.token);
    if (!q.exec()) {
        fail(QStringLiteral("cannot create the session: %1").arg(sqlMessage(q.lastError())));
        return -1;
    }
    const qint64 id = q.lastInsertId().toLongLong();
    qCDebug(lcArchive).noquote() << "session" << id << "created, owned by pid" << owner.pid << "on" << owner.host
                                 << "token" << owner.token;
    recordings_[id] = Recording{};
    succeed();
    return id;
}

bool Archive::sessionExists(qint64 id, QString& error) {
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    q.prepare(QStringLiteral("SELECT 1 FROM sessions WHERE id = ?"));
    q.addBindValue(id);
    if (!q.exec()) {
        error = sqlMessage(q.lastError());
        return false;
    }
    if (!q.next()) {
        error = QStringLiteral("no session %1 in the archive").arg(id);
        return false;
    }
    return true;
}

QString Archive::finishSession(qint64 id, SessionState state, const QString& reason) {
    if (!open_) return fail(QStringLiteral("no archive is open"));
    if (state == SessionState::Running) return fail(QStringLiteral("session %1: Running is not a final state").arg(id));
    if (recordings_.count(id))
        if (QString e = flushSession(id); !e.isEmpty()) return fail(e);
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    q.prepare(QStringLiteral(
        "UPDATE sessions SET state = ?, failure_reason = ?, finished_utc = ?, owner_host = NULL, owner_pid = NULL, "
        "owner_token = NULL WHERE id = ? AND state = 'Running'"));
    q.addBindValue(stateName(state));
    q.addBindValue(text(reason));
    q.addBindValue(state == SessionState::Interrupted ? QVariant(QMetaType::fromType<QString>())
                                                      : QVariant(toDbTime(nowUtc())));
    q.addBindValue(id);
    if (!q.exec()) return fail(QStringLiteral("session %1: cannot finish: %2").arg(id).arg(sqlMessage(q.lastError())));
    if (q.numRowsAffected() != 1) {
        QString e;
        if (!sessionExists(id, e)) return fail(e);
        const auto current = session(id);
        return fail(QStringLiteral("session %1 is already %2")
                        .arg(id)
                        .arg(current ? stateName(current->state) : QStringLiteral("finished")));
    }
    recordings_.erase(id);
    qCDebug(lcArchive).noquote() << "session" << id << "finished:"
                                 << stateName(state) + (reason.isEmpty() ? QString() : QStringLiteral(", ") + reason);
    return succeed();
}

std::optional<qint64> Archive::storedSampleCount(qint64 id) {
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    q.prepare(QStringLiteral("SELECT COALESCE(SUM(sample_count), 0) FROM chunks WHERE session_id = ?"));
    q.addBindValue(id);
    if (!q.exec() || !q.next()) return std::nullopt;
    return q.value(0).toLongLong();
}

std::optional<SessionRecord> Archive::session(qint64 id) {
    if (!open_) {
        fail(QStringLiteral("no archive is open"));
        return std::nullopt;
    }
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral(
        "SELECT id, uuid, created_utc, finished_utc, state, failure_reason, source, site_name, latitude_rad, "
        "station_id, operator, notes, plan_json, instrument_json, calibration_name, calibration_sha256, "
        "calibration_json, turntable_identity, board_identity, "
        "(SELECT COALESCE(SUM(sample_count), 0) FROM chunks WHERE session_id = sessions.id) "
        "FROM sessions WHERE id = ?"));
    q.addBindValue(id);
    if (!q.exec()) {
        fail(QStringLiteral("session %1: %2").arg(id).arg(sqlMessage(q.lastError())));
        return std::nullopt;
    }
    if (!q.next()) {
        fail(QStringLiteral("no session %1 in the archive").arg(id));
        return std::nullopt;
    }
    SessionRecord s;
    int c = 0;
    s.id = q.value(c++).toLongLong();
    s.uuid = q.value(c++).toString();
    s.createdUtc = fromDbTime(q.value(c++));
    s.finishedUtc = fromDbTime(q.value(c++));
    s.state = stateFromName(q.value(c++).toString()).value_or(SessionState::Interrupted);
    s.failureReason = q.value(c++).toString();
    s.source = q.value(c++).toString();
    s.siteName = q.value(c++).toString();
    s.latitude_rad = q.value(c++).toDouble();
    s.stationId = q.value(c++).toString();
    s.operatorName = q.value(c++).toString();
    s.notes = q.value(c++).toString();
    s.plan = planFromJson(q.value(c++).toString());
    const QString instrument = q.value(c++).toString();
    s.instrument = instrumentFromColumn(instrument);
    s.gyroProfile = gyroProfileFromColumn(instrument);
    s.turntableProfile = turntableProfileFromColumn(instrument);
    s.calibration.name = q.value(c++).toString();
    s.calibration.sha256 = q.value(c++).toString();
    s.calibration.json = q.value(c++).toString();
    s.turntableIdentity = q.value(c++).toString();
    s.boardIdentity = q.value(c++).toString();
    s.sampleCount = q.value(c++).toLongLong();
    if (auto it = recordings_.find(id); it != recordings_.end())
        s.sampleCount += static_cast<qint64>(it->second.pending.size());
    succeed();
    return s;
}

QList<SessionSummary> Archive::listSessions() {
    // One home for a session's line: the browser's query, unfiltered, newest first, in one page.
    QList<SessionSummary> list;
    if (SessionQuery(*this).page({}, {}, 0, std::numeric_limits<int>::max(), list).isEmpty()) return list;
    return {};
}

QString Archive::deleteSession(qint64 id) {
    if (!open_) return fail(QStringLiteral("no archive is open"));
    if (recordings_.count(id)) return fail(QStringLiteral("session %1 is being recorded: finish it first").arg(id));
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    WriteTransaction tx(db);
    if (!tx.ok()) return fail(QStringLiteral("cannot delete session %1: %2").arg(id).arg(tx.error()));
    {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("SELECT state, owner_host, owner_pid, owner_token FROM sessions WHERE id = ?"));
        q.addBindValue(id);
        if (!q.exec())
            return fail(QStringLiteral("cannot delete session %1: %2").arg(id).arg(sqlMessage(q.lastError())));
        if (!q.next()) return fail(QStringLiteral("no session %1 in the archive").arg(id));
        if (q.value(0).toString() == QLatin1String("Running") &&
            ownerAlive(q.value(1).toString(), q.value(2).toLongLong(), q.value(3).toString()))
            return fail(QStringLiteral("session %1 is being recorded by process %2: it cannot be deleted now")
                            .arg(id)
                            .arg(q.value(2).toLongLong()));
    }
    QSqlQuery del(db);
    del.prepare(QStringLiteral("DELETE FROM sessions WHERE id = ?"));
    del.addBindValue(id);
    if (!del.exec())
        return fail(QStringLiteral("cannot delete session %1: %2").arg(id).arg(sqlMessage(del.lastError())));
    del.finish();
    if (QString e = tx.commit(); !e.isEmpty())
        return fail(QStringLiteral("cannot delete session %1: %2").arg(id).arg(e));
    return succeed();
}

QList<qint64> Archive::recoverInterrupted() {
    QList<qint64> recovered;
    if (!open_) {
        fail(QStringLiteral("no archive is open"));
        return recovered;
    }
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    WriteTransaction tx(db);
    if (!tx.ok()) {
        fail(QStringLiteral("cannot recover sessions: %1").arg(tx.error()));
        return recovered;
    }
    struct Orphan {
        qint64 id;
        QString host;
        qint64 pid;
    };
    std::vector<Orphan> orphans;
    {
        QSqlQuery q(db);
        q.setForwardOnly(true);
        if (!q.exec(QStringLiteral(
                "SELECT id, owner_host, owner_pid, owner_token FROM sessions WHERE state = 'Running' ORDER BY id"))) {
            fail(QStringLiteral("cannot recover sessions: %1").arg(sqlMessage(q.lastError())));
            return recovered;
        }
        while (q.next()) {
            const qint64 id = q.value(0).toLongLong();
            if (recordings_.count(id)) continue;
            if (ownerAlive(q.value(1).toString(), q.value(2).toLongLong(), q.value(3).toString())) {
                qCDebug(lcArchive).noquote()
                    << "session" << id << "is Running and its owner (pid" << q.value(2).toLongLong() << "on"
                    << q.value(1).toString() << ") is alive: left as it is";
                continue;
            }
            qCDebug(lcArchive).noquote() << "session" << id << "is Running but its owner (pid"
                                         << q.value(2).toLongLong() << "on" << q.value(1).toString()
                                         << ") is gone: it becomes Interrupted";
            orphans.push_back({id, q.value(1).toString(), q.value(2).toLongLong()});
        }
    }
    for (const Orphan& o : orphans) {
        const qint64 kept = storedSampleCount(o.id).value_or(0);
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "UPDATE sessions SET state = 'Interrupted', failure_reason = ?, owner_host = NULL, owner_pid = NULL, "
            "owner_token = NULL WHERE id = ? AND state = 'Running'"));
        q.addBindValue(QStringLiteral("interrupted: the recording process (pid %1 on %2) ended without finishing the "
                                      "session; found at %3 with %4 samples kept")
                           .arg(o.pid)
                           .arg(o.host.isEmpty() ? QStringLiteral("an unknown host") : o.host, toDbTime(nowUtc()))
                           .arg(kept));
        q.addBindValue(o.id);
        if (!q.exec()) {
            fail(QStringLiteral("cannot recover session %1: %2").arg(o.id).arg(sqlMessage(q.lastError())));
            return QList<qint64>{};
        }
        recovered.push_back(o.id);
    }
    if (QString e = tx.commit(); !e.isEmpty()) {
        fail(QStringLiteral("cannot recover sessions: %1").arg(e));
        return QList<qint64>{};
    }
    succeed();
    return recovered;
}

// ---- results ----------------------------------------------------------------------------------------

qint64 Archive::addResult(qint64 id, const ResultRecord& r) {
    if (!open_) {
        fail(QStringLiteral("no archive is open"));
        return -1;
    }
    const std::pair<const char*, double> numbers[] = {
        {"azimuth", r.azimuth_rad},
        {"sigma", r.sigma_rad},
        {"Earth-rate ratio", r.earthRateRatio},
        {"residual RMS", r.residualRms_rad},
        {"turns", r.turns},
        {"rate stability", r.rateStability},
        {"tilt", r.tilt_rad},
        {"uncompensated azimuth", r.uncompensatedAzimuth_rad.value_or(0.0)},
        {"uncompensated sigma", r.uncompensatedSigma_rad.value_or(0.0)},
    };
    // SQLite stores NaN as NULL: a non-finite figure could not be read back as it was given.
    for (const auto& [name, value] : numbers)
        if (!std::isfinite(value)) {
            fail(QStringLiteral("result: %1 is not a finite number").arg(QLatin1String(name)));
            return -1;
        }
    if (r.label.isEmpty()) {
        fail(QStringLiteral("result: the label is empty"));
        return -1;
    }
    if (!r.uuid.isEmpty() && QUuid::fromString(r.uuid).isNull()) {
        fail(QStringLiteral("result: the uuid \"%1\" is not a UUID").arg(r.uuid));
        return -1;
    }
    const QString options = r.optionsJson.trimmed().isEmpty() ? QStringLiteral("{}") : r.optionsJson;
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(options.toUtf8(), &pe);
    if (pe.error != QJsonParseError::NoError || !doc.isObject()) {
        fail(QStringLiteral("result: the options are not a JSON object (%1)").arg(pe.errorString()));
        return -1;
    }
    QString e;
    if (!sessionExists(id, e)) {
        fail(e);
        return -1;
    }

    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    // Only an Archive with a test-only schema history writes to a results table without uuids.
    q.prepare(QStringLiteral(
                  "INSERT INTO results (session_id, created_utc, label, options_json, compensated, azimuth_rad, "
                  "sigma_rad, earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, rate_stability, "
                  "tilt_rad, uncompensated_azimuth_rad, uncompensated_sigma_rad%1) VALUES (?, ?, ?, ?, ?, ?, ?, ?, "
                  "?, ?, ?, ?, ?, ?, ?, ?%2)")
                  .arg(resultUuids_ ? QStringLiteral(", uuid") : QString(),
                       resultUuids_ ? QStringLiteral(", ?") : QString()));
    q.addBindValue(id);
    q.addBindValue(toDbTime(r.createdUtc.isValid() ? r.createdUtc : nowUtc()));
    q.addBindValue(r.label);
    q.addBindValue(options);
    q.addBindValue(r.compensated ? 1 : 0);
    q.addBindValue(r.azimuth_rad);
    q.addBindValue(r.sigma_rad);
    q.addBindValue(r.earthRateRatio);
    q.addBindValue(r.residualRms_rad);
    q.addBindValue(r.samples);
    q.addBindValue(r.turns);
    q.addBindValue(r.droppedSamples);
    q.addBindValue(r.rateStability);
    q.addBindValue(r.tilt_rad);
    q.addBindValue(optionalReal(r.uncompensatedAzimuth_rad));
    q.addBindValue(optionalReal(r.uncompensatedSigma_rad));
    if (resultUuids_)
        q.addBindValue(r.uuid.isEmpty() ? newResultUuid() : QUuid::fromString(r.uuid).toString(QUuid::WithoutBraces));
    if (!q.exec()) {
        fail(QStringLiteral("session %1: cannot store the result: %2").arg(id).arg(sqlMessage(q.lastError())));
        return -1;
    }
    succeed();
    return q.lastInsertId().toLongLong();
}

QList<ResultRecord> Archive::results(qint64 id) {
    QList<ResultRecord> list;
    if (!open_) {
        fail(QStringLiteral("no archive is open"));
        return list;
    }
    QString e;
    if (!sessionExists(id, e)) {
        fail(e);
        return list;
    }
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(
        QStringLiteral("SELECT id, session_id, created_utc, label, options_json, compensated, azimuth_rad, sigma_rad, "
                       "earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, rate_stability, tilt_rad, "
                       "uncompensated_azimuth_rad, uncompensated_sigma_rad, %1 FROM results WHERE session_id = ? "
                       "ORDER BY id")
            .arg(resultUuids_ ? QStringLiteral("uuid")
                              : QStringLiteral("(SELECT uuid FROM sessions WHERE id = results.session_id)")));
    q.addBindValue(id);
    if (!q.exec()) {
        fail(QStringLiteral("session %1: %2").arg(id).arg(sqlMessage(q.lastError())));
        return list;
    }
    std::optional<DerivedResultUuids> derived;
    while (q.next()) {
        ResultRecord r;
        int c = 0;
        r.id = q.value(c++).toLongLong();
        r.sessionId = q.value(c++).toLongLong();
        r.createdUtc = fromDbTime(q.value(c++));
        r.label = q.value(c++).toString();
        r.optionsJson = q.value(c++).toString();
        r.compensated = q.value(c++).toInt() != 0;
        r.azimuth_rad = q.value(c++).toDouble();
        r.sigma_rad = q.value(c++).toDouble();
        r.earthRateRatio = q.value(c++).toDouble();
        r.residualRms_rad = q.value(c++).toDouble();
        r.samples = q.value(c++).toLongLong();
        r.turns = q.value(c++).toDouble();
        r.droppedSamples = q.value(c++).toLongLong();
        r.rateStability = q.value(c++).toDouble();
        r.tilt_rad = q.value(c++).toDouble();
        r.uncompensatedAzimuth_rad = realOrNull(q.value(c++));
        r.uncompensatedSigma_rad = realOrNull(q.value(c++));
        if (resultUuids_) r.uuid = q.value(c++).toString();
        else {
            // An archive from before schema step 4, read as it is: the UUIDs its migration will give.
            if (!derived) derived.emplace(q.value(c).toString());
            r.uuid = derived->next(q.value(2).toString(), r.label, r.optionsJson, r.azimuth_rad, r.sigma_rad);
        }
        list.push_back(r);
    }
    succeed();
    return list;
}

// ---- raw samples ----------------------------------------------------------------------------------------

QString Archive::writeChunk(qint64 id, Recording& rec, const Sample* samples, std::size_t count) {
    const auto bytes = static_cast<qsizetype>(count * kSampleBytes);
    if (chunkBuffer_.size() < bytes) chunkBuffer_.resize(bytes);
    auto* raw = reinterpret_cast<unsigned char*>(chunkBuffer_.data());
    encodeSampleRecords({samples, count}, raw);
    const std::uint32_t crc = crc32(raw, count * kSampleBytes);
    // A single INSERT in autocommit mode is its own transaction: the chunk is there whole or
    // not at all.
    QSqlQuery& q = *insertChunk_;
    q.bindValue(0, id);
    q.bindValue(1, rec.nextChunk);
    q.bindValue(2, rec.nextSample);
    q.bindValue(3, static_cast<qint64>(count));
    q.bindValue(4, static_cast<qint64>(crc));
    q.bindValue(5, QByteArray::fromRawData(chunkBuffer_.constData(), bytes));
    const bool ok = q.exec();
    const QString error = ok ? QString() : sqlMessage(q.lastError());
    q.finish();
    if (!ok)
        return QStringLiteral("session %1: cannot store chunk %2 (samples %3..%4): %5")
            .arg(id)
            .arg(rec.nextChunk)
            .arg(rec.nextSample)
            .arg(rec.nextSample + static_cast<qint64>(count) - 1)
            .arg(error);
    ++rec.nextChunk;
    rec.nextSample += static_cast<qint64>(count);
    return {};
}

QString Archive::writeDue(qint64 id, Recording& rec, bool force) {
    std::size_t done = 0;
    QString error;
    const std::size_t n = rec.pending.size();
    while (n - done >= static_cast<std::size_t>(kChunkSamples)) {
        if ((error = writeChunk(id, rec, rec.pending.data() + done, kChunkSamples)); !error.isEmpty()) break;
        done += kChunkSamples;
    }
    const auto now = std::chrono::steady_clock::now();
    if (done > 0) rec.pendingSince = now;  // what is left arrived with the latest call
    if (error.isEmpty() && n > done && (force || now - rec.pendingSince >= flushInterval_)) {
        if ((error = writeChunk(id, rec, rec.pending.data() + done, n - done)); error.isEmpty()) done = n;
    }
    rec.pending.erase(rec.pending.begin(), rec.pending.begin() + static_cast<std::ptrdiff_t>(done));
    return error;
}

void Archive::scheduleFlush() {
    // Without an event loop the timer could never fire (and Qt warns about starting it): the
    // age check in appendSamples() is then the only trigger.
    if (flushTimer_.isActive() || !QAbstractEventDispatcher::instance(thread())) return;
    for (const auto& [id, rec] : recordings_)
        if (!rec.pending.empty()) {
            flushTimer_.start(flushInterval_);
            return;
        }
}

QString Archive::appendSamples(qint64 id, std::span<const Sample> samples) {
    if (!open_) return fail(QStringLiteral("no archive is open"));
    auto it = recordings_.find(id);
    if (it == recordings_.end())
        return fail(QStringLiteral("session %1 is not a Running session recorded by this archive object").arg(id));
    Recording& rec = it->second;
    if (rec.pending.empty()) rec.pendingSince = std::chrono::steady_clock::now();
    rec.pending.insert(rec.pending.end(), samples.begin(), samples.end());
    const QString error = writeDue(id, rec, false);
    scheduleFlush();
    return error.isEmpty() ? succeed() : fail(error);
}

QString Archive::flushSession(qint64 id) {
    auto it = recordings_.find(id);
    if (it == recordings_.end()) return {};
    return writeDue(id, it->second, true);
}

QString Archive::flush() {
    if (!open_) return fail(QStringLiteral("no archive is open"));
    QString first;
    for (auto& [id, rec] : recordings_)
        if (QString e = writeDue(id, rec, true); !e.isEmpty() && first.isEmpty()) first = e;
    if (!first.isEmpty()) {
        scheduleFlush();  // try again later; the samples are still buffered
        return fail(first);
    }
    return succeed();
}

QString Archive::forEachStoredChunk(qint64 id, const std::function<QString(const StoredChunk&)>& sink) {
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    // In pages: a server's driver holds a whole result set in memory (a one-hour session is 115 MB).
    constexpr int kPageChunks = 64;
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.prepare(
            QStringLiteral(
                "SELECT chunk_index, first_sample, sample_count, crc32, payload FROM chunks WHERE session_id = ? "
                "AND chunk_index >= ? ORDER BY chunk_index LIMIT %1")
                .arg(kPageChunks)))
        return QStringLiteral("session %1: cannot read the samples: %2").arg(id).arg(sqlMessage(q.lastError()));
    qint64 expectIndex = 0, expectFirst = 0;
    for (;;) {
        q.bindValue(0, id);
        q.bindValue(1, expectIndex);
        if (!q.exec())
            return QStringLiteral("session %1: cannot read the samples: %2").arg(id).arg(sqlMessage(q.lastError()));
        int rows = 0;
        while (q.next()) {
            ++rows;
            StoredChunk c;
            c.index = q.value(0).toLongLong();
            c.firstSample = q.value(1).toLongLong();
            c.sampleCount = q.value(2).toLongLong();
            c.crc = static_cast<std::uint32_t>(q.value(3).toLongLong());
            c.payload = q.value(4).toByteArray();
            const auto where = [&] {
                return QStringLiteral("session %1: chunk %2 (samples %3..%4)")
                    .arg(id)
                    .arg(c.index)
                    .arg(c.firstSample)
                    .arg(c.firstSample + c.sampleCount - 1);
            };
            if (c.index != expectIndex)
                return QStringLiteral("session %1: chunk %2 is missing").arg(id).arg(expectIndex);
            if (c.firstSample != expectFirst)
                return where() +
                       QStringLiteral(": first sample index %1, expected %2").arg(c.firstSample).arg(expectFirst);
            if (c.sampleCount < 1 || c.sampleCount > kChunkSamples ||
                c.payload.size() != c.sampleCount * static_cast<qint64>(kSampleBytes))
                return where() +
                       QStringLiteral(": %1 payload bytes for %2 samples").arg(c.payload.size()).arg(c.sampleCount);
            const auto* raw = reinterpret_cast<const unsigned char*>(c.payload.constData());
            const std::uint32_t computed = crc32(raw, static_cast<std::size_t>(c.payload.size()));
            if (computed != c.crc)
                return where() + QStringLiteral(": payload checksum mismatch (stored %1, computed %2)")
                                     .arg(hex32(c.crc), hex32(computed));
            if (QString e = sink(c); !e.isEmpty()) return e;
            ++expectIndex;
            expectFirst += c.sampleCount;
        }
        if (q.lastError().isValid())
            return QStringLiteral("session %1: cannot read the samples: %2").arg(id).arg(sqlMessage(q.lastError()));
        if (rows < kPageChunks) return {};
    }
}

QString Archive::forEachChunk(qint64 id, const std::function<QString(std::span<const Sample>)>& sink) {
    std::vector<Sample> block;
    return forEachStoredChunk(id, [&](const StoredChunk& c) {
        block.resize(static_cast<std::size_t>(c.sampleCount));
        decodeSampleRecords(reinterpret_cast<const unsigned char*>(c.payload.constData()), block);
        return sink(block);
    });
}

QString Archive::readSamples(qint64 id, std::vector<Sample>& out) {
    out.clear();
    if (!open_) return fail(QStringLiteral("no archive is open"));
    // What this object still buffers belongs to the recording too.
    if (QString e = flushSession(id); !e.isEmpty()) return fail(e);
    QString e;
    if (!sessionExists(id, e)) return fail(e);
    if (auto n = storedSampleCount(id)) out.reserve(static_cast<std::size_t>(*n));
    e = forEachChunk(id, [&](std::span<const Sample> s) {
        out.insert(out.end(), s.begin(), s.end());
        return QString();
    });
    if (!e.isEmpty()) {
        out.clear();
        out.shrink_to_fit();
        return fail(e);
    }
    return succeed();
}

QString Archive::exportRecording(qint64 id, const QString& path) {
    if (!open_) return fail(QStringLiteral("no archive is open"));
    if (QString e = flushSession(id); !e.isEmpty()) return fail(e);
    const std::optional<SessionRecord> s = session(id);
    if (!s) return lastError_;

    RecordingHeader header;
    header.created_utc = s->createdUtc.toString(Qt::ISODate).toStdString();
    header.source = s->source.toStdString();
    QStringList devices;
    if (!s->turntableIdentity.isEmpty()) devices << s->turntableIdentity;
    if (!s->boardIdentity.isEmpty()) devices << s->boardIdentity;
    header.device_identity = devices.join(QLatin1String("; ")).toStdString();
    header.site.name = s->siteName.toStdString();
    header.site.latitude_rad = s->latitude_rad;
    header.instrument = s->instrument;
    // The header has no fields of its own for these; the notes keep them with the data.
    QStringList notes;
    if (!s->notes.isEmpty()) notes << s->notes;
    if (!s->stationId.isEmpty()) notes << QStringLiteral("station: ") + s->stationId;
    if (!s->operatorName.isEmpty()) notes << QStringLiteral("operator: ") + s->operatorName;
    notes << QStringLiteral("archive session %1 (%2), %3").arg(s->id).arg(s->uuid, stateName(s->state));
    header.notes = notes.join(QLatin1Char('\n')).toStdString();

    // The writer puts the file in place only when complete (a failed export leaves no
    // truncated file, nor destroys an older one) and never replaces a device or FIFO.
    const std::string target = QFile::encodeName(path).toStdString();
    QString error;
    {
        BinaryRecordingWriter writer;
        if (std::string e = writer.open(target, header); !e.empty()) error = QString::fromStdString(e);
        if (error.isEmpty())
            error = forEachChunk(
                id, [&](std::span<const Sample> samples) { return QString::fromStdString(writer.append(samples)); });
        if (!error.isEmpty()) writer.abandon();
        else if (std::string e = writer.close(); !e.empty()) error = QString::fromStdString(e);
    }
    if (!error.isEmpty()) return fail(error);
    return succeed();
}

}  // namespace nf::archive
