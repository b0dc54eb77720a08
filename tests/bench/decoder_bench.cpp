// The acquisition board's frame decoder (devices/protocol/gyro_decoder.h) on a recorded-like
// stream: 32768 sample frames (1.18 MB, 33 s at 1 kHz) fed in the chunk sizes a serial port
// delivers. items/s = frames/s. Target (devices issue): >= 20 million frames/s. Figures are
// recorded in docs/performance.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/random.h"
#include "devices/protocol/gyro_decoder.h"

namespace {

using namespace nf::protocol;

constexpr std::size_t kFrames = 32768;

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

void decodeInChunks(benchmark::State& state, const std::vector<std::uint8_t>& bytes) {
    const auto chunk = static_cast<std::size_t>(state.range(0));
    GyroFrameDecoder decoder;
    std::vector<nf::Sample> out;
    out.reserve(kFrames);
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

void BM_DecodeClean(benchmark::State& state) { decodeInChunks(state, cleanStream()); }
void BM_DecodeNoisy(benchmark::State& state) { decodeInChunks(state, noisyStream()); }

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
