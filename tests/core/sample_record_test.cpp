// The one codec of the 32-byte sample record and the little-endian helpers under it, checked
// against bytes written out by hand from docs/recording-format.md (not against themselves).
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "core/little_endian.h"
#include "core/recording/sample_record.h"

namespace nf {
namespace {

TEST(LittleEndian, LoadsAndStoresLeastSignificantByteFirst) {
    const unsigned char bytes[8] = {0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x07, 0x88};
    EXPECT_EQ(loadLe16(bytes), 0x0201u);
    EXPECT_EQ(loadLe32(bytes), 0x04030201u);
    EXPECT_EQ(loadLe64(bytes), 0x8807060504030201ull);

    std::array<unsigned char, 8> out{};
    storeLe16(out.data(), 0xA1B2u);
    EXPECT_EQ(out[0], 0xB2);
    EXPECT_EQ(out[1], 0xA1);
    storeLe32(out.data(), 0xDEADBEEFu);
    EXPECT_EQ(out, (std::array<unsigned char, 8>{0xEF, 0xBE, 0xAD, 0xDE, 0, 0, 0, 0}));
    storeLe64(out.data(), 0x0102030405060708ull);
    EXPECT_EQ(out, (std::array<unsigned char, 8>{8, 7, 6, 5, 4, 3, 2, 1}));
    static_assert(loadLe32(std::array<unsigned char, 4>{0x78, 0x56, 0x34, 0x12}.data()) == 0x12345678u);
}

TEST(SampleRecord, EncodesTheDocumentedLayout) {
    Sample s;
    s.sequence = 0x01020304u;
    s.time_us = 0x11121314u;
    s.gyro_count = 0xFFFFFFFEu;
    s.encoder_count = 0x00ABCDEFu;
    s.flags = 0x0102u;
    s.reserved = 0xA0B0u;
    s.temperature_c = 1.0f;  // IEEE 754 0x3F800000
    s.tilt_x_rad = -2.0f;    // 0xC0000000
    s.tilt_y_rad = 0.5f;     // 0x3F000000
    const std::array<unsigned char, kSampleRecordBytes> expected = {
        0x04, 0x03, 0x02, 0x01, 0x14, 0x13, 0x12, 0x11, 0xFE, 0xFF, 0xFF, 0xFF, 0xEF, 0xCD, 0xAB, 0x00,
        0x02, 0x01, 0xB0, 0xA0, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0, 0x00, 0x00, 0x00, 0x3F};
    std::array<unsigned char, kSampleRecordBytes> bytes{};
    encodeSampleRecords({&s, 1}, bytes.data());
    EXPECT_EQ(bytes, expected);

    Sample back;
    decodeSampleRecords(expected.data(), {&back, 1});
    EXPECT_EQ(back.sequence, s.sequence);
    EXPECT_EQ(back.time_us, s.time_us);
    EXPECT_EQ(back.gyro_count, s.gyro_count);
    EXPECT_EQ(back.encoder_count, s.encoder_count);
    EXPECT_EQ(back.flags, s.flags);
    EXPECT_EQ(back.reserved, s.reserved);
    EXPECT_EQ(back.temperature_c, 1.0f);
    EXPECT_EQ(back.tilt_x_rad, -2.0f);
    EXPECT_EQ(back.tilt_y_rad, 0.5f);
}

TEST(SampleRecord, ManyRecordsFollowEachOther) {
    std::vector<Sample> in(5);
    for (std::size_t i = 0; i < in.size(); ++i) in[i].sequence = static_cast<std::uint32_t>(100 + i);
    std::vector<unsigned char> bytes(in.size() * kSampleRecordBytes);
    encodeSampleRecords(in, bytes.data());
    for (std::size_t i = 0; i < in.size(); ++i) EXPECT_EQ(loadLe32(bytes.data() + i * kSampleRecordBytes), 100 + i);
    std::vector<Sample> out(in.size());
    decodeSampleRecords(bytes.data(), out);
    for (std::size_t i = 0; i < in.size(); ++i) EXPECT_EQ(out[i].sequence, in[i].sequence);
}

}  // namespace
}  // namespace nf
