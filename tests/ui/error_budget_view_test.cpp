// The error-budget view: its table equals errorBudget() for the same inputs, the duration
// slider moves the ARW item by the 1/sqrt(T) law and the rate slider reaches the inputs, and
// the operator's set-up becomes the inputs (compensation with the file's first-harmonic sigma).
#include "ui/error_budget_view.h"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QSlider>
#include <QTableWidget>

#include <cmath>

#include "app/presentation/budget_inputs.h"
#include "app/station/simulator_presets.h"
#include "core/calibration_file.h"
#include "core/units.h"
#include "gui_app.h"

namespace nf::ui {
namespace {

ErrorBudgetInputs sample() {
    ErrorBudgetInputs in;
    in.site.latitude_rad = units::degToRad(30.0);
    in.instrument.table_rate_rad_s = units::degToRad(10.0);
    in.gyro.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.003);
    in.gyro.bias_instability_rad_s = units::degPerHourToRadPerSec(0.002);
    in.table.periodic = op::paperTurntableError();
    in.table.encoder_noise_rad = units::arcsecToRad(0.3);
    in.table.latency_s = 1e-4;
    in.table.rate_ripple_relative = 0.001;
    in.table.level_tilt_x_rad = units::arcsecToRad(20.0);
    in.duration_s = 600.0;
    return in;
}

const BudgetItem& item(const std::vector<BudgetItem>& items, const std::string& id) {
    for (const BudgetItem& i : items)
        if (i.id == id) return i;
    ADD_FAILURE() << "no item " << id;
    return items.back();
}

double cellArcsec(QTableWidget* t, int row, int col) { return t->item(row, col)->text().toDouble(); }

TEST(ErrorBudgetView, TableEqualsErrorBudgetForTheSameInputs) {
    test::guiApp();
    const ErrorBudgetInputs in = sample();
    ErrorBudgetView v(in);
    const std::vector<BudgetItem> expected = errorBudget(in);
    ASSERT_EQ(v.items().size(), expected.size());
    ASSERT_EQ(v.table()->rowCount(), static_cast<int>(expected.size()));
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(v.items()[i].id, expected[i].id);
        EXPECT_DOUBLE_EQ(v.items()[i].sigma_rad, expected[i].sigma_rad) << expected[i].id;
        EXPECT_DOUBLE_EQ(v.items()[i].bias_rad, expected[i].bias_rad) << expected[i].id;
        // The cells show the same numbers to their 0.01" resolution, and the formula as tooltip.
        const int row = static_cast<int>(i);
        EXPECT_NEAR(cellArcsec(v.table(), row, 1), units::radToArcsec(expected[i].sigma_rad), 0.0051);
        EXPECT_NEAR(cellArcsec(v.table(), row, 2), units::radToArcsec(expected[i].bias_rad), 0.0051);
        EXPECT_EQ(v.table()->item(row, 0)->toolTip().toStdString(), expected[i].basis);
    }
    EXPECT_EQ(v.items().back().id, "total");
    EXPECT_GT(v.items().back().bias_rad, 0.0);  // the uncompensated eq. 12 error dominates
}

TEST(ErrorBudgetView, DurationSliderFollowsTheSqrtTLaw) {
    test::guiApp();
    ErrorBudgetView v(sample());
    const double arw600 = item(v.items(), "arw").sigma_rad;
    EXPECT_DOUBLE_EQ(v.duration(), 600.0);
    v.durationSlider()->setValue(v.durationSlider()->value() * 4);  // 2400 s
    EXPECT_DOUBLE_EQ(v.duration(), 2400.0);
    const double arw2400 = item(v.items(), "arw").sigma_rad;
    EXPECT_NEAR(arw2400 / arw600, 0.5, 1e-12);
    // The Cramer-Rao bound of docs/design.md §4, computed here: sqrt(2) N / (w_ie cosL cos(theta) sqrt(T)).
    const ErrorBudgetInputs in = sample();
    const double w = 7.2921150e-5 * std::cos(in.site.latitude_rad) * std::cos(in.instrument.tilt_rad);
    EXPECT_NEAR(arw2400, std::sqrt(2.0) * in.gyro.arw_rad_sqrt_s / (w * std::sqrt(2400.0)), 1e-12);
    // The total follows its items.
    EXPECT_DOUBLE_EQ(v.items().back().sigma_rad, errorBudget(v.inputs()).back().sigma_rad);
}

TEST(ErrorBudgetView, RateSliderAndReversalRecompute) {
    test::guiApp();
    ErrorBudgetView v(sample());
    const double bias10 = item(v.items(), "encoder_periodic").bias_rad;
    v.setTableRate(units::degToRad(5.0));
    EXPECT_NEAR(units::radToDeg(v.inputs().instrument.table_rate_rad_s), 5.0, 1e-12);
    // Paper eq. 11: the first-harmonic bias is proportional to the rate (small-angle regime).
    EXPECT_NEAR(item(v.items(), "encoder_periodic").bias_rad / bias10, 0.5, 0.01);
    v.reversalBox()->setChecked(true);
    EXPECT_EQ(item(v.items(), "encoder_periodic").bias_rad, 0.0);  // cancels in a reversal
}

TEST(ErrorBudgetView, OperatorSetUpBecomesTheInputs) {
    Site site;
    site.latitude_rad = units::degToRad(40.0);
    Instrument profile;
    profile.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.001);
    Calibration loaded;
    loaded.series = op::paperTurntableError();
    loaded.sigmas = {{1, units::arcsecToRad(0.03), units::arcsecToRad(0.04)}};
    const ErrorBudgetInputs in = op::budgetInputsFor(site, profile, &loaded, nullptr, 300.0, false);
    EXPECT_TRUE(in.compensated);
    EXPECT_NEAR(in.calibrationSigma1_rad, units::arcsecToRad(std::sqrt((0.03 * 0.03 + 0.04 * 0.04) / 2)), 1e-15);
    EXPECT_EQ(in.gyro.arw_rad_sqrt_s, profile.arw_rad_sqrt_s);
    EXPECT_EQ(in.duration_s, 300.0);
    const ErrorBudgetInputs none = op::budgetInputsFor(site, profile, nullptr, nullptr, 300.0, true);
    EXPECT_FALSE(none.compensated);
    EXPECT_TRUE(none.table.periodic.empty());
    EXPECT_TRUE(none.reversal);
    // The identity the archive keeps round-trips to the same calibration.
    archive::CalibrationIdentity id;
    id.json = QString::fromStdString(calibrationToJson(loaded));
    const std::optional<Calibration> back = op::calibrationOf(id);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(op::firstHarmonicSigma(*back), in.calibrationSigma1_rad, 1e-12);
    EXPECT_FALSE(op::calibrationOf(archive::CalibrationIdentity{}).has_value());
}

TEST(ErrorBudgetView, RendersToPng) {
    test::guiApp();
    ErrorBudgetView v(sample(), QStringLiteral("sample inputs"));
    v.show();
    QCoreApplication::processEvents();
    const QImage img = v.grab().toImage();
    EXPECT_FALSE(img.isNull());
    img.save(QStringLiteral("/tmp/error-budget.png"));
}

}  // namespace
}  // namespace nf::ui
