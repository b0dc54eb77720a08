// northfinder-cli job run: one north-finding session (simulated, from a recording, or live
// over the serial links, with every option of `find`), archived, and filed as a run of the job
// with the horizontal angle β to the target. A simulated instrument may be given an
// instrument constant Δ: it then measures T = A − Δ for the true azimuth A of --azimuth.
#include <QCommandLineParser>

#include <cmath>

#include "cli_common.h"
#include "cmd_job_common.h"
#include "commands.h"
#include "find_run.h"
#include "survey/procedure.h"

namespace nf::cli {

int runJobRun(const QStringList& args) {
    QCommandLineParser p;
    addFindOptions(p);  // --archive comes with find's options: the session and the job share it
    addOptionSpecs(
        p, {{"job", "The job: its id or its name.", "id|name"},
            {"line", "File the run on this line (default: the procedure's next step).", "name"},
            {"beta", "Horizontal angle β from the reference direction to the target, clockwise, in --unit (required).",
             "angle"},
            {"beta-sigma", "The σ of β (required).", "arcsec"},
            {"unit", "Unit of --beta: dms, deg, gon, mil, mil6000 (default: the job's).", "unit"},
            {"instrument-constant", "With --simulate: the simulated instrument's constant Δ (it measures T = A − Δ).",
             "arcsec"}});
    if (!parseOrHelp(p, "job run", args, "Run a north-finding session and file it as a run of an orientation job."))
        return 0;
    if (!p.isSet("beta")) throw UsageError{"--beta ANGLE is required (the horizontal angle to the target)"};
    if (!p.isSet("beta-sigma")) throw UsageError{"--beta-sigma ARCSEC is required (the σ of β)"};
    if (p.isSet("instrument-constant") && !p.isSet("simulate"))
        throw UsageError{"--instrument-constant applies to --simulate only (a real instrument has its own)"};
    if (p.isSet("residuals")) throw UsageError{"--residuals does not apply to job run (use find)"};

    // Everything the user typed is checked before the session runs: a typo costs no session.
    JobContext ctx(p);
    ctx.openJob(p);
    runs::OrientationJob& job = ctx.job();
    runs::RunEntry entry;
    entry.beta_rad = readAngleIn(p, "beta", readJobUnit(p, survey::angleUnitOf(job.job().units)));
    const double betaSigma_arcsec = readNumber(p, "beta-sigma");
    entry.betaSigma_rad = units::arcsecToRad(betaSigma_arcsec);
    entry.line = p.value("line");
    if (!(std::isfinite(betaSigma_arcsec) && betaSigma_arcsec >= 0.0))
        throw UsageError{QStringLiteral("--beta-sigma: %1 is not a σ (0 or more arcseconds)").arg(betaSigma_arcsec)};
    if (QString e = job.checkRun(entry); !e.isEmpty()) throw UsageError{e};

    FindRequest request;
    request.quiet = true;
    request.archive = true;
    if (p.isSet("instrument-constant")) request.azimuthOffset_rad = -readArcsec(p, "instrument-constant");
    FindOutcome found;
    const int code = runFindParsed(p, request, &found);
    if (found.startedUtc.isNull() && code != 0) return code;  // nothing ran
    entry.result = found.result;
    entry.sessionUuid = found.sessionUuid;
    entry.startedUtc = found.startedUtc;
    entry.duration_s = found.duration_s;
    int id = 0;
    if (QString e = job.fileRun(entry, &id); !e.isEmpty()) return failure("job run", e);
    if (p.isSet("json")) {
        QJsonObject o = jobReportJson(job);
        o["filed_run"] = id;
        printJson(o);
    } else {
        const survey::Run& r = job.job().runs.back();
        printLine(QStringLiteral("run %1 filed on %2 (%3): T %4%5; next: %6")
                      .arg(id)
                      .arg(QString::fromStdString(r.line),
                           QString::fromStdString(std::string(survey::runGroupName(r.group))),
                           r.measured.valid ? QString::fromStdString(units::formatAngle(r.measured.azimuth_rad,
                                                                                        units::AngleUnit::Degrees, 5))
                                            : QStringLiteral("none"),
                           r.measured.valid ? QString()
                                            : QStringLiteral(" (%1)").arg(QString::fromStdString(r.measured.problem)),
                           QString::fromStdString(survey::describe(job.nextStep()))));
    }
    // The run is filed either way (a failed session is kept, not counted); the exit code says
    // whether the session itself succeeded.
    return code;
}

}  // namespace nf::cli
