// Table-driven checksums for the file formats and wire protocols.
//
//  * CRC-32 (IEEE 802.3 / zlib / PNG): reflected, polynomial 0xEDB88320, init and xorout
//    0xFFFFFFFF. Check value crc32("123456789") = 0xCBF43926.
//  * CRC-16/CCITT-FALSE: polynomial 0x1021, init 0xFFFF, not reflected, no xorout.
//    Check value crc16Ccitt("123456789") = 0x29B1.
//
// Incremental use follows zlib's convention so that pieces chain without the caller
// handling the pre/post inversion:
//     std::uint32_t c = kCrc32Init;            // 0
//     c = crc32Update(c, a, na);
//     c = crc32Update(c, b, nb);               // == crc32(a+b)
// CRC-16/CCITT-FALSE has no output inversion, so its running value is the register itself:
//     std::uint16_t c = kCrc16CcittInit;       // 0xFFFF
//     c = crc16CcittUpdate(c, a, na);          // == crc16Ccitt(a) when done
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace nf {

inline constexpr std::uint32_t kCrc32Init = 0x00000000u;
inline constexpr std::uint16_t kCrc16CcittInit = 0xFFFFu;

/// Continue a CRC-32 over `size` more bytes; `crc` is a previous result (or kCrc32Init).
std::uint32_t crc32Update(std::uint32_t crc, const void* data, std::size_t size);
/// CRC-32 of one buffer.
std::uint32_t crc32(const void* data, std::size_t size);
std::uint32_t crc32(std::span<const std::byte> data);

/// Continue a CRC-16/CCITT-FALSE; `crc` is a previous result (or kCrc16CcittInit).
std::uint16_t crc16CcittUpdate(std::uint16_t crc, const void* data, std::size_t size);
/// CRC-16/CCITT-FALSE of one buffer.
std::uint16_t crc16Ccitt(const void* data, std::size_t size);
std::uint16_t crc16Ccitt(std::span<const std::byte> data);

}  // namespace nf
