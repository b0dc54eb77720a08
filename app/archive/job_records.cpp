#include "app/archive/job_records.h"

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QUuid>
#include <QVariant>

#include "app/archive/column_values.h"
#include "app/archive/sql_helpers.h"
#include "survey/job_json.h"

namespace nf::archive {
namespace {

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

QString jobLabel(qint64 id, const QString& name) { return QStringLiteral("job %1 (%2)").arg(id).arg(name.left(64)); }

}  // namespace

QString JobRecords::save(const survey::Job& job, qint64& id, QString* uuid) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    if (std::string e = survey::validate(job); !e.empty())
        return archive_.fail(QStringLiteral("cannot save the job: %1").arg(fromStd(e)));
    const QString name = text(fromStd(job.name));
    const QString payload = fromStd(survey::jobToJson(job));
    const QString now = toDbTime(nowUtc());
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    WriteTransaction tx(db);
    if (!tx.ok()) return archive_.fail(QStringLiteral("cannot save the job: %1").arg(tx.error()));
    QSqlQuery q(db);
    QString newUuid;
    if (id <= 0) {
        newUuid = QUuid::createUuid().toString(QUuid::WithoutBraces);
        q.prepare(QStringLiteral(
            "INSERT INTO jobs (uuid, name, created_utc, modified_utc, job_json) VALUES (?, ?, ?, ?, ?)"));
        q.addBindValue(newUuid);
        q.addBindValue(name);
        q.addBindValue(now);
        q.addBindValue(now);
        q.addBindValue(payload);
    } else {
        q.prepare(QStringLiteral("UPDATE jobs SET name = ?, modified_utc = ?, job_json = ? WHERE id = ?"));
        q.addBindValue(name);
        q.addBindValue(now);
        q.addBindValue(payload);
        q.addBindValue(id);
    }
    if (!q.exec()) return archive_.fail(QStringLiteral("cannot save the job: %1").arg(sqlMessage(q.lastError())));
    if (id > 0 && q.numRowsAffected() != 1) return archive_.fail(QStringLiteral("no job %1 in the archive").arg(id));
    const qint64 newId = id > 0 ? id : q.lastInsertId().toLongLong();
    q.finish();
    if (QString e = tx.commit(); !e.isEmpty()) return archive_.fail(QStringLiteral("cannot save the job: %1").arg(e));
    if (id <= 0) {
        id = newId;
        if (uuid) *uuid = newUuid;
    }
    return archive_.succeed();
}

QString JobRecords::load(qint64 id, JobRecord& out) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(QStringLiteral("SELECT uuid, name, created_utc, modified_utc, job_json FROM jobs WHERE id = ?"));
    q.addBindValue(id);
    if (!q.exec())
        return archive_.fail(QStringLiteral("cannot read job %1: %2").arg(id).arg(sqlMessage(q.lastError())));
    if (!q.next()) return archive_.fail(QStringLiteral("no job %1 in the archive").arg(id));
    JobRecord record;
    record.id = id;
    record.uuid = q.value(0).toString();
    record.createdUtc = fromDbTime(q.value(2));
    record.modifiedUtc = fromDbTime(q.value(3));
    if (std::string e = survey::jobFromJson(q.value(4).toString().toStdString(), record.job); !e.empty())
        return archive_.fail(QStringLiteral("%1 in the archive cannot be read: %2")
                                 .arg(jobLabel(id, q.value(1).toString()), fromStd(e)));
    out = std::move(record);
    return archive_.succeed();
}

QString JobRecords::list(QList<JobSummary>& out) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    QSqlQuery q(db);
    q.setForwardOnly(true);
    if (!q.exec(QStringLiteral("SELECT id, uuid, name, created_utc, modified_utc, job_json FROM jobs "
                               "ORDER BY modified_utc DESC, id DESC")))
        return archive_.fail(QStringLiteral("cannot list the jobs: %1").arg(sqlMessage(q.lastError())));
    QList<JobSummary> list;
    while (q.next()) {
        JobSummary s;
        s.id = q.value(0).toLongLong();
        s.uuid = q.value(1).toString();
        s.name = q.value(2).toString();
        s.createdUtc = fromDbTime(q.value(3));
        s.modifiedUtc = fromDbTime(q.value(4));
        survey::Job job;
        if (std::string e = survey::jobFromJson(q.value(5).toString().toStdString(), job); !e.empty())
            s.problem = fromStd(e);
        else {
            s.stations = static_cast<int>(job.stations.size());
            s.lines = static_cast<int>(job.lines.size());
            s.runs = static_cast<int>(job.runs.size());
        }
        list.push_back(s);
    }
    if (q.lastError().isValid())
        return archive_.fail(QStringLiteral("cannot list the jobs: %1").arg(sqlMessage(q.lastError())));
    out = std::move(list);
    return archive_.succeed();
}

QString JobRecords::remove(qint64 id) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    QSqlQuery q(db);
    q.prepare(QStringLiteral("DELETE FROM jobs WHERE id = ?"));
    q.addBindValue(id);
    if (!q.exec())
        return archive_.fail(QStringLiteral("cannot delete job %1: %2").arg(id).arg(sqlMessage(q.lastError())));
    if (q.numRowsAffected() != 1) return archive_.fail(QStringLiteral("no job %1 in the archive").arg(id));
    return archive_.succeed();
}

QString JobRecords::find(const QString& idOrName, qint64& id) {
    if (!archive_.open_) return archive_.fail(QStringLiteral("no archive is open"));
    bool isNumber = false;
    const qint64 asId = idOrName.trimmed().toLongLong(&isNumber);
    QSqlDatabase db = QSqlDatabase::database(archive_.connection_, false);
    QSqlQuery q(db);
    q.setForwardOnly(true);
    q.prepare(isNumber ? QStringLiteral("SELECT id FROM jobs WHERE id = ?")
                       : QStringLiteral("SELECT id FROM jobs WHERE name = ?"));
    q.addBindValue(isNumber ? QVariant(asId) : QVariant(idOrName));
    if (!q.exec()) return archive_.fail(QStringLiteral("cannot find the job: %1").arg(sqlMessage(q.lastError())));
    QList<qint64> found;
    while (q.next()) found.push_back(q.value(0).toLongLong());
    if (found.isEmpty())
        return archive_.fail(isNumber ? QStringLiteral("no job %1 in the archive").arg(asId)
                                      : QStringLiteral("no job named \"%1\" in the archive").arg(idOrName.left(64)));
    if (found.size() > 1)
        return archive_.fail(
            QStringLiteral("%1 jobs are named \"%2\": give the job's id").arg(found.size()).arg(idOrName.left(64)));
    id = found.front();
    return archive_.succeed();
}

}  // namespace nf::archive
