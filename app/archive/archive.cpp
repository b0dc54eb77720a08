#include "app/archive/archive.h"

#include <QAbstractEventDispatcher>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QSysInfo>
#include <QUrl>
#include <QUuid>
#include <QVariant>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <system_error>

#if defined(Q_OS_UNIX)
#include <signal.h>
#include <sys/types.h>
#endif

#include "core/checksum.h"
#include "core/recording/binary_recording.h"

namespace nf::archive {
namespace {

const QString kDriver = QStringLiteral("QSQLITE");
const QString kApplicationName = QStringLiteral("northfinder-archive");
constexpr int kBusyTimeoutMs = 5000;
constexpr std::size_t kSampleBytes = 32;

// Several Archive objects may share a thread, and Qt SQL keys connections by name.
std::atomic<quint64> gConnectionCounter{0};

// ---- samples <-> the .nfr block payload layout --------------------------------------------

// On a little-endian host struct Sample is the record byte for byte, so a chunk is one
// memcpy; the asserts make sure a change to Sample cannot silently change the stored layout.
static_assert(sizeof(Sample) == kSampleBytes);
static_assert(offsetof(Sample, sequence) == 0 && offsetof(Sample, time_us) == 4 && offsetof(Sample, gyro_count) == 8 &&
              offsetof(Sample, encoder_count) == 12 && offsetof(Sample, flags) == 16 &&
              offsetof(Sample, reserved) == 18 && offsetof(Sample, temperature_c) == 20 &&
              offsetof(Sample, tilt_x_rad) == 24 && offsetof(Sample, tilt_y_rad) == 28);

void store32(unsigned char* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}
void store16(unsigned char* p, std::uint16_t v) {
    p[0] = static_cast<unsigned char>(v);
    p[1] = static_cast<unsigned char>(v >> 8);
}
std::uint32_t load32(const unsigned char* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}
std::uint16_t load16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }

void encodeSamples(const Sample* s, std::size_t n, unsigned char* out) {
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(out, s, n * kSampleBytes);
    } else {
        for (std::size_t i = 0; i < n; ++i, out += kSampleBytes) {
            store32(out + 0, s[i].sequence);
            store32(out + 4, s[i].time_us);
            store32(out + 8, s[i].gyro_count);
            store32(out + 12, s[i].encoder_count);
            store16(out + 16, s[i].flags);
            store16(out + 18, s[i].reserved);
            store32(out + 20, std::bit_cast<std::uint32_t>(s[i].temperature_c));
            store32(out + 24, std::bit_cast<std::uint32_t>(s[i].tilt_x_rad));
            store32(out + 28, std::bit_cast<std::uint32_t>(s[i].tilt_y_rad));
        }
    }
}

void decodeSamples(const unsigned char* in, std::size_t n, Sample* s) {
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(s, in, n * kSampleBytes);
    } else {
        for (std::size_t i = 0; i < n; ++i, in += kSampleBytes) {
            s[i].sequence = load32(in + 0);
            s[i].time_us = load32(in + 4);
            s[i].gyro_count = load32(in + 8);
            s[i].encoder_count = load32(in + 12);
            s[i].flags = load16(in + 16);
            s[i].reserved = load16(in + 18);
            s[i].temperature_c = std::bit_cast<float>(load32(in + 20));
            s[i].tilt_x_rad = std::bit_cast<float>(load32(in + 24));
            s[i].tilt_y_rad = std::bit_cast<float>(load32(in + 28));
        }
    }
}

QString hex32(std::uint32_t v) {
    return QStringLiteral("0x") + QString::number(v, 16).toUpper().rightJustified(8, QLatin1Char('0'));
}

// ---- SQL helpers ----------------------------------------------------------------------------

QString sqlMessage(const QSqlError& e) {
    // databaseText is SQLite's own message ("database disk image is malformed"); the driver
    // text ("Unable to fetch row") says little.
    const QString db = e.databaseText().trimmed();
    return db.isEmpty() ? e.driverText().trimmed() : db;
}

/// SQLite's primary result code (SQLITE_CORRUPT = 11, ...), or -1.
int sqliteCode(const QSqlError& e) {
    bool ok = false;
    const int code = e.nativeErrorCode().toInt(&ok);
    return ok ? (code & 0xff) : -1;
}

constexpr int kSqliteBusy = 5, kSqliteLocked = 6, kSqliteCorrupt = 11, kSqliteNotADb = 26;

QString exec(QSqlDatabase& db, const QString& sql) {
    QSqlQuery q(db);
    if (!q.exec(sql)) return sqlMessage(q.lastError());
    return {};
}

/// The first column of the first row of `sql`.
QString scalar(QSqlDatabase& db, const QString& sql, QVariant& out, QSqlError* error = nullptr) {
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(sql) || !q.next()) {
        if (error) *error = q.lastError();
        return q.lastError().isValid() ? sqlMessage(q.lastError()) : QStringLiteral("no result from: ") + sql;
    }
    out = q.value(0);
    return {};
}

/// BEGIN IMMEDIATE takes the write lock up front: a deferred transaction that reads first and
/// then writes can fail with SQLITE_BUSY at once, without waiting, when another connection
/// committed in between (its snapshot is stale), which the busy timeout cannot cure.
class WriteTransaction {
public:
    explicit WriteTransaction(QSqlDatabase& db) : db_(db) {
        QSqlQuery q(db_);
        active_ = q.exec(QStringLiteral("BEGIN IMMEDIATE"));
        if (!active_) error_ = sqlMessage(q.lastError());
    }
    ~WriteTransaction() {
        if (active_) exec(db_, QStringLiteral("ROLLBACK"));
    }
    WriteTransaction(const WriteTransaction&) = delete;
    WriteTransaction& operator=(const WriteTransaction&) = delete;
    bool ok() const { return active_; }
    const QString& error() const { return error_; }
    QString commit() {
        if (QString e = exec(db_, QStringLiteral("COMMIT")); !e.isEmpty()) return e;
        active_ = false;
        return {};
    }

private:
    QSqlDatabase& db_;
    bool active_ = false;
    QString error_;
};

// ---- timestamps and JSON columns -------------------------------------------------------------

// One fixed format, so that the text sorts in time order (listSessions orders by it).
QString toDbTime(const QDateTime& t) { return t.toUTC().toString(Qt::ISODateWithMs); }
QDateTime fromDbTime(const QVariant& v) {
    if (v.isNull()) return {};
    QDateTime t = QDateTime::fromString(v.toString(), Qt::ISODateWithMs);
    return t.isValid() ? t.toUTC() : QDateTime();
}
QDateTime nowUtc() { return QDateTime::currentDateTimeUtc(); }

// Qt binds a null QString as SQL NULL, which the NOT NULL text columns refuse; a
// default-constructed QString in a record means "empty".
QString text(const QString& s) { return s.isNull() ? QStringLiteral("") : s; }

QString jsonText(const QJsonObject& o) { return QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)); }

// Missing keys take the default: a row written by an older program simply lacks them.
QJsonObject parseObject(const QString& text) {
    const QJsonDocument d = QJsonDocument::fromJson(text.toUtf8());
    return d.isObject() ? d.object() : QJsonObject();
}

QString planToJson(const session::AcquisitionPlan& p) {
    return jsonText(QJsonObject{{QStringLiteral("duration_s"), p.duration_s},
                                {QStringLiteral("sigma_target_rad"), p.sigmaTarget_rad},
                                {QStringLiteral("table_rate_rad_s"), p.tableRate_rad_s},
                                {QStringLiteral("direction"), p.direction},
                                {QStringLiteral("reversal"), p.reversal},
                                {QStringLiteral("whole_turns"), p.wholeTurns},
                                {QStringLiteral("compensation"), p.compensation}});
}

session::AcquisitionPlan planFromJson(const QString& text) {
    const QJsonObject o = parseObject(text);
    session::AcquisitionPlan p;
    p.duration_s = o.value(QLatin1String("duration_s")).toDouble(p.duration_s);
    p.sigmaTarget_rad = o.value(QLatin1String("sigma_target_rad")).toDouble(p.sigmaTarget_rad);
    p.tableRate_rad_s = o.value(QLatin1String("table_rate_rad_s")).toDouble(p.tableRate_rad_s);
    p.direction = o.value(QLatin1String("direction")).toInt(p.direction);
    p.reversal = o.value(QLatin1String("reversal")).toBool(p.reversal);
    p.wholeTurns = o.value(QLatin1String("whole_turns")).toBool(p.wholeTurns);
    p.compensation = o.value(QLatin1String("compensation")).toBool(p.compensation);
    return p;
}

// The keys of the .nfr header's "instrument" object (docs/recording-format.md).
QString instrumentToJson(const Instrument& in) {
    return jsonText(QJsonObject{{QStringLiteral("tilt_rad"), in.tilt_rad},
                                {QStringLiteral("scale_factor_rad_per_pulse"), in.scale_factor_rad},
                                {QStringLiteral("sample_rate_hz"), in.sample_rate_hz},
                                {QStringLiteral("counts_per_turn"), qint64{in.counts_per_turn}},
                                {QStringLiteral("table_rate_rad_s"), in.table_rate_rad_s},
                                {QStringLiteral("arw_rad_sqrt_s"), in.arw_rad_sqrt_s}});
}

Instrument instrumentFromJson(const QString& text) {
    const QJsonObject o = parseObject(text);
    Instrument in;
    in.tilt_rad = o.value(QLatin1String("tilt_rad")).toDouble(in.tilt_rad);
    in.scale_factor_rad = o.value(QLatin1String("scale_factor_rad_per_pulse")).toDouble(in.scale_factor_rad);
    in.sample_rate_hz = o.value(QLatin1String("sample_rate_hz")).toDouble(in.sample_rate_hz);
    in.counts_per_turn = o.value(QLatin1String("counts_per_turn")).toInteger(in.counts_per_turn);
    in.table_rate_rad_s = o.value(QLatin1String("table_rate_rad_s")).toDouble(in.table_rate_rad_s);
    in.arw_rad_sqrt_s = o.value(QLatin1String("arw_rad_sqrt_s")).toDouble(in.arw_rad_sqrt_s);
    return in;
}

QVariant optionalReal(const std::optional<double>& v) {
    return v ? QVariant(*v) : QVariant(QMetaType::fromType<double>());
}
std::optional<double> realOrNull(const QVariant& v) {
    if (v.isNull()) return std::nullopt;
    return v.toDouble();
}

// ---- who is writing a session ------------------------------------------------------------------

// A Running session records the process writing it. A pid alone is not enough (pids are
// reused, and a reused pid would keep a dead session Running for ever), so on Linux the
// owner also carries the boot id and the process start time.
struct Owner {
    QString host;
    qint64 pid = 0;
    QString token;
};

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

// ---- the schema ---------------------------------------------------------------------------------

// Written once when the file is created, before any migration: identifies the file as an
// archive whatever its schema version.
const QStringList kBootstrap = {
    QStringLiteral("PRAGMA application_id = %1").arg(Archive::kApplicationId),
    QStringLiteral("CREATE TABLE nf_meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL)"),
};

const QStringList kSchemaV1 = {
    QStringLiteral(R"(CREATE TABLE sessions (
        id INTEGER PRIMARY KEY,
        uuid TEXT NOT NULL UNIQUE,
        created_utc TEXT NOT NULL,
        finished_utc TEXT,
        state TEXT NOT NULL CHECK (state IN ('Running', 'Done', 'Failed', 'Aborted', 'Interrupted')),
        failure_reason TEXT NOT NULL DEFAULT '',
        source TEXT NOT NULL DEFAULT '',
        site_name TEXT NOT NULL,
        latitude_rad REAL NOT NULL,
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
        owner_pid INTEGER,
        owner_token TEXT))"),
    QStringLiteral("CREATE INDEX sessions_by_time ON sessions (created_utc)"),
    QStringLiteral(R"(CREATE TABLE results (
        id INTEGER PRIMARY KEY,
        session_id INTEGER NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
        created_utc TEXT NOT NULL,
        label TEXT NOT NULL,
        options_json TEXT NOT NULL,
        compensated INTEGER NOT NULL CHECK (compensated IN (0, 1)),
        azimuth_rad REAL NOT NULL,
        sigma_rad REAL NOT NULL,
        earth_rate_ratio REAL NOT NULL,
        residual_rms_rad REAL NOT NULL,
        samples INTEGER NOT NULL,
        turns REAL NOT NULL,
        dropped_samples INTEGER NOT NULL,
        rate_stability REAL NOT NULL,
        tilt_rad REAL NOT NULL,
        uncompensated_azimuth_rad REAL,
        uncompensated_sigma_rad REAL))"),
    QStringLiteral("CREATE INDEX results_by_session ON results (session_id, id)"),
    QStringLiteral(R"(CREATE TABLE chunks (
        id INTEGER PRIMARY KEY,
        session_id INTEGER NOT NULL REFERENCES sessions (id) ON DELETE CASCADE,
        chunk_index INTEGER NOT NULL CHECK (chunk_index >= 0),
        first_sample INTEGER NOT NULL CHECK (first_sample >= 0),
        sample_count INTEGER NOT NULL CHECK (sample_count BETWEEN 1 AND 4096),
        crc32 INTEGER NOT NULL CHECK (crc32 BETWEEN 0 AND 4294967295),
        payload BLOB NOT NULL CHECK (typeof(payload) = 'blob' AND length(payload) = 32 * sample_count),
        UNIQUE (session_id, chunk_index)))"),
    // The database itself keeps the promises, whoever writes to it.
    QStringLiteral(R"(CREATE TRIGGER results_never_overwritten BEFORE UPDATE ON results
        BEGIN SELECT RAISE(ABORT, 'results are never overwritten: add a new result'); END)"),
    QStringLiteral(R"(CREATE TRIGGER chunks_never_modified BEFORE UPDATE ON chunks
        BEGIN SELECT RAISE(ABORT, 'recorded samples are never modified'); END)"),
    QStringLiteral(R"(CREATE TRIGGER chunks_only_while_running BEFORE INSERT ON chunks
        WHEN (SELECT state FROM sessions WHERE id = NEW.session_id) IS NOT 'Running'
        BEGIN SELECT RAISE(ABORT, 'samples can only be added to a Running session'); END)"),
    QStringLiteral(R"(CREATE TRIGGER sessions_final_state BEFORE UPDATE OF state ON sessions
        WHEN OLD.state <> 'Running' AND NEW.state <> OLD.state
        BEGIN SELECT RAISE(ABORT, 'a finished session keeps its state'); END)"),
};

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

// ---- the raw file, before SQLite sees it --------------------------------------------------------

QString notSqlite(const QString& path, const QString& detail = {}) {
    return QStringLiteral("not an archive: %1 is not an SQLite database%2")
        .arg(path, detail.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(detail));
}
QString corrupt(const QString& path, const QString& detail) {
    return QStringLiteral("corrupt archive: %1: %2").arg(path, detail);
}
QString foreign(const QString& path, const QString& detail) {
    return QStringLiteral("not an archive: %1 belongs to another application (%2)").arg(path, detail);
}

// SQLite would treat an empty file as a new database and write a schema into it, and reads a
// damaged header only lazily; checking the 100-byte header ourselves refuses those files
// before any connection exists (https://www.sqlite.org/fileformat.html, section 1.3).
QString checkFileHeader(const QString& path) {
    const QFileInfo info(path);
    if (info.isDir()) return QStringLiteral("not an archive: %1 is a directory").arg(path);
    if (!info.isFile()) return QStringLiteral("not an archive: %1 is not a regular file").arg(path);
    const qint64 size = info.size();
    if (size == 0) return notSqlite(path, QStringLiteral("the file is empty"));
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return QStringLiteral("cannot read %1: %2").arg(path, f.errorString());
    const QByteArray h = f.read(100);
    static constexpr char kMagic[16] = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f',
                                        'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};
    if (h.size() < 16 || std::memcmp(h.constData(), kMagic, 16) != 0) return notSqlite(path);
    if (h.size() < 100) return corrupt(path, QStringLiteral("the file ends inside the SQLite header"));
    const auto u8 = [&](int i) { return static_cast<unsigned>(static_cast<unsigned char>(h[i])); };
    const auto be16 = [&](int i) { return u8(i) << 8 | u8(i + 1); };
    const auto be32 = [&](int i) { return u8(i) << 24 | u8(i + 1) << 16 | u8(i + 2) << 8 | u8(i + 3); };
    const unsigned raw = be16(16);
    const unsigned page = raw == 1 ? 65536u : raw;
    if (page < 512 || !std::has_single_bit(page))
        return corrupt(path, QStringLiteral("damaged SQLite header (page size field %1)").arg(raw));
    if (u8(18) < 1 || u8(18) > 2 || u8(19) < 1 || u8(19) > 2)
        return corrupt(path,
                       QStringLiteral("damaged SQLite header (file format versions %1/%2)").arg(u8(18)).arg(u8(19)));
    if (u8(21) != 64 || u8(22) != 32 || u8(23) != 32)
        return corrupt(
            path,
            QStringLiteral("damaged SQLite header (payload fractions %1/%2/%3)").arg(u8(21)).arg(u8(22)).arg(u8(23)));
    if (be32(44) > 4) return corrupt(path, QStringLiteral("damaged SQLite header (schema format %1)").arg(be32(44)));
    if (be32(56) > 3) return corrupt(path, QStringLiteral("damaged SQLite header (text encoding %1)").arg(be32(56)));
    if (size % page != 0)
        return corrupt(
            path,
            QStringLiteral("the file size %1 is not a multiple of the page size %2 (truncated?)").arg(size).arg(page));
    return {};
}

/// A query error while checking a file, as the refusal the user sees.
QString readFailure(const QString& path, const QSqlError& e) {
    const int code = sqliteCode(e);
    if (code == kSqliteCorrupt || code == kSqliteNotADb) return corrupt(path, sqlMessage(e));
    if (code == kSqliteBusy || code == kSqliteLocked)
        return QStringLiteral("archive %1 is locked by another program: %2").arg(path, sqlMessage(e));
    return QStringLiteral("cannot read archive %1: %2").arg(path, sqlMessage(e));
}

/// Runs `body` on a connection of its own that is removed again afterwards (Qt requires every
/// QSqlDatabase handle of a connection to be gone before removeDatabase()).
template <class Body>
QString withConnection(const QString& name, const QString& path, const QString& options, Body body) {
    QString result;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(kDriver, name);
        db.setDatabaseName(path);
        db.setConnectOptions(options);
        if (!db.open())
            result = QStringLiteral("cannot open %1: %2").arg(path, sqlMessage(db.lastError()));
        else
            result = body(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return result;
}

QString connectOptions(bool readOnly) {
    QString o = QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(kBusyTimeoutMs);
    if (readOnly) o += QStringLiteral(";QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI");
    return o;
}

/// How the checks open `path` without leaving a trace. Even a read-only connection to a WAL
/// database creates the -wal and -shm files beside it (and leaves them), so a file without a
/// -wal is opened "immutable": no side files, no locks, the main file only, which then holds
/// all of the database. A file with a -wal is in use or was left by a crash; its committed
/// transactions live in the -wal, so it is read through it like any reader would. (A writer
/// that opens the file during an "immutable" check can make it misread pages: a refusal is
/// therefore checked again when a -wal has appeared meanwhile; see Archive::inspect.)
QString inspectionName(const QString& path) {
    QString uri = QUrl::fromLocalFile(QFileInfo(path).absoluteFilePath()).toString(QUrl::FullyEncoded);
    uri += QStringLiteral("?mode=ro");
    if (!QFileInfo::exists(path + QStringLiteral("-wal"))) uri += QStringLiteral("&immutable=1");
    return uri;
}

/// How a read-only archive (list, show, export) is opened: "immutable" only when nobody can be
/// writing it (no -wal, and not writable: a read-only file or directory, which could not get
/// its side files anyway); otherwise as an ordinary reader with locks, which sees concurrent
/// writers' commits consistently.
QString readerName(const QString& path) {
    QString uri = QUrl::fromLocalFile(QFileInfo(path).absoluteFilePath()).toString(QUrl::FullyEncoded);
    uri += QStringLiteral("?mode=ro");
    if (!QFileInfo::exists(path + QStringLiteral("-wal")) && !QFileInfo(path).isWritable())
        uri += QStringLiteral("&immutable=1");
    return uri;
}

/// Another connection has the archive open (its -wal exists while anyone uses it).
bool inUse(const QString& path) { return QFileInfo::exists(path + QStringLiteral("-wal")); }

}  // namespace

// ---- construction ---------------------------------------------------------------------------

Migration sqlMigration(int version, const QString& description, const QStringList& statements) {
    Migration m;
    m.version = version;
    m.description = description;
    m.apply = [statements](QSqlDatabase& db) -> QString {
        for (const QString& sql : statements)
            if (QString e = exec(db, sql); !e.isEmpty())
                return e + QStringLiteral(" (in: ") + sql.simplified().left(80) + QStringLiteral(")");
        return {};
    };
    return m;
}

const std::vector<Migration>& Archive::schemaMigrations() {
    static const std::vector<Migration> steps = {
        sqlMigration(1, QStringLiteral("sessions, results and raw recording chunks"), kSchemaV1),
    };
    return steps;
}

int Archive::schemaVersion() { return schemaMigrations().back().version; }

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

QString Archive::open(const QString& path, const OpenOptions& options) {
    close();
    if (!QCoreApplication::instance())
        return fail(QStringLiteral("the archive needs a QCoreApplication (the SQLite driver is a Qt plugin)"));
    if (!QSqlDatabase::isDriverAvailable(kDriver))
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
        QSqlDatabase db = QSqlDatabase::addDatabase(kDriver, connection_);
        db.setDatabaseName(readerName(path));
        db.setConnectOptions(connectOptions(true));
        if (!db.open()) error = QStringLiteral("cannot open %1: %2").arg(path, sqlMessage(db.lastError()));
        QVariant version;
        if (error.isEmpty()) error = scalar(db, QStringLiteral("PRAGMA user_version"), version);
        if (error.isEmpty() && version.toInt() != migrations_.back().version)
            error = QStringLiteral("archive %1 has schema version %2, older than this program's %3: store a session in it "
                                   "once to upgrade it (reading does not change it)")
                        .arg(path)
                        .arg(version.toInt())
                        .arg(migrations_.back().version);
        if (!error.isEmpty()) db.close();
    } else {
        QSqlDatabase db = QSqlDatabase::addDatabase(kDriver, connection_);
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
        if (error.isEmpty()) {
            insertChunk_ = std::make_unique<QSqlQuery>(db);
            if (!insertChunk_->prepare(QStringLiteral(
                    "INSERT INTO chunks (session_id, chunk_index, first_sample, sample_count, crc32, payload) "
                    "VALUES (?, ?, ?, ?, ?, ?)")))
                error = sqlMessage(insertChunk_->lastError());
        }
        if (!error.isEmpty()) {
            insertChunk_.reset();
            db.close();
        }
    }
    if (!error.isEmpty()) {
        QSqlDatabase::removeDatabase(connection_);
        return fail(error);
    }
    path_ = path;
    open_ = true;
    return succeed();
}

QString Archive::createNew(const QString& path) {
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
                for (const QString& sql : kBootstrap)
                    if (QString e = exec(db, sql); !e.isEmpty()) return e;
                QSqlQuery q(db);
                q.prepare(QStringLiteral("INSERT INTO nf_meta (key, value) VALUES (?, ?)"));
                const std::pair<QString, QString> rows[] = {
                    {QStringLiteral("application"), kApplicationName},
                    {QStringLiteral("created_utc"), toDbTime(nowUtc())},
                    {QStringLiteral("created_by"), QCoreApplication::applicationName()},
                };
                for (const auto& [key, value] : rows) {
                    q.addBindValue(key);
                    q.addBindValue(value);
                    if (!q.exec()) return sqlMessage(q.lastError());
                }
                q.finish();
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

QString Archive::inspect(const QString& path, const OpenOptions& options) {
    if (QString e = checkFileHeader(path); !e.isEmpty()) return e;
    const bool usedBefore = inUse(path);
    QString verdict = inspectOnce(path, options);
    // A writer opened the file while it was read as "immutable": what looked malformed may
    // have been pages being checkpointed. Read it again, now through its -wal.
    if (!verdict.isEmpty() && !usedBefore && inUse(path)) verdict = inspectOnce(path, options);
    return verdict;
}

QString Archive::inspectOnce(const QString& path, const OpenOptions& options) {
    const int known = migrations_.back().version;
    return withConnection(
        connection_ + QStringLiteral("-inspect"), inspectionName(path), connectOptions(true),
        [&](QSqlDatabase& db) -> QString {
            // One read transaction: every check sees the same snapshot, whatever writers do.
            if (!db.transaction()) return readFailure(path, db.lastError());
            const QString verdict = inspectSnapshot(db, path, options, known);
            db.rollback();
            return verdict;
        });
}

QString Archive::inspectSnapshot(QSqlDatabase& db, const QString& path, const OpenOptions& options, int known) {
    QVariant v;
    QSqlError err;
    if (!scalar(db, QStringLiteral("PRAGMA application_id"), v, &err).isEmpty()) return readFailure(path, err);
    const qint64 appId = v.toLongLong();
    if (appId != kApplicationId)
        return foreign(path, QStringLiteral("its SQLite application id is %1, an archive's is %2")
                                 .arg(hex32(static_cast<std::uint32_t>(appId)), hex32(kApplicationId)));
    if (!scalar(db,
                QStringLiteral("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'nf_meta'"),
                v, &err)
             .isEmpty())
        return readFailure(path, err);
    if (v.toInt() != 1) return foreign(path, QStringLiteral("it has no northfinder meta table"));
    if (!scalar(db, QStringLiteral("SELECT value FROM nf_meta WHERE key = 'application'"), v, &err).isEmpty()) {
        if (err.isValid()) return readFailure(path, err);
        return foreign(path, QStringLiteral("its meta table names no application"));
    }
    if (v.toString() != kApplicationName)
        return foreign(path, QStringLiteral("its meta table names the application \"%1\"").arg(v.toString()));
    if (!scalar(db, QStringLiteral("PRAGMA user_version"), v, &err).isEmpty()) return readFailure(path, err);
    const int version = v.toInt();
    if (version > known)
        return QStringLiteral(
                   "archive %1 has schema version %2, but this program knows versions up to %3: it "
                   "was written by a newer northfinder and is not opened (nothing was changed)")
            .arg(path)
            .arg(version)
            .arg(known);
    if (version < 1) return corrupt(path, QStringLiteral("no schema (version %1)").arg(version));
    // A writer's own SQLite keeps a live archive consistent; a structural check racing
    // it is what gave false "integrity check failed: invalid page number" refusals.
    if (inUse(path)) return {};

    QSqlQuery q(db);
    q.setForwardOnly(true);
    const QString check = options.check == OpenOptions::Check::Full
                              ? QStringLiteral("PRAGMA integrity_check(5)")
                              : QStringLiteral("PRAGMA quick_check(5)");
    if (!q.exec(check)) return readFailure(path, q.lastError());
    QStringList rows;
    while (q.next()) rows << q.value(0).toString();
    if (q.lastError().isValid()) return readFailure(path, q.lastError());
    if (rows == QStringList{QStringLiteral("ok")}) return {};
    // The first problem comes prefixed with a "*** in database main ***" line, which
    // says nothing to the reader.
    QStringList problems;
    for (const QString& row : rows)
        for (const QString& line : row.split(QLatin1Char('\n'), Qt::SkipEmptyParts))
            if (!line.startsWith(QLatin1String("*** in database"))) problems << line;
    if (problems.isEmpty()) problems = rows.isEmpty() ? QStringList{QStringLiteral("no answer")} : rows;
    return corrupt(path, QStringLiteral("the SQLite integrity check failed: %1")
                             .arg(problems.mid(0, 3).join(QLatin1String("; "))));
}

QString Archive::migrate(QSqlDatabase& db, const QString& path) {
    const int known = migrations_.back().version;
    for (;;) {
        QVariant v;
        if (QString e = scalar(db, QStringLiteral("PRAGMA user_version"), v); !e.isEmpty()) return e;
        if (v.toInt() == known) return {};
        WriteTransaction tx(db);
        if (!tx.ok()) return QStringLiteral("cannot migrate %1: %2").arg(path, tx.error());
        // Read again under the write lock: another process may have migrated meanwhile.
        if (QString e = scalar(db, QStringLiteral("PRAGMA user_version"), v); !e.isEmpty()) return e;
        const int version = v.toInt();
        if (version == known) return tx.commit();
        if (version > known || version < 0)
            return QStringLiteral("archive %1 has schema version %2, but this program knows versions up to %3")
                .arg(path)
                .arg(version)
                .arg(known);
        const Migration& step = migrations_[static_cast<std::size_t>(version)];
        QString e = step.apply(db);
        if (e.isEmpty()) {
            QSqlQuery fk(db);
            if (!fk.exec(QStringLiteral("PRAGMA foreign_key_check")))
                e = sqlMessage(fk.lastError());
            else if (fk.next())
                e = QStringLiteral("the step leaves rows of table %1 without their parent").arg(fk.value(0).toString());
        }
        if (e.isEmpty()) e = exec(db, QStringLiteral("PRAGMA user_version = %1").arg(step.version));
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

void Archive::close() {
    if (!open_) return;
    flushTimer_.stop();
    const QString flushError = flush();
    // Nobody can finish these any more; left Running they would only be recovered when a
    // later process opens the archive.
    std::vector<qint64> orphans;
    for (const auto& [id, rec] : recordings_) orphans.push_back(id);
    std::sort(orphans.begin(), orphans.end());
    for (qint64 id : orphans)
        finishSession(id, SessionState::Interrupted,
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
    const session::AcquisitionPlan& p = s.plan;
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
    q.addBindValue(instrumentToJson(s.instrument));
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
    s.instrument = instrumentFromJson(q.value(c++).toString());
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
    QList<SessionSummary> list;
    if (!open_) {
        fail(QStringLiteral("no archive is open"));
        return list;
    }
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral(
            "SELECT s.id, s.uuid, s.created_utc, s.site_name, s.station_id, s.state, "
            "(SELECT COALESCE(SUM(sample_count), 0) FROM chunks WHERE session_id = s.id), "
            "(SELECT COUNT(*) FROM results WHERE session_id = s.id), "
            "r.azimuth_rad, r.sigma_rad, r.compensated, s.notes "
            "FROM sessions s LEFT JOIN results r ON r.id = (SELECT MAX(id) FROM results WHERE session_id = s.id) "
            "ORDER BY s.created_utc DESC, s.id DESC"))) {
        fail(QStringLiteral("cannot list the sessions: %1").arg(sqlMessage(q.lastError())));
        return list;
    }
    while (q.next()) {
        SessionSummary s;
        s.id = q.value(0).toLongLong();
        s.uuid = q.value(1).toString();
        s.createdUtc = fromDbTime(q.value(2));
        s.siteName = q.value(3).toString();
        s.stationId = q.value(4).toString();
        s.state = stateFromName(q.value(5).toString()).value_or(SessionState::Interrupted);
        s.sampleCount = q.value(6).toLongLong();
        s.resultCount = q.value(7).toLongLong();
        s.azimuth_rad = realOrNull(q.value(8));
        s.sigma_rad = realOrNull(q.value(9));
        s.compensated = q.value(10).toInt() != 0;
        s.notes = q.value(11).toString();
        if (auto it = recordings_.find(s.id); it != recordings_.end())
            s.sampleCount += static_cast<qint64>(it->second.pending.size());
        list.push_back(s);
    }
    if (q.lastError().isValid()) {
        fail(QStringLiteral("cannot list the sessions: %1").arg(sqlMessage(q.lastError())));
        return QList<SessionSummary>{};
    }
    succeed();
    return list;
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
            if (ownerAlive(q.value(1).toString(), q.value(2).toLongLong(), q.value(3).toString())) continue;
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
    q.prepare(QStringLiteral(
        "INSERT INTO results (session_id, created_utc, label, options_json, compensated, azimuth_rad, sigma_rad, "
        "earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, rate_stability, tilt_rad, "
        "uncompensated_azimuth_rad, uncompensated_sigma_rad) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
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
    q.prepare(QStringLiteral(
        "SELECT id, session_id, created_utc, label, options_json, compensated, azimuth_rad, sigma_rad, "
        "earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, rate_stability, tilt_rad, "
        "uncompensated_azimuth_rad, uncompensated_sigma_rad FROM results WHERE session_id = ? ORDER BY id"));
    q.addBindValue(id);
    if (!q.exec()) {
        fail(QStringLiteral("session %1: %2").arg(id).arg(sqlMessage(q.lastError())));
        return list;
    }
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
    encodeSamples(samples, count, raw);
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

QString Archive::forEachChunk(qint64 id, const std::function<QString(std::span<const Sample>)>& sink) {
    QSqlDatabase db = QSqlDatabase::database(connection_, false);
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral(
        "SELECT chunk_index, first_sample, sample_count, crc32, payload FROM chunks WHERE session_id = ? "
        "ORDER BY chunk_index"));
    q.addBindValue(id);
    if (!q.exec())
        return QStringLiteral("session %1: cannot read the samples: %2").arg(id).arg(sqlMessage(q.lastError()));
    std::vector<Sample> block;
    qint64 expectIndex = 0, expectFirst = 0;
    while (q.next()) {
        const qint64 index = q.value(0).toLongLong();
        const qint64 first = q.value(1).toLongLong();
        const qint64 count = q.value(2).toLongLong();
        const auto stored = static_cast<std::uint32_t>(q.value(3).toLongLong());
        const QByteArray payload = q.value(4).toByteArray();
        const auto where = [&] {
            return QStringLiteral("session %1: chunk %2 (samples %3..%4)")
                .arg(id)
                .arg(index)
                .arg(first)
                .arg(first + count - 1);
        };
        if (index != expectIndex) return QStringLiteral("session %1: chunk %2 is missing").arg(id).arg(expectIndex);
        if (first != expectFirst)
            return where() + QStringLiteral(": first sample index %1, expected %2").arg(first).arg(expectFirst);
        if (count < 1 || count > kChunkSamples || payload.size() != count * static_cast<qint64>(kSampleBytes))
            return where() + QStringLiteral(": %1 payload bytes for %2 samples").arg(payload.size()).arg(count);
        const auto* raw = reinterpret_cast<const unsigned char*>(payload.constData());
        const std::uint32_t computed = crc32(raw, static_cast<std::size_t>(payload.size()));
        if (computed != stored)
            return where() + QStringLiteral(": payload checksum mismatch (stored %1, computed %2)")
                                 .arg(hex32(stored), hex32(computed));
        block.resize(static_cast<std::size_t>(count));
        decodeSamples(raw, block.size(), block.data());
        if (QString e = sink(block); !e.isEmpty()) return e;
        ++expectIndex;
        expectFirst += count;
    }
    if (q.lastError().isValid())
        return QStringLiteral("session %1: cannot read the samples: %2").arg(id).arg(sqlMessage(q.lastError()));
    return {};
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
