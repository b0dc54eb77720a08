// The one strict number parser (core/strict_number.h).
#include <gtest/gtest.h>

#include <clocale>

#include "core/strict_number.h"

namespace nf {
namespace {

TEST(StrictNumber, AcceptsOneWholeDecimal) {
    for (const auto& [text, value] : std::initializer_list<std::pair<const char*, double>>{{"0", 0.0},
                                                                                           {"1.5", 1.5},
                                                                                           {"-2.25", -2.25},
                                                                                           {"+3", 3.0},
                                                                                           {".5", 0.5},
                                                                                           {"-.5", -0.5},
                                                                                           {"1e3", 1000.0},
                                                                                           {"2.5E-2", 0.025},
                                                                                           {"+1e+2", 100.0}}) {
        const StrictNumber r = parseStrictNumber(text);
        EXPECT_TRUE(r.ok()) << text;
        EXPECT_EQ(r.value, value) << text;
        EXPECT_EQ(parseFiniteNumber(text), value) << text;
    }
}

TEST(StrictNumber, RefusesAnythingElse) {
    for (const char* text :
         {"", "+", "-", "++1", "+-1", "--1", " 1", "1 ", "1,5", "1.5x", "0x10", "abc", "1e", "1..2", "\t2"}) {
        EXPECT_EQ(parseStrictNumber(text).error, NumberError::NotANumber) << '"' << text << '"';
        EXPECT_FALSE(parseFiniteNumber(text)) << text;
    }
}

TEST(StrictNumber, TellsNonFiniteAndOutOfRangeApart) {
    for (const char* text : {"inf", "-inf", "+inf", "nan", "NaN", "infinity"})
        EXPECT_EQ(parseStrictNumber(text).error, NumberError::NotFinite) << text;
    for (const char* text : {"1e999", "-1e999"})
        EXPECT_EQ(parseStrictNumber(text).error, NumberError::OutOfRange) << text;
    EXPECT_FALSE(parseFiniteNumber("inf"));
    EXPECT_FALSE(parseFiniteNumber("1e999"));
}

TEST(StrictNumber, IgnoresTheProcessLocale) {
    // A Qt application adopts the desktop's locale; a German one writes "1,5".
    const char* de = std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
    EXPECT_EQ(parseFiniteNumber("1.5"), 1.5);
    EXPECT_FALSE(parseFiniteNumber("1,5"));
    if (de) std::setlocale(LC_NUMERIC, "C");
}

}  // namespace
}  // namespace nf
