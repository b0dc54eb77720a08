// Another look at a stored session, shared by the archive browser and `northfinder-cli
// archive`: the estimator run again over the raw samples with other options (stored as a new
// result; nothing is overwritten), and a session loaded for the reports and the browser with
// its convergence and residual plots recomputed from the raw samples.
//
// A result's options_json records everything needed to reproduce it (docs/archive.md):
// {"whole_turns", "bias_term", "drift_term", "latitude_deg", "calibration" (name),
//  "calibration_file" (the calibration file's JSON object, when compensated),
//  "fallback_arw_deg_sqrt_h" (when the estimator's fallback ARW was not the session's own)}. Keys a row
// lacks (a live result stores "{}") come from the session: its plan's whole-turns choice and,
// when the result is compensated, the calibration recorded with the session.
#pragma once

#include "core/result_quality.h"

#include <QString>

#include <optional>
#include <span>

#include "app/archive/archive.h"
#include "app/report/report.h"
#include "core/estimator.h"
#include "core/harmonic_series.h"

namespace nf::op {

struct ReprocessOptions {
    bool wholeTurns = false;
    bool biasTerm = true;
    bool driftTerm = false;
    std::optional<double> latitude_rad;  ///< another latitude; nullopt: the session's
    HarmonicSeries compensation;         ///< encoder compensation with this series; empty: none
    QString calibrationName;             ///< names the series in the result's options
    QualityLimits quality;               ///< the quality gate: a result outside is refused
    /// The estimator's fallback ARW (a stored gyro characterisation's); nullopt: the ARW of the
    /// instrument recorded with the session.
    std::optional<double> fallbackArw_rad_sqrt_s;
};

/// The calibration recorded with the session (its stored file text). "" with an empty
/// series when none was loaded, or an error naming the session when the text is unreadable.
[[nodiscard]] QString storedCalibration(const archive::SessionRecord& session, HarmonicSeries& out);

/// What a stored result was computed with: the site (latitude) and the estimator options.
struct ResultSetup {
    Site site;
    EstimatorOptions options;
};
/// "" or why the result cannot be reproduced (e.g. compensated, but no calibration stored).
[[nodiscard]] QString setupOf(const archive::SessionRecord& session, const archive::ResultRecord& result,
                              ResultSetup& out);

struct ReprocessOutcome {
    qint64 resultId = 0;
    archive::ResultRecord record;  ///< as stored
    FindResult result;             ///< the estimator's full answer
};

/// Run the estimator over the session's raw samples with `options` and add the result
/// (label "reprocess") to the archive. "" or an error naming the session; on an error
/// nothing is stored.
[[nodiscard]] QString reprocess(archive::Archive& archive, qint64 sessionId, const ReprocessOptions& options,
                                ReprocessOutcome* outcome = nullptr);

/// The session's convergence (every ~1/200 of the span: time s, azimuth rad, sigma rad) and
/// residuals (1 s block means: time s, rad/s), recomputed from `samples` with the setup of
/// `result`. "" or why there are no plots (out's plots are then empty).
[[nodiscard]] QString computePlots(const archive::SessionRecord& session, const archive::ResultRecord& result,
                                   std::span<const Sample> samples, report::ReportSession& out);

/// A session with its results and, when `withPlots` and it has a result, the plots of its
/// latest result. Returns "" or an error (no such session, unreadable archive). A session
/// whose plots cannot be made is still loaded; *plotProblem then says why.
[[nodiscard]] QString loadReportSession(archive::Archive& archive, qint64 sessionId, bool withPlots,
                                        report::ReportSession& out, QString* plotProblem = nullptr);

}  // namespace nf::op
