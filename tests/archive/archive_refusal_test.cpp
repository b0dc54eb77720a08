// Files the archive must refuse, untouched to the byte (size, mtime, content, no side files):
// text, empty, foreign SQLite databases, corrupt archives, archives from a newer program.
// And the migration mechanism: ordered steps, one transaction each, a failed step leaves the
// archive at the previous version.
#include <gtest/gtest.h>

#include <QDir>
#include <QTemporaryDir>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "archive_fixtures.h"
#include "qt_wait.h"

namespace nf::archive {
namespace {

using namespace nf::archive::test;
using namespace std::chrono_literals;

class ArchiveRefusalTest : public TempArchiveTest {
protected:
    /// A real archive with one finished session of `samples` samples and a result.
    void makeArchive(const QString& path, std::size_t samples,
                     std::vector<Migration> history = Archive::schemaMigrations()) {
        Archive a(std::move(history));
        ASSERT_EQ(a.open(path), "");
        const qint64 id = a.createSession(fullSession());
        ASSERT_GT(id, 0);
        ASSERT_EQ(a.appendSamples(id, randomSamples(samples, 42)), "");
        ASSERT_EQ(a.finishSession(id, SessionState::Done), "");
        ResultRecord r;
        r.azimuth_rad = 1.0;
        ASSERT_GT(a.addResult(id, r), 0);
        a.close();
        ASSERT_FALSE(QFileInfo::exists(path + "-wal"));
    }

    /// Opening `path` is refused with a message starting with `prefix` and containing
    /// `detail`, and the file and its neighbours are exactly as before.
    void expectRefused(const QString& path, const QString& prefix, const QString& detail = {}) {
        // mtime has a coarse resolution on some file systems: let the clock move on, so that
        // a write during the attempt would show.
        std::this_thread::sleep_for(20ms);
        const FileSnapshot before = snapshot(path);
        const QStringList entries = QDir(dir_.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot);
        Archive a;
        const QString e = a.open(path);
        std::printf("refused: %s\n", qPrintable(e));
        EXPECT_TRUE(e.startsWith(prefix)) << str(e);
        if (!detail.isEmpty()) {
            EXPECT_TRUE(e.contains(detail)) << str(e);
        }
        EXPECT_TRUE(e.contains(path)) << str(e);
        EXPECT_EQ(a.lastError(), e);
        EXPECT_FALSE(a.isOpen());
        EXPECT_EQ(a.createSession(fullSession()), -1);
        a.close();
        EXPECT_TRUE(snapshot(path) == before) << "the refused file was changed: " << str(path);
        EXPECT_EQ(QDir(dir_.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), entries);
        // A second attempt gives the same answer: nothing was "repaired" in between.
        Archive b;
        EXPECT_EQ(b.open(path), e);
    }

    void writeFile(const QString& path, const QByteArray& bytes) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        ASSERT_EQ(f.write(bytes), bytes.size());
    }

    void overwrite(const QString& path, qint64 offset, const QByteArray& bytes) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::ReadWrite));
        ASSERT_TRUE(f.seek(offset));
        ASSERT_EQ(f.write(bytes), bytes.size());
    }
};

TEST_F(ArchiveRefusalTest, TextFile) {
    writeFile(path_, "time_s,angle_deg,pulses\n0.000000,0.000000000,0\n");
    expectRefused(path_, QStringLiteral("not an archive: ") + path_ + QStringLiteral(" is not an SQLite database"));
}

TEST_F(ArchiveRefusalTest, EmptyFile) {
    // SQLite itself would take an empty file for a new database and write a schema into it.
    writeFile(path_, {});
    expectRefused(path_, QStringLiteral("not an archive: ") + path_ + QStringLiteral(" is not an SQLite database"),
                  QStringLiteral("empty"));
}

TEST_F(ArchiveRefusalTest, ShortFileWithTheSqliteMagic) {
    writeFile(path_, QByteArray("SQLite format 3\0", 16) + QByteArray(20, '\0'));
    expectRefused(path_, QStringLiteral("corrupt archive: "), QStringLiteral("header"));
}

TEST_F(ArchiveRefusalTest, ForeignSqliteDatabase) {
    withRawDb(path_, [](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, QStringLiteral("CREATE TABLE contacts (name TEXT, phone TEXT)")));
        ASSERT_TRUE(rawExec(db, QStringLiteral("INSERT INTO contacts VALUES ('Ada', '123')")));
    });
    expectRefused(path_,
                  QStringLiteral("not an archive: ") + path_ + QStringLiteral(" belongs to another application"));
}

TEST_F(ArchiveRefusalTest, ForeignSqliteDatabaseInWalMode) {
    withRawDb(path_, [](QSqlDatabase& db) {
        ASSERT_EQ(rawScalar(db, QStringLiteral("PRAGMA journal_mode = WAL")).toString(), "wal");
        ASSERT_TRUE(rawExec(db, QStringLiteral("CREATE TABLE t (x)")));
        ASSERT_TRUE(rawExec(db, QStringLiteral("PRAGMA application_id = 1234")));
    });
    expectRefused(path_, QStringLiteral("not an archive: ") + path_ + QStringLiteral(" belongs to another application"),
                  QStringLiteral("0x000004D2"));
}

TEST_F(ArchiveRefusalTest, ForeignDatabaseWithOurApplicationIdButNoMetaTable) {
    withRawDb(path_, [](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, QStringLiteral("PRAGMA application_id = %1").arg(Archive::kApplicationId)));
        ASSERT_TRUE(rawExec(db, QStringLiteral("CREATE TABLE sessions (id INTEGER PRIMARY KEY)")));
    });
    expectRefused(path_, QStringLiteral("not an archive: "), QStringLiteral("no northfinder meta table"));
}

TEST_F(ArchiveRefusalTest, ForeignDatabaseWithAnotherApplicationInTheMetaTable) {
    withRawDb(path_, [](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, QStringLiteral("PRAGMA application_id = %1").arg(Archive::kApplicationId)));
        ASSERT_TRUE(rawExec(db, QStringLiteral("CREATE TABLE nf_meta (key TEXT PRIMARY KEY, value TEXT)")));
        ASSERT_TRUE(rawExec(db, QStringLiteral("INSERT INTO nf_meta VALUES ('application', 'nfar-lookalike')")));
    });
    expectRefused(path_, QStringLiteral("not an archive: "), QStringLiteral("nfar-lookalike"));
}

TEST_F(ArchiveRefusalTest, OverwrittenBytesInTheMiddle) {
    makeArchive(path_, 400'000);  // ~13 MB
    const qint64 size = QFileInfo(path_).size();
    ASSERT_GT(size, 10'000'000);
    // 64 KiB of noise: sixteen 4 KiB pages, the page headers and overflow-chain pointers
    // among them, whatever the exact page layout.
    QByteArray noise(64 * 1024, '\0');
    Random rng(99);
    for (auto& c : noise) c = static_cast<char>(rng.next());
    overwrite(path_, size / 2 + 1234, noise);
    expectRefused(path_, QStringLiteral("corrupt archive: ") + path_, QStringLiteral("integrity check"));
}

TEST_F(ArchiveRefusalTest, DamagedHeader) {
    makeArchive(path_, 10'000);
    overwrite(path_, 16, QByteArray("\x12\x34\x07\x09", 4));  // page size and format versions
    expectRefused(path_, QStringLiteral("corrupt archive: ") + path_, QStringLiteral("damaged SQLite header"));
}

TEST_F(ArchiveRefusalTest, TruncatedFile) {
    makeArchive(path_, 100'000);
    const qint64 size = QFileInfo(path_).size();
    ASSERT_TRUE(QFile::resize(path_, size / 2 + 100));
    expectRefused(path_, QStringLiteral("corrupt archive: ") + path_, QStringLiteral("page size"));
    ASSERT_TRUE(QFile::resize(path_, (size / 2) / 4096 * 4096));  // a whole number of pages
    expectRefused(path_, QStringLiteral("corrupt archive: ") + path_);
}

TEST_F(ArchiveRefusalTest, DestroyedSchemaPage) {
    makeArchive(path_, 10'000);
    // Page 1 beyond the 100-byte file header: the root of sqlite_master.
    overwrite(path_, 100, QByteArray(3996, '\xA5'));
    expectRefused(path_, QStringLiteral("corrupt archive: ") + path_);
}

TEST_F(ArchiveRefusalTest, ArchiveFromANewerProgram) {
    makeArchive(path_, 1000);
    withRawDb(path_, [](QSqlDatabase& db) { ASSERT_TRUE(rawExec(db, QStringLiteral("PRAGMA user_version = 99"))); });
    ASSERT_FALSE(QFileInfo::exists(path_ + "-wal"));
    expectRefused(path_, QStringLiteral("archive ") + path_ + QStringLiteral(" has schema version 99"),
                  QStringLiteral("newer northfinder"));
}

TEST_F(ArchiveRefusalTest, DirectoryAndMissingFile) {
    Archive a;
    EXPECT_TRUE(a.open(dir_.path()).contains(QStringLiteral("is a directory")));
    const QString missing = dir_.filePath(QStringLiteral("missing.sqlite"));
    EXPECT_EQ(a.open(missing, OpenOptions{.createIfMissing = false}),
              QStringLiteral("no archive at ") + missing + QStringLiteral(": the file does not exist"));
    EXPECT_FALSE(QFileInfo::exists(missing));
    EXPECT_NE(a.open(QString()), "");
    // A new archive in a directory that does not exist yet (the first start of the program).
    const QString nested = dir_.filePath(QStringLiteral("a/b/archive.sqlite"));
    EXPECT_EQ(a.open(nested), "");
    EXPECT_TRUE(QFileInfo::exists(nested));
}

// ---- migrations -------------------------------------------------------------------------------

/// The real schema's first step: the tests below add test-only steps after it.
std::vector<Migration> versionOne() { return {Archive::schemaMigrations().front()}; }

/// The real schema's first step followed by test-only steps: v2 adds a column, v3 transforms data.
std::vector<Migration> testHistory() {
    std::vector<Migration> m = versionOne();
    m.push_back(sqlMigration(2, QStringLiteral("weather column"),
                             {QStringLiteral("ALTER TABLE sessions ADD COLUMN weather TEXT NOT NULL DEFAULT ''"),
                              QStringLiteral("CREATE TABLE test_extra (id INTEGER PRIMARY KEY, note TEXT)")}));
    Migration v3;
    v3.version = 3;
    v3.description = QStringLiteral("weather from the notes");
    v3.apply = [](QSqlDatabase& db) -> QString {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("UPDATE sessions SET weather = 'windy' WHERE notes LIKE 'windy%'")))
            return q.lastError().text();
        return {};
    };
    m.push_back(v3);
    return m;
}

TEST_F(ArchiveRefusalTest, MigrationFromVersionOneKeepsTheData) {
    makeVersionOneArchive(path_);
    const std::vector<Sample> samples = randomSamples(9000, 8);
    qint64 id = 0;
    {
        Archive v1(versionOne());
        ASSERT_EQ(v1.open(path_), "");
        id = v1.createSession(fullSession());
        ASSERT_EQ(v1.appendSamples(id, samples), "");
        ASSERT_EQ(v1.finishSession(id, SessionState::Done), "");
    }
    {
        Archive v3(testHistory());
        ASSERT_EQ(v3.open(path_), "");
        expectFullSessionKept(v3, id, samples);
        // A second open has nothing left to do.
        Archive again(testHistory());
        ASSERT_EQ(again.open(path_), "");
    }
    withRawDb(path_, [&](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 3);
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT weather FROM sessions WHERE id = %1").arg(id)).toString(),
                  "windy");
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT COUNT(*) FROM test_extra")).toInt(), 0);
    });
    // A program that knows only versions up to 2 finds the migrated archive too new.
    const auto& real = Archive::schemaMigrations();
    Archive older(std::vector<Migration>(real.begin(), real.begin() + 2));
    const QString e = older.open(path_);
    EXPECT_TRUE(e.startsWith(QStringLiteral("archive ") + path_ + QStringLiteral(" has schema version 3"))) << str(e);
    EXPECT_TRUE(e.contains(QStringLiteral("knows versions up to 2"))) << str(e);
    EXPECT_FALSE(older.isOpen());
}

TEST_F(ArchiveRefusalTest, AFailedMigrationStepIsRolledBack) {
    makeArchive(path_, 100, versionOne());
    std::vector<Migration> history = versionOne();
    history.push_back(sqlMigration(2, QStringLiteral("good step"), {QStringLiteral("CREATE TABLE step2 (x)")}));
    history.push_back(sqlMigration(
        3, QStringLiteral("bad step"),
        {QStringLiteral("CREATE TABLE step3 (x)"), QStringLiteral("ALTER TABLE no_such_table ADD COLUMN y")}));
    Archive a(history);
    const QString e = a.open(path_);
    EXPECT_TRUE(e.contains(QStringLiteral("migration from schema version 2 to 3 (bad step) failed"))) << str(e);
    EXPECT_TRUE(e.contains(QStringLiteral("stays at version 2"))) << str(e);
    EXPECT_TRUE(e.contains(QStringLiteral("no_such_table"))) << str(e);
    EXPECT_FALSE(a.isOpen());
    withRawDb(path_, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 2);
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE name = 'step2'")).toInt(), 1);
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE name = 'step3'")).toInt(), 0);
    });
}

TEST_F(ArchiveRefusalTest, AMigrationThatOrphansRowsIsRolledBack) {
    makeArchive(path_, 5000, versionOne());
    std::vector<Migration> history = versionOne();
    Migration orphaning;
    orphaning.version = 2;
    orphaning.description = QStringLiteral("drops sessions, keeps their chunks");
    orphaning.apply = [](QSqlDatabase& db) -> QString {
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("DELETE FROM sessions"))) return q.lastError().text();
        return {};
    };
    history.push_back(orphaning);
    Archive a(history);
    const QString e = a.open(path_);
    EXPECT_TRUE(e.contains(QStringLiteral("without their parent"))) << str(e);
    Archive b;
    ASSERT_EQ(b.open(path_), "");
    ASSERT_EQ(b.listSessions().size(), 1);
    EXPECT_EQ(b.listSessions()[0].sampleCount, 5000);
}

TEST_F(ArchiveRefusalTest, AnInconsistentHistoryIsAnError) {
    std::vector<Migration> history = versionOne();
    history.push_back(sqlMigration(5, QStringLiteral("gap"), {QStringLiteral("SELECT 1")}));
    Archive a(history);
    EXPECT_TRUE(a.open(path_).contains(QStringLiteral("internal error")));
    EXPECT_FALSE(QFileInfo::exists(path_));
}

TEST_F(ArchiveRefusalTest, ANewArchiveRunsEveryStep) {
    Archive a(testHistory());
    ASSERT_EQ(a.open(path_), "");
    a.close();
    withRawDb(path_, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("PRAGMA user_version")).toInt(), 3);
        EXPECT_EQ(
            rawScalar(db, QStringLiteral("SELECT COUNT(*) FROM pragma_table_info('sessions') WHERE name = 'weather'"))
                .toInt(),
            1);
    });
}

}  // namespace
}  // namespace nf::archive
