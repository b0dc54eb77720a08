// Runs the estimator over a recording file without holding it in memory: .nfr files block
// by block, CSV files in parallel chunks over a memory map (their normal equations are
// additive, so each chunk gets its own estimator and the chunks are merged in file order).
#pragma once

#include <optional>
#include <string>

#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/recording/csv_recording.h"
#include "core/recording/recording_header.h"
#include "core/residuals.h"
#include "core/result_quality.h"
#include "core/turntable_harmonics.h"

namespace nf {

enum class RecordingKind { Binary, Csv };

/// By extension (.nfr or .csv, case-insensitive); nullopt for anything else.
std::optional<RecordingKind> recordingKindOf(const std::string& path);

/// The header of a .nfr file (nothing is read for a CSV, which has none). "" or an error.
[[nodiscard]] std::string readRecordingHeaderOnly(const std::string& path, RecordingHeader& header);

struct PipelineRun {
    std::string error;                        ///< "" on success
    FindResult result;                        ///< with the requested options
    std::optional<FindResult> uncompensated;  ///< when compensation was requested
    LinkGapStats link;                        ///< sequence gaps (binary recordings)
    CsvReadResult csv;                        ///< CSV statistics (CSV recordings)
    bool truncated = false;                   ///< the binary recording ended in a partial block
    std::uint64_t epochs = 0;
    double firstTime_s = 0.0, lastTime_s = 0.0;
    QualityVerdict quality;  ///< the quality gate's verdict (gateRun)
    /// Encoder harmonics k >= 2 in the residuals (an uncalibrated turntable), of `result`'s
    /// data with its compensation.
    TurntableHarmonicsVerdict harmonics;
    std::optional<FindResult> rejected;  ///< the estimate the gate refused, for its figures
};

/// Judge run.result against the limits; a refused estimate is kept in run.rejected and
/// run.result is marked invalid with the reason.
void gateRun(PipelineRun& run, const Site& site, const Instrument& instrument, const QualityLimits& limits);

/// Estimate from a recording. `site`/`instrument` are what the estimator uses (the caller
/// merges the file header with its own overrides). `threads` applies to CSV parsing.
/// When options.compensation is not empty, the uncompensated estimate is computed in the
/// same pass.
PipelineRun runFinder(const std::string& path, const Site& site, const Instrument& instrument,
                      const EstimatorOptions& options, int threads);

/// Residuals of `run` (block means of `blockIncrements` increments), from a second pass over
/// the recording. "" or an error.
[[nodiscard]] std::string residualsOf(const std::string& path, const Site& site, const Instrument& instrument,
                                      const EstimatorOptions& options, const PipelineRun& run, int blockIncrements,
                                      std::vector<ResidualPoint>& out);

/// The same on epochs already in memory (simulated sessions). The caller guards them
/// (IncrementGuard) first and fills run.link.
PipelineRun runFinder(std::span<const Epoch> epochs, const Site& site, const Instrument& instrument,
                      const EstimatorOptions& options);

}  // namespace nf
