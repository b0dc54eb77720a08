// In-situ turntable calibration with the gyro (docs/design.md §3, the paper's ref. 11):
// the table turns whole turns in each direction; the gyro-integrated angle minus the encoder
// angle times sin(theta) leaves -sin(theta)*f(alpha) (the encoder's periodic error, the same
// in both directions) plus the Earth-rate term (which flips sign with the direction in the
// angle domain) plus bias*t. A joint least-squares fit of both directions separates the two at
// k = 1 and recovers the harmonics of f up to a chosen order with their standard errors.
//
// Data flow: CalibrationAccumulator takes the epochs of any number of recordings (each a
// stream, O(1) per epoch, memory one row per block of ~20 ms), fitCalibration() solves.
// Plain data in, plain data out; SI units (rad, s) throughout. Docs: docs/calibration.md.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/calibration_file.h"
#include "core/harmonic_series.h"
#include "core/params.h"
#include "core/sample.h"

namespace nf {

struct CalibrationFitOptions {
    int order = 8;          ///< highest harmonic fitted, 1..64
    double minTurns = 1.0;  ///< whole turns required in each direction
    /// Blocks whose rate differs from the direction's median by more than this fraction are
    /// left out (spin-up, reversal, a table that stalls): latency is a steady bias only at
    /// steady rate.
    double rateTolerance = 0.02;
    bool driftTerm = false;  ///< a linear bias drift per direction
    /// Warn when the first-harmonic uncertainty would leave more than this azimuth bias
    /// (1 sigma) on a north-finding session at the calibration's rate; 0: no warning.
    double maxBiasWarning_rad = 0.0;
    int curvePoints = 360;  ///< points of the fitted curve and of the binned data
};

/// One recording's worth of data, or several: epochs in board order. A restart flag, a gap
/// or a change of direction starts a new chain (no increment spans it).
class CalibrationAccumulator {
public:
    /// block_s: length of the blocks the increments are summed into (the regressors are
    /// differences of functions of the angle at the block ends, so nothing of the model is
    /// lost; only the noise is averaged). 0.02 s resolves harmonics far beyond order 64.
    CalibrationAccumulator(const Site& site, const Instrument& instrument, double block_s = 0.02);

    /// Start a new recording: the next epoch does not continue the previous one.
    void beginRecording();
    void add(const Epoch& epoch);
    void add(std::span<const Epoch> epochs) {
        for (const Epoch& e : epochs) add(e);
    }

    /// A block: the summed increments between two epochs of one chain.
    struct Row {
        std::int64_t chain = 0;         ///< rows of one chain are contiguous and adjacent
        int direction = 0;              ///< +1 / -1
        double t0 = 0, t1 = 0;          ///< epoch times at the ends, s
        double a0 = 0, a1 = 0;          ///< measured angles at the ends (unwrapped), rad
        double y = 0;                   ///< sum of pulses*Q - da*sin(theta) - w_ie*sinL*sin(theta)*dt, rad
        double earthC = 0, earthS = 0;  ///< sums of c*dt and s*dt (the estimator's Earth regressors)
    };
    const std::vector<Row>& rows() const { return rows_; }
    const Site& site() const { return site_; }
    const Instrument& instrument() const { return instrument_; }
    std::uint64_t epochs() const { return epochs_; }

private:
    void closeBlock();
    Site site_;
    Instrument instrument_;
    double block_s_;
    double sinTheta_, verticalEarth_;
    std::vector<Row> rows_;
    Row open_{};
    bool blockOpen_ = false;
    bool havePrev_ = false;
    Epoch prev_{};
    double unwrapped_ = 0.0;  // unwrapped measured angle of prev_
    std::int64_t chain_ = 0;
    int chainDirection_ = 0;
    std::uint64_t epochs_ = 0;
};

struct FittedHarmonic {
    int k = 0;
    double sin = 0.0, cos = 0.0;            ///< rad
    double sigmaSin = 0.0, sigmaCos = 0.0;  ///< 1 sigma standard errors, rad
    double correlation = 0.0;               ///< between the sin and cos estimates
};

/// Per direction of rotation.
struct CalibrationRunSummary {
    int direction = 0;
    double duration_s = 0.0;  ///< time used by the fit
    double turns = 0.0;       ///< angle used / 2pi
    double rate_rad_s = 0.0;  ///< mean signed rate of the blocks used
    double bias_rad_s = 0.0;  ///< fitted constant (gyro bias and scale-factor/tilt effects)
    std::uint64_t rowsUsed = 0, rowsExcluded = 0;
};

/// What the plots show, on an even grid of table angles over one turn.
struct CalibrationCurvePoint {
    double angle_rad = 0.0;     ///< bin centre
    double fitted_rad = 0.0;    ///< f(angle) of the fitted series
    double sigma_rad = 0.0;     ///< 1 sigma of the fitted f(angle), from the covariance
    double observed_rad = 0.0;  ///< mean observed encoder error in the bin (NaN if empty)
    double residual_rad = 0.0;  ///< observed - fitted (NaN if empty)
    int count = 0;              ///< blocks in the bin
};

struct CalibrationFit {
    bool valid = false;
    std::string problem;                ///< why not valid (a sentence naming the cause)
    std::vector<std::string> warnings;  ///< valid, but look at this
    int order = 0;
    Site site;  ///< as given to the accumulator
    Instrument instrument;
    std::vector<FittedHarmonic> harmonics;  ///< k = 1..order
    /// The fitted error as a series (a0 = 0: the constant is a zero offset the gyro cannot see).
    HarmonicSeries series;
    /// Covariance of (sin_1, cos_1, sin_2, cos_2, ...), rad^2, row-major 2*order squared.
    std::vector<double> covariance;
    CalibrationRunSummary positive, negative;
    /// The Earth-rate by-product: azimuth of the zero reference edge and |X|/(w_ie cosL cos theta).
    double azimuth_rad = 0.0;
    double earthRateRatio = 0.0;
    /// The noise model found in the residuals: white rate noise and per-epoch angle noise.
    double arw_rad_sqrt_s = 0.0;
    double angleNoise_rad = 0.0;
    double residualRms_rad = 0.0;  ///< rms of the binned residual curve (observed - fitted)
    std::vector<CalibrationCurvePoint> curve;

    /// Azimuth bias (1 sigma) the first-harmonic uncertainty leaves on a north-finding
    /// session at rate omega (default: the calibration's), rad. Equals the Cramer-Rao sigma of
    /// a session as long as the whole calibration.
    double firstHarmonicBiasSigma(double latitude_rad, double tilt_rad, double omega_rad_s) const;
};

/// Fit the accumulated data. Refuses (valid = false, problem says why) too few turns, a
/// direction missing, or data that cannot separate the Earth term from the encoder error.
CalibrationFit fitCalibration(const CalibrationAccumulator& data, const CalibrationFitOptions& options = {});

/// The calibration file of a valid fit: the series (a0 = 0), the standard errors, the
/// procedure and the archive sessions the runs came from.
Calibration calibrationFromFit(const CalibrationFit& fit, const std::string& turntable, const std::string& date,
                               const std::vector<std::string>& sourceSessionIds);

/// Per direction: the duration that leaves a first-harmonic bias of targetBias (1 sigma) for
/// a gyro with white noise arw, rounded up to whole turns at the table rate, s.
double recommendedDurationPerDirection(double arw_rad_sqrt_s, double latitude_rad, double tilt_rad,
                                       double tableRate_rad_s, double targetBias_rad);

/// A new calibration against a loaded one.
struct CalibrationComparison {
    std::vector<double> angle_rad, difference_rad;  ///< (new - old)(angle) over one turn
    double rmsDifference_rad = 0.0, maxDifference_rad = 0.0;
    double oldMaxBias_rad = 0.0, newMaxBias_rad = 0.0;  ///< predicted envelope, uncompensated
    /// The largest change of the azimuth bias between compensating with the old and the new
    /// file (the envelope of the difference's first harmonic), rad.
    double maxBiasChange_rad = 0.0;
};
CalibrationComparison compareCalibrations(const HarmonicSeries& newer, const HarmonicSeries& older, double latitude_rad,
                                          double tilt_rad, double omega_rad_s, int points = 360);

}  // namespace nf
