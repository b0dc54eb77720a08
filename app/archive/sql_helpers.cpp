#include "app/archive/sql_helpers.h"

#include <QSqlQuery>

#include "app/archive/dialect.h"

namespace nf::archive {
namespace {

constexpr int kBusyTimeoutMs = 5000;

}  // namespace

QString sqlMessage(const QSqlError& e) {
    // databaseText is SQLite's own message ("database disk image is malformed"); the driver
    // text ("Unable to fetch row") says little.
    const QString db = e.databaseText().trimmed();
    return db.isEmpty() ? e.driverText().trimmed() : db;
}

int sqliteCode(const QSqlError& e) {
    bool ok = false;
    const int code = e.nativeErrorCode().toInt(&ok);
    return ok ? (code & 0xff) : -1;
}

QString exec(QSqlDatabase& db, const QString& sql) {
    QSqlQuery q(db);
    if (!q.exec(sql)) return sqlMessage(q.lastError());
    return {};
}

QString scalar(QSqlDatabase& db, const QString& sql, QVariant& out, QSqlError* error) {
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(sql) || !q.next()) {
        if (error) *error = q.lastError();
        return q.lastError().isValid() ? sqlMessage(q.lastError()) : QStringLiteral("no result from: ") + sql;
    }
    out = q.value(0);
    return {};
}

QString hex32(std::uint32_t v) {
    return QStringLiteral("0x") + QString::number(v, 16).toUpper().rightJustified(8, QLatin1Char('0'));
}

WriteTransaction::WriteTransaction(QSqlDatabase& db) : db_(db) {
    QSqlQuery q(db_);
    active_ = q.exec(beginWriteStatement(dialectOf(db_)));
    if (!active_) error_ = sqlMessage(q.lastError());
}

WriteTransaction::~WriteTransaction() {
    // A failed ROLLBACK leaves nothing to do: SQLite ends the transaction with the connection.
    if (active_) (void)exec(db_, QStringLiteral("ROLLBACK"));
}

QString WriteTransaction::commit() {
    if (QString e = exec(db_, QStringLiteral("COMMIT")); !e.isEmpty()) return e;
    active_ = false;
    return {};
}

QString connectOptions(bool readOnly) {
    QString o = QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(kBusyTimeoutMs);
    if (readOnly) o += QStringLiteral(";QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI");
    return o;
}

}  // namespace nf::archive
