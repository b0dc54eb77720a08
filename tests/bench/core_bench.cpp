// Hot paths of core/: the batch estimator (with and without 5-harmonic compensation), the
// streaming update, and the simulator. Figures are recorded in docs/performance.md.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/constants.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/paper_turntable.h"
#include "core/simulator.h"

namespace {

nf::SimulationConfig tenMinuteSession() {
    nf::SimulationConfig c;
    c.site.latitude_rad = 30.0 * nf::kDegToRad;
    c.azimuth_rad = 226.54 * nf::kDegToRad;
    c.duration_s = 600.0;
    c.gyro.arw_rad_sqrt_s = 0.003 * nf::kDegToRad / 60.0;
    return c;
}

const std::vector<nf::Epoch>& sessionEpochs() {
    static const std::vector<nf::Epoch> epochs = [] {
        const nf::SimulationConfig c = tenMinuteSession();
        nf::EpochBuilder builder(c.instrument.counts_per_turn);
        return builder.convert(nf::simulate(c));
    }();
    return epochs;
}

void runBatch(benchmark::State& state, bool compensate) {
    const nf::SimulationConfig c = tenMinuteSession();
    const auto& epochs = sessionEpochs();
    nf::EstimatorOptions options;
    if (compensate) options.compensation = nf::paperTurntableError();
    for (auto _ : state) {
        nf::FindResult r = nf::estimate(epochs, c.site, c.instrument, options);
        benchmark::DoNotOptimize(r.azimuth_rad);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(epochs.size()));
}

void BM_BatchEstimator(benchmark::State& state) { runBatch(state, false); }
void BM_BatchEstimator5Harmonics(benchmark::State& state) { runBatch(state, true); }

void BM_StreamingUpdate(benchmark::State& state) {
    const nf::SimulationConfig c = tenMinuteSession();
    const auto& epochs = sessionEpochs();
    nf::EstimatorOptions options;
    options.compensation = nf::paperTurntableError();
    for (auto _ : state) {
        nf::Estimator est(c.site, c.instrument, options);
        for (const nf::Epoch& e : epochs) est.add(e);
        benchmark::DoNotOptimize(est.epochs());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(epochs.size()));
}

void BM_Simulator(benchmark::State& state) {
    nf::SimulationConfig c = tenMinuteSession();
    c.table.periodic = nf::paperTurntableError();
    std::vector<nf::Sample> out;
    for (auto _ : state) {
        nf::Simulator sim(c);
        out.resize(sim.totalSamples());
        sim.generate(out);
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

}  // namespace

BENCHMARK(BM_BatchEstimator)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BatchEstimator5Harmonics)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StreamingUpdate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Simulator)->Unit(benchmark::kMillisecond);
