#include "core/checksum.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace {

const std::string kCheck = "123456789";

// Bit-at-a-time reference implementations, straight from the algorithm definitions, so
// the table-driven versions are checked against something independent of their tables.
std::uint32_t crc32Reference(const std::vector<unsigned char>& data) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : data) {
        c ^= b;
        for (int i = 0; i < 8; ++i) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    }
    return ~c;
}

std::uint16_t crc16Reference(const std::vector<unsigned char>& data) {
    std::uint16_t c = 0xFFFFu;
    for (unsigned char b : data) {
        c = static_cast<std::uint16_t>(c ^ (b << 8));
        for (int i = 0; i < 8; ++i) c = static_cast<std::uint16_t>((c & 0x8000u) ? (c << 1) ^ 0x1021u : c << 1);
    }
    return c;
}

std::vector<unsigned char> randomBytes(std::mt19937& rng, std::size_t n) {
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<unsigned char> v(n);
    for (auto& b : v) b = static_cast<unsigned char>(byte(rng));
    return v;
}

}  // namespace

TEST(Crc32, CheckValue) { EXPECT_EQ(nf::crc32(kCheck.data(), kCheck.size()), 0xCBF43926u); }

TEST(Crc32, EmptyInputIsZero) {
    EXPECT_EQ(nf::crc32(nullptr, 0), 0u);
    EXPECT_EQ(nf::crc32Update(0x12345678u, nullptr, 0), 0x12345678u);
}

TEST(Crc32, KnownVectors) {
    const std::string fox = "The quick brown fox jumps over the lazy dog";
    EXPECT_EQ(nf::crc32(fox.data(), fox.size()), 0x414FA339u);
    const std::vector<unsigned char> zeros(32, 0);
    EXPECT_EQ(nf::crc32(zeros.data(), zeros.size()), 0x190A55ADu);
    const std::vector<unsigned char> ones(32, 0xFF);
    EXPECT_EQ(nf::crc32(ones.data(), ones.size()), 0xFF6CAB0Bu);
}

TEST(Crc32, SpanOverloadMatches) {
    const auto bytes = std::as_bytes(std::span(kCheck.data(), kCheck.size()));
    EXPECT_EQ(nf::crc32(bytes), 0xCBF43926u);
}

TEST(Crc32, MatchesBitwiseReferenceAtEveryLengthAndAlignment) {
    std::mt19937 rng(7);
    const auto data = randomBytes(rng, 300);
    for (std::size_t offset = 0; offset < 8; ++offset) {
        for (std::size_t len = 0; len + offset <= data.size(); len += (len < 40 ? 1 : 37)) {
            const std::vector<unsigned char> piece(data.begin() + static_cast<long>(offset),
                                                   data.begin() + static_cast<long>(offset + len));
            ASSERT_EQ(nf::crc32(data.data() + offset, len), crc32Reference(piece))
                << "offset " << offset << " length " << len;
        }
    }
}

TEST(Crc32, IncrementalEqualsOneShotForEverySplit) {
    std::mt19937 rng(11);
    const auto data = randomBytes(rng, 100);
    const std::uint32_t whole = nf::crc32(data.data(), data.size());
    for (std::size_t split = 0; split <= data.size(); ++split) {
        std::uint32_t c = nf::kCrc32Init;
        c = nf::crc32Update(c, data.data(), split);
        c = nf::crc32Update(c, data.data() + split, data.size() - split);
        ASSERT_EQ(c, whole) << "split at " << split;
    }
}

TEST(Crc32, DetectsEverySingleBitFlip) {
    std::mt19937 rng(3);
    auto data = randomBytes(rng, 64);
    const std::uint32_t good = nf::crc32(data.data(), data.size());
    for (std::size_t bit = 0; bit < data.size() * 8; ++bit) {
        data[bit / 8] ^= static_cast<unsigned char>(1u << (bit % 8));
        EXPECT_NE(nf::crc32(data.data(), data.size()), good) << "bit " << bit;
        data[bit / 8] ^= static_cast<unsigned char>(1u << (bit % 8));
    }
}

TEST(Crc16Ccitt, CheckValue) {
    EXPECT_EQ(nf::crc16Ccitt(kCheck.data(), kCheck.size()), 0x29B1u);
    const auto bytes = std::as_bytes(std::span(kCheck.data(), kCheck.size()));
    EXPECT_EQ(nf::crc16Ccitt(bytes), 0x29B1u);
}

TEST(Crc16Ccitt, EmptyInputIsInit) { EXPECT_EQ(nf::crc16Ccitt(nullptr, 0), 0xFFFFu); }

TEST(Crc16Ccitt, KnownVectors) {
    const std::string a = "A";
    EXPECT_EQ(nf::crc16Ccitt(a.data(), a.size()), 0xB915u);
    const std::vector<unsigned char> zeros(4, 0);
    EXPECT_EQ(nf::crc16Ccitt(zeros.data(), zeros.size()), 0x84C0u);  // binascii.crc_hqx
}

TEST(Crc16Ccitt, MatchesBitwiseReference) {
    std::mt19937 rng(5);
    for (std::size_t len = 0; len < 200; ++len) {
        const auto data = randomBytes(rng, len);
        ASSERT_EQ(nf::crc16Ccitt(data.data(), data.size()), crc16Reference(data)) << "length " << len;
    }
}

// The 8-bytes-per-step path against the bit-by-bit definition, from any register and start.
TEST(Crc16Ccitt, ContinuedFromAnyRegisterAndStartMatchesTheBitwiseDefinition) {
    std::mt19937 rng(11);
    const auto data = randomBytes(rng, 2100);
    std::uniform_int_distribution<int> start(0, 999), reg(0, 0xFFFF);
    for (std::size_t n = 0; n <= 1100; ++n) {
        const std::size_t offset = static_cast<std::size_t>(start(rng));  // unaligned starts too
        const auto init = static_cast<std::uint16_t>(reg(rng));
        std::uint16_t expected = init;
        for (std::size_t i = 0; i < n; ++i) {
            expected = static_cast<std::uint16_t>(expected ^ (data[offset + i] << 8));
            for (int bit = 0; bit < 8; ++bit)
                expected = static_cast<std::uint16_t>((expected & 0x8000u) ? (expected << 1) ^ 0x1021u : expected << 1);
        }
        ASSERT_EQ(nf::crc16CcittUpdate(init, data.data() + offset, n), expected) << "n=" << n;
    }
}

TEST(Crc16Ccitt, IncrementalEqualsOneShotForEverySplit) {
    std::mt19937 rng(13);
    const auto data = randomBytes(rng, 50);
    const std::uint16_t whole = nf::crc16Ccitt(data.data(), data.size());
    for (std::size_t split = 0; split <= data.size(); ++split) {
        std::uint16_t c = nf::kCrc16CcittInit;
        c = nf::crc16CcittUpdate(c, data.data(), split);
        c = nf::crc16CcittUpdate(c, data.data() + split, data.size() - split);
        ASSERT_EQ(c, whole) << "split at " << split;
    }
}
