// northfinder-cli archive push / pull against a throwaway PostgreSQL server: the round trip,
// a push killed with SIGKILL half-way and then finished, two pushers at once, and connections
// refused (wrong password, no server) that leave the local archive as it was.
#include <gtest/gtest.h>

#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSet>
#include <QThread>

#include "app/archive/archive.h"
#include "app/archive/archive_sync.h"
#include "archive_fixtures.h"
#include "office_fixture.h"

namespace nf::archive::test {
namespace {

using nf::test::PgServer;

struct CliResult {
    int code = -1;
    QString out, err;
};

QProcess* startCli(const QStringList& args, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    auto* p = new QProcess;
    p->setProcessEnvironment(env);
    p->start(QStringLiteral(NF_BIN_DIR "/northfinder-cli"), args);
    return p;
}

CliResult finish(QProcess* p, int timeoutMs = 120000) {
    CliResult r;
    if (p->waitForFinished(timeoutMs) && p->exitStatus() == QProcess::NormalExit) r.code = p->exitCode();
    r.out = QString::fromUtf8(p->readAllStandardOutput());
    r.err = QString::fromUtf8(p->readAllStandardError());
    delete p;
    return r;
}

CliResult cli(const QStringList& args, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    return finish(startCli(args, env));
}

/// The archive file's own bytes (size, modification time, SHA-256). A read-only SQLite
/// connection to a writable WAL archive may leave empty -wal/-shm files beside it, as `archive
/// list` does; the archive itself is what must not change.
bool sameFile(const FileSnapshot& a, const FileSnapshot& b) {
    return a.exists == b.exists && a.size == b.size && a.mtime == b.mtime && a.sha256 == b.sha256;
}

/// The "pushed: N sessions" / "pulled: N sessions" count of a run.
int sessionsSent(const CliResult& r) {
    static const QRegularExpression kTotals(QStringLiteral(R"(^(?:pushed|pulled): (\d+) sessions)"),
                                            QRegularExpression::MultilineOption);
    const auto m = kTotals.match(r.out);
    EXPECT_TRUE(m.hasMatch()) << str(r.out) << str(r.err);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

class ArchivePushPullTest : public OfficeTempArchiveTest {
protected:
    /// `count` Done sessions of `chunks` full chunks each in the local archive.
    void fillLaptop(int count, int chunks, const QString& board = QStringLiteral("NF-ACQ-2 sn 0042")) {
        Archive a;
        ASSERT_EQ(a.open(path_), "");
        for (int i = 0; i < count; ++i) {
            SessionRecord s = fullSession();
            s.boardIdentity = board;
            const qint64 id = a.createSession(s);
            ASSERT_GT(id, 0);
            ASSERT_EQ(a.appendSamples(id, randomSamples(static_cast<std::size_t>(chunks) * Archive::kChunkSamples,
                                                        static_cast<std::uint64_t>(100 + i))),
                      "");
            ResultRecord r;
            r.azimuth_rad = 0.1 * i;
            r.sigma_rad = 1e-5;
            ASSERT_GT(a.addResult(id, r), 0);
            ASSERT_EQ(a.finishSession(id, SessionState::Done), "");
        }
    }

    /// Every session on the server is finished and holds exactly the laptop's samples.
    void expectServerSessionsWhole(int expected, int chunksEach) {
        EXPECT_EQ(sql("SELECT count(*) FROM sessions").toInt(), expected);
        EXPECT_EQ(sql("SELECT count(*) FROM sessions WHERE state = 'Running'"), "0");
        EXPECT_EQ(sql(QStringLiteral("SELECT count(*) FROM (SELECT session_id FROM chunks GROUP BY session_id HAVING "
                                     "count(*) <> %1 OR sum(sample_count) <> %2) AS partial")
                          .arg(chunksEach)
                          .arg(chunksEach * Archive::kChunkSamples)),
                  "0");
        EXPECT_EQ(sql("SELECT count(*) FROM sessions s WHERE NOT EXISTS (SELECT 1 FROM chunks WHERE session_id = "
                      "s.id)"),
                  "0");
        EXPECT_EQ(sql("SELECT count(*) FROM results").toInt(), expected);
        EXPECT_EQ(sql("SELECT count(DISTINCT uuid) FROM sessions").toInt(), expected);
        // Each result once, under the laptop's uuid.
        EXPECT_EQ(sql("SELECT count(DISTINCT uuid) FROM results").toInt(), expected);
        Archive laptop;
        ASSERT_EQ(laptop.open(path_, OpenOptions{.createIfMissing = false, .readOnly = true}), "");
        QSet<QString> laptopUuids;
        for (const SessionSummary& s : laptop.listSessions())
            for (const ResultRecord& r : laptop.results(s.id)) laptopUuids.insert(r.uuid);
        const QStringList serverUuids = sql("SELECT string_agg(uuid, ',') FROM results").split(',');
        for (const QString& u : serverUuids) EXPECT_TRUE(laptopUuids.contains(u)) << str(u);
    }
};

TEST_F(ArchivePushPullTest, PushAndPullRoundTripWithBitIdenticalSamples) {
    fillLaptop(2, 3);
    {
        Archive a;
        ASSERT_EQ(a.open(path_), "");
        SessionRecord other = fullSession();
        other.boardIdentity = QStringLiteral("NF-ACQ-2 sn 0077");
        const qint64 id = a.createSession(other);
        ASSERT_EQ(a.appendSamples(id, randomSamples(5000, 9)), "");
        ASSERT_EQ(a.finishSession(id, SessionState::Aborted, QStringLiteral("stopped by the operator")), "");
    }
    const FileSnapshot before = snapshot(path_);
    const CliResult push = cli({"archive", "push", "--to", uri_, "--archive", path_});
    ASSERT_EQ(push.code, 0) << str(push.err);
    EXPECT_EQ(sessionsSent(push), 3);
    EXPECT_TRUE(push.err.contains(QStringLiteral("session 3 of 3 ("))) << str(push.err);
    EXPECT_TRUE(push.err.contains(QStringLiteral(": 5000 samples, 0 results sent"))) << str(push.err);
    EXPECT_TRUE(sameFile(snapshot(path_), before)) << "a push changed the local archive";
    const CliResult again = cli({"archive", "push", "--to", uri_, "--archive", path_});
    ASSERT_EQ(again.code, 0) << str(again.err);
    EXPECT_EQ(sessionsSent(again), 0);
    EXPECT_TRUE(again.out.contains(QStringLiteral("3 sessions were there already"))) << str(again.out);

    const QString pulled = dir_.filePath(QStringLiteral("pulled.sqlite"));
    const CliResult pull = cli({"archive", "pull", "--from", uri_, "--instrument", "sn 0077", "--archive", pulled});
    ASSERT_EQ(pull.code, 0) << str(pull.err);
    EXPECT_EQ(sessionsSent(pull), 1);
    Archive laptop, other;
    ASSERT_EQ(laptop.open(path_), "");
    ASSERT_EQ(other.open(pulled), "");
    ASSERT_EQ(other.listSessions().size(), 1);
    const SessionSummary got = other.listSessions().front();
    qint64 original = 0;
    for (const SessionSummary& s : laptop.listSessions())
        if (s.uuid == got.uuid) original = s.id;
    ASSERT_GT(original, 0);
    EXPECT_EQ(other.session(got.id)->state, SessionState::Aborted);
    EXPECT_EQ(other.session(got.id)->failureReason, "stopped by the operator");
    std::vector<Sample> a, b;
    ASSERT_EQ(laptop.readSamples(original, a), "");
    ASSERT_EQ(other.readSamples(got.id, b), "");
    EXPECT_TRUE(sameSamples(b, a));
}

TEST_F(ArchivePushPullTest, APushKilledHalfWayLeavesWholeSessionsAndTheNextPushFinishes) {
    constexpr int kSessions = 8, kChunks = 24;  // 3.1 MB of samples each
    fillLaptop(kSessions, kChunks);
    QProcess* p = startCli({"archive", "push", "--to", uri_, "--archive", path_});
    // Killed as soon as the first session is reported sent, while the next ones are on the way.
    QByteArray err;
    while (!err.contains("samples, 1 results sent") && p->state() != QProcess::NotRunning) {
        p->waitForReadyRead(100);
        err += p->readAllStandardError();
    }
    ASSERT_NE(p->state(), QProcess::NotRunning) << "the push finished before it could be killed:\n"
                                                << err.toStdString();
    p->kill();  // SIGKILL
    finish(p);
    const int kept = sql("SELECT count(*) FROM sessions").toInt();
    EXPECT_GE(kept, 1);
    EXPECT_LT(kept, kSessions);
    // The server drops the killed client's open transaction: only whole sessions are there.
    for (int i = 0;
         i < 50 && sql("SELECT count(*) FROM pg_stat_activity WHERE application_name = 'northfinder'") != "0"; ++i)
        QThread::msleep(100);
    expectServerSessionsWhole(kept, kChunks);

    const CliResult resumed = cli({"archive", "push", "--to", uri_, "--archive", path_});
    ASSERT_EQ(resumed.code, 0) << str(resumed.err);
    EXPECT_EQ(sessionsSent(resumed), kSessions - kept);
    expectServerSessionsWhole(kSessions, kChunks);
}

TEST_F(ArchivePushPullTest, TwoPushersAtOnceNeitherDeadlockNorDuplicate) {
    constexpr int kSessions = 6, kChunks = 8;
    fillLaptop(kSessions, kChunks);
    QProcess* first = startCli({"archive", "push", "--to", uri_, "--archive", path_});
    QProcess* second = startCli({"archive", "push", "--to", uri_, "--archive", path_});
    const CliResult a = finish(first), b = finish(second);
    ASSERT_EQ(a.code, 0) << str(a.err);
    ASSERT_EQ(b.code, 0) << str(b.err);
    EXPECT_EQ(sessionsSent(a) + sessionsSent(b), kSessions) << str(a.out) << str(b.out);
    expectServerSessionsWhole(kSessions, kChunks);
}

TEST_F(ArchivePushPullTest, AWrongPasswordOrNoServerChangesNothingLocally) {
    fillLaptop(1, 1);
    ASSERT_EQ(server().psql(db_, "CREATE ROLE field LOGIN PASSWORD 'right-one'"), "");
    const QString passFile = dir_.filePath(QStringLiteral("pgpass"));
    {
        QFile f(passFile);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral("*:*:*:field:wrong\n").toUtf8());
        f.close();
        f.setPermissions(QFile::ReadOwner | QFile::WriteOwner);
    }
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("PGPASSFILE"), passFile);
    const FileSnapshot before = snapshot(path_);
    const QString missing = dir_.filePath(QStringLiteral("never-made.sqlite"));
    const QString wrong = server().tcpUri(db_, QStringLiteral("field"));
    const QString nowhere = QStringLiteral("postgresql://nf@127.0.0.1:1/nf");
    for (const QStringList& args :
         {QStringList{"archive", "push", "--to", wrong, "--archive", path_},
          QStringList{"archive", "pull", "--from", wrong, "--instrument", "sn", "--archive", path_},
          QStringList{"archive", "pull", "--from", wrong, "--instrument", "sn", "--archive", missing},
          QStringList{"archive", "push", "--to", nowhere, "--archive", path_},
          QStringList{"archive", "pull", "--from", nowhere, "--instrument", "sn", "--archive", missing}}) {
        const CliResult r = cli(args, env);
        EXPECT_EQ(r.code, 1) << str(args.join(' ')) << "\n" << str(r.err);
        const bool toWrong = args.contains(wrong);
        EXPECT_TRUE(
            r.err.contains(QStringLiteral("cannot connect to the office archive ") + (toWrong ? wrong : nowhere)))
            << str(r.err);
        if (toWrong) {
            EXPECT_TRUE(r.err.contains(QStringLiteral("password authentication failed for user \"field\"")))
                << str(r.err);
            EXPECT_TRUE(
                r.err.contains(QStringLiteral("(the password comes from ~/.pgpass or the file PGPASSFILE names)")))
                << str(r.err);
            EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << "one line: " << str(r.err);
        }
        EXPECT_EQ(snapshot(path_), before) << str(args.join(' '));
        EXPECT_FALSE(QFile::exists(missing)) << str(args.join(' '));
    }
    EXPECT_EQ(sql("SELECT count(*) FROM information_schema.tables WHERE table_schema = 'public'"), "0");
}

// A laptop keeps a calibration in the session measured with it (name, SHA-256, the file's
// text) and in a compensated reprocess's options (the file's JSON object); a calibration run of
// `calibrate` is a session like any other. All of it travels with the sessions, to the byte.
TEST_F(ArchivePushPullTest, CalibrationsTravelWithTheirSessionsBitIdentical) {
    const QString cal = dir_.filePath(QStringLiteral("cal.json"));
    const QString truth = QStringLiteral(NF_TEST_DATA_DIR "/paper_eq12.json");
    const QStringList sim = {"--simulate", "--calibration", truth, "--arw", "0.00003", "--sample-rate", "200"};
    const CliResult calibrate =
        cli(QStringList{"calibrate"} + sim + QStringList{"--turns", "3", "--archive", path_, "--out", cal});
    ASSERT_EQ(calibrate.code, 0) << str(calibrate.err);
    // Measured on the table whose error the calibration file describes (the simulation's truth).
    const CliResult find =
        cli({"find", "--simulate", "--calibration", truth, "--arw", "0.003", "--duration", "60", "--archive", path_});
    ASSERT_EQ(find.code, 0) << str(find.err);
    qint64 found = 0;
    {
        Archive laptop;
        ASSERT_EQ(laptop.open(path_), "");
        ASSERT_EQ(laptop.listSessions().size(), 3);  // the two calibration runs, the find
        found = laptop.listSessions().front().id;
    }
    const CliResult reprocess =
        cli({"archive", "reprocess", QString::number(found), "--calibration", cal, "--archive", path_});
    ASSERT_EQ(reprocess.code, 0) << str(reprocess.err);
    const CliResult push = cli({"archive", "push", "--to", uri_, "--archive", path_});
    ASSERT_EQ(push.code, 0) << str(push.err);
    EXPECT_EQ(sessionsSent(push), 3);
    // The simulator's sessions name no board, so `pull --instrument` cannot select them: the pull's
    // own code, unfiltered.
    Archive laptop, office, other;
    ASSERT_EQ(laptop.open(path_), "");
    ASSERT_EQ(office.open(uri_, OpenOptions{.readOnly = true}), "");
    ASSERT_EQ(other.open(dir_.filePath(QStringLiteral("pulled.sqlite"))), "");
    SyncCounts pulled;
    ASSERT_EQ(ArchiveSync(office, other).run({}, pulled), "");
    EXPECT_EQ(pulled.sessions, 3);
    QFile file(truth);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray calBytes = file.readAll();
    int calibrated = 0, compensatedReprocesses = 0;
    for (const SessionSummary& mine : laptop.listSessions()) {
        const SessionRecord s = *laptop.session(mine.id);
        if (!s.calibration.json.isEmpty()) {
            ++calibrated;
            EXPECT_EQ(s.calibration.json.toUtf8(), calBytes);  // the file's text itself
            EXPECT_EQ(s.calibration.sha256, Archive::sha256Hex(calBytes));
        }
        for (Archive* there : {&office, &other}) {
            std::optional<SessionRecord> copy;
            for (const SessionSummary& t : there->listSessions())
                if (t.uuid == s.uuid) copy = there->session(t.id);
            ASSERT_TRUE(copy) << str(s.uuid);
            EXPECT_EQ(copy->calibration.name, s.calibration.name);
            EXPECT_EQ(copy->calibration.sha256, s.calibration.sha256);
            EXPECT_EQ(copy->calibration.json.toUtf8(), s.calibration.json.toUtf8());
            EXPECT_EQ(copy->notes, s.notes);
            const QList<ResultRecord> mineResults = laptop.results(s.id), theirs = there->results(copy->id);
            ASSERT_EQ(theirs.size(), mineResults.size());
            for (qsizetype i = 0; i < theirs.size(); ++i) {
                EXPECT_EQ(theirs[i].uuid, mineResults[i].uuid);
                EXPECT_EQ(theirs[i].optionsJson.toUtf8(), mineResults[i].optionsJson.toUtf8());
                if (there == &office && mineResults[i].optionsJson.contains(QStringLiteral("\"calibration_file\"")))
                    ++compensatedReprocesses;
            }
        }
    }
    EXPECT_EQ(calibrated, 1);
    EXPECT_EQ(compensatedReprocesses, 1);
}

TEST_F(ArchivePushPullTest, BadOptionsAreNamed) {
    const CliResult noUri = cli({"archive", "push", "--archive", path_});
    EXPECT_EQ(noUri.code, 2);
    EXPECT_TRUE(noUri.err.contains("give --to postgresql://user@host/database")) << str(noUri.err);
    const CliResult password = cli({"archive", "push", "--to", "postgresql://nf:secret@host/db"});
    EXPECT_EQ(password.code, 2);
    EXPECT_TRUE(password.err.contains("it contains a password; put the password in ~/.pgpass")) << str(password.err);
    const CliResult noInstrument = cli({"archive", "pull", "--from", uri_});
    EXPECT_EQ(noInstrument.code, 2);
    EXPECT_TRUE(noInstrument.err.contains("give --instrument ID")) << str(noInstrument.err);
    EXPECT_FALSE(QFile::exists(path_));
}

}  // namespace
}  // namespace nf::archive::test
