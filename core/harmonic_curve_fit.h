// Harmonic fit of a sampled turntable error curve, and the CSV curve file it comes from
// (docs/calibration.md, "Curve files"). A lab that measured the encoder error against a
// reference (autocollimator and polygon, a second encoder) has a table of angle / error; the
// north finder wants the harmonic series of core/calibration_file.h. This is the bridge:
//
//     f(alpha) = a0 + sum_{k=1..order} s_k*sin(k*alpha) + c_k*cos(k*alpha)
//
// fitted by least squares, with standard errors sigma_hat*sqrt(diag((H'H)^-1)), sigma_hat^2 =
// SSR/(n - p), p = 2*order + 1. Angles and errors are rad inside core; the file carries
// degrees and arcsec.
#pragma once

#include <string>
#include <vector>

#include "core/calibration_file.h"
#include "core/harmonic_series.h"

namespace nf {

/// Highest order a fit accepts: the calibration file's own limit on k.
inline constexpr int kMaxFitOrder = 64;

struct CurvePoint {
    double angle_rad = 0.0;  ///< table angle alpha (any value; wrapped for the coverage check)
    double error_rad = 0.0;  ///< measured f(alpha)
};

struct HarmonicFitQuality {
    int order = 0;
    int points = 0;
    int dof = 0;                   ///< points - (2*order + 1), >= 1
    double rmsResidual_rad = 0.0;  ///< sqrt(SSR / n): what the fit leaves, per point
    double sigma_rad = 0.0;        ///< sqrt(SSR / dof): the noise estimate behind the std errors
    double maxResidual_rad = 0.0;  ///< largest |residual|
    double a0StdError_rad = 0.0;
    /// Per harmonic k = 1..order: sin = std error of s_k, cos = std error of c_k (rad).
    std::vector<Harmonic> stdErrors;
    /// Residual (measured - fitted) of each input point, in input order (rad).
    std::vector<double> residuals_rad;
};

struct HarmonicFit {
    HarmonicSeries series;  ///< all k = 1..order present (zeros included), rad
    HarmonicFitQuality quality;
};

/// Least-squares fit. Returns "" or why the points were refused (out is then unchanged):
/// order outside 1..64, a non-finite value (naming the point), too few points (n must exceed
/// p so that the residual gives a noise estimate), too few distinct angles, or points that do
/// not cover the circle (largest gap between neighbouring angles above min(90 deg,
/// 180 deg/order), i.e. half the period of the highest harmonic).
[[nodiscard]] std::string fitHarmonics(const std::vector<CurvePoint>& points, int order, HarmonicFit& out);

/// What a curve file says besides its points.
struct CurveFileInfo {
    std::string turntable;  ///< "# turntable: ..." comment, or empty
    std::string date;       ///< "# date: YYYY-MM-DD" comment, or empty
    int dateLine = 0;       ///< line of the date comment (for messages), 0 if none
    bool hasHeader = false;
};

/// Parse a curve CSV text (C locale; "angle_deg,error_arcsec" columns; optional header line;
/// '#' comment lines; blank lines ignored). Returns "" or a message naming the line and the
/// column, e.g. `line 7, column 2 (error_arcsec): not a number (found "1.2.3")`.
[[nodiscard]] std::string parseCurveCsv(const std::string& text, std::vector<CurvePoint>& points, CurveFileInfo& info);

/// A calibration made from a curve file: the fitted series plus how well it fits.
struct CurveCalibration {
    Calibration calibration;  ///< a0 and harmonics k = 1..order; extraJson records the fit
    HarmonicFitQuality quality;
    std::vector<CurvePoint> points;  ///< the file's points, rad
};

/// Parse and fit a curve text. `defaultName` is the turntable name when the file has no
/// "# turntable:" comment (callers pass the file name). The calibration is checked as a
/// calibration file would be (coefficients below 3600", a real date), so it can be saved as
/// JSON with writeCalibrationFile().
[[nodiscard]] std::string curveCsvToCalibration(const std::string& text, int order, const std::string& defaultName,
                                                CurveCalibration& out);

/// Read a curve file (at most 16 MiB) and fit it. Messages are prefixed with
/// `calibration curve "<path>": `.
[[nodiscard]] std::string readCurveCsvFile(const std::string& path, int order, CurveCalibration& out);

}  // namespace nf
