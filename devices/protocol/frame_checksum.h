// Checksums of acquisition-board frame profiles: any CRC of width 8..32 given in Rocksoft form
// (width, poly, init, refin, refout, xorout), with the usual ones by name, and the two simple
// sums XOR-8 and SUM-8. Plain C++20.
//
// A profile's CRC is computed once per frame, so it runs 8 bytes per step (slicing-by-8) from
// tables built when the profile is loaded; computing never allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace nf::protocol {

/// A CRC in the Rocksoft ("Painless guide") model. poly, init and xorout are given as the
/// unreflected width-bit values of the catalogues (reveng.sourceforge.io).
struct CrcParameters {
    unsigned width = 16;
    std::uint32_t poly = 0x1021;
    std::uint32_t init = 0xFFFF;
    bool refin = false;
    bool refout = false;
    std::uint32_t xorout = 0;
    bool operator==(const CrcParameters&) const = default;
};

/// The named CRCs a profile may give instead of parameters: "CRC-16/CCITT-FALSE",
/// "CRC-16/MODBUS", "CRC-16/XMODEM", "CRC-32" (case-insensitive); nullopt for other names.
std::optional<CrcParameters> crcPreset(std::string_view name);

/// "" or what is wrong with the parameters (width outside 8..32, a value wider than width).
[[nodiscard]] std::string validateCrcParameters(const CrcParameters& p);

enum class ChecksumKind : std::uint8_t { None, Crc, Xor8, Sum8 };

/// A ready-to-run checksum; build it with make() after validating the parameters.
class FrameChecksum {
public:
    static FrameChecksum none() { return FrameChecksum(); }
    static FrameChecksum crc(const CrcParameters& p);
    static FrameChecksum xor8();
    static FrameChecksum sum8();

    ChecksumKind kind() const { return kind_; }
    /// Bytes the value occupies in a frame: ceil(width / 8) for a CRC, 1 for the sums, 0 for none.
    std::size_t valueBytes() const { return valueBytes_; }
    const CrcParameters& parameters() const { return params_; }

    /// The checksum of p[0, n).
    std::uint32_t compute(const std::uint8_t* p, std::size_t n) const;

private:
    using Table = std::array<std::array<std::uint32_t, 256>, 8>;
    std::uint32_t crcReflected(const std::uint8_t* p, std::size_t n) const;
    std::uint32_t crcMsbFirst(const std::uint8_t* p, std::size_t n) const;

    ChecksumKind kind_ = ChecksumKind::None;
    std::size_t valueBytes_ = 0;
    CrcParameters params_;
    // Reflected CRCs run in a right-aligned register, the others left-aligned in 32 bits, so
    // that one byte-wise step (and its 8-byte form) serves every width.
    std::uint32_t start_ = 0;  ///< init in the running register's alignment
    bool reflectResult_ = false;
    Table table_{};
};

}  // namespace nf::protocol
