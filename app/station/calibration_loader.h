// Loading a turntable calibration for the operator: a JSON calibration file
// (docs/calibration.md) or a CSV error curve fitted to harmonics (core/harmonic_curve_fit.h),
// plus what the calibration dialog plots before the operator accepts it: the curve f(alpha)
// (the paper's Fig. 3) and the azimuth bias it would cause at the current site (Fig. 2).
#pragma once

#include <QList>
#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

#include "app/archive/records.h"
#include "core/calibration_file.h"
#include "core/harmonic_curve_fit.h"

namespace nf::op {

struct LoadedCalibration {
    nf::Calibration cal;
    QString path;
    QString name;        ///< the file's turntable name, or the file name when it gives none
    QString sourceKind;  ///< "json" or "csv"
    QString sha256;      ///< of the file's bytes (the archive's calibration identity)
    QString json;        ///< calibration JSON: the file's text, or the fitted series written as JSON
    std::optional<nf::HarmonicFitQuality> fit;  ///< csv only: how well the harmonics fit the points
    std::vector<nf::CurvePoint> points;         ///< csv only: the measured points (rad)

    /// What the archive records about the calibration a session used.
    nf::archive::CalibrationIdentity identity() const;
};

/// Default harmonic order for CSV curves: the paper's eq. 12 has five.
inline constexpr int kDefaultCsvOrder = 5;

/// Load `path`: ".json" as a calibration file, ".csv" (or anything else that does not start
/// with '{') as a curve fitted to `csvOrder` harmonics. Returns "" and fills `out`, or a
/// message naming the problem and the file, leaving `out` untouched.
[[nodiscard]] QString loadCalibration(const QString& path, int csvOrder, LoadedCalibration& out);

/// f(alpha) at `points` angles over [0, 360] deg: x deg, y arcsec.
QList<QPointF> errorCurvePoints(const nf::HarmonicSeries& series, int points = 361);
/// The measured points of a CSV curve: x deg wrapped to [0, 360), y arcsec (empty for JSON).
QList<QPointF> measuredPoints(const LoadedCalibration& loaded);

/// One line of the dialog's harmonics table, in the units a person reads (arcsec, degrees).
struct HarmonicRow {
    int k = 0;
    double sin_arcsec = 0.0, cos_arcsec = 0.0;
    double amplitude_arcsec = 0.0;  ///< A of A*sin(k*alpha + psi)
    double phase_deg = 0.0;         ///< psi, [0, 360)
    double sinSigma_arcsec = -1.0;  ///< standard error (CSV fit, or the file's "sin_sigma"); < 0 when none
    double cosSigma_arcsec = -1.0;
};
std::vector<HarmonicRow> harmonicRows(const LoadedCalibration& loaded);

enum class BiasUnit { Degrees, Arcsec };

struct BiasPrediction {
    QList<QPointF> curve;    ///< x azimuth deg over [0, 360], y predicted bias in `unit`
    double maxBias_rad = 0;  ///< the largest |bias| over all azimuths
};

/// The azimuth bias the series would cause if left uncompensated (core/analysis.h
/// predictedBias, paper eq. 11) at a site latitude, gyro tilt and table rate. Returns "" or
/// why the conditions are not usable (naming the field); `out` is untouched then.
[[nodiscard]] QString predictBias(const nf::HarmonicSeries& series, double latitude_rad, double tilt_rad,
                                  double tableRate_rad_s, BiasUnit unit, BiasPrediction& out, int points = 361);

}  // namespace nf::op
