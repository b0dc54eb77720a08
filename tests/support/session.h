// Test helpers: run a simulated session through the real pipeline (simulator -> board
// samples -> epoch builder -> estimator) and compare with the truth.
#pragma once

#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "core/constants.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/paper_turntable.h"
#include "core/simulator.h"

namespace nf::test {

inline SimulationConfig paperSession(double azimuthDeg = 226.54, double durationS = 600.0) {
    SimulationConfig c;
    c.site.latitude_rad = 30.0 * kDegToRad;
    c.instrument.tilt_rad = 30.0 * kDegToRad;
    c.instrument.table_rate_rad_s = 10.0 * kDegToRad;
    c.azimuth_rad = azimuthDeg * kDegToRad;
    c.duration_s = durationS;
    return c;
}

/// The paper's eq. 12 turntable error (core's one copy), under the name the tests use.
inline HarmonicSeries paperEq12() { return paperTurntableError(); }

inline std::vector<Epoch> simulateEpochs(const SimulationConfig& c) {
    EpochBuilder builder(c.instrument.counts_per_turn);
    return builder.convert(simulate(c));
}

inline FindResult run(const SimulationConfig& c, const EstimatorOptions& o = {}) {
    return estimate(simulateEpochs(c), c.site, c.instrument, o);
}

/// The epochs with the stretches [from, to) of time lost as in a board restart: the epoch
/// after each is marked as a restart, so that no increment spans it.
inline std::vector<Epoch> withOutages(const std::vector<Epoch>& epochs,
                                      std::initializer_list<std::array<double, 2>> outages) {
    std::vector<Epoch> kept;
    bool lost = false;
    for (const Epoch& e : epochs) {
        bool inside = false;
        for (const auto& o : outages) inside = inside || (e.time_s >= o[0] && e.time_s < o[1]);
        if (inside) {
            lost = true;
            continue;
        }
        kept.push_back(e);
        kept.back().restart = lost;
        lost = false;
    }
    return kept;
}

/// Estimated minus true azimuth, wrapped to (-pi, pi], rad.
inline double azimuthError(const FindResult& r, const SimulationConfig& c) {
    return std::remainder(r.azimuth_rad - c.azimuth_rad, kTwoPi);
}

inline double arcsec(double rad) { return rad * kRadToArcsec; }

}  // namespace nf::test
