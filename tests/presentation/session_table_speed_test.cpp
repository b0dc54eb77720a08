// The archive browser's list over 100 000 sessions (issue 17): opening the archive, the first
// query and the first page in the model take under 0.3 s, and so do a filtered, re-sorted
// page, every session sorted by azimuth (its first page, its far end, the row of one session)
// and the far end by date; the model holds pages, not 100 000 rows.
//
// What is asserted is the CPU time of the thread doing it (the best of three tries): the work
// itself, which five builds sharing the two cores do not inflate the way they stretch the wall
// time; both are printed. The archive is open elsewhere meanwhile, as the station keeps it
// open while the GUI runs: an archive nobody has open gets SQLite's quick_check first, whose
// cost (printed too) is the station's start, not the browser's. Run alone (RUN_SERIAL).
// The figures go to docs/performance.md:
//     ctest --test-dir build -R SessionTableSpeed -V | grep figure
#include <gtest/gtest.h>

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>

#include "app/archive/archive.h"
#include "app/presentation/session_table_model.h"
#include "bulk_sessions.h"
#include "session_table_timing.h"
#include "qt_wait.h"

namespace nf::test {
namespace {

using op::SessionTableModel;

constexpr int kSessions = 100'000;
constexpr double kBudgetMs = 300.0;

class SessionTableSpeed : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        qtApp();
        dir_ = new QTemporaryDir;
        path_ = dir_->filePath(QStringLiteral("office.sqlite"));
        {
            archive::Archive create;
            ASSERT_EQ(create.open(path_), QString());
        }
        sessions_ = new std::vector<BulkSession>(makeBulkSessions(kSessions));
        QElapsedTimer t;
        t.start();
        ASSERT_EQ(insertBulkSessions(path_, *sessions_), QString());
        std::printf("figure: %d sessions inserted in one transaction in %.2f s\n", kSessions,
                    static_cast<double>(t.elapsed()) / 1000.0);
        // A copy to study the query plans with: NF_KEEP_SPEED_ARCHIVE=/tmp/office.sqlite.
        if (const QString keep = qEnvironmentVariable("NF_KEEP_SPEED_ARCHIVE"); !keep.isEmpty())
            QFile::copy(path_, keep);
    }
    static void TearDownTestSuite() {
        delete sessions_;
        delete dir_;
    }

    static QTemporaryDir* dir_;
    static QString path_;
    static std::vector<BulkSession>* sessions_;
};

QTemporaryDir* SessionTableSpeed::dir_ = nullptr;
QString SessionTableSpeed::path_;
std::vector<BulkSession>* SessionTableSpeed::sessions_ = nullptr;

// One test, so that the 100 000 sessions are written once (ctest runs each test in a process).
TEST_F(SessionTableSpeed, FirstPageThenAFilteredAndResortedPage) {
    {
        QElapsedTimer t;
        t.start();
        archive::Archive cold;
        ASSERT_EQ(cold.open(path_), QString());
        std::printf("figure: open of the 100000-session archive nobody has open (quick_check): %.0f ms wall\n",
                    static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    archive::Archive station;  // the program's own connection, open while the browser is used
    ASSERT_EQ(station.open(path_), QString());
    for (bool readOnly : {false, true}) {
        const Cost cost = timeFirstPage(path_, readOnly, *sessions_);
        std::printf("figure: open (%s) + first query + first page of %d sessions: %.1f ms CPU, %.1f ms wall\n",
                    readOnly ? "read-only" : "read-write", kSessions, cost.cpuMs, cost.wallMs);
        EXPECT_LT(cost.cpuMs, kBudgetMs);
    }
    station.close();

    archive::Archive a;
    ASSERT_EQ(a.open(path_), QString());
    SessionTableModel m(&a);
    ASSERT_EQ(m.refresh(), QString());
    const FilterThenSortCost fs = timeFilterThenSort(m, *sessions_);
    std::printf(
        "figure: filter 'hill' (%lld of %d sessions) + first page: %.1f ms CPU, %.1f ms wall; re-sorted by "
        "azimuth: %.1f ms CPU, %.1f ms wall\n",
        static_cast<long long>(fs.matching), kSessions, fs.filter.cpuMs, fs.filter.wallMs, fs.sort.cpuMs,
        fs.sort.wallMs);
    EXPECT_LT(fs.filter.cpuMs, kBudgetMs);
    EXPECT_LT(fs.sort.cpuMs, kBudgetMs);
    bool descending = true;  // as the filter's last sort left it
    int i = 3;               // each far-end try a page its own (three tries so far)

    // Every session by azimuth, its first page and its far end (the scroll bar dragged down),
    // and the row of a session the model does not hold: the session rows' copy of the latest
    // figures (schema step 5) is read in index order, so each is a page's work, not a sort of
    // every session (that took 0.3-0.8 s before).
    ASSERT_EQ(m.setFilter({}), QString());
    const Cost all = bestOfThree([&] {
        descending = !descending;
        m.sort(SessionTableModel::Azimuth, descending ? Qt::DescendingOrder : Qt::AscendingOrder);
        readScreen(m);
    });
    const Cost azimuthEnd =
        bestOfThree([&] { (void)m.sessionId(m.rowCount() - 1 - SessionTableModel::kPageRows * i++); });
    const qint64 deep = sessions_->at(kSessions / 2).id;
    int row = -1;
    const Cost rowOf = bestOfThree([&] { row = m.rowOf(deep); });
    EXPECT_GE(row, 0);
    EXPECT_EQ(m.sessionId(row), deep);
    m.sort(SessionTableModel::Date, Qt::DescendingOrder);
    const Cost dateEnd = bestOfThree([&] { (void)m.sessionId(m.rowCount() - 1 - SessionTableModel::kPageRows * i++); });
    std::printf(
        "figure: all %d sessions by azimuth, first page: %.1f ms CPU, %.1f ms wall; a page at their end: %.1f ms "
        "CPU, %.1f ms wall; the row of a session not held: %.1f ms CPU, %.1f ms wall; a page at the end by date: "
        "%.1f ms CPU, %.1f ms wall\n",
        kSessions, all.cpuMs, all.wallMs, azimuthEnd.cpuMs, azimuthEnd.wallMs, rowOf.cpuMs, rowOf.wallMs, dateEnd.cpuMs,
        dateEnd.wallMs);
    EXPECT_LT(all.cpuMs, kBudgetMs);
    EXPECT_LT(azimuthEnd.cpuMs, kBudgetMs);
    EXPECT_LT(rowOf.cpuMs, kBudgetMs);
    EXPECT_LT(dateEnd.cpuMs, kBudgetMs);
    EXPECT_LE(m.heldRows(), SessionTableModel::kPageRows * SessionTableModel::kCachedPages);
}

}  // namespace
}  // namespace nf::test
