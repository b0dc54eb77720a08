// NMEA 0183 framing, checksums and GGA fields (devices/gnss/nmea.*), checked against sentences
// whose checksums and fields were worked out by hand or published, not against the formatter.
#include "devices/gnss/nmea.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

namespace nf::gnss {
namespace {

// The GGA example of the NMEA literature (Dale DePriest's "NMEA data"), checksum 47.
constexpr std::string_view kClassicGga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47";

TEST(NmeaChecksum, MatchesThePublishedExample) {
    EXPECT_EQ(checkSentence(kClassicGga), SentenceError::None);
    EXPECT_EQ(checksumOf("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,"), 0x47);
    // XOR by hand: 'A' ^ 'B' = 0x41 ^ 0x42 = 0x03.
    EXPECT_EQ(withChecksum("AB"), "$AB*03");
}

TEST(NmeaChecksum, RefusesABadOneAMissingOneAndControlBytes) {
    std::string bad(kClassicGga);
    bad.back() = '8';
    EXPECT_EQ(checkSentence(bad), SentenceError::BadChecksum);
    EXPECT_EQ(checkSentence(kClassicGga.substr(0, kClassicGga.size() - 3)), SentenceError::NoChecksum);
    EXPECT_EQ(checkSentence("$GPGGA,1*4G"), SentenceError::NoChecksum);
    EXPECT_EQ(checkSentence(std::string("$GPGGA,\x01,*00")), SentenceError::NotPrintable);
    EXPECT_EQ(checkSentence("GPGGA,123519*47"), SentenceError::NotASentence);
}

TEST(NmeaGga, ReadsTheFieldsQtPositioningDoesNotExpose) {
    std::string error;
    const std::optional<GgaFields> g = parseGga(kClassicGga, &error);
    ASSERT_TRUE(g) << error;
    EXPECT_EQ(g->quality, FixQuality::Gps);
    EXPECT_EQ(g->satellites, 8);
    EXPECT_DOUBLE_EQ(*g->hdop, 0.9);
    EXPECT_DOUBLE_EQ(*g->geoidSeparation_m, 46.9);
    EXPECT_FALSE(g->differentialAge_s);
    EXPECT_EQ(*g->utcMillisecond, (12 * 3600 + 35 * 60 + 19) * 1000);
}

TEST(NmeaGga, ReadsRtkQualityDifferentialAgeAndFractionalTime) {
    const std::string s = withChecksum("GNGGA,235959.50,3030.0000,S,11418.0000,W,4,12,0.6,25.0,M,-10.5,M,1.5,0042");
    std::string error;
    const std::optional<GgaFields> g = parseGga(s, &error);
    ASSERT_TRUE(g) << error;
    EXPECT_EQ(g->quality, FixQuality::RtkFixed);
    EXPECT_EQ(fixQualityName(g->quality), "RTK fixed");
    EXPECT_EQ(g->satellites, 12);
    EXPECT_DOUBLE_EQ(*g->geoidSeparation_m, -10.5);
    EXPECT_DOUBLE_EQ(*g->differentialAge_s, 1.5);
    EXPECT_EQ(*g->utcMillisecond, 86399 * 1000 + 500);
}

TEST(NmeaGga, ANoFixSentenceHasNoPositionAndIsNotAFix) {
    std::string error;
    const std::optional<GgaFields> g = parseGga(withChecksum("GPGGA,120000.00,,,,,0,03,,,M,,M,,"), &error);
    ASSERT_TRUE(g) << error;
    EXPECT_EQ(g->quality, FixQuality::None);
    EXPECT_FALSE(isFix(g->quality));
    EXPECT_EQ(g->satellites, 3);
}

TEST(NmeaGga, OnlyQualitiesOneToFiveAreFixes) {
    const std::vector<bool> expected{false, true, true, true, true, true, false, false, false};
    for (int q = 0; q <= 8; ++q) EXPECT_EQ(isFix(static_cast<FixQuality>(q)), expected[q]) << q;
}

TEST(NmeaGga, RefusesUnreadableFieldsNamingThem) {
    const struct {
        const char* body;
        const char* named;
    } cases[] = {
        {"GPGGA,123519,4807.038,N,01131.000,E,9,08,0.9,545.4,M,46.9,M,,", "fix quality '9'"},
        {"GPGGA,123519,4807.038,N,01131.000,E,1,x8,0.9,545.4,M,46.9,M,,", "satellites 'x8'"},
        {"GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9x,545.4,M,46.9,M,,", "HDOP '0.9x'"},
        {"GPGGA,126519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", "time '126519'"},
        {"GPGGA,123519,,,,,1,08,0.9,545.4,M,46.9,M,,", "a fix without a position"},
        {"GPGGA,123519,4807.038,N", "fields"},
    };
    for (const auto& c : cases) {
        std::string error;
        EXPECT_FALSE(parseGga(withChecksum(c.body), &error)) << c.body;
        EXPECT_NE(error.find(c.named), std::string::npos) << error;
    }
}

struct Framed {
    std::vector<std::string> lines;
    std::size_t garbage = 0, overlong = 0;
    SentenceFramer framer{[this](std::string_view l) { lines.emplace_back(l); },
                          [this](SentenceFramer::Problem p, std::size_t n) {
                              if (p == SentenceFramer::Problem::Overlong) ++overlong;
                              else garbage += n;
                          }};
};

TEST(NmeaFramer, SplitsSentencesAcrossChunksAndDropsTheirTerminators) {
    Framed f;
    const std::string stream = std::string(kClassicGga) + "\r\n" + std::string(kClassicGga) + "\n";
    for (char c : stream) f.framer.feed(std::string_view(&c, 1));  // byte by byte
    ASSERT_EQ(f.lines.size(), 2u);
    EXPECT_EQ(f.lines[0], kClassicGga);
    EXPECT_EQ(f.lines[1], kClassicGga);
    EXPECT_EQ(f.garbage, 0u);
}

TEST(NmeaFramer, CountsGarbageAndACutSentenceAndResynchronises) {
    Framed f;
    f.framer.feed("noise\r\n$GPGGA,12");  // 5 bytes of garbage, then a sentence cut by the next '$'
    f.framer.feed(std::string(kClassicGga) + "\r\n");
    ASSERT_EQ(f.lines.size(), 1u);
    EXPECT_EQ(f.lines[0], kClassicGga);
    EXPECT_EQ(f.garbage, 5u + 9u);
}

TEST(NmeaFramer, DiscardsAnOverlongLineWholeAndReadsTheNext) {
    Framed f;
    f.framer.feed("$GPGGA," + std::string(500, '9') + "\r\n" + std::string(kClassicGga) + "\r\n");
    EXPECT_EQ(f.overlong, 1u);
    ASSERT_EQ(f.lines.size(), 1u);
    EXPECT_EQ(f.lines[0], kClassicGga);
    // A sentence exactly at the limit is read.
    Framed g;
    const std::string atLimit = "$" + std::string(kMaxSentenceChars - 1, 'A');
    g.framer.feed(atLimit + "\r\n");
    ASSERT_EQ(g.lines.size(), 1u);
    EXPECT_EQ(g.lines[0], atLimit);
    EXPECT_EQ(g.overlong, 0u);
}

TEST(NmeaFormat, WritesDegreesAndMinutesAndParsesBack) {
    ReceiverReport r;
    r.secondsOfDay = 12 * 3600 + 35 * 60 + 19;
    r.latitude_deg = 48.1173;             // 48° 07.038'
    r.longitude_deg = -11.5166666666667;  // 11° 31.000' W
    r.mslHeight_m = 545.4;
    r.geoidSeparation_m = 46.9;
    r.satellites = 8;
    const std::string gga = formatGga(r);
    EXPECT_EQ(gga.substr(0, gga.size() - 2),
              "$GPGGA,123519.00,4807.038000,N,01131.000000,W,1,08,0.9,545.400,M,46.9,M,,*");
    EXPECT_EQ(checkSentence(gga), SentenceError::None);
    EXPECT_LE(gga.size(), 82u);  // the standard's limit, terminator included, with room for it
    const std::string rmc = formatRmc(r);
    EXPECT_EQ(checkSentence(rmc), SentenceError::None);
    EXPECT_NE(rmc.find(",A,4807.038000,N,01131.000000,W,"), std::string::npos) << rmc;
    r.quality = FixQuality::None;
    EXPECT_EQ(formatGga(r).substr(0, 32), "$GPGGA,123519.00,,,,,0,08,,,M,,M");
    EXPECT_NE(formatRmc(r).find(",V,"), std::string::npos);
}

TEST(NmeaFramer, RandomBytesNeverCrashAndRarelyPassTheChecksum) {
    std::mt19937 random(7);
    std::uniform_int_distribution<int> byte(0, 255);
    std::size_t lines = 0, valid = 0;
    Framed f;
    for (int chunk = 0; chunk < 2000; ++chunk) {
        std::string bytes;
        for (int i = 0; i < 64; ++i) {
            const int b = byte(random);
            bytes += b < 8 ? '$' : b < 16 ? '\n' : b < 24 ? ',' : static_cast<char>(b);
        }
        f.framer.feed(bytes);
    }
    for (const std::string& l : f.lines) {
        ++lines;
        EXPECT_LE(l.size(), kMaxSentenceChars + 1);
        if (checkSentence(l) != SentenceError::None) continue;
        ++valid;
        std::string error;
        (void)parseGga(l, &error);  // must not crash on whatever passed
    }
    EXPECT_GT(lines, 100u);
    EXPECT_EQ(valid, 0u);  // a '*HH' at the very end with the right XOR: vanishingly rare
}

}  // namespace
}  // namespace nf::gnss
