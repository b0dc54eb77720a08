// The turntable calibration file (JSON, docs/calibration.md):
// {"format": "northfinder-calibration", "version": 1, "turntable": "...", "date": "YYYY-MM-DD",
//  "units": "arcsec", "a0": 2.0549, "harmonics": [{"k": 1, "sin": -2.2607, "cos": -0.8042}, ...]}
// f(alpha) = a0 + sum sin_k*sin(k*alpha) + cos_k*cos(k*alpha). Unknown extra keys are kept
// (round-tripped) and ignored.
#pragma once

#include <string>

#include "core/harmonic_series.h"

namespace nf {

struct Calibration {
    std::string turntable;
    std::string date;            ///< YYYY-MM-DD
    HarmonicSeries series;       ///< SI (rad) inside core
    std::string extraJson;       ///< unknown top-level keys, as a JSON object text ("{}" if none)
};

/// Parse calibration JSON text. Returns "" or a message that names the field:
/// e.g. "harmonics[2].sin: not a finite number", "units: expected \"arcsec\"",
/// "harmonics[0].k: must be an integer from 1 to 64", "harmonics: k = 3 appears twice",
/// "a0: |value| must be below 3600 arcsec".
std::string parseCalibration(const std::string& jsonText, Calibration& out);
std::string readCalibrationFile(const std::string& path, Calibration& out);
std::string calibrationToJson(const Calibration& cal);  ///< pretty-printed, arcsec
std::string writeCalibrationFile(const std::string& path, const Calibration& cal);

}  // namespace nf
