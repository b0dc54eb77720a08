// A one-hour 1 kHz session (3.6 M samples, 115 MB of raw data) kept whole: how long the
// archive takes to append it the way a live session does (small batches), to read it back,
// to export it, and to reopen (and check) the archive, and how large the file is.
#include <gtest/gtest.h>

#include <QFileInfo>
#include <QTemporaryDir>

#include <chrono>
#include <cstdio>

#include "archive_fixtures.h"
#include "core/recording/binary_recording.h"
#include "qt_wait.h"

namespace nf::archive {
namespace {

using namespace nf::archive::test;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

TEST(ArchiveBench, OneHourAtOneKilohertz) {
    nf::test::qtApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("archive.sqlite"));
    constexpr std::size_t kSamples = 3'600'000;
    constexpr std::size_t kBatch = 100;  // what the board delivers per ~100 ms
    const std::vector<Sample> samples = randomSamples(kSamples, 1);

    qint64 id = 0;
    double appendS = 0.0;
    {
        Archive a;
        ASSERT_EQ(a.open(path), "");
        id = a.createSession(fullSession());
        ASSERT_GT(id, 0);
        const auto t = Clock::now();
        for (std::size_t at = 0; at < kSamples; at += kBatch)
            ASSERT_EQ(a.appendSamples(id, std::span(samples).subspan(at, kBatch)), "");
        ASSERT_EQ(a.finishSession(id, SessionState::Done), "");
        appendS = secondsSince(t);
    }
    const double mb = static_cast<double>(QFileInfo(path).size()) / 1e6;
    const double rawMb = static_cast<double>(kSamples * sizeof(Sample)) / 1e6;

    Archive b;
    auto t = Clock::now();
    ASSERT_EQ(b.open(path), "");
    const double openQuickS = secondsSince(t);
    b.close();
    t = Clock::now();
    ASSERT_EQ(b.open(path, OpenOptions{.createIfMissing = false, .check = OpenOptions::Check::Full}), "");
    const double openFullS = secondsSince(t);

    std::vector<Sample> back;
    t = Clock::now();
    ASSERT_EQ(b.readSamples(id, back), "");
    const double readS = secondsSince(t);
    EXPECT_TRUE(sameSamples(back, samples));

    const QString nfr = dir.filePath(QStringLiteral("session.nfr"));
    t = Clock::now();
    ASSERT_EQ(b.exportRecording(id, nfr), "");
    const double exportS = secondsSince(t);
    EXPECT_GT(QFileInfo(nfr).size(), static_cast<qint64>(kSamples * sizeof(Sample)));

    std::printf("3.6 M samples in batches of %zu: append %.2f s (%.1f M samples/s)\n", kBatch, appendS,
                static_cast<double>(kSamples) / appendS / 1e6);
    std::printf("archive file %.1f MB for %.1f MB of raw samples (%.1f %% overhead)\n", mb, rawMb,
                100.0 * (mb - rawMb) / rawMb);
    std::printf("reopen with quick_check %.2f s, with integrity_check %.2f s\n", openQuickS, openFullS);
    std::printf("readSamples %.2f s, exportRecording %.2f s\n", readS, exportS);
    std::fflush(stdout);

    EXPECT_LT(mb, rawMb * 1.05);
#if defined(NF_SANITIZED) || !defined(NDEBUG)
    EXPECT_LT(appendS, 120.0);  // instrumented or unoptimised: only a gross regression fails
#else
    EXPECT_LT(appendS, 20.0);
#endif
}

}  // namespace
}  // namespace nf::archive
