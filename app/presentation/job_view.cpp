#include "app/presentation/job_view.h"

#include <QCoreApplication>

#include <cmath>

#include "app/presentation/angle_text.h"
#include "survey/project_units.h"

namespace nf::op {
namespace {

// The texts in the translation context "nf::op::JobView" (a class, so that lupdate sees it).
struct JobViewText {
    Q_DECLARE_TR_FUNCTIONS(nf::op::JobView)
};

const QString kNone = QStringLiteral("—");

QString azimuth(double rad, survey::ProjectUnit unit) {
    return std::isfinite(rad) ? QString::fromStdString(survey::formatProjectAngle(rad, unit)) : kNone;
}

QString small(double rad, survey::ProjectUnit unit) {
    return std::isfinite(rad) ? smallAngleText(rad, survey::angleUnitOf(unit)) : kNone;
}

QString withSigma(double value_rad, double sigma_rad, survey::ProjectUnit unit) {
    if (!std::isfinite(value_rad)) return kNone;
    if (!std::isfinite(sigma_rad)) return small(value_rad, unit);
    return JobViewText::tr("%1 ± %2").arg(small(value_rad, unit), small(sigma_rad, unit));
}

QString estimateText(const survey::ConstantEstimate& e, survey::ProjectUnit unit) {
    if (!e.available) return kNone;
    return JobViewText::tr("%1 (n = %2)").arg(withSigma(e.value_rad, e.sigma_rad, unit)).arg(e.runs);
}

QString stationText(const survey::Station& s) {
    QString text = QString::fromStdString(s.name);
    if (s.geodetic)
        text += QStringLiteral("  ") + QString::fromStdString(units::formatLatitude(s.geodetic->latitude_rad)) +
                QStringLiteral(" ") + QString::fromStdString(units::formatLongitude(s.geodetic->longitude_rad));
    if (s.grid)
        text += JobViewText::tr("  E %1 m N %2 m (%3)")
                    .arg(s.grid->easting_m, 0, 'f', 3)
                    .arg(s.grid->northing_m, 0, 'f', 3)
                    .arg(QString::fromStdString(s.grid->crs));
    if (s.convergence_rad)
        text += JobViewText::tr("  γ = %1")
                    .arg(QString::fromStdString(units::formatAngle(*s.convergence_rad, units::AngleUnit::Dms, 2)));
    else text += JobViewText::tr("  γ not given");
    return text;
}

JobRunRow runRow(const survey::Job& job, const survey::Run& run, const survey::RunReduction& red) {
    const survey::ProjectUnit u = job.units;
    JobRunRow row;
    row.id = run.id;
    row.line = QString::fromStdString(run.line);
    row.group = runGroupText(run.group);
    row.measured = run.measured.valid ? azimuth(run.measured.azimuth_rad, u) : kNone;
    row.beta = azimuth(run.beta_rad, u);
    row.targetTrue = azimuth(red.targetTrue_rad, u);
    row.grid = azimuth(red.grid_rad, u);
    row.sigma = small(std::isfinite(red.gridSigma_rad) ? red.gridSigma_rad
                      : run.measured.valid             ? run.measured.sigma_rad
                                                       : NAN,
                      u);
    row.rejected = run.rejected;
    row.invalid = !run.measured.valid;
    row.flagged = !red.failedChecks.empty();
    if (row.rejected) row.status = JobViewText::tr("rejected: %1").arg(QString::fromStdString(run.reason));
    else if (row.invalid)
        row.status = JobViewText::tr("invalid QA: %1").arg(QString::fromStdString(run.measured.problem));
    else if (red.used) row.status = JobViewText::tr("used");
    else row.status = JobViewText::tr("not counted");
    QStringList flags;
    for (survey::CheckKind k : red.failedChecks) flags << checkTitle(k);
    flags.removeDuplicates();
    row.flags = flags.join(QStringLiteral(", "));
    return row;
}

// What a check is about, in the UI language: the line and group of a run spread (from its runs),
// the constant's two groups for the drift, else the line the reduction names.
QString checkSubject(const survey::Job& job, const survey::ToleranceCheck& c) {
    if (c.kind == survey::CheckKind::ConstantDrift) return JobViewText::tr("Δ after − Δ before");
    if (c.kind == survey::CheckKind::RunSpread && !c.runs.empty())
        if (const survey::Run* r = survey::findRun(job, c.runs.front()))
            return QString::fromStdString(r->line) + QLatin1Char(' ') + runGroupText(r->group);
    return QString::fromStdString(c.subject);
}

}  // namespace

QString runGroupText(survey::RunGroup group) {
    switch (group) {
    case survey::RunGroup::Before: return JobViewText::tr("before");
    case survey::RunGroup::Middle: return JobViewText::tr("middle");
    case survey::RunGroup::After: return JobViewText::tr("after");
    }
    return {};
}

QString checkTitle(survey::CheckKind kind) {
    switch (kind) {
    case survey::CheckKind::RunSpread: return JobViewText::tr("Run-to-run spread");
    case survey::CheckKind::OrientationMeanError: return JobViewText::tr("Mean error of the orientation");
    case survey::CheckKind::ConstantDrift: return JobViewText::tr("Constant drift before/after");
    case survey::CheckKind::IndependentOrientations: return JobViewText::tr("Independent orientations");
    }
    return {};
}

QString nextStepText(const survey::NextStep& step) {
    if (step.complete) return JobViewText::tr("complete");
    if (step.lineMissing)
        return step.knownEdge ? JobViewText::tr("add a known edge") : JobViewText::tr("add an edge to orient");
    const QString line = QString::fromStdString(step.line);
    if (step.knownEdge)
        return JobViewText::tr("known edge %1 (%2): run %3 of %4")
            .arg(line, runGroupText(step.group))
            .arg(step.run)
            .arg(step.of);
    return JobViewText::tr("edge to orient %1: run %2 of %3").arg(line).arg(step.run).arg(step.of);
}

std::string currentOrientedLine(const survey::Job& job, const survey::JobReduction& reduction) {
    const survey::NextStep& next = reduction.next;
    if (!next.complete && !next.lineMissing && !next.knownEdge) return next.line;
    for (auto it = reduction.orientations.rbegin(); it != reduction.orientations.rend(); ++it)
        if (it->available) return it->line;
    for (const survey::Line& l : job.lines)
        if (!l.knownEdge) return l.name;
    return {};
}

JobView jobView(const survey::Job& job, const survey::JobReduction& reduction) {
    const survey::ProjectUnit u = job.units;
    JobView v;
    v.title = JobViewText::tr("%1 — %2").arg(QString::fromStdString(job.name), QString::fromStdString(job.instrument));
    const QString preset =
        job.tolerancePreset == survey::TolerancePreset::Custom
            ? JobViewText::tr("custom limits")
            : JobViewText::tr("%1 class")
                  .arg(QString::fromStdString(std::string(survey::tolerancePresetName(job.tolerancePreset))));
    v.settings = JobViewText::tr("procedure %1 · tolerances %2 · unit %3")
                     .arg(QString::fromStdString(survey::procedureText(job.procedure)), preset,
                          u == survey::ProjectUnit::Dms ? JobViewText::tr("DMS") : unitSymbol(survey::angleUnitOf(u)));
    v.nextStep = nextStepText(reduction.next);
    v.complete = reduction.next.complete;
    for (const survey::Station& s : job.stations) v.stations << stationText(s);
    for (const survey::Line& l : job.lines) {
        JobLineRow row{
            QString::fromStdString(l.name), {}, QString::fromStdString(l.station), QString::fromStdString(l.target)};
        row.role = l.knownEdge && l.gridAzimuth_rad
                       ? JobViewText::tr("known edge α₀ = %1 ± %2")
                             .arg(azimuth(*l.gridAzimuth_rad, u), small(l.gridAzimuthSigma_rad, u))
                       : JobViewText::tr("to orient");
        v.lines << row;
    }
    for (std::size_t i = 0; i < job.runs.size() && i < reduction.runs.size(); ++i)
        v.runs << runRow(job, job.runs[i], reduction.runs[i]);

    const survey::InstrumentConstant& c = reduction.constant;
    v.constant.before = estimateText(c.before, u);
    v.constant.after = estimateText(c.after, u);
    v.constant.drift = c.driftAvailable ? withSigma(c.drift_rad, c.driftSigma_rad, u) : kNone;
    v.constant.applied = c.applied.available ? withSigma(c.applied.value_rad, c.applied.sigma_rad, u) : kNone;

    for (const survey::ToleranceCheck& check : reduction.checks)
        v.checks << JobCheckLight{checkTitle(check.kind), checkSubject(job, check), small(check.figure_rad, u),
                                  small(check.limit_rad, u), check.pass};

    v.final.line = QString::fromStdString(currentOrientedLine(job, reduction));
    v.final.azimuth = kNone;
    for (const survey::LineOrientation& o : reduction.orientations) {
        if (QString::fromStdString(o.line) != v.final.line || !o.available) continue;
        v.final.available = true;
        v.final.azimuth = azimuth(o.grid_rad, u);
        v.final.sigma = JobViewText::tr("± %1").arg(small(o.sigma_rad, u));
        v.final.back = JobViewText::tr("back azimuth %1").arg(azimuth(o.back_rad, u));
    }
    for (const std::string& n : reduction.notes) v.notes << QString::fromStdString(n);
    return v;
}

}  // namespace nf::op
