// The archive browser over an office archive of 100 000 sessions on a PostgreSQL server (issue
// 17): the count, the filter, the order and the page are the server's work; the first page
// comes in under 0.3 s, and so does the first page of every session by azimuth; a filtered and
// re-sorted page under 0.5 s. Here the time that counts is the
// wall time: the server's work is another process, not in this thread's CPU. Run alone
// (RUN_SERIAL); the figures go to docs/performance.md:
//     ctest --test-dir build -R OfficeBrowserSpeed -V | grep figure
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>

#include <algorithm>
#include <cstdio>
#include <tuple>

#include "app/archive/archive.h"
#include "app/presentation/session_table_model.h"
#include "bulk_sessions.h"
#include "pg_server.h"
#include "qt_wait.h"
#include "session_table_timing.h"

namespace nf::test {
namespace {

using op::SessionTableModel;

constexpr int kSessions = 100'000;
constexpr double kBudgetMs = 300.0;          // the first page (issue 17)
constexpr double kFilteredBudgetMs = 500.0;  // a filtered, re-sorted page

TEST(OfficeBrowserSpeed, FirstPageAndAFilteredResortedPageOfAHundredThousandSessions) {
    NF_REQUIRE_PG_SERVER();
    qtApp();
    PgServer& server = PgServer::shared();
    QString database;
    ASSERT_EQ(server.createDatabase(database), "");
    const QString uri = server.socketUri(database);
    {
        archive::Archive create;  // the schema, as a first push would make it
        ASSERT_EQ(create.open(uri), QString());
    }
    const std::vector<BulkSession> sessions = makeBulkSessions(kSessions);
    {
        QElapsedTimer t;
        t.start();
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), QStringLiteral("bulk-office"));
        db.setHostName(server.socketDir());
        db.setPort(server.port());
        db.setDatabaseName(database);
        db.setUserName(QStringLiteral("nf"));
        ASSERT_TRUE(db.open()) << db.lastError().text().toStdString();
        ASSERT_EQ(insertBulkSessions(db, sessions), QString());
        // As autovacuum does soon after a push: with the visibility map set, the count is an
        // index-only scan. Without it every new connection's first count read the whole heap,
        // 6667 pages of shared memory that a new server process first has to map: 200-260 ms
        // there against 25 ms on the same connection again (EXPLAIN ANALYZE: all buffers hit).
        ASSERT_TRUE(QSqlQuery(db).exec(QStringLiteral("VACUUM ANALYZE")));
        db.close();
        std::printf("figure: %d sessions inserted on the server in %.1f s\n", kSessions,
                    static_cast<double>(t.elapsed()) / 1000.0);
    }
    QSqlDatabase::removeDatabase(QStringLiteral("bulk-office"));

    const Cost open = bestOfThree([&] {
        archive::Archive a;
        ASSERT_EQ(a.open(uri, archive::OpenOptions{.createIfMissing = false, .readOnly = true}), QString());
    });
    std::printf("figure: office archive (PostgreSQL): the open alone (connect, schema checks): %.1f ms wall\n",
                open.wallMs);
    const Cost first = timeFirstPage(uri, /*readOnly=*/true, sessions);
    std::printf(
        "figure: office archive (PostgreSQL): open + first query + first page of %d sessions: %.1f ms wall "
        "(%.1f ms CPU here)\n",
        kSessions, first.wallMs, first.cpuMs);
    EXPECT_LT(first.wallMs, kBudgetMs);

    archive::Archive a;
    ASSERT_EQ(a.open(uri, archive::OpenOptions{.createIfMissing = false, .readOnly = true}), QString());
    SessionTableModel m(&a);
    ASSERT_EQ(m.refresh(), QString());
    const FilterThenSortCost fs = timeFilterThenSort(m, sessions);  // ILIKE on the server
    std::printf(
        "figure: office archive (PostgreSQL): filter 'hill' (%lld sessions) + first page: %.1f ms wall; "
        "re-sorted by azimuth: %.1f ms wall\n",
        static_cast<long long>(fs.matching), fs.filter.wallMs, fs.sort.wallMs);
    // A substring filter reads every session (no index holds a substring) with ILIKE on six
    // columns: 150-260 ms with a build running beside it, so its bound is looser than the first
    // page's (the SQLite test bounds both by 0.3 s of CPU).
    EXPECT_LT(fs.filter.wallMs, kFilteredBudgetMs);
    EXPECT_LT(fs.sort.wallMs, kFilteredBudgetMs);

    // Every session by azimuth: the session rows' copy of the latest figures (schema step 5)
    // read backwards along its index, a page's work on the server.
    ASSERT_EQ(m.setFilter({}), QString());
    bool descending = false;  // descending after the three tries
    const Cost all = bestOfThree([&] {
        descending = !descending;
        m.sort(SessionTableModel::Azimuth, descending ? Qt::DescendingOrder : Qt::AscendingOrder);
        readScreen(m);
    });
    std::printf("figure: office archive (PostgreSQL): all %d sessions by azimuth, first page: %.1f ms wall\n",
                kSessions, all.wallMs);
    EXPECT_LT(all.wallMs, kBudgetMs);
    // The server's trigger kept each session's latest figures: the largest latest azimuth first.
    double largest = -1.0;
    for (const BulkSession& b : sessions) largest = std::max(largest, b.azimuth_rad.value_or(-1.0));
    const auto top = m.summary(0);
    ASSERT_TRUE(top && top->azimuth_rad);
    EXPECT_DOUBLE_EQ(*top->azimuth_rad, largest);
}

}  // namespace
}  // namespace nf::test
