// Timing the archive browser's list (the session table model) over a large archive, a file or
// an office archive's server: what the view reads of its first screen, the best of three tries
// in wall and in the calling thread's CPU time, and a filter then a re-sort, checked.
#pragma once

#include <QElapsedTimer>

#include <algorithm>
#include <ctime>
#include <functional>
#include <tuple>
#include <vector>

#include "app/archive/archive.h"
#include "app/presentation/session_table_model.h"
#include "bulk_sessions.h"

namespace nf::test {

/// What the view reads of its first screen: every column of the first 50 rows.
inline void readScreen(const op::SessionTableModel& m) {
    for (int r = 0; r < std::min(50, m.rowCount()); ++r)
        for (int c = 0; c < op::SessionTableModel::ColumnCount; ++c) (void)m.data(m.index(r, c));
}

struct Cost {
    double wallMs = 1e9;
    double cpuMs = 1e9;  ///< of the calling thread (a server's work is not in it)
};

inline double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

inline Cost bestOfThree(const std::function<void()>& body) {
    Cost best;
    for (int i = 0; i < 3; ++i) {
        QElapsedTimer t;
        t.start();
        const double cpu0 = threadCpuMs();
        body();
        best.cpuMs = std::min(best.cpuMs, threadCpuMs() - cpu0);
        best.wallMs = std::min(best.wallMs, static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    return best;
}

/// Opening the archive at `pathOrUri` (a file or an office archive), the first query and the
/// first screen in the model, the best of three; checks that every one of `sessions` is counted,
/// the newest first, and that the model holds one page.
inline Cost timeFirstPage(const QString& pathOrUri, bool readOnly, const std::vector<BulkSession>& sessions) {
    qint64 newest = -1;
    int rows = 0;
    const Cost cost = bestOfThree([&] {
        archive::Archive a;
        EXPECT_EQ(a.open(pathOrUri, archive::OpenOptions{.createIfMissing = false, .readOnly = readOnly}), QString());
        op::SessionTableModel m(&a);
        EXPECT_EQ(m.refresh(), QString());
        readScreen(m);
        newest = m.sessionId(0);
        rows = m.rowCount();
        EXPECT_LE(m.heldRows(), op::SessionTableModel::kPageRows);
    });
    EXPECT_EQ(rows, static_cast<int>(sessions.size()));
    const auto latest = std::max_element(sessions.begin(), sessions.end(), [](const auto& x, const auto& y) {
        return std::tie(x.createdUtc, x.id) < std::tie(y.createdUtc, y.id);
    });
    if (latest != sessions.end()) {
        EXPECT_EQ(newest, latest->id);
    }
    return cost;
}

struct FilterThenSortCost {
    Cost filter, sort;
    qint64 matching = 0;  ///< sessions at a site "Hill …"
};

/// The sessions filtered by "hill" (letter case ignored), then re-sorted by azimuth, each the best
/// of three; checks that the filter found every "Hill" session of `sessions` and that the
/// largest of their azimuths comes first (the order is descending after the three tries).
inline FilterThenSortCost timeFilterThenSort(op::SessionTableModel& m, const std::vector<BulkSession>& sessions) {
    FilterThenSortCost out;
    out.matching = std::count_if(sessions.begin(), sessions.end(),
                                 [](const BulkSession& b) { return b.siteName.startsWith(QLatin1String("Hill")); });
    int i = 0;
    out.filter = bestOfThree([&] {
        // Each try a different text, so that no try finds the previous one's pages.
        archive::SessionFilter f;
        f.text = (++i % 2) ? QStringLiteral("hill") : QStringLiteral("HILL ");
        EXPECT_EQ(m.setFilter(f), QString());
        readScreen(m);
    });
    EXPECT_EQ(m.rowCount(), out.matching);
    bool descending = false;
    out.sort = bestOfThree([&] {
        descending = !descending;
        m.sort(op::SessionTableModel::Azimuth, descending ? Qt::DescendingOrder : Qt::AscendingOrder);
        EXPECT_EQ(m.lastError(), QString());
        readScreen(m);
    });
    EXPECT_TRUE(descending);
    double largest = -1.0;
    for (const BulkSession& b : sessions)
        if (b.siteName.startsWith(QLatin1String("Hill"))) largest = std::max(largest, b.azimuth_rad.value_or(-1.0));
    const auto top = m.summary(0);
    EXPECT_TRUE(top && top->azimuth_rad);
    if (top && top->azimuth_rad) {
        EXPECT_DOUBLE_EQ(*top->azimuth_rad, largest);
    }
    return out;
}

}  // namespace nf::test
