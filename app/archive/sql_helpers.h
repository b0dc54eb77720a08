// The archive's small SQL helpers over Qt SQL: messages, statements, scalar queries, the write
// transaction and a connection of its own.
#pragma once

#include <QSqlDatabase>
#include <QSqlError>
#include <QString>
#include <QVariant>

#include <cstdint>

namespace nf::archive {

inline const QString kSqlDriver = QStringLiteral("QSQLITE");

/// SQLite's own message of an error (the driver's when SQLite gave none).
QString sqlMessage(const QSqlError& e);
/// SQLite's primary result code (SQLITE_CORRUPT = 11, ...), or -1.
int sqliteCode(const QSqlError& e);
constexpr int kSqliteBusy = 5, kSqliteLocked = 6, kSqliteCorrupt = 11, kSqliteNotADb = 26;

/// Runs one statement: "" or the error.
[[nodiscard]] QString exec(QSqlDatabase& db, const QString& sql);
/// The first column of the first row of `sql` into `out`: "" or the error (also in *error).
[[nodiscard]] QString scalar(QSqlDatabase& db, const QString& sql, QVariant& out, QSqlError* error = nullptr);

/// How the archive's messages show a 32-bit value (application id, CRC): 0x4E464152.
QString hex32(std::uint32_t v);

/// A write transaction (dialect.h: PostgreSQL's plain BEGIN; SQLite's BEGIN IMMEDIATE).
/// BEGIN IMMEDIATE takes the write lock up front: a deferred transaction that reads first and
/// then writes can fail with SQLITE_BUSY at once, without waiting, when another connection
/// committed in between (its snapshot is stale), which the busy timeout cannot cure.
class WriteTransaction {
public:
    explicit WriteTransaction(QSqlDatabase& db);
    ~WriteTransaction();  ///< rolls back unless committed
    WriteTransaction(const WriteTransaction&) = delete;
    WriteTransaction& operator=(const WriteTransaction&) = delete;
    bool ok() const { return active_; }
    const QString& error() const { return error_; }
    [[nodiscard]] QString commit();

private:
    QSqlDatabase& db_;
    bool active_ = false;
    QString error_;
};

/// The connect options of every archive connection (busy timeout; read-only by URI).
QString connectOptions(bool readOnly);

/// Runs `body` on a connection of its own that is removed again afterwards (Qt requires every
/// QSqlDatabase handle of a connection to be gone before removeDatabase()).
template <class Body>
[[nodiscard]] QString withConnection(const QString& name, const QString& path, const QString& options, Body body) {
    QString result;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(kSqlDriver, name);
        db.setDatabaseName(path);
        db.setConnectOptions(options);
        if (!db.open()) result = QStringLiteral("cannot open %1: %2").arg(path, sqlMessage(db.lastError()));
        else result = body(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return result;
}

}  // namespace nf::archive
