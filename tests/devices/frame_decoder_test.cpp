// The profile-driven decoder: the built-in profile decodes exactly as the built-in decoder,
// the shipped example board's recording decodes to the simulator's samples, counters are
// extended across their wrap, text lines decode, and no frame allocates.
#include "devices/protocol/profile_decoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "devices/protocol/gyro_decoder.h"
#include "devices/protocol/gyro_frame.h"
#include "frame_test_support.h"

#include "board_samples.h"
#include "counting_allocator.h"

namespace {

using namespace nf::protocol;
using namespace nf::frametest;
using nf::Sample;

bool sameSample(const Sample& a, const Sample& b) { return std::memcmp(&a, &b, sizeof(Sample)) == 0; }

struct Decoded {
    std::vector<Sample> samples;
    GyroDecoderStats stats;
    std::size_t buffered = 0;
};

template <class Decoder>
Decoded feedInChunks(Decoder& d, const Bytes& bytes, nf::Random& rng, std::size_t maxChunk) {
    Decoded r;
    for (std::size_t at = 0; at < bytes.size();) {
        const std::size_t n = std::min<std::size_t>(1 + rng.next() % maxChunk, bytes.size() - at);
        d.feed(bytes.data() + at, n, r.samples);
        at += n;
    }
    r.stats = d.stats();
    r.buffered = d.bufferedBytes();
    return r;
}

Decoded decodeAll(const FrameProfile& profile, const Bytes& bytes, std::size_t maxChunk = 1 << 20,
                  std::uint64_t seed = 1) {
    ProfileFrameDecoder d(profile);
    nf::Random rng(seed);
    return feedInChunks(d, bytes, rng, maxChunk);
}

// The streams of the built-in decoder's tests: random samples (any bit pattern the wire can
// carry, sequence through its wrap), garbage, damaged frames, lost frames, and our board's
// other frames (identity, config, ack, error), which are not sample frames to a profile.
Bytes builtinFixture(std::uint64_t seed) {
    nf::Random rng(seed);
    Bytes b;
    std::uint32_t seq = 0xFFFFFF00u + static_cast<std::uint32_t>(rng.next() % 200);
    for (int i = 0; i < 3000; ++i) {
        const Sample s = nf::test::randomWireSample(rng, seq);
        seq += 1 + (rng.next() % 50 == 0 ? static_cast<std::uint32_t>(rng.next() % 5) : 0u);
        if (rng.next() % 300 == 0) seq -= 3;
        const std::size_t start = b.size();
        appendSampleFrame(b, s);
        if (rng.next() % 40 == 0) b[start + 6 + rng.next() % 30] ^= 0x10;  // a CRC error
        switch (rng.next() % 60) {
        case 0:
            for (int k = 0; k < 13; ++k) b.push_back(static_cast<std::uint8_t>(rng.next()));
            break;
        case 1: appendIdentityFrame(b, "NF-BOARD 1.0 \xA5\x5A"); break;
        case 2: appendConfigFrame(b, {16777216, 0.466, 1000.0}); break;
        case 3: appendAckFrame(b, "START"); break;
        case 4: b.insert(b.end(), {kSync0, kSync1, kProtocolVersion}); break;  // a cut frame
        default: break;
        }
    }
    return b;
}

TEST(FrameDecoder, BuiltInProfileDecodesBitIdenticallyToTheBuiltInDecoder) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        const Bytes bytes = builtinFixture(seed);
        GyroFrameDecoder builtin;
        nf::Random rng1(seed), rng2(seed);
        const Decoded want = feedInChunks(builtin, bytes, rng1, 97);
        ProfileFrameDecoder profiled(builtinFrameProfile());
        const Decoded got = feedInChunks(profiled, bytes, rng2, 97);
        ASSERT_GT(want.samples.size(), 2500u);
        ASSERT_EQ(got.samples.size(), want.samples.size());
        for (std::size_t i = 0; i < want.samples.size(); ++i)
            ASSERT_TRUE(sameSample(got.samples[i], want.samples[i])) << "sample " << i << " seed " << seed;
        EXPECT_EQ(got.stats.sampleFrames, want.stats.sampleFrames);
        // CRC errors differ by design: the built-in decoder also tries our other frame types
        // (and a cut header) as candidates, a profile knows sample frames only.
        EXPECT_GE(got.stats.crcErrors, 1u);
        EXPECT_EQ(got.stats.sequenceGaps, want.stats.sequenceGaps);
        EXPECT_EQ(got.stats.lostFrames, want.stats.lostFrames);
        EXPECT_EQ(got.stats.sequenceRegressions, want.stats.sequenceRegressions);
        EXPECT_GT(want.stats.crcErrors, 0u);
        EXPECT_GT(want.stats.sequenceGaps, 0u);
        EXPECT_EQ(got.stats.bytes, got.stats.frameBytes + got.stats.discardedBytes + got.buffered);
    }
}

TEST(FrameDecoder, BuiltInProfileDecodesTheDocumentExample) {
    const Bytes frame = {0xA5, 0x5A, 0x01, 0x01, 0x1C, 0x00, 0x01, 0x00, 0x00, 0x00, 0xE8, 0x03,
                         0x00, 0x00, 0x27, 0x00, 0x00, 0x00, 0xD2, 0x01, 0x00, 0x00, 0x00, 0x00,
                         0xC4, 0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x48, 0xA5};
    const Decoded r = decodeAll(builtinFrameProfile(), frame);
    ASSERT_EQ(r.samples.size(), 1u);
    EXPECT_EQ(r.samples[0].time_us, 1000u);
    EXPECT_EQ(r.samples[0].gyro_count, 39u);
    EXPECT_EQ(r.samples[0].encoder_count, 466u);
    EXPECT_EQ(r.samples[0].temperature_c, 25.0f);
}

// tests/data/board-example-be.bin was recorded from the simulator through the example
// profile by tests/devices/frame_example_recording.cpp, which also wrote the samples it
// encoded to board-example-be.csv; frame 500 was damaged (a CRC error) and the recording
// starts in the middle of a frame, as a real capture does.
TEST(FrameDecoder, TheExampleBoardRecordingDecodesToTheSamplesItWasMadeFrom) {
    const std::string bin = readFile(std::string(NF_TEST_DATA_DIR) + "/board-example-be.bin");
    const std::string csv = readFile(std::string(NF_TEST_DATA_DIR) + "/board-example-be.csv");
    ASSERT_GT(bin.size(), 29000u);
    std::vector<Sample> truth;
    std::size_t at = csv.find('\n') + 1;  // header
    while (at < csv.size()) {
        const std::size_t end = csv.find('\n', at);
        const std::string line = csv.substr(at, end - at);
        at = end + 1;
        Sample s;
        double t = 0, x = 0, y = 0;
        unsigned long long seq = 0, us = 0, g = 0, e = 0, f = 0;
        ASSERT_EQ(std::sscanf(line.c_str(), "%llu,%llu,%llu,%llu,%llu,%lf,%lf,%lf", &seq, &us, &g, &e, &f, &t, &x, &y),
                  8);
        s.sequence = static_cast<std::uint32_t>(seq);
        s.time_us = static_cast<std::uint32_t>(us);
        s.gyro_count = static_cast<std::uint32_t>(g);
        s.encoder_count = static_cast<std::uint32_t>(e);
        s.flags = static_cast<std::uint16_t>(f);
        s.temperature_c = static_cast<float>(t);
        s.tilt_x_rad = static_cast<float>(x);
        s.tilt_y_rad = static_cast<float>(y);
        truth.push_back(s);
    }
    ASSERT_EQ(truth.size(), 2000u);

    const Bytes bytes(bin.begin(), bin.end());
    const Decoded r = decodeAll(exampleProfile(), bytes, 333);
    EXPECT_EQ(r.stats.crcErrors, 1u);
    EXPECT_EQ(r.stats.sequenceGaps, 1u);
    EXPECT_EQ(r.stats.lostFrames, 1u);
    ASSERT_EQ(r.samples.size(), truth.size() - 1);
    for (std::size_t i = 0, j = 0; i < r.samples.size(); ++i, ++j) {
        if (j == 500) ++j;  // the damaged frame
        const Sample& got = r.samples[i];
        const Sample& want = truth[j];
        ASSERT_EQ(got.sequence, want.sequence) << i;
        ASSERT_EQ(got.time_us, want.time_us) << i;
        // The board sends per-frame increments: the lost frame's pulses are lost with it, so
        // the count after the gap is short by them (docs/devices.md).
        const std::uint32_t lostPulses = j > 500 ? truth[500].gyro_count - truth[499].gyro_count : 0u;
        ASSERT_EQ(got.gyro_count, want.gyro_count - lostPulses) << i;
        // The board's encoder counter is 23 bits, one turn: the decoder carries the turns,
        // from the first frame's value.
        ASSERT_EQ(got.encoder_count & 0x7FFFFFu, want.encoder_count & 0x7FFFFFu) << i;
        ASSERT_EQ(got.encoder_count - r.samples[0].encoder_count, want.encoder_count - truth[0].encoder_count) << i;
        ASSERT_EQ(got.flags, want.flags) << i;
        ASSERT_NEAR(got.temperature_c, want.temperature_c, 1.0 / 256) << i;  // 1/128 degC steps
        ASSERT_NEAR(got.tilt_x_rad, want.tilt_x_rad, 1e-12 + 1e-6 * std::abs(want.tilt_x_rad)) << i;
        ASSERT_NEAR(got.tilt_y_rad, want.tilt_y_rad, 1e-12 + 1e-6 * std::abs(want.tilt_y_rad)) << i;
    }
    // The simulated table turned through the 23-bit counter's wrap, and the index flag
    // travelled through the board's bit 7.
    EXPECT_NE(truth.front().encoder_count >> 23, truth.back().encoder_count >> 23);
    EXPECT_TRUE(
        std::any_of(r.samples.begin(), r.samples.end(), [](const Sample& s) { return s.flags & nf::kFlagIndex; }));
}

TEST(FrameDecoder, EveryProfileRoundTripsThroughItsEncoderInAnyChunking) {
    for (const FrameProfile& profile : {builtinFrameProfile(), exampleProfile(), crc32Profile(), lineProfile()}) {
        std::vector<Sample> want;
        const Bytes bytes = encodedStream(profile, 400, 9, &want);
        const Decoded whole = decodeAll(profile, bytes);
        ASSERT_EQ(whole.samples.size(), want.size()) << profile.name;
        EXPECT_EQ(whole.stats.crcErrors + whole.stats.malformed + whole.stats.badLength + whole.stats.resyncs, 0u)
            << profile.name;
        for (std::size_t i = 0; i < want.size(); ++i) {
            const Sample& g = whole.samples[i];
            ASSERT_EQ(g.sequence, want[i].sequence) << profile.name << " " << i;
            ASSERT_EQ(g.time_us, want[i].time_us) << profile.name << " " << i;
            ASSERT_EQ(g.gyro_count - whole.samples[0].gyro_count, want[i].gyro_count - want[0].gyro_count)
                << profile.name;
            if (!profile.field(FieldQuantity::EncoderAngle)) {
                ASSERT_EQ(g.encoder_count - whole.samples[0].encoder_count,
                          want[i].encoder_count - want[0].encoder_count)
                    << profile.name << " " << i;
            }
            if (profile.field(FieldQuantity::Temperature)) {
                ASSERT_NEAR(g.temperature_c, want[i].temperature_c, 0.01) << profile.name;
            }
        }
        for (const std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{64}}) {
            const Decoded r = decodeAll(profile, bytes, chunk, chunk);
            ASSERT_EQ(r.samples.size(), whole.samples.size()) << profile.name << " chunk " << chunk;
            for (std::size_t i = 0; i < r.samples.size(); ++i)
                ASSERT_TRUE(sameSample(r.samples[i], whole.samples[i]))
                    << profile.name << " chunk " << chunk << " " << i;
            EXPECT_EQ(r.stats, whole.stats) << profile.name;
        }
    }
}

TEST(FrameDecoder, AnEncoderAngleBecomesCountsOfTheBoardsTurn) {
    const FrameProfile p = crc32Profile();  // 1296000 counts per turn: 0.001 degrees
    ProfileFrameEncoder encoder(p);
    Bytes bytes;
    Sample s;
    for (const std::uint32_t counts : {0u, 1u, 648000u, 1295999u}) {
        s.encoder_count = counts;
        ++s.sequence;
        encoder.append(s, bytes);
    }
    const Decoded r = decodeAll(p, bytes);
    ASSERT_EQ(r.samples.size(), 4u);
    EXPECT_EQ(r.samples[0].encoder_count, 0u);
    EXPECT_EQ(r.samples[1].encoder_count, 1u);
    EXPECT_EQ(r.samples[2].encoder_count, 648000u);
    EXPECT_EQ(r.samples[3].encoder_count, 1295999u);
}

TEST(FrameDecoder, NarrowCountersAreExtendedAcrossTheirWrapInBothDirections) {
    const FrameProfile p = exampleProfile();  // 16-bit sequence, 23-bit encoder
    ProfileFrameEncoder encoder(p);
    Bytes bytes;
    Sample s;
    s.sequence = 65530;
    s.encoder_count = 100;  // the table turns backwards through 0
    std::vector<Sample> want;
    for (int i = 0; i < 20; ++i) {
        encoder.append(s, bytes);
        want.push_back(s);
        ++s.sequence;
        s.encoder_count -= 37;
        s.time_us += 1000;
    }
    const Decoded r = decodeAll(p, bytes);
    ASSERT_EQ(r.samples.size(), 20u);
    EXPECT_EQ(r.stats.sequenceGaps + r.stats.sequenceRegressions, 0u);
    for (int i = 0; i < 20; ++i) {
        EXPECT_EQ(r.samples[i].sequence, want[i].sequence) << i;
        EXPECT_EQ(r.samples[i].encoder_count, want[i].encoder_count) << i;  // 0xFFFFFFxx after the wrap
    }
    EXPECT_GT(r.samples.back().sequence, 65535u);
}

TEST(FrameDecoder, FlagBitsAreMappedFromTheBoardsPositions) {
    const FrameProfile p = exampleProfile();  // index 7, gyro fault 6, encoder fault 5
    Bytes bytes;
    ProfileFrameEncoder encoder(p);
    Sample s;
    s.flags = nf::kFlagIndex | nf::kFlagEncoderFault;
    encoder.append(s, bytes);
    EXPECT_EQ(bytes[17], 0xA0u);  // bits 7 and 5 on the wire
    const Decoded r = decodeAll(p, bytes);
    ASSERT_EQ(r.samples.size(), 1u);
    EXPECT_EQ(r.samples[0].flags, nf::kFlagIndex | nf::kFlagEncoderFault);
}

TEST(FrameDecoder, LengthFieldFramesOfOtherLengthsAndImpossibleLengths) {
    FrameProfile p = exampleProfile();
    Bytes one;
    ProfileFrameEncoder(p).append(Sample{}, one);
    ASSERT_EQ(one.size(), 30u);
    // A longer frame (a newer board with more bytes before the checksum) is accepted.
    Bytes longer(one.begin(), one.end() - 2);
    longer.insert(longer.end(), 10, 0x33);
    longer[2] = static_cast<std::uint8_t>(longer.size() + 2 - 5);
    const std::uint32_t crc = p.checksum.compute(longer.data() + 2, longer.size() - 2);
    longer.push_back(static_cast<std::uint8_t>(crc >> 8));
    longer.push_back(static_cast<std::uint8_t>(crc));
    Bytes bad = one;
    bad[2] = 200;  // 205 bytes: beyond max_length
    Bytes stream = longer;
    stream.insert(stream.end(), bad.begin(), bad.end());
    stream.insert(stream.end(), one.begin(), one.end());
    const Decoded r = decodeAll(p, stream, 5);
    EXPECT_EQ(r.samples.size(), 2u);
    EXPECT_EQ(r.stats.badLength, 1u);
    EXPECT_EQ(r.stats.bytes, r.stats.frameBytes + r.stats.discardedBytes + r.buffered);
}

TEST(FrameDecoder, TextLinesDecodeAndBadLinesAreCounted) {
    const FrameProfile p = lineProfile();
    std::vector<Sample> want;
    Bytes bytes = encodedStream(p, 3, 4, &want, 100000);
    const std::string junk =
        "$GYR,1,2,3\r\n"
        "hello\n"
        "$GYR,7,700,x,1,0,20.5\n"
        "\n" +
        std::string(300, 'z') + "\n";
    bytes.insert(bytes.begin() + 10, junk.begin(), junk.end());  // inside the first line: it is lost too
    const Bytes more = encodedStream(p, 2, 5, nullptr, 100000);
    bytes.insert(bytes.end(), more.begin(), more.end());
    const Decoded r = decodeAll(p, bytes, 11);
    EXPECT_EQ(r.samples.size(), 4u);
    EXPECT_EQ(r.stats.badLength, 1u);
    // The first line cut by "$GYR,1,2,3", "hello", the "x", and the first line's remainder.
    EXPECT_EQ(r.stats.malformed, 4u);
    EXPECT_EQ(r.samples[0].sequence, want[1].sequence);
    EXPECT_EQ(r.stats.bytes, r.stats.frameBytes + r.stats.discardedBytes + r.buffered);
}

TEST(FrameDecoder, TheLastFramesFieldsAreShownRawAndInTheirUnits) {
    const FrameProfile p = exampleProfile();
    ProfileFrameDecoder d(p);
    EXPECT_TRUE(d.lastFrameFields().empty());
    Sample s;
    s.sequence = 7;
    s.time_us = 1230;
    s.temperature_c = 25.5f;
    Bytes bytes;
    ProfileFrameEncoder(p).append(s, bytes);
    std::vector<Sample> out;
    d.feed(bytes.data(), bytes.size(), out);
    const std::vector<DecodedField> f = d.lastFrameFields();
    ASSERT_EQ(f.size(), 8u);
    const auto find = [&](FieldQuantity q) {
        return *std::find_if(f.begin(), f.end(), [q](auto& x) { return x.quantity == q; });
    };
    EXPECT_EQ(find(FieldQuantity::Time).raw, 123.0);
    EXPECT_DOUBLE_EQ(find(FieldQuantity::Time).value, 1.23e-3);
    EXPECT_EQ(find(FieldQuantity::Temperature).raw, 25.5 * 128);
    EXPECT_EQ(find(FieldQuantity::Temperature).value, 25.5);
    EXPECT_EQ(find(FieldQuantity::Sequence).value, 7.0);
}

TEST(FrameDecoder, NoAllocationPerFrame) {
    for (const FrameProfile& profile : {builtinFrameProfile(), exampleProfile(), crc32Profile(), lineProfile()}) {
        Bytes bytes = encodedStream(profile, 3000, 21);
        for (std::size_t i = 0; i < bytes.size(); i += 997) bytes[i] ^= 0x41;  // some damage to resync from
        ProfileFrameDecoder d(profile);
        std::vector<Sample> out;
        for (const std::size_t chunk : {std::size_t{1}, std::size_t{13}, std::size_t{512}, bytes.size()}) {
            d.reset();
            out.clear();
            out.reserve(d.maxSamples(bytes.size()));
            const std::size_t capacity = out.capacity();
            const std::size_t before = nf::test::gAllocations.load();
            for (std::size_t at = 0; at < bytes.size(); at += chunk)
                d.feed(bytes.data() + at, std::min(chunk, bytes.size() - at), out);
            EXPECT_EQ(nf::test::gAllocations.load() - before, 0u) << profile.name << " chunk " << chunk;
            EXPECT_EQ(out.capacity(), capacity);
            EXPECT_GT(out.size(), 2800u) << profile.name;
        }
    }
}

}  // namespace
