// A map grid (a projected CRS) through PROJ: the meridian convergence and the point scale
// factor at a point, and geographic <-> grid coordinates. The conventions are those of
// docs/surveying.md:
//  * angles in rad, lengths in m, like core;
//  * the meridian convergence gamma is the angle from true north to grid north at the point,
//    positive when grid north lies east of true north (east of the central meridian in the
//    northern hemisphere), so that grid azimuth = true azimuth - gamma;
//  * latitude and longitude are on the grid's own geodetic datum (CGCS2000 for the Chinese
//    Gauss-Krueger zones, WGS 84 for UTM): no datum shift is ever applied.
//
// Thread safety: every GridSystem owns its own PROJ context, so separate objects may be used
// from separate threads; one object must be used by one thread at a time.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace nf::geodesy {

/// A value, or the reason there is none (a sentence naming the problem).
template <class T>
struct [[nodiscard]] Outcome {
    std::optional<T> value;
    std::string error;

    bool ok() const { return value.has_value(); }
    static Outcome success(T v) { return Outcome{std::optional<T>(std::move(v)), {}}; }
    static Outcome failure(std::string why) { return Outcome{std::nullopt, std::move(why)}; }
};

struct GeographicPoint {
    double latitude_rad = 0.0;   ///< geodetic latitude, north positive
    double longitude_rad = 0.0;  ///< east positive
};

struct GridPoint {
    double easting_m = 0.0;
    double northing_m = 0.0;
};

struct PointFactors {
    double meridianConvergence_rad = 0.0;  ///< gamma: positive when grid north lies east of true north
    double scaleFactor = 1.0;              ///< point scale factor (grid distance / ellipsoid distance)
};

enum class Ellipsoid { Grs80, Wgs84 };

/// A custom transverse Mercator grid, as local engineering projections (tunnels) use.
struct TransverseMercator {
    double centralMeridian_rad = 0.0;
    double falseEasting_m = 500000.0;
    double falseNorthing_m = 0.0;
    double scale = 1.0;  ///< on the central meridian
    Ellipsoid ellipsoid = Ellipsoid::Grs80;
};

/// How far (degrees) a point may lie beyond the grid's area of use before it is refused as
/// "far outside the zone": stations a little across a zone edge are routinely computed in
/// the neighbouring zone, a point a degree away is a typing error.
inline constexpr double kZoneMargin_deg = 1.0;
/// The half-width (degrees) of a custom transverse Mercator's zone: the widest zones in use
/// (6-degree Gauss-Krueger, UTM) reach 3 degrees from their central meridian.
inline constexpr double kCustomZoneHalfWidth_deg = 3.0;

class GridSystem {
public:
    /// "EPSG:4547" (case-insensitive prefix) or a bare "4547": any projected CRS of the EPSG
    /// registry PROJ knows (CGCS2000 Gauss-Krueger 4491-4554, UTM 326zz/327zz, ...).
    static Outcome<GridSystem> fromCode(std::string_view code);
    static Outcome<GridSystem> fromEpsg(int code);
    static Outcome<GridSystem> fromTransverseMercator(const TransverseMercator& tm);

    GridSystem(GridSystem&&) noexcept;
    GridSystem& operator=(GridSystem&&) noexcept;
    ~GridSystem();

    /// What PROJ calls the grid, e.g. "CGCS2000 / 3-degree Gauss-Kruger CM 114E".
    std::string name() const;
    /// "EPSG:4547", or the PROJ string of a custom grid.
    std::string identifier() const;

    [[nodiscard]] Outcome<PointFactors> factors(const GeographicPoint& point) const;
    [[nodiscard]] Outcome<GridPoint> toGrid(const GeographicPoint& point) const;
    [[nodiscard]] Outcome<GeographicPoint> toGeographic(const GridPoint& point) const;

    /// The PROJ objects; complete only in grid_system.cpp, so only the factories above make one.
    struct Impl;
    explicit GridSystem(std::unique_ptr<Impl> impl);

private:
    std::unique_ptr<Impl> impl_;
};

/// "" when the point is a possible latitude/longitude, otherwise why not (NaN, |lat| > 90°,
/// lon outside [-180°, 180°]).
std::string checkGeographic(const GeographicPoint& point);

}  // namespace nf::geodesy
