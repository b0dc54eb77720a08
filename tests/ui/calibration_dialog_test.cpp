// The calibration dialog through its loading code path: a valid JSON file, a valid CSV curve,
// an invalid file that keeps the previous calibration, the plots and the summary, the order
// spin box, OK / Cancel, and the message box of the interactive path. Offscreen.
#include "ui/calibration_dialog.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <cmath>

#include "core/constants.h"
#include "core/units.h"
#include "ui/plot/charts_time_plot.h"

namespace nf::ui {
namespace {

QApplication& app() {
    static int argc = 1;
    static char name[] = "calibration_dialog_test";
    static char* argv[] = {name, nullptr};
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication* a = new QApplication(argc, argv);
    return *a;
}

void pump() {
    for (int i = 0; i < 3; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents);
}

const QString kPaperJson = QStringLiteral(NF_TEST_DATA_DIR "/paper_eq12.json");
const double kLat = units::degToRad(30.0), kTilt = units::degToRad(30.0), kRate = units::degToRad(10.0);

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(bytes);
}

// The paper's eq. 12 sampled every 5 deg, as a curve CSV.
QByteArray paperCsv() {
    const double s[5] = {-2.2607, 0.0953, -0.2602, 0.0083, 0.0693}, c[5] = {-0.8042, -1.6863, 0.9975, 0.0769, -0.0006};
    QByteArray text = "# turntable: bench table 3\n# date: 2024-03-01\nangle_deg,error_arcsec\n";
    for (int d = 0; d < 360; d += 5) {
        double f = 2.0549;
        for (int k = 1; k <= 5; ++k)
            f += s[k - 1] * std::sin(k * units::degToRad(d)) + c[k - 1] * std::cos(k * units::degToRad(d));
        text += QByteArray::number(d) + "," + QByteArray::number(f, 'g', 17) + "\n";
    }
    return text;
}

ChartsTimePlot* charts(TimePlot* p) {
    auto* c = dynamic_cast<ChartsTimePlot*>(p);
    EXPECT_NE(c, nullptr);
    return c;
}

double maxAbsY(const QList<QPointF>& pts) {
    double m = 0.0;
    for (const QPointF& p : pts) m = std::max(m, std::fabs(p.y()));
    return m;
}

// Series of the f(alpha) plot: 0 the measured points, 1 the harmonic series.
// The paper's first harmonic at L = theta = 30 deg, 10 deg/s: asin(A tan(theta) Omega / (w_ie cos L)).
double expectedMaxBias() {
    const double a = units::arcsecToRad(std::hypot(2.2607, 0.8042));
    return std::asin(a * std::tan(kTilt) * kRate / (kEarthRate * std::cos(kLat)));
}

class CalibrationDialogTest : public ::testing::Test {
protected:
    void SetUp() override {
        app();
        ASSERT_TRUE(dir_.isValid());
        csv_ = dir_.filePath(QStringLiteral("table3.csv"));
        writeFile(csv_, paperCsv());
        badJson_ = dir_.filePath(QStringLiteral("broken.json"));
        writeFile(badJson_,
                  "{\"format\": \"northfinder-calibration\", \"version\": 1, \"units\": \"deg\", \"harmonics\": []}");
    }
    QTemporaryDir dir_;
    QString csv_, badJson_;
};

TEST_F(CalibrationDialogTest, ValidJsonShowsCurveBiasAndSummary) {
    CalibrationDialog dialog(kLat, kTilt, kRate);
    dialog.setMessageBoxesEnabled(false);
    dialog.show();
    pump();
    EXPECT_FALSE(dialog.okButton()->isEnabled());
    EXPECT_EQ(dialog.candidate(), nullptr);

    ASSERT_TRUE(dialog.loadFile(kPaperJson));
    pump();
    ASSERT_NE(dialog.candidate(), nullptr);
    EXPECT_EQ(dialog.candidate()->sourceKind, QStringLiteral("json"));
    EXPECT_TRUE(dialog.okButton()->isEnabled());
    EXPECT_EQ(dialog.errorText(), QString());

    // Fig. 3: f(alpha) over a whole turn, f(0) = a0 + sum cos_k by hand; no measured points.
    const QList<QPointF> curve = charts(dialog.curvePlot())->points(1);
    ASSERT_EQ(curve.size(), 361);
    EXPECT_NEAR(curve.front().y(), 2.0549 - 0.8042 - 1.6863 + 0.9975 + 0.0769 - 0.0006, 1e-9);
    EXPECT_TRUE(charts(dialog.curvePlot())->points(0).isEmpty());
    // Fig. 2 in degrees (about 1.06 deg), its peak the first harmonic's eq. 11 value.
    const QList<QPointF> bias = charts(dialog.biasPlot())->points(0);
    ASSERT_EQ(bias.size(), 361);
    EXPECT_NEAR(maxAbsY(bias), units::radToDeg(expectedMaxBias()), 2e-4 * units::radToDeg(expectedMaxBias()));

    const QString summary = dialog.findChild<QLabel*>(QStringLiteral("calibrationSummary"))->text();
    EXPECT_TRUE(summary.contains(QStringLiteral("paper prototype (eq. 12)"))) << summary.toStdString();
    EXPECT_TRUE(summary.contains(QStringLiteral("2016-01-01"))) << summary.toStdString();
    EXPECT_TRUE(
        summary.contains(QString::fromStdString(units::formatAngle(expectedMaxBias(), units::AngleUnit::Degrees, 3))))
        << summary.toStdString();
    auto* table = dialog.findChild<QTableWidget*>(QStringLiteral("harmonicsTable"));
    ASSERT_EQ(table->rowCount(), 5);
    EXPECT_EQ(table->item(0, 1)->text(), QStringLiteral("-2.2607"));
    EXPECT_EQ(table->item(1, 2)->text(), QStringLiteral("-1.6863"));

    dialog.okButton()->click();
    ASSERT_NE(dialog.accepted(), nullptr);
    EXPECT_EQ(dialog.accepted()->path, kPaperJson);

    const QString png = QString::fromStdString(testing::TempDir()) + QStringLiteral("nf_calibration_dialog_json.png");
    dialog.show();
    pump();
    EXPECT_TRUE(dialog.grab().save(png));
}

TEST_F(CalibrationDialogTest, ValidCsvIsFittedAndShowsItsPoints) {
    CalibrationDialog dialog(kLat, kTilt, kRate);
    dialog.setMessageBoxesEnabled(false);
    dialog.show();
    pump();
    ASSERT_TRUE(dialog.loadFile(csv_));
    pump();
    const nf::op::LoadedCalibration* c = dialog.candidate();
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->sourceKind, QStringLiteral("csv"));
    ASSERT_TRUE(c->fit.has_value());
    EXPECT_EQ(c->fit->order, 5);
    const QList<QPointF> measured = charts(dialog.curvePlot())->points(0);
    ASSERT_EQ(measured.size(), 72);  // every measured point, by angle
    EXPECT_EQ(measured[1].x(), 5.0);
    EXPECT_NEAR(measured[1].y(), paperCsv().split('\n')[4].split(',')[1].toDouble(), 1e-12);
    EXPECT_EQ(charts(dialog.curvePlot())->points(1).size(), 361);
    EXPECT_EQ(charts(dialog.biasPlot())->points(0).size(), 361);
    auto* table = dialog.findChild<QTableWidget*>(QStringLiteral("harmonicsTable"));
    ASSERT_EQ(table->rowCount(), 5);
    EXPECT_TRUE(table->item(0, 1)->text().startsWith(QStringLiteral("-2.2607 \u00b1 ")))
        << table->item(0, 1)->text().toStdString();
    const QString summary = dialog.findChild<QLabel*>(QStringLiteral("calibrationSummary"))->text();
    EXPECT_TRUE(summary.contains(QStringLiteral("bench table 3")));
    EXPECT_TRUE(summary.contains(QStringLiteral("72")));

    // Another order re-fits the same file.
    dialog.orderSpin()->setValue(2);
    pump();
    ASSERT_TRUE(dialog.candidate()->fit.has_value());
    EXPECT_EQ(dialog.candidate()->fit->order, 2);
    EXPECT_EQ(table->rowCount(), 2);
    // An order the points cannot carry is refused: the order-2 fit stays, and so does the spin box.
    dialog.orderSpin()->setValue(40);
    pump();
    EXPECT_EQ(dialog.candidate()->fit->order, 2);
    EXPECT_EQ(dialog.orderSpin()->value(), 2);
    EXPECT_TRUE(dialog.errorText().contains(QStringLiteral("too few points: order 40 has 81 coefficients")))
        << dialog.errorText().toStdString();
    EXPECT_TRUE(dialog.okButton()->isEnabled());

    dialog.orderSpin()->setValue(5);
    pump();
    EXPECT_EQ(dialog.errorText(), QString());
    const QString png = QString::fromStdString(testing::TempDir()) + QStringLiteral("nf_calibration_dialog_csv.png");
    EXPECT_TRUE(dialog.grab().save(png));
}

TEST_F(CalibrationDialogTest, InvalidFileKeepsThePreviousCalibration) {
    CalibrationDialog dialog(kLat, kTilt, kRate);
    dialog.setMessageBoxesEnabled(false);
    dialog.show();
    pump();
    // Nothing loaded yet: a bad file leaves OK disabled.
    EXPECT_FALSE(dialog.loadFile(badJson_));
    EXPECT_EQ(dialog.candidate(), nullptr);
    EXPECT_FALSE(dialog.okButton()->isEnabled());
    EXPECT_TRUE(dialog.errorText().contains(QStringLiteral("No calibration is loaded")));

    ASSERT_TRUE(dialog.loadFile(csv_));
    pump();
    const QList<QPointF> pointsBefore = charts(dialog.curvePlot())->points(0);
    EXPECT_FALSE(dialog.loadFile(badJson_));
    pump();
    const QString error = dialog.errorText();
    EXPECT_TRUE(error.contains(QStringLiteral("calibration file \"%1\": units: expected \"arcsec\"").arg(badJson_)))
        << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("bench table 3"))) << error.toStdString();  // what stays loaded
    ASSERT_NE(dialog.candidate(), nullptr);
    EXPECT_EQ(dialog.candidate()->path, csv_);
    EXPECT_TRUE(dialog.okButton()->isEnabled());
    EXPECT_EQ(charts(dialog.curvePlot())->points(0), pointsBefore);
    EXPECT_EQ(charts(dialog.biasPlot())->points(0).size(), 361);

    const QString missing = dir_.filePath(QStringLiteral("gone.csv"));
    EXPECT_FALSE(dialog.loadFile(missing));
    EXPECT_TRUE(dialog.errorText().contains(QStringLiteral("no such file")));
    EXPECT_EQ(dialog.candidate()->path, csv_);
    const QString png = QString::fromStdString(testing::TempDir()) + QStringLiteral("nf_calibration_dialog_error.png");
    EXPECT_TRUE(dialog.grab().save(png));

    dialog.reject();
    EXPECT_EQ(dialog.accepted(), nullptr);
}

TEST_F(CalibrationDialogTest, PreviouslyLoadedCalibrationIsShownAndKept) {
    nf::op::LoadedCalibration current;
    ASSERT_EQ(nf::op::loadCalibration(kPaperJson, 5, current), QString());
    CalibrationDialog dialog(kLat, kTilt, kRate);
    dialog.setMessageBoxesEnabled(false);
    dialog.setCurrent(current);
    EXPECT_TRUE(dialog.okButton()->isEnabled());
    EXPECT_FALSE(dialog.loadFile(badJson_));
    ASSERT_NE(dialog.candidate(), nullptr);
    EXPECT_EQ(dialog.candidate()->sha256, current.sha256);
    dialog.accept();
    ASSERT_NE(dialog.accepted(), nullptr);
    EXPECT_EQ(dialog.accepted()->sha256, current.sha256);
}

TEST_F(CalibrationDialogTest, SmallBiasIsPlottedInArcsec) {
    // 0.01" of first harmonic: 4.4" of bias, plotted in arcsec.
    const QString path = dir_.filePath(QStringLiteral("small.csv"));
    QByteArray text;
    for (int d = 0; d < 360; d += 10)
        text += QByteArray::number(d) + "," + QByteArray::number(0.01 * std::sin(units::degToRad(d)), 'g', 17) + "\n";
    writeFile(path, text);
    CalibrationDialog dialog(kLat, kTilt, kRate);
    dialog.setMessageBoxesEnabled(false);
    ASSERT_TRUE(dialog.loadFile(path));
    const double expected = units::radToArcsec(
        std::asin(units::arcsecToRad(0.01) * std::tan(kTilt) * kRate / (kEarthRate * std::cos(kLat))));
    EXPECT_NEAR(maxAbsY(charts(dialog.biasPlot())->points(0)), expected, 1e-3 * expected);
}

TEST_F(CalibrationDialogTest, InteractiveFailureShowsAMessageBox) {
    CalibrationDialog dialog(kLat, kTilt, kRate);  // message boxes on, as in the application
    QString shown;
    QTimer closer;
    closer.setInterval(10);
    QObject::connect(&closer, &QTimer::timeout, [&] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            shown = box->text();
            box->accept();
        }
    });
    closer.start();
    EXPECT_FALSE(dialog.loadFile(badJson_));
    closer.stop();
    EXPECT_TRUE(shown.contains(QStringLiteral("units: expected \"arcsec\""))) << shown.toStdString();
}

}  // namespace
}  // namespace nf::ui
