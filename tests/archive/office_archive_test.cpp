// The office archive on a real (throwaway) PostgreSQL server: the same Archive interface and
// migrations as the file archive, push and pull between the two with bit-identical raw
// samples, and the refusals (a newer schema, a database of another application, a wrong
// password, an unreachable host).
#include <gtest/gtest.h>

#include <QFile>
#include <QUuid>
#include <QTemporaryDir>

#include "app/archive/archive.h"
#include "app/archive/archive_sync.h"
#include "app/archive/office_uri.h"
#include "archive_fixtures.h"
#include "office_fixture.h"

namespace nf::archive::test {
namespace {

using nf::test::PgServer;

using OfficeArchiveTest = OfficeTempArchiveTest;

// A session with every field set, `n` samples with random bits and two results.
qint64 storeFinished(Archive& a, const std::vector<Sample>& samples, const QString& board = {}) {
    SessionRecord s = fullSession();
    if (!board.isEmpty()) s.boardIdentity = board;
    const qint64 id = a.createSession(s);
    EXPECT_GT(id, 0) << str(a.lastError());
    EXPECT_EQ(a.appendSamples(id, samples), "");
    ResultRecord r;
    r.azimuth_rad = 1.0 / 3.0;
    r.sigma_rad = 4.8e-6 * (1.0 + 1e-15);
    r.earthRateRatio = 0.999999999;
    r.compensated = true;
    r.uncompensatedAzimuth_rad = std::nextafter(1.0 / 3.0, 1.0);
    r.uncompensatedSigma_rad = 5e-6;
    r.optionsJson = QStringLiteral(R"({"whole_turns": true})");
    EXPECT_GT(a.addResult(id, r), 0) << str(a.lastError());
    r.label = QStringLiteral("reprocess");
    r.uncompensatedAzimuth_rad.reset();
    r.uncompensatedSigma_rad.reset();
    EXPECT_GT(a.addResult(id, r), 0) << str(a.lastError());
    EXPECT_EQ(a.finishSession(id, SessionState::Done), "");
    return id;
}

/// Every result uuid of the archive, sorted, joined by commas (as the server's string_agg gives them).
QString resultUuidsOf(Archive& a) {
    QStringList uuids;
    for (const SessionSummary& s : a.listSessions())
        for (const ResultRecord& r : a.results(s.id)) uuids << r.uuid;
    uuids.sort();
    return uuids.join(QLatin1Char(','));
}

void expectSameSession(Archive& a, qint64 ida, Archive& b, qint64 idb) {
    const auto sa = a.session(ida), sb = b.session(idb);
    ASSERT_TRUE(sa && sb);
    EXPECT_EQ(sa->uuid, sb->uuid);
    EXPECT_EQ(sa->createdUtc, sb->createdUtc);
    EXPECT_EQ(sa->finishedUtc, sb->finishedUtc);
    EXPECT_EQ(sa->state, sb->state);
    EXPECT_EQ(sa->notes, sb->notes);
    EXPECT_EQ(sa->siteName, sb->siteName);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(sa->latitude_rad), std::bit_cast<std::uint64_t>(sb->latitude_rad));
    EXPECT_EQ(sa->calibration, sb->calibration);
    EXPECT_EQ(sa->boardIdentity, sb->boardIdentity);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(sa->instrument.scale_factor_rad),
              std::bit_cast<std::uint64_t>(sb->instrument.scale_factor_rad));
    const auto ra = a.results(ida), rb = b.results(idb);
    ASSERT_EQ(ra.size(), rb.size());
    for (qsizetype i = 0; i < ra.size(); ++i) {
        EXPECT_EQ(ra[i].uuid, rb[i].uuid);
        EXPECT_EQ(ra[i].label, rb[i].label);
        EXPECT_EQ(ra[i].createdUtc, rb[i].createdUtc);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(ra[i].azimuth_rad), std::bit_cast<std::uint64_t>(rb[i].azimuth_rad));
        EXPECT_EQ(std::bit_cast<std::uint64_t>(ra[i].sigma_rad), std::bit_cast<std::uint64_t>(rb[i].sigma_rad));
        EXPECT_EQ(ra[i].uncompensatedAzimuth_rad, rb[i].uncompensatedAzimuth_rad);
        EXPECT_EQ(ra[i].uncompensatedSigma_rad.has_value(), rb[i].uncompensatedSigma_rad.has_value());
    }
    std::vector<Sample> xa, xb;
    ASSERT_EQ(a.readSamples(ida, xa), "");
    ASSERT_EQ(b.readSamples(idb, xb), "");
    EXPECT_TRUE(sameSamples(xb, xa));
}

TEST_F(OfficeArchiveTest, AnEmptyDatabaseBecomesAnArchiveWithTheSameSchema) {
    Archive a;
    ASSERT_EQ(a.open(uri_), "");
    EXPECT_EQ(sql("SELECT value FROM nf_meta WHERE key = 'schema_version'").toInt(), Archive::schemaVersion());
    EXPECT_EQ(sql("SELECT value FROM nf_meta WHERE key = 'application'"), "northfinder-archive");
    // PostgreSQL's REAL would be a float: the doubles must be DOUBLE PRECISION, the blobs bytes.
    EXPECT_EQ(sql("SELECT data_type FROM information_schema.columns WHERE table_name = 'results' AND column_name = "
                  "'azimuth_rad'"),
              "double precision");
    EXPECT_EQ(sql("SELECT data_type FROM information_schema.columns WHERE table_name = 'chunks' AND column_name = "
                  "'payload'"),
              "bytea");
    a.close();
    Archive again;  // opening it again runs no step
    ASSERT_EQ(again.open(uri_), "");
    EXPECT_EQ(again.path(), uri_);
}

TEST_F(OfficeArchiveTest, KeepsSessionsResultsAndSamplesBitForBit) {
    Archive office, file;
    ASSERT_EQ(office.open(uri_), "");
    ASSERT_EQ(file.open(path_), "");
    const std::vector<Sample> samples = randomSamples(3 * Archive::kChunkSamples + 17, 7);
    const qint64 a = storeFinished(office, samples), b = storeFinished(file, samples);
    EXPECT_EQ(office.listSessions().size(), 1);
    EXPECT_EQ(office.listSessions().front().sampleCount, static_cast<qint64>(samples.size()));
    std::vector<Sample> back;
    ASSERT_EQ(office.readSamples(a, back), "");
    EXPECT_TRUE(sameSamples(back, samples));
    EXPECT_EQ(office.session(a)->calibration, file.session(b)->calibration);
    EXPECT_EQ(office.session(a)->plan.direction, -1);
}

TEST_F(OfficeArchiveTest, TheDatabaseKeepsThePromisesItself) {
    Archive office;
    ASSERT_EQ(office.open(uri_), "");
    storeFinished(office, randomSamples(10, 1));
    QString out;
    EXPECT_NE(
        server().psql(db_, "UPDATE results SET label = 'x'", &out).toStdString().find("results are never overwritten"),
        std::string::npos);
    EXPECT_NE(
        server().psql(db_, "UPDATE chunks SET crc32 = 0").toStdString().find("recorded samples are never modified"),
        std::string::npos);
    EXPECT_NE(server()
                  .psql(db_,
                        "INSERT INTO chunks (session_id, chunk_index, first_sample, sample_count, crc32, "
                        "payload) SELECT id, 1, 10, 1, 0, decode(repeat('00', 32), 'hex') FROM sessions")
                  .toStdString()
                  .find("samples can only be added to a Running session"),
              std::string::npos);
    EXPECT_NE(server()
                  .psql(db_, "UPDATE sessions SET state = 'Failed'")
                  .toStdString()
                  .find("a finished session keeps its state"),
              std::string::npos);
}

TEST_F(OfficeArchiveTest, PushThenPullGivesTheSameSessionsAndSamplesAndSendsNothingTwice) {
    Archive laptop;
    ASSERT_EQ(laptop.open(path_), "");
    const std::vector<Sample> s1 = randomSamples(2 * Archive::kChunkSamples + 5, 11);
    const std::vector<Sample> s2 = randomSamples(40 * Archive::kChunkSamples, 12);
    const qint64 a = storeFinished(laptop, s1, QStringLiteral("NF-ACQ-2 sn 0042"));
    const qint64 b = storeFinished(laptop, s2, QStringLiteral("NF-ACQ-2 sn 0077"));
    const qint64 running = laptop.createSession(fullSession());
    ASSERT_EQ(laptop.appendSamples(running, randomSamples(100, 3)), "");
    ASSERT_EQ(laptop.flush(), "");

    Archive office;
    ASSERT_EQ(office.open(uri_), "");
    SyncCounts c;
    QStringList lines;
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c, [&](const QString& l) { lines << l; }), "");
    EXPECT_EQ(c.sessions, 2);
    EXPECT_EQ(c.samples, static_cast<qint64>(s1.size() + s2.size()));
    EXPECT_EQ(c.results, 4);
    EXPECT_EQ(c.stillRunning, 1);
    EXPECT_EQ(lines.size(), 3) << str(lines.join('\n'));
    EXPECT_TRUE(lines.last().endsWith("still Running, not sent")) << str(lines.last());
    EXPECT_EQ(sql("SELECT count(*) FROM sessions"), "2");
    EXPECT_EQ(sql("SELECT count(*) FROM sessions WHERE state = 'Running'"), "0");

    // Again: nothing is sent twice.
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c), "");
    EXPECT_EQ(c.sessions, 0);
    EXPECT_EQ(c.samples, 0);
    EXPECT_EQ(c.results, 0);
    EXPECT_EQ(c.alreadyThere, 2);
    EXPECT_EQ(sql("SELECT count(*) FROM chunks"), QString::number(3 + 40));
    EXPECT_EQ(sql("SELECT count(*) FROM results"), "4");

    // A result added on the laptop after the push follows its session.
    ResultRecord later;
    later.label = QStringLiteral("reprocess");
    later.azimuth_rad = 2.0;
    later.sigma_rad = 1e-5;
    ASSERT_GT(laptop.addResult(a, later), 0);
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c), "");
    EXPECT_EQ(c.results, 1);
    EXPECT_EQ(sql("SELECT count(*) FROM results"), "5");
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c), "");  // and never twice
    EXPECT_EQ(c.results, 0);
    EXPECT_EQ(sql("SELECT string_agg(uuid, ',' ORDER BY uuid) FROM results"), resultUuidsOf(laptop));

    // Pull one instrument's sessions into a new laptop archive.
    Archive other;
    ASSERT_EQ(other.open(dir_.filePath("other.sqlite")), "");
    Archive officeReader;
    OpenOptions ro;
    ro.readOnly = true;
    ASSERT_EQ(officeReader.open(uri_, ro), "");
    ASSERT_EQ(ArchiveSync(officeReader, other).run({QStringLiteral("sn 0077")}, c), "");
    EXPECT_EQ(c.sessions, 1);
    ASSERT_EQ(other.listSessions().size(), 1);
    expectSameSession(laptop, b, other, other.listSessions().front().id);
    ASSERT_EQ(ArchiveSync(officeReader, other).run({QStringLiteral("sn 0042")}, c), "");
    ASSERT_EQ(other.listSessions().size(), 2);
    qint64 pulledA = 0;
    for (const SessionSummary& s : other.listSessions())
        if (s.uuid == laptop.session(a)->uuid) pulledA = s.id;
    expectSameSession(laptop, a, other, pulledA);
}

/// One finished session with two results, written alike into an archive of any schema history.
void storeAlike(Archive& a, const SessionRecord& s, const std::vector<Sample>& samples) {
    const qint64 id = a.createSession(s);
    ASSERT_GT(id, 0) << str(a.lastError());
    ASSERT_EQ(a.appendSamples(id, samples), "");
    ASSERT_EQ(a.finishSession(id, SessionState::Done), "");
    ResultRecord r;
    r.createdUtc = s.createdUtc.addSecs(600);
    r.azimuth_rad = 1.0 / 7.0;
    r.sigma_rad = 3e-6;
    ASSERT_GT(a.addResult(id, r), 0) << str(a.lastError());
    r.label = QStringLiteral("reprocess");
    r.optionsJson = QStringLiteral(R"({"whole_turns": true})");
    ASSERT_GT(a.addResult(id, r), 0) << str(a.lastError());
}

// The office was filled by version 3 of the program (results without uuids): the laptop and the
// server hold the same sessions and results, as that program's push left them.
TEST_F(OfficeArchiveTest, AServerOfSchemaThreeIsMigratedByAPushAndWhatWasPushedBeforeIsNotSentAgain) {
    const auto& real = Archive::schemaMigrations();
    const std::vector<Migration> three(real.begin(), real.begin() + 3);
    SessionRecord s = fullSession();
    s.uuid = QUuid::createUuid().toString(QUuid::WithoutBraces);
    s.createdUtc = QDateTime::fromString(QStringLiteral("2026-11-02T09:30:00.250Z"), Qt::ISODateWithMs);
    const std::vector<Sample> samples = randomSamples(3000, 21);
    {
        Archive laptop3(three), office3(three);
        ASSERT_EQ(laptop3.open(path_), "");
        ASSERT_EQ(office3.open(uri_), "");
        storeAlike(laptop3, s, samples);
        storeAlike(office3, s, samples);
    }
    ASSERT_EQ(sql("SELECT value FROM nf_meta WHERE key = 'schema_version'"), "3");

    // A reader (the browser, a pull) reads a schema-3 server as it is, without migrating it.
    const QString pulled = dir_.filePath(QStringLiteral("pulled.sqlite"));
    {
        Archive reader, other;
        OpenOptions ro;
        ro.readOnly = true;
        ASSERT_EQ(reader.open(uri_, ro), "");
        ASSERT_EQ(other.open(pulled), "");
        SyncCounts c;
        ASSERT_EQ(ArchiveSync(reader, other).run({QStringLiteral("sn 0042")}, c), "");
        EXPECT_EQ(c.sessions, 1);
        EXPECT_EQ(c.results, 2);
    }
    ASSERT_EQ(sql("SELECT value FROM nf_meta WHERE key = 'schema_version'"), "3");

    // A push opens the server for writing: it is migrated there and then, as a file would be.
    // The laptop's file is only read, as it is (version 3).
    Archive office, laptop;
    ASSERT_EQ(office.open(uri_), "");
    EXPECT_EQ(sql("SELECT value FROM nf_meta WHERE key = 'schema_version'").toInt(), Archive::schemaVersion());
    EXPECT_EQ(sql("SELECT count(*) FROM results WHERE uuid IS NOT NULL"), "2");
    ASSERT_EQ(laptop.open(path_, OpenOptions{.createIfMissing = false, .readOnly = true}), "");
    SyncCounts c;
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c), "");
    EXPECT_EQ(c.sessions, 0);
    EXPECT_EQ(c.results, 0) << "results pushed by the older program were sent again";
    EXPECT_EQ(c.alreadyThere, 1);
    EXPECT_EQ(sql("SELECT count(*) FROM results"), "2");
    // Both sides, each migrated (or read) on its own, name each result by the same uuid.
    const QString laptopUuids = resultUuidsOf(laptop);
    EXPECT_EQ(sql("SELECT string_agg(uuid, ',' ORDER BY uuid) FROM results"), laptopUuids);
    {
        Archive other;
        ASSERT_EQ(other.open(pulled), "");
        EXPECT_EQ(resultUuidsOf(other), laptopUuids);
    }

    // Once the laptop writes, its file is migrated too: the same uuids, and a reprocess made now
    // is sent by the next push, once.
    laptop.close();
    ASSERT_EQ(laptop.open(path_), "");
    EXPECT_EQ(resultUuidsOf(laptop), laptopUuids);
    ResultRecord reprocess;
    reprocess.label = QStringLiteral("reprocess");
    reprocess.azimuth_rad = 1.0 / 7.0;
    reprocess.sigma_rad = 3e-6;
    ASSERT_GT(laptop.addResult(laptop.listSessions().front().id, reprocess), 0);
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c), "");
    EXPECT_EQ(c.results, 1);
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c), "");
    EXPECT_EQ(c.results, 0);
    EXPECT_EQ(sql("SELECT string_agg(uuid, ',' ORDER BY uuid) FROM results"), resultUuidsOf(laptop));
    EXPECT_EQ(sql("SELECT count(DISTINCT uuid) FROM results"), "3");
}

// The laptops' role may write rows but not change tables: the upgrade is refused with the
// server's reason, the archive stays at schema 3 and is still read as it is.
TEST_F(OfficeArchiveTest, AnUpgradeTheRoleMayNotMakeIsRefusedAndLeavesTheServerAsItWas) {
    const auto& real = Archive::schemaMigrations();
    {
        Archive v3(std::vector<Migration>(real.begin(), real.begin() + 3));
        ASSERT_EQ(v3.open(uri_), "");
        storeAlike(v3, fullSession(), randomSamples(100, 4));
    }
    ASSERT_EQ(server().psql(db_, "CREATE ROLE field LOGIN"), "");
    ASSERT_EQ(server().psql(db_,
                            "GRANT USAGE ON SCHEMA public TO field; GRANT ALL ON ALL TABLES IN SCHEMA public TO "
                            "field; GRANT ALL ON ALL SEQUENCES IN SCHEMA public TO field"),
              "");
    const QString fieldUri = server().socketUri(db_, QStringLiteral("field"));
    Archive a;
    const QString e = a.open(fieldUri);
    EXPECT_TRUE(e.startsWith(QStringLiteral("archive %1: the migration from schema version 3 to 4 (a uuid on every "
                                            "result) failed, the archive stays at version 3: ")
                                 .arg(fieldUri)))
        << str(e);
    EXPECT_TRUE(e.contains(QStringLiteral("must be owner of relation results"))) << str(e);
    EXPECT_FALSE(a.isOpen());
    EXPECT_EQ(sql("SELECT value FROM nf_meta WHERE key = 'schema_version'"), "3");
    EXPECT_EQ(sql("SELECT count(*) FROM information_schema.columns WHERE table_name = 'results' AND column_name = "
                  "'uuid'"),
              "0");
    EXPECT_NE(server().psql(db_, "UPDATE results SET label = 'x'").toStdString().find("results are never overwritten"),
              std::string::npos);
    Archive reader;
    ASSERT_EQ(reader.open(fieldUri, OpenOptions{.readOnly = true}), "");
    ASSERT_EQ(reader.listSessions().size(), 1);
    EXPECT_EQ(reader.results(reader.listSessions().front().id).size(), 2);
}

TEST_F(OfficeArchiveTest, TheServerKeepsResultUuidsUniqueAndResultsUnchanged) {
    Archive office;
    ASSERT_EQ(office.open(uri_), "");
    storeFinished(office, randomSamples(10, 2));
    EXPECT_NE(server().psql(db_, "UPDATE results SET uuid = 'x'").toStdString().find("results are never overwritten"),
              std::string::npos);
    EXPECT_NE(server()
                  .psql(db_,
                        "INSERT INTO results (session_id, created_utc, label, options_json, compensated, azimuth_rad, "
                        "sigma_rad, earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, "
                        "rate_stability, tilt_rad) SELECT id, 'now', 'raw', '{}', 0, 0, 0, 0, 0, 0, 0, 0, 0, 0 FROM "
                        "sessions")
                  .toStdString()
                  .find("a result needs its uuid"),
              std::string::npos);
    EXPECT_NE(server()
                  .psql(db_,
                        "INSERT INTO results (session_id, uuid, created_utc, label, options_json, compensated, "
                        "azimuth_rad, sigma_rad, earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, "
                        "rate_stability, tilt_rad) SELECT session_id, uuid, created_utc, 'copy', options_json, 0, 0, "
                        "0, 0, 0, 0, 0, 0, 0, 0 FROM results LIMIT 1")
                  .toStdString()
                  .find("results_by_uuid"),
              std::string::npos);
    EXPECT_EQ(sql("SELECT count(*) FROM results"), "2");
}

TEST_F(OfficeArchiveTest, AReaderNeverWrites) {
    OpenOptions ro;
    ro.readOnly = true;
    Archive reader;
    EXPECT_EQ(reader.open(uri_, ro).toStdString(),
              str("no archive at " + uri_ + ": the database holds no northfinder archive"));
    EXPECT_EQ(sql("SELECT count(*) FROM information_schema.tables WHERE table_schema = 'public'"), "0");
    Archive writer;
    ASSERT_EQ(writer.open(uri_), "");
    ASSERT_EQ(reader.open(uri_, ro), "");
    EXPECT_EQ(reader.createSession(fullSession()), -1);
    EXPECT_NE(reader.lastError().toStdString().find("read-only transaction"), std::string::npos)
        << str(reader.lastError());
    EXPECT_EQ(sql("SELECT count(*) FROM sessions"), "0");
}

TEST_F(OfficeArchiveTest, ANewerSchemaIsRefusedAndLeftAsItIs) {
    {
        Archive a;
        ASSERT_EQ(a.open(uri_), "");
    }
    ASSERT_EQ(server().psql(db_, "UPDATE nf_meta SET value = '99' WHERE key = 'schema_version'"), "");
    const QString tables =
        sql("SELECT string_agg(table_name, ',' ORDER BY table_name) FROM information_schema.tables "
            "WHERE table_schema = 'public'");
    for (bool readOnly : {false, true}) {
        Archive a;
        OpenOptions o;
        o.readOnly = readOnly;
        EXPECT_EQ(a.open(uri_, o).toStdString(),
                  str(QStringLiteral("archive %1 has schema version 99, but this program knows versions up to %2: it "
                                     "was written by a newer northfinder and is not opened (nothing was changed)")
                          .arg(uri_)
                          .arg(Archive::schemaVersion())));
        EXPECT_FALSE(a.isOpen());
    }
    EXPECT_EQ(sql("SELECT value FROM nf_meta WHERE key = 'schema_version'"), "99");
    EXPECT_EQ(sql("SELECT string_agg(table_name, ',' ORDER BY table_name) FROM information_schema.tables WHERE "
                  "table_schema = 'public'"),
              tables);
}

TEST_F(OfficeArchiveTest, ADatabaseOfAnotherApplicationIsRefusedUntouched) {
    ASSERT_EQ(server().psql(db_, "CREATE TABLE invoices (id int)"), "");
    Archive a;
    EXPECT_EQ(a.open(uri_).toStdString(),
              str("not an archive: " + uri_ +
                  " belongs to another application (its database has tables but no northfinder meta table)"));
    EXPECT_EQ(sql("SELECT count(*) FROM information_schema.tables WHERE table_schema = 'public'"), "1");
}

TEST_F(OfficeArchiveTest, AWrongPasswordIsNamedWithWhereThePasswordComesFrom) {
    ASSERT_EQ(server().psql(db_, "CREATE ROLE surveyor LOGIN PASSWORD 'right-one'"), "");
    ASSERT_EQ(server().psql(db_, "GRANT ALL ON SCHEMA public TO surveyor"), "");
    const QString passFile = dir_.filePath("pgpass");
    const auto usePassword = [&](const char* password) {
        QFile f(passFile);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(QStringLiteral("127.0.0.1:%1:%2:surveyor:%3\n").arg(server().port()).arg(db_, password).toUtf8());
        f.close();
        f.setPermissions(QFile::ReadOwner | QFile::WriteOwner);  // libpq ignores a file others can read
        qputenv("PGPASSFILE", passFile.toLocal8Bit());
    };
    const QString uri = server().tcpUri(db_, QStringLiteral("surveyor"));
    usePassword("wrong");
    Archive a;
    const std::string e = a.open(uri).toStdString();
    EXPECT_NE(e.find("cannot connect to the office archive " + str(uri)), std::string::npos) << e;
    EXPECT_NE(e.find("password authentication failed for user \"surveyor\""), std::string::npos) << e;
    EXPECT_NE(e.find("(the password comes from ~/.pgpass or the file PGPASSFILE names)"), std::string::npos) << e;
    EXPECT_EQ(sql("SELECT count(*) FROM information_schema.tables WHERE table_schema = 'public'"), "0");
    usePassword("right-one");
    EXPECT_EQ(a.open(uri), "");
    qunsetenv("PGPASSFILE");
}

TEST_F(OfficeArchiveTest, AnUnreachableServerIsNamed) {
    Archive a;
    OfficeConnection nowhere{QStringLiteral("127.0.0.1"), 1, QStringLiteral("nf"), QStringLiteral("nf")};
    const std::string e = a.open(formatOfficeUri(nowhere)).toStdString();
    EXPECT_NE(e.find("cannot connect to the office archive postgresql://nf@127.0.0.1:1/nf: "), std::string::npos) << e;
    EXPECT_NE(e.find("Connection refused"), std::string::npos) << e;
    EXPECT_FALSE(a.isOpen());
}

}  // namespace
}  // namespace nf::archive::test
