// Never confidently wrong (issue 12 D1): thousands of seeded mutations of one recording, as
// a CSV and as an .nfr (values, bytes and rows changed, rows deleted, duplicated, swapped,
// files cut short). Each mutated recording must be refused with a message, or marked invalid
// by the quality gate, or valid with its azimuth within 5 sigma of the clean recording's
// (its own sigma when larger: a recording cut short is a shorter session).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/find_pipeline.h"
#include "core/increment_guard.h"
#include "core/random.h"
#include "core/recording/binary_recording.h"
#include "core/recording/csv_recording.h"
#include "session.h"

namespace nf {
namespace {

constexpr int kCasesPerFormat = 1500;

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("nf_mut_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void spit(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
}

// A short, coarse recording (60 s at 100 Hz) keeps each case to a millisecond or two.
SimulationConfig baseConfig() {
    SimulationConfig c = test::paperSession(226.54, 60.0);
    c.instrument.sample_rate_hz = 100.0;
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.instrument.arw_rad_sqrt_s = c.gyro.arw_rad_sqrt_s;
    c.seed = 7;
    return c;
}

struct Tally {
    int refused = 0, invalid = 0, valid = 0, wrong = 0;
    std::vector<std::string> examples;
};

// Classify one mutated file against the clean result.
void judge(const std::string& path, const SimulationConfig& c, const FindResult& clean, const std::string& what,
           Tally& t) {
    PipelineRun run = runFinder(path, c.site, c.instrument, {}, 2);
    if (!run.error.empty()) {
        ++t.refused;
        return;
    }
    gateRun(run, c.site, c.instrument, QualityLimits{});
    if (!run.result.valid) {
        EXPECT_FALSE(run.result.problem.empty()) << what;
        ++t.invalid;
        return;
    }
    ++t.valid;
    // Confidently wrong: off by more than 5 times the sigma it claims. A recording cut short
    // is a shorter session with an honestly larger sigma; nothing claims less than the clean.
    const double sigma = std::max(clean.sigma_rad, run.result.sigma_rad);
    const double off = std::abs(std::remainder(run.result.azimuth_rad - clean.azimuth_rad, kTwoPi));
    if (off > 5.0 * sigma) {
        ++t.wrong;
        if (t.examples.size() < 10)
            t.examples.push_back(what + ": " + std::to_string(off / sigma) + " sigma off, ratio " +
                                 std::to_string(run.result.earthRateRatio));
    }
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t nl = text.find('\n', at);
        const std::size_t end = nl == std::string::npos ? text.size() : nl + 1;
        lines.push_back(text.substr(at, end - at));
        at = end;
    }
    return lines;
}

std::string joinLines(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l;
    return s;
}

TEST(RecordingMutation, CsvIsNeverConfidentlyWrong) {
    const SimulationConfig c = baseConfig();
    EpochBuilder builder(c.instrument.counts_per_turn);
    const std::vector<Epoch> epochs = builder.convert(simulate(c));
    const std::string path = tempPath("m.csv");
    ASSERT_EQ(writeCsvRecording(path, epochs), "");
    const std::string original = slurp(path);
    PipelineRun cleanRun = runFinder(path, c.site, c.instrument, {}, 2);
    gateRun(cleanRun, c.site, c.instrument, QualityLimits{});
    ASSERT_TRUE(cleanRun.result.valid) << cleanRun.result.problem;
    const FindResult clean = cleanRun.result;
    const std::vector<std::string> lines = splitLines(original);
    ASSERT_GT(lines.size(), 5000u);

    Random rng(20261217);
    Tally t;
    const char alphabet[] = "0123456789.-,e \n";
    for (int i = 0; i < kCasesPerFormat; ++i) {
        std::string bytes = original;
        std::vector<std::string> rows = lines;
        std::string what;
        const int kind = static_cast<int>(rng.uniform() * 7);
        const auto row = 1 + static_cast<std::size_t>(rng.uniform() * static_cast<double>(rows.size() - 1));
        switch (kind) {
        case 0: {  // one byte replaced by a CSV character
            const auto at = static_cast<std::size_t>(rng.uniform() * static_cast<double>(bytes.size()));
            bytes[at] = alphabet[static_cast<std::size_t>(rng.uniform() * (sizeof alphabet - 1))];
            what = "byte " + std::to_string(at);
            break;
        }
        case 1: {  // one pulses value replaced by a random count (up to 10^(1..7))
            const std::string& r = rows[row];
            const std::size_t comma = r.rfind(',');
            const long long v =
                static_cast<long long>(rng.uniform() * std::pow(10.0, 1 + static_cast<int>(rng.uniform() * 7)));
            rows[row] = r.substr(0, comma + 1) + std::to_string(rng.uniform() < 0.5 ? v : -v) + "\n";
            bytes = joinLines(rows);
            what = "pulses of row " + std::to_string(row);
            break;
        }
        case 2: {  // one angle digit changed
            const std::string& r = rows[row];
            const std::size_t first = r.find(','), second = r.rfind(',');
            std::string a = r.substr(first + 1, second - first - 1);
            const auto d = static_cast<std::size_t>(rng.uniform() * static_cast<double>(a.size()));
            if (a[d] >= '0' && a[d] <= '9') a[d] = static_cast<char>('0' + static_cast<int>(rng.uniform() * 10));
            rows[row] = r.substr(0, first + 1) + a + r.substr(second);
            bytes = joinLines(rows);
            what = "angle of row " + std::to_string(row);
            break;
        }
        case 3:  // rows deleted
            rows.erase(rows.begin() + static_cast<std::ptrdiff_t>(row),
                       rows.begin() + static_cast<std::ptrdiff_t>(std::min(
                                          rows.size(), row + 1 + static_cast<std::size_t>(rng.uniform() * 3))));
            bytes = joinLines(rows);
            what = "rows deleted at " + std::to_string(row);
            break;
        case 4:  // a row duplicated
            rows.insert(rows.begin() + static_cast<std::ptrdiff_t>(row), rows[row]);
            bytes = joinLines(rows);
            what = "row duplicated " + std::to_string(row);
            break;
        case 5:  // two rows swapped
            if (row + 1 < rows.size()) std::swap(rows[row], rows[row + 1]);
            bytes = joinLines(rows);
            what = "rows swapped " + std::to_string(row);
            break;
        default:  // cut short
            bytes.resize(static_cast<std::size_t>(rng.uniform() * static_cast<double>(bytes.size())));
            what = "truncated to " + std::to_string(bytes.size());
            break;
        }
        spit(path, bytes);
        judge(path, c, clean, what, t);
    }
    std::filesystem::remove(path);
    std::printf("CSV: %d refused, %d invalid, %d valid (%d confidently wrong)\n", t.refused, t.invalid, t.valid,
                t.wrong);
    for (const std::string& e : t.examples) ADD_FAILURE() << e;
    EXPECT_EQ(t.wrong, 0);
    EXPECT_GT(t.valid, 0);  // the test can fail: most small mutations still give a result
}

TEST(RecordingMutation, NfrIsNeverConfidentlyWrong) {
    const SimulationConfig c = baseConfig();
    const std::vector<Sample> samples = simulate(c);
    RecordingHeader header;
    header.source = "simulator";
    header.site = c.site;
    header.instrument = c.instrument;
    const std::string path = tempPath("m.nfr");
    ASSERT_EQ(writeBinaryRecording(path, header, samples), "");
    const std::string original = slurp(path);
    PipelineRun cleanRun = runFinder(path, c.site, c.instrument, {}, 1);
    gateRun(cleanRun, c.site, c.instrument, QualityLimits{});
    ASSERT_TRUE(cleanRun.result.valid) << cleanRun.result.problem;
    const FindResult clean = cleanRun.result;

    Random rng(17122026);
    Tally t;
    for (int i = 0; i < kCasesPerFormat; ++i) {
        std::vector<Sample> s = samples;
        std::string what;
        const int kind = static_cast<int>(rng.uniform() * 6);
        const auto at = static_cast<std::size_t>(rng.uniform() * static_cast<double>(s.size()));
        const auto bit = static_cast<std::uint32_t>(1u) << static_cast<int>(rng.uniform() * 32);
        bool raw = false;
        switch (kind) {
        case 0:  // a gyro counter: one bit, or a random value
            s[at].gyro_count = rng.uniform() < 0.5 ? s[at].gyro_count ^ bit : static_cast<std::uint32_t>(rng.next());
            what = "gyro counter of sample " + std::to_string(at);
            break;
        case 1:
            s[at].encoder_count ^= bit;
            what = "encoder counter of sample " + std::to_string(at);
            break;
        case 2:
            s[at].time_us ^= bit;
            what = "board time of sample " + std::to_string(at);
            break;
        case 3:
            s[at].sequence ^= bit;
            what = "sequence of sample " + std::to_string(at);
            break;
        case 4:  // samples deleted (a gap the sequence counter shows)
            s.erase(s.begin() + static_cast<std::ptrdiff_t>(at),
                    s.begin() + static_cast<std::ptrdiff_t>(
                                    std::min(s.size(), at + 1 + static_cast<std::size_t>(rng.uniform() * 50))));
            what = "samples deleted at " + std::to_string(at);
            break;
        default:  // a raw byte of the file (the block checksums should catch it)
            raw = true;
            what = "raw byte";
            break;
        }
        if (raw) {
            std::string bytes = original;
            const auto b = static_cast<std::size_t>(rng.uniform() * static_cast<double>(bytes.size()));
            bytes[b] = static_cast<char>(bytes[b] ^ static_cast<char>(bit & 0xFF ? bit & 0xFF : 1));
            spit(path, bytes);
            what += " " + std::to_string(b);
        } else {
            ASSERT_EQ(writeBinaryRecording(path, header, s), "");
        }
        judge(path, c, clean, what, t);
    }
    std::filesystem::remove(path);
    std::printf(".nfr: %d refused, %d invalid, %d valid (%d confidently wrong)\n", t.refused, t.invalid, t.valid,
                t.wrong);
    for (const std::string& e : t.examples) ADD_FAILURE() << e;
    EXPECT_EQ(t.wrong, 0);
    EXPECT_GT(t.valid, 0);
}

}  // namespace
}  // namespace nf
