// Mutated streams for three binary profiles (the built-in frame, the example board, a CRC-32
// board with a u16 length field) and the text-line form: no crash (run it under the
// sanitizers), statistics that add up, and recovery: a clean run appended after the damage
// is decoded completely, unless a bogus candidate straddling the two passes its checksum by
// chance, which must be rare. NF_FRAME_FUZZ_INPUTS sets the inputs per profile (default
// 20000 for ctest; docs/devices.md gives the 1 M run).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "devices/protocol/profile_decoder.h"
#include "frame_test_support.h"

namespace {

using namespace nf::protocol;
using namespace nf::frametest;
using nf::Sample;

std::size_t inputsPerProfile() {
    const char* v = std::getenv("NF_FRAME_FUZZ_INPUTS");
    return v ? static_cast<std::size_t>(std::strtoull(v, nullptr, 10)) : 20000;
}

void mutate(Bytes& b, nf::Random& rng, const FrameProfile& p) {
    if (b.empty()) return;
    const std::size_t at = rng.next() % b.size();
    switch (rng.next() % 7) {
    case 0: b[at] ^= static_cast<std::uint8_t>(1u << (rng.next() % 8)); break;
    case 1: b[at] = static_cast<std::uint8_t>(rng.next()); break;
    case 2: {  // a burst of garbage
        Bytes g(1 + rng.next() % 40);
        for (auto& x : g) x = static_cast<std::uint8_t>(rng.next());
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), g.begin(), g.end());
        break;
    }
    case 3:
        b.erase(b.begin() + static_cast<std::ptrdiff_t>(at),
                b.begin() + static_cast<std::ptrdiff_t>(std::min(b.size(), at + 1 + rng.next() % 50)));
        break;
    case 4: {  // a false sync (or prefix), the worst kind of garbage
        const Bytes s = p.form == FrameForm::Line ? Bytes(p.prefix.begin(), p.prefix.end()) : p.sync;
        b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), s.begin(), s.end());
        break;
    }
    case 5: {  // a length byte (or a line end) set to anything
        b[at] = p.form == FrameForm::Line ? '\n' : static_cast<std::uint8_t>(rng.next() % 256);
        break;
    }
    default: b.resize(at); break;  // the stream cut short
    }
}

void fuzz(const FrameProfile& profile, std::uint64_t seed) {
    const std::size_t inputs = inputsPerProfile();
    std::vector<Sample> cleanSamples;
    const Bytes clean =
        encodedStream(profile, 1 + 2 * kMaxProfileFrameBytes / profile.maxFrameBytes() + 8, seed + 1, &cleanSamples);
    nf::Random rng(seed);
    ProfileFrameDecoder decoder(profile);
    std::vector<Sample> out;
    out.reserve(8192);
    std::size_t done = 0, collisions = 0;
    while (done < inputs) {
        const Bytes base = encodedStream(profile, 2 + rng.next() % 12, rng.next());
        for (int variant = 0; variant < 50 && done < inputs; ++variant, ++done) {
            Bytes mutated = base;
            const int mutations = 1 + static_cast<int>(rng.next() % 4);
            for (int m = 0; m < mutations; ++m) mutate(mutated, rng, profile);
            decoder.reset();
            out.clear();
            for (const Bytes* part : {static_cast<const Bytes*>(&mutated), &clean})
                for (std::size_t at = 0; at < part->size();) {
                    const std::size_t n = std::min<std::size_t>(1 + rng.next() % 80, part->size() - at);
                    decoder.feed(part->data() + at, n, out);
                    at += n;
                }
            const GyroDecoderStats& st = decoder.stats();
            ASSERT_EQ(st.bytes, mutated.size() + clean.size());
            ASSERT_EQ(st.bytes, st.frameBytes + st.discardedBytes + decoder.bufferedBytes())
                << profile.name << " " << done;
            ASSERT_EQ(st.sampleFrames, out.size());
            // Recovered: the clean run's last frames are all there, in order. Their counters
            // depend on what came before (narrow counters are extended by differencing), so
            // the check is on what a frame carries alone.
            const std::size_t tail = cleanSamples.size() - 1;
            bool recovered = out.size() >= tail && decoder.bufferedBytes() == 0;
            for (std::size_t k = 0; recovered && k < tail; ++k) {
                const Sample& got = out[out.size() - tail + k];
                const Sample& want = cleanSamples[cleanSamples.size() - tail + k];
                if (profile.field(FieldQuantity::Flags)) recovered = got.flags == want.flags;
                if (profile.field(FieldQuantity::Temperature))
                    recovered = recovered && std::abs(got.temperature_c - want.temperature_c) < 0.01f;
                if (k > 0) recovered = recovered && got.sequence == out[out.size() - tail + k - 1].sequence + 1;
            }
            if (!recovered) ++collisions;
        }
    }
    std::printf("%s: %zu mutated inputs, %zu not recovered\n", profile.name.c_str(), done, collisions);
    EXPECT_EQ(done, inputs);
    // A checksum passing by chance on a candidate straddling the damage: the 8-bit-free
    // profiles here (16 and 32 bits) make that about 1 in 65536 candidates; lines have none.
    EXPECT_LE(collisions, inputs / 1000 + (profile.form == FrameForm::Line ? inputs / 50 : 0)) << profile.name;
}

TEST(FrameFuzz, BuiltInProfile) { fuzz(builtinFrameProfile(), 100); }
TEST(FrameFuzz, ExampleBoard) { fuzz(exampleProfile(), 200); }
TEST(FrameFuzz, Crc32LengthFieldBoard) { fuzz(crc32Profile(), 300); }
TEST(FrameFuzz, TextLines) { fuzz(lineProfile(), 400); }

}  // namespace
