// The 32-byte little-endian record of one Sample: the payload of the .nfr sample blocks and of
// the archive's chunks (byte layout: docs/recording-format.md). One codec for both, so that an
// exported recording and the archive keep the same bytes.
#pragma once

#include <cstddef>
#include <span>

#include "core/sample.h"

namespace nf {

inline constexpr std::size_t kSampleRecordBytes = 32;

/// Writes samples.size() records to `out` (samples.size() * kSampleRecordBytes bytes).
void encodeSampleRecords(std::span<const Sample> samples, unsigned char* out);
/// Reads out.size() records from `in`.
void decodeSampleRecords(const unsigned char* in, std::span<Sample> out);

}  // namespace nf
