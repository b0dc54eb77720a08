#include "core/recording/sample_record.h"

#include <bit>
#include <cstring>

#include "core/little_endian.h"

namespace nf {

// On a little-endian host struct Sample is the record byte for byte, so a block is one
// memcpy; the asserts make sure a change to Sample cannot silently change the stored layout.
static_assert(sizeof(Sample) == kSampleRecordBytes);
static_assert(offsetof(Sample, sequence) == 0 && offsetof(Sample, time_us) == 4 && offsetof(Sample, gyro_count) == 8 &&
              offsetof(Sample, encoder_count) == 12 && offsetof(Sample, flags) == 16 &&
              offsetof(Sample, reserved) == 18 && offsetof(Sample, temperature_c) == 20 &&
              offsetof(Sample, tilt_x_rad) == 24 && offsetof(Sample, tilt_y_rad) == 28);

void encodeSampleRecords(std::span<const Sample> samples, unsigned char* out) {
    if constexpr (std::endian::native == std::endian::little) {
        if (!samples.empty()) std::memcpy(out, samples.data(), samples.size_bytes());
        return;
    }
    for (const Sample& s : samples) {
        storeLe32(out + 0, s.sequence);
        storeLe32(out + 4, s.time_us);
        storeLe32(out + 8, s.gyro_count);
        storeLe32(out + 12, s.encoder_count);
        storeLe16(out + 16, s.flags);
        storeLe16(out + 18, s.reserved);
        storeLe32(out + 20, std::bit_cast<std::uint32_t>(s.temperature_c));
        storeLe32(out + 24, std::bit_cast<std::uint32_t>(s.tilt_x_rad));
        storeLe32(out + 28, std::bit_cast<std::uint32_t>(s.tilt_y_rad));
        out += kSampleRecordBytes;
    }
}

void decodeSampleRecords(const unsigned char* in, std::span<Sample> out) {
    if constexpr (std::endian::native == std::endian::little) {
        if (!out.empty()) std::memcpy(out.data(), in, out.size_bytes());
        return;
    }
    for (Sample& s : out) {
        s.sequence = loadLe32(in + 0);
        s.time_us = loadLe32(in + 4);
        s.gyro_count = loadLe32(in + 8);
        s.encoder_count = loadLe32(in + 12);
        s.flags = loadLe16(in + 16);
        s.reserved = loadLe16(in + 18);
        s.temperature_c = std::bit_cast<float>(loadLe32(in + 20));
        s.tilt_x_rad = std::bit_cast<float>(loadLe32(in + 24));
        s.tilt_y_rad = std::bit_cast<float>(loadLe32(in + 28));
        in += kSampleRecordBytes;
    }
}

}  // namespace nf
