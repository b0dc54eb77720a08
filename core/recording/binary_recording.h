// The .nfr binary recording: a versioned, checksummed header and a stream of CRC-protected
// sample blocks. Streamable: a writer appends and flushes whole blocks, so a recording that
// was interrupted (power loss, kill -9) is readable up to its last whole block.
// Byte layout: docs/recording-format.md.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/recording/recording_header.h"
#include "core/sample.h"

namespace nf {

/// Appends samples to a .nfr file. Not thread-safe. Every error is reported as a message.
class BinaryRecordingWriter {
public:
    BinaryRecordingWriter();
    ~BinaryRecordingWriter();  ///< without close(): abandon()
    BinaryRecordingWriter(const BinaryRecordingWriter&) = delete;
    BinaryRecordingWriter& operator=(const BinaryRecordingWriter&) = delete;

    /// Begin the file and write the header. Returns "" or an error message. The samples go to
    /// a temporary beside `path` that close() renames over it once everything is on disk
    /// (nf::commitFile): a failed or abandoned recording never leaves a partial file under the
    /// name, nor replaces an older one; a device or FIFO target is written in place.
    [[nodiscard]] std::string open(const std::string& path, const RecordingHeader& header);
    /// Buffer samples; full blocks (kBlockSamples) are written as they fill.
    [[nodiscard]] std::string append(std::span<const Sample> samples);
    /// Write the buffered partial block (if any) as a short block and fflush.
    [[nodiscard]] std::string flush();
    /// Finish: flush, close and put the file in place; after any failure the file is removed
    /// instead and the first error returned.
    [[nodiscard]] std::string close();
    /// Give up: close and remove the file, leaving the target as it was.
    void abandon();
    std::uint64_t samplesWritten() const { return written_; }
    /// Where the samples go until close() (the target itself for a device or FIFO).
    const std::string& stagingPath() const { return stagingPath_; }

    static constexpr std::uint32_t kBlockSamples = 4096;

private:
    [[nodiscard]] std::string writeBlock(const Sample* samples, std::uint32_t count);
    std::FILE* file_ = nullptr;
    std::vector<Sample> pending_;
    std::vector<unsigned char> staging_;  ///< one encoded block, reused
    std::uint64_t written_ = 0;
    std::string path_, stagingPath_;
    std::string error_;  ///< the first failure: close() then abandons the file
};

/// Reads a .nfr file block by block.
class BinaryRecordingReader {
public:
    BinaryRecordingReader();
    ~BinaryRecordingReader();
    BinaryRecordingReader(const BinaryRecordingReader&) = delete;
    BinaryRecordingReader& operator=(const BinaryRecordingReader&) = delete;

    /// Open and validate the header. Returns "" or a message naming the problem
    /// ("not a northfinder recording", "unsupported format version 7", "header checksum
    /// mismatch", ...). Nothing is read past the header yet.
    [[nodiscard]] std::string open(const std::string& path);
    const RecordingHeader& header() const { return header_; }

    /// Read the next whole block into `out` (cleared first). Returns false at the end of the
    /// data or on error; then error() tells which ("" at a clean end).
    /// A trailing partial block (interrupted recording) ends the data cleanly with
    /// truncated() == true. A block with a bad checksum or impossible length in the middle
    /// of the file is an error naming the block and byte offset.
    bool readBlock(std::vector<Sample>& out);
    const std::string& error() const { return error_; }
    bool truncated() const { return truncated_; }
    std::uint64_t samplesRead() const { return samplesRead_; }

private:
    std::FILE* file_ = nullptr;
    RecordingHeader header_;
    std::string error_;
    bool truncated_ = false;
    std::uint64_t samplesRead_ = 0;
    std::uint64_t blockIndex_ = 0;
    std::uint64_t offset_ = 0;  ///< byte offset of the next block
    bool done_ = false;         ///< end, truncation or error reached: readBlock stays false
    std::string path_;
    std::vector<unsigned char> buffer_;
};

/// Convenience: read a whole .nfr file. Returns "" or the error message.
[[nodiscard]] std::string readBinaryRecording(const std::string& path, RecordingHeader& header,
                                              std::vector<Sample>& samples, bool* truncated = nullptr);
/// Convenience: write a whole .nfr file.
[[nodiscard]] std::string writeBinaryRecording(const std::string& path, const RecordingHeader& header,
                                               std::span<const Sample> samples);

}  // namespace nf
