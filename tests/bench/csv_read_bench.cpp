// Parser throughput of readCsvRecording on a 1-hour 1 kHz recording (3.6 M rows, ~106 MB),
// the size `find` must handle in well under a second. Run:
//   build/bin/csv_read_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/recording/csv_recording.h"

namespace {

constexpr std::int64_t kRows = 3'600'000;

/// Writes the file once per process (rows like "1234.567000,123.456789012,38") and removes
/// it at exit.
class BenchFile {
public:
    BenchFile() {
        path_ =
            (std::filesystem::temp_directory_path() / ("nf_csv_bench_" + std::to_string(::getpid()) + ".csv")).string();
        std::FILE* f = std::fopen(path_.c_str(), "wb");
        if (!f) return;
        std::fputs("# 1 h at 1 kHz, 10 deg/s\ntime_s,angle_deg,pulses\n", f);
        std::vector<char> buf(1 << 16);
        char* p = buf.data();
        std::uint64_t lcg = 12345;
        for (std::int64_t i = 0; i < kRows; ++i) {
            if (buf.data() + buf.size() - p < 128) {
                std::fwrite(buf.data(), 1, static_cast<std::size_t>(p - buf.data()), f);
                p = buf.data();
            }
            const double t = static_cast<double>(i) * 1e-3;
            const double angle = static_cast<double>(i % 36000) * 0.01 + 1e-9 * static_cast<double>(i % 977);
            lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
            const auto pulses = static_cast<long long>(30 + (lcg >> 60));
            p = std::to_chars(p, buf.data() + buf.size(), t, std::chars_format::fixed, 6).ptr;
            *p++ = ',';
            p = std::to_chars(p, buf.data() + buf.size(), angle, std::chars_format::fixed, 9).ptr;
            *p++ = ',';
            p = std::to_chars(p, buf.data() + buf.size(), pulses).ptr;
            *p++ = '\n';
        }
        std::fwrite(buf.data(), 1, static_cast<std::size_t>(p - buf.data()), f);
        std::fclose(f);
        bytes_ = std::filesystem::file_size(path_);
    }
    ~BenchFile() { std::filesystem::remove(path_); }
    const std::string& path() const { return path_; }
    std::uintmax_t bytes() const { return bytes_; }

private:
    std::string path_;
    std::uintmax_t bytes_ = 0;
};

const BenchFile& benchFile() {
    static const BenchFile file;
    return file;
}

class CountingSink : public nf::EpochSink {
public:
    void consume(std::span<const nf::Epoch> epochs) override {
        for (const nf::Epoch& e : epochs) pulses_ += e.pulses;
        rows_ += static_cast<std::int64_t>(epochs.size());
    }
    std::int64_t pulses_ = 0, rows_ = 0;
};

double peakRssMiB() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

/// User + system CPU time of the whole process (all threads), seconds.
double processCpuSeconds() {
    rusage u{};
    ::getrusage(RUSAGE_SELF, &u);
    const auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
    };
    return seconds(u.ru_utime) + seconds(u.ru_stime);
}

void BM_ReadCsv(benchmark::State& state) {
    const BenchFile& file = benchFile();
    const int threads = static_cast<int>(state.range(0));
    std::vector<std::unique_ptr<CountingSink>> sinks;
    int chunks = 0;
    const double cpuBefore = processCpuSeconds();
    for (auto _ : state) {
        sinks.clear();
        const nf::CsvReadResult r = nf::readCsvRecording(
            file.path(), threads,
            [&](int) {
                sinks.push_back(std::make_unique<CountingSink>());
                return sinks.back().get();
            },
            &chunks);
        if (!r.ok() || r.rows != static_cast<std::uint64_t>(kRows)) {
            state.SkipWithError(r.ok() ? "wrong row count" : r.error.c_str());
            break;
        }
        benchmark::DoNotOptimize(sinks.front()->pulses_);
    }
    state.counters["rows/s"] =
        benchmark::Counter(static_cast<double>(kRows), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["MB/s"] =
        benchmark::Counter(static_cast<double>(file.bytes()) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
    // Throughput per core-second over all threads: on a shared machine, where another
    // process can hold the second core, this still shows what each parsing thread does.
    const double cpu = processCpuSeconds() - cpuBefore;
    if (cpu > 0.0)
        state.counters["rows/cpu_s"] = static_cast<double>(kRows) * static_cast<double>(state.iterations()) / cpu;
    state.counters["chunks"] = chunks;
    state.counters["peak_rss_MiB"] = peakRssMiB();
}

}  // namespace

BENCHMARK(BM_ReadCsv)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
