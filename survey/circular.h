// Statistics of angles that stay right across north (359° and 1° average to 0°, not 180°).
#pragma once

#include <span>

namespace nf::survey {

/// The circular mean (atan2 of the summed unit vectors), in [0, 2π); NaN for no angles or
/// angles that cancel. Weights, when given, have the angles' length.
double circularMean(std::span<const double> angles_rad);
double circularMean(std::span<const double> angles_rad, std::span<const double> weights);

/// Largest minus smallest angle, each taken as its deviation from the circular mean in
/// (−π, π]: the spread of determinations that lie close together. 0 for fewer than two.
double circularSpread(std::span<const double> angles_rad);

/// Sample standard deviation (n − 1) of the deviations from the circular mean; NaN for fewer
/// than two angles.
double circularSampleStd(std::span<const double> angles_rad);

}  // namespace nf::survey
