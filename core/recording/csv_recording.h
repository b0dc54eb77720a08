// CSV recordings with the documented header `time_s,angle_deg,pulses`:
//   time_s    sample instant, seconds (any origin, strictly increasing, at most
//             kCsvMaxGap_s between rows)
//   angle_deg measured table angle, degrees, wrapped to [0,360) or unwrapped
//   pulses    gyro pulses counted since the previous row (an integer; 0 on the first row)
// Numbers are C locale ('.' decimal point). Optional '#' comment lines may precede the
// header. Parameters a CSV cannot carry (latitude, tilt, scale factor...) come from the
// command line. Details: docs/recording-format.md.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <numbers>
#include <span>
#include <string>

#include "core/sample.h"

namespace nf {

/// The largest time step between two rows, s. A longer one is refused: across it the
/// wrapped angle is ambiguous and the gyro may have been switched off; record sessions
/// separately instead.
inline constexpr double kCsvMaxGap_s = 10.0;
/// The fastest table the reader accepts, rad/s (one turn a second, far above any turntable
/// that finds north), and the reading allowance of one angle step, rad (0.01 deg, about two
/// counts of a 2^16-count encoder). A step larger than kCsvMaxTableRate_rad_s * dt +
/// kCsvAngleReading_rad (modulo a turn, for wrapped angles) is an impossible jump.
inline constexpr double kCsvMaxTableRate_rad_s = 2.0 * std::numbers::pi;
inline constexpr double kCsvAngleReading_rad = 0.01 * std::numbers::pi / 180.0;

/// Receives parsed epochs of one chunk of the file, in file order, in batches.
class EpochSink {
public:
    virtual ~EpochSink() = default;
    virtual void consume(std::span<const Epoch> epochs) = 0;
};

struct CsvReadResult {
    std::string error;       ///< "" on success; else "file.csv:LINE: what is wrong"
    std::uint64_t rows = 0;  ///< data rows parsed
    double first_time_s = 0.0;
    double last_time_s = 0.0;
    double min_dt_s = 0.0;  ///< smallest and largest time step between consecutive rows
    double max_dt_s = 0.0;
    bool ok() const { return error.empty(); }
};

/// Parse a CSV recording with `threads` parallel chunks over a memory-mapped file, keeping
/// resident memory bounded (windows are unmapped once parsed). For each chunk k in
/// [0, chunks) makeSink(k) is called once (from the calling thread, before parsing starts);
/// that sink then receives, from one worker thread, the epochs of chunk k in order. The
/// first epoch delivered to chunk k > 0 is the LAST row of chunk k-1 (a seed, so that the
/// increment spanning the boundary is formed exactly once, by chunk k); its pulses field
/// must be ignored by the consumer, as for the first row of the file. The number of chunks
/// actually used may be smaller than `threads` for small files (returned via *chunksUsed).
/// On any error the first error in file order is returned, and the caller must discard
/// what the sinks received.
CsvReadResult readCsvRecording(const std::string& path, int threads,
                               const std::function<EpochSink*(int chunk)>& makeSink, int* chunksUsed = nullptr);

/// The first data row of a CSV recording (the line after the comments and the header), as
/// readCsvRecording() reads it; nothing when the file has no valid first row (readCsvRecording
/// says why). Lets every chunk of a parallel read share one reference angle and time origin.
std::optional<Epoch> readCsvFirstRow(const std::string& path);

/// Write epochs as CSV (header line, then one row per epoch, angle wrapped to [0,360)):
/// "%.6f,%.9f,%lld". Returns "" or an error message.
[[nodiscard]] std::string writeCsvRecording(const std::string& path, std::span<const Epoch> epochs);

}  // namespace nf
