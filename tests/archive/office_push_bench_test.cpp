// A one-hour 1 kHz session (3.6 M samples, 880 chunks, 115 MB of raw data) pushed to a
// throwaway PostgreSQL server over its Unix socket, and pulled back: the throughput of the
// office archive's bulk chunk transfer (docs/performance.md).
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

}  // namespace
}  // namespace nf::archive::test
