// The chain of azimuths, its reductions and the circular statistics against hand-worked values.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>

#include "core/units.h"
#include "survey/azimuth_chain.h"
#include "survey/circular.h"
#include "survey/project_units.h"
#include "survey_sample_job.h"

namespace nf::survey {
namespace {

using test::deg;
using test::sec;
constexpr double kTight = 1e-12;  // rad: what double arithmetic on a few angles keeps

TEST(AzimuthChain, HandWorkedEastOfTheCentralMeridian) {
    // T = 100°, Δ = +30″, β = 45°, γ = +0.5° (grid north east of true north):
    // A = 100°00'30", A_t = 145°00'30", α_t = A_t − γ = 144°30'30" = 144.508333...°.
    const LineCorrections c{deg(0.5), 0.0, 0.0};
    EXPECT_NEAR(trueAzimuth(deg(100.0), sec(30.0)), deg(100.0) + sec(30.0), kTight);
    EXPECT_NEAR(targetTrueAzimuth(deg(100.0) + sec(30.0), deg(45.0)), deg(145.0) + sec(30.0), kTight);
    EXPECT_NEAR(gridAzimuth(deg(100.0), sec(30.0), deg(45.0), c), deg(144.5) + sec(30.0), kTight);
    // The documented sign: east of the central meridian in the north, grid is smaller than true.
    EXPECT_LT(gridAzimuth(deg(100.0), sec(30.0), deg(45.0), c), targetTrueAzimuth(deg(100.0) + sec(30.0), deg(45.0)));
}

TEST(AzimuthChain, HandWorkedAcrossNorth) {
    // T = 350°, Δ = −20″, β = 15°: A_t = 364°59'40" → 4°59'40"; γ = −1.25° (west of the CM):
    // α_t = 4°59'40" + 1°15' = 6°14'40".
    const LineCorrections c{deg(-1.25), 0.0, 0.0};
    EXPECT_NEAR(targetTrueAzimuth(trueAzimuth(deg(350.0), sec(-20.0)), deg(15.0)), deg(5.0) - sec(20.0), kTight);
    EXPECT_NEAR(gridAzimuth(deg(350.0), sec(-20.0), deg(15.0), c), deg(6.25) - sec(20.0), kTight);
    // A result just below north stays below 2π, not negative: T = 0°, Δ = −1″, β = 0, γ = 0.
    const double a = gridAzimuth(0.0, sec(-1.0), 0.0, {});
    EXPECT_GE(a, 0.0);
    EXPECT_LT(a, kTwoPi);
    EXPECT_NEAR(a, kTwoPi - sec(1.0), kTight);
}

TEST(AzimuthChain, LaplaceAndArcToChordAreAdded) {
    // α_t = A_t + L − γ + δ: A_t = 145°, L = +10″, γ = 0.5°, δ = −2″ → 144°30'08".
    const LineCorrections c{deg(0.5), sec(10.0), sec(-2.0)};
    EXPECT_NEAR(gridFromTrue(deg(145.0), c), deg(144.5) + sec(8.0), kTight);
}

TEST(AzimuthChain, BackAzimuth) {
    EXPECT_NEAR(backAzimuth(deg(144.5) + sec(30.0)), deg(324.5) + sec(30.0), kTight);
    EXPECT_NEAR(backAzimuth(deg(200.0)), deg(20.0), kTight);
    EXPECT_NEAR(backAzimuth(0.0), kPi, kTight);
}

TEST(AzimuthChain, InstrumentConstantHandWorked) {
    // Δ = (α₀ + γ₀) − T₀ − β₀ = (60° + 0.4°) − 20° − 40.3° = 0.1° = 360″.
    EXPECT_NEAR(instrumentConstant(deg(60.0), deg(20.0), deg(40.3), {deg(0.4), 0.0, 0.0}), sec(360.0), kTight);
    // Across north: (1° + 0.2°) − 300° − 61.19° = −359.99° ≡ +0.01° = +36″.
    EXPECT_NEAR(instrumentConstant(deg(1.0), deg(300.0), deg(61.19), {deg(0.2), 0.0, 0.0}), sec(36.0), 1e-10);
    // With L = +10″ and δ = −2″: Δ = α₀ − L + γ₀ − δ − T₀ − β₀ = 360″ − 10″ + 2″ = 352″.
    EXPECT_NEAR(instrumentConstant(deg(60.0), deg(20.0), deg(40.3), {deg(0.4), sec(10.0), sec(-2.0)}), sec(352.0),
                1e-10);
    // The constant closes the chain: the known edge's grid azimuth comes back.
    const LineCorrections c{deg(0.4), sec(10.0), sec(-2.0)};
    const double delta = instrumentConstant(deg(60.0), deg(20.0), deg(40.3), c);
    EXPECT_NEAR(gridAzimuth(deg(20.0), delta, deg(40.3), c), deg(60.0), 1e-10);
}

TEST(AzimuthChain, SigmaOfTheGridAzimuth) {
    // 3″, 4″ and 12″ independent: √(9 + 16 + 144) = 13″.
    EXPECT_NEAR(gridAzimuthSigma(sec(3.0), sec(4.0), sec(12.0)), sec(13.0), kTight);
}

TEST(Circular, MeanAcrossNorth) {
    const std::array<double, 2> a = {deg(359.0), deg(1.0)};
    EXPECT_NEAR(units::wrapPi(circularMean(a)), 0.0, kTight);
    const std::array<double, 3> b = {deg(350.0), deg(10.0), 0.0};
    EXPECT_NEAR(units::wrapPi(circularMean(b)), 0.0, kTight);
    const std::array<double, 2> c = {deg(10.0), deg(20.0)};
    EXPECT_NEAR(circularMean(c), deg(15.0), kTight);
    EXPECT_TRUE(std::isnan(circularMean(std::span<const double>())));
    const std::array<double, 2> opposite = {0.0, kPi};
    EXPECT_TRUE(std::isnan(circularMean(opposite)));
}

TEST(Circular, SpreadAndStdAcrossNorth) {
    // 359°59'59" and 0°00'01" lie 2″ apart (not 359°59'58"); deviations ±1″, s = √((1 + 1)/1) = √2″.
    const std::array<double, 2> a = {kTwoPi - sec(1.0), sec(1.0)};
    EXPECT_NEAR(circularSpread(a), sec(2.0), 1e-11);
    EXPECT_NEAR(circularSampleStd(a), sec(std::sqrt(2.0)), 1e-11);
    const std::array<double, 3> b = {deg(10.0) + sec(4.0), deg(10.0), deg(10.0) - sec(4.0)};  // s = 4″
    EXPECT_NEAR(circularSampleStd(b), sec(4.0), 1e-11);
    EXPECT_NEAR(circularSpread(b), sec(8.0), 1e-11);
    const std::array<double, 1> one = {1.0};
    EXPECT_EQ(circularSpread(one), 0.0);
    EXPECT_TRUE(std::isnan(circularSampleStd(one)));
}

TEST(ProjectUnits, FormatsEveryUnit) {
    // 90° = 100 gon = 1600 NATO mil = 1500 mil of the 6000 circle.
    EXPECT_EQ(formatProjectAngle(deg(90.0), ProjectUnit::Gon), "100.00000 gon");
    EXPECT_EQ(formatProjectAngle(deg(90.0), ProjectUnit::Mil6400), "1600.000 mil");
    EXPECT_EQ(formatProjectAngle(deg(90.0), ProjectUnit::Mil6000), "1500.000 mil6000");
    EXPECT_EQ(formatProjectAngle(deg(144.5) + sec(30.0), ProjectUnit::Dms), "144\u00b030'30.00\"");
    EXPECT_EQ(formatProjectAngle(deg(12.5), ProjectUnit::Degrees), "12.500000\u00b0");
    for (ProjectUnit u :
         {ProjectUnit::Dms, ProjectUnit::Degrees, ProjectUnit::Gon, ProjectUnit::Mil6400, ProjectUnit::Mil6000})
        EXPECT_EQ(parseProjectUnit(projectUnitName(u)), u);
    EXPECT_FALSE(parseProjectUnit("grad"));
}

TEST(ProjectUnits, EachIsTheSameCircleAsItsCoreUnit) {
    // A quarter circle in each project unit's core unit: 90° = 100 gon = 1600 mil = 1500 mil6000.
    const std::pair<ProjectUnit, const char*> quarter[] = {{ProjectUnit::Dms, "90"},
                                                           {ProjectUnit::Degrees, "90"},
                                                           {ProjectUnit::Gon, "100"},
                                                           {ProjectUnit::Mil6400, "1600"},
                                                           {ProjectUnit::Mil6000, "1500"}};
    for (const auto& [u, text] : quarter) {
        const units::ParseResult r = units::parseAngle(text, angleUnitOf(u));
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_NEAR(r.value, deg(90.0), 1e-12) << projectUnitName(u);
    }
}

}  // namespace
}  // namespace nf::survey
