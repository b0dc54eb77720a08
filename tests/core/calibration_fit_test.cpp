// The in-situ calibration fit against the truth of simulated CW/CCW runs of the paper's eq. 12
// turntable: recovery with a quiet gyro, honest standard errors with the paper's gyro (coverage
// over 200 seeds, and the analytic standard error), north-finding compensated with the fitted
// file, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/analysis.h"
#include "core/calibration_file.h"
#include "core/calibration_fit.h"
#include "session.h"

namespace nf {
namespace {

using test::arcsec;

constexpr double kTurn_s = 36.0;                                  // one turn at 10 deg/s
const double kPaperArw = 0.003 * kDegToRad / 60.0;                // 0.003 deg/sqrt(h)
const double kPaperBiasInstability = 0.005 * kDegToRad / 3600.0;  // 0.005 deg/h

// One run of whole turns in one direction, at speed from the first sample.
SimulationConfig runConfig(int direction, double turns, std::uint64_t seed) {
    SimulationConfig c = test::paperSession(226.54, turns * kTurn_s);
    c.table.periodic = test::paperEq12();
    c.direction = direction;
    c.seed = seed;
    c.start_angle_rad = 0.3 * static_cast<double>(seed % 7);
    return c;
}

CalibrationAccumulator accumulate(const SimulationConfig& cw, const SimulationConfig& ccw) {
    CalibrationAccumulator acc(cw.site, cw.instrument);
    for (const SimulationConfig* c : {&cw, &ccw}) {
        acc.beginRecording();
        acc.add(test::simulateEpochs(*c));
    }
    return acc;
}

double truthSin(int k) { return test::paperEq12().harmonics()[static_cast<std::size_t>(k - 1)].sin; }
double truthCos(int k) { return test::paperEq12().harmonics()[static_cast<std::size_t>(k - 1)].cos; }

TEST(CalibrationFit, QuietGyroRecoversEq12HarmonicsWithin002Arcsec) {
    SimulationConfig cw = runConfig(+1, 5, 11), ccw = runConfig(-1, 5, 12);
    cw.gyro.arw_rad_sqrt_s = ccw.gyro.arw_rad_sqrt_s = kPaperArw / 100.0;
    const CalibrationFit fit = fitCalibration(accumulate(cw, ccw));
    ASSERT_TRUE(fit.valid) << fit.problem;
    ASSERT_EQ(fit.harmonics.size(), 8u);
    for (int k = 1; k <= 5; ++k) {
        const FittedHarmonic& h = fit.harmonics[static_cast<std::size_t>(k - 1)];
        EXPECT_NEAR(arcsec(h.sin), arcsec(truthSin(k)), 0.02) << "k = " << k;
        EXPECT_NEAR(arcsec(h.cos), arcsec(truthCos(k)), 0.02) << "k = " << k;
    }
    for (int k = 6; k <= 8; ++k) {
        const FittedHarmonic& h = fit.harmonics[static_cast<std::size_t>(k - 1)];
        EXPECT_LT(std::hypot(arcsec(h.sin), arcsec(h.cos)), 0.02) << "k = " << k;
    }
    EXPECT_NEAR(fit.earthRateRatio, 1.0, 0.01);
    EXPECT_NEAR(fit.positive.turns, 5.0, 0.01);
    EXPECT_NEAR(fit.negative.turns, 5.0, 0.01);
    // The Earth-rate by-product is a north finding of its own.
    EXPECT_LT(std::abs(std::remainder(fit.azimuth_rad - cw.azimuth_rad, kTwoPi)) * kRadToDeg, 0.5);
    // The binned observation follows the fitted curve.
    EXPECT_LT(arcsec(fit.residualRms_rad), 0.1);
    ASSERT_EQ(fit.curve.size(), 360u);
    for (const CalibrationCurvePoint& p : fit.curve) {
        EXPECT_GT(p.count, 0);
        EXPECT_NEAR(arcsec(p.fitted_rad), arcsec(test::paperEq12()(p.angle_rad) - test::paperEq12().a0()), 0.05);
    }
}

// The standard error a white-noise gyro allows, computed here from the Fisher information of
// the rate-domain model: sigma(A_k) = sqrt(2)*N / (k*sin(theta)*Omega*sqrt(T)), T both runs
// together (the Earth columns are orthogonal to the first harmonic when the runs are equal).
double analyticSigma(double arw, int k, double totalTime) {
    return std::sqrt(2.0) * arw / (k * std::sin(kPi / 6) * 10.0 * kDegToRad * std::sqrt(totalTime));
}

TEST(CalibrationFit, PaperGyroStandardErrorsAreHonestOver200Seeds) {
    int inside = 0, total = 0;
    double ratioSum = 0.0;
    int ratioCount = 0;
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
        SimulationConfig cw = runConfig(+1, 2, 1000 + 2 * seed), ccw = runConfig(-1, 2, 1001 + 2 * seed);
        for (SimulationConfig* c : {&cw, &ccw}) {
            c->instrument.sample_rate_hz = 100.0;  // shortened: the noise floor does not depend on it
            c->gyro.arw_rad_sqrt_s = kPaperArw;
            c->gyro.bias_instability_rad_s = kPaperBiasInstability;
        }
        const CalibrationFit fit = fitCalibration(accumulate(cw, ccw));
        ASSERT_TRUE(fit.valid) << fit.problem;
        for (int k = 1; k <= 5; ++k) {
            const FittedHarmonic& h = fit.harmonics[static_cast<std::size_t>(k - 1)];
            inside += std::abs(h.sin - truthSin(k)) <= h.sigmaSin;
            inside += std::abs(h.cos - truthCos(k)) <= h.sigmaCos;
            total += 2;
            ratioSum += (h.sigmaSin + h.sigmaCos) / (2.0 * analyticSigma(kPaperArw, k, 4 * kTurn_s));
            ++ratioCount;
        }
    }
    const double coverage = static_cast<double>(inside) / total;
    EXPECT_GE(coverage, 0.62);
    EXPECT_LE(coverage, 0.75);
    // The reported errors are the ones the physics allows, not merely consistent.
    EXPECT_NEAR(ratioSum / ratioCount, 1.0, 0.1);
    std::printf("coverage %.3f over %d, sigma/analytic %.3f\n", coverage, total, ratioSum / ratioCount);
}

// The fitted file through disk, then a north finding at the paper's azimuth with and without it.
TEST(CalibrationFit, CompensationWithTheFittedFileFindsNorthWithin10Arcsec) {
    SimulationConfig cw = runConfig(+1, 5, 21), ccw = runConfig(-1, 5, 22);
    cw.gyro.arw_rad_sqrt_s = ccw.gyro.arw_rad_sqrt_s = kPaperArw / 100.0;
    const CalibrationFit fit = fitCalibration(accumulate(cw, ccw));
    ASSERT_TRUE(fit.valid) << fit.problem;
    const std::string path = ::testing::TempDir() + "/fitted_cal.json";
    ASSERT_EQ(writeCalibrationFile(path, calibrationFromFit(fit, "sim table", "2026-01-02", {"7", "8"})), "");
    Calibration loaded;
    ASSERT_EQ(readCalibrationFile(path, loaded), "");
    EXPECT_EQ(loaded.sourceSessions, (std::vector<std::string>{"7", "8"}));
    const std::vector<HarmonicSigma>& sigmas = loaded.sigmas;
    ASSERT_EQ(sigmas.size(), 8u);
    EXPECT_NEAR(sigmas[0].sin, fit.harmonics[0].sigmaSin, 1e-9 * kArcsecToRad);
    ASSERT_TRUE(loaded.procedure.has_value());
    const CalibrationProcedure& proc = *loaded.procedure;
    EXPECT_EQ(proc.method, "gyro-reversal");
    EXPECT_EQ(proc.order, 8);
    EXPECT_NEAR(proc.turnsPositive, 5.0, 0.01);
    EXPECT_NEAR(proc.tableRate_rad_s * kRadToDeg, 10.0, 1e-5);

    SimulationConfig session = test::paperSession(226.54, 600);
    session.table.periodic = test::paperEq12();
    session.seed = 5;
    const std::vector<Epoch> epochs = test::simulateEpochs(session);
    const FindResult raw = estimate(epochs, session.site, session.instrument, {});
    EstimatorOptions compensated;
    compensated.compensation = loaded.series;
    const FindResult fixed = estimate(epochs, session.site, session.instrument, compensated);
    ASSERT_TRUE(raw.valid && fixed.valid);
    EXPECT_GT(std::abs(test::azimuthError(raw, session)) * kRadToDeg, 0.4);
    EXPECT_LT(std::abs(arcsec(test::azimuthError(fixed, session))), 10.0);
}

TEST(CalibrationFit, RefusesOneDirectionTooFewTurnsAndBadOrders) {
    const SimulationConfig cw = runConfig(+1, 3, 31), cw2 = runConfig(+1, 3, 32), ccw = runConfig(-1, 3, 33);
    CalibrationFit fit = fitCalibration(accumulate(cw, cw2));
    EXPECT_FALSE(fit.valid);
    EXPECT_NE(fit.problem.find("no data turning in the negative (CCW) direction"), std::string::npos) << fit.problem;

    const SimulationConfig shortCcw = runConfig(-1, 0.6, 34);
    fit = fitCalibration(accumulate(cw, shortCcw));
    EXPECT_FALSE(fit.valid);
    EXPECT_NE(fit.problem.find("too few turns in the negative (CCW) direction: 0.6"), std::string::npos) << fit.problem;

    CalibrationFitOptions o;
    o.minTurns = 4;
    fit = fitCalibration(accumulate(cw, ccw), o);
    EXPECT_NE(fit.problem.find("at least 4 needed"), std::string::npos) << fit.problem;
    o = {};
    o.order = 0;
    EXPECT_NE(fitCalibration(accumulate(cw, ccw), o).problem.find("order: must be from 1 to 64"), std::string::npos);

    SimulationConfig slow = runConfig(-1, 3, 35);
    slow.instrument.table_rate_rad_s = 5.0 * kDegToRad;
    slow.duration_s = 3 * 72.0;
    fit = fitCalibration(accumulate(cw, slow));
    EXPECT_NE(fit.problem.find("different rates"), std::string::npos) << fit.problem;
}

// Spin-up, a stop and the turn-round are left out; a latency-free reversal inside one
// recording serves as both runs.
TEST(CalibrationFit, OneRecordingWithSpinUpAndReversalServesAsBothRuns) {
    SimulationConfig c = runConfig(+1, 8, 41);
    c.start_at_rest = true;
    c.reverse = true;
    c.gyro.arw_rad_sqrt_s = kPaperArw / 100.0;
    CalibrationAccumulator acc(c.site, c.instrument);
    acc.add(test::simulateEpochs(c));
    const CalibrationFit fit = fitCalibration(acc);
    ASSERT_TRUE(fit.valid) << fit.problem;
    EXPECT_GT(fit.positive.rowsExcluded + fit.negative.rowsExcluded, 0u);
    for (int k = 1; k <= 5; ++k) {
        EXPECT_NEAR(arcsec(fit.harmonics[static_cast<std::size_t>(k - 1)].sin), arcsec(truthSin(k)), 0.02) << k;
        EXPECT_NEAR(arcsec(fit.harmonics[static_cast<std::size_t>(k - 1)].cos), arcsec(truthCos(k)), 0.02) << k;
    }
}

// The recommended duration leaves the asked-for bias: checked with the fit's own figure on a
// simulated calibration of that length (190" is the Cramer-Rao sigma of 10 minutes).
TEST(CalibrationFit, RecommendedDurationDeliversTheTargetBias) {
    const double target = 190.0 * kArcsecToRad;
    const double perDirection =
        recommendedDurationPerDirection(kPaperArw, 30 * kDegToRad, 30 * kDegToRad, 10 * kDegToRad, target);
    EXPECT_DOUBLE_EQ(perDirection, 9 * kTurn_s);  // 300 s rounded up to whole turns
    SimulationConfig cw = runConfig(+1, 9, 51), ccw = runConfig(-1, 9, 52);
    for (SimulationConfig* c : {&cw, &ccw}) {
        c->instrument.sample_rate_hz = 200.0;
        c->gyro.arw_rad_sqrt_s = kPaperArw;
    }
    CalibrationFitOptions o;
    o.maxBiasWarning_rad = 100.0 * kArcsecToRad;
    const CalibrationFit fit = fitCalibration(accumulate(cw, ccw), o);
    ASSERT_TRUE(fit.valid) << fit.problem;
    const double bias = fit.firstHarmonicBiasSigma(30 * kDegToRad, 30 * kDegToRad, 10 * kDegToRad);
    EXPECT_LT(bias, target);
    EXPECT_GT(bias, 0.8 * target * std::sqrt(600.0 / 648.0));
    // ... and the 100" asked for here is not met: the fit says so.
    ASSERT_EQ(fit.warnings.size(), 1u);
    EXPECT_NE(fit.warnings[0].find("calibrate longer"), std::string::npos);
}

TEST(CalibrationFit, ComparisonGivesTheDifferenceCurveAndTheBiasChange) {
    const HarmonicSeries older = test::paperEq12();
    const double k = kArcsecToRad;
    const HarmonicSeries newer(0.0, {{1, -2.2607 * k + 0.01 * k, -0.8042 * k},
                                     {2, 0.0953 * k, -1.6863 * k},
                                     {3, -0.2602 * k, 0.9975 * k + 0.2 * k}});
    const CalibrationComparison c = compareCalibrations(newer, older, 30 * kDegToRad, 30 * kDegToRad, 10 * kDegToRad);
    ASSERT_EQ(c.angle_rad.size(), 360u);
    // By hand: 0.01" more sin(a), 0.2" more cos(3a), without harmonics 4 and 5 (and a0).
    for (std::size_t i = 0; i < c.angle_rad.size(); i += 17) {
        const double a = c.angle_rad[i];
        const double expected = 0.01 * std::sin(a) + 0.2 * std::cos(3 * a) - 0.0083 * std::sin(4 * a) -
                                0.0769 * std::cos(4 * a) - 0.0693 * std::sin(5 * a) + 0.0006 * std::cos(5 * a);
        EXPECT_NEAR(arcsec(c.difference_rad[i]), expected, 1e-9);
    }
    // 0.01" of first harmonic at L = theta = 30 deg, 10 deg/s: 0.443 deg per arcsec.
    EXPECT_NEAR(c.maxBiasChange_rad * kRadToDeg, 0.00443, 0.00002);
    EXPECT_GT(c.oldMaxBias_rad, 1.0 * kDegToRad);
}

// The file additions are checked when read, naming the field; old files read as before.
TEST(CalibrationFit, FileAdditionsAreValidatedAndOldFilesStillRead) {
    const std::string head = R"({"format": "northfinder-calibration", "version": 1, "units": "arcsec", )";
    Calibration cal;
    EXPECT_EQ(readCalibrationFile(NF_TEST_DATA_DIR "/paper_eq12.json", cal), "");
    EXPECT_TRUE(cal.sigmas.empty());
    EXPECT_FALSE(cal.procedure.has_value());
    EXPECT_TRUE(cal.sourceSessions.empty());
    const std::pair<std::string, std::string> bad[] = {
        {R"("harmonics": [{"k": 1, "sin": 1, "cos": 2, "sin_sigma": -1, "cos_sigma": 0.1}]})",
         "harmonics[0].sin_sigma: must be from 0 to below 3600 arcsec (found -1)"},
        {R"("harmonics": [{"k": 1, "sin": 1, "cos": 2, "sin_sigma": 0.1, "cos_sigma": "x"}]})",
         "harmonics[0].cos_sigma: not a finite number (found \"x\")"},
        {R"("harmonics": [], "procedure": [1]})", "procedure: expected an object (found [1])"},
        {R"("harmonics": [], "procedure": {"order": 0}})",
         "procedure.order: must be an integer from 1 to 64 (found 0)"},
        {R"("harmonics": [], "procedure": {"latitude_deg": 91}})", "procedure.latitude_deg: out of range (found 91)"},
        {R"("harmonics": [], "procedure": {"method": 3}})", "procedure.method: expected a string (found 3)"},
        {R"("harmonics": [], "source_sessions": ["1", 2]})", "source_sessions[1]: expected a string (found 2)"},
    };
    for (const auto& [tail, message] : bad) {
        Calibration untouched;
        untouched.turntable = "keep";
        EXPECT_EQ(parseCalibration(head + tail, untouched), message);
        EXPECT_EQ(untouched.turntable, "keep");
    }
    // Unknown members of the procedure survive a round trip like any other extra key.
    ASSERT_EQ(
        parseCalibration(head + R"("harmonics": [{"k": 1, "sin": 1, "cos": 2, "sin_sigma": 0.1, "cos_sigma": 0.2}],
                                         "procedure": {"method": "gyro-reversal", "order": 8, "operator_note": "ok"}})",
                         cal),
        "");
    ASSERT_TRUE(cal.procedure.has_value());
    EXPECT_EQ(cal.procedure->order, 8);
    ASSERT_EQ(cal.sigmas.size(), 1u);
    EXPECT_NEAR(arcsec(cal.sigmas[0].cos), 0.2, 1e-12);
    Calibration again;
    ASSERT_EQ(parseCalibration(calibrationToJson(cal), again), "");
    EXPECT_NE(calibrationToJson(again).find("\"operator_note\": \"ok\""), std::string::npos)
        << calibrationToJson(again);
}

}  // namespace
}  // namespace nf
