// kill -9 during acquisition: a forked child records a session in real time (100 samples of a
// simulated 1 kHz board every ~100 ms) and reports its progress through a pipe; the parent
// SIGKILLs it at a random moment, then opens the archive as the next program start would.
// The session must come back as Interrupted with every sample the child had appended, except
// at most the last second's worth (1000 samples).
//
// All children are forked before this process creates any Qt or SQLite object, so each
// child starts from a clean state (fork() copies only the calling thread, and a Qt or SQLite
// object half-initialised by another thread would be unusable in the child).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCoreApplication>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "archive_fixtures.h"
#include "qt_wait.h"

namespace nf::archive {
namespace {

using namespace nf::archive::test;
using namespace std::chrono_literals;

constexpr std::size_t kBatch = 100;   // samples per append
constexpr auto kBatchPeriod = 100ms;  // 1 kHz in real time
constexpr std::uint64_t kSeed = 20261213;
constexpr std::size_t kMaxLostSamples = 1000;  // one second at 1 kHz

/// Sample i of the child's recording: the parent regenerates the same ones to compare.
std::vector<Sample> recordingPrefix(std::size_t n) { return randomSamples(n, kSeed); }

void reportProgress(int fd, std::uint64_t appended) {
    // 8 bytes are written atomically to a pipe: the parent never sees half a number.
    const ssize_t w = ::write(fd, &appended, sizeof appended);
    (void)w;
}

/// The child: a program recording a session until it is killed. Exit codes name failures.
[[noreturn]] void childMain(const std::string& path, int fd) {
    int argc = 1;
    char name[] = "archive-kill-child";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    Archive archive;
    if (!archive.open(QString::fromStdString(path)).isEmpty()) ::_exit(2);
    const qint64 id = archive.createSession(fullSession(QStringLiteral("killed")));
    if (id <= 0) ::_exit(3);
    reportProgress(fd, 0);
    // Far more than the parent waits: the loop normally ends by SIGKILL.
    const std::vector<Sample> all = recordingPrefix(kBatch * 200);
    std::uint64_t appended = 0;
    for (std::size_t k = 0; k < 200; ++k) {
        std::this_thread::sleep_for(kBatchPeriod);
        if (!archive.appendSamples(id, std::span(all).subspan(k * kBatch, kBatch)).isEmpty()) ::_exit(4);
        appended += kBatch;
        reportProgress(fd, appended);
    }
    ::_exit(5);
}

struct ChildRun {
    std::string path;
    double killAfter_s = 0.0;
    std::uint64_t reported = 0;  ///< samples the child had appended, by its last report
    bool sawStart = false;
    int status = 0;
};

/// Read whatever progress reports are available within `timeout`; false at end of file.
bool readProgress(int fd, ChildRun& run, std::chrono::milliseconds timeout) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return true;
    std::uint64_t buf[64];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) return false;
    const auto values = static_cast<std::size_t>(n) / sizeof(std::uint64_t);
    if (values > 0) {
        run.reported = buf[values - 1];
        run.sawStart = true;
    }
    return true;
}

TEST(ArchiveKill, KilledDuringAcquisitionLosesAtMostOneSecondAndIsRecoveredAsInterrupted) {
    ASSERT_EQ(QCoreApplication::instance(), nullptr) << "run this test in a process of its own";
    char tmpl[] = "/tmp/nf-archive-kill-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    const std::filesystem::path dir = tmpl;

    std::random_device entropy;
    const unsigned seed = entropy();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> when(0.3, 3.0);
    std::printf("kill times drawn with seed %u\n", seed);

    std::vector<ChildRun> runs(4);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        ChildRun& run = runs[i];
        run.path = (dir / ("run-" + std::to_string(i) + ".sqlite")).string();
        // The first run dies as early as possible (inside the first second); the rest at a
        // random moment.
        run.killAfter_s = i == 0 ? 0.15 : when(rng);
        int fds[2];
        ASSERT_EQ(::pipe(fds), 0);
        std::fflush(nullptr);  // or the child would flush the parent's buffered output again
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            ::close(fds[0]);
            childMain(run.path, fds[1]);
        }
        ::close(fds[1]);
        // The clock starts when the session exists (the child reports 0 appended).
        const auto giveUp = std::chrono::steady_clock::now() + 30s;
        while (!run.sawStart && std::chrono::steady_clock::now() < giveUp)
            if (!readProgress(fds[0], run, 100ms)) break;
        ASSERT_TRUE(run.sawStart) << "the child did not start";
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(run.killAfter_s);
        while (std::chrono::steady_clock::now() < deadline)
            readProgress(
                fds[0], run,
                std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()) +
                    1ms);
        ASSERT_EQ(::kill(pid, SIGKILL), 0);
        ASSERT_EQ(::waitpid(pid, &run.status, 0), pid);
        // Reports written before the kill are still in the pipe.
        while (readProgress(fds[0], run, 0ms)) {
        }
        ::close(fds[0]);
        ASSERT_TRUE(WIFSIGNALED(run.status) && WTERMSIG(run.status) == SIGKILL)
            << "the child ended by itself with status " << run.status;
    }

    // Now, as the next start of the program.
    nf::test::qtApp();
    for (const ChildRun& run : runs) {
        SCOPED_TRACE(run.path);
        Archive a;
        ASSERT_EQ(a.open(QString::fromStdString(run.path),
                         OpenOptions{.createIfMissing = false, .check = OpenOptions::Check::Full}),
                  "");
        const QList<SessionSummary> before = a.listSessions();
        ASSERT_EQ(before.size(), 1);
        EXPECT_EQ(before[0].state, SessionState::Running);
        const QList<qint64> recovered = a.recoverInterrupted();
        ASSERT_EQ(recovered, QList<qint64>{before[0].id}) << str(a.lastError());
        const auto s = a.session(before[0].id);
        ASSERT_TRUE(s);
        EXPECT_EQ(s->state, SessionState::Interrupted);
        EXPECT_TRUE(s->failureReason.startsWith(QStringLiteral("interrupted:"))) << str(s->failureReason);
        EXPECT_EQ(s->siteName, "killed");

        std::vector<Sample> stored;
        ASSERT_EQ(a.readSamples(s->id, stored), "");
        std::printf("killed after %.2f s: %llu samples appended by the last report, %zu stored\n", run.killAfter_s,
                    static_cast<unsigned long long>(run.reported), stored.size());
        // Loses at most the last second; may hold one batch more than reported (appended, then
        // killed before the report).
        EXPECT_GE(stored.size() + kMaxLostSamples, run.reported);
        EXPECT_LE(stored.size(), run.reported + kBatch);
        EXPECT_EQ(stored.size() % kBatch, 0u);
        EXPECT_TRUE(sameSamples(stored, recordingPrefix(stored.size())));
        // The next program can write to the recovered archive as usual.
        EXPECT_GT(a.createSession(fullSession()), 0);
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace nf::archive
