// Orientation jobs in the archive: round trip through the jobs table, list, find, delete,
// the migration of a version-1 archive (its sessions kept), and a row whose JSON is damaged.
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include "app/archive/job_records.h"
#include "app/archive/schema.h"
#include "archive_fixtures.h"
#include "qt_wait.h"
#include "survey/job_json.h"
#include "survey_sample_job.h"

namespace nf::archive {
namespace {

using namespace nf::archive::test;
using nf::test::deg;
using nf::test::sec;

class JobRecordsTest : public TempArchiveTest {};

survey::Job jobWithRuns() {
    survey::Job job = nf::test::sampleJob();
    job.name = "Tunnel A / 隧道";
    survey::Run r = nf::test::sampleRun("K1-K2", survey::RunGroup::Before, deg(20.0), sec(5.0), deg(40.4), sec(1.5));
    r.sessionUuid = "0b6f2d3a-1111-4c55-9a61-0d2f7e8b1c44";
    nf::test::addOrFail(job, r);
    return job;
}

TEST_F(JobRecordsTest, RoundTripListFindAndDelete) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    JobRecords jobs(a);
    const survey::Job job = jobWithRuns();
    qint64 id = 0;
    QString uuid;
    ASSERT_EQ(jobs.save(job, id, &uuid), "");
    EXPECT_GT(id, 0);
    EXPECT_EQ(uuid.size(), 36);

    JobRecord back;
    ASSERT_EQ(jobs.load(id, back), "");
    EXPECT_EQ(back.id, id);
    EXPECT_EQ(back.uuid, uuid);
    EXPECT_EQ(survey::jobToJson(back.job), survey::jobToJson(job));
    EXPECT_EQ(back.job.runs[0].sessionUuid, "0b6f2d3a-1111-4c55-9a61-0d2f7e8b1c44");
    EXPECT_TRUE(back.createdUtc.isValid());

    // An update replaces the job, keeps the identity and moves the modification time.
    survey::Job changed = job;
    nf::test::addOrFail(changed,
                        nf::test::sampleRun("K1-K2", survey::RunGroup::Before, deg(20.001), sec(5.0), deg(40.4)));
    QString untouched = QStringLiteral("untouched");
    qint64 same = id;
    ASSERT_EQ(jobs.save(changed, same, &untouched), "");
    EXPECT_EQ(same, id);
    EXPECT_EQ(untouched, QStringLiteral("untouched"));
    ASSERT_EQ(jobs.load(id, back), "");
    EXPECT_EQ(back.job.runs.size(), 2u);
    EXPECT_EQ(back.uuid, uuid);
    EXPECT_GE(back.modifiedUtc, back.createdUtc);

    survey::Job second = nf::test::sampleJob();
    second.name = "Shaft 2";
    qint64 id2 = 0;
    ASSERT_EQ(jobs.save(second, id2), "");
    QList<JobSummary> list;
    ASSERT_EQ(jobs.list(list), "");
    ASSERT_EQ(list.size(), 2);
    EXPECT_EQ(list[0].id, id2);  // most recently modified first
    EXPECT_EQ(list[1].name, QStringLiteral("Tunnel A / 隧道"));
    EXPECT_EQ(list[1].stations, 4);
    EXPECT_EQ(list[1].lines, 2);
    EXPECT_EQ(list[1].runs, 2);
    EXPECT_EQ(list[1].problem, "");

    qint64 found = 0;
    ASSERT_EQ(jobs.find(QStringLiteral("Shaft 2"), found), "");
    EXPECT_EQ(found, id2);
    ASSERT_EQ(jobs.find(QString::number(id), found), "");
    EXPECT_EQ(found, id);
    EXPECT_EQ(jobs.find(QStringLiteral("Nowhere"), found), QStringLiteral("no job named \"Nowhere\" in the archive"));
    EXPECT_EQ(jobs.find(QStringLiteral("99"), found), QStringLiteral("no job 99 in the archive"));
    qint64 id3 = 0;
    ASSERT_EQ(jobs.save(second, id3), "");
    EXPECT_EQ(jobs.find(QStringLiteral("Shaft 2"), found),
              QStringLiteral("2 jobs are named \"Shaft 2\": give the job's id"));

    ASSERT_EQ(jobs.remove(id2), "");
    EXPECT_EQ(jobs.remove(id2), QStringLiteral("no job %1 in the archive").arg(id2));
    EXPECT_EQ(jobs.load(id2, back), QStringLiteral("no job %1 in the archive").arg(id2));
    ASSERT_EQ(jobs.list(list), "");
    EXPECT_EQ(list.size(), 2);
}

TEST_F(JobRecordsTest, AnInvalidJobOrAMissingRowIsRefusedAndChangesNothing) {
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    JobRecords jobs(a);
    survey::Job bad = nf::test::sampleJob();
    bad.lines[0].gridAzimuth_rad.reset();  // a known edge without its azimuth
    qint64 id = 0;
    const QString e = jobs.save(bad, id);
    EXPECT_EQ(e, QStringLiteral("cannot save the job: lines[0] (K1-K2): a known edge needs its grid azimuth"));
    EXPECT_EQ(a.lastError(), e);
    EXPECT_EQ(id, 0);
    qint64 missing = 42;
    EXPECT_EQ(jobs.save(nf::test::sampleJob(), missing), QStringLiteral("no job 42 in the archive"));
    QList<JobSummary> list;
    ASSERT_EQ(jobs.list(list), "");
    EXPECT_TRUE(list.isEmpty());

    Archive closed;
    JobRecords none(closed);
    EXPECT_EQ(none.save(nf::test::sampleJob(), id), QStringLiteral("no archive is open"));
}

TEST_F(JobRecordsTest, ARowWithBadJsonGivesAClearMessage) {
    qint64 id = 0;
    {
        Archive a;
        ASSERT_EQ(a.open(path_), "");
        JobRecords jobs(a);
        ASSERT_EQ(jobs.save(jobWithRuns(), id), "");
    }
    withRawDb(path_, [&](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, QStringLiteral("UPDATE jobs SET job_json = replace(job_json, '\"beta_deg\"', "
                                               "'\"beta_dg\"') WHERE id = %1")
                                    .arg(id)));
    });
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    JobRecords jobs(a);
    JobRecord back;
    back.id = -7;
    const QString e = jobs.load(id, back);
    EXPECT_EQ(
        e,
        QStringLiteral("job %1 (Tunnel A / 隧道) in the archive cannot be read: runs[0].beta_dg: unknown key").arg(id));
    EXPECT_EQ(back.id, -7);  // unchanged
    QList<JobSummary> list;
    ASSERT_EQ(jobs.list(list), "");  // the list still shows the job, with its problem
    ASSERT_EQ(list.size(), 1);
    EXPECT_EQ(list[0].problem, QStringLiteral("runs[0].beta_dg: unknown key"));

    withRawDb(path_, [&](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, QStringLiteral("UPDATE jobs SET job_json = '{\"format\": ' WHERE id = %1").arg(id)));
    });
    EXPECT_TRUE(jobs.load(id, back).startsWith(
        QStringLiteral("job %1 (Tunnel A / 隧道) in the archive cannot be read: ").arg(id)))
        << jobs.load(id, back).toStdString();
}

TEST_F(JobRecordsTest, AVersionOneArchiveIsMigratedAndKeepsItsSessions) {
    makeVersionOneArchive(path_);
    const std::vector<Sample> samples = randomSamples(5000, 3);
    qint64 session = 0;
    {
        Archive v1(std::vector<Migration>{Archive::schemaMigrations().front()});
        ASSERT_EQ(v1.open(path_), "");
        session = v1.createSession(fullSession());
        ASSERT_GT(session, 0);
        ASSERT_EQ(v1.appendSamples(session, samples), "");
        ASSERT_EQ(v1.finishSession(session, SessionState::Done), "");
    }
    withRawDb(path_, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE name = 'jobs'")).toInt(), 0);
    });
    {
        // Read only, it is not migrated (nothing is written), and its sessions read as they are.
        Archive reader;
        ASSERT_EQ(reader.open(path_, OpenOptions{.createIfMissing = false, .readOnly = true}), "");
        expectFullSessionKept(reader, session, samples);
        // A later step that is not only new tables would refuse that.
        std::vector<Migration> history = Archive::schemaMigrations();
        const int next = Archive::schemaVersion() + 1;
        history.push_back(sqlMigration(next, QStringLiteral("changes sessions"), {QStringLiteral("SELECT 1")}));
        Archive strict(history);
        EXPECT_TRUE(strict.open(path_, OpenOptions{.createIfMissing = false, .readOnly = true})
                        .contains(QStringLiteral("older than this program's %1").arg(next)));
    }
    withRawDb(path_,
              [](QSqlDatabase& db) { EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 1); });
    Archive a;
    ASSERT_EQ(a.open(path_), "");
    expectFullSessionKept(a, session, samples);
    JobRecords jobs(a);
    qint64 id = 0;
    ASSERT_EQ(jobs.save(jobWithRuns(), id), "");
    a.close();
    withRawDb(path_, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), Archive::schemaVersion());
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT COUNT(*) FROM jobs")).toInt(), 1);
    });
}

}  // namespace
}  // namespace nf::archive
