// A job survives kill -9: a forked child files runs one after another through OrientationJob
// and reports each filed run through a pipe; the parent SIGKILLs it mid-stream, then opens the
// archive as the next program start would. Every run the child reported filed is there (a
// filed run is committed before fileRun returns), and the job reads back whole.
//
// The child is forked before this process creates any Qt or SQLite object (fork() copies only
// the calling thread).
#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QTemporaryDir>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "app/archive/archive.h"
#include "app/archive/job_records.h"
#include "app/station/orientation_job.h"
#include "core/units.h"
#include "qt_wait.h"

namespace nf::runs {
namespace {

using namespace std::chrono_literals;

constexpr std::uint64_t kKillAfterRuns = 5;

void report(int fd, std::uint64_t filed) {
    const ssize_t w = ::write(fd, &filed, sizeof filed);  // 8 bytes: atomic on a pipe
    (void)w;
}

/// The child: files runs until it is killed. Exit codes name failures.
[[noreturn]] void childMain(const std::string& path, int fd) {
    int argc = 1;
    char name[] = "job-kill-child";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    archive::Archive archive;
    if (!archive.open(QString::fromStdString(path)).isEmpty()) ::_exit(2);
    OrientationJob job(archive);
    if (!job.create({.name = QStringLiteral("killed")}).isEmpty()) ::_exit(3);
    for (const char* s : {"K1", "K2"})
        if (!job.addStation({.name = QString::fromLatin1(s), .convergence_rad = 0.001}).isEmpty()) ::_exit(4);
    if (!job.addLine({.name = "K1-K2",
                      .station = "K1",
                      .target = "K2",
                      .knownEdge = true,
                      .gridAzimuth_rad = units::degToRad(60.0)})
             .isEmpty())
        ::_exit(5);
    report(fd, 0);
    for (std::uint64_t filed = 1; filed < 1000; ++filed) {
        RunEntry e;
        e.result.valid = true;
        e.result.azimuth_rad = units::degToRad(20.0);
        e.result.sigma_rad = units::arcsecToRad(5.0);
        e.result.earthRateRatio = 1.0;
        e.beta_rad = units::degToRad(40.0);
        e.line = QStringLiteral("K1-K2");
        e.sessionUuid = QStringLiteral("run-%1").arg(filed);
        if (!job.fileRun(e).isEmpty()) ::_exit(6);
        report(fd, filed);
        std::this_thread::sleep_for(20ms);
    }
    ::_exit(7);
}

TEST(OrientationJobKill, RunsFiledBeforeAKillAreAllInTheArchive) {
    ASSERT_EQ(QCoreApplication::instance(), nullptr) << "run this test in a process of its own";
    char tmpl[] = "/tmp/nf-job-kill-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    const std::string path = std::string(tmpl) + "/archive.sqlite";
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::close(fds[0]);
        childMain(path, fds[1]);
    }
    ::close(fds[1]);
    std::uint64_t reported = 0;
    bool started = false;
    const auto giveUp = std::chrono::steady_clock::now() + 60s;
    while ((!started || reported < kKillAfterRuns) && std::chrono::steady_clock::now() < giveUp) {
        pollfd p{fds[0], POLLIN, 0};
        if (::poll(&p, 1, 100) <= 0) continue;
        std::uint64_t buf[64];
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n <= 0) break;
        if (n >= static_cast<ssize_t>(sizeof(std::uint64_t))) {
            reported = buf[static_cast<std::size_t>(n) / sizeof(std::uint64_t) - 1];
            started = true;
        }
    }
    ASSERT_EQ(::kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    // Reports written before the kill are still in the pipe.
    for (;;) {
        std::uint64_t buf[64];
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < static_cast<ssize_t>(sizeof(std::uint64_t))) break;
        reported = buf[static_cast<std::size_t>(n) / sizeof(std::uint64_t) - 1];
    }
    ::close(fds[0]);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child ended with status " << status;
    ASSERT_GE(reported, kKillAfterRuns);

    nf::test::qtApp();
    archive::Archive a;
    ASSERT_EQ(
        a.open(QString::fromStdString(path), {.createIfMissing = false, .check = archive::OpenOptions::Check::Full}),
        "");
    qint64 id = 0;
    archive::JobRecords records(a);
    ASSERT_EQ(records.find(QStringLiteral("killed"), id), "");
    archive::JobRecord job;
    ASSERT_EQ(records.load(id, job), "");
    std::printf("killed after %llu runs reported filed; %zu in the archive\n",
                static_cast<unsigned long long>(reported), job.job.runs.size());
    // Every reported run; at most one more (filed, then killed before its report).
    EXPECT_GE(job.job.runs.size(), reported);
    EXPECT_LE(job.job.runs.size(), reported + 1);
    for (std::size_t i = 0; i < job.job.runs.size(); ++i)
        EXPECT_EQ(job.job.runs[i].sessionUuid, "run-" + std::to_string(i + 1));
    std::filesystem::remove_all(tmpl);
}

}  // namespace
}  // namespace nf::runs
