// Archive::open() for the office archive: a PostgreSQL database reached through QPSQL. The
// schema and every other member are the ones of the file archive (dialect.h answers what the
// two databases do differently); what differs is finding out whether the database is an
// archive, since a server database has no file header to read first.
#include <QCoreApplication>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStringList>
#include <QVariant>

#include "app/archive/archive.h"
#include "app/archive/dialect.h"
#include "app/archive/logging.h"
#include "app/archive/office_uri.h"
#include "app/archive/schema.h"
#include "app/archive/sql_helpers.h"

namespace nf::archive {
namespace {

// A server that does not answer ends the attempt after this long instead of libpq's unbounded wait.
constexpr int kConnectTimeoutS = 10;

QString connectFailure(const QString& where, const QString& why) {
    QString hint;
    if (why.contains(QLatin1String("password"), Qt::CaseInsensitive))
        hint = QStringLiteral(" (the password comes from ~/.pgpass or the file PGPASSFILE names)");
    // libpq's message has several lines ("...failed for user \"x\"\npassword retrieved from file ..."):
    // one line of the program's own, joined by "; ".
    QStringList lines = why.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    for (QString& l : lines) l = l.simplified();
    return QStringLiteral("cannot connect to the office archive %1: %2%3")
        .arg(where, lines.join(QLatin1String("; ")), hint);
}

}  // namespace

QString Archive::openOffice(const QString& uri, const OpenOptions& options) {
    qCDebug(lcArchive).noquote() << "opening the office archive" << uri
                                 << (options.readOnly ? "read-only" : "read-write");
    if (!QCoreApplication::instance())
        return fail(QStringLiteral("the archive needs a QCoreApplication (the PostgreSQL driver is a Qt plugin)"));
    OfficeConnection c;
    if (QString e = parseOfficeUri(uri, c); !e.isEmpty()) return fail(e);
    if (!QSqlDatabase::isDriverAvailable(kPostgresDriver))
        return fail(QStringLiteral("the Qt PostgreSQL driver (QPSQL, package libqt6sql6-psql) is not installed"));
    if (QString e = validateMigrations(migrations_); !e.isEmpty()) return fail(e);
    const QString where = formatOfficeUri(c);

    QString error;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(kPostgresDriver, connection_);
        db.setHostName(c.host);
        db.setPort(c.port);
        db.setDatabaseName(c.database);
        if (!c.user.isEmpty()) db.setUserName(c.user);
        db.setConnectOptions(QStringLiteral("connect_timeout=%1;application_name=northfinder").arg(kConnectTimeoutS));
        if (!db.open()) error = connectFailure(where, sqlMessage(db.lastError()));
        // The server itself then refuses every write of this connection.
        if (error.isEmpty() && options.readOnly)
            error = exec(db, QStringLiteral("SET SESSION CHARACTERISTICS AS TRANSACTION READ ONLY"));
        if (error.isEmpty()) error = identifyOffice(db, where, options);
        if (error.isEmpty() && !options.readOnly) error = migrate(db, where);
        if (error.isEmpty() && !options.readOnly) error = prepareChunkInsert(db);
    }
    return endOpen(error, where);
}

QString Archive::identifyOffice(QSqlDatabase& db, const QString& where, const OpenOptions& options) {
    const int known = migrations_.back().version;
    const auto foreign = [&](const QString& why) {
        return QStringLiteral("not an archive: %1 belongs to another application (%2)").arg(where, why);
    };
    // A writer decides under the migration lock, so that two first pushes bootstrap once.
    std::unique_ptr<WriteTransaction> tx;
    if (!options.readOnly) {
        tx = std::make_unique<WriteTransaction>(db);
        if (!tx->ok()) return tx->error();
        if (QString e = lockForMigration(db); !e.isEmpty()) return e;
    }
    QVariant v;
    if (QString e = scalar(db, QStringLiteral("SELECT to_regclass('nf_meta') IS NOT NULL"), v); !e.isEmpty()) return e;
    if (!v.toBool()) {
        if (options.readOnly || !options.createIfMissing)
            return QStringLiteral("no archive at %1: the database holds no northfinder archive").arg(where);
        if (QString e = scalar(db,
                               QStringLiteral("SELECT count(*) FROM information_schema.tables WHERE table_schema = "
                                              "current_schema()"),
                               v);
            !e.isEmpty())
            return e;
        if (v.toLongLong() > 0) return foreign(QStringLiteral("its database has tables but no northfinder meta table"));
        qCDebug(lcArchive).noquote() << "making" << where << "an archive";
        for (const QString& sql : bootstrapStatements(Dialect::Postgres))
            if (QString e = exec(db, sql); !e.isEmpty()) return e;
        if (QString e = writeMetaRows(db); !e.isEmpty()) return e;
    }
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT value FROM nf_meta WHERE key = 'application'")))
        return sqlMessage(q.lastError());
    if (!q.next()) return foreign(QStringLiteral("its meta table names no application"));
    if (q.value(0).toString() != kArchiveApplicationName)
        return foreign(QStringLiteral("its meta table names the application \"%1\"").arg(q.value(0).toString()));
    q.finish();
    int version = 0;
    if (QString e = readSchemaVersion(db, version); !e.isEmpty()) return e;
    if (version > known) return newerSchemaMessage(where, version, known);
    if (options.readOnly) return readOnlyVersionProblem(where, version);
    return tx->commit();
}

}  // namespace nf::archive
