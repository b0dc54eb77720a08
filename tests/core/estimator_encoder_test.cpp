// The estimator on an imperfect turntable encoder (white reading noise, coarse resolution),
// by Monte Carlo on the simulator: the rms azimuth error against the Cramer-Rao bound of the
// gyro's angle random walk alone, and the reported sigma against the observed rms.
// One ctest per case (value-parametrised), so that ctest -j spreads them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "session.h"

namespace nf {
namespace {

using test::arcsec;
using test::azimuthError;
using test::paperSession;

// The rms of n errors scatters by 1/sqrt(2n): 24 seeds (14 %) would make a verdict at 20 %
// a matter of luck. 384 short sessions (3.6 %) and 96 long ones (7 %) cost about the same.
int seedsFor(double duration) { return duration < 300 ? 384 : 96; }

struct EncoderCase {
    double arwDegSqrtH;
    double duration_s;
    double noiseArcsec;  // white reading noise, 1 sigma
    int bits;            // counts per turn = 2^bits
    double rmsLimit;     // rms error / Cramer-Rao
};

std::string caseName(const EncoderCase& c) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "N%s_T%d_%s", c.arwDegSqrtH < 0.001 ? "0p0003" : "0p003",
                  static_cast<int>(c.duration_s),
                  c.noiseArcsec > 0 ? (std::to_string(static_cast<int>(c.noiseArcsec * 10)) + "tenths_arcsec").c_str()
                                    : (std::to_string(c.bits) + "bit").c_str());
    return buf;
}

// Cramer-Rao bound of the ARW alone, computed here from the signal model: the Earth term
// W*cos(alpha + phi) of amplitude W = w_ie*cos(L)*cos(theta) in white rate noise N over T.
double crlb(double arw, double duration) {
    return std::sqrt(2.0) * arw / (7.2921150e-5 * std::cos(kPi / 6) * std::cos(kPi / 6) * std::sqrt(duration));
}

struct Outcome {
    double rms = 0.0, sigmaRms = 0.0, encoderNoise = 0.0;
    int fromResiduals = 0;
    double excluded = 0.0;
};

Outcome monteCarlo(const EncoderCase& k, const EstimatorOptions& options, std::uint64_t seedBase) {
    Outcome o;
    std::mt19937_64 azimuths(seedBase);
    double e2 = 0.0, s2 = 0.0, enc = 0.0;
    const int seeds = seedsFor(k.duration_s);
    for (int i = 0; i < seeds; ++i) {
        SimulationConfig c = paperSession(std::uniform_real_distribution<double>(0, 360)(azimuths), k.duration_s);
        c.gyro.arw_rad_sqrt_s = k.arwDegSqrtH * kDegToRad / 60.0;
        c.table.encoder_noise_rad = k.noiseArcsec * kArcsecToRad;
        c.instrument.counts_per_turn = std::int64_t{1} << k.bits;
        c.seed = seedBase + static_cast<std::uint64_t>(i);
        const FindResult r = test::run(c, options);
        EXPECT_TRUE(r.valid) << r.problem;
        const double err = azimuthError(r, c);
        e2 += err * err;
        s2 += r.sigma_rad * r.sigma_rad;
        enc += r.encoderNoise_rad;
        if (r.positive.noiseSource == DirectionFit::NoiseSource::Residuals) ++o.fromResiduals;
        o.excluded += static_cast<double>(r.excludedIncrements) / seeds;
    }
    o.rms = std::sqrt(e2 / seeds);
    o.sigmaRms = std::sqrt(s2 / seeds);
    o.encoderNoise = enc / seeds;
    return o;
}

class EncoderMonteCarlo : public ::testing::TestWithParam<EncoderCase> {};

TEST_P(EncoderMonteCarlo, RmsNearCramerRaoAndSigmaHonest) {
    const EncoderCase k = GetParam();
    const double arw = k.arwDegSqrtH * kDegToRad / 60.0;
    EstimatorOptions options;
    // The paper-grade gyro's white noise hides under the reading errors within one session:
    // its sigma rests on the characterised figure (the instrument profile).
    const bool quiet = k.arwDegSqrtH < 0.001;
    if (quiet) options.fallbackArw_rad_sqrt_s = arw;
    const std::uint64_t seedBase = 100000 * static_cast<std::uint64_t>(k.duration_s) + 1000 * static_cast<std::uint64_t>(k.bits) +
                                   static_cast<std::uint64_t>(10 * k.noiseArcsec) * 7919 + (quiet ? 0 : 500);
    const Outcome o = monteCarlo(k, options, seedBase);
    const double bound = crlb(arw, k.duration_s);
    std::printf("%s: rms %.1f\" (%.2f x CRLB %.1f\"), sigma rms %.1f\" (%.2f of rms), encoder noise %.2f\", "
                "N from residuals %d/%d, excluded %.0f\n",
                caseName(k).c_str(), arcsec(o.rms), o.rms / bound, arcsec(bound), arcsec(o.sigmaRms),
                o.sigmaRms / o.rms, arcsec(o.encoderNoise), o.fromResiduals, seedsFor(k.duration_s), o.excluded);
    EXPECT_LE(o.rms, k.rmsLimit * bound);
    EXPECT_NEAR(o.sigmaRms / o.rms, 1.0, 0.20);
}

std::vector<EncoderCase> cases() {
    std::vector<EncoderCase> out;
    for (double n : {0.0003, 0.003})
        for (double t : {120.0, 600.0}) {
            out.push_back({n, t, 0.5, 24, 1.25});
            out.push_back({n, t, 2.0, 24, 1.25});
            out.push_back({n, t, 0.0, 18, 1.25});
            out.push_back({n, t, 0.0, 20, 1.25});
            out.push_back({n, t, 5.0, 24, 1.5});
            out.push_back({n, t, 0.0, 16, 1.5});
        }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Cases, EncoderMonteCarlo, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<EncoderCase>& i) { return caseName(i.param); });

}  // namespace
}  // namespace nf
