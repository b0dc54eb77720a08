#include "core/recording/binary_recording.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/checksum.h"
#include "core/constants.h"
#include "core/paper_turntable.h"
#include "core/recording/header_json.h"

namespace {

namespace fs = std::filesystem;
using Bytes = std::vector<unsigned char>;

constexpr std::size_t kFixedHeader = 16;  // magic, version, flags, JSON length
constexpr std::size_t kBlockHeader = 20;  // magic, count, first index, CRC
constexpr std::size_t kSample = 32;

nf::RecordingHeader makeHeader(bool withTruth) {
    nf::RecordingHeader h;
    h.created_utc = "2026-12-13T10:00:00Z";
    h.source = "simulator";
    h.device_identity = "NF-ACQ-2 sn 0042 fw 1.3 \"beta\"\nline two";
    h.notes = "Ümlaut, 北 and a tab\t";
    h.site.name = "Roof pillar 3";
    h.site.latitude_rad = 30.123456789 * nf::kDegToRad;
    h.instrument.tilt_rad = 29.987 * nf::kDegToRad;
    h.instrument.scale_factor_rad = 0.4661234 * nf::kArcsecToRad;
    h.instrument.sample_rate_hz = 999.5;
    h.instrument.counts_per_turn = (std::int64_t{1} << 24) + 3;
    h.instrument.table_rate_rad_s = -10.0 * nf::kDegToRad;
    h.instrument.arw_rad_sqrt_s = 0.003 * nf::kDegToRad / 60.0;
    if (!withTruth) return h;
    nf::SimulationConfig t;
    t.site.name = "truth site";
    t.site.latitude_rad = -0.5;
    t.instrument.tilt_rad = 0.52;
    t.instrument.counts_per_turn = 1 << 20;
    t.gyro.bias_rad_s = 1.1e-7;
    t.gyro.arw_rad_sqrt_s = 2.2e-7;
    t.gyro.bias_instability_rad_s = 3.3e-8;
    t.gyro.bias_correlation_s = 123.0;
    t.gyro.rate_random_walk_rad_s_sqrt_s = 4.4e-10;
    t.gyro.scale_factor_error = 5e-6;
    t.flicker.instability_rad_s = 6.6e-8;
    t.flicker.shortest_s = 0.25;
    t.flicker.longest_s = 7.5e4;
    const double as = nf::kArcsecToRad;
    t.table.periodic = nf::paperTurntableError();
    t.table.encoder_noise_rad = 0.1 * as;
    t.table.rate_ripple_relative = 1e-4;
    t.table.rate_ripple_hz = 0.5;
    t.table.latency_s = 1e-3;
    t.table.level_tilt_x_rad = 1e-5;
    t.table.level_tilt_y_rad = -2e-5;
    t.table.acceleration_rad_s2 = 0.7;
    t.azimuth_rad = 226.54 * nf::kDegToRad;
    t.duration_s = 1200.0;
    t.start_angle_rad = 0.25;
    t.direction = -1;
    t.reverse = true;
    t.start_at_rest = true;
    t.seed = 0xFEDCBA9876543210ull;
    t.gyro_counter_start = 0xFFFFFF00u;
    t.sequence_start = 4000000000u;
    t.temperature_c = 31.5;
    h.truth = t;
    return h;
}

void expectSame(const nf::Site& a, const nf::Site& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.latitude_rad, b.latitude_rad);
}

void expectSame(const nf::Instrument& a, const nf::Instrument& b) {
    EXPECT_EQ(a.tilt_rad, b.tilt_rad);
    EXPECT_EQ(a.scale_factor_rad, b.scale_factor_rad);
    EXPECT_EQ(a.sample_rate_hz, b.sample_rate_hz);
    EXPECT_EQ(a.counts_per_turn, b.counts_per_turn);
    EXPECT_EQ(a.table_rate_rad_s, b.table_rate_rad_s);
    EXPECT_EQ(a.arw_rad_sqrt_s, b.arw_rad_sqrt_s);
}

void expectSame(const nf::SimulationConfig& a, const nf::SimulationConfig& b) {
    expectSame(a.site, b.site);
    expectSame(a.instrument, b.instrument);
    EXPECT_EQ(a.gyro.bias_rad_s, b.gyro.bias_rad_s);
    EXPECT_EQ(a.gyro.arw_rad_sqrt_s, b.gyro.arw_rad_sqrt_s);
    EXPECT_EQ(a.gyro.bias_instability_rad_s, b.gyro.bias_instability_rad_s);
    EXPECT_EQ(a.gyro.bias_correlation_s, b.gyro.bias_correlation_s);
    EXPECT_EQ(a.gyro.rate_random_walk_rad_s_sqrt_s, b.gyro.rate_random_walk_rad_s_sqrt_s);
    EXPECT_EQ(a.gyro.scale_factor_error, b.gyro.scale_factor_error);
    EXPECT_EQ(a.flicker.instability_rad_s, b.flicker.instability_rad_s);
    EXPECT_EQ(a.flicker.shortest_s, b.flicker.shortest_s);
    EXPECT_EQ(a.flicker.longest_s, b.flicker.longest_s);
    EXPECT_EQ(a.table.periodic.a0(), b.table.periodic.a0());
    ASSERT_EQ(a.table.periodic.harmonics().size(), b.table.periodic.harmonics().size());
    for (std::size_t i = 0; i < a.table.periodic.harmonics().size(); ++i) {
        EXPECT_EQ(a.table.periodic.harmonics()[i].k, b.table.periodic.harmonics()[i].k);
        EXPECT_EQ(a.table.periodic.harmonics()[i].sin, b.table.periodic.harmonics()[i].sin);
        EXPECT_EQ(a.table.periodic.harmonics()[i].cos, b.table.periodic.harmonics()[i].cos);
    }
    EXPECT_EQ(a.table.encoder_noise_rad, b.table.encoder_noise_rad);
    EXPECT_EQ(a.table.rate_ripple_relative, b.table.rate_ripple_relative);
    EXPECT_EQ(a.table.rate_ripple_hz, b.table.rate_ripple_hz);
    EXPECT_EQ(a.table.latency_s, b.table.latency_s);
    EXPECT_EQ(a.table.level_tilt_x_rad, b.table.level_tilt_x_rad);
    EXPECT_EQ(a.table.level_tilt_y_rad, b.table.level_tilt_y_rad);
    EXPECT_EQ(a.table.acceleration_rad_s2, b.table.acceleration_rad_s2);
    EXPECT_EQ(a.azimuth_rad, b.azimuth_rad);
    EXPECT_EQ(a.duration_s, b.duration_s);
    EXPECT_EQ(a.start_angle_rad, b.start_angle_rad);
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.reverse, b.reverse);
    EXPECT_EQ(a.start_at_rest, b.start_at_rest);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.gyro_counter_start, b.gyro_counter_start);
    EXPECT_EQ(a.sequence_start, b.sequence_start);
    EXPECT_EQ(a.temperature_c, b.temperature_c);
}

void expectSame(const nf::RecordingHeader& a, const nf::RecordingHeader& b) {
    EXPECT_EQ(a.created_utc, b.created_utc);
    EXPECT_EQ(a.source, b.source);
    EXPECT_EQ(a.device_identity, b.device_identity);
    EXPECT_EQ(a.notes, b.notes);
    expectSame(a.site, b.site);
    expectSame(a.instrument, b.instrument);
    ASSERT_EQ(a.truth.has_value(), b.truth.has_value());
    if (a.truth) expectSame(*a.truth, *b.truth);
}

/// Every field random, floats from random bit patterns (NaN payloads included), so the
/// comparison proves the payload is carried bit for bit.
std::vector<nf::Sample> randomSamples(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<nf::Sample> v(n);
    for (nf::Sample& s : v) {
        s.sequence = rng();
        s.time_us = rng();
        s.gyro_count = rng();
        s.encoder_count = rng();
        s.flags = static_cast<std::uint16_t>(rng());
        s.reserved = static_cast<std::uint16_t>(rng());
        s.temperature_c = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
        s.tilt_x_rad = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
        s.tilt_y_rad = std::bit_cast<float>(static_cast<std::uint32_t>(rng()));
    }
    return v;
}

bool sameSamples(const std::vector<nf::Sample>& a, const std::vector<nf::Sample>& b, std::size_t count) {
    return a.size() >= count && b.size() >= count &&
           (count == 0 || std::memcmp(a.data(), b.data(), count * sizeof(nf::Sample)) == 0);
}

Bytes readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const std::string& path, const Bytes& bytes) {
    // Unlink rather than truncate: ext4 flushes a file truncated to zero and rewritten
    // (auto_da_alloc), which would make the randomised loops disk-bound.
    fs::remove(path);
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::uint32_t le32(const Bytes& b, std::size_t at) {
    return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
           static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

void putLe32(Bytes& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(v >> (8 * i));
}

std::size_t headerBytes(const nf::RecordingHeader& h) { return kFixedHeader + nf::headerToJson(h).size() + 4; }

/// Byte offsets of the blocks of a file written with the given block sizes (and the end).
std::vector<std::size_t> blockStarts(std::size_t header, const std::vector<std::size_t>& counts) {
    std::vector<std::size_t> starts{header};
    for (std::size_t c : counts) starts.push_back(starts.back() + kBlockHeader + c * kSample);
    return starts;
}

class BinaryTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(info->test_suite_name()) + "_" + info->name();
        for (char& c : name)
            if (c == '/') c = '_';
        dir_ = fs::temp_directory_path() / ("nf_bin_" + std::to_string(::getpid()) + "_" + name);
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        path_ = (dir_ / "rec.nfr").string();
    }
    void TearDown() override { fs::remove_all(dir_); }

    /// Writes blocks of exactly the given sizes (a flush after each) and returns the samples.
    std::vector<nf::Sample> writeBlocks(const nf::RecordingHeader& h, const std::vector<std::size_t>& counts) {
        std::size_t total = 0;
        for (std::size_t c : counts) total += c;
        const auto samples = randomSamples(total, 77);
        nf::BinaryRecordingWriter w;
        EXPECT_EQ(w.open(path_, h), "");
        std::size_t at = 0;
        for (std::size_t c : counts) {
            EXPECT_EQ(w.append(std::span(samples).subspan(at, c)), "");
            EXPECT_EQ(w.flush(), "");
            at += c;
        }
        EXPECT_EQ(w.close(), "");
        return samples;
    }

    std::string readError() {
        nf::RecordingHeader h;
        std::vector<nf::Sample> s;
        return nf::readBinaryRecording(path_, h, s);
    }

    fs::path dir_;
    std::string path_;
};

// ---- round trip ----------------------------------------------------------------------------

class BinaryRoundTrip : public BinaryTest, public ::testing::WithParamInterface<std::size_t> {};

TEST_P(BinaryRoundTrip, HeaderAndSamplesAreBitExact) {
    const std::size_t n = GetParam();
    const nf::RecordingHeader header = makeHeader(true);
    const auto samples = randomSamples(n, static_cast<unsigned>(n) + 1);
    {
        // Irregular append sizes exercise the block buffering.
        nf::BinaryRecordingWriter w;
        ASSERT_EQ(w.open(path_, header), "");
        std::mt19937 rng(5);
        for (std::size_t at = 0; at < n;) {
            const std::size_t take = std::min<std::size_t>(n - at, 1 + rng() % 5000);
            ASSERT_EQ(w.append(std::span(samples).subspan(at, take)), "");
            at += take;
        }
        EXPECT_EQ(w.samplesWritten(), n - n % nf::BinaryRecordingWriter::kBlockSamples);
        ASSERT_EQ(w.close(), "");
    }
    const std::size_t blocks = (n + 4095) / 4096;
    EXPECT_EQ(fs::file_size(path_), headerBytes(header) + blocks * kBlockHeader + n * kSample);

    nf::RecordingHeader back;
    std::vector<nf::Sample> read;
    bool truncated = true;
    ASSERT_EQ(nf::readBinaryRecording(path_, back, read, &truncated), "");
    EXPECT_FALSE(truncated);
    expectSame(header, back);
    ASSERT_EQ(read.size(), n);
    EXPECT_TRUE(sameSamples(read, samples, n));
}

INSTANTIATE_TEST_SUITE_P(Counts, BinaryRoundTrip, ::testing::Values(0, 1, 4095, 4096, 4097, 10000));

TEST_F(BinaryTest, ConvenienceWriterWithoutTruth) {
    const nf::RecordingHeader header = makeHeader(false);
    const auto samples = randomSamples(5000, 9);
    ASSERT_EQ(nf::writeBinaryRecording(path_, header, samples), "");
    nf::RecordingHeader back;
    back.truth = nf::SimulationConfig{};
    std::vector<nf::Sample> read;
    ASSERT_EQ(nf::readBinaryRecording(path_, back, read), "");
    expectSame(header, back);
    EXPECT_FALSE(back.truth.has_value());
    EXPECT_TRUE(sameSamples(read, samples, 5000));
}

TEST_F(BinaryTest, ByteLayoutIsAsDocumented) {
    const nf::RecordingHeader header = makeHeader(true);
    const auto samples = writeBlocks(header, {2});
    const Bytes b = readBytes(path_);
    const std::string json = nf::headerToJson(header);
    const unsigned char magic[8] = {'N', 'F', 'R', 'E', 'C', '\r', '\n', 0x1A};
    ASSERT_EQ(b.size(), kFixedHeader + json.size() + 4 + kBlockHeader + 2 * kSample);
    EXPECT_EQ(std::memcmp(b.data(), magic, 8), 0);
    EXPECT_EQ(b[8], 1);  // version 1, little-endian
    EXPECT_EQ(b[9], 0);
    EXPECT_EQ(b[10], 0);  // flags
    EXPECT_EQ(b[11], 0);
    EXPECT_EQ(le32(b, 12), json.size());
    EXPECT_EQ(std::string(b.begin() + 16, b.begin() + 16 + static_cast<long>(json.size())), json);
    const std::size_t crcAt = kFixedHeader + json.size();
    EXPECT_EQ(le32(b, crcAt), nf::crc32(b.data(), crcAt));

    const std::size_t blk = crcAt + 4;
    EXPECT_EQ(std::string(b.begin() + static_cast<long>(blk), b.begin() + static_cast<long>(blk) + 4), "NFBK");
    EXPECT_EQ(le32(b, blk + 4), 2u);
    EXPECT_EQ(le32(b, blk + 8), 0u);  // first sample index, u64
    EXPECT_EQ(le32(b, blk + 12), 0u);
    EXPECT_EQ(le32(b, blk + 16), nf::crc32(b.data() + blk + kBlockHeader, 2 * kSample));
    const std::size_t s0 = blk + kBlockHeader;
    EXPECT_EQ(le32(b, s0), samples[0].sequence);
    EXPECT_EQ(le32(b, s0 + 4), samples[0].time_us);
    EXPECT_EQ(le32(b, s0 + 8), samples[0].gyro_count);
    EXPECT_EQ(le32(b, s0 + 12), samples[0].encoder_count);
    EXPECT_EQ(le32(b, s0 + 16), static_cast<std::uint32_t>(samples[0].flags | samples[0].reserved << 16));
    EXPECT_EQ(le32(b, s0 + 20), std::bit_cast<std::uint32_t>(samples[0].temperature_c));
    EXPECT_EQ(le32(b, s0 + 24), std::bit_cast<std::uint32_t>(samples[0].tilt_x_rad));
    EXPECT_EQ(le32(b, s0 + 28), std::bit_cast<std::uint32_t>(samples[0].tilt_y_rad));
}

TEST_F(BinaryTest, FlushWritesShortBlocksAndTheFileIsReadableWhileOpen) {
    const nf::RecordingHeader header = makeHeader(false);
    const auto samples = randomSamples(5013, 3);
    nf::BinaryRecordingWriter w;
    ASSERT_EQ(w.open(path_, header), "");
    // Written beside the target until close(): the name never shows a partial recording.
    EXPECT_FALSE(fs::exists(path_));
    const std::string staged = w.stagingPath();
    EXPECT_EQ(fs::file_size(staged), headerBytes(header));  // the header is on disk at once
    ASSERT_EQ(w.append(std::span(samples).first(10)), "");
    ASSERT_EQ(w.flush(), "");
    ASSERT_EQ(w.flush(), "");  // nothing pending: no empty block
    {
        nf::RecordingHeader h;
        std::vector<nf::Sample> s;
        bool truncated = true;
        ASSERT_EQ(nf::readBinaryRecording(staged, h, s, &truncated), "");  // writer still open
        EXPECT_EQ(s.size(), 10u);
        EXPECT_FALSE(truncated);
    }
    ASSERT_EQ(w.append(std::span(samples).subspan(10, 5000)), "");
    ASSERT_EQ(w.flush(), "");
    ASSERT_EQ(w.append(std::span(samples).subspan(5010)), "");
    ASSERT_EQ(w.close(), "");
    EXPECT_FALSE(fs::exists(staged));
    EXPECT_EQ(w.samplesWritten(), 5013u);
    EXPECT_NE(w.append(std::span(samples).first(1)), "");  // closed

    nf::BinaryRecordingReader r;
    ASSERT_EQ(r.open(path_), "");
    std::vector<nf::Sample> block;
    std::vector<std::size_t> sizes;
    std::vector<nf::Sample> all;
    while (r.readBlock(block)) {
        sizes.push_back(block.size());
        all.insert(all.end(), block.begin(), block.end());
    }
    EXPECT_EQ(r.error(), "");
    EXPECT_FALSE(r.truncated());
    EXPECT_EQ(sizes, (std::vector<std::size_t>{10, 4096, 904, 3}));
    EXPECT_EQ(r.samplesRead(), 5013u);
    EXPECT_TRUE(sameSamples(all, samples, 5013));
    EXPECT_FALSE(r.readBlock(block));  // stays at the end
    EXPECT_TRUE(block.empty());
}

// ---- interrupted recordings ----------------------------------------------------------------

TEST_F(BinaryTest, TruncationYieldsExactlyTheWholeBlocksBeforeTheCut) {
    const nf::RecordingHeader header = makeHeader(true);
    const std::vector<std::size_t> counts = {1000, 300, 77};
    const auto samples = writeBlocks(header, counts);
    const Bytes full = readBytes(path_);
    const std::vector<std::size_t> starts = blockStarts(headerBytes(header), counts);
    ASSERT_EQ(starts.back(), full.size());

    const auto check = [&](std::size_t cut) {
        fs::resize_file(path_, cut);
        std::size_t whole = 0, expected = 0;
        while (whole < counts.size() && starts[whole + 1] <= cut) expected += counts[whole++];
        nf::RecordingHeader h;
        std::vector<nf::Sample> s;
        bool truncated = false;
        ASSERT_EQ(nf::readBinaryRecording(path_, h, s, &truncated), "") << "cut at " << cut;
        ASSERT_EQ(s.size(), expected) << "cut at " << cut;
        ASSERT_TRUE(sameSamples(s, samples, expected)) << "cut at " << cut;
        ASSERT_EQ(truncated, cut != starts[whole]) << "cut at " << cut;
    };
    // Every offset of the last block, descending so the file only ever shrinks.
    for (std::size_t cut = full.size(); cut-- > starts[counts.size() - 1];) check(cut);
    // A sampling of the earlier blocks, both headers and payloads.
    for (std::size_t cut = starts[0]; cut < starts[counts.size() - 1]; cut += 97) {
        writeBytes(path_, full);
        check(cut);
        writeBytes(path_, full);
        check(cut + 5 < full.size() ? cut + 5 : cut);
    }
}

TEST_F(BinaryTest, TruncationInsideTheFileHeaderIsAnError) {
    const nf::RecordingHeader header = makeHeader(true);
    writeBlocks(header, {5});
    const Bytes full = readBytes(path_);
    for (std::size_t cut = 1; cut < headerBytes(header); cut += (cut < 40 ? 1 : 61)) {
        writeBytes(path_, Bytes(full.begin(), full.begin() + static_cast<long>(cut)));
        const std::string e = readError();
        EXPECT_NE(e.find("file ends inside the file header"), std::string::npos) << cut << ": " << e;
    }
    writeBytes(path_, {});
    EXPECT_NE(readError().find("not a northfinder recording"), std::string::npos);
}

// ---- corruption ----------------------------------------------------------------------------

TEST_F(BinaryTest, FlippedPayloadByteInAMiddleBlockNamesTheBlock) {
    const nf::RecordingHeader header = makeHeader(false);
    const std::vector<std::size_t> counts = {4096, 4096, 100};
    const auto samples = writeBlocks(header, counts);
    const auto starts = blockStarts(headerBytes(header), counts);
    Bytes b = readBytes(path_);
    b[starts[1] + kBlockHeader + 1234] ^= 0x10;
    writeBytes(path_, b);

    nf::BinaryRecordingReader r;
    ASSERT_EQ(r.open(path_), "");
    std::vector<nf::Sample> block;
    ASSERT_TRUE(r.readBlock(block));
    EXPECT_EQ(block.size(), 4096u);
    EXPECT_FALSE(r.readBlock(block));
    EXPECT_FALSE(r.truncated());
    EXPECT_NE(r.error().find("block 1 at byte offset " + std::to_string(starts[1])), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("checksum mismatch"), std::string::npos) << r.error();
    EXPECT_FALSE(r.readBlock(block));  // the error is sticky
    EXPECT_EQ(readError(), r.error());
}

TEST_F(BinaryTest, ImpossibleBlockHeadersAreErrors) {
    const nf::RecordingHeader header = makeHeader(false);
    const std::vector<std::size_t> counts = {50, 60, 70};
    writeBlocks(header, counts);
    const auto starts = blockStarts(headerBytes(header), counts);
    const Bytes good = readBytes(path_);
    const std::string where = "block 1 at byte offset " + std::to_string(starts[1]);
    struct Case {
        std::size_t at;
        std::uint32_t value;
        const char* what;
    };
    const Case cases[] = {
        {starts[1], 0x4B42464Du, "bad block magic"},  // "MFBK"
        {starts[1] + 4, 0u, "sample count 0 outside 1..4096"},
        {starts[1] + 4, 4097u, "sample count 4097 outside 1..4096"},
        {starts[1] + 4, 0xFFFFFFFFu, "sample count 4294967295"},
        {starts[1] + 8, 49u, "first sample index 49, expected 50"},
        {starts[1] + 12, 1u, "first sample index 4294967346, expected 50"},
        {starts[1] + 16, 0xDEADBEEFu, "payload checksum mismatch"},
    };
    for (const Case& c : cases) {
        Bytes b = good;
        putLe32(b, c.at, c.value);
        writeBytes(path_, b);
        const std::string e = readError();
        EXPECT_NE(e.find(where), std::string::npos) << e;
        EXPECT_NE(e.find(c.what), std::string::npos) << e;
    }
    // A count that claims more payload than the file holds is an interrupted block.
    Bytes b = good;
    putLe32(b, starts[2] + 4, 4000);
    writeBytes(path_, b);
    nf::RecordingHeader h;
    std::vector<nf::Sample> s;
    bool truncated = false;
    EXPECT_EQ(nf::readBinaryRecording(path_, h, s, &truncated), "");
    EXPECT_TRUE(truncated);
    EXPECT_EQ(s.size(), 110u);
}

TEST_F(BinaryTest, FileHeaderErrorsAreClear) {
    const nf::RecordingHeader header = makeHeader(true);
    writeBlocks(header, {3});
    const Bytes good = readBytes(path_);
    const std::size_t crcAt = headerBytes(header) - 4;
    const auto resign = [&](Bytes& b) { putLe32(b, crcAt, nf::crc32(b.data(), crcAt)); };

    Bytes b = good;
    b[0] = 'X';
    writeBytes(path_, b);
    EXPECT_NE(readError().find("not a northfinder recording"), std::string::npos);

    b = good;
    b[8] = 2;
    resign(b);
    writeBytes(path_, b);
    EXPECT_NE(readError().find("unsupported format version 2"), std::string::npos) << readError();

    b = good;
    b[9] = 1;  // version 257, CRC left stale: the version is reported, not the CRC
    writeBytes(path_, b);
    EXPECT_NE(readError().find("unsupported format version 257"), std::string::npos) << readError();

    b = good;
    b[40] ^= 0x01;
    writeBytes(path_, b);
    EXPECT_NE(readError().find("header checksum mismatch"), std::string::npos) << readError();

    b = good;
    b[crcAt] ^= 0x80;
    writeBytes(path_, b);
    EXPECT_NE(readError().find("header checksum mismatch"), std::string::npos) << readError();

    b = good;
    b[10] = 1;
    resign(b);
    writeBytes(path_, b);
    EXPECT_NE(readError().find("unsupported header flags"), std::string::npos) << readError();

    b = good;
    putLe32(b, 12, 0x7FFFFFFFu);
    writeBytes(path_, b);
    EXPECT_NE(readError().find("exceeds the 1 MiB limit"), std::string::npos) << readError();

    // Valid framing around a JSON header that lacks a field.
    std::string json = nf::headerToJson(header);
    const std::size_t key = json.find("\"tilt_rad\"");
    json.replace(key, 10, "\"tilt_deg\"");
    b = Bytes(good.begin(), good.begin() + 16);
    b.insert(b.end(), json.begin(), json.end());
    b.resize(b.size() + 4);
    resign(b);
    writeBytes(path_, b);
    EXPECT_NE(readError().find("header: instrument.tilt_rad: missing"), std::string::npos) << readError();

    nf::RecordingHeader h;
    std::vector<nf::Sample> s;
    EXPECT_NE(nf::readBinaryRecording((dir_ / "none.nfr").string(), h, s).find("cannot open"), std::string::npos);
}

TEST_F(BinaryTest, ReaderReportsOpenErrorsAndReadBlockStaysFalse) {
    nf::BinaryRecordingReader r;
    EXPECT_NE(r.open((dir_ / "missing.nfr").string()), "");
    std::vector<nf::Sample> block(3);
    EXPECT_FALSE(r.readBlock(block));
    EXPECT_TRUE(block.empty());
}

// ---- header JSON ---------------------------------------------------------------------------

TEST(HeaderJson, RoundTripsEveryField) {
    for (bool truth : {false, true}) {
        const nf::RecordingHeader h = makeHeader(truth);
        nf::RecordingHeader back;
        ASSERT_EQ(nf::headerFromJson(nf::headerToJson(h), back), "");
        expectSame(h, back);
    }
}

TEST(HeaderJson, UsesUnitSuffixedKeys) {
    const std::string j = nf::headerToJson(makeHeader(true));
    for (const char* key : {"\"latitude_rad\"", "\"tilt_rad\"", "\"scale_factor_rad_per_pulse\"", "\"sample_rate_hz\"",
                            "\"table_rate_rad_s\"", "\"bias_rad_s\"", "\"a0_rad\"", "\"sin_rad\"", "\"cos_rad\"",
                            "\"latency_s\"", "\"duration_s\"", "\"acceleration_rad_s2\"", "\"temperature_c\""})
        EXPECT_NE(j.find(key), std::string::npos) << key;
}

TEST(HeaderJson, InvalidUtf8IsReplacedNotThrown) {
    nf::RecordingHeader h = makeHeader(false);
    h.notes = "bad \xFF\xFE bytes";
    nf::RecordingHeader back;
    ASSERT_EQ(nf::headerFromJson(nf::headerToJson(h), back), "");
    EXPECT_NE(back.notes.find("bad "), std::string::npos);
}

TEST(HeaderJson, ErrorsNameTheField) {
    const std::string good = nf::headerToJson(makeHeader(true));
    const auto errorAfter = [&](const std::string& from, const std::string& to) {
        std::string text = good;
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
        nf::RecordingHeader out;
        return nf::headerFromJson(text, out);
    };
    EXPECT_EQ(errorAfter("\"k\": 2", "\"k\": 0"),
              "truth.table.periodic.harmonics[1].k: must be an integer from 1 to 64");
    EXPECT_EQ(errorAfter("\"k\": 2", "\"k\": 1"), "truth.table.periodic.harmonics[1].k: order 1 appears twice");
    EXPECT_EQ(errorAfter("\"k\": 2", "\"k\": 2.5"),
              "truth.table.periodic.harmonics[1].k: must be an integer from 1 to 64");
    EXPECT_EQ(errorAfter("\"latitude_rad\"", "\"latitude\""), "site.latitude_rad: missing");
    EXPECT_EQ(errorAfter("\"seed\": ", "\"seed\": -"), "truth.seed: must be an integer from 0 to 18446744073709551615");
    EXPECT_EQ(errorAfter("\"reverse\": true", "\"reverse\": 1"), "truth.reverse: expected true or false");
    EXPECT_EQ(errorAfter("\"source\": \"simulator\"", "\"source\": 5"), "source: expected a string");
    EXPECT_EQ(errorAfter("\"duration_s\": 1200.0", "\"duration_s\": null"), "truth.duration_s: not a finite number");
    EXPECT_EQ(errorAfter("\"direction\": -1", "\"direction\": 2"), "truth.direction: must be an integer from -1 to 1");
    EXPECT_EQ(errorAfter("\"shortest_s\": 0.25", "\"shortest_s\": \"fast\""),
              "truth.flicker.shortest_s: not a finite number");
    EXPECT_EQ(errorAfter("\"longest_s\"", "\"longest\""), "truth.flicker.longest_s: missing");
    EXPECT_EQ(errorAfter("\"harmonics\": [", "\"harmonics\": {\"x\": [").substr(0, 27), "header JSON: not valid JSON");
    // A duplicated key is refused, named with its place (the last value used to win silently).
    EXPECT_EQ(errorAfter("\"latitude_rad\"", "\"latitude_rad\": 0.1, \"latitude_rad\""),
              "header JSON: duplicate key \"latitude_rad\" in site");

    nf::RecordingHeader out;
    EXPECT_EQ(nf::headerFromJson("[1,2]", out), "expected an object");
    EXPECT_NE(nf::headerFromJson("{\"created_utc\": ", out).find("header JSON"), std::string::npos);
    EXPECT_NE(nf::headerFromJson(std::string(200000, '['), out), "");  // deep nesting: no stack overflow
}

TEST(HeaderJson, NullTruthAndUnknownKeysAreAccepted) {
    std::string text = nf::headerToJson(makeHeader(false));
    text.insert(1, "\"truth\": null, \"future_key\": {\"a\": [1, 2]},");
    nf::RecordingHeader out;
    out.truth = nf::SimulationConfig{};
    ASSERT_EQ(nf::headerFromJson(text, out), "");
    EXPECT_FALSE(out.truth.has_value());
}

// A recording written before the simulator had a flicker bias has no "flicker" object: its
// truth reads as it was made, without one.
TEST(HeaderJson, TruthWithoutFlickerReadsAsNone) {
    const nf::RecordingHeader h = makeHeader(true);
    nlohmann::json j = nlohmann::json::parse(nf::headerToJson(h));
    ASSERT_TRUE(j["truth"].contains("flicker"));
    j["truth"].erase("flicker");
    nf::RecordingHeader back;
    ASSERT_EQ(nf::headerFromJson(j.dump(), back), "");
    ASSERT_TRUE(back.truth.has_value());
    EXPECT_EQ(back.truth->flicker.instability_rad_s, 0.0);
    EXPECT_EQ(back.truth->gyro.arw_rad_sqrt_s, h.truth->gyro.arw_rad_sqrt_s);
}

TEST(HeaderJson, FailedParseLeavesOutputUntouched) {
    nf::RecordingHeader out = makeHeader(true);
    std::string text = nf::headerToJson(makeHeader(false));
    text.replace(text.find("\"notes\""), 7, "\"nodes\"");
    EXPECT_EQ(nf::headerFromJson(text, out), "notes: missing");
    expectSame(out, makeHeader(true));
}

// ---- randomised inputs ---------------------------------------------------------------------

Bytes mutate(Bytes b, std::size_t protectedPrefix, std::mt19937& rng) {
    auto pick = [&](std::size_t n) { return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    // Most mutations land after the file header: there a CRC mismatch is not the only outcome.
    const std::size_t from = pick(4) == 0 ? 0 : std::min(protectedPrefix, b.size());
    const std::size_t edits = 1 + pick(3);
    for (std::size_t k = 0; k < edits; ++k) {
        const std::size_t at = from + pick(b.size() - from + 1);
        switch (pick(5)) {
        case 0:
            if (at < b.size()) b[at] ^= static_cast<unsigned char>(1u << pick(8));
            break;
        case 1: b.insert(b.begin() + static_cast<long>(at), static_cast<unsigned char>(pick(256))); break;
        case 2:
            if (at < b.size()) b.erase(b.begin() + static_cast<long>(at));
            break;
        case 3: b.resize(at); break;
        default:
            if (at < b.size()) b[at] = static_cast<unsigned char>(pick(256));
            break;
        }
    }
    return b;
}

Bytes garbage(std::mt19937& rng, const Bytes& good) {
    Bytes b(std::uniform_int_distribution<std::size_t>(0, 200)(rng));
    for (auto& c : b) c = static_cast<unsigned char>(rng());
    const int kind = static_cast<int>(rng() % 3);
    if (kind >= 1) b.insert(b.begin(), good.begin(), good.begin() + 8);           // right magic
    if (kind == 2) b.insert(b.begin() + 8, good.begin() + 8, good.begin() + 16);  // and fixed fields
    return b;
}

TEST_F(BinaryTest, RandomisedCorruptionNeverCrashesAndNeverInventsSamples) {
    const nf::RecordingHeader header = makeHeader(true);
    const std::vector<std::size_t> counts = {3, 7, 2, 5};
    const auto samples = writeBlocks(header, counts);
    const Bytes good = readBytes(path_);
    const std::size_t headerEnd = headerBytes(header);
    std::mt19937 rng(20261213);
    int ok = 0, failed = 0;
    for (int iteration = 0; iteration < 20000; ++iteration) {
        const Bytes b = iteration % 8 == 7 ? garbage(rng, good) : mutate(good, headerEnd, rng);
        writeBytes(path_, b);
        nf::RecordingHeader h;
        std::vector<nf::Sample> s;
        bool truncated = false;
        const std::string e = nf::readBinaryRecording(path_, h, s, &truncated);
        if (e.empty()) {
            ++ok;
            // Whatever is accepted must be genuine: a prefix of what was written.
            ASSERT_LE(s.size(), samples.size()) << iteration;
            ASSERT_TRUE(sameSamples(s, samples, s.size())) << iteration;
        } else {
            ++failed;
            ASSERT_TRUE(s.empty()) << iteration;
        }
    }
    EXPECT_GT(ok, 1000);
    EXPECT_GT(failed, 1000);
}

}  // namespace
