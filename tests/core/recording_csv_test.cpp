#include "core/recording/csv_recording.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "core/constants.h"

namespace {

namespace fs = std::filesystem;

class Collect : public nf::EpochSink {
public:
    void consume(std::span<const nf::Epoch> epochs) override {
        ++batches;
        maxBatch = std::max(maxBatch, epochs.size());
        received.insert(received.end(), epochs.begin(), epochs.end());
    }
    std::vector<nf::Epoch> received;
    std::size_t batches = 0, maxBatch = 0;
};

struct Parsed {
    nf::CsvReadResult result;
    int chunks = 0;
    std::vector<std::unique_ptr<Collect>> sinks;

    /// The epochs in file order with the seed rule applied (the first epoch of every
    /// chunk after the first repeats the previous chunk's last row).
    std::vector<nf::Epoch> joined() const {
        std::vector<nf::Epoch> all;
        for (std::size_t k = 0; k < sinks.size(); ++k) {
            const auto& v = sinks[k]->received;
            all.insert(all.end(), v.begin() + (k > 0 && !v.empty() ? 1 : 0), v.end());
        }
        return all;
    }
};

Parsed parse(const std::string& path, int threads) {
    Parsed p;
    p.result = nf::readCsvRecording(
        path, threads,
        [&](int) {
            p.sinks.push_back(std::make_unique<Collect>());
            return p.sinks.back().get();
        },
        &p.chunks);
    return p;
}

/// The line number in a "PATH:LINE: what" message, or 0.
std::uint64_t errorLine(const std::string& error, const std::string& path) {
    if (error.rfind(path + ":", 0) != 0) return 0;
    std::uint64_t line = 0;
    const char* b = error.data() + path.size() + 1;
    const auto r = std::from_chars(b, error.data() + error.size(), line);
    return (r.ec == std::errc{} && *r.ptr == ':') ? line : 0;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool sameEpochs(const std::vector<nf::Epoch>& a, const std::vector<nf::Epoch>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!sameBits(a[i].time_s, b[i].time_s) || !sameBits(a[i].angle_rad, b[i].angle_rad) ||
            a[i].pulses != b[i].pulses)
            return false;
    return true;
}

/// Fixed-width rows "T.TTTTTT,AAA.AAAAAAAAA,PP" so the byte position of a row is known.
std::string row(std::size_t i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%011.6f,%013.9f,%02d\n", 1000.0 + static_cast<double>(i) * 1e-3,
                  std::fmod(static_cast<double>(i) * 0.01 + 1e-9 * static_cast<double>(i % 977), 360.0),
                  static_cast<int>(30 + i % 17));
    return buf;
}

/// The row starting at `at` (a row() line) with its angle moved by `deg`, same width.
std::string shiftAngle(std::string text, std::size_t at, double deg) {
    double angle = 0.0;
    std::from_chars(text.data() + at + 12, text.data() + at + 25, angle);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%013.9f", std::fmod(angle + deg, 360.0));
    return text.replace(at + 12, 13, buf);
}

std::string bigCsv(std::size_t rows) {
    std::string text = "# generated\ntime_s,angle_deg,pulses\n";
    text.reserve(rows * 30 + 64);
    for (std::size_t i = 0; i < rows; ++i) text += row(i);
    return text;
}

constexpr int kHeaderLines = 2;  // of bigCsv

class CsvTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               ("nf_csv_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string file(const std::string& name, std::string_view content) const {
        const std::string path = (dir_ / name).string();
        // Unlink rather than truncate: ext4 flushes a file truncated to zero and rewritten
        // (auto_da_alloc), which would make the randomised loops disk-bound.
        fs::remove(path);
        std::ofstream(path, std::ios::binary).write(content.data(), static_cast<std::streamsize>(content.size()));
        return path;
    }

    /// Reads text and expects an error at `line` that mentions `what`.
    void expectError(std::string_view text, std::uint64_t line, const std::string& what, int threads = 1) {
        const std::string path = file("bad.csv", text);
        const Parsed p = parse(path, threads);
        ASSERT_FALSE(p.result.ok()) << "accepted: " << text.substr(0, 200);
        EXPECT_EQ(errorLine(p.result.error, path), line) << p.result.error;
        EXPECT_NE(p.result.error.find(what), std::string::npos) << p.result.error;
    }

    fs::path dir_;
};

// ---- round trip and format -----------------------------------------------------------------

TEST_F(CsvTest, WriteThenReadRoundTripsWithinPrintingPrecision) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> angle(-50.0, 50.0);  // rad: wraps many times
    std::uniform_int_distribution<std::int64_t> pulses(-100000, 100000);
    std::vector<nf::Epoch> epochs(5000);
    for (std::size_t i = 0; i < epochs.size(); ++i)
        // 0.6 s apart: random angles are then legal steps (under 0.5 s they are impossible jumps).
        epochs[i] = {-2.5 + 0.6 * static_cast<double>(i) + (i % 7 == 0 ? 1e-4 : 0.0), angle(rng), pulses(rng)};
    epochs[0].pulses = 0;
    epochs[3].pulses = std::numeric_limits<std::int64_t>::min();
    epochs[4].pulses = std::numeric_limits<std::int64_t>::max();
    epochs[5].angle_rad = nf::kTwoPi - 1e-15;  // must not print as 360.000000000

    const std::string path = (dir_ / "rt.csv").string();
    ASSERT_EQ(nf::writeCsvRecording(path, epochs), "");
    const Parsed p = parse(path, 1);
    ASSERT_TRUE(p.result.ok()) << p.result.error;
    const std::vector<nf::Epoch> back = p.joined();
    ASSERT_EQ(back.size(), epochs.size());
    EXPECT_EQ(p.result.rows, epochs.size());
    for (std::size_t i = 0; i < epochs.size(); ++i) {
        EXPECT_NEAR(back[i].time_s, epochs[i].time_s, 5.01e-7) << i;
        const double d = std::remainder(back[i].angle_rad - epochs[i].angle_rad, nf::kTwoPi);
        EXPECT_NEAR(d, 0.0, 1e-11) << i;
        EXPECT_GE(back[i].angle_rad, 0.0);
        EXPECT_LT(back[i].angle_rad, nf::kTwoPi);
        EXPECT_EQ(back[i].pulses, epochs[i].pulses) << i;
    }
    EXPECT_NEAR(p.result.first_time_s, epochs.front().time_s, 5.01e-7);
    EXPECT_NEAR(p.result.last_time_s, epochs.back().time_s, 5.01e-7);
    EXPECT_NEAR(p.result.min_dt_s, 0.5999, 2e-6);
    EXPECT_NEAR(p.result.max_dt_s, 0.6001, 2e-6);
}

TEST_F(CsvTest, WriterUsesTheDocumentedFormat) {
    const std::vector<nf::Epoch> epochs = {
        {0.0, 0.0, 0}, {0.001, 90.0 * nf::kDegToRad, -38}, {1234.567, -1.0 * nf::kDegToRad, 38}};
    const std::string path = (dir_ / "fmt.csv").string();
    ASSERT_EQ(nf::writeCsvRecording(path, epochs), "");
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text,
              "time_s,angle_deg,pulses\n"
              "0.000000,0.000000000,0\n"
              "0.001000,90.000000000,-38\n"
              "1234.567000,359.000000000,38\n");
}

TEST_F(CsvTest, WriterRefusesNonFiniteValues) {
    const std::vector<nf::Epoch> epochs = {{0.0, 0.0, 0}, {NAN, 0.0, 0}};
    const std::string error = nf::writeCsvRecording((dir_ / "nan.csv").string(), epochs);
    EXPECT_NE(error.find("epoch 1"), std::string::npos) << error;
}

TEST_F(CsvTest, WriterReportsUnwritablePath) {
    const std::vector<nf::Epoch> epochs = {{0.0, 0.0, 0}};
    EXPECT_NE(nf::writeCsvRecording((dir_ / "no" / "such" / "dir.csv").string(), epochs), "");
}

TEST_F(CsvTest, AcceptsCommentsCrLfBomAndTrailingBlankLines) {
    const std::string expected = "1.5,10,0\n2.5,20,7\n";
    const std::vector<std::string> variants = {
        "time_s,angle_deg,pulses\n1.5,10,0\n2.5,20,7\n",
        "time_s,angle_deg,pulses\n1.5,10,0\n2.5,20,7",  // no final newline
        "time_s,angle_deg,pulses\r\n1.5,10,0\r\n2.5,20,7\r\n",
        "time_s,angle_deg,pulses\r\n1.5,10,0\r\n2.5,20,7",
        "# a comment\n#another,with,commas\ntime_s,angle_deg,pulses\n1.5,10,0\n2.5,20,7\n",
        "\xEF\xBB\xBFtime_s,angle_deg,pulses\n1.5,10,0\n2.5,20,7\n",
        "time_s,angle_deg,pulses\n1.5,10,0\n2.5,20,7\n\n\n",
        "time_s,angle_deg,pulses\n1.5,10,0\n2.5,20,7\r\n\r\n\n",
        "time_s,angle_deg,pulses\n1.5,1e1,0\n2.5,2.0e+01,7\n",
    };
    for (const std::string& text : variants) {
        const Parsed p = parse(file("v.csv", text), 4);
        ASSERT_TRUE(p.result.ok()) << p.result.error << " for " << text;
        EXPECT_EQ(p.chunks, 1);
        const auto e = p.joined();
        ASSERT_EQ(e.size(), 2u) << text;
        EXPECT_EQ(e[0].time_s, 1.5);
        EXPECT_DOUBLE_EQ(e[0].angle_rad, 10.0 * nf::kDegToRad);
        EXPECT_EQ(e[0].pulses, 0);
        EXPECT_EQ(e[1].time_s, 2.5);
        EXPECT_DOUBLE_EQ(e[1].angle_rad, 20.0 * nf::kDegToRad);
        EXPECT_EQ(e[1].pulses, 7);
        EXPECT_EQ(p.result.rows, 2u);
        EXPECT_EQ(p.result.first_time_s, 1.5);
        EXPECT_EQ(p.result.last_time_s, 2.5);
        EXPECT_EQ(p.result.min_dt_s, 1.0);
        EXPECT_EQ(p.result.max_dt_s, 1.0);
    }
}

TEST_F(CsvTest, KeepsUnwrappedAnglesAndNegativeValuesAsGiven) {
    const Parsed p = parse(file("u.csv", "time_s,angle_deg,pulses\n-1,-720.5,0\n0,1080.25,-5\n"), 1);
    ASSERT_TRUE(p.result.ok()) << p.result.error;
    const auto e = p.joined();
    ASSERT_EQ(e.size(), 2u);
    EXPECT_DOUBLE_EQ(e[0].angle_rad, -720.5 * nf::kDegToRad);
    EXPECT_DOUBLE_EQ(e[1].angle_rad, 1080.25 * nf::kDegToRad);
    EXPECT_EQ(e[1].pulses, -5);
}

TEST_F(CsvTest, SingleRowHasZeroTimeSteps) {
    const Parsed p = parse(file("one.csv", "time_s,angle_deg,pulses\n3,4,5\n"), 2);
    ASSERT_TRUE(p.result.ok()) << p.result.error;
    EXPECT_EQ(p.result.rows, 1u);
    EXPECT_EQ(p.result.min_dt_s, 0.0);
    EXPECT_EQ(p.result.max_dt_s, 0.0);
}

// ---- chunking ------------------------------------------------------------------------------

TEST_F(CsvTest, OneTwoAndFourThreadsGiveIdenticalEpochs) {
    const std::string path = file("big.csv", bigCsv(200000));  // ~5.6 MB
    const Parsed one = parse(path, 1);
    ASSERT_TRUE(one.result.ok()) << one.result.error;
    ASSERT_EQ(one.chunks, 1);
    const std::vector<nf::Epoch> reference = one.joined();
    ASSERT_EQ(reference.size(), 200000u);
    EXPECT_LE(one.sinks[0]->maxBatch, 4096u);
    EXPECT_GE(one.sinks[0]->batches, 200000u / 4096u);

    for (int threads : {2, 3, 4}) {
        const Parsed p = parse(path, threads);
        ASSERT_TRUE(p.result.ok()) << p.result.error;
        EXPECT_EQ(p.chunks, threads);
        ASSERT_EQ(p.sinks.size(), static_cast<std::size_t>(threads));
        EXPECT_TRUE(sameEpochs(p.joined(), reference)) << threads << " threads";
        for (std::size_t k = 1; k < p.sinks.size(); ++k) {
            const auto& prev = p.sinks[k - 1]->received;
            const auto& cur = p.sinks[k]->received;
            ASSERT_FALSE(cur.empty());
            EXPECT_TRUE(sameEpochs({cur.front()}, {prev.back()})) << "seed of chunk " << k;
        }
        EXPECT_EQ(p.result.rows, one.result.rows);
        EXPECT_EQ(p.result.first_time_s, one.result.first_time_s);
        EXPECT_EQ(p.result.last_time_s, one.result.last_time_s);
        EXPECT_EQ(p.result.min_dt_s, one.result.min_dt_s);
        EXPECT_EQ(p.result.max_dt_s, one.result.max_dt_s);
    }
}

TEST_F(CsvTest, SmallFilesUseOneChunk) {
    const Parsed p = parse(file("small.csv", bigCsv(1000)), 8);
    ASSERT_TRUE(p.result.ok()) << p.result.error;
    EXPECT_EQ(p.chunks, 1);
}

TEST_F(CsvTest, NullSinksAreAllowed) {
    const std::string path = file("big.csv", bigCsv(100000));
    const nf::CsvReadResult r = nf::readCsvRecording(path, 2, [](int) { return nullptr; });
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.rows, 100000u);
}

// An error planted at every row around the chunk boundary (the middle of a fixed-width file)
// must be reported identically, global line included, by 1 and by 2 threads.
TEST_F(CsvTest, ErrorsNearAndAfterTheChunkBoundaryReportGlobalLines) {
    constexpr std::size_t kRows = 120000;  // ~3.4 MB: two chunks
    const std::string good = bigCsv(kRows);
    const std::size_t headerBytes = good.find('\n', good.find('\n') + 1) + 1;
    const std::size_t rowBytes = row(0).size();
    const std::size_t middle = kRows / 2;

    struct Plant {
        const char* name;
        std::string (*apply)(std::string, std::size_t at);
        const char* what;
        int lineShift;  // where the error is reported relative to the planted row
    };
    const Plant plants[] = {
        {"time repeats",
         [](std::string t, std::size_t at) { return t.replace(at, 11, t.substr(t.rfind('\n', at - 2) + 1, 11)); },
         "not strictly increasing", 0},
        {"blank line", [](std::string t, std::size_t at) { return t.insert(at, "\n"); }, "blank line", 0},
        {"garbage field", [](std::string t, std::size_t at) { return t.replace(at + 12, 3, "x.y"); },
         "column angle_deg", 0},
        {"long line", [](std::string t, std::size_t at) { return t.insert(at, std::string(5000, '1') + ",1,1\n"); },
         "longer than", 0},
        // One row's angle or time moved: a spike of 90 or 180 deg, a 1000 s gap.
        {"90 deg spike", [](std::string t, std::size_t at) { return shiftAngle(t, at, 90.0); },
         "the table angle jumps by 90.010\u00B0 in one sample of 0.001 s", 0},
        {"180 deg spike", [](std::string t, std::size_t at) { return shiftAngle(t, at, 180.0); },
         "the table angle jumps by 179.990\u00B0", 0},
        {"1000 s gap", [](std::string t, std::size_t at) { return t.replace(at, 1, "2"); }, "a gap of 1000 s in time_s",
         0},
    };
    for (const Plant& plant : plants) {
        for (std::size_t r = middle - 3; r <= middle + 3; ++r) {
            const std::size_t at = headerBytes + r * rowBytes;
            const std::string path = file("planted.csv", plant.apply(good, at));
            const Parsed one = parse(path, 1);
            const Parsed two = parse(path, 2);
            ASSERT_FALSE(one.result.ok()) << plant.name;
            EXPECT_EQ(two.chunks, 2);
            EXPECT_EQ(two.result.error, one.result.error) << plant.name << " at row " << r;
            EXPECT_EQ(errorLine(one.result.error, path),
                      kHeaderLines + r + 1 + static_cast<std::size_t>(plant.lineShift))
                << one.result.error;
            EXPECT_NE(one.result.error.find(plant.what), std::string::npos) << one.result.error;
        }
    }
}

TEST_F(CsvTest, ErrorInSecondChunkReportsGlobalLine) {
    constexpr std::size_t kRows = 150000;
    std::string text = bigCsv(kRows);
    const std::size_t headerBytes = text.find('\n', text.find('\n') + 1) + 1;
    const std::size_t bad = 140000;  // well inside the last chunk
    text.replace(headerBytes + bad * row(0).size() + 26, 1, "?");
    const std::string path = file("second.csv", text);
    for (int threads : {1, 2, 4}) {
        const Parsed p = parse(path, threads);
        ASSERT_FALSE(p.result.ok());
        EXPECT_EQ(errorLine(p.result.error, path), kHeaderLines + bad + 1) << p.result.error;
        EXPECT_NE(p.result.error.find("column pulses"), std::string::npos) << p.result.error;
    }
}

TEST_F(CsvTest, FirstErrorInFileOrderWinsAcrossChunks) {
    constexpr std::size_t kRows = 150000;
    std::string text = bigCsv(kRows);
    const std::size_t headerBytes = text.find('\n', text.find('\n') + 1) + 1;
    const std::size_t rowBytes = row(0).size();
    text.replace(headerBytes + 140000 * rowBytes, 1, "#");    // last chunk
    text.replace(headerBytes + 100 * rowBytes + 12, 1, "z");  // first chunk
    const std::string path = file("two.csv", text);
    for (int threads : {1, 2, 4}) {
        const Parsed p = parse(path, threads);
        ASSERT_FALSE(p.result.ok());
        EXPECT_EQ(errorLine(p.result.error, path), kHeaderLines + 100 + 1) << p.result.error;
        EXPECT_NE(p.result.error.find("column angle_deg"), std::string::npos) << p.result.error;
    }
}

// ---- each error kind -----------------------------------------------------------------------

TEST_F(CsvTest, EmptyFile) { expectError("", 1, "empty file"); }

TEST_F(CsvTest, MissingFile) {
    const Parsed p = parse((dir_ / "nope.csv").string(), 1);
    EXPECT_NE(p.result.error.find("cannot open"), std::string::npos) << p.result.error;
}

TEST_F(CsvTest, DirectoryAndFifoAreRefusedWithoutBlocking) {
    EXPECT_NE(parse(dir_.string(), 1).result.error.find("not a regular file"), std::string::npos);
    const std::string fifo = (dir_ / "fifo.csv").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(parse(fifo, 1).result.error.find("not a regular file"), std::string::npos);
}

TEST_F(CsvTest, HeaderErrors) {
    expectError("1.0,2.0,3\n", 1, "missing or wrong header");
    expectError("# only\n# comments\n", 3, "missing header");
    expectError("angle_deg,time_s,pulses\n1,2,3\n", 1, "found 'angle_deg,time_s,pulses'");
    expectError("# c\ntime_s,angle_deg\n1,2\n", 2, "expected 'time_s,angle_deg,pulses'");
    expectError("time_s, angle_deg, pulses\n1,2,3\n", 1, "wrong header");
    expectError("\ntime_s,angle_deg,pulses\n1,2,3\n", 1, "wrong header");
}

TEST_F(CsvTest, NoDataRows) {
    expectError("time_s,angle_deg,pulses\n", 2, "no data rows");
    expectError("# c\ntime_s,angle_deg,pulses", 3, "no data rows");
    expectError("time_s,angle_deg,pulses\r\n\r\n\n", 2, "no data rows");
}

TEST_F(CsvTest, ColumnCount) {
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,3\n", 3, "expected 3 columns");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,3,4,5\n", 3, "found 4");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,3,4,\n", 3, "found 4");
}

TEST_F(CsvTest, NonNumericFieldsNameTheColumn) {
    expectError("time_s,angle_deg,pulses\nabc,2,3\n", 2, "column time_s: not a number");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,abc,3\n", 3, "column angle_deg: not a number");
    expectError("time_s,angle_deg,pulses\n1,2,x\n", 2, "column pulses: not an integer");
    expectError("time_s,angle_deg,pulses\n1,2,3.5\n", 2, "column pulses: not an integer");
    expectError("time_s,angle_deg,pulses\n1,,3\n", 2, "column angle_deg: empty field");
    expectError("time_s,angle_deg,pulses\n 1,2,3\n", 2, "column time_s");
    expectError("time_s,angle_deg,pulses\n+1,2,3\n", 2, "column time_s");
    expectError("time_s,angle_deg,pulses\n1,2,99999999999999999999\n", 2, "column pulses: number out of range");
    expectError("time_s,angle_deg,pulses\n1,1e999,3\n", 2, "column angle_deg: number out of range");
}

TEST_F(CsvTest, NonFiniteFieldsNameTheColumn) {
    expectError("time_s,angle_deg,pulses\nnan,2,3\n", 2, "column time_s: not a finite number");
    expectError("time_s,angle_deg,pulses\n1,inf,3\n", 2, "column angle_deg: not a finite number");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,-infinity,3\n", 3, "column angle_deg: not a finite number");
}

TEST_F(CsvTest, TrailingGarbage) {
    expectError("time_s,angle_deg,pulses\n1,2,3x\n", 2, "column pulses: trailing characters");
    expectError("time_s,angle_deg,pulses\n1,2.5.5,3\n", 2, "column angle_deg: trailing characters");
    expectError("time_s,angle_deg,pulses\n1s,2,3\n", 2, "column time_s: trailing characters");
    expectError("time_s,angle_deg,pulses\n1,2,3 \n", 2, "column pulses: trailing characters");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,3,4\n\x01\x02garbage", 4, "expected 3 columns");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,3,4\r5,6,7\n", 3, "expected 3 columns");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,3,4\r\r\n", 3, "column pulses: trailing characters");
}

TEST_F(CsvTest, TimeMustStrictlyIncrease) {
    expectError("time_s,angle_deg,pulses\n1,2,3\n1,2,3\n", 3, "time_s not strictly increasing");
    expectError("time_s,angle_deg,pulses\n1,2,3\n2,2,3\n1.5,2,3\n", 4, "(1.5 after 2)");
}

/// A 1 kHz recording from t = 1000 s turning at 10 deg/s, `rows` rows, angle wrapped, with
/// `edit` applied to row i's (time, angle) before printing. Fixed-width rows (as long as the
/// time stays in [1000, 10000) s), so that an edit does not move the chunk boundary.
template <class Edit>
std::string turningCsv(std::size_t rows, Edit edit) {
    std::string text = "time_s,angle_deg,pulses\n";
    for (std::size_t i = 0; i < rows; ++i) {
        double t = 1000.0 + static_cast<double>(i) * 1e-3, a = static_cast<double>(i) * 0.01;
        edit(i, t, a);
        char buf[64];
        std::snprintf(buf, sizeof buf, "%011.6f,%013.9f,38\n", t, std::fmod(std::fmod(a, 360.0) + 360.0, 360.0));
        text += buf;
    }
    return text;
}

// Rows 0.. are file lines 2..: the row index i is line i + 2.
TEST_F(CsvTest, AnAngleJumpIsRefusedNamingItsRow) {
    expectError(turningCsv(40000, [](std::size_t i, double&, double& a) { a += i >= 19999 ? 90.0 : 0.0; }), 20001,
                "the table angle jumps by 90.010\u00B0 in one sample of 0.001 s (at most 0.370\u00B0 at this "
                "sample interval)");
}

TEST_F(CsvTest, AnAngleSpikeIsRefusedNamingItsRow) {
    expectError(turningCsv(40000, [](std::size_t i, double&, double& a) { a += i == 19999 ? 180.0 : 0.0; }), 20001,
                "the table angle jumps by 179.990\u00B0");
}

TEST_F(CsvTest, ATimeGapBeyondTheLimitIsRefusedNamingItsRow) {
    expectError(turningCsv(40000, [](std::size_t i, double& t, double&) { t += i >= 19999 ? 1000.0 : 0.0; }), 20001,
                "a gap of 1000 s in time_s (at most 10 s between rows; split the recording there)");
    expectError(turningCsv(100, [](std::size_t i, double& t, double&) { t += i >= 50 ? 10.01 : 0.0; }), 52,
                "a gap of 10.011 s");
}

TEST_F(CsvTest, JumpSpikeAndGapAtTheChunkSeamNameTheirRowWithTwoThreads) {
    // ~3.2 MB: two chunks. The row that starts chunk 2 is only compared with chunk 1's last
    // row after the parallel part; find it from where its sink's epochs begin.
    constexpr std::size_t kRows = 120000;
    const Parsed clean = parse(file("clean.csv", turningCsv(kRows, [](std::size_t, double&, double&) {})), 2);
    ASSERT_TRUE(clean.result.ok()) << clean.result.error;
    ASSERT_EQ(clean.chunks, 2);
    const auto seam = static_cast<std::size_t>(std::llround((clean.sinks[1]->received[1].time_s - 1000.0) * 1e3));
    ASSERT_GT(seam, 1000u);
    struct Case {
        const char* name;
        std::size_t from, to;  // rows edited
        double dt, dAngle;
        const char* what;
    };
    const Case cases[] = {
        {"jump", seam, kRows, 0.0, 90.0, "the table angle jumps by 90.010\u00B0"},
        {"spike", seam, seam + 1, 0.0, 180.0, "the table angle jumps by 179.990\u00B0"},
        {"gap", seam, kRows, 1000.0, 0.0, "a gap of 1000 s in time_s"},
        {"spike before the seam", seam - 1, seam, 0.0, 180.0, "the table angle jumps by 179.990\u00B0"},
    };
    for (const Case& c : cases) {
        const std::string path = file("seam.csv", turningCsv(kRows, [&](std::size_t i, double& t, double& a) {
                                          if (i >= c.from && i < c.to) t += c.dt, a += c.dAngle;
                                      }));
        const Parsed two = parse(path, 2);
        ASSERT_EQ(two.chunks, 2) << c.name;
        EXPECT_EQ(errorLine(two.result.error, path), c.from + 2) << c.name << ": " << two.result.error;
        EXPECT_NE(two.result.error.find(c.what), std::string::npos) << c.name << ": " << two.result.error;
        EXPECT_EQ(parse(path, 1).result.error, two.result.error) << c.name;
    }
}

TEST_F(CsvTest, LegalStepsAreAcceptedAsGaps) {
    // Lost rows (a 5 s gap, the table moving 50 deg meanwhile), a wrap from 359.99 to 0, an
    // unwrapped angle, and a 10 Hz file at 300 deg/s: all ordinary steps.
    const std::string lost = turningCsv(40000, [](std::size_t i, double& t, double& a) {
        if (i >= 20000) t += 5.0, a += 50.0;
    });
    const Parsed p = parse(file("lost.csv", lost), 1);
    ASSERT_TRUE(p.result.ok()) << p.result.error;
    EXPECT_NEAR(p.result.max_dt_s, 5.001, 1e-6);
    const Parsed wrap = parse(file("w.csv", "time_s,angle_deg,pulses\n0,359.995,0\n0.001,0.005,3\n"), 1);
    EXPECT_TRUE(wrap.result.ok()) << wrap.result.error;
    const Parsed unwrapped = parse(file("u.csv", "time_s,angle_deg,pulses\n0,-0.005,0\n0.001,0.005,3\n"), 1);
    EXPECT_TRUE(unwrapped.result.ok()) << unwrapped.result.error;
    const Parsed slow = parse(file("s.csv", "time_s,angle_deg,pulses\n0,0,0\n0.1,30,3\n0.2,60,3\n0.3,90,3\n"), 1);
    EXPECT_TRUE(slow.result.ok()) << slow.result.error;
    // The same 30 deg steps at 100 Hz are three times too fast.
    expectError("time_s,angle_deg,pulses\n0,0,0\n0.01,30,3\n", 3, "at most 3.610\u00B0");
}

TEST_F(CsvTest, BlankLineInsideTheData) {
    expectError("time_s,angle_deg,pulses\n1,2,3\n\n\n2,2,3\n", 3, "blank line inside the data");
    expectError("time_s,angle_deg,pulses\n1,2,3\n\r\n2,2,3\n", 3, "blank line");
}

TEST_F(CsvTest, CommentAfterHeader) {
    expectError("time_s,angle_deg,pulses\n1,2,3\n# late\n", 3, "comment lines are allowed only before the header");
}

TEST_F(CsvTest, LineLongerThan4KiB) {
    const std::string longRow = "1," + std::string(4100, '2') + ",3\n";
    expectError("time_s,angle_deg,pulses\n0,1,2\n" + longRow, 3, "longer than 4096 bytes");
    expectError("time_s,angle_deg,pulses\n0,1,2\n" + longRow.substr(0, longRow.size() - 1), 3, "longer than");
    expectError("#" + std::string(5000, 'c') + "\ntime_s,angle_deg,pulses\n1,2,3\n", 1, "longer than");
    // Exactly 4096 bytes of content (plus CR) is still fine.
    std::string edge = "1," + std::string(4092, '0') + ",3";
    ASSERT_EQ(edge.size(), 4096u);
    const Parsed p = parse(file("edge.csv", "time_s,angle_deg,pulses\r\n" + edge + "\r\n"), 1);
    EXPECT_TRUE(p.result.ok()) << p.result.error;
}

// ---- randomised inputs ---------------------------------------------------------------------

/// An independent, deliberately naive statement of the format rules (whole file in memory,
/// split on '\n'), used as the oracle for the randomised tests.
struct Reference {
    bool ok = false;
    std::uint64_t errorLine = 0;
    std::vector<nf::Epoch> epochs;
};

bool referenceField(std::string_view f, bool integer, double& d, std::int64_t& n) {
    const char* b = f.data();
    const char* e = b + f.size();
    if (f.empty()) return false;
    if (integer) {
        const auto r = std::from_chars(b, e, n);
        return r.ec == std::errc{} && r.ptr == e;
    }
    const auto r = std::from_chars(b, e, d);
    return r.ec == std::errc{} && r.ptr == e && std::isfinite(d);
}

/// The documented step rule in degrees: time increases by at most 10 s, and the angle, taken
/// the short way round, by at most 360 deg/s * dt + 0.01 deg while that is under half a turn.
bool referenceStep(double t0, double deg0, double t1, double deg1) {
    const double dt = t1 - t0;
    if (!(dt > 0.0) || dt > 10.0) return false;
    const double limit = 360.0 * dt + 0.01;
    if (limit >= 180.0) return true;
    double d = std::fmod(std::fabs(deg1 - deg0), 360.0);
    d = std::min(d, 360.0 - d);
    return d <= limit;
}

Reference referenceParse(std::string text) {
    Reference ref;
    if (text.empty()) {
        ref.errorLine = 1;
        return ref;
    }
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    std::vector<std::string_view> lines;
    std::string_view all(text);
    while (!all.empty()) {
        const std::size_t nl = all.find('\n');
        std::string_view line = all.substr(0, nl);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        all = nl == std::string_view::npos ? std::string_view() : all.substr(nl + 1);
    }
    std::size_t i = 0;
    for (;; ++i) {
        if (i == lines.size()) {
            ref.errorLine = i + 1;
            return ref;
        }
        if (lines[i].size() > 4096) {
            ref.errorLine = i + 1;
            return ref;
        }
        if (!lines[i].empty() && lines[i][0] == '#') continue;
        if (lines[i] != "time_s,angle_deg,pulses") {
            ref.errorLine = i + 1;
            return ref;
        }
        break;
    }
    const std::size_t headerLines = i + 1;
    std::size_t blankStart = 0;
    double previousDeg = 0.0;
    for (i = headerLines; i < lines.size(); ++i) {
        const std::string_view line = lines[i];
        if (line.empty()) {
            if (blankStart == 0) blankStart = i + 1;
            continue;
        }
        if (blankStart != 0 || line.size() > 4096) {
            ref.errorLine = blankStart != 0 ? blankStart : i + 1;
            return ref;
        }
        const std::size_t c1 = line.find(','), c2 = c1 == std::string_view::npos ? c1 : line.find(',', c1 + 1);
        nf::Epoch e;
        double angleDeg = 0.0;
        std::int64_t unused = 0;
        double unusedD = 0.0;
        if (c2 == std::string_view::npos || line.find(',', c2 + 1) != std::string_view::npos ||
            !referenceField(line.substr(0, c1), false, e.time_s, unused) ||
            !referenceField(line.substr(c1 + 1, c2 - c1 - 1), false, angleDeg, unused) ||
            !referenceField(line.substr(c2 + 1), true, unusedD, e.pulses) ||
            (!ref.epochs.empty() && !referenceStep(ref.epochs.back().time_s, previousDeg, e.time_s, angleDeg))) {
            ref.errorLine = i + 1;
            return ref;
        }
        e.angle_rad = angleDeg * nf::kDegToRad;
        previousDeg = angleDeg;
        ref.epochs.push_back(e);
    }
    if (ref.epochs.empty()) {
        ref.errorLine = headerLines + 1;
        return ref;
    }
    ref.ok = true;
    return ref;
}

std::string mutate(std::string text, std::mt19937& rng) {
    static const std::string alphabet = "0123456789,.-+eE\n\r# xnaif\t";
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    const std::size_t edits = 1 + pick(4);
    for (std::size_t k = 0; k < edits; ++k) {
        const std::size_t at = text.empty() ? 0 : pick(text.size() + 1);
        const char c = pick(4) == 0 ? static_cast<char>(pick(256)) : alphabet[pick(alphabet.size())];
        switch (pick(6)) {
        case 0:
            if (at < text.size()) text[at] = c;
            break;
        case 1: text.insert(at, 1, c); break;
        case 2:
            if (at < text.size()) text.erase(at, 1 + pick(3));
            break;
        case 3: text.resize(std::min(text.size(), at)); break;  // truncation
        case 4:
            if (at < text.size()) text[at] = static_cast<char>(text[at] ^ (1 << pick(8)));
            break;
        default: text.insert(at, "\n"); break;
        }
    }
    return text;
}

std::string randomGarbage(std::mt19937& rng) {
    std::string s(std::uniform_int_distribution<std::size_t>(0, 300)(rng), '\0');
    for (char& c : s) c = static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
    return std::uniform_int_distribution<int>(0, 1)(rng) ? "time_s,angle_deg,pulses\n" + s : s;
}

TEST_F(CsvTest, RandomisedInputsNeverCrashAndAgreeWithTheReference) {
    std::string base = "# randomised\r\ntime_s,angle_deg,pulses\r\n";
    for (std::size_t i = 0; i < 30; ++i) base += row(i);
    const std::string path = (dir_ / "fuzz.csv").string();
    std::mt19937 rng(20261213);
    int accepted = 0;
    for (int iteration = 0; iteration < 6000; ++iteration) {
        const std::string text = iteration % 10 == 9 ? randomGarbage(rng) : mutate(base, rng);
        file("fuzz.csv", text);
        const Parsed p = parse(path, 1 + iteration % 3);
        const Reference ref = referenceParse(text);
        ASSERT_EQ(p.result.ok(), ref.ok) << "iteration " << iteration << ": " << p.result.error;
        if (ref.ok) {
            ++accepted;
            ASSERT_TRUE(sameEpochs(p.joined(), ref.epochs)) << "iteration " << iteration;
            ASSERT_EQ(p.result.rows, ref.epochs.size());
        } else {
            ASSERT_EQ(errorLine(p.result.error, path), ref.errorLine)
                << "iteration " << iteration << ": " << p.result.error;
        }
    }
    EXPECT_GT(accepted, 100);  // the mutations must also produce valid files sometimes
}

// The same oracle on files large enough to be split, so chunk boundaries meet mutations.
TEST_F(CsvTest, RandomisedMultiChunkFilesAgreeAcrossThreadCounts) {
    const std::string base = bigCsv(80000);  // ~2.2 MB: up to 2 chunks
    const std::string path = (dir_ / "fuzz_big.csv").string();
    std::mt19937 rng(99);
    for (int iteration = 0; iteration < 12; ++iteration) {
        std::string text = base;
        for (int k = 0; k < 2; ++k) {
            // Mutate near the middle, where the chunk boundary falls.
            const std::size_t at = text.size() / 2 - 200 + std::uniform_int_distribution<std::size_t>(0, 400)(rng);
            std::string piece = text.substr(at, 60);
            text.replace(at, 60, mutate(piece, rng));
        }
        file("fuzz_big.csv", text);
        const Reference ref = referenceParse(text);
        const Parsed one = parse(path, 1);
        const Parsed two = parse(path, 2);
        ASSERT_EQ(one.result.ok(), ref.ok) << one.result.error;
        ASSERT_EQ(two.result.error, one.result.error) << "iteration " << iteration;
        if (ref.ok) {
            ASSERT_TRUE(sameEpochs(one.joined(), ref.epochs));
            ASSERT_TRUE(sameEpochs(two.joined(), ref.epochs));
        } else {
            ASSERT_EQ(errorLine(one.result.error, path), ref.errorLine) << one.result.error;
        }
    }
}

}  // namespace
