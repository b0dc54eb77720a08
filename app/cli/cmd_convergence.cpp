// northfinder-cli convergence: the meridian convergence, the point scale factor and the grid
// coordinates of a point on a map grid (an EPSG projected CRS, or a transverse Mercator with a
// given central meridian), so that a surveyor can check a station by hand. The point is given
// by latitude/longitude or by its grid easting/northing.
#include <QCommandLineParser>
#include <QJsonObject>

#include <cmath>

#include "app/presentation/angle_text.h"
#include "app/settings/app_settings.h"
#include "cli_common.h"
#include "commands.h"
#include "core/units.h"
#include "geodesy/grid_system.h"

namespace nf::cli {
namespace {

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

// Options of a custom transverse Mercator that mean nothing with --crs.
const QStringList kCustomGridOptions = {"false-easting", "scale", "ellipsoid"};

geodesy::GridSystem readGrid(const QCommandLineParser& p) {
    const bool byCode = p.isSet("crs"), byMeridian = p.isSet("central-meridian");
    if (byCode == byMeridian) throw UsageError{"give either --crs EPSG:CODE or --central-meridian DEG"};
    geodesy::Outcome<geodesy::GridSystem> grid;
    if (byCode) {
        for (const QString& name : kCustomGridOptions)
            if (p.isSet(name))
                throw UsageError{QStringLiteral("--%1 goes with --central-meridian, not --crs").arg(name)};
        grid = geodesy::GridSystem::fromCode(p.value("crs").toStdString());
        if (!grid.ok()) throw UsageError{QStringLiteral("--crs: %1").arg(fromStd(grid.error))};
    } else {
        geodesy::TransverseMercator tm;
        const units::ParseResult cm = units::parseLongitude(p.value("central-meridian").toStdString());
        if (!cm.ok()) throw UsageError{QStringLiteral("--central-meridian: %1").arg(fromStd(cm.error))};
        tm.centralMeridian_rad = cm.value;
        if (p.isSet("false-easting")) tm.falseEasting_m = readNumber(p, "false-easting");
        if (p.isSet("scale")) tm.scale = readNumber(p, "scale");
        if (p.isSet("ellipsoid")) {
            const QString e = p.value("ellipsoid").trimmed().toUpper().remove(QLatin1Char(' '));
            if (e == "GRS80" || e == "CGCS2000") tm.ellipsoid = geodesy::Ellipsoid::Grs80;
            else if (e == "WGS84") tm.ellipsoid = geodesy::Ellipsoid::Wgs84;
            else
                throw UsageError{
                    QStringLiteral("--ellipsoid: \"%1\" is not GRS80 or WGS84").arg(p.value("ellipsoid").left(40))};
        }
        grid = geodesy::GridSystem::fromTransverseMercator(tm);
        if (!grid.ok()) throw UsageError{fromStd(grid.error)};
    }
    return std::move(*grid.value);
}

// The point: latitude and longitude, or grid easting and northing (both of one pair).
geodesy::GeographicPoint readPoint(const QCommandLineParser& p, const geodesy::GridSystem& grid) {
    const bool geographic = p.isSet("latitude") || p.isSet("longitude");
    const bool onGrid = p.isSet("easting") || p.isSet("northing");
    if (geographic == onGrid)
        throw UsageError{"give the point as --latitude and --longitude, or as --easting and --northing"};
    if (geographic) {
        if (!p.isSet("latitude") || !p.isSet("longitude")) throw UsageError{"give both --latitude and --longitude"};
        const geodesy::GeographicPoint point{readLatitude(p, "latitude"), readLongitude(p, "longitude")};
        if (std::string why = geodesy::checkGeographic(point); !why.empty()) throw UsageError{fromStd(why)};
        return point;
    }
    if (!p.isSet("easting") || !p.isSet("northing")) throw UsageError{"give both --easting and --northing"};
    const geodesy::Outcome<geodesy::GeographicPoint> point =
        grid.toGeographic({readNumber(p, "easting"), readNumber(p, "northing")});
    if (!point.ok()) throw UsageError{fromStd(point.error)};
    return *point.value;
}

units::AngleUnit readUnit(const QCommandLineParser& p) {
    if (!p.isSet("unit")) return op::AppSettings().angleUnit();
    const std::optional<units::AngleUnit> unit = units::parseAngleUnit(p.value("unit").toStdString());
    if (!unit)
        throw UsageError{
            QStringLiteral("--unit: \"%1\" is not an angle unit (deg, dms, mil, mil6000, gon, arcsec, rad)")
                .arg(p.value("unit").left(40))};
    return *unit;
}

QString metres(double m) { return QString::number(m, 'f', 3) + QStringLiteral(" m"); }

}  // namespace

int runConvergence(const QStringList& args) {
    QCommandLineParser p;
    // name, help, value name ("" for a flag)
    static const char* const kOptions[][3] = {
        {"latitude", "Latitude of the point (decimal degrees or DMS, N/S).", "deg"},
        {"longitude", "Longitude of the point (decimal degrees or DMS, E/W).", "deg"},
        {"easting", "Grid easting of the point instead of latitude/longitude.", "m"},
        {"northing", "Grid northing of the point instead of latitude/longitude.", "m"},
        {"crs", "The grid: an EPSG projected CRS (CGCS2000 Gauss-Kruger 4491-4554, UTM 326zz/327zz).", "EPSG:CODE"},
        {"central-meridian", "The grid: a transverse Mercator with this central meridian.", "deg"},
        {"false-easting", "With --central-meridian: false easting (default 500000).", "m"},
        {"scale", "With --central-meridian: scale on the central meridian (default 1).", "k"},
        {"ellipsoid", "With --central-meridian: GRS80 (CGCS2000, the default) or WGS84.", "name"},
        {"unit", "Angle unit of the text output: deg, dms, mil, mil6000, gon (default: the settings').", "unit"},
        {"json", "Print JSON instead of text.", ""},
    };
    for (const auto& [name, help, value] : kOptions)
        p.addOption(*value ? QCommandLineOption(name, help, value) : QCommandLineOption(name, help));
    if (!parseOrHelp(p, "convergence", args,
                     "Meridian convergence (grid azimuth = true azimuth - convergence), point scale factor and "
                     "grid coordinates of a point."))
        return 0;
    if (!p.positionalArguments().isEmpty())
        throw UsageError{QStringLiteral("unexpected argument \"%1\"").arg(p.positionalArguments().first().left(40))};

    const geodesy::GridSystem grid = readGrid(p);
    const geodesy::GeographicPoint point = readPoint(p, grid);
    const units::AngleUnit unit = p.isSet("json") ? units::AngleUnit::Degrees : readUnit(p);
    const geodesy::Outcome<geodesy::PointFactors> factors = grid.factors(point);
    if (!factors.ok()) throw UsageError{fromStd(factors.error)};
    const geodesy::Outcome<geodesy::GridPoint> onGrid = grid.toGrid(point);
    if (!onGrid.ok()) throw UsageError{fromStd(onGrid.error)};
    const double gamma = factors.value->meridianConvergence_rad;

    if (p.isSet("json")) {
        QJsonObject o;
        o["crs"] = fromStd(grid.identifier());
        o["crs_name"] = fromStd(grid.name());
        o["latitude_deg"] = units::radToDeg(point.latitude_rad);
        o["longitude_deg"] = units::radToDeg(point.longitude_rad);
        o["meridian_convergence_deg"] = units::radToDeg(gamma);
        o["meridian_convergence_arcsec"] = units::radToArcsec(gamma);
        o["easting_m"] = onGrid.value->easting_m;
        o["northing_m"] = onGrid.value->northing_m;
        o["scale_factor"] = factors.value->scaleFactor;
        printJson(o);
        return 0;
    }
    printLine(QStringLiteral("Grid:                 %1 (%2)").arg(fromStd(grid.name()), fromStd(grid.identifier())));
    printLine(QStringLiteral("Point:                %1, %2")
                  .arg(fromStd(units::formatLatitude(point.latitude_rad, 4)),
                       fromStd(units::formatLongitude(point.longitude_rad, 4))));
    printLine(
        QStringLiteral("Meridian convergence: %1 (grid north %2 of true north; grid azimuth = true - convergence)")
            .arg(op::azimuthText(gamma, unit), gamma >= 0 ? QStringLiteral("east") : QStringLiteral("west")));
    printLine(QStringLiteral("Easting:              %1").arg(metres(onGrid.value->easting_m)));
    printLine(QStringLiteral("Northing:             %1").arg(metres(onGrid.value->northing_m)));
    printLine(QStringLiteral("Scale factor:         %1").arg(QString::number(factors.value->scaleFactor, 'f', 9)));
    return 0;
}

}  // namespace nf::cli
