// Test helpers: a 3-2-3 orientation job built from plain numbers (known edge K1 → K2, edge to
// orient P1 → P2), so that tests state their hand-worked values in degrees and arcseconds.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "core/units.h"
#include "survey/job.h"

namespace nf::test {

inline double deg(double d) { return units::degToRad(d); }
inline double sec(double s) { return units::arcsecToRad(s); }

/// Stations K1, K2, P1, P2 (γ at K1 and P1), a known edge "K1-K2" of grid azimuth
/// `alpha0Deg` ± `alpha0SigmaArcsec` and the edge to orient "P1-P2".
inline survey::Job sampleJob(double alpha0Deg = 60.0, double alpha0SigmaArcsec = 3.0, double gammaKnownDeg = 0.4,
                             double gammaOrientDeg = 0.5) {
    survey::Job job;
    job.name = "sample";
    job.instrument = "simulated";
    auto station = [](std::string name, std::optional<double> gamma) {
        survey::Station s;
        s.name = std::move(name);
        s.convergence_rad = gamma;
        return s;
    };
    job.stations = {station("K1", deg(gammaKnownDeg)), station("K2", std::nullopt), station("P1", deg(gammaOrientDeg)),
                    station("P2", std::nullopt)};
    job.lines.push_back(survey::Line{.name = "K1-K2",
                                     .station = "K1",
                                     .target = "K2",
                                     .knownEdge = true,
                                     .gridAzimuth_rad = deg(alpha0Deg),
                                     .gridAzimuthSigma_rad = sec(alpha0SigmaArcsec)});
    job.lines.push_back(
        survey::Line{.name = "P1-P2", .station = "P1", .target = "P2", .gridAzimuth_rad = std::nullopt});
    return job;
}

/// A run with a valid measurement T ± σ_T and β ± σ_β (radians).
inline survey::Run sampleRun(const std::string& line, survey::RunGroup group, double t_rad, double sigmaT_rad,
                             double beta_rad, double sigmaBeta_rad = 0.0) {
    survey::Run r;
    r.line = line;
    r.group = group;
    r.startedUtc = "2026-12-17T10:00:00Z";
    r.duration_s = 600.0;
    r.measured.azimuth_rad = units::wrapTwoPi(t_rad);
    r.measured.sigma_rad = sigmaT_rad;
    r.measured.valid = true;
    r.measured.earthRateRatio = 1.0;
    r.beta_rad = beta_rad;
    r.betaSigma_rad = sigmaBeta_rad;
    return r;
}

inline void addOrFail(survey::Job& job, const survey::Run& run) {
    const std::string e = survey::addRun(job, run);
    ASSERT_EQ(e, "");
}

}  // namespace nf::test
