// A job's station from what the user gives: latitude/longitude or grid coordinates on a map
// grid (an EPSG projected CRS or a transverse Mercator with a central meridian), or the
// meridian convergence typed in. With a grid, the other form of the position and γ are
// computed through geodesy; this is the one place the CLI and the GUI do so.
#pragma once

#include <QString>

#include <optional>

#include "survey/job.h"

namespace nf::runs {

/// The map grid of a station.
struct GridChoice {
    /// "EPSG:4547" (or a bare code): an EPSG projected CRS. Empty: the transverse Mercator below.
    QString crs;
    /// A custom transverse Mercator (local engineering grids) when `crs` is empty.
    std::optional<double> centralMeridian_rad;
    double falseEasting_m = 500000.0;
    double scale = 1.0;  ///< on the central meridian
    bool wgs84 = false;  ///< the ellipsoid: GRS 80 (CGCS2000) unless set
};

struct StationEntry {
    QString name;
    /// The position as latitude/longitude (height in it) ...
    std::optional<survey::GeodeticPosition> geodetic;
    /// ... or as grid easting/northing on `grid` (then the height is `height_m`).
    std::optional<double> easting_m;
    std::optional<double> northing_m;
    double height_m = 0.0;
    /// The grid γ is computed on; needed with easting/northing.
    std::optional<GridChoice> grid;
    /// γ typed in instead of computed (not together with `grid`).
    std::optional<double> convergence_rad;
    double laplace_rad = 0.0;  ///< L, geodetic − astronomic azimuth
};

/// "" and `out` the station (position on both forms and γ when a grid is given), or a message
/// naming what is wrong ("the latitude 91° is not between −90° and 90°", "--crs: EPSG:9999 is
/// not a CRS PROJ knows ...") and `out` unchanged.
[[nodiscard]] QString makeStation(const StationEntry& entry, survey::Station& out);

}  // namespace nf::runs
