// Orientation jobs in the archive (the jobs table of schema version 2). The payload of a row is
// the job file of survey/job_json, so a job has one definition; name and times sit beside it
// for the list. Every save is one transaction committed at once: a process killed after a
// save returned loses nothing of it. Layout and rules: docs/archive.md.
//
// Error convention, as Archive: "" on success, otherwise a sentence naming the problem (also
// the archive's lastError()); nothing is changed on an error.
#pragma once

#include <QDateTime>
#include <QList>
#include <QString>

#include "app/archive/archive.h"
#include "survey/job.h"

namespace nf::archive {

/// One row of the jobs table as the list shows it.
struct JobSummary {
    qint64 id = 0;
    QString uuid;
    QString name;
    QDateTime createdUtc;
    QDateTime modifiedUtc;
    int stations = 0;
    int lines = 0;
    int runs = 0;
    /// Why the stored job cannot be read ("" when it can; the counts are then 0).
    QString problem;
};

/// A job read back, with its row's identity.
struct JobRecord {
    qint64 id = 0;
    QString uuid;
    QDateTime createdUtc;
    QDateTime modifiedUtc;
    survey::Job job;
};

/// The jobs of one open Archive (it must outlive this object and stay on its thread).
class JobRecords {
public:
    explicit JobRecords(Archive& archive) : archive_(archive) {}

    /// Store `job` (it must be valid: survey::validate). `id` <= 0 inserts a new row and sets
    /// `id` (and `uuid`, when given) to the new row's; `id` > 0 replaces that row's job.
    [[nodiscard]] QString save(const survey::Job& job, qint64& id, QString* uuid = nullptr);
    /// The job of row `id`; a row whose JSON cannot be read gives a message naming the job and
    /// the field ("job 3 (Tunnel A): runs[0].beta_deg: missing").
    [[nodiscard]] QString load(qint64 id, JobRecord& out);
    /// Every job, most recently modified first.
    [[nodiscard]] QString list(QList<JobSummary>& out);
    [[nodiscard]] QString remove(qint64 id);
    /// The id of the job named by `idOrName`: a number is an id, anything else a name, which
    /// must name exactly one job.
    [[nodiscard]] QString find(const QString& idOrName, qint64& id);

private:
    Archive& archive_;
};

}  // namespace nf::archive
