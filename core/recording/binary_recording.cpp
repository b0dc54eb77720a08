#include "core/recording/binary_recording.h"

#include "core/atomic_file.h"
#include "core/recording/regular_file.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cinttypes>
#include <cstring>
#include <filesystem>

#include "core/checksum.h"
#include "core/little_endian.h"
#include "core/recording/header_json.h"
#include "core/recording/sample_record.h"

namespace nf {
namespace {

// ---- the byte layout (docs/recording-format.md) ------------------------------------------

constexpr std::array<unsigned char, 8> kFileMagic = {'N', 'F', 'R', 'E', 'C', '\r', '\n', 0x1A};
constexpr std::array<unsigned char, 4> kBlockMagic = {'N', 'F', 'B', 'K'};
constexpr std::uint16_t kFormatVersion = 1;
constexpr std::size_t kFixedHeaderBytes = 8 + 2 + 2 + 4;  // magic, version, flags, JSON length
constexpr std::size_t kCrcBytes = 4;
// A length field is never trusted for an allocation: a header is a few KiB of JSON.
constexpr std::uint32_t kMaxHeaderJsonBytes = 1u << 20;
constexpr std::size_t kBlockHeaderBytes = 4 + 4 + 8 + 4;  // magic, count, first index, CRC
constexpr std::size_t kSampleBytes = kSampleRecordBytes;
constexpr std::size_t kMaxBlockBytes = kBlockHeaderBytes + BinaryRecordingWriter::kBlockSamples * kSampleBytes;

std::string systemError(const std::string& path, const char* what) {
    return path + ": " + what + ": " + std::strerror(errno);
}

std::string hex32(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%08" PRIX32, v);
    return buf;
}

/// Reads exactly n bytes unless the file ends; returns how many were read.
std::size_t readUpTo(std::FILE* f, unsigned char* p, std::size_t n) { return std::fread(p, 1, n, f); }

}  // namespace

// ---- writer ------------------------------------------------------------------------------

BinaryRecordingWriter::BinaryRecordingWriter() = default;

BinaryRecordingWriter::~BinaryRecordingWriter() { abandon(); }

void BinaryRecordingWriter::abandon() {
    if (!file_) return;
    std::fclose(file_);
    file_ = nullptr;
    abandonFile(stagingPath_, path_);
}

std::string BinaryRecordingWriter::open(const std::string& path, const RecordingHeader& header) {
    abandon();
    const std::string json = headerToJson(header);
    if (json.size() > kMaxHeaderJsonBytes)
        return path + ": header JSON is " + std::to_string(json.size()) + " bytes, above the 1 MiB limit";

    std::vector<unsigned char> bytes(kFixedHeaderBytes + json.size() + kCrcBytes);
    std::copy(kFileMagic.begin(), kFileMagic.end(), bytes.begin());
    storeLe16(&bytes[8], kFormatVersion);
    storeLe16(&bytes[10], 0);
    storeLe32(&bytes[12], static_cast<std::uint32_t>(json.size()));
    std::memcpy(&bytes[kFixedHeaderBytes], json.data(), json.size());
    const std::size_t crcAt = kFixedHeaderBytes + json.size();
    storeLe32(&bytes[crcAt], crc32(bytes.data(), crcAt));

    std::string refused;
    stagingPath_ = stagingPathFor(path, &refused);
    if (stagingPath_.empty()) return refused;
    file_ = std::fopen(stagingPath_.c_str(), "wb");
    if (!file_) return systemError(path, "cannot create");
    path_ = path;
    error_.clear();
    written_ = 0;
    pending_.clear();
    pending_.reserve(kBlockSamples);
    staging_.resize(kMaxBlockBytes);
    // The header goes to disk at once: an empty recording is a valid recording.
    if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() || std::fflush(file_) != 0) {
        std::string error = systemError(path, "write failed");
        std::fclose(file_);
        file_ = nullptr;
        abandonFile(stagingPath_, path_);
        return error;
    }
    return {};
}

std::string BinaryRecordingWriter::append(std::span<const Sample> samples) {
    if (!file_) return "recording is not open";
    if (!error_.empty()) return error_;
    while (!samples.empty()) {
        // Whole blocks bypass the pending buffer when it is empty: the common bulk case.
        if (pending_.empty() && samples.size() >= kBlockSamples) {
            if (std::string e = writeBlock(samples.data(), kBlockSamples); !e.empty()) return e;
            samples = samples.subspan(kBlockSamples);
            continue;
        }
        const std::size_t take = std::min<std::size_t>(kBlockSamples - pending_.size(), samples.size());
        pending_.insert(pending_.end(), samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(take));
        samples = samples.subspan(take);
        if (pending_.size() == kBlockSamples) {
            std::string e = writeBlock(pending_.data(), kBlockSamples);
            pending_.clear();
            if (!e.empty()) return e;
        }
    }
    return {};
}

std::string BinaryRecordingWriter::flush() {
    if (!file_) return "recording is not open";
    if (!pending_.empty()) {
        std::string e = writeBlock(pending_.data(), static_cast<std::uint32_t>(pending_.size()));
        pending_.clear();
        if (!e.empty()) return e;
    }
    if (std::fflush(file_) != 0) return error_ = systemError(path_, "write failed");
    return {};
}

std::string BinaryRecordingWriter::close() {
    if (!file_) return {};
    std::string error = error_.empty() ? flush() : error_;
    if (std::fclose(file_) != 0 && error.empty()) error = systemError(path_, "close failed");
    file_ = nullptr;
    if (error.empty()) error = commitFile(stagingPath_, path_);
    else abandonFile(stagingPath_, path_);
    return error;
}

std::string BinaryRecordingWriter::writeBlock(const Sample* samples, std::uint32_t count) {
    unsigned char* p = staging_.data();
    unsigned char* payload = p + kBlockHeaderBytes;
    encodeSampleRecords({samples, count}, payload);
    const std::size_t payloadBytes = std::size_t{count} * kSampleBytes;
    std::copy(kBlockMagic.begin(), kBlockMagic.end(), p);
    storeLe32(p + 4, count);
    storeLe64(p + 8, written_);
    storeLe32(p + 16, crc32(payload, payloadBytes));
    const std::size_t total = kBlockHeaderBytes + payloadBytes;
    if (std::fwrite(p, 1, total, file_) != total) return error_ = systemError(path_, "write failed");
    written_ += count;
    return {};
}

// ---- reader ------------------------------------------------------------------------------

BinaryRecordingReader::BinaryRecordingReader() = default;

BinaryRecordingReader::~BinaryRecordingReader() {
    if (file_) std::fclose(file_);
}

std::string BinaryRecordingReader::open(const std::string& path) {
    if (file_) std::fclose(file_);
    file_ = nullptr;
    header_ = RecordingHeader{};
    error_.clear();
    truncated_ = false;
    samplesRead_ = 0;
    blockIndex_ = 0;
    done_ = true;  // until the header has been accepted
    path_ = path;

    if (std::string e = notARegularFile(path); !e.empty()) return error_ = e;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return systemError(path, "cannot open");
    const auto fail = [&](const std::string& why) {
        std::fclose(f);
        return path + ": " + why;
    };

    std::array<unsigned char, kFixedHeaderBytes> fixed{};
    const std::size_t got = readUpTo(f, fixed.data(), fixed.size());
    if (std::ferror(f)) return fail(std::string("read error: ") + std::strerror(errno));
    // Compare only what is there, so that a short file with the right start is reported as
    // truncated rather than as foreign.
    const std::size_t magicSeen = std::min(got, kFileMagic.size());
    if (got == 0 ||
        !std::equal(kFileMagic.begin(), kFileMagic.begin() + static_cast<std::ptrdiff_t>(magicSeen), fixed.begin()))
        return fail("not a northfinder recording (bad magic)");
    if (got < fixed.size()) return fail("file ends inside the file header");

    const std::uint16_t version = loadLe16(&fixed[8]);
    const std::uint16_t flags = loadLe16(&fixed[10]);
    const std::uint32_t jsonBytes = loadLe32(&fixed[12]);
    if (version != kFormatVersion)
        return fail("unsupported format version " + std::to_string(version) + " (this program reads version " +
                    std::to_string(kFormatVersion) + ")");
    if (flags != 0) return fail("unsupported header flags " + hex32(flags));
    if (jsonBytes > kMaxHeaderJsonBytes)
        return fail("header length " + std::to_string(jsonBytes) + " exceeds the 1 MiB limit");

    std::vector<unsigned char> rest(jsonBytes + kCrcBytes);
    if (readUpTo(f, rest.data(), rest.size()) != rest.size()) {
        if (std::ferror(f)) return fail(std::string("read error: ") + std::strerror(errno));
        return fail("file ends inside the file header");
    }
    const std::uint32_t stored = loadLe32(&rest[jsonBytes]);
    const std::uint32_t computed = crc32Update(crc32(fixed.data(), fixed.size()), rest.data(), jsonBytes);
    if (stored != computed)
        return fail("header checksum mismatch (stored " + hex32(stored) + ", computed " + hex32(computed) + ")");

    const std::string json(reinterpret_cast<const char*>(rest.data()), jsonBytes);
    if (std::string e = headerFromJson(json, header_); !e.empty()) {
        header_ = RecordingHeader{};
        return fail("header: " + e);
    }

    file_ = f;
    offset_ = kFixedHeaderBytes + jsonBytes + kCrcBytes;
    buffer_.resize(kMaxBlockBytes);
    done_ = false;
    return {};
}

bool BinaryRecordingReader::readBlock(std::vector<Sample>& out) {
    out.clear();
    if (done_ || !file_) return false;
    done_ = true;  // every early return below ends the data; reset only on success

    const auto fail = [&](const std::string& why) {
        error_ = path_ + ": block " + std::to_string(blockIndex_) + " at byte offset " + std::to_string(offset_) +
                 ": " + why;
        return false;
    };
    const auto readError = [&] { return fail(std::string("read error: ") + std::strerror(errno)); };

    unsigned char* head = buffer_.data();
    const std::size_t got = readUpTo(file_, head, kBlockHeaderBytes);
    if (std::ferror(file_)) return readError();
    if (got == 0) return false;  // clean end
    if (got < kBlockHeaderBytes) {
        truncated_ = true;
        return false;
    }
    if (!std::equal(kBlockMagic.begin(), kBlockMagic.end(), head)) return fail("bad block magic");
    const std::uint32_t count = loadLe32(head + 4);
    if (count == 0 || count > BinaryRecordingWriter::kBlockSamples)
        return fail("sample count " + std::to_string(count) + " outside 1.." +
                    std::to_string(BinaryRecordingWriter::kBlockSamples));

    unsigned char* payload = head + kBlockHeaderBytes;
    const std::size_t payloadBytes = std::size_t{count} * kSampleBytes;
    if (readUpTo(file_, payload, payloadBytes) != payloadBytes) {
        if (std::ferror(file_)) return readError();
        truncated_ = true;
        return false;
    }
    const std::uint64_t first = loadLe64(head + 8);
    if (first != samplesRead_)
        return fail("first sample index " + std::to_string(first) + ", expected " + std::to_string(samplesRead_));
    const std::uint32_t stored = loadLe32(head + 16);
    const std::uint32_t computed = crc32(payload, payloadBytes);
    if (stored != computed)
        return fail("payload checksum mismatch (stored " + hex32(stored) + ", computed " + hex32(computed) + ")");

    out.resize(count);
    decodeSampleRecords(payload, out);
    samplesRead_ += count;
    ++blockIndex_;
    offset_ += kBlockHeaderBytes + payloadBytes;
    done_ = false;
    return true;
}

// ---- whole-file helpers ------------------------------------------------------------------

std::string readBinaryRecording(const std::string& path, RecordingHeader& header, std::vector<Sample>& samples,
                                bool* truncated) {
    BinaryRecordingReader reader;
    samples.clear();
    if (truncated) *truncated = false;
    if (std::string e = reader.open(path); !e.empty()) return e;
    // Sized from the real file (an upper bound on its samples), never from a length field:
    // regrowing a 100 MB vector block by block would cost more than the reading itself.
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec) samples.reserve(static_cast<std::size_t>(bytes / kSampleBytes));
    std::vector<Sample> block;
    while (reader.readBlock(block)) samples.insert(samples.end(), block.begin(), block.end());
    if (!reader.error().empty()) {
        samples.clear();  // a partial result must not be mistaken for the recording
        return reader.error();
    }
    header = reader.header();
    if (truncated) *truncated = reader.truncated();
    return {};
}

std::string writeBinaryRecording(const std::string& path, const RecordingHeader& header,
                                 std::span<const Sample> samples) {
    BinaryRecordingWriter writer;
    if (std::string e = writer.open(path, header); !e.empty()) return e;
    if (std::string e = writer.append(samples); !e.empty()) return e;
    return writer.close();
}

}  // namespace nf
