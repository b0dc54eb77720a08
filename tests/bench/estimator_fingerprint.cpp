// Every field of the estimator's results, in hex floats, for ten simulated sessions (noise
// levels, encoder noise and resolution, compensation, reversal, spin-up, restarts, a stalled
// time stamp, whole turns, drift), each in batch, streaming and as three merged chunks. A
// speed change that must not change any result is checked by diffing this program's output
// at two commits (docs/performance.md).
#include <cstdio>
#include <vector>
#include "core/constants.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/paper_turntable.h"
#include "core/simulator.h"
using namespace nf;
static void dir(const char* tag, const DirectionFit& d) {
    std::printf("  %s v%d %a %a %a %a %a %a %a %a %a %a %a %d %a %a %a %a %a %a %s\n", tag, d.valid, d.azimuth_rad,
                d.sigma_rad, d.earthRateRatio, d.bias_rad_s, d.drift_rad_s2, d.samples, d.duration_s, d.turns,
                d.residualRms_rad, d.noiseArw_rad_sqrt_s, d.encoderNoise_rad, int(d.noiseSource), d.x(0), d.x(1),
                d.cov(0, 0), d.cov(0, 1), d.cov(1, 0), d.cov(1, 1), d.problem.c_str());
}
static void print(const char* tag, const FindResult& r) {
    std::printf("%s v%d %a %a %a %a %a %a %a %a %d %llu %s\n", tag, r.valid, r.azimuth_rad, r.sigma_rad,
                r.earthRateRatio, r.samples, r.turns, r.residualRms_rad, r.noiseArw_rad_sqrt_s, r.encoderNoise_rad,
                r.reversal, (unsigned long long)r.excludedIncrements, r.problem.c_str());
    dir("pos", r.positive);
    dir("neg", r.negative);
}
int main() {
    // Scenario k varies the session as below; comp 0/1 without and with the eq. 12 compensation.
    for (int sc = 0; sc < 10; ++sc) {
        SimulationConfig c;
        c.site.latitude_rad = 30.0 * kDegToRad;
        c.azimuth_rad = (226.54 + 17 * sc) * kDegToRad;
        c.duration_s = sc % 3 == 0 ? 120.0 : 60.0;
        c.gyro.arw_rad_sqrt_s = (sc % 2 ? 0.003 : 0.0003) * kDegToRad / 60.0;
        c.seed = 100 + sc;
        if (sc == 1 || sc == 4 || sc == 7) c.table.periodic = paperTurntableError();
        if (sc == 2 || sc == 5) c.table.encoder_noise_rad = 2.0 * kArcsecToRad;
        if (sc == 3) c.instrument.counts_per_turn = 1 << 16;
        if (sc == 4 || sc == 6) c.reverse = true;
        if (sc == 6 || sc == 8) c.start_at_rest = true;
        if (sc == 9) c.direction = -1;
        EpochBuilder builder(c.instrument.counts_per_turn);
        std::vector<Epoch> epochs = builder.convert(simulate(c));
        if (sc == 8) {
            epochs[20000].restart = true;
            epochs[33333].restart = true;
        }
        if (sc == 9) epochs[25000].time_s = epochs[24999].time_s;  // a stalled time stamp
        for (int comp = 0; comp < 2; ++comp) {
            EstimatorOptions o;
            if (comp) o.compensation = paperTurntableError();
            if (sc == 5) o.wholeTurns = true;
            if (sc == 7) o.driftTerm = true;
            if (sc == 2) o.fallbackArw_rad_sqrt_s = c.gyro.arw_rad_sqrt_s;
            std::printf("scenario %d comp %d\n", sc, comp);
            print("batch", estimate(epochs, c.site, c.instrument, o));
            Estimator s(c.site, c.instrument, o);
            for (const Epoch& e : epochs) s.add(e);
            print("stream", s.result());
            // Three chunks merged (each chunk starts with the previous one's last epoch).
            const std::size_t a = epochs.size() / 3, b = 2 * epochs.size() / 3 + 17;
            Estimator e0(c.site, c.instrument, o), e1(c.site, c.instrument, o), e2(c.site, c.instrument, o);
            for (Estimator* e : {&e0, &e1, &e2}) {
                e->setReferenceAngle(epochs[0].angle_rad);
                e->setTimeOrigin(epochs[0].time_s);
            }
            e0.add(std::span<const Epoch>(epochs.data(), a + 1));
            for (std::size_t i = a; i <= b; ++i) e1.add(epochs[i]);
            e2.add(std::span<const Epoch>(epochs.data() + b, epochs.size() - b));
            e0.mergeLater(e1);
            e0.mergeLater(e2);
            print("chunks", e0.result());
        }
    }
}
