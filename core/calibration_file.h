// The turntable calibration file (JSON, docs/calibration.md):
// {"format": "northfinder-calibration", "version": 1, "turntable": "...", "date": "YYYY-MM-DD",
//  "units": "arcsec", "a0": 2.0549, "harmonics": [{"k": 1, "sin": -2.2607, "cos": -0.8042}, ...]}
// f(alpha) = a0 + sum sin_k*sin(k*alpha) + cos_k*cos(k*alpha). Unknown extra keys are kept
// (round-tripped) and ignored; the in-situ fit's additions are typed fields of Calibration.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/harmonic_series.h"

namespace nf {

/// 1 sigma standard errors of harmonic k's coefficients, rad (the "sin_sigma" and "cos_sigma"
/// keys of a harmonic entry, arcsec in the file).
struct HarmonicSigma {
    int k = 0;
    double sin = 0.0, cos = 0.0;
    bool operator==(const HarmonicSigma&) const = default;
};

/// How the calibration was made ("procedure" object; SI here, degrees and deg/sqrt(h) in the file).
struct CalibrationProcedure {
    std::string method;  ///< "gyro-reversal" for the in-situ fit
    int order = 0;       ///< highest harmonic fitted
    double tableRate_rad_s = 0.0;
    double latitude_rad = 0.0, tilt_rad = 0.0, sampleRate_hz = 0.0;
    double turnsPositive = 0.0, turnsNegative = 0.0;            ///< "turns_cw", "turns_ccw"
    double durationPositive_s = 0.0, durationNegative_s = 0.0;  ///< "duration_cw_s", "duration_ccw_s"
    double arw_rad_sqrt_s = 0.0;                                ///< white noise found in the fit's residuals
    double earthRateRatio = 0.0;
    double firstHarmonicBiasSigma_rad = 0.0;  ///< azimuth bias the k = 1 uncertainty leaves (1 sigma)
};

/// A calibration file, typed. What an in-situ calibration adds (docs/calibration.md, "Fit
/// results": sigmas, procedure, source sessions) is optional, so that older files read as
/// before; in the file it sits beside the harmonics as keys an older program keeps.
struct Calibration {
    std::string turntable;
    std::string date;       ///< YYYY-MM-DD
    HarmonicSeries series;  ///< SI (rad) inside core
    /// The harmonics that carry both sigmas, in k order (only harmonics of `series` are written).
    std::vector<HarmonicSigma> sigmas;
    /// Written with every member; a file's procedure members that are absent read as 0.
    std::optional<CalibrationProcedure> procedure;
    /// The archive sessions the calibration was fitted from ("source_sessions", strings).
    std::vector<std::string> sourceSessions;
    /// Every key this program does not know, kept for round trips, as a JSON object text ("{}" if
    /// none): unknown top-level keys, unknown members of "procedure" under "procedure", and
    /// unknown keys of a harmonic entry under "harmonics" by k ({"harmonics": {"2": {...}}}).
    std::string extraJson = "{}";
};

/// Parse calibration JSON text. Returns "" or a message that names the field:
/// e.g. "harmonics[2].sin: not a finite number", "units: expected \"arcsec\"",
/// "harmonics[0].k: must be an integer from 1 to 64", "harmonics: k = 3 appears twice",
/// "a0: |value| must be below 3600 arcsec".
[[nodiscard]] std::string parseCalibration(const std::string& jsonText, Calibration& out);
[[nodiscard]] std::string readCalibrationFile(const std::string& path, Calibration& out);
std::string calibrationToJson(const Calibration& cal);  ///< pretty-printed, arcsec
[[nodiscard]] std::string writeCalibrationFile(const std::string& path, const Calibration& cal);

}  // namespace nf
