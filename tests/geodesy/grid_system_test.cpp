// GridSystem against computations that do not use PROJ: the ellipsoidal series of the
// meridian convergence and of the point scale factor (transverse Mercator / Gauss-Krueger),
// the Krueger series of the grid coordinates, a coordinate published by EPSG, the sign of
// gamma from the grid's own geometry, and every refusal.
#include <gtest/gtest.h>
#include <proj.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "geodesy/grid_system.h"

namespace {

using namespace nf::geodesy;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kArcsec = kDeg / 3600.0;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

GeographicPoint at(double latDeg, double lonDeg) { return {latDeg * kDeg, lonDeg * kDeg}; }

GridSystem grid(const std::string& code) {
    Outcome<GridSystem> g = GridSystem::fromCode(code);
    EXPECT_TRUE(g.ok()) << code << ": " << g.error;
    return std::move(*g.value);
}

// ---- the independent computation ---------------------------------------------------------
// The ellipsoid constants, then the series of a transverse Mercator with central meridian
// lon0 (SURVEYING.md §2 for gamma; Snyder, "Map Projections: A Working Manual", eqs. 8-9 to
// 8-11 and 3-21 for k, x, y and the meridian arc). l = lon - lon0, t = tan(lat),
// eta^2 = e'^2 cos^2(lat).
struct Ellipse {
    double a, f;
    double e2() const { return f * (2.0 - f); }
    double ep2() const { return e2() / (1.0 - e2()); }
};
constexpr Ellipse kGrs80{6378137.0, 1.0 / 298.257222101};
constexpr Ellipse kWgs84{6378137.0, 1.0 / 298.257223563};

struct SeriesTerms {
    double l, s, c, t, eta2;
};
SeriesTerms terms(const Ellipse& el, double latDeg, double lonDeg, double cmDeg) {
    const double phi = latDeg * kDeg;
    return {(lonDeg - cmDeg) * kDeg, std::sin(phi), std::cos(phi), std::tan(phi),
            el.ep2() * std::cos(phi) * std::cos(phi)};
}

double convergenceSeries(const Ellipse& el, double latDeg, double lonDeg, double cmDeg) {
    const auto [l, s, c, t, n2] = terms(el, latDeg, lonDeg, cmDeg);
    const double lc2 = l * l * c * c;
    return l * s * (1.0 + lc2 / 3.0 * (1.0 + 3.0 * n2 + 2.0 * n2 * n2) + lc2 * lc2 / 15.0 * (2.0 - t * t));
}

double scaleSeries(const Ellipse& el, double latDeg, double lonDeg, double cmDeg, double k0) {
    const auto [l, s, c, t, n2] = terms(el, latDeg, lonDeg, cmDeg);
    const double lc2 = l * l * c * c, t2 = t * t;
    return k0 * (1.0 + lc2 / 2.0 * (1.0 + n2) + lc2 * lc2 / 24.0 * (5.0 - 4.0 * t2 + 14.0 * n2 - 28.0 * t2 * n2) +
                 lc2 * lc2 * lc2 / 720.0 * (61.0 - 148.0 * t2 + 16.0 * t2 * t2));
}

double meridianArc(const Ellipse& el, double phi) {
    const double e2 = el.e2(), e4 = e2 * e2, e6 = e4 * e2, e8 = e6 * e2;
    return el.a * ((1.0 - e2 / 4.0 - 3.0 * e4 / 64.0 - 5.0 * e6 / 256.0 - 175.0 * e8 / 16384.0) * phi -
                   (3.0 * e2 / 8.0 + 3.0 * e4 / 32.0 + 45.0 * e6 / 1024.0 + 105.0 * e8 / 4096.0) * std::sin(2.0 * phi) +
                   (15.0 * e4 / 256.0 + 45.0 * e6 / 1024.0 + 525.0 * e8 / 16384.0) * std::sin(4.0 * phi) -
                   (35.0 * e6 / 3072.0 + 175.0 * e8 / 12288.0) * std::sin(6.0 * phi) +
                   315.0 * e8 / 131072.0 * std::sin(8.0 * phi));
}

GridPoint gridSeries(const Ellipse& el, double latDeg, double lonDeg, double cmDeg, double k0, double fe, double fn) {
    const auto [l, s, c, t, n2] = terms(el, latDeg, lonDeg, cmDeg);
    const double nu = el.a / std::sqrt(1.0 - el.e2() * s * s);
    const double A = l * c, t2 = t * t;
    const double x = A + A * A * A / 6.0 * (1.0 - t2 + n2) +
                     std::pow(A, 5) / 120.0 * (5.0 - 18.0 * t2 + t2 * t2 + 14.0 * n2 - 58.0 * t2 * n2);
    const double y = meridianArc(el, latDeg * kDeg) +
                     nu * t *
                         (A * A / 2.0 + std::pow(A, 4) / 24.0 * (5.0 - t2 + 9.0 * n2 + 4.0 * n2 * n2) +
                          std::pow(A, 6) / 720.0 * (61.0 - 58.0 * t2 + t2 * t2 + 270.0 * n2 - 330.0 * t2 * n2));
    return {fe + k0 * nu * x, fn + k0 * y};
}

// ---- gamma and k against the series ------------------------------------------------------
struct Case {
    const char* crs;
    double lat, lon, cm, k0;
    const Ellipse* ellipse;
    const char* where;
};

const Case kCases[] = {
    {"EPSG:4547", 30.0, 114.7, 114.0, 1.0, &kGrs80, "3° zone CM 114E, north, east of the CM"},
    {"EPSG:4547", 30.0, 113.2, 114.0, 1.0, &kGrs80, "3° zone CM 114E, north, west of the CM"},
    {"EPSG:4547", 36.5, 115.49, 114.0, 1.0, &kGrs80, "3° zone CM 114E, at its eastern edge"},
    {"EPSG:4526", 41.0, 112.52, 114.0, 1.0, &kGrs80, "3° zone 38 (zone-prefixed easting), western edge"},
    {"EPSG:4498", 40.0, 119.95, 117.0, 1.0, &kGrs80, "6° zone 20 (CM 117E), at its eastern edge"},
    {"EPSG:4512", 47.0, 135.0 - 2.97, 135.0, 1.0, &kGrs80, "6° zone CM 135E, at its western edge"},
    {"EPSG:32650", 45.0, 114.2, 117.0, 0.9996, &kWgs84, "UTM 50N, west of the CM near the edge"},
    {"EPSG:32750", -33.9, 115.5, 117.0, 0.9996, &kWgs84, "UTM 50S, south, west of the CM"},
    {"EPSG:32750", -33.9, 119.8, 117.0, 0.9996, &kWgs84, "UTM 50S, south, east of the CM"},
    {"EPSG:32733", -12.0, 17.9, 15.0, 0.9996, &kWgs84, "UTM 33S, near the equator, eastern edge"},
};

TEST(GridSystem, ConvergenceMatchesTheEllipsoidalSeriesTo0p01Arcsec) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(std::string(c.crs) + ": " + c.where);
        const GridSystem g = grid(c.crs);
        const Outcome<PointFactors> f = g.factors(at(c.lat, c.lon));
        ASSERT_TRUE(f.ok()) << f.error;
        const double series = convergenceSeries(*c.ellipse, c.lat, c.lon, c.cm);
        EXPECT_NEAR(f.value->meridianConvergence_rad, series, 0.01 * kArcsec)
            << "difference " << (f.value->meridianConvergence_rad - series) / kArcsec << "\"";
        // The sign follows the hemisphere and the side of the central meridian.
        EXPECT_EQ(f.value->meridianConvergence_rad > 0, (c.lat > 0) == (c.lon > c.cm));
    }
}

TEST(GridSystem, ScaleFactorMatchesTheSeries) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(std::string(c.crs) + ": " + c.where);
        const Outcome<PointFactors> f = grid(c.crs).factors(at(c.lat, c.lon));
        ASSERT_TRUE(f.ok()) << f.error;
        EXPECT_NEAR(f.value->scaleFactor, scaleSeries(*c.ellipse, c.lat, c.lon, c.cm, c.k0), 1e-9);
    }
}

TEST(GridSystem, GridCoordinatesMatchTheKruegerSeries) {
    struct Grid {
        const char* crs;
        double lat, lon, cm, k0, fe, fn;
        const Ellipse* ellipse;
    };
    const Grid cases[] = {
        {"EPSG:4547", 30.0, 114.7, 114.0, 1.0, 500000.0, 0.0, &kGrs80},
        {"EPSG:4526", 41.0, 112.52, 114.0, 1.0, 38500000.0, 0.0, &kGrs80},
        {"EPSG:4498", 40.0, 119.95, 117.0, 1.0, 20500000.0, 0.0, &kGrs80},
        {"EPSG:32750", -33.9, 119.8, 117.0, 0.9996, 500000.0, 10000000.0, &kWgs84},
    };
    for (const Grid& c : cases) {
        SCOPED_TRACE(c.crs);
        const Outcome<GridPoint> p = grid(c.crs).toGrid(at(c.lat, c.lon));
        ASSERT_TRUE(p.ok()) << p.error;
        const GridPoint s = gridSeries(*c.ellipse, c.lat, c.lon, c.cm, c.k0, c.fe, c.fn);
        // Easting first, whatever order the registry gives the axes (the CGCS2000 zones are
        // northing first there).
        EXPECT_NEAR(p.value->easting_m, s.easting_m, 0.005);
        EXPECT_NEAR(p.value->northing_m, s.northing_m, 0.005);
    }
}

// EPSG Guidance Note 7-2, the transverse Mercator example (OSGB 1936 / British National Grid):
// 50°30'00"N, 00°30'00"E -> E 577 274.99 m, N 69 740.50 m.
TEST(GridSystem, PublishedBritishNationalGridExample) {
    const Outcome<GridPoint> p = grid("EPSG:27700").toGrid(at(50.5, 0.5));
    ASSERT_TRUE(p.ok()) << p.error;
    EXPECT_NEAR(p.value->easting_m, 577274.99, 0.01);
    EXPECT_NEAR(p.value->northing_m, 69740.50, 0.01);
}

TEST(GridSystem, GridToGeographicRoundTrip) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(std::string(c.crs) + ": " + c.where);
        const GridSystem g = grid(c.crs);
        const Outcome<GridPoint> p = g.toGrid(at(c.lat, c.lon));
        ASSERT_TRUE(p.ok()) << p.error;
        const Outcome<GeographicPoint> back = g.toGeographic(*p.value);
        ASSERT_TRUE(back.ok()) << back.error;
        EXPECT_NEAR(back.value->latitude_rad, c.lat * kDeg, 1e-11);  // 0.06 mm
        EXPECT_NEAR(back.value->longitude_rad, c.lon * kDeg, 1e-11);
    }
}

// The sign from the grid's own geometry, without proj_factors: a short step due north on
// the ellipsoid, projected, points at grid azimuth -gamma (grid azimuth = true - gamma).
TEST(GridSystem, SignOfGammaIsTheDocumentedOne) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(std::string(c.crs) + ": " + c.where);
        const GridSystem g = grid(c.crs);
        const double step = 1e-6;  // rad of latitude, ~6 m
        const Outcome<GridPoint> a = g.toGrid(at(c.lat - step / kDeg / 2, c.lon));
        const Outcome<GridPoint> b = g.toGrid(at(c.lat + step / kDeg / 2, c.lon));
        const Outcome<PointFactors> f = g.factors(at(c.lat, c.lon));
        ASSERT_TRUE(a.ok() && b.ok() && f.ok());
        const double gridAzimuthOfTrueNorth =
            std::atan2(b.value->easting_m - a.value->easting_m, b.value->northing_m - a.value->northing_m);
        EXPECT_NEAR(gridAzimuthOfTrueNorth, -f.value->meridianConvergence_rad, 0.01 * kArcsec);
    }
    // In the north, east of the central meridian, a line's grid azimuth is smaller than its true azimuth.
    const Outcome<PointFactors> f = grid("EPSG:4547").factors(at(30.0, 115.0));
    ASSERT_TRUE(f.ok()) << f.error;
    const double trueAzimuth = 45.0 * kDeg;
    EXPECT_GT(f.value->meridianConvergence_rad, 0.0);
    EXPECT_LT(trueAzimuth - f.value->meridianConvergence_rad, trueAzimuth);
}

// PROJ 9.1's proj_factors() is wrong on CRSs whose first axis is the northing, as EPSG
// defines the CGCS2000 zones: the comparison above is only a test of the normalisation if
// the registry really gives them northing first.
TEST(GridSystem, CgcsZonesAreNorthingFirstInTheRegistry) {
    PJ_CONTEXT* ctx = proj_context_create();
    PJ* crs = proj_create(ctx, "EPSG:4547");
    ASSERT_NE(crs, nullptr);
    PJ* cs = proj_crs_get_coordinate_system(ctx, crs);
    const char* direction = nullptr;
    ASSERT_TRUE(proj_cs_get_axis_info(ctx, cs, 0, nullptr, nullptr, &direction, nullptr, nullptr, nullptr, nullptr));
    EXPECT_STREQ(direction, "north");
    proj_destroy(cs);
    proj_destroy(crs);
    proj_context_destroy(ctx);
}

TEST(GridSystem, CustomTransverseMercatorOnGrs80AndWgs84) {
    for (Ellipsoid e : {Ellipsoid::Grs80, Ellipsoid::Wgs84}) {
        const Ellipse& el = e == Ellipsoid::Grs80 ? kGrs80 : kWgs84;
        TransverseMercator tm;
        tm.centralMeridian_rad = 116.25 * kDeg;
        tm.ellipsoid = e;
        Outcome<GridSystem> g = GridSystem::fromTransverseMercator(tm);
        ASSERT_TRUE(g.ok()) << g.error;
        for (double lat : {39.9, -45.0}) {
            const Outcome<PointFactors> f = g.value->factors(at(lat, 117.0));
            ASSERT_TRUE(f.ok()) << f.error;
            EXPECT_NEAR(f.value->meridianConvergence_rad, convergenceSeries(el, lat, 117.0, 116.25), 0.01 * kArcsec);
            EXPECT_NEAR(f.value->scaleFactor, scaleSeries(el, lat, 117.0, 116.25, 1.0), 1e-9);
            const Outcome<GridPoint> p = g.value->toGrid(at(lat, 117.0));
            ASSERT_TRUE(p.ok()) << p.error;
            const GridPoint s = gridSeries(el, lat, 117.0, 116.25, 1.0, 500000.0, 0.0);
            EXPECT_NEAR(p.value->easting_m, s.easting_m, 0.005);
            EXPECT_NEAR(p.value->northing_m, s.northing_m, 0.005);
        }
    }
    // Other false easting and scale: E = FE + k0 * x.
    TransverseMercator tm;
    tm.centralMeridian_rad = 116.25 * kDeg;
    tm.falseEasting_m = 50000.0;
    tm.scale = 0.9999;
    Outcome<GridSystem> g = GridSystem::fromTransverseMercator(tm);
    ASSERT_TRUE(g.ok()) << g.error;
    const Outcome<GridPoint> p = g.value->toGrid(at(39.9, 117.0));
    ASSERT_TRUE(p.ok()) << p.error;
    const GridPoint s = gridSeries(kGrs80, 39.9, 117.0, 116.25, 0.9999, 50000.0, 0.0);
    EXPECT_NEAR(p.value->easting_m, s.easting_m, 0.005);
    EXPECT_NEAR(p.value->northing_m, s.northing_m, 0.005);
}

TEST(GridSystem, NamesAndIdentifiers) {
    const GridSystem g = grid("epsg:4547");
    EXPECT_EQ(g.identifier(), "EPSG:4547");
    EXPECT_TRUE(contains(g.name(), "CGCS2000")) << g.name();
    EXPECT_EQ(grid("32650").identifier(), "EPSG:32650");
    TransverseMercator tm;
    tm.centralMeridian_rad = 116.25 * kDeg;
    tm.scale = 0.9999;
    const Outcome<GridSystem> custom = GridSystem::fromTransverseMercator(tm);
    ASSERT_TRUE(custom.ok()) << custom.error;
    EXPECT_EQ(custom.value->name(), "Transverse Mercator CM 116.25° k 0.9999 FE 500000 m GRS80");
    EXPECT_EQ(
        custom.value->identifier(),
        "+proj=tmerc +lat_0=0 +lon_0=116.25 +k=0.9999 +x_0=500000 +y_0=0 +ellps=GRS80 +units=m +no_defs +type=crs");
}

TEST(GridSystem, MovedObjectKeepsWorking) {
    GridSystem a = grid("EPSG:4547");
    GridSystem b = std::move(a);
    EXPECT_TRUE(b.factors(at(30.0, 114.5)).ok());
}

// ---- refusals -----------------------------------------------------------------------------
TEST(GridSystem, RefusesCodesItCannotUse) {
    struct Bad {
        const char* code;
        const char* message;
    };
    for (const Bad& b :
         {Bad{"EPSG:999999", "PROJ does not know this CRS"}, Bad{"EPSG:4490", "geographic"},
          Bad{"EPSG:4326", "not a projected CRS"}, Bad{"EPSG:4978", "geocentric"}, Bad{"EPSG:5773", "vertical"},
          Bad{"EPSG:2229", "only grids in metres"}, Bad{"EPSG:", "expected EPSG:CODE"},
          Bad{"EPSG:45x7", "expected EPSG:CODE"}, Bad{"ESRI:102100", "expected EPSG:CODE"},
          Bad{"-4547", "expected EPSG:CODE"}, Bad{"", "expected EPSG:CODE"}, Bad{"EPSG:0", "positive"}}) {
        const Outcome<GridSystem> g = GridSystem::fromCode(b.code);
        EXPECT_FALSE(g.ok()) << b.code;
        EXPECT_TRUE(contains(g.error, b.message)) << b.code << ": " << g.error;
    }
}

TEST(GridSystem, RefusesImpossibleCoordinates) {
    const GridSystem g = grid("EPSG:4547");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Bad {
        GeographicPoint p;
        const char* message;
    };
    for (const Bad& b :
         {Bad{at(90.5, 114.0), "outside [-90°, 90°]"}, Bad{at(-91.0, 114.0), "outside [-90°, 90°]"},
          Bad{at(30.0, 180.5), "outside [-180°, 180°]"}, Bad{at(30.0, -200.0), "outside [-180°, 180°]"},
          Bad{{nan, 0.0}, "latitude is not a finite number"}, Bad{{0.5, nan}, "longitude is not a finite number"},
          Bad{at(30.0, 120.0), "far outside the zone"}, Bad{at(-30.0, 114.0), "far outside the zone"}}) {
        const Outcome<PointFactors> f = g.factors(b.p);
        const Outcome<GridPoint> p = g.toGrid(b.p);
        EXPECT_FALSE(f.ok());
        EXPECT_FALSE(p.ok());
        EXPECT_TRUE(contains(f.error, b.message)) << f.error;
        EXPECT_TRUE(contains(p.error, b.message)) << p.error;
    }
    // Inside the margin beyond the zone edge (115.5E) a station is still computed.
    EXPECT_TRUE(g.factors(at(30.0, 116.2)).ok());
    // A custom grid's zone is its central meridian +-3° (+ the margin).
    TransverseMercator tm;
    tm.centralMeridian_rad = 100.0 * kDeg;
    Outcome<GridSystem> custom = GridSystem::fromTransverseMercator(tm);
    ASSERT_TRUE(custom.ok()) << custom.error;
    EXPECT_TRUE(custom.value->factors(at(-60.0, 103.9)).ok());
    EXPECT_TRUE(contains(custom.value->factors(at(-60.0, 104.1)).error, "far outside the zone"));
}

TEST(GridSystem, RefusesImpossibleGridCoordinates) {
    const GridSystem g = grid("EPSG:4547");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(contains(g.toGeographic({nan, 3.3e6}).error, "not finite"));
    EXPECT_TRUE(contains(g.toGeographic({500000.0, std::numeric_limits<double>::infinity()}).error, "not finite"));
    // 1500 km east of the central meridian: a typing error, not a point of the zone.
    const Outcome<GeographicPoint> far = g.toGeographic({2000000.0, 3.3e6});
    EXPECT_FALSE(far.ok());
    EXPECT_TRUE(contains(far.error, "E 2000000.000 m")) << far.error;
    EXPECT_FALSE(g.toGeographic({500000.0, 1e9}).ok());
}

TEST(GridSystem, RefusesImpossibleCustomGrids) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto refusal = [](auto change) {
        TransverseMercator tm;
        tm.centralMeridian_rad = 114.0 * kDeg;
        change(tm);
        const Outcome<GridSystem> g = GridSystem::fromTransverseMercator(tm);
        EXPECT_FALSE(g.ok());
        return g.error;
    };
    EXPECT_TRUE(
        contains(refusal([](TransverseMercator& t) { t.centralMeridian_rad = 181.0 * kDeg; }), "central meridian"));
    EXPECT_TRUE(contains(refusal([&](TransverseMercator& t) { t.centralMeridian_rad = nan; }), "central meridian"));
    EXPECT_TRUE(contains(refusal([](TransverseMercator& t) { t.scale = 0.0; }), "scale factor"));
    EXPECT_TRUE(contains(refusal([&](TransverseMercator& t) { t.scale = nan; }), "scale factor"));
    EXPECT_TRUE(contains(refusal([&](TransverseMercator& t) { t.falseEasting_m = nan; }), "false easting"));
    EXPECT_TRUE(contains(refusal([](TransverseMercator& t) { t.falseNorthing_m = 1e12; }), "false northing"));
}

}  // namespace
