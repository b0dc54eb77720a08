#include "cmd_job_common.h"

#include <QJsonDocument>

#include <cmath>

#include "app/archive/job_records.h"
#include "archive_store.h"
#include "cli_common.h"
#include "survey/procedure.h"
#include "survey/project_units.h"
#include "survey/report_data.h"

namespace nf::cli {
namespace {

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

QString angle(double rad, survey::ProjectUnit unit) {
    return std::isfinite(rad) ? fromStd(survey::formatProjectAngle(rad, unit)) : QStringLiteral("-");
}

QString arcsec(double rad) {
    return std::isfinite(rad) ? QString::number(units::radToArcsec(rad), 'f', 1) + QStringLiteral("\"")
                              : QStringLiteral("-");
}

}  // namespace

void addJobOptions(QCommandLineParser& p) {
    p.addOption(QCommandLineOption("archive", "The archive holding the job (default: the shared archive).", "db"));
    p.addOption(QCommandLineOption("job", "The job: its id or its name.", "id|name"));
}

void addOptionSpecs(QCommandLineParser& p, std::initializer_list<OptionSpec> options) {
    for (const OptionSpec& o : options)
        p.addOption(*o.value ? QCommandLineOption(o.name, o.help, o.value) : QCommandLineOption(o.name, o.help));
}

bool parseJobCommand(QCommandLineParser& p, const QString& verb, const QStringList& args, const QString& description,
                     std::initializer_list<OptionSpec> options) {
    addJobOptions(p);
    addOptionSpecs(p, options);
    if (!parseOrHelp(p, QStringLiteral("job ") + verb, args, description)) return false;
    if (!p.positionalArguments().isEmpty())
        throw UsageError{QStringLiteral("unexpected argument \"%1\"").arg(p.positionalArguments().first().left(40))};
    return true;
}

JobContext::JobContext(const QCommandLineParser& p) { openArchive(archive_, p.value("archive")); }

void JobContext::openJob(const QCommandLineParser& p) {
    if (!p.isSet("job")) throw UsageError{"--job ID|NAME is required"};
    qint64 id = 0;
    if (QString e = archive::JobRecords(archive_).find(p.value("job"), id); !e.isEmpty())
        throw UsageError{QStringLiteral("--job: %1").arg(e)};
    job_ = std::make_unique<runs::OrientationJob>(archive_);
    if (QString e = job_->open(id); !e.isEmpty()) throw UsageError{QStringLiteral("--job: %1").arg(e)};
}

units::AngleUnit readJobUnit(const QCommandLineParser& p, units::AngleUnit fallback) {
    if (!p.isSet("unit")) return fallback;
    const QString name = p.value("unit").trimmed().toLower();
    for (units::AngleUnit u : {units::AngleUnit::Dms, units::AngleUnit::Degrees, units::AngleUnit::Gon,
                               units::AngleUnit::Mil, units::AngleUnit::Mil6000})
        if (name == QLatin1String(units::angleUnitName(u).data(), units::angleUnitName(u).size())) return u;
    throw UsageError{
        QStringLiteral("--unit: \"%1\" is not dms, deg, gon, mil or mil6000").arg(p.value("unit").left(40))};
}

double readAngleIn(const QCommandLineParser& p, const QString& name, units::AngleUnit unit) {
    const units::ParseResult r = units::parseAngle(p.value(name).toStdString(), unit);
    if (!r.ok()) throw UsageError{QStringLiteral("--%1: %2").arg(name, fromStd(r.error))};
    return r.value;
}

double readArcsec(const QCommandLineParser& p, const QString& name) {
    const double v = readNumber(p, name);
    if (!(std::fabs(v) < 3600.0))
        throw UsageError{QStringLiteral("--%1: %2 arcseconds is not below 3600 (1°)").arg(name).arg(v)};
    return units::arcsecToRad(v);
}

QJsonObject jobReportJson(const runs::OrientationJob& job) {
    survey::JobReduction red;
    if (QString e = job.reduction(red); !e.isEmpty()) throw UsageError{e};
    QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(survey::reportJson(job.job(), red))).object();
    o["job_id"] = job.id();
    o["job_uuid"] = job.uuid();
    return o;
}

QString jobText(const runs::OrientationJob& job) {
    const survey::Job& j = job.job();
    survey::JobReduction red;
    if (QString e = job.reduction(red); !e.isEmpty()) throw UsageError{e};
    const survey::ProjectUnit u = j.units;
    QStringList out;
    out << QStringLiteral("Job %1: %2 (instrument %3; procedure %4; tolerance %5; units %6)")
               .arg(job.id())
               .arg(fromStd(j.name), fromStd(j.instrument), fromStd(survey::procedureText(j.procedure)),
                    fromStd(std::string(survey::tolerancePresetName(j.tolerancePreset))),
                    fromStd(std::string(survey::projectUnitName(u))));
    for (const survey::Station& s : j.stations)
        out << QStringLiteral("  station %1: γ %2")
                   .arg(fromStd(s.name),
                        s.convergence_rad ? angle(*s.convergence_rad, u) : QStringLiteral("not given"));
    for (const survey::Line& l : j.lines)
        out << QStringLiteral("  line %1 (%2 → %3): %4")
                   .arg(fromStd(l.name), fromStd(l.station), fromStd(l.target),
                        l.knownEdge ? QStringLiteral("known edge α₀ %1 ± %2")
                                          .arg(angle(*l.gridAzimuth_rad, u), arcsec(l.gridAzimuthSigma_rad))
                                    : QStringLiteral("to orient"));
    for (std::size_t i = 0; i < j.runs.size(); ++i) {
        const survey::Run& r = j.runs[i];
        const survey::RunReduction& rr = red.runs[i];
        out << QStringLiteral("  run %1 %2 (%3): T %4 ± %5, β %6, α_t %7%8%9")
                   .arg(r.id)
                   .arg(fromStd(r.line), fromStd(std::string(survey::runGroupName(r.group))),
                        r.measured.valid ? angle(r.measured.azimuth_rad, u) : QStringLiteral("invalid"),
                        arcsec(r.measured.sigma_rad), angle(r.beta_rad, u), angle(rr.grid_rad, u),
                        r.rejected ? QStringLiteral(", rejected: ") + fromStd(r.reason) : QString(),
                        rr.failedChecks.empty() ? QString() : QStringLiteral(", flagged"));
    }
    const survey::ConstantEstimate& c = red.constant.applied;
    out << QStringLiteral("Instrument constant Δ: before %1, after %2, applied %3 ± %4, drift %5")
               .arg(arcsec(red.constant.before.value_rad), arcsec(red.constant.after.value_rad), arcsec(c.value_rad),
                    arcsec(c.sigma_rad), arcsec(red.constant.drift_rad));
    for (const survey::LineOrientation& o : red.orientations)
        out << (o.available ? QStringLiteral("Grid azimuth %1: %2 ± %3 (back %4)")
                                  .arg(fromStd(o.line), angle(o.grid_rad, u), arcsec(o.sigma_rad), angle(o.back_rad, u))
                            : QStringLiteral("Grid azimuth %1: not available").arg(fromStd(o.line)));
    for (const survey::ToleranceCheck& t : red.checks)
        out << QStringLiteral("Check %1 %2: %3 (limit %4) %5")
                   .arg(fromStd(std::string(survey::checkKindName(t.kind))), fromStd(t.subject), arcsec(t.figure_rad),
                        arcsec(t.limit_rad), t.pass ? QStringLiteral("pass") : QStringLiteral("FAIL"));
    for (const std::string& n : red.notes) out << QStringLiteral("Note: %1").arg(fromStd(n));
    out << QStringLiteral("Next: %1").arg(fromStd(survey::describe(red.next)));
    return out.join('\n');
}

}  // namespace nf::cli
