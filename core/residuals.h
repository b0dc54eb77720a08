// Residuals of a fit, as a time series for plots and for export: what is left of the gyro
// rate after the fitted Earth-rate signal, bias and drift are taken out. Averaged over blocks
// of increments, since per-sample residuals are dominated by pulse quantisation (differenced
// noise that a block mean telescopes away), leaving the white noise and any unmodelled signal.
#pragma once

#include <span>
#include <vector>

#include "core/estimator.h"

namespace nf {

struct ResidualPoint {
    double time_s = 0.0;          ///< mid-time of the block
    double residual_rad_s = 0.0;  ///< mean residual rate over the block
    int direction = 0;            ///< +1 / -1
};

/// Streaming: feed the same epochs (in order) that produced `result`.
class ResidualSeries {
public:
    ResidualSeries(const Site& site, const Instrument& instrument, const EstimatorOptions& options,
                   const FindResult& result, double timeOrigin, int blockIncrements);
    void add(std::span<const Epoch> epochs);
    /// The points so far. A block is shown only once it holds at least half of its
    /// increments (the trailing one of the live edge, the last one of a run before a
    /// reversal): its mean carries the pulse quantisation Q/T of its own length T, so a
    /// one-increment block at 1 kHz would read hundreds of deg/h and squash every plot.
    std::vector<ResidualPoint> points() const;

private:
    void closeBlock(std::vector<ResidualPoint>& into) const;
    Instrument instrument_;
    EstimatorOptions options_;
    FindResult result_;
    double origin_, sinTheta_, verticalEarth_;
    int blockIncrements_;
    bool havePrev_ = false;
    Epoch prev_{};
    double prevF_ = 0.0;
    // Current block.
    double sumResidual_ = 0.0, sumDt_ = 0.0, sumTime_ = 0.0;
    int count_ = 0, direction_ = 0;
    std::vector<ResidualPoint> points_;
};

}  // namespace nf
