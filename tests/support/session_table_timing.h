// Timing the archive browser's list (the session table model) over a large archive, a file or
// an office archive's server: what the view reads of its first screen, and the best of three
// tries in wall and in the calling thread's CPU time.
#pragma once

#include <QElapsedTimer>

#include <algorithm>
#include <ctime>
#include <functional>

#include "app/presentation/session_table_model.h"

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

}  // namespace nf::test
