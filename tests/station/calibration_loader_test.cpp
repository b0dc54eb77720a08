#include "app/station/calibration_loader.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>

#include <cmath>

#include "app/archive/archive.h"
#include "core/constants.h"
#include "core/units.h"
#include "qt_wait.h"

namespace {

using nf::op::LoadedCalibration;
using nf::units::arcsecToRad;
using nf::units::degToRad;

const QString kPaperJson = QStringLiteral(NF_TEST_DATA_DIR "/paper_eq12.json");

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

// The paper's eq. 12 curve sampled every 5 deg, written as the curve CSV.
QByteArray paperCsv() {
    const double a0 = 2.0549;
    const double s[5] = {-2.2607, 0.0953, -0.2602, 0.0083, 0.0693}, c[5] = {-0.8042, -1.6863, 0.9975, 0.0769, -0.0006};
    QByteArray text = "# turntable: bench table 3\nangle_deg,error_arcsec\n";
    for (int d = 0; d < 360; d += 5) {
        double f = a0;
        for (int k = 1; k <= 5; ++k) f += s[k - 1] * std::sin(k * degToRad(d)) + c[k - 1] * std::cos(k * degToRad(d));
        text += QByteArray::number(d) + "," + QByteArray::number(f, 'g', 17) + "\n";
    }
    return text;
}

class CalibrationLoaderTest : public ::testing::Test {
protected:
    void SetUp() override {
        nf::test::qtApp();
        ASSERT_TRUE(dir_.isValid());
    }
    QString file(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }
    QTemporaryDir dir_;
};

TEST_F(CalibrationLoaderTest, LoadsTheJsonFile) {
    LoadedCalibration out;
    ASSERT_EQ(nf::op::loadCalibration(kPaperJson, 5, out), QString());
    EXPECT_EQ(out.sourceKind, QStringLiteral("json"));
    EXPECT_EQ(out.name, QStringLiteral("paper prototype (eq. 12)"));
    EXPECT_EQ(out.path, kPaperJson);
    EXPECT_FALSE(out.fit.has_value());
    EXPECT_TRUE(out.points.empty());
    const QByteArray bytes = readAll(kPaperJson);
    EXPECT_EQ(out.sha256, nf::archive::Archive::sha256Hex(bytes));
    EXPECT_EQ(out.json, QString::fromUtf8(bytes));
    EXPECT_EQ(out.identity().sha256, out.sha256);
    EXPECT_EQ(out.identity().name, out.name);
    EXPECT_NEAR(out.cal.series.a0(), arcsecToRad(2.0549), 1e-15);
    EXPECT_EQ(out.cal.series.maxOrder(), 5);
}

TEST_F(CalibrationLoaderTest, FitsTheCsvCurve) {
    const QString path = file("table3.csv");
    writeFile(path, paperCsv());
    LoadedCalibration out;
    ASSERT_EQ(nf::op::loadCalibration(path, 5, out), QString());
    EXPECT_EQ(out.sourceKind, QStringLiteral("csv"));
    EXPECT_EQ(out.name, QStringLiteral("bench table 3"));
    ASSERT_TRUE(out.fit.has_value());
    EXPECT_EQ(out.fit->order, 5);
    EXPECT_EQ(out.fit->points, 72);
    EXPECT_LT(out.fit->rmsResidual_rad, arcsecToRad(1e-9));
    EXPECT_EQ(out.points.size(), 72u);
    EXPECT_NEAR(nf::units::radToArcsec(out.cal.series.a0()), 2.0549, 1e-9);
    EXPECT_EQ(out.sha256, nf::archive::Archive::sha256Hex(paperCsv()));
    // The identity's JSON is a calibration file of the fitted series.
    nf::Calibration back;
    ASSERT_EQ(nf::parseCalibration(out.identity().json.toStdString(), back), "");
    EXPECT_NEAR(back.series(1.0), out.cal.series(1.0), arcsecToRad(1e-8));

    // Without a turntable comment the file name names it; the order is the caller's.
    const QString plain = file("plain.csv");
    writeFile(plain, paperCsv().replace("# turntable: bench table 3\n", ""));
    ASSERT_EQ(nf::op::loadCalibration(plain, 2, out), QString());
    EXPECT_EQ(out.name, QStringLiteral("plain.csv"));
    EXPECT_EQ(out.fit->order, 2);
    EXPECT_GT(nf::units::radToArcsec(out.fit->rmsResidual_rad), 0.3);  // k = 3..5 left in the residual
}

TEST_F(CalibrationLoaderTest, InvalidFilesNameTheFileAndTheProblemAndChangeNothing) {
    LoadedCalibration out;
    ASSERT_EQ(nf::op::loadCalibration(kPaperJson, 5, out), QString());

    const QString badJson = file("bad.json");
    writeFile(badJson, QByteArray(readAll(kPaperJson)).replace("\"version\": 1", "\"version\": 2"));
    EXPECT_EQ(nf::op::loadCalibration(badJson, 5, out),
              QStringLiteral("calibration file \"%1\": version: 2 is not supported (this program reads version 1)")
                  .arg(badJson));
    const QString badCsv = file("bad.csv");
    writeFile(badCsv, "angle_deg,error_arcsec\n0,1\n10,1.x\n");
    EXPECT_EQ(nf::op::loadCalibration(badCsv, 5, out),
              QStringLiteral("calibration curve \"%1\": line 3, column 2 (error_arcsec): not a number (found \"1.x\")")
                  .arg(badCsv));
    const QString missing = file("missing.json");
    EXPECT_EQ(nf::op::loadCalibration(missing, 5, out),
              QStringLiteral("cannot read calibration file \"%1\": no such file").arg(missing));
    EXPECT_EQ(nf::op::loadCalibration(dir_.path(), 5, out).endsWith(QStringLiteral(": it is a directory")), true);

    EXPECT_EQ(out.name, QStringLiteral("paper prototype (eq. 12)"));
    EXPECT_EQ(out.path, kPaperJson);
    EXPECT_EQ(out.sourceKind, QStringLiteral("json"));
}

TEST_F(CalibrationLoaderTest, AFileWithoutAKnownExtensionIsSniffed) {
    const QString json = file("calibration.txt");
    writeFile(json, "  \n" + readAll(kPaperJson));
    LoadedCalibration out;
    ASSERT_EQ(nf::op::loadCalibration(json, 5, out), QString());
    EXPECT_EQ(out.sourceKind, QStringLiteral("json"));
    const QString csv = file("curve.dat");
    writeFile(csv, paperCsv());
    ASSERT_EQ(nf::op::loadCalibration(csv, 5, out), QString());
    EXPECT_EQ(out.sourceKind, QStringLiteral("csv"));
}

TEST_F(CalibrationLoaderTest, ErrorCurveSamplesTheSeries) {
    LoadedCalibration out;
    ASSERT_EQ(nf::op::loadCalibration(kPaperJson, 5, out), QString());
    const QList<QPointF> curve = nf::op::errorCurvePoints(out.cal.series, 361);
    ASSERT_EQ(curve.size(), 361);
    EXPECT_EQ(curve.front().x(), 0.0);
    EXPECT_EQ(curve.back().x(), 360.0);
    // f(0) = a0 + sum cos_k; f(90 deg) = a0 + s1 - c2 - s3 + c4 + s5 (by hand from eq. 12).
    EXPECT_NEAR(curve[0].y(), 2.0549 - 0.8042 - 1.6863 + 0.9975 + 0.0769 - 0.0006, 1e-12);
    EXPECT_NEAR(curve[90].y(), 2.0549 - 2.2607 + 1.6863 + 0.2602 + 0.0769 + 0.0693, 1e-12);
    EXPECT_TRUE(nf::op::measuredPoints(out).isEmpty());
}

TEST_F(CalibrationLoaderTest, MeasuredPointsAreWrappedDegreesAndArcsec) {
    const QString path = file("neg.csv");
    writeFile(path, "-90,1.5\n0,0\n90,-1.5\n180,0\n45,1\n135,-1\n-45,1\n-135,-1\n");
    LoadedCalibration out;
    ASSERT_EQ(nf::op::loadCalibration(path, 1, out), QString());
    const QList<QPointF> pts = nf::op::measuredPoints(out);
    ASSERT_EQ(pts.size(), 8);
    EXPECT_NEAR(pts[0].x(), 270.0, 1e-12);
    EXPECT_NEAR(pts[0].y(), 1.5, 1e-12);
    EXPECT_NEAR(pts[7].x(), 225.0, 1e-12);
}

TEST_F(CalibrationLoaderTest, HarmonicRowsGiveAmplitudePhaseAndStdErrors) {
    LoadedCalibration json;
    ASSERT_EQ(nf::op::loadCalibration(kPaperJson, 5, json), QString());
    const std::vector<nf::op::HarmonicRow> rows = nf::op::harmonicRows(json);
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0].k, 1);
    EXPECT_NEAR(rows[0].sin_arcsec, -2.2607, 1e-12);
    EXPECT_NEAR(rows[0].cos_arcsec, -0.8042, 1e-12);
    // s*sin(a) + c*cos(a) = A*sin(a + psi): A = hypot(s, c), psi = atan2(c, s).
    EXPECT_NEAR(rows[0].amplitude_arcsec, std::hypot(2.2607, 0.8042), 1e-12);
    EXPECT_NEAR(rows[0].phase_deg, nf::units::radToDeg(std::atan2(-0.8042, -2.2607)) + 360.0, 1e-9);
    EXPECT_LT(rows[0].sinSigma_arcsec, 0.0);  // a JSON file has no fit

    const QString path = file("noisy.csv");
    QByteArray text;
    for (int d = 0; d < 360; d += 10)
        text += QByteArray::number(d) + "," +
                QByteArray::number(std::sin(degToRad(d)) + ((d / 10) % 2 ? 0.1 : -0.1), 'g', 17) + "\n";
    writeFile(path, text);
    LoadedCalibration csv;
    ASSERT_EQ(nf::op::loadCalibration(path, 2, csv), QString());
    const std::vector<nf::op::HarmonicRow> fitted = nf::op::harmonicRows(csv);
    ASSERT_EQ(fitted.size(), 2u);
    // 36 equally spaced points: se = sigma_hat*sqrt(2/36); the alternating +-0.1" is orthogonal
    // to k = 0..2, so SSR = 36*0.01 and sigma_hat^2 = 0.36/(36 - 5).
    const double se = std::sqrt(0.36 / 31.0) * std::sqrt(2.0 / 36.0);
    EXPECT_NEAR(fitted[0].sinSigma_arcsec, se, 1e-9);
    EXPECT_NEAR(fitted[1].cosSigma_arcsec, se, 1e-9);
    EXPECT_NEAR(fitted[0].sin_arcsec, 1.0, 1e-9);

    // Saved as JSON, the fit's standard errors come back with the file.
    const QString saved = file("saved.json");
    writeFile(saved, csv.json.toUtf8());
    LoadedCalibration again;
    ASSERT_EQ(nf::op::loadCalibration(saved, 5, again), QString());
    EXPECT_EQ(again.sourceKind, QStringLiteral("json"));
    const std::vector<nf::op::HarmonicRow> reread = nf::op::harmonicRows(again);
    ASSERT_EQ(reread.size(), 2u);
    EXPECT_NEAR(reread[0].sinSigma_arcsec, se, 1e-9);
}

TEST_F(CalibrationLoaderTest, PredictedBiasIsTheFirstHarmonicsEq11) {
    LoadedCalibration out;
    ASSERT_EQ(nf::op::loadCalibration(kPaperJson, 5, out), QString());
    const double lat = degToRad(30.0), tilt = degToRad(30.0), rate = degToRad(10.0);
    nf::op::BiasPrediction deg, arcsec;
    ASSERT_EQ(nf::op::predictBias(out.cal.series, lat, tilt, rate, nf::op::BiasUnit::Degrees, deg, 361), QString());
    ASSERT_EQ(nf::op::predictBias(out.cal.series, lat, tilt, rate, nf::op::BiasUnit::Arcsec, arcsec, 361), QString());
    ASSERT_EQ(deg.curve.size(), 361);
    EXPECT_EQ(deg.curve.back().x(), 360.0);
    EXPECT_EQ(deg.curve.back().y(), deg.curve.front().y());

    // Independently: A = |(s1, c1)| = 2.3995", bias = asin(A tan(theta) Omega / (w_ie cos L)).
    const double amplitude = arcsecToRad(std::hypot(2.2607, 0.8042));
    const double expectedMax = std::asin(amplitude * std::tan(tilt) * rate / (nf::kEarthRate * std::cos(lat)));
    EXPECT_NEAR(deg.maxBias_rad, expectedMax, 1e-12);
    EXPECT_NEAR(nf::units::radToDeg(expectedMax), 1.06, 0.01);  // docs/calibration.md: "about 1.06 deg"
    double largest = 0.0;
    for (int i = 0; i < deg.curve.size(); ++i) {
        largest = std::max(largest, std::fabs(deg.curve[i].y()));
        EXPECT_NEAR(arcsec.curve[i].y(), 3600.0 * deg.curve[i].y(), 1e-9);
    }
    EXPECT_LE(largest, nf::units::radToDeg(expectedMax) + 1e-12);
    EXPECT_GT(largest, 0.999 * nf::units::radToDeg(expectedMax));  // 1 deg sampling of a sine

    nf::op::BiasPrediction untouched;
    EXPECT_NE(nf::op::predictBias(out.cal.series, degToRad(95.0), tilt, rate, nf::op::BiasUnit::Degrees, untouched)
                  .indexOf(QStringLiteral("latitude")),
              -1);
    EXPECT_NE(nf::op::predictBias(out.cal.series, lat, degToRad(90.0), rate, nf::op::BiasUnit::Degrees, untouched)
                  .indexOf(QStringLiteral("tilt")),
              -1);
    EXPECT_TRUE(untouched.curve.isEmpty());
}

}  // namespace
