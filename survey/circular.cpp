#include "survey/circular.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/units.h"

namespace nf::survey {

double circularMean(std::span<const double> angles_rad, std::span<const double> weights) {
    double s = 0.0, c = 0.0;
    for (std::size_t i = 0; i < angles_rad.size(); ++i) {
        s += weights[i] * std::sin(angles_rad[i]);
        c += weights[i] * std::cos(angles_rad[i]);
    }
    if (angles_rad.empty() || std::hypot(s, c) < 1e-12) return NAN;
    return units::wrapTwoPi(std::atan2(s, c));
}

double circularMean(std::span<const double> angles_rad) {
    const std::vector<double> ones(angles_rad.size(), 1.0);
    return circularMean(angles_rad, ones);
}

namespace {
std::vector<double> deviations(std::span<const double> angles_rad) {
    const double mean = circularMean(angles_rad);
    std::vector<double> d;
    d.reserve(angles_rad.size());
    for (double a : angles_rad) d.push_back(units::wrapPi(a - mean));
    return d;
}
}  // namespace

double circularSpread(std::span<const double> angles_rad) {
    if (angles_rad.size() < 2) return 0.0;
    const std::vector<double> d = deviations(angles_rad);
    const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
    return *hi - *lo;
}

double circularSampleStd(std::span<const double> angles_rad) {
    if (angles_rad.size() < 2) return NAN;
    const std::vector<double> d = deviations(angles_rad);
    double mean = 0.0;
    for (double x : d) mean += x;
    mean /= static_cast<double>(d.size());
    double ss = 0.0;
    for (double x : d) ss += (x - mean) * (x - mean);
    return std::sqrt(ss / static_cast<double>(d.size() - 1));
}

}  // namespace nf::survey
