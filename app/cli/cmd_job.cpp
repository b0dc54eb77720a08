// northfinder-cli job VERB: orientation jobs in the archive. `new` makes one, `add-station`
// and `add-line` build it, `run` (cmd_job_run.cpp) files a north-finding session on it,
// `decide` rejects or accepts a run, `show` and `list` print, `report` (cmd_job_report.cpp)
// writes the deliverables. Every change goes through runs::OrientationJob, saved at once.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/archive/job_records.h"
#include "cli_common.h"
#include "cmd_job_common.h"
#include "commands.h"
#include "gnss_fix.h"
#include "survey/procedure.h"
#include "survey/project_units.h"
#include "survey/tolerances.h"

namespace nf::cli {

int runJobRun(const QStringList& args);     // cmd_job_run.cpp
int runJobReport(const QStringList& args);  // cmd_job_report.cpp

namespace {

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

void refuseIf(const QString& error) {
    if (!error.isEmpty()) throw UsageError{error};
}

void printDone(const QCommandLineParser& p, const runs::OrientationJob& job, const QString& what) {
    if (p.isSet("json")) printJson(jobReportJson(job));
    else printLine(QStringLiteral("%1; next: %2").arg(what, fromStd(survey::describe(job.nextStep()))));
}

int jobNew(const QStringList& args) {
    QCommandLineParser p;
    if (!parseJobCommand(
            p, "new", args, "Make a new orientation job in the archive.",
            {{"name", "The job's name (required).", "name"},
             {"instrument", "The instrument's name.", "name"},
             {"procedure", "Runs before-middle-after (default 3-2-3).", "B-M-A"},
             {"tolerance", "Tolerance preset: 15, 25 or custom (default 15).", "preset"},
             {"run-spread", "With --tolerance custom: two runs on one edge differ by at most.", "arcsec"},
             {"mean-error", "With --tolerance custom: the mean error of an orientation at most.", "arcsec"},
             {"drift", "With --tolerance custom: Δ after − Δ before at most.", "arcsec"},
             {"independent", "With --tolerance custom: two orientations of a line differ by at most.", "arcsec"},
             {"units", "Project units: dms, deg, gon, mil6400, mil6000 (default dms).", "unit"},
             {"json", "Print the new job as JSON.", ""}}))
        return 0;
    if (p.isSet("job")) throw UsageError{"--job does not apply to job new (give --name)"};
    if (!p.isSet("name")) throw UsageError{"--name is required"};
    runs::JobSettings s;
    s.name = p.value("name");
    s.instrument = p.value("instrument");
    if (p.isSet("procedure"))
        if (std::string e = survey::parseProcedure(p.value("procedure").toStdString(), s.procedure); !e.empty())
            throw UsageError{QStringLiteral("--procedure: %1").arg(fromStd(e))};
    if (p.isSet("tolerance")) {
        QString t = p.value("tolerance").trimmed();
        if (t == "15" || t == "25") t += '"';
        const auto preset = survey::parseTolerancePreset(t.toStdString());
        if (!preset)
            throw UsageError{
                QStringLiteral("--tolerance: \"%1\" is not 15, 25 or custom").arg(p.value("tolerance").left(40))};
        s.tolerancePreset = *preset;
    }
    const bool custom = s.tolerancePreset == survey::TolerancePreset::Custom;
    for (const char* name : {"run-spread", "mean-error", "drift", "independent"})
        if (p.isSet(name) != custom)
            throw UsageError{custom ? QStringLiteral("--tolerance custom needs --%1").arg(name)
                                    : QStringLiteral("--%1 goes with --tolerance custom").arg(name)};
    if (custom)
        s.customLimits = {readArcsec(p, "run-spread"), readArcsec(p, "mean-error"), readArcsec(p, "drift"),
                          readArcsec(p, "independent")};
    if (p.isSet("units")) {
        const auto u = survey::parseProjectUnit(p.value("units").trimmed().toLower().toStdString());
        if (!u)
            throw UsageError{QStringLiteral("--units: \"%1\" is not dms, deg, gon, mil6400 or mil6000")
                                 .arg(p.value("units").left(40))};
        s.units = *u;
    }
    JobContext ctx(p);
    runs::OrientationJob job(ctx.archive());
    refuseIf(job.create(s));
    if (p.isSet("json")) printJson(jobReportJson(job));
    else printLine(QStringLiteral("job %1 \"%2\" created").arg(job.id()).arg(s.name));
    return 0;
}

int jobList(const QStringList& args) {
    QCommandLineParser p;
    if (!parseJobCommand(p, "list", args, "List the orientation jobs of the archive.",
                         {{"json", "Print the list as JSON.", ""}}))
        return 0;
    JobContext ctx(p);
    QList<archive::JobSummary> list;
    if (QString e = archive::JobRecords(ctx.archive()).list(list); !e.isEmpty()) return failure("job list", e);
    if (p.isSet("json")) {
        QJsonArray a;
        for (const archive::JobSummary& s : list)
            a.append(QJsonObject{{"id", s.id},
                                 {"uuid", s.uuid},
                                 {"name", s.name},
                                 {"created_utc", s.createdUtc.toString(Qt::ISODateWithMs)},
                                 {"modified_utc", s.modifiedUtc.toString(Qt::ISODateWithMs)},
                                 {"stations", s.stations},
                                 {"lines", s.lines},
                                 {"runs", s.runs},
                                 {"problem", s.problem}});
        printJson(QJsonObject{{"jobs", a}});
        return 0;
    }
    for (const archive::JobSummary& s : list)
        printLine(QStringLiteral("%1  %2  %3 stations, %4 lines, %5 runs  modified %6%7")
                      .arg(s.id)
                      .arg(s.name)
                      .arg(s.stations)
                      .arg(s.lines)
                      .arg(s.runs)
                      .arg(s.modifiedUtc.toString(Qt::ISODate),
                           s.problem.isEmpty() ? QString() : QStringLiteral("  (unreadable: %1)").arg(s.problem)));
    return 0;
}

// The grid of --crs or --central-meridian (with its --false-easting, --scale, --ellipsoid).
std::optional<runs::GridChoice> readGridChoice(const QCommandLineParser& p) {
    const bool byCode = p.isSet("crs"), byMeridian = p.isSet("central-meridian");
    if (byCode && byMeridian) throw UsageError{"give either --crs EPSG:CODE or --central-meridian DEG, not both"};
    for (const char* name : {"false-easting", "scale", "ellipsoid"})
        if (p.isSet(name) && !byMeridian)
            throw UsageError{QStringLiteral("--%1 goes with --central-meridian").arg(name)};
    if (!byCode && !byMeridian) return std::nullopt;
    runs::GridChoice g;
    if (byCode) {
        g.crs = p.value("crs");
        return g;
    }
    g.centralMeridian_rad = readLongitude(p, "central-meridian");
    if (p.isSet("false-easting")) g.falseEasting_m = readNumber(p, "false-easting");
    if (p.isSet("scale")) g.scale = readNumber(p, "scale");
    if (p.isSet("ellipsoid")) {
        const QString e = p.value("ellipsoid").trimmed().toUpper().remove(' ');
        if (e == "WGS84") g.wgs84 = true;
        else if (e != "GRS80" && e != "CGCS2000")
            throw UsageError{
                QStringLiteral("--ellipsoid: \"%1\" is not GRS80 or WGS84").arg(p.value("ellipsoid").left(40))};
    }
    return g;
}

int jobAddStation(const QStringList& args) {
    QCommandLineParser p;
    if (!parseJobCommand(
            p, "add-station", args, "Add a station to an orientation job.",
            {{"name", "The station's name (required).", "name"},
             {"latitude", "Latitude (decimal degrees or DMS, N/S).", "deg"},
             {"longitude", "Longitude (decimal degrees or DMS, E/W).", "deg"},
             {"height", "Ellipsoidal height (default 0).", "m"},
             {"easting", "Grid easting instead of latitude/longitude.", "m"},
             {"northing", "Grid northing instead of latitude/longitude.", "m"},
             {"crs", "The grid: an EPSG projected CRS (gives γ).", "EPSG:CODE"},
             {"central-meridian", "The grid: a transverse Mercator with this central meridian (gives γ).", "deg"},
             {"false-easting", "With --central-meridian: false easting (default 500000).", "m"},
             {"scale", "With --central-meridian: scale on the central meridian (default 1).", "k"},
             {"ellipsoid", "With --central-meridian: GRS80 (CGCS2000, default) or WGS84.", "name"},
             {"convergence", "The meridian convergence γ typed in (decimal degrees or DMS), without a grid.", "deg"},
             {"laplace", "Laplace correction L (geodetic − astronomic azimuth).", "arcsec"},
             {"gnss-link", "Take latitude, longitude and height from the GNSS receiver on this port (a fix only).",
              "port"},
             {"gnss-baud", "With --gnss-link: baud rate (default 9600).", "N"},
             {"gnss-timeout", "With --gnss-link: give up after this long without a fix (default 30).", "s"},
             {"json", "Print the job as JSON.", ""}}))
        return 0;
    if (!p.isSet("name")) throw UsageError{"--name is required"};
    runs::StationEntry e;
    e.name = p.value("name");
    const bool geographic = p.isSet("latitude") || p.isSet("longitude");
    const bool onGrid = p.isSet("easting") || p.isSet("northing");
    const bool gnss = p.isSet("gnss-link");
    if (int(geographic) + int(onGrid) + int(gnss) > 1)
        throw UsageError{"give the position once: --latitude/--longitude, --easting/--northing or --gnss-link"};
    for (const char* name : {"gnss-baud", "gnss-timeout"})
        if (p.isSet(name) && !gnss) throw UsageError{QStringLiteral("--%1 goes with --gnss-link").arg(name)};
    const double height = p.isSet("height") ? readNumber(p, "height") : 0.0;
    if (geographic) {
        if (!p.isSet("latitude") || !p.isSet("longitude")) throw UsageError{"give both --latitude and --longitude"};
        e.geodetic = survey::GeodeticPosition{readLatitude(p, "latitude"), readLongitude(p, "longitude"), height};
    }
    if (onGrid) {
        if (!p.isSet("easting") || !p.isSet("northing")) throw UsageError{"give both --easting and --northing"};
        e.easting_m = readNumber(p, "easting");
        e.northing_m = readNumber(p, "northing");
        e.height_m = height;
    }
    e.grid = readGridChoice(p);
    if (p.isSet("convergence")) e.convergence_rad = readAngle(p, "convergence");
    if (p.isSet("laplace")) e.laplace_rad = readArcsec(p, "laplace");
    // Every option is read before the receiver is waited for: a typo costs no wait.
    JobContext ctx(p);
    ctx.openJob(p);
    if (gnss) {
        const double timeout_s = p.isSet("gnss-timeout") ? readNumber(p, "gnss-timeout") : 30.0;
        if (!(timeout_s > 0 && timeout_s <= 3600)) throw UsageError{"--gnss-timeout: must be in (0, 3600] s"};
        devices::GnssState state;
        if (QString why = waitForGnssFix(p.value("gnss-link"), readBaud(p, "gnss-baud", 9600), timeout_s, state);
            !why.isEmpty())
            return failure("job add-station", QStringLiteral("--gnss-link: %1").arg(why));
        const devices::GnssPosition fix = *state.usablePosition();
        // --height overrides the receiver's (a GGA without geoid separation has no ellipsoidal height).
        const double h = p.isSet("height") ? height : fix.ellipsoidalHeight_m().value_or(0.0);
        e.geodetic = survey::GeodeticPosition{fix.latitude_rad, fix.longitude_rad, h};
        std::fprintf(stderr, "GNSS fix: %s, %d satellites\n", std::string(gnss::fixQualityName(state.quality)).c_str(),
                     state.satellites);
    }
    refuseIf(ctx.job().addStation(e));
    printDone(p, ctx.job(), QStringLiteral("station %1 added to job %2").arg(e.name).arg(ctx.job().id()));
    return 0;
}

int jobAddLine(const QStringList& args) {
    QCommandLineParser p;
    if (!parseJobCommand(p, "add-line", args, "Add a known edge or an edge to orient to an orientation job.",
                         {{"name", "The line's name (default FROM-TO).", "name"},
                          {"from", "The station the instrument stands on (required).", "station"},
                          {"to", "The target β points at (required).", "station"},
                          {"known", "A known edge: give its grid azimuth with --azimuth.", ""},
                          {"azimuth", "Known edge: its grid azimuth α₀ in --unit.", "angle"},
                          {"azimuth-sigma", "Known edge: the σ of α₀ (default 0: exact).", "arcsec"},
                          {"arc-to-chord", "The line's arc-to-chord reduction δ (default 0).", "arcsec"},
                          {"unit", "Unit of --azimuth: dms, deg, gon, mil, mil6000 (default: the job's).", "unit"},
                          {"json", "Print the job as JSON.", ""}}))
        return 0;
    if (!p.isSet("from") || !p.isSet("to")) throw UsageError{"--from STATION and --to STATION are required"};
    if (p.isSet("azimuth") && !p.isSet("known"))
        throw UsageError{"--azimuth is the grid azimuth of a known edge: add --known"};
    if (p.isSet("azimuth-sigma") && !p.isSet("known")) throw UsageError{"--azimuth-sigma goes with --known"};
    JobContext ctx(p);
    ctx.openJob(p);
    survey::Line l;
    l.station = p.value("from").toStdString();
    l.target = p.value("to").toStdString();
    l.name = p.isSet("name") ? p.value("name").toStdString() : l.station + "-" + l.target;
    l.knownEdge = p.isSet("known");
    if (p.isSet("azimuth"))
        l.gridAzimuth_rad = readAngleIn(p, "azimuth", readJobUnit(p, survey::angleUnitOf(ctx.job().job().units)));
    if (p.isSet("azimuth-sigma")) l.gridAzimuthSigma_rad = readArcsec(p, "azimuth-sigma");
    if (p.isSet("arc-to-chord")) l.arcToChord_rad = readArcsec(p, "arc-to-chord");
    refuseIf(ctx.job().addLine(l));
    printDone(p, ctx.job(), QStringLiteral("line %1 added to job %2").arg(fromStd(l.name)).arg(ctx.job().id()));
    return 0;
}

int jobDecide(const QStringList& args) {
    QCommandLineParser p;
    if (!parseJobCommand(p, "decide", args, "Reject or accept a run of an orientation job.",
                         {{"run", "The run's id (required).", "N"},
                          {"reject", "Reject the run, with the reason.", "reason"},
                          {"accept", "Accept the run again.", ""},
                          {"note", "With --accept: a note kept with the run.", "text"},
                          {"json", "Print the job as JSON.", ""}}))
        return 0;
    if (!p.isSet("run")) throw UsageError{"--run N is required"};
    if (p.isSet("reject") == p.isSet("accept")) throw UsageError{"give either --reject REASON or --accept"};
    if (p.isSet("note") && !p.isSet("accept")) throw UsageError{"--note goes with --accept (--reject has its reason)"};
    const double run = readNumber(p, "run");
    if (!(run >= 1 && run <= 1e6 && run == std::floor(run))) throw UsageError{"--run: expected a run id (1, 2, ...)"};
    JobContext ctx(p);
    ctx.openJob(p);
    const bool reject = p.isSet("reject");
    refuseIf(ctx.job().decideRun(static_cast<int>(run), reject, reject ? p.value("reject") : p.value("note")));
    printDone(p, ctx.job(),
              QStringLiteral("run %1 %2")
                  .arg(static_cast<int>(run))
                  .arg(reject ? QStringLiteral("rejected") : QStringLiteral("accepted")));
    return 0;
}

int jobShow(const QStringList& args) {
    QCommandLineParser p;
    if (!parseJobCommand(p, "show", args, "Show an orientation job: runs, constant, orientations, checks.",
                         {{"json", "Print the job's report as JSON.", ""}}))
        return 0;
    JobContext ctx(p);
    ctx.openJob(p);
    if (p.isSet("json")) printJson(jobReportJson(ctx.job()));
    else printLine(jobText(ctx.job()));
    return 0;
}

}  // namespace

int runJob(const QStringList& args) {
    static const QString kVerbs = QStringLiteral("new, list, add-station, add-line, run, decide, show, report");
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h") {
        printLine(QStringLiteral("usage: northfinder-cli job VERB [options]   (VERB: %1; VERB --help for its options)")
                      .arg(kVerbs));
        return args.isEmpty() ? 2 : 0;
    }
    const QString verb = args[0];
    const QStringList rest = args.mid(1);
    if (verb == "new") return jobNew(rest);
    if (verb == "list") return jobList(rest);
    if (verb == "add-station") return jobAddStation(rest);
    if (verb == "add-line") return jobAddLine(rest);
    if (verb == "run") return runJobRun(rest);
    if (verb == "decide") return jobDecide(rest);
    if (verb == "show") return jobShow(rest);
    if (verb == "report") return runJobReport(rest);
    throw UsageError{QStringLiteral("unknown verb \"%1\" (expected %2)").arg(verb.left(40), kVerbs)};
}

}  // namespace nf::cli
