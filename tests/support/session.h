// Test helpers: run a simulated session through the real pipeline (simulator -> board
// samples -> epoch builder -> estimator) and compare with the truth.
#pragma once

#include <cmath>
#include <vector>

#include "core/constants.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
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

inline HarmonicSeries paperEq12() {
    const double k = kArcsecToRad;
    return HarmonicSeries(2.0549 * k, {{1, -2.2607 * k, -0.8042 * k},
                                       {2, 0.0953 * k, -1.6863 * k},
                                       {3, -0.2602 * k, 0.9975 * k},
                                       {4, 0.0083 * k, 0.0769 * k},
                                       {5, 0.0693 * k, -0.0006 * k}});
}

inline std::vector<Epoch> simulateEpochs(const SimulationConfig& c) {
    EpochBuilder builder(c.instrument.counts_per_turn);
    return builder.convert(simulate(c));
}

inline FindResult run(const SimulationConfig& c, const EstimatorOptions& o = {}) {
    return estimate(simulateEpochs(c), c.site, c.instrument, o);
}

/// Estimated minus true azimuth, wrapped to (-pi, pi], rad.
inline double azimuthError(const FindResult& r, const SimulationConfig& c) {
    return std::remainder(r.azimuth_rad - c.azimuth_rad, kTwoPi);
}

inline double arcsec(double rad) { return rad * kRadToArcsec; }

}  // namespace nf::test
