// Frame profiles: the checksums against the catalogue check values and an independent bitwise
// Rocksoft model, and every refusal of a bad profile names the element and the problem.
#include "devices/protocol/frame_profile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/checksum.h"
#include "core/random.h"

namespace {

using namespace nf::protocol;
using Json = nlohmann::json;

// The Rocksoft model bit by bit, as the "Painless guide" states it: the independent reference.
std::uint32_t crcBitwise(const CrcParameters& p, const std::uint8_t* data, std::size_t n) {
    const auto reflect = [](std::uint32_t v, unsigned w) {
        std::uint32_t r = 0;
        for (unsigned i = 0; i < w; ++i) r |= ((v >> i) & 1u) << (w - 1 - i);
        return r;
    };
    const std::uint64_t top = std::uint64_t{1} << (p.width - 1);
    const std::uint64_t mask = (top << 1) - 1;
    std::uint64_t reg = p.init;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t byte = p.refin ? reflect(data[i], 8) : data[i];
        for (int b = 7; b >= 0; --b) {
            const bool in = (byte >> b) & 1u;
            const bool out = (reg & top) != 0;
            reg = (reg << 1) & mask;
            if (in != out) reg ^= p.poly;
        }
    }
    std::uint32_t r = static_cast<std::uint32_t>(reg);
    if (p.refout) r = reflect(r, p.width);
    return (r ^ p.xorout) & static_cast<std::uint32_t>(mask);
}

const std::uint8_t kCheck[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

TEST(FrameChecksum, PresetsGiveTheCatalogueCheckValues) {
    EXPECT_EQ(FrameChecksum::crc(*crcPreset("CRC-16/CCITT-FALSE")).compute(kCheck, 9), 0x29B1u);
    EXPECT_EQ(FrameChecksum::crc(*crcPreset("CRC-16/MODBUS")).compute(kCheck, 9), 0x4B37u);
    EXPECT_EQ(FrameChecksum::crc(*crcPreset("crc-16/xmodem")).compute(kCheck, 9), 0x31C3u);
    EXPECT_EQ(FrameChecksum::crc(*crcPreset("CRC-32")).compute(kCheck, 9), 0xCBF43926u);
    EXPECT_FALSE(crcPreset("CRC-16/KERMITT"));
    EXPECT_EQ(FrameChecksum::xor8().compute(kCheck, 9), 0x31u);  // '1' ^ ... ^ '9'
    EXPECT_EQ(FrameChecksum::sum8().compute(kCheck, 9), 0xDDu);  // 477 mod 256
}

TEST(FrameChecksum, MatchesTheCoreChecksumsAndTheBitwiseModelAtEveryLength) {
    nf::Random rng(3);
    std::vector<std::uint8_t> data(70);
    for (auto& b : data) b = static_cast<std::uint8_t>(rng.next());
    const FrameChecksum ccitt = FrameChecksum::crc(*crcPreset("CRC-16/CCITT-FALSE"));
    const FrameChecksum crc32 = FrameChecksum::crc(*crcPreset("CRC-32"));
    for (std::size_t n = 0; n <= data.size(); ++n) {
        EXPECT_EQ(ccitt.compute(data.data(), n), nf::crc16Ccitt(data.data(), n)) << n;
        EXPECT_EQ(crc32.compute(data.data(), n), nf::crc32(data.data(), n)) << n;
    }
    for (int trial = 0; trial < 300; ++trial) {
        CrcParameters p;
        p.width = 8 + static_cast<unsigned>(rng.next() % 25);
        const std::uint32_t mask = p.width == 32 ? 0xFFFFFFFFu : (1u << p.width) - 1;
        p.poly = (static_cast<std::uint32_t>(rng.next()) & mask) | 1u;
        p.init = static_cast<std::uint32_t>(rng.next()) & mask;
        p.xorout = static_cast<std::uint32_t>(rng.next()) & mask;
        p.refin = rng.next() & 1u;
        p.refout = rng.next() & 1u;
        ASSERT_EQ(validateCrcParameters(p), "");
        const FrameChecksum c = FrameChecksum::crc(p);
        const std::size_t n = rng.next() % data.size();
        ASSERT_EQ(c.compute(data.data(), n), crcBitwise(p, data.data(), n))
            << "width " << p.width << " poly " << p.poly << " refin " << p.refin << " refout " << p.refout << " n "
            << n;
    }
}

TEST(FrameChecksum, BadParametersAreNamed) {
    EXPECT_NE(validateCrcParameters({7, 0x7, 0, false, false, 0}).find("width must be 8 to 32"), std::string::npos);
    EXPECT_NE(validateCrcParameters({16, 0x11021, 0, false, false, 0}).find("fit in 16 bits"), std::string::npos);
    EXPECT_NE(validateCrcParameters({16, 0x1020, 0, false, false, 0}).find("odd"), std::string::npos);
}

// ---- profiles ----------------------------------------------------------------------------

Json builtin() { return Json::parse(std::string(builtinFrameProfileJson())); }

std::string refusal(const Json& j) {
    FrameProfile p;
    p.name = "untouched";
    const std::string e = parseFrameProfile(j.dump(), p);
    EXPECT_EQ(p.name, "untouched") << "a refused profile must leave the output alone";
    return e;
}

#define EXPECT_REFUSED(json, words) EXPECT_PRED_FORMAT2(refusedWith, json, words)
::testing::AssertionResult refusedWith(const char*, const char*, const Json& j, const std::string& words) {
    const std::string e = refusal(j);
    if (e.find(words) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "message \"" << e << "\" does not contain \"" << words << "\"";
}

TEST(FrameProfile, TheBuiltInFrameIsAValidProfile) {
    const FrameProfile& p = builtinFrameProfile();
    EXPECT_EQ(p.name, "built-in");
    EXPECT_EQ(p.length, 36u);
    EXPECT_EQ(p.sync.size(), 6u);
    EXPECT_EQ(p.fields.size(), 8u);
    EXPECT_EQ(p.checksum.parameters(), *crcPreset("CRC-16/CCITT-FALSE"));
    EXPECT_EQ(p.checksumFrom, 2);
    EXPECT_EQ(p.checksumAt, 34);
}

TEST(FrameProfile, TheShippedExampleIsValid) {
    std::ifstream in(std::string(NF_TEST_DATA_DIR) + "/../../resources/profiles/board-example-be.json");
    std::stringstream text;
    text << in.rdbuf();
    FrameProfile p;
    ASSERT_EQ(parseFrameProfile(text.str(), p), "");
    EXPECT_TRUE(p.hasLengthField);
    EXPECT_EQ(p.minLength, 30u);
    EXPECT_EQ(p.checksumAt, -2);
    EXPECT_EQ(p.startCommand, "GO");
    EXPECT_EQ(p.flagBits[0], 7);
}

TEST(FrameProfile, NotAProfile) {
    EXPECT_REFUSED(Json::array(), "expected an object");
    Json j = builtin();
    j["format"] = "northfinder-calibration";
    EXPECT_REFUSED(j, "format: expected \"northfinder-frame-profile\"");
    j = builtin();
    j["version"] = 2;
    EXPECT_REFUSED(j, "version: this program reads version 1");
    j = builtin();
    j["colour"] = "blue";
    EXPECT_REFUSED(j, "unknown key \"colour\"");
    FrameProfile p;
    EXPECT_NE(parseFrameProfile("{\"format\": ", p), "");
}

TEST(FrameProfile, OverlappingFields) {
    Json j = builtin();
    j["fields"][5]["offset"] = 23;  // temperature onto the flags' second byte
    EXPECT_REFUSED(j, "fields[5] \"temperature\": bytes 23..24 overlap \"flags\" (bytes 22..23)");
}

TEST(FrameProfile, FieldOverlappingTheSyncOrTheChecksum) {
    Json j = builtin();
    j["fields"][0]["offset"] = 4;
    EXPECT_REFUSED(j, "fields[0] \"sequence\": bytes 4..7 overlap the sync bytes (bytes 0..5)");
    j = builtin();
    j["fields"][7]["offset"] = 32;
    EXPECT_REFUSED(j, "fields[7] \"tilt_y\": bytes 32..35 overlap the checksum (bytes 34..35)");
}

TEST(FrameProfile, OffsetBeyondTheFrame) {
    Json j = builtin();
    j["fields"][7]["offset"] = 34;
    EXPECT_REFUSED(j, "fields[7] \"tilt_y\".offset: bytes 34..37 are beyond the 36-byte frame");
}

TEST(FrameProfile, UnknownType) {
    Json j = builtin();
    j["fields"][2]["type"] = "u24";
    EXPECT_REFUSED(j, "fields[2] \"gyro_count\".type: unknown type \"u24\"");
    j = builtin();
    j["fields"][2]["type"] = "float32";
    EXPECT_REFUSED(j, "a counter is an integer type");
    j = builtin();
    j["fields"][1]["order"] = "middle";
    EXPECT_REFUSED(j, "fields[1] \"time\".order: byte order must be \"little\" or \"big\"");
}

TEST(FrameProfile, ChecksumRangeOutsideTheFrame) {
    Json j = builtin();
    j["checksum"]["to"] = 40;
    EXPECT_REFUSED(j, "checksum: range from 2 to 40 is outside the 36-byte frame");
    j = builtin();
    j["checksum"]["at"] = 35;
    EXPECT_REFUSED(j, "checksum.at: the 2-byte value at 35 is outside the 36-byte frame");
    j = builtin();
    j["checksum"]["at"] = 0;
    j["checksum"]["from"] = 0;
    EXPECT_REFUSED(j, "checksum.at: the value lies inside the range it checks");
}

TEST(FrameProfile, UnknownOrBadChecksum) {
    Json j = builtin();
    j["checksum"]["algorithm"] = "MD5";
    EXPECT_REFUSED(j, "checksum.algorithm: unknown algorithm \"MD5\"");
    j = builtin();
    j["checksum"] = {{"algorithm", "custom"}, {"width", 16}, {"poly", "0x1021"}, {"init", "0xFFFFF"}, {"refin", false},
                     {"refout", false},       {"xorout", 0}, {"from", 2},        {"to", 34}};
    EXPECT_REFUSED(j, "checksum: poly, init and xorout must fit in 16 bits");
    j["checksum"]["init"] = "banana";
    EXPECT_REFUSED(j, "checksum.init: not a 32-bit number");
    j = builtin();
    j["checksum"]["poly"] = "0x1021";
    EXPECT_REFUSED(j, "checksum.poly: only with \"algorithm\": \"custom\"");
}

TEST(FrameProfile, ACustomCrcIsTheSameAsItsPreset) {
    Json j = builtin();
    j["checksum"] = {{"algorithm", "custom"}, {"width", 16},   {"poly", "0x1021"}, {"init", 65535}, {"refin", false},
                     {"refout", false},       {"xorout", "0"}, {"from", 2},        {"to", 34}};
    FrameProfile p;
    ASSERT_EQ(parseFrameProfile(j.dump(), p), "");
    EXPECT_EQ(p.checksum.parameters(), builtinFrameProfile().checksum.parameters());
}

TEST(FrameProfile, MissingMandatoryFields) {
    Json j = builtin();
    j["fields"].erase(0);
    EXPECT_REFUSED(j, "fields: missing mandatory field \"sequence\"");
    j = builtin();
    j["fields"].erase(2);
    EXPECT_REFUSED(j, "fields: missing mandatory field \"gyro_count\" (or \"gyro_increment\")");
    j = builtin();
    j["fields"].erase(3);
    EXPECT_REFUSED(j, "fields: missing mandatory field \"encoder_count\" (or \"encoder_angle\")");
    j = builtin();
    j.erase("board");
    EXPECT_REFUSED(j, "missing \"board\"");
    j = builtin();
    j["board"]["counts_per_turn"] = 0;
    EXPECT_REFUSED(j, "board.counts_per_turn: 0 is outside");
}

TEST(FrameProfile, FieldsThatContradictEachOther) {
    Json j = builtin();
    j["fields"].push_back({{"name", "gyro_increment"}, {"offset", 26}, {"type", "i8"}});
    j["fields"].erase(6);  // make room: drop tilt_x
    EXPECT_REFUSED(j, "give \"gyro_count\" or \"gyro_increment\", not both");
    j = builtin();
    j["fields"].push_back(j["fields"][0]);
    EXPECT_REFUSED(j, "fields[8] \"sequence\": given twice");
    j = builtin();
    j["fields"][0]["name"] = "seqence";
    EXPECT_REFUSED(j, "fields[0]: unknown field name \"seqence\"");
    j = builtin();
    j["fields"][2]["scale"] = 2;
    EXPECT_REFUSED(j, "fields[2] \"gyro_count\": a counter takes no scale or add");
    j = builtin();
    j["fields"][5]["bits"] = 12;
    EXPECT_REFUSED(j, "fields[5] \"temperature\".bits: only counters wrap at a width");
    j = builtin();
    j["fields"][0]["bits"] = 40;
    EXPECT_REFUSED(j, "fields[0] \"sequence\".bits: 40 is outside 2..32");
    j = builtin();
    j["fields"][1].erase("scale");
    EXPECT_REFUSED(j, "fields[1] \"time\": missing \"scale\"");
}

TEST(FrameProfile, BadFraming) {
    Json j = builtin();
    j["framing"]["sync"] = "A5 5";
    EXPECT_REFUSED(j, "framing.sync: expected hex bytes");
    j = builtin();
    j["framing"]["length"] = 2000;
    EXPECT_REFUSED(j, "framing.length: 2000 is outside 1..1024");
    j = builtin();
    j["framing"].erase("length");
    EXPECT_REFUSED(j, "framing: missing \"length\" (or \"length_field\")");
    j = builtin();
    j["framing"]["length_field"] = {{"offset", 4}, {"type", "u16"}};
    EXPECT_REFUSED(j, "framing: give \"length\" or \"length_field\", not both");
    j = builtin();
    j["framing"].erase("length");
    j["framing"]["length_field"] = {{"offset", 4}, {"type", "float32"}};
    j["framing"]["min_length"] = 36;
    j["framing"]["max_length"] = 36;
    EXPECT_REFUSED(j, "framing.length_field.type: a length is u8 or u16");
    j["framing"]["length_field"]["type"] = "u16";
    j["framing"]["length_field"]["offset"] = 6;
    EXPECT_REFUSED(j, "\"sequence\": bytes 6..9 overlap the length field (bytes 6..7)");
}

TEST(FrameProfile, BadFlagBitsAndCommands) {
    Json j = builtin();
    j["flag_bits"] = {{"index", 16}};
    EXPECT_REFUSED(j, "flag_bits.index: 16 is outside 0..15");
    j["flag_bits"] = {{"idx", 1}};
    EXPECT_REFUSED(j, "flag_bits: unknown key \"idx\"");
    j = builtin();
    j["commands"] = {{"start", "GO\nNOW"}};
    EXPECT_REFUSED(j, "commands: a command is one line");
}

TEST(FrameProfile, LineForm) {
    Json j = {
        {"format", "northfinder-frame-profile"},
        {"version", 1},
        {"name", "text board"},
        {"form", "line"},
        {"line", {{"prefix", "$G,"}, {"separator", ","}, {"columns", 4}}},
        {"fields",
         {{{"name", "sequence"}, {"column", 0}, {"type", "u32"}},
          {{"name", "gyro_increment"}, {"column", 1}, {"type", "i32"}},
          {{"name", "encoder_angle"}, {"column", 2}, {"type", "float64"}, {"scale", 0.017453292519943295}}}},
        {"board", {{"counts_per_turn", 360000}, {"scale_factor_arcsec_per_pulse", 0.5}, {"sample_rate_hz", 100}}}};
    FrameProfile p;
    ASSERT_EQ(parseFrameProfile(j.dump(), p), "");
    EXPECT_EQ(p.form, FrameForm::Line);
    EXPECT_EQ(p.columns, 4u);
    j["fields"][2]["column"] = 4;
    EXPECT_REFUSED(j, "fields[2] \"encoder_angle\".column: column 4 is beyond the line's 4 columns");
    j["fields"][2]["column"] = 1;
    EXPECT_REFUSED(j, "column 1 is also \"gyro_increment\"");
    j["fields"][2]["column"] = 2;
    j["framing"] = {{"sync", "AA"}, {"length", 10}};
    EXPECT_REFUSED(j, "framing: only for \"form\": \"binary\"");
    j.erase("framing");
    j["line"]["separator"] = ";;";
    EXPECT_REFUSED(j, "line.separator: must be one character");
}

}  // namespace
