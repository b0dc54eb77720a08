// The estimator against independent references: the paper's analytic bias formula and
// Fig. 2, the paper's eq. 12 turntable, the Cramer-Rao bound by Monte Carlo, and its own
// streaming/batch/chunked forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/analysis.h"
#include "session.h"

namespace nf {
namespace {

using test::arcsec;
using test::azimuthError;
using test::paperSession;
using test::run;

// Paper section 2, computed here independently of core/analysis: the maximum azimuth error
// for a first-harmonic encoder error of amplitude A is A*tan(theta)*Omega/(w_ie*cos L).
double analyticMaxBiasRad(double amplitudeArcsec) {
    const double a = amplitudeArcsec * kPi / 648000.0;
    return a * std::tan(kPi / 6) * (10.0 * kPi / 180.0) / (7.2921150e-5 * std::cos(kPi / 6));
}

TEST(Estimator, NoiseFreeSessionIsExactToSubArcsecond) {
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        SimulationConfig c = paperSession(37.0 + 50.0 * static_cast<double>(seed), 600);
        c.seed = seed;
        const FindResult r = run(c);
        ASSERT_TRUE(r.valid) << r.problem;
        // Only pulse quantisation remains; the boundary taper keeps it well below 1".
        EXPECT_LT(std::abs(arcsec(azimuthError(r, c))), 1.0) << "seed " << seed;
        EXPECT_NEAR(r.earthRateRatio, 1.0, 1e-4);
        EXPECT_NEAR(r.turns, 600.0 * 10.0 / 360.0, 1e-3);
    }
}

TEST(Estimator, Fig2FirstHarmonicErrorMatchesAnalyticAndScalesLinearly) {
    double maxError[2] = {0, 0};
    const double amplitudes[2] = {1.0, 2.0};
    for (int a = 0; a < 2; ++a) {
        for (int step = 0; step < 24; ++step) {
            const double phiDeg = 15.0 * step;
            SimulationConfig c = paperSession(phiDeg, 120);
            // beta = A*sin(alpha): initial phase 0, as in the paper's simulation.
            c.table.periodic = HarmonicSeries(0.0, {{1, amplitudes[a] * kArcsecToRad, 0.0}});
            const FindResult r = run(c);
            ASSERT_TRUE(r.valid);
            const double err = azimuthError(r, c);
            maxError[a] = std::max(maxError[a], std::abs(err));
            // Pointwise the error follows the paper's sinusoid, asin(C/B * sin(phi - psi)).
            const double expected = std::asin(analyticMaxBiasRad(amplitudes[a]) * std::sin(phiDeg * kDegToRad));
            EXPECT_NEAR(err, expected, 0.03 * analyticMaxBiasRad(amplitudes[a])) << "phi " << phiDeg;
        }
    }
    EXPECT_NEAR(maxError[0], analyticMaxBiasRad(1.0), 0.03 * analyticMaxBiasRad(1.0));
    EXPECT_NEAR(maxError[0] * kRadToDeg, 0.443, 0.443 * 0.03);
    EXPECT_NEAR(maxError[1] / maxError[0], 2.0, 2.0 * 0.03);
}

TEST(Estimator, PaperEq12TurntableUncompensatedCompensatedAndReversal) {
    SimulationConfig c = paperSession(226.54, 600);
    c.table.periodic = test::paperEq12();
    const FindResult plain = run(c);
    ASSERT_TRUE(plain.valid);
    const double plainErrDeg = std::abs(azimuthError(plain, c)) * kRadToDeg;
    EXPECT_GT(plainErrDeg, 0.4);
    EXPECT_LT(plainErrDeg, 0.6);

    EstimatorOptions compensated;
    compensated.compensation = test::paperEq12();
    const FindResult comp = run(c, compensated);
    ASSERT_TRUE(comp.valid);
    EXPECT_LT(std::abs(arcsec(azimuthError(comp, c))), 10.0);

    c.reverse = true;
    const FindResult reversed = run(c);
    ASSERT_TRUE(reversed.valid);
    EXPECT_TRUE(reversed.reversal);
    EXPECT_LT(std::abs(arcsec(azimuthError(reversed, c))), 20.0);
    // Each direction alone is biased by roughly +-0.5 deg; only the pair cancels.
    EXPECT_GT(std::abs(std::remainder(reversed.positive.azimuth_rad - c.azimuth_rad, kTwoPi)) * kRadToDeg, 0.4);
    EXPECT_GT(std::abs(std::remainder(reversed.negative.azimuth_rad - c.azimuth_rad, kTwoPi)) * kRadToDeg, 0.4);
}

TEST(Estimator, MonteCarloArwOnlyReachesCramerRaoAndReportsHonestSigma) {
    constexpr int kRuns = 300;
    constexpr double kDuration = 120.0;
    const double arw = 0.003 * kDegToRad / 60.0;
    std::vector<double> errors, sigmas;
    std::mt19937_64 azimuths(99);
    for (int i = 0; i < kRuns; ++i) {
        SimulationConfig c = paperSession(std::uniform_real_distribution<double>(0, 360)(azimuths), kDuration);
        c.gyro.arw_rad_sqrt_s = arw;
        c.seed = 1000 + static_cast<std::uint64_t>(i);
        const FindResult r = run(c);
        ASSERT_TRUE(r.valid);
        errors.push_back(azimuthError(r, c));
        sigmas.push_back(r.sigma_rad);
    }
    const double mean = std::accumulate(errors.begin(), errors.end(), 0.0) / kRuns;
    double var = 0.0, sigma2 = 0.0;
    for (int i = 0; i < kRuns; ++i) {
        var += (errors[static_cast<std::size_t>(i)] - mean) * (errors[static_cast<std::size_t>(i)] - mean);
        sigma2 += sigmas[static_cast<std::size_t>(i)] * sigmas[static_cast<std::size_t>(i)];
    }
    const double observed = std::sqrt(var / (kRuns - 1));
    const double reported = std::sqrt(sigma2 / kRuns);
    // Cramer-Rao, computed here from docs/design.md §4.
    const double crlb =
        std::sqrt(2.0) * arw / (7.2921150e-5 * std::cos(kPi / 6) * std::cos(kPi / 6) * std::sqrt(kDuration));
    std::printf("Monte Carlo: observed std %.1f\", Cramer-Rao %.1f\", reported sigma (rms) %.1f\"\n", arcsec(observed),
                arcsec(crlb), arcsec(reported));
    EXPECT_NEAR(observed / crlb, 1.0, 0.12);
    EXPECT_NEAR(reported / observed, 1.0, 0.15);
    EXPECT_LT(std::abs(mean), 4.0 * observed / std::sqrt(kRuns));  // unbiased
}

TEST(Estimator, FullSessionSigmaIsNearCramerRao) {
    SimulationConfig c = paperSession(120.0, 600);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    const FindResult r = run(c);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.positive.noiseSource, DirectionFit::NoiseSource::Residuals);
    const double crlb = cramerRaoSigma(c.gyro.arw_rad_sqrt_s, c.site.latitude_rad, c.instrument.tilt_rad, 600);
    EXPECT_NEAR(arcsec(crlb), 190.0, 0.5);  // docs/design.md's example
    EXPECT_NEAR(r.sigma_rad / crlb, 1.0, 0.15);
    // The white-noise level is measured, not assumed: it matches the simulated ARW.
    EXPECT_NEAR(r.noiseArw_rad_sqrt_s / c.gyro.arw_rad_sqrt_s, 1.0, 0.15);
    // The raw residual is dominated by quantisation, ~Q*sqrt(1/6) per sample.
    EXPECT_GT(arcsec(r.residualRms_rad), 0.15);
}

TEST(Estimator, StreamingEqualsBatchAndChunkedMerge) {
    SimulationConfig c = paperSession(300.0, 95);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.table.periodic = test::paperEq12();
    const std::vector<Epoch> epochs = test::simulateEpochs(c);
    for (bool wholeTurns : {false, true}) {
        EstimatorOptions o;
        o.compensation = test::paperEq12();
        o.wholeTurns = wholeTurns;
        o.driftTerm = true;
        const FindResult batch = estimate(epochs, c.site, c.instrument, o);
        ASSERT_TRUE(batch.valid) << batch.problem;

        Estimator streaming(c.site, c.instrument, o);
        for (const Epoch& e : epochs) streaming.add(e);
        const FindResult s = streaming.result();

        // Three chunks as the parallel CSV reader makes them: each later chunk starts with
        // the previous chunk's last epoch, and all share the reference angle and time origin.
        std::vector<Estimator> chunks;
        const std::size_t cut[4] = {0, epochs.size() / 3, 2 * epochs.size() / 3 + 17, epochs.size()};
        for (int k = 0; k < 3; ++k) {
            chunks.emplace_back(c.site, c.instrument, o);
            chunks.back().setReferenceAngle(epochs.front().angle_rad);
            chunks.back().setTimeOrigin(epochs.front().time_s);
            const std::size_t from = k == 0 ? 0 : cut[k] - 1;
            chunks.back().add(std::span<const Epoch>(epochs.data() + from, cut[k + 1] - from));
        }
        chunks[0].mergeLater(chunks[1]);
        chunks[0].mergeLater(chunks[2]);
        const FindResult merged = chunks[0].result();

        for (const FindResult* other : {&s, &merged}) {
            ASSERT_TRUE(other->valid);
            EXPECT_NEAR(other->azimuth_rad, batch.azimuth_rad, 1e-9 * batch.azimuth_rad);
            EXPECT_NEAR(other->earthRateRatio, batch.earthRateRatio, 1e-9);
            EXPECT_EQ(other->samples, batch.samples);
        }
        EXPECT_NEAR(s.sigma_rad, batch.sigma_rad, 1e-9 * batch.sigma_rad);
        // One add() per epoch buffers them and processes whole batches: the same batches as
        // one add() of the span, so the arithmetic and the result are the same to the bit.
        EXPECT_EQ(s.azimuth_rad, batch.azimuth_rad);
        EXPECT_EQ(s.sigma_rad, batch.sigma_rad);
        EXPECT_EQ(s.residualRms_rad, batch.residualRms_rad);
        // The noise block a chunk seam cuts in two is joined again, so the noise level too is
        // the one-pass figure.
        EXPECT_NEAR(merged.sigma_rad, batch.sigma_rad, 1e-6 * batch.sigma_rad);
    }
}

TEST(Estimator, SeamsAreTaperedTheSameInChunksAsInOnePass) {
    // Two outages (board restarts) on a noisy encoder: each leaves a seam that is tapered on
    // both sides. Cut into chunks as the parallel reader does, once inside a run and once so
    // that a chunk begins at the restart, the merged estimate must equal the one-pass one.
    SimulationConfig c = paperSession(140.0, 95);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    c.table.encoder_noise_rad = 2.0 * kArcsecToRad;
    const std::vector<Epoch> epochs = test::withOutages(test::simulateEpochs(c), {{30.0, 30.4}, {60.0, 61.0}});
    std::size_t restartAt = 0;
    for (std::size_t i = 0; i < epochs.size(); ++i)
        if (epochs[i].restart) restartAt = i;  // the second one
    const FindResult batch = estimate(epochs, c.site, c.instrument, {});
    ASSERT_TRUE(batch.valid) << batch.problem;
    const std::size_t cut[4] = {0, epochs.size() / 2, restartAt, epochs.size()};
    std::vector<Estimator> chunks;
    for (int k = 0; k < 3; ++k) {
        chunks.emplace_back(c.site, c.instrument, EstimatorOptions{});
        chunks.back().setReferenceAngle(epochs.front().angle_rad);
        chunks.back().setTimeOrigin(epochs.front().time_s);
        const std::size_t from = k == 0 ? 0 : cut[k] - 1;  // each later chunk starts with the previous one's last epoch
        chunks.back().add(std::span<const Epoch>(epochs.data() + from, cut[k + 1] - from));
    }
    chunks[0].mergeLater(chunks[1]);
    chunks[0].mergeLater(chunks[2]);
    const FindResult merged = chunks[0].result();
    ASSERT_TRUE(merged.valid) << merged.problem;
    EXPECT_NEAR(merged.azimuth_rad, batch.azimuth_rad, 1e-9 * batch.azimuth_rad);
    EXPECT_EQ(merged.samples, batch.samples);
    EXPECT_NEAR(merged.sigma_rad, batch.sigma_rad, 1e-6 * batch.sigma_rad);
}

TEST(Estimator, MoreBoundariesThanSeamsKeptStayValidAndChunkable) {
    // A restart every 0.25 s: 380 boundaries, beyond the 256 seams a direction keeps tapered;
    // the rest stay untapered. The estimate stays valid and honest, and chunks merge to the
    // one-pass result.
    SimulationConfig c = paperSession(200.0, 95);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    std::vector<Epoch> epochs = test::simulateEpochs(c);
    for (std::size_t i = 250; i < epochs.size(); i += 250) epochs[i].restart = true;
    const FindResult batch = estimate(epochs, c.site, c.instrument, {});
    ASSERT_TRUE(batch.valid) << batch.problem;
    EXPECT_LT(std::abs(azimuthError(batch, c)), 5.0 * batch.sigma_rad);
    std::vector<Estimator> chunks;
    const std::size_t cut[3] = {0, epochs.size() / 2 + 3, epochs.size()};
    for (int k = 0; k < 2; ++k) {
        chunks.emplace_back(c.site, c.instrument, EstimatorOptions{});
        chunks.back().setReferenceAngle(epochs.front().angle_rad);
        chunks.back().setTimeOrigin(epochs.front().time_s);
        const std::size_t from = k == 0 ? 0 : cut[k] - 1;
        chunks.back().add(std::span<const Epoch>(epochs.data() + from, cut[k + 1] - from));
    }
    chunks[0].mergeLater(chunks[1]);
    const FindResult merged = chunks[0].result();
    ASSERT_TRUE(merged.valid) << merged.problem;
    EXPECT_EQ(merged.samples, batch.samples);
    EXPECT_NEAR(merged.azimuth_rad, batch.azimuth_rad, 1e-9 * batch.azimuth_rad);
}

std::vector<Epoch> dropAtRandom(const std::vector<Sample>& samples, double fraction, std::uint64_t seed,
                                std::int64_t countsPerTurn, LinkGapStats* stats) {
    std::mt19937_64 rng(seed);
    std::bernoulli_distribution drop(fraction);
    std::vector<Sample> kept;
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (i == 0 || i + 1 == samples.size() || !drop(rng)) kept.push_back(samples[i]);
    EpochBuilder builder(countsPerTurn);
    std::vector<Epoch> epochs = builder.convert(kept);
    *stats = builder.stats();
    return epochs;
}

TEST(Estimator, OnePercentDroppedFramesStaysUnbiased) {
    // Noise-free: the gap increments carry the summed pulses and the right weight.
    SimulationConfig c = paperSession(77.0, 300);
    LinkGapStats stats;
    const std::vector<Epoch> epochs = dropAtRandom(simulate(c), 0.01, 5, c.instrument.counts_per_turn, &stats);
    EXPECT_NEAR(static_cast<double>(stats.dropped) / 300000.0, 0.01, 0.002);
    const FindResult r = estimate(epochs, c.site, c.instrument, {});
    ASSERT_TRUE(r.valid);
    EXPECT_LT(std::abs(arcsec(azimuthError(r, c))), 1.0);

    // With noise, over many sessions, the mean error stays within its standard error.
    constexpr int kRuns = 40;
    double sum = 0.0, sumSigma2 = 0.0;
    for (int i = 0; i < kRuns; ++i) {
        SimulationConfig n = paperSession(200.0, 120);
        n.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
        n.seed = 500 + static_cast<std::uint64_t>(i);
        const std::vector<Epoch> e = dropAtRandom(simulate(n), 0.01, 900 + i, n.instrument.counts_per_turn, &stats);
        const FindResult rn = estimate(e, n.site, n.instrument, {});
        ASSERT_TRUE(rn.valid);
        sum += azimuthError(rn, n);
        sumSigma2 += rn.sigma_rad * rn.sigma_rad;
    }
    const double meanError = sum / kRuns;
    const double standardError = std::sqrt(sumSigma2 / kRuns) / std::sqrt(kRuns);
    EXPECT_LT(std::abs(meanError), 3.0 * standardError);
}

TEST(Estimator, CounterWrapAroundChangesNothing) {
    SimulationConfig c = paperSession(10.0, 120);
    c.gyro.arw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    const FindResult reference = run(c);
    SimulationConfig wrapped = c;
    wrapped.gyro_counter_start = 0xFFFFFFFFu - 5000u;  // the raw gyro counter wraps in 0.13 s
    wrapped.sequence_start = 0xFFFFFFF0u;
    const FindResult r = run(wrapped);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.azimuth_rad, reference.azimuth_rad);
    EXPECT_EQ(r.sigma_rad, reference.sigma_rad);

    // The encoder count passes 2^31 (int32 wrap) a few seconds in: start 128 turns out.
    SimulationConfig encoder = c;
    encoder.start_angle_rad = (2147483648.0 - 20000.0) / static_cast<double>(c.instrument.counts_per_turn) * kTwoPi;
    encoder.azimuth_rad = c.azimuth_rad;
    const std::vector<Sample> samples = simulate(encoder);
    ASSERT_LT(static_cast<std::int32_t>(samples.back().encoder_count), 0);  // it did wrap
    const FindResult re = estimate(test::simulateEpochs(encoder), c.site, c.instrument, {});
    ASSERT_TRUE(re.valid);
    EXPECT_NEAR(arcsec(azimuthError(re, encoder)), arcsec(azimuthError(reference, c)), 300.0);
    EXPECT_LT(std::abs(azimuthError(re, encoder)), 4.0 * re.sigma_rad);
}

TEST(Estimator, NoIncrementSpansARestart) {
    SimulationConfig c = paperSession(250.0, 120);
    std::vector<Epoch> epochs = test::simulateEpochs(c);
    const FindResult whole = estimate(epochs, c.site, c.instrument, {});
    // Cut 2 s out of the middle and mark the epoch after the hole as a restart, with junk
    // pulses that must not be used.
    epochs.erase(epochs.begin() + 60000, epochs.begin() + 62000);
    epochs[60000].restart = true;
    epochs[60000].pulses = 123456789;
    const FindResult cut = estimate(epochs, c.site, c.instrument, {});
    ASSERT_TRUE(cut.valid);
    EXPECT_EQ(cut.samples, whole.samples - 2001);
    // The junk pulses would throw phi anywhere. What remains is pulse quantisation at the
    // two untapered ends of the seam (the taper covers only the ends of the data), tens of
    // arcsec at most for a 2-minute session.
    EXPECT_LT(std::abs(arcsec(azimuthError(cut, c))), 60.0);
}

TEST(Estimator, ARestartIntoTheOtherDirectionLosesNoData) {
    // Two streams, CW then CCW, joined by a restart (as the session controller does after a
    // turn-round): the acceleration test must start afresh, not exclude the new direction's
    // first seconds.
    SimulationConfig cw = paperSession(40.0, 60), ccw = cw;
    ccw.direction = -1;
    ccw.start_angle_rad = 1.0;
    std::vector<Epoch> epochs = test::simulateEpochs(cw);
    std::vector<Epoch> second = test::simulateEpochs(ccw);
    for (Epoch& e : second) e.time_s += 100.0;
    second.front().restart = true;
    epochs.insert(epochs.end(), second.begin(), second.end());
    const FindResult r = estimate(epochs, cw.site, cw.instrument, {});
    ASSERT_TRUE(r.valid && r.reversal);
    EXPECT_EQ(r.excludedIncrements, 0u);
    EXPECT_NEAR(r.negative.turns, r.positive.turns, 1e-3);
}

TEST(Estimator, WrappedAnglesGiveTheSameResultAsUnwrapped) {
    SimulationConfig c = paperSession(250.0, 60);
    std::vector<Epoch> epochs = test::simulateEpochs(c);
    const FindResult unwrapped = estimate(epochs, c.site, c.instrument, {});
    for (Epoch& e : epochs) e.angle_rad = std::fmod(e.angle_rad, kTwoPi);
    const FindResult wrapped = estimate(epochs, c.site, c.instrument, {});
    ASSERT_TRUE(wrapped.valid);
    EXPECT_NEAR(arcsec(wrapped.azimuth_rad), arcsec(unwrapped.azimuth_rad), 1e-6);
}

TEST(Estimator, BiasColumnAbsorbsTiltAndScaleFactorErrors) {
    SimulationConfig c = paperSession(140.0, 600);  // 16.67 turns: not whole
    Instrument believed = c.instrument;
    believed.tilt_rad += 0.01 * kDegToRad;
    const std::vector<Epoch> epochs = test::simulateEpochs(c);
    const FindResult withBias = estimate(epochs, c.site, believed, {});
    EstimatorOptions plain;
    plain.biasTerm = false;
    const FindResult without = estimate(epochs, c.site, believed, plain);
    ASSERT_TRUE(withBias.valid && without.valid);
    EXPECT_LT(std::abs(arcsec(azimuthError(withBias, c))), 2.0);
    // docs/design.md §2: without the constant column a 0.01 deg tilt error costs ~0.2 deg here.
    EXPECT_GT(std::abs(azimuthError(without, c)) * kRadToDeg, 0.05);

    SimulationConfig scaled = c;
    scaled.gyro.scale_factor_error = 1000e-6;
    const FindResult rs = run(scaled);
    EXPECT_LT(std::abs(arcsec(azimuthError(rs, scaled))), 2.0);
    EXPECT_NEAR(rs.earthRateRatio, 1.001, 2e-4);  // the Earth-rate check sees the scale factor
}

TEST(Estimator, EarthRateRatioFlagsAWrongLatitude) {
    SimulationConfig c = paperSession(60.0, 120);
    Site wrong = c.site;
    wrong.latitude_rad = 45.0 * kDegToRad;
    const FindResult r = estimate(test::simulateEpochs(c), wrong, c.instrument, {});
    ASSERT_TRUE(r.valid);
    EXPECT_NEAR(r.earthRateRatio, std::cos(kPi / 6) / std::cos(kPi / 4), 0.01);
}

TEST(Estimator, LatencyBiasFlipsWithDirectionAndReversalCancelsIt) {
    SimulationConfig c = paperSession(190.0, 600);
    c.table.latency_s = 1e-3;  // 10 deg/s * 1 ms = 36"
    const FindResult single = run(c);
    EXPECT_NEAR(std::abs(arcsec(azimuthError(single, c))), 36.0, 3.6);
    c.reverse = true;
    const FindResult pair = run(c);
    ASSERT_TRUE(pair.reversal);
    EXPECT_LT(std::abs(arcsec(azimuthError(pair, c))), 2.0);
}

TEST(Estimator, WholeTurnsUsesAnIntegerNumberOfTurnsPerDirection) {
    SimulationConfig c = paperSession(33.0, 600);
    c.reverse = true;
    EstimatorOptions o;
    o.wholeTurns = true;
    const FindResult r = run(c, o);
    ASSERT_TRUE(r.valid && r.reversal);
    for (const DirectionFit* d : {&r.positive, &r.negative}) {
        EXPECT_NEAR(d->turns, std::round(d->turns), 0.01);
        EXPECT_GE(d->turns, 7.0);
    }
    EXPECT_LT(std::abs(arcsec(azimuthError(r, c))), 1.0);
}

TEST(Estimator, NoiseLevelFallsBackWhenQuantisationHidesIt) {
    SimulationConfig c = paperSession(15.0, 300);  // noise-free: nothing but quantisation
    const std::vector<Epoch> epochs = test::simulateEpochs(c);
    const FindResult bound = estimate(epochs, c.site, c.instrument, {});
    EXPECT_EQ(bound.positive.noiseSource, DirectionFit::NoiseSource::Bound);
    EstimatorOptions o;
    o.fallbackArw_rad_sqrt_s = 0.003 * kDegToRad / 60.0;
    const FindResult nominal = estimate(epochs, c.site, c.instrument, o);
    EXPECT_EQ(nominal.positive.noiseSource, DirectionFit::NoiseSource::Instrument);
    const double crlb = cramerRaoSigma(o.fallbackArw_rad_sqrt_s, c.site.latitude_rad, c.instrument.tilt_rad, 300);
    EXPECT_NEAR(nominal.sigma_rad / crlb, 1.0, 0.05);
}

TEST(Estimator, TooLittleRotationIsRefusedWithAReason) {
    SimulationConfig c = paperSession(15.0, 5);  // 50 deg of rotation
    const FindResult r = run(c);
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.problem.find("quarter turn"), std::string::npos) << r.problem;
    EstimatorOptions o;
    o.wholeTurns = true;
    const FindResult w = run(paperSession(15.0, 20), o);
    EXPECT_FALSE(w.valid);
    EXPECT_NE(w.problem.find("whole turn"), std::string::npos) << w.problem;
    const FindResult empty = estimate({}, c.site, c.instrument, {});
    EXPECT_FALSE(empty.valid);
}

// The ring of recent increments (kept as columns) against a plain list of everything pushed:
// runs that wrap it, runs longer than it, and a re-layout by assign() as after a retraction.
TEST(IncrementRing, HoldsTheLastIncrementsOldestFirst) {
    constexpr std::size_t kCapacity = 7;
    detail::IncrementRing ring(kCapacity);
    std::vector<detail::RawIncrement> pushed;
    auto expectLast = [&](const char* when) {
        const std::vector<detail::RawIncrement> held = ring.inOrder();
        const std::size_t n = std::min(kCapacity, pushed.size());
        ASSERT_EQ(held.size(), n) << when;
        for (std::size_t i = 0; i < n; ++i) {
            const detail::RawIncrement& want = pushed[pushed.size() - n + i];
            EXPECT_EQ(held[i].c, want.c) << when << ", entry " << i;
            EXPECT_EQ(held[i].s, want.s) << when;
            EXPECT_EQ(held[i].tau, want.tau) << when;
            EXPECT_EQ(held[i].y, want.y) << when;
            EXPECT_EQ(held[i].dt, want.dt) << when;
        }
    };
    detail::IncrementBatch batch;
    double value = 0.0;
    auto pushRun = [&](std::size_t from, std::size_t to) {
        for (std::size_t k = from; k < to; ++k) {
            value += 1.0;
            batch.c[k] = value;
            batch.s[k] = -value;
            batch.tau[k] = 2.0 * value;
            batch.y[k] = 3.0 * value;
            batch.dt[k] = 0.5 * value;
            pushed.push_back({batch.c[k], batch.s[k], batch.tau[k], batch.y[k], batch.dt[k]});
        }
        ring.push(batch, from, to);
    };
    expectLast("empty");
    pushRun(0, 3);
    expectLast("filling");
    pushRun(3, 8);
    expectLast("just wrapped");
    pushRun(10, 13);
    expectLast("wrapped again");
    pushRun(20, 40);
    expectLast("a run longer than the ring");
    // Laid out again with fewer, as a retraction leaves it: it then holds just those.
    pushed.resize(pushed.size() - 4);
    pushed.erase(pushed.begin(), pushed.end() - 3);
    ring.assign(pushed);
    expectLast("after assign");
    pushRun(0, 9);
    expectLast("filling after assign, then wrapping");
}

}  // namespace
}  // namespace nf
