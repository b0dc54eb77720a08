#include "devices/protocol/gyro_decoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "core/checksum.h"
#include "core/random.h"

#include "board_samples.h"
#include "counting_allocator.h"

namespace {

using namespace nf::protocol;
using nf::Sample;
using Bytes = std::vector<std::uint8_t>;
using Stats = GyroDecoderStats;

bool sameSample(const Sample& a, const Sample& b) { return std::memcmp(&a, &b, sizeof(Sample)) == 0; }

::testing::AssertionResult sameSamples(const std::vector<Sample>& got, const std::vector<Sample>& want) {
    if (got.size() != want.size())
        return ::testing::AssertionFailure() << got.size() << " samples, expected " << want.size();
    for (std::size_t i = 0; i < got.size(); ++i)
        if (!sameSample(got[i], want[i]))
            return ::testing::AssertionFailure()
                   << "sample " << i << " differs (sequence " << got[i].sequence << " vs " << want[i].sequence << ")";
    return ::testing::AssertionSuccess();
}

Sample randomSample(nf::Random& rng, std::uint32_t sequence) { return nf::test::randomWireSample(rng, sequence); }

// A sample exactly as it comes out of the wire, so that decoded samples compare bit-exact.
Sample quantised(const Sample& s) {
    std::uint8_t f[kSampleFrameBytes];
    encodeSampleFrame(s, f);
    return decodeSamplePayload(f + kHeaderBytes);
}

// What a handler saw, reduced to something cheap to compare.
struct ControlLog {
    std::size_t count = 0;
    std::uint32_t digest = 0;                               // CRC-32 over the type and payload of every frame
    std::vector<std::pair<FrameType, std::string>> frames;  // filled only when keep is set
    bool keep = false;

    void add(const ControlFrame& c) {
        ++count;
        const auto type = static_cast<std::uint8_t>(c.type);
        digest = nf::crc32Update(digest, &type, 1);
        digest = nf::crc32Update(digest, c.payload.data(), c.payload.size());
        if (keep) frames.emplace_back(c.type, std::string(payloadText(c.payload)));
    }
    bool operator==(const ControlLog& o) const { return count == o.count && digest == o.digest; }
};

struct Decoded {
    std::vector<Sample> samples;
    ControlLog controls;
    Stats stats;
    std::size_t buffered = 0;
};

// Feeds `bytes` in pieces whose sizes `nextChunk(remaining)` chooses.
template <class NextChunk>
Decoded decodeInChunks(const Bytes& bytes, NextChunk&& nextChunk, bool keepControls = false) {
    Decoded d;
    d.controls.keep = keepControls;
    GyroFrameDecoder decoder([&](const ControlFrame& c) { d.controls.add(c); });
    std::size_t at = 0;
    while (at < bytes.size()) {
        const std::size_t n =
            std::min<std::size_t>(std::max<std::size_t>(nextChunk(bytes.size() - at), 1), bytes.size() - at);
        decoder.feed(bytes.data() + at, n, d.samples);
        at += n;
    }
    d.stats = decoder.stats();
    d.buffered = decoder.bufferedBytes();
    return d;
}

Decoded decodeWhole(const Bytes& bytes, bool keepControls = false) {
    return decodeInChunks(
        bytes, [](std::size_t n) { return n; }, keepControls);
}

// A stream under construction, with the samples it should decode to.
struct StreamBuilder {
    Bytes bytes;
    std::vector<Sample> samples;

    void sample(const Sample& s) {
        appendSampleFrame(bytes, s);
        samples.push_back(quantised(s));
    }
    void garbage(const Bytes& g) { bytes.insert(bytes.end(), g.begin(), g.end()); }
};

Bytes cleanStream(std::size_t frames, std::uint32_t firstSequence, std::vector<Sample>* samples, std::uint64_t seed) {
    nf::Random rng(seed);
    StreamBuilder b;
    for (std::size_t i = 0; i < frames; ++i) b.sample(randomSample(rng, firstSequence + static_cast<std::uint32_t>(i)));
    if (samples) *samples = b.samples;
    return b.bytes;
}

Bytes randomBytes(nf::Random& rng, std::size_t n) {
    Bytes b(n);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng.next());
    return b;
}

// ---- an independent reference: §1.1 and §1.3 read literally, one byte at a time ---------

struct Reference {
    std::vector<Sample> samples;
    std::vector<std::pair<std::size_t, std::size_t>> extents;  // [begin, end) of accepted frames
    std::size_t controls = 0;
    Stats stats;
    std::size_t buffered = 0;
};

Reference referenceDecode(const Bytes& b) {
    Reference r;
    Stats& st = r.stats;
    st.bytes = b.size();
    bool locked = true;
    bool haveSequence = false;
    std::uint32_t last = 0;
    auto drop = [&](std::uint64_t* reason) {
        if (reason) ++*reason;
        if (locked) ++st.resyncs;
        locked = false;
        ++st.discardedBytes;
    };
    std::size_t i = 0;
    while (i < b.size()) {
        const std::size_t avail = b.size() - i;
        if (b[i] != 0xA5) {
            drop(nullptr);
            ++i;
            continue;
        }
        if (avail < 2) break;
        if (b[i + 1] != 0x5A) {
            drop(nullptr);
            ++i;
            continue;
        }
        if (avail < 6) break;
        if (b[i + 2] != 1) {
            drop(&st.badVersion);
            ++i;
            continue;
        }
        const std::uint8_t type = b[i + 3];
        const std::size_t len = b[i + 4] | b[i + 5] << 8;
        const bool plausible = type == 0x01   ? len == 28
                               : type == 0x11 ? len == 24
                               : type == 0x7F ? len >= 2 && len <= 1024
                                              : len <= 1024;
        if (!plausible) {
            drop(&st.badLength);
            ++i;
            continue;
        }
        if (avail < len + 8) break;
        const std::uint16_t crc = nf::crc16Ccitt(&b[i + 2], len + 4);
        if (crc != (b[i + 6 + len] | b[i + 7 + len] << 8)) {
            drop(&st.crcErrors);
            ++i;
            continue;
        }
        locked = true;
        ++st.frames;
        st.frameBytes += len + 8;
        r.extents.emplace_back(i, i + len + 8);
        if (type == 0x01) {
            const Sample s = decodeSamplePayload(&b[i + 6]);
            if (haveSequence && s.sequence != last + 1) {
                const std::uint32_t missing = s.sequence - last - 1;
                if (missing < 0x80000000u) {
                    ++st.sequenceGaps;
                    st.lostFrames += missing;
                } else ++st.sequenceRegressions;
            }
            haveSequence = true;
            last = s.sequence;
            ++st.sampleFrames;
            r.samples.push_back(s);
        } else {
            ++r.controls;
            if (type == 0x10) ++st.identityFrames;
            else if (type == 0x11) ++st.configFrames;
            else if (type == 0x12) ++st.ackFrames;
            else if (type == 0x7F) ++st.errorFrames;
            else ++st.unknownTypeFrames;
        }
        i += len + 8;
    }
    r.buffered = b.size() - i;
    return r;
}

::testing::AssertionResult matchesReference(const Decoded& d, const Bytes& input) {
    const Reference r = referenceDecode(input);
    if (!(d.stats == r.stats)) return ::testing::AssertionFailure() << "stats differ from the reference";
    if (d.buffered != r.buffered) return ::testing::AssertionFailure() << "buffered bytes differ";
    if (d.controls.count != r.controls) return ::testing::AssertionFailure() << "control frames differ";
    return sameSamples(d.samples, r.samples);
}

// Whether an accepted frame straddles `boundary`: only a CRC that matched by chance can
// make a frame of bytes from both sides.
bool acceptedAcross(const Reference& r, std::size_t boundary) {
    return std::any_of(r.extents.begin(), r.extents.end(),
                       [&](const auto& e) { return e.first < boundary && e.second > boundary; });
}

// Relations that hold for any input whatsoever.
::testing::AssertionResult consistent(const Stats& s, std::size_t buffered, std::size_t samplesOut) {
    auto fail = [](const char* what) { return ::testing::AssertionFailure() << what; };
    if (s.bytes != s.frameBytes + s.discardedBytes + buffered) return fail("bytes != frame + discarded + buffered");
    if (s.frames !=
        s.sampleFrames + s.identityFrames + s.configFrames + s.ackFrames + s.errorFrames + s.unknownTypeFrames)
        return fail("frames != sum by type");
    if (s.sampleFrames != samplesOut) return fail("sampleFrames != samples delivered");
    if (s.sampleFrames > s.bytes / kSampleFrameBytes || s.frames > s.bytes / kFrameOverheadBytes)
        return fail("more frames than bytes allow");
    if (s.frameBytes < s.sampleFrames * kSampleFrameBytes + (s.frames - s.sampleFrames) * kFrameOverheadBytes)
        return fail("frameBytes too small for the frames");
    if (s.crcErrors + s.badVersion + s.badLength > s.discardedBytes) return fail("refusals without discarded bytes");
    if ((s.resyncs == 0) != (s.discardedBytes == 0)) return fail("resyncs and discarded bytes disagree");
    if (s.resyncs > s.frames + 1) return fail("more resyncs than frames + 1");
    if (s.sequenceGaps > s.lostFrames) return fail("a gap without lost frames");
    if (s.sampleFrames > 0 && s.sequenceGaps + s.sequenceRegressions > s.sampleFrames - 1)
        return fail("more sequence jumps than sample pairs");
    if (buffered >= kMaxFrameBytes) return fail("buffered a whole frame or more");
    return ::testing::AssertionSuccess();
}

}  // namespace

// ---- clean streams -----------------------------------------------------------------------

TEST(GyroDecoder, CleanStreamDecodesEverySampleWithNoErrors) {
    std::vector<Sample> want;
    const Bytes bytes = cleanStream(1000, 77, &want, 1);
    const Decoded d = decodeWhole(bytes);
    EXPECT_TRUE(sameSamples(d.samples, want));
    Stats expected;
    expected.bytes = expected.frameBytes = bytes.size();
    expected.frames = expected.sampleFrames = 1000;
    EXPECT_EQ(d.stats, expected);
    EXPECT_EQ(d.buffered, 0u);
}

TEST(GyroDecoder, DocumentExampleDecodes) {
    const Bytes frame = {0xA5, 0x5A, 0x01, 0x01, 0x1C, 0x00, 0x01, 0x00, 0x00, 0x00, 0xE8, 0x03,
                         0x00, 0x00, 0x27, 0x00, 0x00, 0x00, 0xD2, 0x01, 0x00, 0x00, 0x00, 0x00,
                         0xC4, 0x09, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x48, 0xA5};
    const Decoded d = decodeWhole(frame);
    ASSERT_EQ(d.samples.size(), 1u);
    const Sample& s = d.samples[0];
    EXPECT_EQ(s.sequence, 1u);
    EXPECT_EQ(s.time_us, 1000u);
    EXPECT_EQ(s.gyro_count, 39u);
    EXPECT_EQ(s.encoder_count, 466u);
    EXPECT_EQ(s.flags, 0u);
    EXPECT_EQ(s.temperature_c, 25.0f);
    EXPECT_EQ(s.tilt_x_rad, 0.0f);
    EXPECT_EQ(s.tilt_y_rad, 0.0f);
}

TEST(GyroDecoder, RandomSamplesRoundTripBitExact) {
    nf::Random rng(5);
    std::vector<Sample> original;
    Bytes bytes;
    for (std::uint32_t i = 0; i < 100000; ++i) {
        Sample s;
        s.sequence = i;
        s.time_us = static_cast<std::uint32_t>(rng.next());
        s.gyro_count = static_cast<std::uint32_t>(rng.next());
        s.encoder_count = static_cast<std::uint32_t>(rng.next());
        s.flags = static_cast<std::uint16_t>(rng.next());
        s.temperature_c = static_cast<float>(-50.0 + 150.0 * rng.uniform());
        s.tilt_x_rad = static_cast<float>((rng.uniform() - 0.5) * 0.01);
        s.tilt_y_rad = static_cast<float>((rng.uniform() - 0.5) * 0.01);
        original.push_back(s);
        appendSampleFrame(bytes, s);
    }
    const Decoded d = decodeWhole(bytes);
    ASSERT_EQ(d.samples.size(), original.size());
    for (std::size_t i = 0; i < original.size(); ++i) {
        const Sample& o = original[i];
        const Sample& g = d.samples[i];
        ASSERT_EQ(g.sequence, o.sequence);
        ASSERT_EQ(g.time_us, o.time_us);
        ASSERT_EQ(g.gyro_count, o.gyro_count);
        ASSERT_EQ(g.encoder_count, o.encoder_count);
        ASSERT_EQ(g.flags, o.flags);
        ASSERT_NEAR(g.temperature_c, o.temperature_c, 0.005 + std::abs(o.temperature_c) * 0x1p-23);
        ASSERT_NEAR(g.tilt_x_rad, o.tilt_x_rad, 0.5e-9 + std::abs(o.tilt_x_rad) * 0x1p-23);
        ASSERT_NEAR(g.tilt_y_rad, o.tilt_y_rad, 0.5e-9 + std::abs(o.tilt_y_rad) * 0x1p-23);
        ASSERT_TRUE(sameSample(g, quantised(o)));
    }
}

// ---- chunking ----------------------------------------------------------------------------

namespace {

// About 2000 frames of every kind, with the faults the decoder must get through: garbage,
// a corrupted frame, a fake sync word, a sequence gap, frames of unknown type and version.
Bytes mixedStream(std::uint64_t seed) {
    nf::Random rng(seed);
    StreamBuilder b;
    std::uint32_t seq = 0xFFFFFC00u;  // wraps inside the stream
    for (int i = 0; i < 2000; ++i) {
        const std::uint64_t r = rng.next() % 100;
        if (r < 88) {
            b.sample(randomSample(rng, seq++));
        } else if (r < 91) {
            appendAckFrame(b.bytes, "START");
        } else if (r < 92) {
            appendIdentityFrame(b.bytes, "NF-ACQ-1 sn 0042 fw 1.3");
        } else if (r < 93) {
            appendConfigFrame(b.bytes, BoardConfig{1u << 16, 0.9, 1000.0});
        } else if (r < 94) {
            appendErrorFrame(b.bytes, 3, "not allowed now");
        } else if (r < 96) {
            b.garbage(randomBytes(rng, 1 + rng.next() % 50));
        } else if (r < 97) {
            Bytes bad(kSampleFrameBytes);
            encodeSampleFrame(randomSample(rng, seq++), bad.data());  // lost: a gap follows
            bad[6 + rng.next() % 30] ^= 0x10;
            b.garbage(bad);
        } else if (r < 98) {
            b.garbage({0xA5, 0x5A, 0x01, 0x10, 0x00, 0x04});  // claims 1024 bytes, is not a frame
        } else if (r < 99) {
            const std::uint8_t payload[3] = {1, 2, 3};
            std::uint8_t f[16];
            b.garbage(Bytes(f, f + encodeFrame(static_cast<FrameType>(0x42), payload, f)));
        } else {
            Bytes v2(kSampleFrameBytes);
            encodeSampleFrame(randomSample(rng, 0), v2.data());
            v2[2] = 2;
            b.garbage(v2);
        }
    }
    for (int i = 0; i < 30; ++i) b.sample(randomSample(rng, seq++));  // decides any pending claim
    b.garbage({0xA5, 0x5A, 0x01});                                    // a frame begun, never finished
    return b.bytes;
}

}  // namespace

TEST(GyroDecoder, EverySplitPointGivesTheSameSamplesAndStats) {
    const Bytes bytes = mixedStream(9);
    const Decoded whole = decodeWhole(bytes);
    ASSERT_TRUE(matchesReference(whole, bytes));
    ASSERT_GT(whole.stats.sampleFrames, 1700u);
    ASSERT_GT(whole.stats.crcErrors, 5u);
    ASSERT_GT(whole.stats.badVersion, 5u);
    ASSERT_EQ(whole.buffered, 3u);

    GyroFrameDecoder decoder;
    ControlLog controls;
    decoder.setControlHandler([&](const ControlFrame& c) { controls.add(c); });
    std::vector<Sample> out;
    out.reserve(whole.samples.size() + 1);
    for (std::size_t k = 0; k <= bytes.size(); ++k) {
        decoder.reset();
        controls = {};
        out.clear();
        decoder.feed(bytes.data(), k, out);
        decoder.feed(bytes.data() + k, bytes.size() - k, out);
        ASSERT_TRUE(sameSamples(out, whole.samples)) << "split at " << k;
        ASSERT_EQ(decoder.stats(), whole.stats) << "split at " << k;
        ASSERT_EQ(decoder.bufferedBytes(), whole.buffered) << "split at " << k;
        ASSERT_TRUE(controls == whole.controls) << "split at " << k;
    }
}

TEST(GyroDecoder, OneByteAtATimeAndRandomChunksGiveTheSameResult) {
    const Bytes bytes = mixedStream(10);
    const Decoded whole = decodeWhole(bytes);
    const Decoded bytewise = decodeInChunks(bytes, [](std::size_t) { return 1; });
    EXPECT_TRUE(sameSamples(bytewise.samples, whole.samples));
    EXPECT_EQ(bytewise.stats, whole.stats);
    EXPECT_EQ(bytewise.buffered, whole.buffered);
    EXPECT_TRUE(bytewise.controls == whole.controls);
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
        nf::Random rng(seed);
        const std::size_t maxChunk = seed % 3 == 0 ? 40 : seed % 3 == 1 ? 600 : 5000;
        const Decoded chunked = decodeInChunks(bytes, [&](std::size_t) { return 1 + rng.next() % maxChunk; });
        ASSERT_TRUE(sameSamples(chunked.samples, whole.samples)) << "seed " << seed;
        ASSERT_EQ(chunked.stats, whole.stats) << "seed " << seed;
        ASSERT_EQ(chunked.buffered, whole.buffered) << "seed " << seed;
        ASSERT_TRUE(chunked.controls == whole.controls) << "seed " << seed;
    }
}

// ---- faults ------------------------------------------------------------------------------

TEST(GyroDecoder, GarbageBeforeAndBetweenFramesIsCountedAndSkipped) {
    std::vector<Sample> want;
    const Bytes frames = cleanStream(3, 1, &want, 2);
    const Bytes g1 = {0x00, 0x11, 0xA5, 0x22, 0xA5, 0xA5, 0x33};  // sync bytes without their pair
    const Bytes g2 = {0x5A, 0x5A, 0xFF};
    Bytes bytes = g1;
    bytes.insert(bytes.end(), frames.begin(), frames.begin() + 36);
    bytes.insert(bytes.end(), g2.begin(), g2.end());
    bytes.insert(bytes.end(), frames.begin() + 36, frames.end());
    const Decoded d = decodeWhole(bytes);
    EXPECT_TRUE(sameSamples(d.samples, want));
    EXPECT_EQ(d.stats.discardedBytes, g1.size() + g2.size());
    EXPECT_EQ(d.stats.resyncs, 2u);  // once before the first frame, once after it
    EXPECT_EQ(d.stats.crcErrors + d.stats.badLength + d.stats.badVersion, 0u);
    EXPECT_EQ(d.stats.sequenceGaps, 0u);
    EXPECT_TRUE(matchesReference(d, bytes));
}

TEST(GyroDecoder, AFlippedBitInAnyByteLosesOnlyThatFrame) {
    std::vector<Sample> want;
    const Bytes clean = cleanStream(3, 100, &want, 3);
    for (std::size_t byte = 0; byte < kSampleFrameBytes; ++byte) {
        for (int bit = 0; bit < 8; ++bit) {
            Bytes bytes = clean;
            bytes[kSampleFrameBytes + byte] ^= static_cast<std::uint8_t>(1u << bit);
            const Decoded d = decodeWhole(bytes);
            const std::string where = "byte " + std::to_string(byte) + " bit " + std::to_string(bit);
            ASSERT_EQ(d.samples.size(), 2u) << where;
            EXPECT_TRUE(sameSample(d.samples[0], want[0])) << where;
            EXPECT_TRUE(sameSample(d.samples[1], want[2])) << where;
            EXPECT_EQ(d.stats.sequenceGaps, 1u) << where;
            EXPECT_EQ(d.stats.lostFrames, 1u) << where;
            EXPECT_EQ(d.stats.resyncs, 1u) << where;
            EXPECT_EQ(d.stats.discardedBytes, kSampleFrameBytes) << where;
            EXPECT_EQ(d.buffered, 0u) << where;
            const Stats& s = d.stats;
            if (byte < 2) {
                EXPECT_EQ(s.crcErrors + s.badVersion + s.badLength, 0u) << where;  // no sync word, no candidate
            } else if (byte == 2) {
                EXPECT_EQ(s.badVersion, 1u) << where;
            } else if (byte == 3) {
                EXPECT_EQ(s.crcErrors + s.badLength, 1u) << where;  // another type: wrong length or CRC
            } else if (byte < 6) {
                EXPECT_EQ(s.badLength, 1u) << where;
            } else {
                EXPECT_EQ(s.crcErrors, 1u) << where;
                EXPECT_EQ(s.badVersion + s.badLength, 0u) << where;
            }
            ASSERT_TRUE(matchesReference(d, bytes)) << where;
        }
    }
}

TEST(GyroDecoder, TruncatedFramesDoNotHideTheFramesAfterThem) {
    std::vector<Sample> want;
    const Bytes good = cleanStream(40, 500, &want, 4);  // 1440 bytes: more than any claimed length
    for (std::size_t cut = 1; cut < kSampleFrameBytes; ++cut) {
        Bytes bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut));
        bytes.insert(bytes.end(), good.begin() + 36, good.end());  // frame 0 cut short
        const Decoded d = decodeWhole(bytes);
        const std::vector<Sample> rest(want.begin() + 1, want.end());
        ASSERT_TRUE(sameSamples(d.samples, rest)) << "cut " << cut;
        EXPECT_EQ(d.stats.discardedBytes, cut) << "cut " << cut;
        EXPECT_EQ(d.buffered, 0u) << "cut " << cut;
        ASSERT_TRUE(matchesReference(d, bytes)) << "cut " << cut;
    }
}

TEST(GyroDecoder, AFrameCutAtTheEndIsHeldBackNotCounted) {
    const Bytes good = cleanStream(2, 0, nullptr, 5);
    for (std::size_t cut = 1; cut < kSampleFrameBytes; ++cut) {
        const Bytes bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(36 + cut));
        const Decoded d = decodeWhole(bytes);
        EXPECT_EQ(d.samples.size(), 1u);
        EXPECT_EQ(d.buffered, cut);
        EXPECT_EQ(d.stats.discardedBytes + d.stats.crcErrors + d.stats.resyncs, 0u);
    }
}

TEST(GyroDecoder, AFrameHiddenInsideABogusFramesExtentIsFound) {
    // An identity frame whose payload is a whole sample frame: intact, it is an identity frame;
    // with its sync word broken, the sample frame inside is what the stream holds.
    Sample inner;
    inner.sequence = 0x5AA5;
    std::uint8_t innerFrame[kSampleFrameBytes];
    encodeSampleFrame(inner, innerFrame);
    Bytes outer(kMaxFrameBytes);
    outer.resize(encodeFrame(FrameType::Identity, innerFrame, outer.data()));

    Decoded intact = decodeWhole(outer, true);
    EXPECT_EQ(intact.samples.size(), 0u);
    ASSERT_EQ(intact.controls.frames.size(), 1u);
    EXPECT_EQ(intact.controls.frames[0].second.size(), kSampleFrameBytes);
    EXPECT_EQ(intact.stats.discardedBytes, 0u);

    // Broken: sync word, version, length (1060, impossible), the inner frame, the outer CRC.
    const std::vector<std::pair<std::size_t, std::uint8_t>> breaks = {{0, 0x01}, {1, 0x01}, {2, 0x01},  {5, 0x04},
                                                                      {6, 0x01}, {7, 0x01}, {20, 0x01}, {43, 0x01}};
    for (const auto& [broken, mask] : breaks) {
        Bytes bytes = outer;
        bytes[broken] ^= mask;
        const Decoded d = decodeWhole(bytes);
        if (broken < 6) {
            ASSERT_EQ(d.samples.size(), 1u) << broken;
            EXPECT_TRUE(sameSample(d.samples[0], quantised(inner)));
        } else if (broken == 43) {
            ASSERT_EQ(d.samples.size(), 1u) << broken;  // the CRC failed; the inner frame is intact
            EXPECT_EQ(d.stats.crcErrors, 1u);
        } else {
            EXPECT_EQ(d.samples.size(), 0u) << broken;  // the inner frame itself is broken
        }
        ASSERT_TRUE(matchesReference(d, bytes)) << broken;
    }
}

TEST(GyroDecoder, FakeSyncWordsInsidePayloadsAreHarmless) {
    nf::Random rng(6);
    StreamBuilder b;
    for (std::uint32_t i = 0; i < 200; ++i) {
        Sample s = randomSample(rng, i);
        s.time_us = 0x015AA5u;  // A5 5A 01 00 in the payload
        s.gyro_count = 0x001C0101u;
        b.sample(s);
    }
    const Decoded d = decodeWhole(b.bytes);
    EXPECT_TRUE(sameSamples(d.samples, b.samples));
    EXPECT_EQ(d.stats.discardedBytes, 0u);
    // And when hunting starts mid-frame, the fakes are refused and the next real frame found.
    const Bytes fromMiddle(b.bytes.begin() + 9, b.bytes.end());
    const Decoded m = decodeWhole(fromMiddle);
    EXPECT_TRUE(sameSamples(m.samples, std::vector<Sample>(b.samples.begin() + 1, b.samples.end())));
    EXPECT_EQ(m.stats.discardedBytes, 27u);
    EXPECT_EQ(m.stats.resyncs, 1u);
    EXPECT_TRUE(matchesReference(m, fromMiddle));
}

TEST(GyroDecoder, ImpossibleLengthsAreRefusedAtOnce) {
    std::vector<Sample> want;
    const Bytes good = cleanStream(5, 0, &want, 7);
    for (const Bytes& header : std::vector<Bytes>{{0xA5, 0x5A, 0x01, 0x10, 0xFF, 0xFF},     // 65535 > 1024
                                                  {0xA5, 0x5A, 0x01, 0x10, 0x01, 0x04},     // 1025
                                                  {0xA5, 0x5A, 0x01, 0x01, 0x1D, 0x00},     // sample of 29
                                                  {0xA5, 0x5A, 0x01, 0x11, 0x1C, 0x00},     // config of 28
                                                  {0xA5, 0x5A, 0x01, 0x7F, 0x01, 0x00}}) {  // error of 1
        Bytes bytes = header;
        bytes.insert(bytes.end(), good.begin(), good.end());
        GyroFrameDecoder decoder;
        std::vector<Sample> out;
        // Decided with the header alone, before any of the claimed bytes arrive.
        decoder.feed(header.data(), header.size(), out);
        EXPECT_EQ(decoder.stats().badLength, 1u);
        EXPECT_EQ(decoder.bufferedBytes(), 0u);
        decoder.feed(good.data(), good.size(), out);
        EXPECT_TRUE(sameSamples(out, want));
        EXPECT_EQ(decoder.stats().discardedBytes, header.size());
        EXPECT_TRUE(matchesReference(decodeWhole(bytes), bytes));
    }
}

TEST(GyroDecoder, ALongClaimedLengthIsWaitedForThenRefusedWithoutSkipping) {
    std::vector<Sample> want;
    const Bytes good = cleanStream(40, 0, &want, 8);
    Bytes bytes = {0xA5, 0x5A, 0x01, 0x12, 0x00, 0x04};  // an ack of 1024 bytes
    bytes.insert(bytes.end(), good.begin(), good.end());
    GyroFrameDecoder decoder;
    std::vector<Sample> out;
    decoder.feed(bytes.data(), 6 + 1000, out);
    EXPECT_TRUE(out.empty());  // undecided: the frames behind it wait
    EXPECT_EQ(decoder.bufferedBytes(), 1006u);
    decoder.feed(bytes.data() + 1006, bytes.size() - 1006, out);
    EXPECT_TRUE(sameSamples(out, want));
    EXPECT_EQ(decoder.stats().crcErrors, 1u);
    EXPECT_EQ(decoder.stats().discardedBytes, 6u);
}

TEST(GyroDecoder, MaximumLengthFrameIsAccepted) {
    const std::string text(kMaxPayloadBytes, 'z');
    Bytes bytes;
    appendIdentityFrame(bytes, text);
    appendSampleFrame(bytes, Sample{});
    const Decoded d = decodeInChunks(
        bytes, [](std::size_t) { return 100; }, true);
    ASSERT_EQ(d.controls.frames.size(), 1u);
    EXPECT_EQ(d.controls.frames[0].second, text);
    EXPECT_EQ(d.samples.size(), 1u);
    EXPECT_EQ(d.stats.discardedBytes, 0u);
}

TEST(GyroDecoder, UnknownVersionIsRefused) {
    std::vector<Sample> want;
    Bytes bytes = cleanStream(3, 0, &want, 9);
    bytes[2] = 2;
    const Decoded d = decodeWhole(bytes);
    EXPECT_TRUE(sameSamples(d.samples, std::vector<Sample>(want.begin() + 1, want.end())));
    EXPECT_EQ(d.stats.badVersion, 1u);
}

// ---- sequence numbers --------------------------------------------------------------------

namespace {

Stats statsOfSequences(const std::vector<std::uint32_t>& sequences) {
    Bytes bytes;
    for (std::uint32_t s : sequences) {
        Sample x;
        x.sequence = s;
        appendSampleFrame(bytes, x);
    }
    return decodeWhole(bytes).stats;
}

}  // namespace

TEST(GyroDecoder, SequenceGapsAreCountedAcrossTheWrap) {
    Stats s = statsOfSequences({0xFFFFFFFDu, 0xFFFFFFFEu, 0xFFFFFFFFu, 0u, 1u, 2u});
    EXPECT_EQ(s.sequenceGaps, 0u);
    EXPECT_EQ(s.lostFrames, 0u);

    s = statsOfSequences({0xFFFFFFFEu, 1u});  // 0xFFFFFFFF and 0 lost
    EXPECT_EQ(s.sequenceGaps, 1u);
    EXPECT_EQ(s.lostFrames, 2u);

    s = statsOfSequences({10, 11, 15, 16, 1016, 1017});
    EXPECT_EQ(s.sequenceGaps, 2u);
    EXPECT_EQ(s.lostFrames, 3u + 999u);
    EXPECT_EQ(s.sequenceRegressions, 0u);
}

TEST(GyroDecoder, RepeatedAndBackwardSequencesAreCountedSeparately) {
    Stats s = statsOfSequences({5, 5, 6, 7});
    EXPECT_EQ(s.sequenceRegressions, 1u);
    EXPECT_EQ(s.sequenceGaps, 0u);
    EXPECT_EQ(s.lostFrames, 0u);

    s = statsOfSequences({5000000, 5000001, 0, 1, 2});  // a board restart
    EXPECT_EQ(s.sequenceRegressions, 1u);
    EXPECT_EQ(s.sequenceGaps, 0u);

    // Forward jumps of up to half the circle are gaps, anything further is behind.
    s = statsOfSequences({0u, 0x80000000u});  // 2^31 - 1 lost
    EXPECT_EQ(s.sequenceGaps, 1u);
    EXPECT_EQ(s.lostFrames, 0x7FFFFFFFu);
    s = statsOfSequences({0u, 0x80000001u});
    EXPECT_EQ(s.sequenceRegressions, 1u);
    EXPECT_EQ(s.sequenceGaps, 0u);
}

// ---- other frame types -------------------------------------------------------------------

TEST(GyroDecoder, ControlFramesAreDeliveredWithTheirPayloadsInStreamOrder) {
    Bytes bytes;
    appendIdentityFrame(bytes, "NF-ACQ-1 sn 0042 fw 1.3");
    appendConfigFrame(bytes, BoardConfig{1u << 20, 0.98765, 2000.0});
    appendAckFrame(bytes, "START");
    Sample s;
    s.sequence = 1;
    appendSampleFrame(bytes, s);
    s.sequence = 2;
    appendSampleFrame(bytes, s);
    appendAckFrame(bytes, "STOP");
    s.sequence = 3;
    appendSampleFrame(bytes, s);  // in flight when STOP arrived
    appendErrorFrame(bytes, 3, "not allowed now: RATE while streaming");
    const std::uint8_t future[4] = {9, 8, 7, 6};
    std::uint8_t f[16];
    const std::size_t n = encodeFrame(static_cast<FrameType>(0x20), future, f);
    bytes.insert(bytes.end(), f, f + n);

    struct Seen {
        FrameType type;
        Bytes payload;
        std::size_t sampleIndex;
    };
    std::vector<Seen> seen;
    GyroFrameDecoder decoder([&](const ControlFrame& c) {
        seen.push_back({c.type, Bytes(c.payload.begin(), c.payload.end()), c.sampleIndex});
    });
    std::vector<Sample> out;
    decoder.feed(bytes.data(), bytes.size(), out);

    ASSERT_EQ(seen.size(), 6u);
    EXPECT_EQ(seen[0].type, FrameType::Identity);
    EXPECT_EQ(payloadText(seen[0].payload), "NF-ACQ-1 sn 0042 fw 1.3");
    EXPECT_EQ(seen[1].type, FrameType::Config);
    const auto config = decodeConfigPayload(seen[1].payload);
    ASSERT_TRUE(config.has_value());
    EXPECT_EQ(*config, (BoardConfig{1u << 20, 0.98765, 2000.0}));
    EXPECT_EQ(payloadText(seen[2].payload), "START");
    EXPECT_EQ(seen[2].sampleIndex, 0u);
    EXPECT_EQ(seen[3].type, FrameType::Ack);
    EXPECT_EQ(payloadText(seen[3].payload), "STOP");
    EXPECT_EQ(seen[3].sampleIndex, 2u);  // after samples 1 and 2, before 3
    EXPECT_EQ(seen[4].type, FrameType::Error);
    const auto error = decodeErrorPayload(seen[4].payload);
    ASSERT_TRUE(error.has_value());
    EXPECT_EQ(error->code, 3u);
    EXPECT_EQ(error->text, "not allowed now: RATE while streaming");
    EXPECT_EQ(static_cast<int>(seen[5].type), 0x20);
    EXPECT_EQ(seen[5].payload, Bytes(future, future + 4));
    ASSERT_EQ(out.size(), 3u);

    const Stats& st = decoder.stats();
    EXPECT_EQ(st.frames, 9u);
    EXPECT_EQ(st.sampleFrames, 3u);
    EXPECT_EQ(st.identityFrames, 1u);
    EXPECT_EQ(st.configFrames, 1u);
    EXPECT_EQ(st.ackFrames, 2u);
    EXPECT_EQ(st.errorFrames, 1u);
    EXPECT_EQ(st.unknownTypeFrames, 1u);
    EXPECT_EQ(st.frameBytes, bytes.size());
}

TEST(GyroDecoder, WithoutAHandlerControlFramesAreCountedOnly) {
    Bytes bytes;
    appendAckFrame(bytes, "START");
    appendSampleFrame(bytes, Sample{});
    GyroFrameDecoder decoder;
    std::vector<Sample> out;
    decoder.feed(bytes.data(), bytes.size(), out);
    EXPECT_EQ(decoder.stats().ackFrames, 1u);
    EXPECT_EQ(out.size(), 1u);
}

// ---- resources ---------------------------------------------------------------------------

TEST(GyroDecoder, NoAllocationPerFrame) {
    Bytes bytes = mixedStream(11);
    const Bytes more = cleanStream(5000, 0, nullptr, 12);
    bytes.insert(bytes.end(), more.begin(), more.end());

    std::size_t controls = 0;
    GyroFrameDecoder decoder([&](const ControlFrame& c) { controls += c.payload.size() > 0; });
    std::vector<Sample> out;
    for (const std::size_t chunk :
         {std::size_t{1}, std::size_t{7}, std::size_t{35}, std::size_t{576}, std::size_t{4096}, bytes.size()}) {
        decoder.reset();
        out.clear();
        out.reserve(decoder.maxSamples(bytes.size()));
        const std::size_t capacity = out.capacity();
        const std::size_t before = nf::test::gAllocations.load();
        for (std::size_t at = 0; at < bytes.size(); at += chunk)
            decoder.feed(bytes.data() + at, std::min(chunk, bytes.size() - at), out);
        EXPECT_EQ(nf::test::gAllocations.load() - before, 0u) << "chunk " << chunk;
        EXPECT_EQ(out.capacity(), capacity);
        EXPECT_GT(out.size(), 6000u);
    }
    EXPECT_GT(controls, 0u);
}

TEST(GyroDecoder, MaxSamplesBoundsWhatOneFeedAppends) {
    const Bytes bytes = cleanStream(100, 0, nullptr, 13);
    GyroFrameDecoder decoder;
    std::vector<Sample> out;
    decoder.feed(bytes.data(), 50, out);  // one frame out, 14 bytes held
    EXPECT_EQ(out.size(), 1u);
    EXPECT_EQ(decoder.maxSamples(bytes.size() - 50), 99u);
    decoder.feed(bytes.data() + 50, bytes.size() - 50, out);
    EXPECT_EQ(out.size(), 100u);
}

TEST(GyroDecoder, ResetForgetsTailSequenceAndStats) {
    const Bytes bytes = cleanStream(3, 10, nullptr, 14);
    GyroFrameDecoder decoder;
    std::vector<Sample> out;
    decoder.feed(bytes.data(), 50, out);
    decoder.reset();
    EXPECT_EQ(decoder.bufferedBytes(), 0u);
    EXPECT_EQ(decoder.stats(), Stats{});
    const Bytes later = cleanStream(2, 500, nullptr, 15);
    decoder.feed(later.data(), later.size(), out);
    EXPECT_EQ(decoder.stats().sequenceGaps, 0u);  // 10 -> 500 is not a gap after a reset
    EXPECT_EQ(decoder.stats().resyncs, 0u);
}

// ---- randomised ----------------------------------------------------------------------------

namespace {

// One random change to a byte string.
void mutate(Bytes& b, nf::Random& rng) {
    const auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng.next() % n); };
    const auto at = static_cast<std::ptrdiff_t>(pick(b.size() + 1));
    switch (rng.next() % 8) {
    case 0:  // bit flip
        if (!b.empty()) b[pick(b.size())] ^= static_cast<std::uint8_t>(1u << pick(8));
        break;
    case 1:  // byte replaced
        if (!b.empty()) b[pick(b.size())] = static_cast<std::uint8_t>(rng.next());
        break;
    case 2: {  // random garbage inserted
        const Bytes g = randomBytes(rng, 1 + pick(64));
        b.insert(b.begin() + at, g.begin(), g.end());
        break;
    }
    case 3: {  // bytes deleted
        const auto n = static_cast<std::ptrdiff_t>(std::min(pick(48) + 1, b.size() - static_cast<std::size_t>(at)));
        b.erase(b.begin() + at, b.begin() + at + n);
        break;
    }
    case 4:  // truncated
        b.resize(static_cast<std::size_t>(at));
        break;
    case 5: {  // a stretch repeated
        const auto n = static_cast<std::ptrdiff_t>(std::min(pick(40) + 1, b.size() - static_cast<std::size_t>(at)));
        const Bytes copy(b.begin() + at, b.begin() + at + n);
        b.insert(b.begin() + at, copy.begin(), copy.end());
        break;
    }
    case 6: {  // a plausible header that is not a frame, possibly claiming up to 1024 bytes
        const std::uint8_t types[] = {0x01, 0x10, 0x11, 0x12, 0x7F, 0x33};
        const std::uint8_t type = types[pick(6)];
        const std::size_t len = type == 0x01 ? 28 : type == 0x11 ? 24 : pick(1025);
        const Bytes h = {0xA5, 0x5A, 0x01, type, static_cast<std::uint8_t>(len), static_cast<std::uint8_t>(len >> 8)};
        b.insert(b.begin() + at, h.begin(), h.end());
        break;
    }
    default: {  // a lone sync word or sync byte
        const Bytes s = rng.next() % 2 ? Bytes{0xA5, 0x5A} : Bytes{0xA5};
        b.insert(b.begin() + at, s.begin(), s.end());
        break;
    }
    }
}

Bytes randomBaseStream(nf::Random& rng, std::uint32_t& seq) {
    Bytes b;
    const std::size_t frames = 3 + rng.next() % 6;
    for (std::size_t i = 0; i < frames; ++i) {
        switch (rng.next() % 10) {
        case 0: appendIdentityFrame(b, std::string(rng.next() % 60, 'i')); break;
        case 1: appendConfigFrame(b, BoardConfig{4096, 1.0, 1000.0}); break;
        case 2: appendAckFrame(b, "START"); break;
        case 3: appendErrorFrame(b, 2, "bad argument: x"); break;
        default: appendSampleFrame(b, randomSample(rng, seq++)); break;
        }
    }
    return b;
}

// Feeds `bytes` in one to three pieces.
void feedInPieces(GyroFrameDecoder& d, const Bytes& bytes, nf::Random& rng, std::vector<Sample>& out) {
    std::size_t at = 0;
    for (int piece = 0; piece < 2 && at < bytes.size(); ++piece) {
        const std::size_t n = static_cast<std::size_t>(rng.next() % (bytes.size() - at + 1));
        d.feed(bytes.data() + at, n, out);
        at += n;
    }
    d.feed(bytes.data() + at, bytes.size() - at, out);
}

}  // namespace

// Any input: no crash (ASan/UBSan), statistics consistent, and recovery: a clean run longer
// than the longest frame, appended after the damage, is decoded completely. The exception is a
// bogus candidate straddling the damage and the clean run whose CRC matches by chance (1 in
// 65536 per candidate): then the reference decoder must show that frame, and it must be rare.
TEST(GyroDecoder, RandomisedMutatedStreamsNeverBreakIt) {
    constexpr int kStreams = 20000;
    constexpr int kVariants = 50;
    std::vector<Sample> cleanSamples;
    const Bytes clean = cleanStream(30, 0xFFFFFFF0u, &cleanSamples, 99);  // 1080 bytes, wraps
    ASSERT_GT(clean.size(), kMaxFrameBytes);

    nf::Random rng(2024);
    GyroFrameDecoder decoder;
    std::size_t controls = 0;
    decoder.setControlHandler([&](const ControlFrame&) { ++controls; });
    std::vector<Sample> out;
    out.reserve(4096);
    Bytes mutated;
    std::size_t inputs = 0;
    std::size_t collisions = 0;
    std::size_t referenceChecks = 0;
    for (int stream = 0; stream < kStreams; ++stream) {
        std::uint32_t seq = static_cast<std::uint32_t>(rng.next());
        const Bytes base = randomBaseStream(rng, seq);
        for (int variant = 0; variant < kVariants; ++variant, ++inputs) {
            mutated = base;
            const int mutations = 1 + static_cast<int>(rng.next() % 4);
            for (int m = 0; m < mutations; ++m) mutate(mutated, rng);

            decoder.reset();
            out.clear();
            controls = 0;
            feedInPieces(decoder, mutated, rng, out);
            feedInPieces(decoder, clean, rng, out);
            const Stats& st = decoder.stats();
            ASSERT_TRUE(consistent(st, decoder.bufferedBytes(), out.size())) << "input " << inputs;
            ASSERT_EQ(st.bytes, mutated.size() + clean.size());

            const bool recovered = out.size() >= cleanSamples.size() && decoder.bufferedBytes() == 0 &&
                                   std::equal(cleanSamples.begin(), cleanSamples.end(),
                                              out.end() - static_cast<std::ptrdiff_t>(cleanSamples.size()), sameSample);
            if (!recovered || inputs % 25 == 0) {
                Bytes all = mutated;
                all.insert(all.end(), clean.begin(), clean.end());
                Decoded d;
                d.samples = out;
                d.stats = st;
                d.buffered = decoder.bufferedBytes();
                d.controls.count = controls;
                ASSERT_TRUE(matchesReference(d, all)) << "input " << inputs;
                ++referenceChecks;
                if (!recovered) {
                    ++collisions;
                    ASSERT_TRUE(acceptedAcross(referenceDecode(all), mutated.size())) << "input " << inputs;
                }
            }
        }
    }
    std::printf("%zu mutated inputs, %zu checked against the reference, %zu CRC collisions\n", inputs, referenceChecks,
                collisions);
    EXPECT_GE(inputs, 1000000u);
    EXPECT_LE(collisions, inputs / 10000);  // observed: 20 per million
}

TEST(GyroDecoder, RandomGarbageMatchesTheReference) {
    nf::Random rng(77);
    for (int i = 0; i < 2000; ++i) {
        // Garbage biased towards the bytes that matter: sync bytes, version 1, sample headers.
        Bytes bytes(1 + rng.next() % 3000);
        const std::uint8_t favourites[] = {0xA5, 0x5A, 0x01, 0x1C, 0x00, 0x10, 0x7F};
        for (auto& b : bytes) b = rng.next() % 4 ? static_cast<std::uint8_t>(rng.next()) : favourites[rng.next() % 7];
        if (i % 2) {
            const Bytes frames = cleanStream(1 + rng.next() % 20, 0, nullptr, rng.next());
            bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(rng.next() % bytes.size()), frames.begin(),
                         frames.end());
        }
        const Decoded d = decodeInChunks(bytes, [&](std::size_t) { return 1 + rng.next() % 300; });
        ASSERT_TRUE(consistent(d.stats, d.buffered, d.samples.size())) << i;
        ASSERT_TRUE(matchesReference(d, bytes)) << i;
    }
}
