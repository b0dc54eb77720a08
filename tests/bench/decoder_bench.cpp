// The acquisition board's frame decoder (devices/protocol/gyro_decoder.h) on a recorded-like
// stream: 32768 sample frames (1.18 MB, 33 s at 1 kHz) fed in the chunk sizes a serial port
// delivers. items/s = frames/s. Target (devices issue): >= 20 million frames/s, for the
// built-in decoder and for the profile-driven one (issue 16). Figures are recorded in
// docs/performance.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/random.h"
#include "devices/protocol/gyro_decoder.h"
#include "devices/protocol/profile_decoder.h"
#include "devices/protocol/profile_encoder.h"

namespace {

using namespace nf::protocol;

constexpr std::size_t kFrames = 32768;

std::string readExampleProfile() {
    std::ifstream in(NF_EXAMPLE_PROFILE);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

nf::Sample randomSample(nf::Random& rng, std::uint32_t sequence) {
    nf::Sample s;
    s.sequence = sequence;
    s.time_us = sequence * 1000u;
    s.gyro_count = static_cast<std::uint32_t>(rng.next());
    s.encoder_count = static_cast<std::uint32_t>(rng.next());
    s.temperature_c = 25.0f;
    s.tilt_x_rad = static_cast<float>(rng.uniform() * 1e-4);
    s.tilt_y_rad = static_cast<float>(rng.uniform() * 1e-4);
    return s;
}

const std::vector<std::uint8_t>& cleanStream() {
    static const std::vector<std::uint8_t> bytes = [] {
        nf::Random rng(1);
        std::vector<std::uint8_t> b;
        b.reserve(kFrames * kSampleFrameBytes);
        for (std::uint32_t i = 0; i < kFrames; ++i) appendSampleFrame(b, randomSample(rng, i));
        return b;
    }();
    return bytes;
}

// One frame in a hundred damaged (a byte changed) and a burst of garbage every 500 frames:
// a bad link, for the cost of resynchronisation.
const std::vector<std::uint8_t>& noisyStream() {
    static const std::vector<std::uint8_t> bytes = [] {
        std::vector<std::uint8_t> b = cleanStream();
        nf::Random rng(2);
        for (std::size_t f = 0; f < kFrames; f += 100) b[f * kSampleFrameBytes + 6 + rng.next() % 30] ^= 0x5A;
        std::vector<std::uint8_t> out;
        for (std::size_t f = 0; f < kFrames; ++f) {
            if (f % 500 == 0)
                for (int i = 0; i < 20; ++i) out.push_back(static_cast<std::uint8_t>(rng.next()));
            const auto at = b.begin() + static_cast<std::ptrdiff_t>(f * kSampleFrameBytes);
            out.insert(out.end(), at, at + kSampleFrameBytes);
        }
        return out;
    }();
    return bytes;
}

// Either decoder (the built-in one, the profile-driven one) over `bytes` in the benchmark's chunks.
template <class Decoder>
void decodeInChunks(benchmark::State& state, Decoder& decoder, const std::vector<std::uint8_t>& bytes) {
    const auto chunk = static_cast<std::size_t>(state.range(0));
    std::vector<nf::Sample> out;
    out.reserve(kFrames + 1);
    for (auto _ : state) {
        decoder.reset();
        out.clear();
        for (std::size_t at = 0; at < bytes.size(); at += chunk)
            decoder.feed(bytes.data() + at, std::min(chunk, bytes.size() - at), out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    if (out.size() + 400 < kFrames) state.SkipWithError("frames lost");
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}

void BM_DecodeClean(benchmark::State& state) {
    GyroFrameDecoder decoder;
    decodeInChunks(state, decoder, cleanStream());
}

// The profile-driven decoder (devices/protocol/profile_decoder.h) on the same 36-byte frames
// read through the built-in profile, and on the example board's 30-byte big-endian
// length-field frames with CRC-16/MODBUS (resources/profiles/board-example-be.json).
const std::vector<std::uint8_t>& exampleStream() {
    static const std::vector<std::uint8_t> bytes = [] {
        FrameProfile p;
        if (!parseFrameProfile(readExampleProfile(), p).empty()) std::abort();
        ProfileFrameEncoder encoder(p);
        nf::Random rng(1);
        std::vector<std::uint8_t> b;
        for (std::uint32_t i = 0; i < kFrames; ++i) {
            nf::Sample s = randomSample(rng, i);
            s.encoder_count = i * 1000u;
            s.gyro_count = i * 37u;
            encoder.append(s, b);
        }
        return b;
    }();
    return bytes;
}

void profileDecodeInChunks(benchmark::State& state, const FrameProfile& profile,
                           const std::vector<std::uint8_t>& bytes) {
    ProfileFrameDecoder decoder(profile);
    decodeInChunks(state, decoder, bytes);
}

void BM_ProfileDecodeBuiltIn(benchmark::State& state) {
    profileDecodeInChunks(state, builtinFrameProfile(), cleanStream());
}
void BM_ProfileDecodeBuiltInNoisy(benchmark::State& state) {
    profileDecodeInChunks(state, builtinFrameProfile(), noisyStream());
}
void BM_ProfileDecodeExampleBoard(benchmark::State& state) {
    static const FrameProfile p = [] {
        FrameProfile q;
        if (!parseFrameProfile(readExampleProfile(), q).empty()) std::abort();
        return q;
    }();
    profileDecodeInChunks(state, p, exampleStream());
}
void BM_DecodeNoisy(benchmark::State& state) {
    GyroFrameDecoder decoder;
    decodeInChunks(state, decoder, noisyStream());
}

void BM_EncodeSampleFrame(benchmark::State& state) {
    nf::Random rng(3);
    std::vector<nf::Sample> samples;
    for (std::uint32_t i = 0; i < 1024; ++i) samples.push_back(randomSample(rng, i));
    std::vector<std::uint8_t> buf(samples.size() * kSampleFrameBytes);
    for (auto _ : state) {
        std::uint8_t* p = buf.data();
        for (const nf::Sample& s : samples) p += encodeSampleFrame(s, p);
        benchmark::DoNotOptimize(buf.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples.size()));
}

}  // namespace

// 4096: a large read; 576: what a USB serial adapter hands over every 16 ms at 1 kHz;
// 36: one frame per read, the worst a driver would do.
BENCHMARK(BM_DecodeClean)->Arg(4096)->ArgName("chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DecodeClean)->Arg(576)->ArgName("usb16ms_chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DecodeClean)->Arg(36)->ArgName("chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DecodeNoisy)->Arg(4096)->ArgName("chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EncodeSampleFrame)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ProfileDecodeBuiltIn)->Arg(4096)->ArgName("chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ProfileDecodeBuiltIn)->Arg(576)->ArgName("usb16ms_chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ProfileDecodeBuiltIn)->Arg(36)->ArgName("chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ProfileDecodeBuiltInNoisy)->Arg(4096)->ArgName("chunk")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ProfileDecodeExampleBoard)->Arg(4096)->ArgName("chunk")->Unit(benchmark::kMicrosecond);
