#include "core/analysis.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/simulator.h"

namespace nf {

double cramerRaoSigma(double arw, double latitude, double tilt, double duration) {
    return std::sqrt(2.0) * arw / (kEarthRate * std::cos(latitude) * std::cos(tilt) * std::sqrt(duration));
}

double durationForSigma(double arw, double latitude, double tilt, double sigma) {
    const double k = std::sqrt(2.0) * arw / (kEarthRate * std::cos(latitude) * std::cos(tilt) * sigma);
    return k * k;
}

namespace {

double biasRatio(double amplitude, double latitude, double tilt, double omega) {
    return amplitude * std::tan(tilt) * omega / (kEarthRate * std::cos(latitude));
}

}  // namespace

double predictedBias(const HarmonicSeries& series, double phi, double latitude, double tilt, double omega) {
    double amplitude = 0.0, psi = 0.0;
    series.amplitudePhase(1, amplitude, psi);
    const double arg = biasRatio(amplitude, latitude, tilt, omega) * std::sin(phi - psi);
    return std::asin(std::clamp(arg, -1.0, 1.0));
}

double predictedMaxBias(const HarmonicSeries& series, double latitude, double tilt, double omega) {
    double amplitude = 0.0, psi = 0.0;
    series.amplitudePhase(1, amplitude, psi);
    return std::asin(std::min(1.0, std::abs(biasRatio(amplitude, latitude, tilt, omega))));
}

std::vector<BiasPoint> biasCurve(const HarmonicSeries& series, double latitude, double tilt, double omega, int points) {
    std::vector<BiasPoint> curve;
    curve.reserve(static_cast<std::size_t>(std::max(points, 0)));
    for (int i = 0; i < points; ++i) {
        BiasPoint p;
        p.azimuth_rad = kTwoPi * i / points;
        p.analytic_rad = predictedBias(series, p.azimuth_rad, latitude, tilt, omega);
        p.simulated_rad = std::nan("");
        curve.push_back(p);
    }
    return curve;
}

void simulateBiasCurve(std::vector<BiasPoint>& curve, const HarmonicSeries& series, SimulationConfig base) {
    base.table.periodic = series;
    EstimatorOptions options;
    // Whole turns keep the higher harmonics out; they need two or more turns of data.
    options.wholeTurns = base.duration_s * base.instrument.table_rate_rad_s >= 2.0 * kTwoPi;
    for (BiasPoint& p : curve) {
        base.azimuth_rad = p.azimuth_rad;
        const std::vector<Sample> samples = simulate(base);
        EpochBuilder builder(base.instrument.counts_per_turn);
        const std::vector<Epoch> epochs = builder.convert(samples);
        const FindResult r = estimate(epochs, base.site, base.instrument, options);
        p.simulated_rad = r.valid ? std::remainder(r.azimuth_rad - p.azimuth_rad, kTwoPi) : std::nan("");
    }
}

}  // namespace nf
