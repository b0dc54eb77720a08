#include "core/units.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using nf::kPi;
using nf::kTwoPi;
using namespace nf::units;

constexpr double kDeg = kPi / 180.0;

const std::vector<AngleUnit> kAllUnits = {AngleUnit::Degrees, AngleUnit::Dms,     AngleUnit::Mil,    AngleUnit::Gon,
                                          AngleUnit::Arcsec,  AngleUnit::Radians, AngleUnit::Mil6000};

// ---- conversions -----------------------------------------------------------------------

TEST(UnitsConversion, DegreesAndArcseconds) {
    EXPECT_DOUBLE_EQ(degToRad(180.0), kPi);
    EXPECT_DOUBLE_EQ(radToDeg(kPi / 2), 90.0);
    EXPECT_DOUBLE_EQ(arcsecToRad(3600.0), kDeg);
    EXPECT_DOUBLE_EQ(radToArcsec(kDeg), 3600.0);
    EXPECT_NEAR(arcsecToRad(1.0), 4.84813681109536e-6, 1e-18);
}

TEST(UnitsConversion, NatoMilIs6400PerTurn) {
    EXPECT_DOUBLE_EQ(radToDeg(milToRad(1.0)), 360.0 / 6400.0);
    EXPECT_DOUBLE_EQ(milToRad(6400.0), kTwoPi);
    EXPECT_DOUBLE_EQ(radToMil(kPi), 3200.0);
    EXPECT_DOUBLE_EQ(radToMil(milToRad(1234.5)), 1234.5);
}

// The 6000 circle: 1000 mil6000 = 60°, so 1 mil6000 = 0.06° = 216".
TEST(UnitsConversion, Mil6000Is6000PerTurn) {
    EXPECT_DOUBLE_EQ(mil6000ToRad(6000.0), kTwoPi);
    EXPECT_DOUBLE_EQ(mil6000ToRad(1500.0), kPi / 2);
    EXPECT_DOUBLE_EQ(radToDeg(mil6000ToRad(1000.0)), 60.0);
    EXPECT_NEAR(radToArcsec(mil6000ToRad(1.0)), 216.0, 1e-9);
    EXPECT_DOUBLE_EQ(radToMil6000(kPi), 3000.0);
    EXPECT_DOUBLE_EQ(radToMil6000(mil6000ToRad(1234.5)), 1234.5);
    // Not NATO's mil: the same angle is 16/15 as many NATO mils.
    EXPECT_DOUBLE_EQ(radToMil(mil6000ToRad(1500.0)), 1600.0);
}

TEST(UnitsConversion, GonIs400PerTurn) {
    EXPECT_DOUBLE_EQ(gonToRad(400.0), kTwoPi);
    EXPECT_DOUBLE_EQ(gonToRad(100.0), kPi / 2);
    EXPECT_DOUBLE_EQ(radToGon(kPi), 200.0);
}

TEST(UnitsConversion, Rates) {
    EXPECT_DOUBLE_EQ(degPerHourToRadPerSec(15.041067), 15.041067 * kDeg / 3600.0);
    EXPECT_NEAR(radPerSecToDegPerHour(nf::kEarthRate), 15.041, 1e-3);
    EXPECT_DOUBLE_EQ(radPerSecToDegPerHour(degPerHourToRadPerSec(0.01)), 0.01);
    EXPECT_DOUBLE_EQ(degPerSecToRadPerSec(10.0), 10.0 * kDeg);
}

TEST(UnitsConversion, AngleRandomWalk) {
    // 1 deg/sqrt(h) = (pi/180) rad / sqrt(3600 s) = (pi/180)/60 rad/sqrt(s)
    EXPECT_DOUBLE_EQ(degPerSqrtHourToRadPerSqrtSec(1.0), (kPi / 180.0) / 60.0);
    EXPECT_DOUBLE_EQ(degPerSqrtHourToRadPerSqrtSec(1.0), kDeg / std::sqrt(3600.0));
    EXPECT_DOUBLE_EQ(radPerSqrtSecToDegPerSqrtHour(degPerSqrtHourToRadPerSqrtSec(0.003)), 0.003);
    EXPECT_DOUBLE_EQ(degPerHourSqrtHourToSi(1.0), kDeg / 3600.0 / 60.0);
}

// ---- wrapping ---------------------------------------------------------------------------

TEST(UnitsWrap, TwoPiBasic) {
    EXPECT_DOUBLE_EQ(wrapTwoPi(0.0), 0.0);
    EXPECT_DOUBLE_EQ(wrapTwoPi(kTwoPi), 0.0);
    EXPECT_DOUBLE_EQ(wrapTwoPi(-kPi / 2), 1.5 * kPi);
    EXPECT_NEAR(wrapTwoPi(5 * kTwoPi + 1.0), 1.0, 1e-12);
    EXPECT_NEAR(wrapTwoPi(-7 * kTwoPi + 1.0), 1.0, 1e-12);
}

TEST(UnitsWrap, TwoPiNeverReturnsTwoPi) {
    for (double x : {-1e-300, -1e-20, -1e-17, -4e-16, -0.0, -kTwoPi, -2 * kTwoPi, std::nextafter(kTwoPi, 0.0),
                     std::nextafter(-kTwoPi, 0.0), std::nextafter(kTwoPi, 10.0)}) {
        double r = wrapTwoPi(x);
        EXPECT_GE(r, 0.0) << x;
        EXPECT_LT(r, kTwoPi) << x;
    }
}

TEST(UnitsWrap, HugeAndRandomInputsStayInRange) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> exponent(-20.0, 300.0);
    for (int i = 0; i < 20000; ++i) {
        double mag = std::pow(10.0, exponent(rng));
        double x = (i % 2 ? -1.0 : 1.0) * mag;
        double r2 = wrapTwoPi(x);
        ASSERT_GE(r2, 0.0) << x;
        ASSERT_LT(r2, kTwoPi) << x;
        double r1 = wrapPi(x);
        ASSERT_GT(r1, -kPi) << x;
        ASSERT_LE(r1, kPi) << x;
    }
}

TEST(UnitsWrap, PiHalfOpenInterval) {
    EXPECT_DOUBLE_EQ(wrapPi(kPi), kPi);
    EXPECT_DOUBLE_EQ(wrapPi(-kPi), kPi);
    EXPECT_NEAR(wrapPi(1.5 * kPi), -0.5 * kPi, 1e-15);
    EXPECT_NEAR(wrapPi(-1.5 * kPi), 0.5 * kPi, 1e-15);
    EXPECT_DOUBLE_EQ(wrapPi(0.25), 0.25);
    EXPECT_DOUBLE_EQ(wrapPi(-0.25), -0.25);
    EXPECT_GT(wrapPi(std::nextafter(-kPi, 0.0)), -kPi);
}

TEST(UnitsWrap, ResidueMatchesForModerateInputs) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> angle(-1000.0, 1000.0);
    for (int i = 0; i < 1000; ++i) {
        double x = angle(rng);
        double r = wrapTwoPi(x);
        double turns = (x - r) / kTwoPi;
        EXPECT_NEAR(turns, std::round(turns), 1e-9) << x;
        EXPECT_NEAR(std::cos(r), std::cos(x), 1e-9);
        EXPECT_NEAR(std::sin(wrapPi(x)), std::sin(x), 1e-9);
    }
}

// ---- unit names -------------------------------------------------------------------------

TEST(UnitsNames, CanonicalNamesRoundTrip) {
    for (AngleUnit u : kAllUnits) {
        auto parsed = parseAngleUnit(angleUnitName(u));
        ASSERT_TRUE(parsed.has_value()) << angleUnitName(u);
        EXPECT_EQ(*parsed, u);
    }
}

TEST(UnitsNames, AliasesAndCase) {
    struct Case {
        const char* text;
        AngleUnit unit;
    };
    const Case cases[] = {
        {"deg", AngleUnit::Degrees},     {"DEG", AngleUnit::Degrees},      {"Degrees", AngleUnit::Degrees},
        {"degree", AngleUnit::Degrees},  {"\xC2\xB0", AngleUnit::Degrees}, {"DMS", AngleUnit::Dms},
        {"mil", AngleUnit::Mil},         {"Mils", AngleUnit::Mil},         {"gon", AngleUnit::Gon},
        {"GRAD", AngleUnit::Gon},        {"gradians", AngleUnit::Gon},     {"arcsec", AngleUnit::Arcsec},
        {"AS", AngleUnit::Arcsec},       {"\"", AngleUnit::Arcsec},        {"ArcSeconds", AngleUnit::Arcsec},
        {"rad", AngleUnit::Radians},     {"Radians", AngleUnit::Radians},  {"  rad ", AngleUnit::Radians},
        {"mil6000", AngleUnit::Mil6000}, {"MILS6000", AngleUnit::Mil6000}, {"mil (6000)", AngleUnit::Mil6000},
    };
    for (const Case& c : cases) {
        auto parsed = parseAngleUnit(c.text);
        ASSERT_TRUE(parsed.has_value()) << c.text;
        EXPECT_EQ(*parsed, c.unit) << c.text;
    }
}

TEST(UnitsNames, UnknownRefused) {
    for (const char* text : {"", "  ", "degx", "minute", "mrad", "radd", "'", "d e g", "turns"})
        EXPECT_FALSE(parseAngleUnit(text).has_value()) << text;
}

// ---- parsing ------------------------------------------------------------------------------

void expectParses(const std::string& text, double expectedDeg) {
    ParseResult r = parseAngle(text);
    ASSERT_TRUE(r.ok()) << text << " -> " << r.error;
    EXPECT_NEAR(r.value, expectedDeg * kDeg, 1e-13) << text;
}

TEST(UnitsParse, DecimalDegrees) {
    expectParses("30.5", 30.5);
    expectParses("-12.25", -12.25);
    expectParses("+12.25", 12.25);
    expectParses("30.5\xC2\xB0", 30.5);
    expectParses("30.5deg", 30.5);
    expectParses("30.5 DEG", 30.5);
    expectParses("30.5 degrees", 30.5);
    expectParses("30 degrees 30'", 30.5);
    expectParses("30.5d", 30.5);
    expectParses(".5", 0.5);
    expectParses("0", 0.0);
    expectParses("226.540000\xC2\xB0", 226.54);
    expectParses("  \t30.5 \n", 30.5);
    expectParses("1000", 1000.0);
}

TEST(UnitsParse, DegreesMinutesSeconds) {
    const double v = 30.0 + 30.0 / 60.0 + 15.2 / 3600.0;
    expectParses(
        "30\xC2\xB0"
        "30'15.2\"",
        v);
    expectParses("30 30 15.2", v);
    expectParses("30:30:15.2", v);
    expectParses("-30d30m15.2s", -v);
    expectParses("30\xC2\xB0 30' 15.2\"", v);
    expectParses(
        "30\xC2\xBA"
        "30'15.2\"",
        v);  // ordinal sign for degree
    expectParses(
        "30\xC2\xB0"
        "30\xE2\x80\xB2"
        "15.2\xE2\x80\xB3",
        v);  // prime / double prime
    expectParses(
        "30\xC2\xB0"
        "30'15.2''",
        v);  // two apostrophes
    expectParses("30 deg 30 m 15.2 s", v);
    expectParses(
        "30\xC2\xB0"
        "30'",
        30.5);
    expectParses("30 30", 30.5);
    expectParses("30:30", 30.5);
    expectParses(
        "30\xC2\xB0"
        "30.5'",
        30.0 + 30.5 / 60.0);
    expectParses(
        "-0\xC2\xB0"
        "30'",
        -0.5);  // the sign belongs to the whole angle
    expectParses("0 0 59.999", 59.999 / 3600.0);
    expectParses(
        "226\xC2\xB0"
        "32'24.00\"",
        226.54);
}

TEST(UnitsParse, Hemispheres) {
    expectParses("30.5N", 30.5);
    expectParses("30.5S", -30.5);
    expectParses(
        "30\xC2\xB0"
        "30'S",
        -30.5);
    expectParses("120E", 120.0);
    expectParses("120W", -120.0);
    expectParses("120 W", -120.0);
    expectParses("N 30 15 0", 30.25);
    expectParses(
        "S30\xC2\xB0"
        "15'",
        -30.25);
    expectParses(
        "30\xC2\xB0"
        "15'00.0\"N",
        30.25);
    expectParses("30d15m0sS", -30.25);  // seconds marker, then South
}

void expectRefused(const std::string& text, const std::string& why) {
    ParseResult r = parseAngle(text);
    ASSERT_FALSE(r.ok()) << text << " parsed as " << r.value;
    EXPECT_NE(r.error.find(why), std::string::npos) << text << " -> " << r.error;
    EXPECT_EQ(r.error.find('\n'), std::string::npos) << r.error;
    EXPECT_EQ(r.error.rfind("angle \"", 0), 0u) << r.error;  // quotes the text
}

TEST(UnitsParse, RefusesBadText) {
    expectRefused("", "empty");
    expectRefused("   ", "empty");
    expectRefused("abc", "expected a number");
    expectRefused("deg", "expected a number");
    expectRefused("-", "missing the number");
    expectRefused("30.5x", "unknown hemisphere 'x'");
    expectRefused("30.5Q", "unknown hemisphere 'Q'");
    expectRefused("30.5 foo", "unexpected text");
    expectRefused("30.5.2", "unexpected text");
    expectRefused("30,5", "decimal point");
    expectRefused("1e5", "unexpected text");
    expectRefused("30 30 15 10", "unexpected text");
    expectRefused("30:", "':' must be followed");
    expectRefused("30:30:", "':' must be followed");
    expectRefused("30\xC2\xB0\xC2\xB0", "unexpected text");
}

TEST(UnitsParse, RefusesMinutesAndSecondsOutOfRange) {
    expectRefused("30 60", "minutes must be below 60");
    expectRefused(
        "30\xC2\xB0"
        "75'",
        "minutes must be below 60 (got 75)");
    expectRefused("30 30 60", "seconds must be below 60");
    expectRefused("30 30 60.0001", "seconds must be below 60");
    expectRefused("30 59.9 10", "minutes must be a whole number");
    expectRefused("30.5 30", "degrees must be a whole number");
}

TEST(UnitsParse, RefusesSignsInTheWrongPlace) {
    expectRefused("30 -30", "sign is not allowed on the minutes");
    expectRefused("30\xC2\xB0-30'", "sign is not allowed on the minutes");
    expectRefused("30 30 -15", "sign is not allowed on the seconds");
    expectRefused("30 +30", "sign is not allowed");
    expectRefused("30-", "sign is only allowed in front");
    expectRefused("--30", "expected a number");
}

// A latitude takes N or S only: "30W" used to be taken silently as 30 deg south.
TEST(UnitsParse, LatitudeRefusesEastWestAndLongitudeRefusesNorthSouth) {
    for (const char* text : {"30W", "30E", "W 30",
                             "30\xC2\xB0"
                             "30'E",
                             "30 15 0 W"}) {
        const ParseResult r = parseLatitude(text);
        ASSERT_FALSE(r.ok()) << text << " parsed as " << r.value;
        EXPECT_NE(r.error.find("not a latitude hemisphere (use N or S"), std::string::npos) << r.error;
        EXPECT_TRUE(parseAngle(text).ok()) << text;  // a plain angle still takes them
    }
    for (const char* text : {"120N", "S120", "120 30 0 S"}) {
        const ParseResult r = parseLongitude(text);
        ASSERT_FALSE(r.ok()) << text << " parsed as " << r.value;
        EXPECT_NE(r.error.find("not a longitude hemisphere (use E or W"), std::string::npos) << r.error;
    }
    EXPECT_NEAR(parseLatitude("30.5S").value, -30.5 * kPi / 180.0, 1e-15);
    EXPECT_NEAR(parseLatitude("30.5").value, 30.5 * kPi / 180.0, 1e-15);
    EXPECT_NEAR(parseLongitude("120W").value, -120.0 * kPi / 180.0, 1e-15);
    EXPECT_FALSE(parseLatitude("30.5NE").ok());  // the other refusals are unchanged
}

TEST(UnitsParse, RefusesSignWithHemisphereAndDoubleHemisphere) {
    expectRefused("-30.5N", "either a sign or a hemisphere");
    expectRefused("+30.5S", "either a sign or a hemisphere");
    expectRefused("N-30", "either a sign or a hemisphere");
    expectRefused("N30S", "two hemisphere letters");
    expectRefused("30.5n", "upper case");
    expectRefused("30.5 w", "upper case");
    expectRefused("30.5NE", "two hemisphere letters");
}

TEST(UnitsParse, RefusesNonFinite) {
    for (const char* text : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "N inf"})
        expectRefused(text, "not a finite number");
    expectRefused(std::string(400, '9'), "out of range");
}

TEST(UnitsParse, LongGarbageGivesShortMessage) {
    std::string text = "30.5" + std::string(5000, 'x');
    ParseResult r = parseAngle(text);
    ASSERT_FALSE(r.ok());
    EXPECT_LT(r.error.size(), 300u);
    ParseResult ctl = parseAngle("30\n\x01junk");
    ASSERT_FALSE(ctl.ok());
    EXPECT_EQ(ctl.error.find('\n'), std::string::npos);
    EXPECT_NE(ctl.error.find("\\x0A"), std::string::npos) << ctl.error;  // the one excerpt helper writes \xHH
}

TEST(UnitsParse, InOtherUnits) {
    auto ok = [](const std::string& text, AngleUnit unit, double rad) {
        ParseResult r = parseAngle(text, unit);
        ASSERT_TRUE(r.ok()) << text << " -> " << r.error;
        EXPECT_NEAR(r.value, rad, 1e-12 * std::max(1.0, std::fabs(rad))) << text;
    };
    ok("1600", AngleUnit::Mil, kPi / 2);
    ok("1600 mil", AngleUnit::Mil, kPi / 2);
    ok("-3200mils", AngleUnit::Mil, -kPi);
    ok("100 gon", AngleUnit::Gon, kPi / 2);
    ok("1500", AngleUnit::Mil6000, kPi / 2);
    ok("1500 mil6000", AngleUnit::Mil6000, kPi / 2);
    ok("-3000 mil (6000)", AngleUnit::Mil6000, -kPi);
    ok("50 grad", AngleUnit::Gon, kPi / 4);
    ok("3600\"", AngleUnit::Arcsec, kDeg);
    ok("1.5e3 as", AngleUnit::Arcsec, arcsecToRad(1500.0));
    ok("3.5 arcsec", AngleUnit::Arcsec, arcsecToRad(3.5));
    ok("1e-6", AngleUnit::Radians, 1e-6);
    ok(" 3.954 rad ", AngleUnit::Radians, 3.954);
    ok("30\xC2\xB0"
       "30'",
       AngleUnit::Dms, 30.5 * kDeg);
    ok("30.5", AngleUnit::Degrees, 30.5 * kDeg);
    ok("30.5 deg", AngleUnit::Degrees, 30.5 * kDeg);

    auto bad = [](const std::string& text, AngleUnit unit, const std::string& why) {
        ParseResult r = parseAngle(text, unit);
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_NE(r.error.find(why), std::string::npos) << text << " -> " << r.error;
    };
    bad("", AngleUnit::Mil, "empty");
    bad("12 deg", AngleUnit::Mil, "expected a value in mil, not deg");
    bad("12 rad", AngleUnit::Arcsec, "expected a value in arcsec, not rad");
    bad("12 furlongs", AngleUnit::Gon, "unexpected text");
    bad("nan", AngleUnit::Radians, "not a finite number");
    bad("-inf", AngleUnit::Arcsec, "not a finite number");
    bad("1e999", AngleUnit::Radians, "out of range");
    bad("1,5", AngleUnit::Gon, "decimal point");
    bad("mil", AngleUnit::Mil, "expected a number");
    bad("12 N", AngleUnit::Mil, "unexpected text");
    // The two mil circles differ by 6.7 %: a value in one is never taken for the other.
    bad("1500 mil", AngleUnit::Mil6000, "expected a value in mil6000, not mil");
    bad("1600 mil6000", AngleUnit::Mil, "expected a value in mil, not mil6000");
}

// ---- formatting ---------------------------------------------------------------------------

TEST(UnitsFormat, HeaderExamples) {
    const double phi = 226.54 * kDeg;
    EXPECT_EQ(formatAngle(phi, AngleUnit::Degrees, 6), "226.540000\xC2\xB0");
    EXPECT_EQ(formatAngle(phi, AngleUnit::Dms, 2),
              "226\xC2\xB0"
              "32'24.00\"");
    EXPECT_EQ(formatAngle(phi, AngleUnit::Mil, 1), "4027.4 mil");
    EXPECT_EQ(formatAngle(phi, AngleUnit::Gon, 4), "251.7111 gon");
    EXPECT_EQ(formatAngle(phi, AngleUnit::Mil6000, 1), "3775.7 mil6000");  // 226.54 / 360 * 6000
    EXPECT_EQ(formatAngle(arcsecToRad(12.3), AngleUnit::Arcsec, 1), "12.3\"");
    EXPECT_EQ(formatAngle(3.954, AngleUnit::Radians, 3), "3.954 rad");
    EXPECT_EQ(formatLatitude(30.25 * kDeg),
              "30\xC2\xB0"
              "15'00.0\"N");
}

TEST(UnitsFormat, DmsCarry) {
    EXPECT_EQ(formatAngle(29.99999999 * kDeg, AngleUnit::Dms, 2),
              "30\xC2\xB0"
              "00'00.00\"");
    EXPECT_EQ(formatAngle(-29.99999999 * kDeg, AngleUnit::Dms, 2),
              "-30\xC2\xB0"
              "00'00.00\"");
    EXPECT_EQ(formatAngle((10.0 + 59.0 / 60.0 + 59.9999 / 3600.0) * kDeg, AngleUnit::Dms, 2),
              "11\xC2\xB0"
              "00'00.00\"");
    EXPECT_EQ(formatAngle((10.0 + 14.0 / 60.0 + 59.996 / 3600.0) * kDeg, AngleUnit::Dms, 2),
              "10\xC2\xB0"
              "15'00.00\"");
    EXPECT_EQ(formatAngle((10.0 + 14.0 / 60.0 + 59.994 / 3600.0) * kDeg, AngleUnit::Dms, 2),
              "10\xC2\xB0"
              "14'59.99\"");
    EXPECT_EQ(formatAngle(359.9999999 * kDeg, AngleUnit::Dms, 3),
              "360\xC2\xB0"
              "00'00.000\"");
    EXPECT_EQ(formatAngle((59.7 / 3600.0) * kDeg, AngleUnit::Dms, 0),
              "0\xC2\xB0"
              "01'00\"");
    EXPECT_EQ(formatAngle(1.0 * kDeg, AngleUnit::Dms, 2),
              "1\xC2\xB0"
              "00'00.00\"");
    EXPECT_EQ(formatLatitude(-29.99999999 * kDeg, 2),
              "30\xC2\xB0"
              "00'00.00\"S");
    EXPECT_EQ(formatLatitude((45.0 + 59.0 / 60.0 + 59.96 / 3600.0) * kDeg, 1),
              "46\xC2\xB0"
              "00'00.0\"N");
}

TEST(UnitsFormat, DecimalRounding) {
    EXPECT_EQ(formatAngle(29.99999999 * kDeg, AngleUnit::Degrees, 2), "30.00\xC2\xB0");
    EXPECT_EQ(formatAngle(-29.99999999 * kDeg, AngleUnit::Degrees, 2), "-30.00\xC2\xB0");
    EXPECT_EQ(formatAngle(milToRad(6399.96), AngleUnit::Mil, 1), "6400.0 mil");
    EXPECT_EQ(formatAngle(gonToRad(-0.00004), AngleUnit::Gon, 4), "0.0000 gon");
    EXPECT_EQ(formatAngle(1.0, AngleUnit::Radians, 0), "1 rad");
    EXPECT_EQ(formatAngle(kDeg, AngleUnit::Arcsec, 0), "3600\"");
}

TEST(UnitsFormat, NegativeAnglesAndNegativeZero) {
    EXPECT_EQ(formatAngle(-12.25 * kDeg, AngleUnit::Degrees, 2), "-12.25\xC2\xB0");
    EXPECT_EQ(formatAngle(-0.5 * kDeg, AngleUnit::Dms, 0),
              "-0\xC2\xB0"
              "30'00\"");
    EXPECT_EQ(formatAngle(-1e-12, AngleUnit::Degrees, 2), "0.00\xC2\xB0");
    EXPECT_EQ(formatAngle(-1e-12, AngleUnit::Dms, 2),
              "0\xC2\xB0"
              "00'00.00\"");
    EXPECT_EQ(formatAngle(-0.0, AngleUnit::Mil, 1), "0.0 mil");
    EXPECT_EQ(formatLatitude(-1e-12, 1),
              "0\xC2\xB0"
              "00'00.0\"N");
    EXPECT_EQ(formatLatitude(-30.25 * kDeg, 1),
              "30\xC2\xB0"
              "15'00.0\"S");
    EXPECT_EQ(formatLongitude(-120.5 * kDeg, 1),
              "120\xC2\xB0"
              "30'00.0\"W");
    EXPECT_EQ(formatLongitude(114.7 * kDeg, 1),
              "114\xC2\xB0"
              "42'00.0\"E");
    EXPECT_EQ(formatLongitude(-1e-12, 1),
              "0\xC2\xB0"
              "00'00.0\"E");
}

TEST(UnitsFormat, DecimalsClampedAndNonFinite) {
    EXPECT_EQ(formatAngle(30.4 * kDeg, AngleUnit::Degrees, -3), "30\xC2\xB0");
    EXPECT_FALSE(formatAngle(1.0, AngleUnit::Radians, 1000).empty());
    EXPECT_EQ(formatAngle(std::nan(""), AngleUnit::Degrees, 2), "nan\xC2\xB0");
    EXPECT_EQ(formatAngle(-HUGE_VAL, AngleUnit::Mil, 2), "-inf mil");
    EXPECT_EQ(formatLatitude(HUGE_VAL), "inf");
    EXPECT_FALSE(parseAngle(formatAngle(std::nan(""), AngleUnit::Dms, 2)).ok());
}

TEST(UnitsFormat, ExtremeMagnitudesDoNotBreak) {
    for (AngleUnit u : kAllUnits) {
        for (double x : {1e300, -1e300, 1e-300, 5e-324}) {
            std::string s = formatAngle(x, u, 17);
            EXPECT_FALSE(s.empty());
            EXPECT_EQ(s.find('?'), std::string::npos) << s;
        }
    }
}

// ---- round trips -------------------------------------------------------------------------

// Half a unit of the last printed digit, in the unit's own scale, plus double noise.
double tolerance(AngleUnit unit, int decimals, double rad) {
    double lastDigit = std::pow(10.0, -decimals);
    double unitRad = unit == AngleUnit::Dms       ? arcsecToRad(1.0)
                     : unit == AngleUnit::Degrees ? kDeg
                     : unit == AngleUnit::Mil     ? milToRad(1.0)
                     : unit == AngleUnit::Mil6000 ? mil6000ToRad(1.0)
                     : unit == AngleUnit::Gon     ? gonToRad(1.0)
                     : unit == AngleUnit::Arcsec  ? arcsecToRad(1.0)
                                                  : 1.0;
    return 0.5 * lastDigit * unitRad * (1.0 + 1e-9) + 1e-15 * std::max(1.0, std::fabs(rad));
}

TEST(UnitsRoundTrip, FormatThenParseEveryUnit) {
    std::mt19937_64 rng(20240601);
    std::uniform_real_distribution<double> angle(-4.0 * kPi, 4.0 * kPi);
    std::uniform_int_distribution<int> digits(0, 9);
    int checked = 0;
    for (AngleUnit u : kAllUnits) {
        for (int i = 0; i < 3000; ++i) {
            double x = angle(rng);
            if (i % 10 == 0) x *= 1e-6;  // near zero, where signs and carries bite
            int d = digits(rng);
            std::string text = formatAngle(x, u, d);
            ParseResult r = parseAngle(text, u);
            ASSERT_TRUE(r.ok()) << text << " -> " << r.error;
            ASSERT_NEAR(r.value, x, tolerance(u, d, x)) << text << " unit " << angleUnitName(u);
            ++checked;
        }
    }
    EXPECT_EQ(checked, static_cast<int>(kAllUnits.size()) * 3000);
}

TEST(UnitsRoundTrip, FormatIsStableUnderReparse) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> angle(-kTwoPi, kTwoPi);
    for (AngleUnit u : kAllUnits) {
        for (int i = 0; i < 500; ++i) {
            std::string once = formatAngle(angle(rng), u, 3);
            ParseResult r = parseAngle(once, u);
            ASSERT_TRUE(r.ok()) << once;
            EXPECT_EQ(formatAngle(r.value, u, 3), once);
        }
    }
}

TEST(UnitsRoundTrip, LatitudeWithHemisphere) {
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> lat(-kPi / 2, kPi / 2);
    for (int i = 0; i < 3000; ++i) {
        double x = lat(rng);
        int d = i % 5;
        std::string text = formatLatitude(x, d);
        ParseResult r = parseAngle(text);
        ASSERT_TRUE(r.ok()) << text << " -> " << r.error;
        ASSERT_NEAR(r.value, x, tolerance(AngleUnit::Dms, d, x)) << text;
        char hemi = text.back();
        ASSERT_TRUE(hemi == 'N' || hemi == 'S') << text;
    }
}

TEST(UnitsLocale, IndependentOfTheProcessLocale) {
    // A Qt application switches the C library to the desktop locale; decimal commas must
    // neither appear in output nor be required on input.
    const char* previous = std::setlocale(LC_ALL, nullptr);
    std::string saved = previous ? previous : "C";
    bool switched = false;
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "ru_RU.UTF-8"})
        if (std::setlocale(LC_ALL, name)) {
            switched = true;
            break;
        }
    EXPECT_EQ(formatAngle(30.5 * kDeg, AngleUnit::Degrees, 2), "30.50\xC2\xB0");
    ParseResult r = parseAngle("30.5");
    EXPECT_TRUE(r.ok());
    EXPECT_NEAR(r.value, 30.5 * kDeg, 1e-15);
    std::setlocale(LC_ALL, saved.c_str());
    if (!switched) GTEST_SKIP() << "no comma-decimal locale installed; checked in the C locale only";
}

}  // namespace
