// Whole-process guard for `northfinder-cli find` on a one-hour 1 kHz CSV (3.6 million rows):
// peak memory must stay bounded (the file is streamed, never held) and the run must stay
// fast. The published figure (best of 5, ~0.2 s) comes from tests/bench/find_csv_process.sh;
// this test only catches regressions, with a margin for a busy CI machine.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

std::string run(const std::string& command) {
    std::string out;
    if (FILE* p = popen(command.c_str(), "r")) {
        char buf[512];
        while (std::fgets(buf, sizeof buf, p)) out += buf;
        pclose(p);
    }
    return out;
}

TEST(FindCsvProcess, OneHourRecordingIsStreamedWithBoundedMemory) {
#ifdef NF_SANITIZED
    GTEST_SKIP() << "timing and memory are meaningless under the sanitizers";
#endif
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "nf_find_csv_process_test";
    fs::create_directories(dir);
    const std::string cli = std::string(NF_BIN_DIR) + "/northfinder-cli";
    const std::string csv = (dir / "hour.csv").string();
    ASSERT_EQ(
        std::system((cli + " simulate --duration 3600 --arw 0.003 --seed 7 --out " + csv + " >/dev/null").c_str()), 0);
    ASSERT_GT(fs::file_size(csv), 90u * 1000 * 1000);

    double bestSeconds = 1e9;
    long peakKb = 0;
    for (int i = 0; i < 3; ++i) {
        const std::string line = run("/usr/bin/time -f '%e %M' " + cli + " find " + csv +
                                     " --latitude 30 --json 2>&1 >/dev/null | tail -n 1");
        double seconds = 0;
        long kb = 0;
        ASSERT_EQ(std::sscanf(line.c_str(), "%lf %ld", &seconds, &kb), 2) << line;
        bestSeconds = std::min(bestSeconds, seconds);
        peakKb = std::max(peakKb, kb);
    }
    std::printf("find on a one-hour CSV: best %.2f s, peak %ld MB\n", bestSeconds, peakKb / 1024);
    EXPECT_LE(peakKb, 100 * 1024);  // the bound: <= 100 MB peak
    EXPECT_LE(bestSeconds, 1.0);    // target 0.35 s; generous margin against CI load
    fs::remove_all(dir);
}

}  // namespace
