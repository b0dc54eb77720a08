// A one-hour 1 kHz session (3.6 M samples, 880 chunks, 115 MB of raw data) pushed to a
// throwaway PostgreSQL server over its Unix socket, and pulled back: the throughput of the
// office archive's bulk chunk transfer (docs/performance.md). And schema step 4 (a uuid on
// every result) on 100 000 results, the one-time cost of the first open by this program, on
// the server and on a file.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "app/archive/archive_sync.h"
#include "archive_fixtures.h"
#include "pg_server.h"

namespace nf::archive::test {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

TEST(OfficePushBench, OneHourSessionToTheServerAndBack) {
    nf::test::qtApp();
    NF_REQUIRE_PG_SERVER();
    auto& server = nf::test::PgServer::shared();
    QString db;
    ASSERT_EQ(server.createDatabase(db), "");
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    constexpr std::size_t kSamples = 3'600'000;
    const std::vector<Sample> samples = randomSamples(kSamples, 5);
    Archive laptop;
    ASSERT_EQ(laptop.open(dir.filePath(QStringLiteral("laptop.sqlite"))), "");
    const qint64 id = laptop.createSession(fullSession());
    ASSERT_GT(id, 0);
    ASSERT_EQ(laptop.appendSamples(id, samples), "");
    ASSERT_EQ(laptop.finishSession(id, SessionState::Done), "");

    Archive office;
    ASSERT_EQ(office.open(server.socketUri(db)), "");
    SyncCounts c;
    auto t = Clock::now();
    ASSERT_EQ(ArchiveSync(laptop, office).run({}, c), "");
    const double pushS = secondsSince(t);
    ASSERT_EQ(c.samples, static_cast<qint64>(kSamples));

    Archive back;
    ASSERT_EQ(back.open(dir.filePath(QStringLiteral("back.sqlite"))), "");
    t = Clock::now();
    ASSERT_EQ(ArchiveSync(office, back).run({}, c), "");
    const double pullS = secondsSince(t);
    std::vector<Sample> got;
    ASSERT_EQ(back.readSamples(back.listSessions().front().id, got), "");
    EXPECT_TRUE(sameSamples(got, samples));

    const double mb = static_cast<double>(kSamples * sizeof(Sample)) / 1e6;
    std::printf("push of 3.6 M samples (%.1f MB): %.2f s, %.2f M samples/s, %.1f MB/s\n", mb, pushS,
                static_cast<double>(kSamples) / pushS / 1e6, mb / pushS);
    std::printf("pull back: %.2f s, %.2f M samples/s, %.1f MB/s\n", pullS, static_cast<double>(kSamples) / pullS / 1e6,
                mb / pullS);
    std::printf("server table size: %s\n",
                server.value(db, QStringLiteral("SELECT pg_size_pretty(pg_total_relation_size('chunks'))"))
                    .toUtf8()
                    .constData());
    std::fflush(stdout);
    // Only a gross regression fails (a loaded machine, an unoptimised build).
    EXPECT_LT(pushS, 300.0);
}

// 50 000 Done sessions of two results each, written by the version-3 schema's statements.
constexpr int kStepFourSessions = 50'000;
const QString kFillSessions = QStringLiteral(
    "INSERT INTO sessions (uuid, created_utc, finished_utc, state, site_name, latitude_rad, plan_json, "
    "instrument_json) SELECT 'bench-' || n, "
    "'2026-01-01T00:00:00.000Z', '2026-01-01T00:10:00.000Z', 'Done', 'bench', 0.5, '{}', '{}' FROM %1");
const QString kFillResults = QStringLiteral(
    "INSERT INTO results (session_id, created_utc, label, options_json, compensated, azimuth_rad, sigma_rad, "
    "earth_rate_ratio, residual_rms_rad, samples, turns, dropped_samples, rate_stability, tilt_rad) SELECT id, "
    "created_utc, label, '{}', 0, 1.0 / id, 1e-5, 1.0, 0.0, 1000, 1.0, 0, 0.0, 0.0 FROM sessions, (SELECT 'live' AS "
    "label UNION ALL SELECT 'reprocess') AS l");

std::vector<Migration> versionThree() {
    const auto& real = Archive::schemaMigrations();
    return {real.begin(), real.begin() + 3};
}

TEST(OfficePushBench, SchemaStepFourOnAHundredThousandResults) {
    nf::test::qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("v3.sqlite"));
    {
        Archive v3(versionThree());
        ASSERT_EQ(v3.open(file), "");
    }
    withRawDb(file, [](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, kFillSessions
                                    .arg(QStringLiteral("(WITH RECURSIVE c(n) AS (SELECT 1 UNION ALL SELECT "
                                                        "n + 1 FROM c WHERE n < %1) SELECT n FROM c)"))
                                    .arg(kStepFourSessions)));
        ASSERT_TRUE(rawExec(db, kFillResults));
    });
    auto t = Clock::now();
    {
        Archive a;
        ASSERT_EQ(a.open(file), "");
    }
    const double fileS = secondsSince(t);
    withRawDb(file, [](QSqlDatabase& db) {
        EXPECT_EQ(rawScalar(db, QStringLiteral("SELECT count(DISTINCT uuid) FROM results")).toInt(),
                  2 * kStepFourSessions);
    });

    NF_REQUIRE_PG_SERVER();
    auto& server = nf::test::PgServer::shared();
    QString db;
    ASSERT_EQ(server.createDatabase(db), "");
    {
        Archive v3(versionThree());
        ASSERT_EQ(v3.open(server.socketUri(db)), "");
    }
    ASSERT_EQ(server.psql(db, kFillSessions.arg(QStringLiteral("generate_series(1, %1) AS n")).arg(kStepFourSessions)),
              "");
    ASSERT_EQ(server.psql(db, kFillResults), "");
    t = Clock::now();
    {
        Archive a;
        ASSERT_EQ(a.open(server.socketUri(db)), "");
    }
    const double serverS = secondsSince(t);
    EXPECT_EQ(server.value(db, QStringLiteral("SELECT count(DISTINCT uuid) FROM results")).toInt(),
              2 * kStepFourSessions);
    std::printf("schema step 4 on %d results: file %.2f s, server %.2f s\n", 2 * kStepFourSessions, fileS, serverS);
    std::fflush(stdout);
    EXPECT_LT(serverS, 300.0);  // only a gross regression fails
}

}  // namespace
}  // namespace nf::archive::test
