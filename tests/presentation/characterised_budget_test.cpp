// A stored gyro characterisation reaches the planner and the error budget: its ARW replaces
// the typed one (the upper bound when the recording did not resolve it), and its bias
// instability and rate random walk no longer count as zero. The budget's items are checked
// against the closed forms written out here: Cramer-Rao with N for the ARW, with K/Omega for
// the rate random walk, and with the flicker noise's density at the table frequency,
// B^2/Omega (IEEE Std 952: PSD B^2/(2 pi f)), for the bias instability.
#include <gtest/gtest.h>

#include <cmath>

#include "app/presentation/budget_inputs.h"
#include "app/presentation/planning.h"
#include "core/analysis.h"
#include "core/error_budget.h"
#include "core/units.h"

namespace nf::op {
namespace {

const BudgetItem& item(const std::vector<BudgetItem>& items, const std::string& id) {
    for (const BudgetItem& i : items)
        if (i.id == id) return i;
    ADD_FAILURE() << "no item " << id;
    return items.back();
}

AllanFit characterised() {
    AllanFit f;
    f.arw = {units::degPerSqrtHourToRadPerSqrtSec(0.0011), units::degPerSqrtHourToRadPerSqrtSec(0.001),
             units::degPerSqrtHourToRadPerSqrtSec(0.0012), true};
    f.biasInstability = {units::degPerHourToRadPerSec(0.004), units::degPerHourToRadPerSec(0.003),
                         units::degPerHourToRadPerSec(0.005), true};
    f.rateRandomWalk = {units::degPerHourToRadPerSec(1e-4), 0.0, units::degPerHourToRadPerSec(3e-4), true};
    return f;
}

Instrument typedProfile() {
    Instrument in;
    in.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(0.003);
    return in;
}

TEST(CharacterisedProfile, MeasuredArwReplacesTheTypedOne) {
    const AllanFit f = characterised();
    EXPECT_DOUBLE_EQ(characterisedProfile(typedProfile(), &f).arw_rad_sqrt_s, f.arw.value);
    EXPECT_DOUBLE_EQ(characterisedProfile(typedProfile(), nullptr).arw_rad_sqrt_s, typedProfile().arw_rad_sqrt_s);
    AllanFit hidden = f;
    hidden.arw = {0.0, 0.0, units::degPerSqrtHourToRadPerSqrtSec(0.0004), false};
    EXPECT_DOUBLE_EQ(characterisedProfile(typedProfile(), &hidden).arw_rad_sqrt_s, hidden.arw.high);
    // The planner's expected sigma follows: Cramer-Rao with the measured N.
    const double lat = units::degToRad(30.0);
    const Instrument in = characterisedProfile(typedProfile(), &f);
    EXPECT_DOUBLE_EQ(expectedSigma(in, lat, 600.0), cramerRaoSigma(f.arw.value, lat, in.tilt_rad, 600.0));
    EXPECT_LT(expectedSigma(in, lat, 600.0), expectedSigma(typedProfile(), lat, 600.0));
}

TEST(CharacterisedBudget, FlickerBiasHasItsDensityAtTheTableFrequency) {
    const AllanFit f = characterised();
    const double omega = units::degToRad(10.0);
    const GyroErrors g = gyroErrorsOf(f, omega);
    const double B = f.biasInstability.value;
    const double flicker = B * B / (2 * M_PI * (omega / (2 * M_PI)));  // PSD B^2/(2 pi f) at f = Omega/(2 pi)
    const double tc = g.bias_correlation_s, s = g.bias_instability_rad_s;
    EXPECT_NEAR(2 * s * s * tc / (1 + omega * omega * tc * tc), flicker, 1e-12 * flicker);
}

TEST(CharacterisedBudget, StoredFiguresReplaceTheZeros) {
    Site site;
    site.latitude_rad = units::degToRad(30.0);
    const Instrument profile = typedProfile();
    const double T = 600.0, omega = profile.table_rate_rad_s, theta = profile.tilt_rad;
    const AllanFit f = characterised();

    const std::vector<BudgetItem> before = errorBudget(budgetInputsFor(site, profile, nullptr, nullptr, T, false));
    EXPECT_EQ(item(before, "bias_instability").sigma_rad, 0.0);
    EXPECT_EQ(item(before, "rate_random_walk").sigma_rad, 0.0);
    EXPECT_NEAR(item(before, "arw").sigma_rad, cramerRaoSigma(profile.arw_rad_sqrt_s, site.latitude_rad, theta, T),
                1e-15);

    const std::vector<BudgetItem> after = errorBudget(budgetInputsFor(site, profile, nullptr, nullptr, T, false, &f));
    const double lat = site.latitude_rad;
    EXPECT_NEAR(item(after, "arw").sigma_rad, cramerRaoSigma(f.arw.value, lat, theta, T), 1e-15);
    const double bi = cramerRaoSigma(f.biasInstability.value / std::sqrt(omega), lat, theta, T);
    EXPECT_NEAR(item(after, "bias_instability").sigma_rad, bi, 1e-9 * bi);
    const double rrw = cramerRaoSigma(f.rateRandomWalk.value / omega, lat, theta, T);
    EXPECT_NEAR(item(after, "rate_random_walk").sigma_rad, rrw, 1e-9 * rrw);
    EXPECT_GT(item(after, "bias_instability").sigma_rad, 0.0);
}

}  // namespace
}  // namespace nf::op
