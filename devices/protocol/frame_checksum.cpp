#include "devices/protocol/frame_checksum.h"

#include <algorithm>
#include <cctype>

#include "core/little_endian.h"

namespace nf::protocol {
namespace {

std::uint32_t reflect(std::uint32_t v, unsigned width) {
    std::uint32_t r = 0;
    for (unsigned i = 0; i < width; ++i)
        if (v & (1u << i)) r |= 1u << (width - 1 - i);
    return r;
}

std::uint32_t widthMask(unsigned width) { return width >= 32 ? 0xFFFFFFFFu : (1u << width) - 1u; }

constexpr std::uint32_t loadBe32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
           static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

bool sameName(std::string_view a, std::string_view b) {
    return std::ranges::equal(a, b, [](char x, char y) { return std::toupper(static_cast<unsigned char>(x)) == y; });
}

}  // namespace

std::optional<CrcParameters> crcPreset(std::string_view name) {
    struct Preset {
        std::string_view name;
        CrcParameters p;
    };
    static constexpr Preset kPresets[] = {
        {"CRC-16/CCITT-FALSE", {16, 0x1021, 0xFFFF, false, false, 0}},
        {"CRC-16/MODBUS", {16, 0x8005, 0xFFFF, true, true, 0}},
        {"CRC-16/XMODEM", {16, 0x1021, 0x0000, false, false, 0}},
        {"CRC-32", {32, 0x04C11DB7, 0xFFFFFFFF, true, true, 0xFFFFFFFF}},
    };
    for (const Preset& preset : kPresets)
        if (sameName(name, preset.name)) return preset.p;
    return std::nullopt;
}

std::string validateCrcParameters(const CrcParameters& p) {
    if (p.width < 8 || p.width > 32) return "width must be 8 to 32 bits, not " + std::to_string(p.width);
    const std::uint32_t mask = widthMask(p.width);
    if ((p.poly & ~mask) || (p.init & ~mask) || (p.xorout & ~mask))
        return "poly, init and xorout must fit in " + std::to_string(p.width) + " bits";
    if ((p.poly & 1u) == 0) return "poly must be odd (its x^0 term is always set)";
    return {};
}

FrameChecksum FrameChecksum::crc(const CrcParameters& p) {
    FrameChecksum c;
    c.kind_ = ChecksumKind::Crc;
    c.params_ = p;
    c.valueBytes_ = (p.width + 7) / 8;
    c.reflectResult_ = p.refin != p.refout;
    if (p.refin) {
        const std::uint32_t poly = reflect(p.poly, p.width);
        c.start_ = reflect(p.init, p.width);
        for (std::uint32_t b = 0; b < 256; ++b) {
            std::uint32_t r = b;
            for (int bit = 0; bit < 8; ++bit) r = (r & 1u) ? (r >> 1) ^ poly : r >> 1;
            c.table_[0][b] = r;
        }
        for (std::size_t j = 1; j < 8; ++j)
            for (std::size_t b = 0; b < 256; ++b)
                c.table_[j][b] = (c.table_[j - 1][b] >> 8) ^ c.table_[0][c.table_[j - 1][b] & 0xFFu];
    } else {
        const unsigned shift = 32 - p.width;
        const std::uint32_t poly = p.poly << shift;
        c.start_ = p.init << shift;
        for (std::uint32_t b = 0; b < 256; ++b) {
            std::uint32_t r = b << 24;
            for (int bit = 0; bit < 8; ++bit) r = (r & 0x80000000u) ? (r << 1) ^ poly : r << 1;
            c.table_[0][b] = r;
        }
        for (std::size_t j = 1; j < 8; ++j)
            for (std::size_t b = 0; b < 256; ++b)
                c.table_[j][b] = (c.table_[j - 1][b] << 8) ^ c.table_[0][c.table_[j - 1][b] >> 24];
    }
    return c;
}

FrameChecksum FrameChecksum::xor8() {
    FrameChecksum c;
    c.kind_ = ChecksumKind::Xor8;
    c.valueBytes_ = 1;
    return c;
}

FrameChecksum FrameChecksum::sum8() {
    FrameChecksum c;
    c.kind_ = ChecksumKind::Sum8;
    c.valueBytes_ = 1;
    return c;
}

std::uint32_t FrameChecksum::compute(const std::uint8_t* p, std::size_t n) const {
    switch (kind_) {
    case ChecksumKind::None: return 0;
    case ChecksumKind::Xor8: {
        std::uint8_t x = 0;
        for (std::size_t i = 0; i < n; ++i) x ^= p[i];
        return x;
    }
    case ChecksumKind::Sum8: {
        std::uint8_t s = 0;
        for (std::size_t i = 0; i < n; ++i) s = static_cast<std::uint8_t>(s + p[i]);
        return s;
    }
    case ChecksumKind::Crc: break;
    }
    std::uint32_t r = params_.refin ? crcReflected(p, n) : crcMsbFirst(p, n) >> (32 - params_.width);
    if (reflectResult_) r = reflect(r, params_.width);
    return (r ^ params_.xorout) & widthMask(params_.width);
}

// The register holds the CRC right-aligned; 4 bytes fold into it and 4 more are looked up
// independently, each table entry being a byte followed by j zero bytes.
std::uint32_t FrameChecksum::crcReflected(const std::uint8_t* p, std::size_t n) const {
    const Table& t = table_;
    std::uint32_t r = start_;
    while (n >= 8) {
        r ^= loadLe32(p);
        r = t[7][r & 0xFFu] ^ t[6][(r >> 8) & 0xFFu] ^ t[5][(r >> 16) & 0xFFu] ^ t[4][r >> 24] ^ t[3][p[4]] ^
            t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
        p += 8;
        n -= 8;
    }
    while (n-- > 0) r = (r >> 8) ^ t[0][(r ^ *p++) & 0xFFu];
    return r;
}

// The register holds the CRC left-aligned in 32 bits (the caller shifts the result down).
std::uint32_t FrameChecksum::crcMsbFirst(const std::uint8_t* p, std::size_t n) const {
    const Table& t = table_;
    std::uint32_t r = start_;
    while (n >= 8) {
        r ^= loadBe32(p);
        r = t[7][r >> 24] ^ t[6][(r >> 16) & 0xFFu] ^ t[5][(r >> 8) & 0xFFu] ^ t[4][r & 0xFFu] ^ t[3][p[4]] ^
            t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
        p += 8;
        n -= 8;
    }
    while (n-- > 0) r = (r << 8) ^ t[0][(r >> 24) ^ *p++];
    return r;
}

}  // namespace nf::protocol
