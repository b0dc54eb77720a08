// The two SQL dialects of the archive, SQLite (a laptop's file) and PostgreSQL (the office
// archive), in one place: the schema is written once in a portable form that this file turns
// into each dialect's statements, and what the dialects do differently (the schema version,
// the write lock, triggers, column types) is answered here and nowhere else.
#pragma once

#include <QSqlDatabase>
#include <QString>
#include <QStringList>

namespace nf::archive {

enum class Dialect { Sqlite, Postgres };

inline const QString kPostgresDriver = QStringLiteral("QPSQL");

Dialect dialectOf(const QSqlDatabase& db);

/// The statements of one portable statement in `d`. The portable form is SQLite's with these
/// tokens: {id} (the integer primary key), {int} (a 64-bit integer), {real} (a double),
/// {blob}, {is-blob:COLUMN} (SQLite's storage-class check), {is-not} (NULL-safe "<>"), and
/// triggers written as
///   CREATE TRIGGER name BEFORE UPDATE [OF column] ON table [WHEN condition] {raise:message}
///   CREATE TRIGGER name AFTER INSERT ON table {do:statement}   (NEW is the row)
/// which become SQLite's trigger or PostgreSQL's function and trigger, and
///   DROP TRIGGER name ON table
/// which drops either (PostgreSQL's function with its trigger, so that it can be made again).
QStringList dialectStatements(const QString& portable, Dialect d);

/// The statement that begins a write transaction (SQLite takes its write lock up front).
QString beginWriteStatement(Dialect d);

/// The schema version: SQLite's user_version, PostgreSQL's nf_meta row "schema_version"
/// (0 when the database has no archive yet).
[[nodiscard]] QString readSchemaVersion(QSqlDatabase& db, int& version);
[[nodiscard]] QString writeSchemaVersion(QSqlDatabase& db, int version);

/// Inside a write transaction: waits until no other connection migrates (PostgreSQL takes a
/// transaction-scoped advisory lock; SQLite's BEGIN IMMEDIATE already holds the database).
[[nodiscard]] QString lockForMigration(QSqlDatabase& db);

/// Whether the database has table `name` (a version-1 file read as it is has no jobs table).
[[nodiscard]] QString tableExists(QSqlDatabase& db, const QString& name, bool& exists);
/// Whether table `table` has column `column` (an older archive read as it is may lack one).
[[nodiscard]] QString columnExists(QSqlDatabase& db, const QString& table, const QString& column, bool& exists);

/// The operator of a case-insensitive LIKE: SQLite's LIKE ignores the case of ASCII letters
/// already (and lower() would add a third of a filter's time); PostgreSQL's LIKE does not, its
/// ILIKE ignores the case of every letter of its locale.
QString caseInsensitiveLike(Dialect d);

/// " FOR UPDATE" where the dialect locks rows read in a transaction (PostgreSQL), "" in SQLite
/// (whose write transaction holds the whole file).
QString forUpdate(Dialect d);

}  // namespace nf::archive
