// The one printable-excerpt helper (core/printable_excerpt.h).
#include <gtest/gtest.h>

#include <string>

#include "core/printable_excerpt.h"

namespace nf {
namespace {

TEST(PrintableExcerpt, KeepsPrintableAsciiAndEscapesTheRest) {
    EXPECT_EQ(printableExcerpt("RATE 10.5", 64), "RATE 10.5");
    EXPECT_EQ(printableExcerpt(std::string("a\0b", 3), 64), "a\\x00b");
    EXPECT_EQ(printableExcerpt("x\r\n\x7F", 64), "x\\x0D\\x0A\\x7F");
    EXPECT_EQ(printableExcerpt("30\xC2\xB0", 64), "30\\xC2\\xB0");
    EXPECT_EQ(printableExcerpt("30\xC2\xB0\n", 64, NonAscii::Keep), "30\xC2\xB0\\x0A");
    EXPECT_EQ(printableExcerpt("", 64), "");
}

TEST(PrintableExcerpt, CutsWithinTheLimitAndMarksTheCut) {
    EXPECT_EQ(printableExcerpt("abcdefgh", 8), "abcdefgh");
    EXPECT_EQ(printableExcerpt("abcdefghi", 8), "abcde...");
    const std::string cut = printableExcerpt(std::string(5000, 'x'), 40);
    EXPECT_EQ(cut.size(), 40u);
    EXPECT_EQ(cut.substr(36), "x...");
    // An escape is never cut in half.
    EXPECT_EQ(printableExcerpt("ab\x01\x02\x03\x04", 10), "ab\\x01...");
    EXPECT_EQ(printableExcerpt("abcdef", 2), "");  // no room for the ellipsis
}

TEST(PrintableExcerpt, KeepNeverSplitsAUtf8Character) {
    // "é" is two bytes: at a limit that ends inside it the whole character goes.
    const std::string text = "aaaa\xC3\xA9\xC3\xA9\xC3\xA9";
    const std::string cut = printableExcerpt(text, 8, NonAscii::Keep);
    EXPECT_EQ(cut, "aaaa...");
    EXPECT_EQ(printableExcerpt(text, 10, NonAscii::Keep), text);
    EXPECT_EQ(printableExcerpt(text + "z", 10, NonAscii::Keep), "aaaa\xC3\xA9...");
}

}  // namespace
}  // namespace nf
