// The estimator on an imperfect turntable encoder (white reading noise, coarse resolution),
// by Monte Carlo on the simulator: the rms azimuth error against the Cramer-Rao bound of the
// gyro's angle random walk alone, and the reported sigma against the observed rms.
// One ctest per case (value-parametrised), so that ctest -j spreads them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ostream>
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
    double rateLevel = 0.0;  // mean N^2 used for sigma over the true N^2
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
        o.rateLevel +=
            r.noiseArw_rad_sqrt_s * r.noiseArw_rad_sqrt_s / (c.gyro.arw_rad_sqrt_s * c.gyro.arw_rad_sqrt_s * seeds);
        if (r.positive.noiseSource == DirectionFit::NoiseSource::Residuals) ++o.fromResiduals;
        o.excluded += static_cast<double>(r.excludedIncrements) / seeds;
    }
    o.rms = std::sqrt(e2 / seeds);
    o.sigmaRms = std::sqrt(s2 / seeds);
    o.encoderNoise = enc / seeds;
    return o;
}

// ctest names the cases by caseName() instead of the parameter's bytes.
void PrintTo(const EncoderCase& k, std::ostream* os) { *os << caseName(k); }

class EncoderMonteCarlo : public ::testing::TestWithParam<EncoderCase> {};

TEST_P(EncoderMonteCarlo, RmsNearCramerRaoAndSigmaHonest) {
    const EncoderCase k = GetParam();
    const double arw = k.arwDegSqrtH * kDegToRad / 60.0;
    EstimatorOptions options;
    // The paper-grade gyro's white noise hides under the reading errors within one session:
    // its sigma rests on the characterised figure (the instrument profile).
    const bool quiet = k.arwDegSqrtH < 0.001;
    if (quiet) options.fallbackArw_rad_sqrt_s = arw;
    const std::uint64_t seedBase = 100000 * static_cast<std::uint64_t>(k.duration_s) +
                                   1000 * static_cast<std::uint64_t>(k.bits) +
                                   static_cast<std::uint64_t>(10 * k.noiseArcsec) * 7919 + (quiet ? 0 : 500);
    const Outcome o = monteCarlo(k, options, seedBase);
    const double bound = crlb(arw, k.duration_s);
    std::printf(
        "%s: rms %.1f\" (%.2f x CRLB %.1f\"), sigma rms %.1f\" (%.2f of rms), encoder noise %.2f\", "
        "N from residuals %d/%d (N^2 used / true %.2f), excluded %.0f\n",
        caseName(k).c_str(), arcsec(o.rms), o.rms / bound, arcsec(bound), arcsec(o.sigmaRms), o.sigmaRms / o.rms,
        arcsec(o.encoderNoise), o.fromResiduals, seedsFor(k.duration_s), o.rateLevel, o.excluded);
    EXPECT_LE(o.rms, k.rmsLimit * bound);
    // The paper-grade gyro for 600 s on a 2^16 encoder is the case that tells the noise
    // models apart: the encoder's rounding is quasi-periodic at a steady rate, not white, and
    // a white-only model took it for less rate noise (sigma/rms 0.80; docs/algorithm.md,
    // section 8).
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

TEST(EncoderNoise, PaperGradeGyroWithoutCharacterisation) {
    // With 0.5" of encoder noise the session resolves the paper's gyro (N = 0.0003 deg/sqrt(h))
    // itself: sigma is honest with no figure stored. Under 2" the reading error outweighs its
    // white noise tenfold in the windows (see docs/algorithm.md, section 8): N is resolved in
    // few sessions, and sigma falls back to the bound, which must not understate.
    const EncoderCase resolvable{0.0003, 120.0, 0.5, 24, 1.25};
    const Outcome a = monteCarlo(resolvable, {}, 424242);
    std::printf("0.5\": rms %.1f\", sigma rms %.1f\" (%.2f), N resolved %d/384\n", arcsec(a.rms), arcsec(a.sigmaRms),
                a.sigmaRms / a.rms, a.fromResiduals);
    EXPECT_NEAR(a.sigmaRms / a.rms, 1.0, 0.35);
    const EncoderCase hidden{0.0003, 120.0, 2.0, 24, 1.25};
    const Outcome b = monteCarlo(hidden, {}, 525252);
    std::printf("2\": rms %.1f\", sigma rms %.1f\" (%.2f), N resolved %d/384\n", arcsec(b.rms), arcsec(b.sigmaRms),
                b.sigmaRms / b.rms, b.fromResiduals);
    EXPECT_LT(b.fromResiduals, 384 / 10);
    EXPECT_GT(b.sigmaRms, b.rms);
    EXPECT_LT(b.sigmaRms, 3.0 * b.rms);  // the bound is 1.8x, not the 80x of block sums
}

TEST(EncoderNoise, ASteadyTableIsNeverTakenForAnAcceleratingOne) {
    // A noisy or coarse encoder on a table at constant rate: nothing may be cut out (each cut
    // is an untapered boundary: hundreds of arcsec with 5" of noise), and the reading noise
    // is measured from the angle record.
    struct Encoder {
        double noiseArcsec;
        int bits;
        double expectedArcsec;  // white noise, or one count / sqrt(12)
    };
    for (const Encoder e :
         {Encoder{2.0, 24, 2.0}, Encoder{5.0, 24, 5.0}, Encoder{0.0, 16, 1296000.0 / 65536 / std::sqrt(12.0)}}) {
        SimulationConfig c = paperSession(75.0, 120);
        c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
        c.table.encoder_noise_rad = e.noiseArcsec * kArcsecToRad;
        c.instrument.counts_per_turn = std::int64_t{1} << e.bits;
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            c.seed = seed;
            const FindResult r = test::run(c);
            ASSERT_TRUE(r.valid) << r.problem;
            EXPECT_EQ(r.excludedIncrements, 0u) << e.noiseArcsec << "\" " << e.bits << " bits, seed " << seed;
            // Quantisation is not white: its second differences read it ~15 % low.
            EXPECT_NEAR(arcsec(r.encoderNoise_rad) / e.expectedArcsec, 1.0, e.noiseArcsec > 0 ? 0.03 : 0.2);
        }
    }
}

// A table that stops for a moment in the middle of a session and goes on: 10 deg/s, braking
// at 20 deg/s^2 from `stopAt` to rest, at rest for 1 s, and back to speed.
class StopAndGo : public TableMotion {
public:
    explicit StopAndGo(double stopAt) {
        const double cruise = 10.0 * kDegToRad, ramp = 0.5;
        knots_ = {{0.0, cruise},
                  {stopAt, cruise},
                  {stopAt + ramp, 0.0},
                  {stopAt + ramp + 1.0, 0.0},
                  {stopAt + 2 * ramp + 1.0, cruise},
                  {1e9, cruise}};
    }
    Step advance(double h) override {
        t_ += h;
        return {angleAt(t_ - h / 2), angleAt(t_), rateAt(t_)};
    }
    double angle() const override { return angleAt(t_); }
    double rate() const override { return rateAt(t_); }

private:
    double rateAt(double t) const {
        for (std::size_t i = 1; i < knots_.size(); ++i)
            if (t < knots_[i][0])
                return knots_[i - 1][1] +
                       (knots_[i][1] - knots_[i - 1][1]) * (t - knots_[i - 1][0]) / (knots_[i][0] - knots_[i - 1][0]);
        return knots_.back()[1];
    }
    // The exact integral of the piecewise-linear rate (a trapezoid is exact on each piece).
    double angleAt(double t) const {
        double a = 0.0;
        for (std::size_t i = 1; i < knots_.size() && knots_[i - 1][0] < t; ++i) {
            const double end = std::min(t, knots_[i][0]);
            a += 0.5 * (knots_[i - 1][1] + rateAt(end)) * (end - knots_[i - 1][0]);
        }
        return a;
    }
    std::vector<std::array<double, 2>> knots_;
    double t_ = 0.0;
};

// One 120 s session with internal boundaries: two board restarts (1 s lost at 40 s, 0.5 s at
// 80 s), or the table stopping for a moment at 60 s (the dead band and the acceleration test
// leave out its braking, rest and spin-up).
std::vector<Epoch> sessionWithBoundaries(const SimulationConfig& c, bool restarts) {
    if (!restarts) {
        StopAndGo motion(60.0);
        Simulator sim(c, &motion);
        std::vector<Sample> samples(static_cast<std::size_t>(c.duration_s * c.instrument.sample_rate_hz) + 1);
        sim.generate(samples);
        return EpochBuilder(c.instrument.counts_per_turn).convert(samples);
    }
    return test::withOutages(test::simulateEpochs(c), {{40.0, 41.0}, {80.0, 80.5}});
}

class InternalBoundaries : public ::testing::TestWithParam<bool> {};

TEST_P(InternalBoundaries, AreTaperedLikeTheEnds) {
    // Each internal boundary costs a full end term of the reading errors unless it is tapered
    // like the two ends: with 2" of encoder noise ~150" of azimuth apiece for the paper-grade
    // gyro, whose ARW-only bound is 42". Tapered, the rms stays within the issue's 1.25 x that
    // bound, and sigma (the characterised ARW stored) within +/-20 %.
    const bool restarts = GetParam();
    const EncoderCase k{0.0003, 120.0, 2.0, 24, 1.25};
    const double arw = k.arwDegSqrtH * kDegToRad / 60.0;
    EstimatorOptions options;
    options.fallbackArw_rad_sqrt_s = arw;
    std::mt19937_64 azimuths(8080);
    const int seeds = 192;
    double e2 = 0.0, s2 = 0.0, used = 0.0, excluded = 0.0;
    for (int i = 0; i < seeds; ++i) {
        SimulationConfig c = paperSession(std::uniform_real_distribution<double>(0, 360)(azimuths), k.duration_s);
        c.gyro.arw_rad_sqrt_s = arw;
        c.table.encoder_noise_rad = k.noiseArcsec * kArcsecToRad;
        c.seed = 8080 + static_cast<std::uint64_t>(i);
        const FindResult r = estimate(sessionWithBoundaries(c, restarts), c.site, c.instrument, options);
        ASSERT_TRUE(r.valid) << r.problem;
        const double err = azimuthError(r, c);
        e2 += err * err;
        s2 += r.sigma_rad * r.sigma_rad;
        used += r.samples / seeds;
        excluded += static_cast<double>(r.excludedIncrements) / seeds;
    }
    const double rms = std::sqrt(e2 / seeds), sigmaRms = std::sqrt(s2 / seeds);
    const double bound = crlb(arw, k.duration_s);
    std::printf(
        "%s, 2\" noise: rms %.1f\" (%.2f x CRLB %.1f\"), sigma rms %.1f\" (%.2f of rms), %.0f increments "
        "used, %.0f excluded\n",
        restarts ? "two restarts" : "a stop", arcsec(rms), rms / bound, arcsec(bound), arcsec(sigmaRms), sigmaRms / rms,
        used, excluded);
    if (!restarts) {
        EXPECT_GT(excluded, 1000.0);  // the stop is left out: two boundaries
    }
    EXPECT_LE(rms, k.rmsLimit * bound);
    EXPECT_NEAR(sigmaRms / rms, 1.0, 0.20);
}

INSTANTIATE_TEST_SUITE_P(EncoderNoise, InternalBoundaries, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& i) {
                             return i.param ? std::string("TwoRestarts") : std::string("AStopAndGo");
                         });

INSTANTIATE_TEST_SUITE_P(Cases, EncoderMonteCarlo, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<EncoderCase>& i) { return caseName(i.param); });

}  // namespace
}  // namespace nf
