#include "geodesy/grid_system.h"

#include <array>
#include <charconv>
#include <cmath>

#include "core/units.h"
#include "geodesy/proj_handles.h"

namespace nf::geodesy {

using detail::ContextHandle;
using detail::lastError;
using detail::PjHandle;

namespace {

std::string degreesText(double rad) { return units::formatAngle(rad, units::AngleUnit::Degrees, 6); }

std::string zoneDegrees(double deg) { return units::formatAngle(units::degToRad(deg), units::AngleUnit::Degrees, 2); }

std::string metresText(double m) {
    if (!std::isfinite(m)) return std::isnan(m) ? "nan" : (m < 0 ? "-inf" : "inf");
    std::array<char, 64> buf{};
    auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), m, std::chars_format::fixed, 3);
    return (ec == std::errc{} ? std::string(buf.data(), end) : std::string("?")) + " m";
}

// The area a grid is meant for, in degrees (west > east when it crosses the antimeridian).
struct Zone {
    double west = -180.0, south = -90.0, east = 180.0, north = 90.0;

    bool contains(double latDeg, double lonDeg, double margin) const {
        if (latDeg < south - margin || latDeg > north + margin) return false;
        double e = east;
        if (west > e) e += 360.0;                     // crosses the antimeridian
        if (lonDeg < west - margin) lonDeg += 360.0;  // the same meridian, one turn on
        return lonDeg >= west - margin && lonDeg <= e + margin;
    }
};

std::string crsKind(PJ_TYPE type) {
    switch (type) {
    case PJ_TYPE_GEOGRAPHIC_2D_CRS:
    case PJ_TYPE_GEOGRAPHIC_3D_CRS:
    case PJ_TYPE_GEOGRAPHIC_CRS: return "a geographic (latitude/longitude) CRS";
    case PJ_TYPE_GEOCENTRIC_CRS: return "a geocentric CRS";
    case PJ_TYPE_VERTICAL_CRS: return "a vertical CRS";
    case PJ_TYPE_COMPOUND_CRS: return "a compound CRS";
    case PJ_TYPE_ENGINEERING_CRS: return "an engineering CRS";
    default: return "not a CRS";
    }
}

}  // namespace

std::string checkGeographic(const GeographicPoint& p) {
    if (!std::isfinite(p.latitude_rad)) return "the latitude is not a finite number";
    if (!std::isfinite(p.longitude_rad)) return "the longitude is not a finite number";
    const double lat = units::radToDeg(p.latitude_rad), lon = units::radToDeg(p.longitude_rad);
    if (std::fabs(lat) > 90.0) return "latitude " + degreesText(p.latitude_rad) + " is outside [-90°, 90°]";
    if (std::fabs(lon) > 180.0) return "longitude " + degreesText(p.longitude_rad) + " is outside [-180°, 180°]";
    return {};
}

struct GridSystem::Impl {
    ContextHandle context;
    PjHandle crs;        // easting/northing order (proj_normalize_for_visualization)
    PjHandle transform;  // geographic (lon, lat in degrees) -> grid (E, N), normalised likewise
    Zone zone;
    std::string identifier, name;

    // Every point handed to PROJ passes here first: PROJ would project a point 40° from the
    // central meridian without complaint, and the surveyor would get a meaningless gamma.
    std::string checkInZone(const GeographicPoint& p) const {
        if (std::string why = checkGeographic(p); !why.empty()) return why;
        const double lat = units::radToDeg(p.latitude_rad), lon = units::radToDeg(p.longitude_rad);
        if (zone.contains(lat, lon, kZoneMargin_deg)) return {};
        return "the point " + degreesText(p.latitude_rad) + " N, " + degreesText(p.longitude_rad) +
               " E is far outside the zone of " + name + " (latitude " + zoneDegrees(zone.south) + " to " +
               zoneDegrees(zone.north) + ", longitude " + zoneDegrees(zone.west) + " to " + zoneDegrees(zone.east) +
               ")";
    }
};

GridSystem::GridSystem(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GridSystem::GridSystem(GridSystem&&) noexcept = default;
GridSystem& GridSystem::operator=(GridSystem&&) noexcept = default;
GridSystem::~GridSystem() = default;

namespace {

// Everything after proj_create(): a projected CRS in metres, normalised to easting/northing
// order (PROJ 9.1's proj_factors() returns nonsense on the northing-first CGCS2000 CRSs as
// EPSG defines them), with its transformation from its own geodetic CRS.
Outcome<GridSystem> completeGrid(ContextHandle context, PjHandle raw, std::string identifier,
                                 std::optional<Zone> customZone) {
    using Result = Outcome<GridSystem>;
    PJ_CONTEXT* ctx = context.get();
    const PJ_TYPE type = proj_get_type(raw.get());
    const char* rawName = proj_get_name(raw.get());
    const std::string name = rawName ? rawName : identifier;
    if (type != PJ_TYPE_PROJECTED_CRS)
        return Result::failure(identifier + " (" + name + ") is " + crsKind(type) +
                               ", not a projected CRS: give a map grid (a Gauss-Krüger zone, UTM)");

    PjHandle cs(proj_crs_get_coordinate_system(ctx, raw.get()));
    for (int axis = 0; cs && axis < proj_cs_get_axis_count(ctx, cs.get()); ++axis) {
        double toMetre = 0.0;
        const char* unitName = nullptr;
        if (proj_cs_get_axis_info(ctx, cs.get(), axis, nullptr, nullptr, nullptr, &toMetre, &unitName, nullptr,
                                  nullptr) &&
            toMetre != 1.0)
            return Result::failure(identifier + " (" + name + ") measures in " + (unitName ? unitName : "?") +
                                   ": only grids in metres are supported");
    }

    PjHandle crs(proj_normalize_for_visualization(ctx, raw.get()));
    PjHandle geodetic(proj_crs_get_geodetic_crs(ctx, raw.get()));
    if (!crs || !geodetic) return Result::failure(identifier + ": PROJ cannot use this CRS (" + lastError(ctx) + ")");
    PjHandle op(proj_create_crs_to_crs_from_pj(ctx, geodetic.get(), raw.get(), nullptr, nullptr));
    PjHandle transform(op ? proj_normalize_for_visualization(ctx, op.get()) : nullptr);
    if (!transform)
        return Result::failure(identifier + ": PROJ finds no conversion from its geographic CRS (" + lastError(ctx) +
                               ")");

    Zone zone;
    if (customZone) {
        zone = *customZone;
    } else if (!proj_get_area_of_use(ctx, raw.get(), &zone.west, &zone.south, &zone.east, &zone.north, nullptr) ||
               zone.west <= -1000.0) {
        zone = Zone{};  // PROJ reports -1000 when the registry gives no area
    }

    auto impl = std::make_unique<GridSystem::Impl>();
    impl->context = std::move(context);
    impl->crs = std::move(crs);
    impl->transform = std::move(transform);
    impl->zone = zone;
    impl->identifier = std::move(identifier);
    impl->name = name;
    return Result::success(GridSystem(std::move(impl)));
}

const char* ellipsoidName(Ellipsoid e) { return e == Ellipsoid::Wgs84 ? "WGS84" : "GRS80"; }

// A parameter as a person writes it: 114, 0.9996, 500000 (nine decimals at most, so that a
// central meridian converted from radians does not read 114.00000000000001).
std::string shortest(double v) {
    std::array<char, 400> buf{};
    auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, 9);
    if (ec != std::errc{}) return "?";
    std::string s(buf.data(), end);
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s == "-0" ? "0" : s;
}

}  // namespace

Outcome<GridSystem> GridSystem::fromEpsg(int code) {
    const std::string identifier = "EPSG:" + std::to_string(code);
    if (code <= 0) return Outcome<GridSystem>::failure(identifier + ": an EPSG code is a positive number");
    ContextHandle context = detail::newContext();
    if (!context) return Outcome<GridSystem>::failure("PROJ cannot create a context");
    PjHandle raw(proj_create(context.get(), identifier.c_str()));
    if (!raw)
        return Outcome<GridSystem>::failure(identifier + ": PROJ does not know this CRS (" + lastError(context.get()) +
                                            ")");
    return completeGrid(std::move(context), std::move(raw), identifier, std::nullopt);
}

Outcome<GridSystem> GridSystem::fromCode(std::string_view code) {
    std::string_view digits = code;
    if (digits.size() >= 5) {
        std::string prefix(digits.substr(0, 5));
        for (char& c : prefix) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
        if (prefix == "EPSG:") digits.remove_prefix(5);
    }
    int value = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const bool allDigits = !digits.empty() && digits.front() != '-' && digits.front() != '+';
    if (!allDigits || ec != std::errc{} || end != digits.data() + digits.size())
        return Outcome<GridSystem>::failure("CRS \"" + std::string(code.substr(0, 40)) +
                                            "\": expected EPSG:CODE (for example EPSG:4547)");
    return fromEpsg(value);
}

Outcome<GridSystem> GridSystem::fromTransverseMercator(const TransverseMercator& tm) {
    using Result = Outcome<GridSystem>;
    const double cmDeg = units::radToDeg(tm.centralMeridian_rad);
    if (!std::isfinite(cmDeg) || std::fabs(cmDeg) > 180.0)
        return Result::failure("central meridian " + degreesText(tm.centralMeridian_rad) + " is outside [-180°, 180°]");
    if (!std::isfinite(tm.scale) || tm.scale < 0.9 || tm.scale > 1.1)
        return Result::failure("scale factor " + shortest(tm.scale) + " is outside [0.9, 1.1]");
    if (!std::isfinite(tm.falseEasting_m) || std::fabs(tm.falseEasting_m) > 1e9)
        return Result::failure("false easting " + metresText(tm.falseEasting_m) + " is not a usable number");
    if (!std::isfinite(tm.falseNorthing_m) || std::fabs(tm.falseNorthing_m) > 1e9)
        return Result::failure("false northing " + metresText(tm.falseNorthing_m) + " is not a usable number");

    const std::string definition = "+proj=tmerc +lat_0=0 +lon_0=" + shortest(cmDeg) + " +k=" + shortest(tm.scale) +
                                   " +x_0=" + shortest(tm.falseEasting_m) + " +y_0=" + shortest(tm.falseNorthing_m) +
                                   " +ellps=" + ellipsoidName(tm.ellipsoid) + " +units=m +no_defs +type=crs";
    ContextHandle context = detail::newContext();
    if (!context) return Result::failure("PROJ cannot create a context");
    PjHandle raw(proj_create(context.get(), definition.c_str()));
    if (!raw) return Result::failure(definition + ": PROJ refuses it (" + lastError(context.get()) + ")");
    const Zone zone{cmDeg - kCustomZoneHalfWidth_deg, -90.0, cmDeg + kCustomZoneHalfWidth_deg, 90.0};
    Outcome<GridSystem> grid = completeGrid(std::move(context), std::move(raw), definition, zone);
    if (grid.ok())
        grid.value->impl_->name = "Transverse Mercator CM " + shortest(cmDeg) + "° k " + shortest(tm.scale) + " FE " +
                                  shortest(tm.falseEasting_m) + " m " + ellipsoidName(tm.ellipsoid);
    return grid;
}

std::string GridSystem::name() const { return impl_->name; }
std::string GridSystem::identifier() const { return impl_->identifier; }

Outcome<PointFactors> GridSystem::factors(const GeographicPoint& p) const {
    if (std::string why = impl_->checkInZone(p); !why.empty()) return Outcome<PointFactors>::failure(why);
    proj_errno_reset(impl_->crs.get());
    // On a projected CRS proj_factors() takes longitude and latitude in radians.
    const PJ_FACTORS f = proj_factors(impl_->crs.get(), proj_coord(p.longitude_rad, p.latitude_rad, 0.0, 0.0));
    if (proj_errno(impl_->crs.get()) != 0 || !std::isfinite(f.meridian_convergence) || !(f.meridional_scale > 0.0))
        return Outcome<PointFactors>::failure("PROJ cannot compute the convergence at " + degreesText(p.latitude_rad) +
                                              ", " + degreesText(p.longitude_rad) + " (" +
                                              lastError(impl_->context.get()) + ")");
    return Outcome<PointFactors>::success(PointFactors{f.meridian_convergence, f.meridional_scale});
}

Outcome<GridPoint> GridSystem::toGrid(const GeographicPoint& p) const {
    if (std::string why = impl_->checkInZone(p); !why.empty()) return Outcome<GridPoint>::failure(why);
    proj_errno_reset(impl_->transform.get());
    const PJ_COORD in = proj_coord(units::radToDeg(p.longitude_rad), units::radToDeg(p.latitude_rad), 0.0, 0.0);
    const PJ_COORD out = proj_trans(impl_->transform.get(), PJ_FWD, in);
    if (proj_errno(impl_->transform.get()) != 0 || !std::isfinite(out.xy.x) || !std::isfinite(out.xy.y) ||
        out.xy.x == HUGE_VAL)
        return Outcome<GridPoint>::failure("PROJ cannot project " + degreesText(p.latitude_rad) + ", " +
                                           degreesText(p.longitude_rad) + " (" + lastError(impl_->context.get()) + ")");
    return Outcome<GridPoint>::success(GridPoint{out.xy.x, out.xy.y});
}

Outcome<GeographicPoint> GridSystem::toGeographic(const GridPoint& g) const {
    using Result = Outcome<GeographicPoint>;
    if (!std::isfinite(g.easting_m) || !std::isfinite(g.northing_m))
        return Result::failure("the grid coordinates are not finite numbers");
    proj_errno_reset(impl_->transform.get());
    const PJ_COORD out = proj_trans(impl_->transform.get(), PJ_INV, proj_coord(g.easting_m, g.northing_m, 0.0, 0.0));
    const GeographicPoint p{units::degToRad(out.lp.phi), units::degToRad(out.lp.lam)};
    const std::string where = "E " + metresText(g.easting_m) + ", N " + metresText(g.northing_m);
    if (proj_errno(impl_->transform.get()) != 0 || !checkGeographic(p).empty())
        return Result::failure(where + " is not a point of " + impl_->name + " (" + lastError(impl_->context.get()) +
                               ")");
    if (std::string why = impl_->checkInZone(p); !why.empty()) return Result::failure(where + ": " + why);
    return Result::success(p);
}

}  // namespace nf::geodesy
