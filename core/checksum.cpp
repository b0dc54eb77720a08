#include "core/checksum.h"

#include "core/little_endian.h"

#include <array>

namespace nf {
namespace {

constexpr std::uint32_t kCrc32Poly = 0xEDB88320u;
constexpr std::uint16_t kCrc16Poly = 0x1021u;

// Slicing-by-8: table[0] is the classic byte table; table[j][b] is the CRC of byte b
// followed by j zero bytes, which lets the loop fold 8 input bytes per step. Recordings
// are checksummed in full on every read, so the 3-4x over a byte-wise loop is worth it.
using Crc32Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Crc32Tables makeCrc32Tables() {
    Crc32Tables t{};
    for (std::uint32_t b = 0; b < 256; ++b) {
        std::uint32_t c = b;
        for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? (c >> 1) ^ kCrc32Poly : c >> 1;
        t[0][b] = c;
    }
    for (std::size_t j = 1; j < t.size(); ++j)
        for (std::size_t b = 0; b < 256; ++b) t[j][b] = (t[j - 1][b] >> 8) ^ t[0][t[j - 1][b] & 0xFFu];
    return t;
}

// The same for the MSB-first CRC-16: table[j][b] is the register after byte b followed by j
// zero bytes. The gyro decoder checks one CRC per 36-byte frame at tens of millions of frames
// a second, so its 8 independent lookups per step matter there.
using Crc16Tables = std::array<std::array<std::uint16_t, 256>, 8>;

constexpr Crc16Tables makeCrc16Tables() {
    Crc16Tables t{};
    for (std::uint32_t b = 0; b < 256; ++b) {
        auto c = static_cast<std::uint16_t>(b << 8);
        for (int bit = 0; bit < 8; ++bit)
            c = static_cast<std::uint16_t>((c & 0x8000u) ? (c << 1) ^ kCrc16Poly : c << 1);
        t[0][b] = c;
    }
    for (std::size_t j = 1; j < t.size(); ++j)
        for (std::size_t b = 0; b < 256; ++b)
            t[j][b] = static_cast<std::uint16_t>((t[j - 1][b] << 8) ^ t[0][t[j - 1][b] >> 8]);
    return t;
}

constexpr Crc32Tables kCrc32 = makeCrc32Tables();
constexpr Crc16Tables kCrc16 = makeCrc16Tables();

static_assert(kCrc32[0][1] == 0x77073096u, "CRC-32 table");
static_assert(kCrc16[0][1] == 0x1021u, "CRC-16 table");

std::uint32_t crc32Register(std::uint32_t c, const unsigned char* p, std::size_t n) {
    while (n >= 8) {
        const std::uint32_t lo = loadLe32(p) ^ c;
        const std::uint32_t hi = loadLe32(p + 4);
        c = kCrc32[7][lo & 0xFFu] ^ kCrc32[6][(lo >> 8) & 0xFFu] ^ kCrc32[5][(lo >> 16) & 0xFFu] ^ kCrc32[4][lo >> 24] ^
            kCrc32[3][hi & 0xFFu] ^ kCrc32[2][(hi >> 8) & 0xFFu] ^ kCrc32[1][(hi >> 16) & 0xFFu] ^ kCrc32[0][hi >> 24];
        p += 8;
        n -= 8;
    }
    while (n-- > 0) c = (c >> 8) ^ kCrc32[0][(c ^ *p++) & 0xFFu];
    return c;
}

}  // namespace

std::uint32_t crc32Update(std::uint32_t crc, const void* data, std::size_t size) {
    if (size == 0) return crc;
    return ~crc32Register(~crc, static_cast<const unsigned char*>(data), size);
}

std::uint32_t crc32(const void* data, std::size_t size) { return crc32Update(kCrc32Init, data, size); }

std::uint32_t crc32(std::span<const std::byte> data) { return crc32(data.data(), data.size()); }

std::uint16_t crc16CcittUpdate(std::uint16_t crc, const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    while (size >= 8) {
        crc = static_cast<std::uint16_t>(kCrc16[7][(crc >> 8) ^ p[0]] ^ kCrc16[6][(crc & 0xFFu) ^ p[1]] ^
                                         kCrc16[5][p[2]] ^ kCrc16[4][p[3]] ^ kCrc16[3][p[4]] ^ kCrc16[2][p[5]] ^
                                         kCrc16[1][p[6]] ^ kCrc16[0][p[7]]);
        p += 8;
        size -= 8;
    }
    while (size-- > 0) crc = static_cast<std::uint16_t>((crc << 8) ^ kCrc16[0][(crc >> 8) ^ *p++]);
    return crc;
}

std::uint16_t crc16Ccitt(const void* data, std::size_t size) { return crc16CcittUpdate(kCrc16CcittInit, data, size); }

std::uint16_t crc16Ccitt(std::span<const std::byte> data) { return crc16Ccitt(data.data(), data.size()); }

}  // namespace nf
