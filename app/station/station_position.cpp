#include "app/station/station_position.h"

#include <QCoreApplication>

#include "geodesy/grid_system.h"

namespace nf::runs {
namespace {

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

// The messages' translation context ("nf::runs::StationPosition").
struct StationPosition {
    Q_DECLARE_TR_FUNCTIONS(nf::runs::StationPosition)
};

geodesy::Outcome<geodesy::GridSystem> gridSystemOf(const GridChoice& choice) {
    if (!choice.crs.isEmpty()) {
        if (choice.centralMeridian_rad)
            return geodesy::Outcome<geodesy::GridSystem>::failure("give either a CRS or a central meridian, not both");
        return geodesy::GridSystem::fromCode(choice.crs.toStdString());
    }
    if (!choice.centralMeridian_rad)
        return geodesy::Outcome<geodesy::GridSystem>::failure("the grid needs a CRS or a central meridian");
    geodesy::TransverseMercator tm;
    tm.centralMeridian_rad = *choice.centralMeridian_rad;
    tm.falseEasting_m = choice.falseEasting_m;
    tm.scale = choice.scale;
    tm.ellipsoid = choice.wgs84 ? geodesy::Ellipsoid::Wgs84 : geodesy::Ellipsoid::Grs80;
    return geodesy::GridSystem::fromTransverseMercator(tm);
}

}  // namespace

QString makeStation(const StationEntry& entry, survey::Station& out) {
    const QString name = entry.name.left(64);
    // The geodesy's reasons are English; the station's own are translated.
    const auto fail = [&](const QString& why) { return StationPosition::tr("station %1: %2").arg(name, why); };
    const auto failWith = [&](const std::string& why) { return fail(fromStd(why)); };
    const bool onGrid = entry.easting_m || entry.northing_m;
    if (onGrid && entry.geodetic)
        return fail(StationPosition::tr("give the position as latitude/longitude or as grid coordinates, not both"));
    if (onGrid && !(entry.easting_m && entry.northing_m))
        return fail(StationPosition::tr("grid coordinates need both easting and northing"));
    if (onGrid && !entry.grid) return fail(StationPosition::tr("grid coordinates need their CRS or central meridian"));
    if (entry.grid && entry.convergence_rad)
        return fail(StationPosition::tr("the meridian convergence is computed from the grid: do not give it as well"));
    if (entry.grid && !onGrid && !entry.geodetic)
        return fail(StationPosition::tr("a grid without a position gives no convergence"));

    survey::Station s;
    s.name = entry.name.toStdString();
    s.geodetic = entry.geodetic;
    s.convergence_rad = entry.convergence_rad;
    s.laplace_rad = entry.laplace_rad;
    if (entry.geodetic) {
        const geodesy::GeographicPoint p{entry.geodetic->latitude_rad, entry.geodetic->longitude_rad};
        if (std::string why = geodesy::checkGeographic(p); !why.empty()) return failWith(why);
    }
    if (entry.grid) {
        const geodesy::Outcome<geodesy::GridSystem> grid = gridSystemOf(*entry.grid);
        if (!grid.ok()) return failWith(grid.error);
        geodesy::GeographicPoint point;
        geodesy::GridPoint planar;
        if (onGrid) {
            planar = {*entry.easting_m, *entry.northing_m};
            const geodesy::Outcome<geodesy::GeographicPoint> g = grid.value->toGeographic(planar);
            if (!g.ok()) return failWith(g.error);
            point = *g.value;
            s.geodetic = survey::GeodeticPosition{point.latitude_rad, point.longitude_rad, entry.height_m};
        } else {
            point = {entry.geodetic->latitude_rad, entry.geodetic->longitude_rad};
            const geodesy::Outcome<geodesy::GridPoint> e = grid.value->toGrid(point);
            if (!e.ok()) return failWith(e.error);
            planar = *e.value;
        }
        const geodesy::Outcome<geodesy::PointFactors> factors = grid.value->factors(point);
        if (!factors.ok()) return failWith(factors.error);
        s.grid = survey::GridPosition{planar.easting_m, planar.northing_m, grid.value->identifier()};
        s.convergence_rad = factors.value->meridianConvergence_rad;
    }
    // The job's own rules (name, ranges) on a job holding only this station.
    survey::Job alone;
    if (std::string e = survey::addStation(alone, s); !e.empty()) return QString::fromStdString(e);
    out = std::move(s);
    return {};
}

}  // namespace nf::runs
