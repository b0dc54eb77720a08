#include "app/archive/file_inspection.h"

#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStringList>
#include <QUrl>
#include <QVariant>

#include <bit>
#include <cstring>

#include "app/archive/archive.h"
#include "app/archive/schema.h"
#include "app/archive/sql_helpers.h"

namespace nf::archive {
namespace {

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

/// Another connection has the archive open (its -wal exists while anyone uses it).
bool inUse(const QString& path) { return QFileInfo::exists(path + QStringLiteral("-wal")); }

}  // namespace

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
    return withConnection(connection_ + QStringLiteral("-inspect"), inspectionName(path), connectOptions(true),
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
    if (!scalar(db, QStringLiteral("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'nf_meta'"), v,
                &err)
             .isEmpty())
        return readFailure(path, err);
    if (v.toInt() != 1) return foreign(path, QStringLiteral("it has no northfinder meta table"));
    if (!scalar(db, QStringLiteral("SELECT value FROM nf_meta WHERE key = 'application'"), v, &err).isEmpty()) {
        if (err.isValid()) return readFailure(path, err);
        return foreign(path, QStringLiteral("its meta table names no application"));
    }
    if (v.toString() != kArchiveApplicationName)
        return foreign(path, QStringLiteral("its meta table names the application \"%1\"").arg(v.toString()));
    if (!scalar(db, QStringLiteral("PRAGMA user_version"), v, &err).isEmpty()) return readFailure(path, err);
    const int version = v.toInt();
    if (version > known) return newerSchemaMessage(path, version, known);
    if (version < 1) return corrupt(path, QStringLiteral("no schema (version %1)").arg(version));
    // A writer's own SQLite keeps a live archive consistent; a structural check racing
    // it is what gave false "integrity check failed: invalid page number" refusals.
    if (inUse(path)) return {};

    QSqlQuery q(db);
    q.setForwardOnly(true);
    const QString check = options.check == OpenOptions::Check::Full ? QStringLiteral("PRAGMA integrity_check(5)")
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
    return corrupt(
        path,
        QStringLiteral("the SQLite integrity check failed: %1").arg(problems.mid(0, 3).join(QLatin1String("; "))));
}

}  // namespace nf::archive
