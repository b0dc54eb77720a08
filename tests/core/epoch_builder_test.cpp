#include "core/epoch_builder.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/constants.h"

namespace {

using nf::Epoch;
using nf::EpochBuilder;
using nf::Sample;

// A power of two, so that count * 2*pi/N is exact and angles can be compared with ==.
constexpr std::int64_t kCounts = 1 << 24;
constexpr double kRadPerCount = nf::kTwoPi / static_cast<double>(kCounts);

Sample sample(std::uint32_t seq, std::uint32_t timeUs, std::uint32_t gyro, std::uint32_t encoder) {
    Sample s;
    s.sequence = seq;
    s.time_us = timeUs;
    s.gyro_count = gyro;
    s.encoder_count = encoder;
    return s;
}

// Every counter sits just below 2^32, so the next few samples wrap all four at once.
constexpr std::uint32_t kNearWrap = 0xFFFFFF00u;

TEST(EpochBuilder, FirstSampleIsTheAbsoluteAngleWithNoPulses) {
    EpochBuilder b(kCounts);
    Epoch e;
    ASSERT_TRUE(b.push(sample(7, 123456, 0xDEADBEEFu, 1000), e));
    EXPECT_EQ(e.pulses, 0);  // the gyro counter's raw value is arbitrary, not a pulse count
    EXPECT_DOUBLE_EQ(e.time_s, 0.123456);
    EXPECT_EQ(e.angle_rad, 1000 * kRadPerCount);
    EXPECT_EQ(b.encoderCount(), 1000);
    EXPECT_EQ(b.stats().samples, 1u);
    EXPECT_EQ(b.stats().dropped, 0u);
    EXPECT_EQ(b.stats().gaps, 0u);
    EXPECT_EQ(b.stats().rejected, 0u);
}

TEST(EpochBuilder, FirstEncoderCountIsSigned) {
    // The encoder homes to 0 at the index, so a raw 0xFFFFFFFF is one count before it.
    EpochBuilder b(kCounts);
    Epoch e;
    ASSERT_TRUE(b.push(sample(0, 0, 0, 0xFFFFFFFFu), e));
    EXPECT_EQ(b.encoderCount(), -1);
    EXPECT_EQ(e.angle_rad, -nf::kTwoPi / static_cast<double>(kCounts));

    EpochBuilder b2(kCounts);
    ASSERT_TRUE(b2.push(sample(0, 0, 0, kNearWrap), e));
    EXPECT_EQ(b2.encoderCount(), -256);
    EXPECT_EQ(e.angle_rad, -256 * kRadPerCount);
}

TEST(EpochBuilder, AllCountersWrapTogether) {
    EpochBuilder b(kCounts);
    std::vector<Sample> in;
    // 1 ms steps, +100 pulses and +0x60 counts per step: every counter crosses 2^32 by step 3.
    for (std::uint32_t i = 0; i < 8; ++i)
        in.push_back(sample(kNearWrap + 0xFCu + i, kNearWrap + 1000u * i, kNearWrap + 100u * i, kNearWrap + 0x60u * i));
    const std::vector<Epoch> out = b.convert(in);
    ASSERT_EQ(out.size(), in.size());
    const double t0 = static_cast<double>(kNearWrap) * 1e-6;
    for (std::size_t i = 0; i < out.size(); ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(out[i].pulses, i == 0 ? 0 : 100);
        EXPECT_NEAR(out[i].time_s - t0, 1e-3 * static_cast<double>(i), 1e-9);
        const std::int64_t count = -256 + 0x60 * static_cast<std::int64_t>(i);
        EXPECT_EQ(out[i].angle_rad, static_cast<double>(count) * kRadPerCount);
    }
    EXPECT_EQ(b.encoderCount(), -256 + 0x60 * 7);
    EXPECT_EQ(b.stats().samples, 8u);
    EXPECT_EQ(b.stats().dropped, 0u);
    EXPECT_EQ(b.stats().gaps, 0u);
    EXPECT_EQ(b.stats().rejected, 0u);
}

TEST(EpochBuilder, NegativeRotationAndNegativePulsesAcrossZero) {
    EpochBuilder b(kCounts);
    Epoch e;
    ASSERT_TRUE(b.push(sample(1, 0, 0x10u, 5), e));
    ASSERT_TRUE(b.push(sample(2, 1000, 0xFFFFFFF0u, 0xFFFFFFFBu), e));
    EXPECT_EQ(e.pulses, -32);
    EXPECT_EQ(b.encoderCount(), -5);
    EXPECT_EQ(e.angle_rad, -5 * kRadPerCount);
}

TEST(EpochBuilder, CumulativeEncoderCountGoesBeyond32Bits) {
    // Many turns: the raw counter wraps every 256 turns, the unwrapped count must not.
    EpochBuilder b(kCounts);
    Epoch e;
    const std::uint32_t step = 0x40000000u;  // 64 turns per sample, still below 2^31
    for (std::uint32_t i = 0; i <= 10; ++i) ASSERT_TRUE(b.push(sample(i, 1000u * i, 0, step * i), e));
    const std::int64_t expected = 10 * std::int64_t{step};
    EXPECT_EQ(b.encoderCount(), expected);
    EXPECT_EQ(e.angle_rad, static_cast<double>(expected) * kRadPerCount);
    EXPECT_DOUBLE_EQ(e.angle_rad, 640.0 * nf::kTwoPi);
}

TEST(EpochBuilder, AngleIsCountTimesTwoPiOverCountsPerTurn) {
    // 360 counts per turn: 2*pi/360 is inexact, so compare with the formula, not bit for bit.
    EpochBuilder b(360);
    Epoch e;
    std::int64_t count = 0;
    for (std::uint32_t i = 0; i < 2000; ++i) {
        count = 7 * static_cast<std::int64_t>(i) - 3;
        ASSERT_TRUE(b.push(sample(i, 1000u * i, 0, static_cast<std::uint32_t>(count)), e));
        ASSERT_DOUBLE_EQ(e.angle_rad, static_cast<double>(count) * nf::kTwoPi / 360.0) << i;
    }
    EXPECT_EQ(b.encoderCount(), count);
}

TEST(EpochBuilder, GapIsCountedAndTheIncrementSpansIt) {
    EpochBuilder b(kCounts);
    Epoch e;
    ASSERT_TRUE(b.push(sample(10, 10000, 1000, 500), e));
    ASSERT_TRUE(b.push(sample(11, 11000, 1040, 600), e));
    // Frames 12, 13 and 14 are lost: the next increment carries their pulses and time.
    ASSERT_TRUE(b.push(sample(15, 15000, 1040 + 4 * 37, 1000), e));
    EXPECT_EQ(e.pulses, 4 * 37);
    EXPECT_DOUBLE_EQ(e.time_s, 0.015);
    EXPECT_EQ(b.encoderCount(), 1000);
    EXPECT_EQ(b.stats().dropped, 3u);
    EXPECT_EQ(b.stats().gaps, 1u);
    EXPECT_EQ(b.stats().samples, 3u);

    ASSERT_TRUE(b.push(sample(16, 16000, 1200, 1100), e));
    EXPECT_EQ(e.pulses, 1200 - 1188);
    ASSERT_TRUE(b.push(sample(18, 18000, 1300, 1300), e));
    EXPECT_EQ(e.pulses, 100);
    EXPECT_EQ(b.stats().dropped, 4u);
    EXPECT_EQ(b.stats().gaps, 2u);
    EXPECT_EQ(b.stats().samples, 5u);
    EXPECT_EQ(b.stats().rejected, 0u);
}

TEST(EpochBuilder, GapAcrossTheWrapOfEveryCounter) {
    EpochBuilder b(kCounts);
    Epoch e;
    ASSERT_TRUE(b.push(sample(0xFFFFFFFEu, 0xFFFFFC18u /* -1000 us */, 0xFFFFFFF6u, 0xFFFFFFFEu), e));
    // Sequence 0xFFFFFFFF, 0 and 1 lost; 2 arrives 4 ms later.
    ASSERT_TRUE(b.push(sample(2, 3000, 30, 6), e));
    EXPECT_EQ(e.pulses, 40);
    EXPECT_NEAR(e.time_s - static_cast<double>(0xFFFFFC18u) * 1e-6, 0.004, 1e-9);
    EXPECT_EQ(b.encoderCount(), 6);
    EXPECT_EQ(b.stats().dropped, 3u);
    EXPECT_EQ(b.stats().gaps, 1u);
}

TEST(EpochBuilder, LargestForwardSequenceStepIsAGap) {
    // Up to kMaxGap lost frames are a gap; anything further is implausible (a corrupt frame
    // or a restarted board) and is refused rather than taken as a billion lost frames.
    EpochBuilder b(kCounts);
    Epoch e;
    ASSERT_TRUE(b.push(sample(0, 0, 0, 0), e));
    ASSERT_TRUE(b.push(sample(EpochBuilder::kMaxGap, 1000, 0, 0), e));
    EXPECT_EQ(b.stats().dropped, EpochBuilder::kMaxGap - 1);
    EXPECT_EQ(b.stats().gaps, 1u);

    EpochBuilder b2(kCounts);
    ASSERT_TRUE(b2.push(sample(0, 0, 0, 0), e));
    EXPECT_FALSE(b2.push(sample(EpochBuilder::kMaxGap + 1, 1000, 0, 0), e));
    EXPECT_FALSE(b2.push(sample(0x80000000u, 1000, 0, 0), e));
    EXPECT_EQ(b2.stats().rejected, 2u);
    EXPECT_EQ(b2.stats().dropped, 0u);
}

TEST(EpochBuilder, OneCorruptSequenceNumberCostsOnlyItself) {
    EpochBuilder b(kCounts);
    Epoch e;
    for (std::uint32_t i = 0; i < 3; ++i) ASSERT_TRUE(b.push(sample(i, i * 1000, i * 40, i * 100), e));
    EXPECT_FALSE(b.push(sample(0x40000000u, 3000, 120, 300), e));
    for (std::uint32_t i = 3; i < 1000; ++i) ASSERT_TRUE(b.push(sample(i, i * 1000, i * 40, i * 100), e)) << i;
    EXPECT_EQ(b.stats().rejected, 1u);
    EXPECT_EQ(b.stats().dropped, 0u);
    EXPECT_EQ(b.stats().restarts, 0u);
}

TEST(EpochBuilder, ABoardRestartResynchronisesAndIsMarked) {
    EpochBuilder b(kCounts);
    Epoch e;
    for (std::uint32_t i = 1000; i < 1100; ++i) ASSERT_TRUE(b.push(sample(i, i * 1000, i * 40, i * 100), e));
    // The board restarts: sequence and clock from 0 again, encoder re-homed near the index.
    int accepted = 0;
    std::vector<Epoch> after;
    for (std::uint32_t i = 0; i < 100; ++i) {
        if (b.push(sample(i, i * 1000, 7 + i * 40, 500 + i * 100), e)) {
            ++accepted;
            after.push_back(e);
        }
    }
    EXPECT_EQ(b.stats().restarts, 1u);
    EXPECT_EQ(accepted, 100 - (EpochBuilder::kResyncRun - 1));
    ASSERT_FALSE(after.empty());
    EXPECT_TRUE(after.front().restart);
    EXPECT_EQ(after.front().pulses, 0);
    EXPECT_EQ(after.front().angle_rad, (500 + (EpochBuilder::kResyncRun - 1) * 100) * kRadPerCount);
    EXPECT_GT(after.front().time_s, 1.099);  // time keeps increasing across the outage
    for (std::size_t i = 1; i < after.size(); ++i) {
        EXPECT_FALSE(after[i].restart);
        EXPECT_EQ(after[i].pulses, 40);
    }
}

// Sends a reference pair, then `bad`, then a good sample; the good sample must come out as if
// `bad` had never arrived.
void expectRejectedWithoutEffect(const Sample& bad) {
    EpochBuilder b(kCounts);
    Epoch e;
    ASSERT_TRUE(b.push(sample(100, 100000, 5000, 2000), e));
    ASSERT_TRUE(b.push(sample(101, 101000, 5040, 2100), e));
    const Epoch before = e;
    const nf::LinkGapStats statsBefore = b.stats();

    Epoch untouched = before;
    EXPECT_FALSE(b.push(bad, untouched));
    EXPECT_EQ(b.stats().rejected, statsBefore.rejected + 1);
    EXPECT_EQ(b.stats().samples, statsBefore.samples);
    EXPECT_EQ(b.stats().dropped, statsBefore.dropped);
    EXPECT_EQ(b.stats().gaps, statsBefore.gaps);
    EXPECT_EQ(b.encoderCount(), 2100);

    ASSERT_TRUE(b.push(sample(102, 102000, 5085, 2150), e));
    EXPECT_EQ(e.pulses, 45);
    EXPECT_DOUBLE_EQ(e.time_s, 0.102);
    EXPECT_EQ(b.encoderCount(), 2150);
    EXPECT_EQ(e.angle_rad, 2150 * kRadPerCount);
    EXPECT_EQ(b.stats().dropped, 0u);
    EXPECT_EQ(b.stats().gaps, 0u);
    EXPECT_EQ(b.stats().samples, statsBefore.samples + 1);
}

TEST(EpochBuilder, DuplicateSequenceRejected) { expectRejectedWithoutEffect(sample(101, 101500, 9999, 9999)); }

TEST(EpochBuilder, BackwardsSequenceRejected) {
    expectRejectedWithoutEffect(sample(99, 101500, 9999, 9999));
    expectRejectedWithoutEffect(sample(50, 101500, 9999, 9999));
}

TEST(EpochBuilder, ClockNotAdvancingRejected) {
    expectRejectedWithoutEffect(sample(102, 101000, 9999, 9999));  // same time
    expectRejectedWithoutEffect(sample(102, 100500, 9999, 9999));  // earlier time
}

TEST(EpochBuilder, ConvertEqualsPushOneByOne) {
    std::vector<Sample> in;
    std::uint32_t seq = kNearWrap, t = kNearWrap, g = 0, enc = 0;
    for (int i = 0; i < 300; ++i) {
        seq += (i % 37 == 5) ? 3u : 1u;
        t += (i % 41 == 7) ? 0u : 1000u;  // some non-advancing clocks
        g += static_cast<std::uint32_t>(i * 13 % 29) - 7u;
        enc += 700u;
        in.push_back(sample(seq, t, g, enc));
        if (i % 53 == 11) in.push_back(in.back());  // some duplicates
    }
    EpochBuilder batch(kCounts), single(kCounts);
    const std::vector<Epoch> a = batch.convert(in);
    std::vector<Epoch> b;
    Epoch e;
    for (const Sample& s : in)
        if (single.push(s, e)) b.push_back(e);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].time_s, b[i].time_s);
        EXPECT_EQ(a[i].angle_rad, b[i].angle_rad);
        EXPECT_EQ(a[i].pulses, b[i].pulses);
    }
    EXPECT_EQ(batch.stats().samples, a.size());
    EXPECT_EQ(batch.stats().samples + batch.stats().rejected, in.size());
    EXPECT_GT(batch.stats().rejected, 0u);
    EXPECT_GT(batch.stats().gaps, 0u);
    EXPECT_GE(batch.stats().dropped, batch.stats().gaps);

    // Pulses are differences of the cumulative counter, so none are lost: their sum is the
    // counter's total advance over the accepted samples.
    std::int64_t sum = 0;
    for (const Epoch& x : a) sum += x.pulses;
    EXPECT_EQ(static_cast<std::uint32_t>(sum), in.back().gyro_count - in.front().gyro_count);
}

}  // namespace
