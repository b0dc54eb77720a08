#include "core/harmonic_curve_fit.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/constants.h"
#include "core/random.h"
#include "core/units.h"

namespace {

using nf::CurvePoint;
using nf::Harmonic;
using nf::HarmonicFit;
using nf::HarmonicSeries;
using nf::units::arcsecToRad;
using nf::units::degToRad;
using nf::units::radToArcsec;

// The paper's eq. 12, arcsec.
constexpr double kPaperA0 = 2.0549;
const std::vector<Harmonic> kPaperArcsec = {
    {1, -2.2607, -0.8042}, {2, 0.0953, -1.6863}, {3, -0.2602, 0.9975}, {4, 0.0083, 0.0769}, {5, 0.0693, -0.0006}};

HarmonicSeries paperSeries() {
    std::vector<Harmonic> h;
    for (const Harmonic& a : kPaperArcsec) h.push_back({a.k, arcsecToRad(a.sin), arcsecToRad(a.cos)});
    return HarmonicSeries(arcsecToRad(kPaperA0), h);
}

// f at n equally spaced angles from `startDeg`, evaluated term by term here (not with
// HarmonicSeries) so the fit is checked against an independent sampling of eq. 12.
std::vector<CurvePoint> samplePaper(int n, double startDeg = 0.0) {
    std::vector<CurvePoint> pts;
    for (int i = 0; i < n; ++i) {
        const double a = degToRad(startDeg + 360.0 * i / n);
        double f = kPaperA0;
        for (const Harmonic& h : kPaperArcsec) f += h.sin * std::sin(h.k * a) + h.cos * std::cos(h.k * a);
        pts.push_back({a, arcsecToRad(f)});
    }
    return pts;
}

const Harmonic* findK(const HarmonicSeries& s, int k) {
    for (const Harmonic& h : s.harmonics())
        if (h.k == k) return &h;
    return nullptr;
}

void expectPaperSeries(const HarmonicSeries& s, double tolArcsec) {
    EXPECT_NEAR(radToArcsec(s.a0()), kPaperA0, tolArcsec);
    for (const Harmonic& want : kPaperArcsec) {
        const Harmonic* got = findK(s, want.k);
        ASSERT_NE(got, nullptr) << "k = " << want.k;
        EXPECT_NEAR(radToArcsec(got->sin), want.sin, tolArcsec) << "k = " << want.k;
        EXPECT_NEAR(radToArcsec(got->cos), want.cos, tolArcsec) << "k = " << want.k;
    }
}

std::string shortest(double v) {
    char buf[40];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// ---- the fit ----------------------------------------------------------------------------

TEST(HarmonicCurveFit, RecoversPaperEq12FromItsSampledCurve) {
    HarmonicFit fit;
    ASSERT_EQ(nf::fitHarmonics(samplePaper(360), 5, fit), "");
    expectPaperSeries(fit.series, 1e-12);
    EXPECT_EQ(fit.quality.order, 5);
    EXPECT_EQ(fit.quality.points, 360);
    EXPECT_EQ(fit.quality.dof, 360 - 11);
    EXPECT_LT(radToArcsec(fit.quality.rmsResidual_rad), 1e-12);
    EXPECT_LT(radToArcsec(fit.quality.maxResidual_rad), 1e-12);
    ASSERT_EQ(fit.quality.residuals_rad.size(), 360u);
    ASSERT_EQ(fit.quality.stdErrors.size(), 5u);
}

TEST(HarmonicCurveFit, HigherOrderThanTheCurveGivesZeroExtraHarmonics) {
    HarmonicFit fit;
    ASSERT_EQ(nf::fitHarmonics(samplePaper(120, 1.5), 9, fit), "");
    expectPaperSeries(fit.series, 1e-11);
    for (int k = 6; k <= 9; ++k) {
        const Harmonic* h = findK(fit.series, k);
        ASSERT_NE(h, nullptr);
        EXPECT_NEAR(radToArcsec(h->sin), 0.0, 1e-11);
        EXPECT_NEAR(radToArcsec(h->cos), 0.0, 1e-11);
    }
}

TEST(HarmonicCurveFit, UnevenlySpacedPointsAreFitExactlyToo) {
    // Equal spacing makes H'H diagonal; uneven spacing exercises the general solve.
    nf::Random rng(11);
    std::vector<CurvePoint> pts;
    const HarmonicSeries truth = paperSeries();
    for (int i = 0; i < 90; ++i) {
        const double a = degToRad(4.0 * i + 3.5 * rng.uniform());  // gaps up to ~7.5 deg
        pts.push_back({a, truth(a)});
    }
    HarmonicFit fit;
    ASSERT_EQ(nf::fitHarmonics(pts, 5, fit), "");
    expectPaperSeries(fit.series, 1e-11);
}

TEST(HarmonicCurveFit, StandardErrorsMatchTheScatterOverSeeds) {
    // 72 points, 5 deg apart, white noise 0.5": for equally spaced points the fit's
    // covariance is sigma^2/N for a0 and 2*sigma^2/N for each s_k, c_k (H'H = diag(N, N/2, ...)).
    constexpr int kPoints = 72, kOrder = 5, kSeeds = 400;
    constexpr double kNoiseArcsec = 0.5;
    const std::vector<CurvePoint> clean = samplePaper(kPoints);
    const int p = 2 * kOrder + 1;
    std::vector<double> sum(p, 0.0), sumSq(p, 0.0), reported(p, 0.0);
    double sigmaSq = 0.0;
    for (int seed = 0; seed < kSeeds; ++seed) {
        nf::Random rng(1000 + seed);
        std::vector<CurvePoint> pts = clean;
        for (CurvePoint& c : pts) c.error_rad += arcsecToRad(kNoiseArcsec * rng.normal());
        HarmonicFit fit;
        ASSERT_EQ(nf::fitHarmonics(pts, kOrder, fit), "");
        std::vector<double> coef = {fit.series.a0()}, se = {fit.quality.a0StdError_rad};
        for (int k = 1; k <= kOrder; ++k) {
            const Harmonic* h = findK(fit.series, k);
            ASSERT_NE(h, nullptr);
            coef.push_back(h->sin);
            coef.push_back(h->cos);
            se.push_back(fit.quality.stdErrors[k - 1].sin);
            se.push_back(fit.quality.stdErrors[k - 1].cos);
        }
        for (int j = 0; j < p; ++j) {
            sum[j] += radToArcsec(coef[j]);
            sumSq[j] += radToArcsec(coef[j]) * radToArcsec(coef[j]);
            reported[j] += radToArcsec(se[j]);
        }
        sigmaSq += radToArcsec(fit.quality.sigma_rad) * radToArcsec(fit.quality.sigma_rad);
    }
    std::vector<double> truth = {kPaperA0};
    for (const Harmonic& h : kPaperArcsec) {
        truth.push_back(h.sin);
        truth.push_back(h.cos);
    }
    // sigma_hat^2 is unbiased: its mean over 400 seeds is within ~1% (1 sd) of sigma^2.
    EXPECT_NEAR(sigmaSq / kSeeds, kNoiseArcsec * kNoiseArcsec, 0.05 * kNoiseArcsec * kNoiseArcsec);
    for (int j = 0; j < p; ++j) {
        const double analytic = kNoiseArcsec * std::sqrt((j == 0 ? 1.0 : 2.0) / kPoints);
        const double mean = sum[j] / kSeeds;
        const double observed = std::sqrt((sumSq[j] - kSeeds * mean * mean) / (kSeeds - 1));
        const double meanReported = reported[j] / kSeeds;
        // E[sigma_hat] = sigma*(1 - ~1/(4 dof)): 0.4 % low for 61 dof.
        EXPECT_NEAR(meanReported, analytic, 0.02 * analytic) << "coefficient " << j;
        // The sd of a sample sd over 400 seeds is 3.5 %: allow 4 of them.
        EXPECT_NEAR(observed, meanReported, 0.14 * meanReported) << "coefficient " << j;
        // Unbiased: the mean is within 4 standard errors of the mean.
        EXPECT_NEAR(mean, truth[j], 4.0 * analytic / std::sqrt(kSeeds)) << "coefficient " << j;
    }
}

TEST(HarmonicCurveFit, RefusesBadInputNamingTheProblem) {
    HarmonicFit fit;
    fit.series = HarmonicSeries(1.0, {});
    auto unchanged = [&] { EXPECT_EQ(fit.series.a0(), 1.0); };

    EXPECT_EQ(nf::fitHarmonics(samplePaper(360), 0, fit), "order: must be an integer from 1 to 64 (found 0)");
    EXPECT_EQ(nf::fitHarmonics(samplePaper(360), 65, fit), "order: must be an integer from 1 to 64 (found 65)");
    EXPECT_EQ(nf::fitHarmonics(samplePaper(11), 5, fit),
              "too few points: order 5 has 11 coefficients, so at least 12 points are needed (found 11)");
    EXPECT_EQ(nf::fitHarmonics({}, 1, fit),
              "too few points: order 1 has 3 coefficients, so at least 4 points are needed (found 0)");

    std::vector<CurvePoint> bad = samplePaper(36);
    bad[7].error_rad = std::nan("");
    EXPECT_EQ(nf::fitHarmonics(bad, 3, fit), "point 8: error is not a finite number");
    bad = samplePaper(36);
    bad[0].angle_rad = INFINITY;
    EXPECT_EQ(nf::fitHarmonics(bad, 3, fit), "point 1: angle is not a finite number");

    // Half a circle: order 1 allows gaps up to 90 deg.
    std::vector<CurvePoint> half;
    for (int d = 0; d <= 180; d += 5) half.push_back({degToRad(d), 0.0});
    const std::string e = nf::fitHarmonics(half, 1, fit);
    EXPECT_NE(e.find("do not cover the circle"), std::string::npos) << e;
    EXPECT_NE(e.find("between 180.00"), std::string::npos) << e;
    EXPECT_NE(e.find("a gap of 180.00"), std::string::npos) << e;
    EXPECT_NE(e.find("at most 90.00"), std::string::npos) << e;

    // A 60 deg gap (300 deg to 360 deg): order 2 allows 90 deg, order 4 only 45 deg.
    std::vector<CurvePoint> gap;
    for (int d = 0; d <= 300; d += 5) gap.push_back({degToRad(d), 0.0});
    EXPECT_EQ(nf::fitHarmonics(gap, 2, fit), "");
    fit.series = HarmonicSeries(1.0, {});
    EXPECT_EQ(nf::fitHarmonics(gap, 4, fit),
              "the points do not cover the circle: none between 300.00\u00b0 and 0.00\u00b0 (a gap of 60.00\u00b0; "
              "order 4 allows at most 45.00\u00b0)");
    // 24 angles, each measured three times: enough points, too few angles for order 12.
    const std::vector<CurvePoint> coarse = samplePaper(24);
    std::vector<CurvePoint> many;
    for (int r = 0; r < 3; ++r) many.insert(many.end(), coarse.begin(), coarse.end());
    // Enough points but repeated at too few angles.
    EXPECT_EQ(nf::fitHarmonics(many, 12, fit), "too few distinct angles: order 12 needs at least 25 (found 24)");
    unchanged();
}

TEST(HarmonicCurveFit, ZeroAndFullTurnCountAsOneAngle) {
    // 0 deg and 360 deg at both ends of a table are one angle measured twice.
    std::vector<CurvePoint> pts;
    for (int r = 0; r < 2; ++r)
        for (int d = 0; d <= 360; d += 90) pts.push_back({degToRad(d), 0.0});
    HarmonicFit fit;
    EXPECT_EQ(nf::fitHarmonics(pts, 2, fit), "too few distinct angles: order 2 needs at least 5 (found 4)");
}

// ---- the CSV curve file -------------------------------------------------------------------

std::string paperCsv(int n) {
    std::string text =
        "# encoder error measured against a 36-face polygon\n"
        "# turntable: lab table SN 0042\n"
        "# date: 2016-02-29\n"
        "angle_deg,error_arcsec\r\n";
    for (const CurvePoint& c : samplePaper(n))
        text += shortest(nf::units::radToDeg(c.angle_rad)) + " , " + shortest(radToArcsec(c.error_rad)) + "\r\n";
    return text;
}

TEST(HarmonicCurveCsv, FitsThePaperCurveFromAFile) {
    nf::CurveCalibration out;
    ASSERT_EQ(nf::curveCsvToCalibration(paperCsv(72), 5, "fallback", out), "");
    EXPECT_EQ(out.calibration.turntable, "lab table SN 0042");
    EXPECT_EQ(out.calibration.date, "2016-02-29");
    expectPaperSeries(out.calibration.series, 1e-9);
    EXPECT_EQ(out.points.size(), 72u);
    EXPECT_EQ(out.quality.points, 72);
    EXPECT_NEAR(nf::units::radToDeg(out.points[1].angle_rad), 5.0, 1e-12);

    // It is a valid calibration file, and the fit's provenance survives the JSON round trip.
    nf::Calibration back;
    ASSERT_EQ(nf::parseCalibration(nf::calibrationToJson(out.calibration), back), "");
    expectPaperSeries(back.series, 1e-8);
    EXPECT_NE(back.extraJson.find("\"fit\""), std::string::npos) << back.extraJson;
    // The standard errors are typed now: every fitted harmonic's pair comes back, as it was fitted.
    ASSERT_EQ(back.sigmas.size(), out.quality.stdErrors.size());
    ASSERT_FALSE(back.sigmas.empty());
    for (std::size_t i = 0; i < back.sigmas.size(); ++i) {
        EXPECT_EQ(back.sigmas[i].k, out.quality.stdErrors[i].k);
        EXPECT_NEAR(back.sigmas[i].sin, out.quality.stdErrors[i].sin, 1e-9 * nf::kArcsecToRad);
        EXPECT_NEAR(back.sigmas[i].cos, out.quality.stdErrors[i].cos, 1e-9 * nf::kArcsecToRad);
    }
    EXPECT_NE(nf::calibrationToJson(back).find("\"sin_sigma\""), std::string::npos);
}

TEST(HarmonicCurveCsv, HeaderIsOptionalAndSignsBlanksAndBomAreAccepted) {
    std::string text = "\xEF\xBB\xBF";
    for (const CurvePoint& c : samplePaper(36, -180.0))
        text +=
            "\t+" + shortest(nf::units::radToDeg(c.angle_rad)) + ",\t" + shortest(radToArcsec(c.error_rad)) + "\n\n";
    nf::CurveCalibration out;
    ASSERT_EQ(nf::curveCsvToCalibration(text, 5, "table.csv", out), "");
    EXPECT_EQ(out.calibration.turntable, "table.csv");
    EXPECT_EQ(out.calibration.date, "");
    expectPaperSeries(out.calibration.series, 1e-9);
}

TEST(HarmonicCurveCsv, BadFilesAreRefusedNamingLineAndColumn) {
    const std::string head = "angle_deg,error_arcsec\n0,1\n10,1.5\n";
    auto refusal = [](const std::string& text) {
        std::vector<CurvePoint> pts;
        nf::CurveFileInfo info;
        return nf::parseCurveCsv(text, pts, info);
    };
    EXPECT_EQ(refusal(head + "20,abc\n"), "line 4, column 2 (error_arcsec): not a number (found \"abc\")");
    EXPECT_EQ(refusal(head + "# note\n2O,1\n"), "line 5, column 1 (angle_deg): not a number (found \"2O\")");
    EXPECT_EQ(refusal(head + "20,1,3\n"),
              "line 4: expected 2 comma-separated columns (angle_deg, error_arcsec), found 3");
    EXPECT_EQ(refusal(head + "20 1\n"),
              "line 4: expected 2 comma-separated columns (angle_deg, error_arcsec), found 1");
    EXPECT_EQ(refusal(head + "20,\n"), "line 4, column 2 (error_arcsec): not a number (found \"\")");
    EXPECT_EQ(refusal(head + "20,nan\n"), "line 4, column 2 (error_arcsec): not a finite number (found \"nan\")");
    EXPECT_EQ(refusal(head + "1e999,1\n"), "line 4, column 1 (angle_deg): not a finite number (found \"1e999\")");
    EXPECT_EQ(refusal(head + "400,1\n"),
              "line 4, column 1 (angle_deg): must be between -360 and 360 degrees (found 400)");
    EXPECT_EQ(refusal(head + "20,3600\n"),
              "line 4, column 2 (error_arcsec): |value| must be below 3600 arcsec (found 3600)");
    EXPECT_EQ(refusal(head + "20,1,5\n"),
              "line 4: expected 2 comma-separated columns (angle_deg, error_arcsec), found 3");  // decimal comma
    // A second header, or one after the data, is a bad line.
    EXPECT_EQ(refusal(head + "angle,error\n"), "line 4, column 1 (angle_deg): not a number (found \"angle\")");

    nf::CurveCalibration out;
    out.calibration.turntable = "previous";
    EXPECT_EQ(nf::curveCsvToCalibration("# only a comment\n\nangle,error\n", 5, "x", out),
              "no data points (expected lines of angle_deg,error_arcsec)");
    EXPECT_EQ(nf::curveCsvToCalibration("", 5, "x", out), "no data points (expected lines of angle_deg,error_arcsec)");
    std::string dateBad = paperCsv(36);
    dateBad.replace(dateBad.find("2016-02-29"), 10, "2015-02-29");
    EXPECT_EQ(nf::curveCsvToCalibration(dateBad, 5, "x", out), "line 3: date: 2015-02-29 is not a calendar date");
    EXPECT_EQ(nf::curveCsvToCalibration(paperCsv(8), 5, "x", out),
              "too few points: order 5 has 11 coefficients, so at least 12 points are needed (found 8)");
    EXPECT_EQ(out.calibration.turntable, "previous");
}

TEST(HarmonicCurveCsv, FileReaderNamesThePath) {
    const auto dir = std::filesystem::path(testing::TempDir()) / "nf_curve_fit_test";
    std::filesystem::create_directories(dir);
    const std::string good = (dir / "table.csv").string(), bad = (dir / "bad.csv").string();
    std::ofstream(good, std::ios::binary) << paperCsv(72);
    std::ofstream(bad, std::ios::binary) << "0,1\n5,x\n";
    nf::CurveCalibration out;
    ASSERT_EQ(nf::readCurveCsvFile(good, 5, out), "");
    expectPaperSeries(out.calibration.series, 1e-9);
    EXPECT_EQ(out.calibration.turntable, "lab table SN 0042");
    EXPECT_EQ(nf::readCurveCsvFile(bad, 5, out),
              "calibration curve \"" + bad + "\": line 2, column 2 (error_arcsec): not a number (found \"x\")");
    const std::string missing = (dir / "missing.csv").string();
    EXPECT_EQ(nf::readCurveCsvFile(missing, 5, out), "cannot read calibration curve \"" + missing + "\": no such file");
    EXPECT_EQ(nf::readCurveCsvFile(dir.string(), 5, out),
              "cannot read calibration curve \"" + dir.string() + "\": it is a directory");
    EXPECT_EQ(out.calibration.turntable, "lab table SN 0042");  // refusals left it alone
    std::filesystem::remove_all(dir);
}

TEST(HarmonicCurveCsv, RandomlyDamagedFilesNeverCrashAndAlwaysExplain) {
    // Every refusal is one of the documented shapes; every acceptance is a valid calibration.
    const std::string base = paperCsv(24);
    nf::Random rng(5);
    const char alphabet[] = "0123456789.,-+eE# \t\r\nnaifx";
    for (int iter = 0; iter < 3000; ++iter) {
        std::string text = base;
        const int edits = 1 + static_cast<int>(rng.uniform() * 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t pos = static_cast<std::size_t>(rng.uniform() * text.size());
            const char c = alphabet[static_cast<std::size_t>(rng.uniform() * (sizeof alphabet - 1))];
            const double kind = rng.uniform();
            if (kind < 0.4) text[pos] = c;
            else if (kind < 0.7) text.insert(pos, 1, c);
            else text.erase(pos, 1);
        }
        nf::CurveCalibration out;
        const std::string msg = nf::curveCsvToCalibration(text, 5, "fuzz", out);
        if (msg.empty()) {
            nf::Calibration back;
            EXPECT_EQ(nf::parseCalibration(nf::calibrationToJson(out.calibration), back), "");
        } else {
            const bool known = msg.rfind("line ", 0) == 0 || msg.rfind("too few", 0) == 0 ||
                               msg.rfind("no data points", 0) == 0 || msg.rfind("the points do not", 0) == 0 ||
                               msg.rfind("the fitted series", 0) == 0;
            EXPECT_TRUE(known) << msg;
        }
    }
}

}  // namespace
