#include "app/report/orientation_report.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QTextDocument>

#include <cmath>

#include "app/report/pdf_document.h"
#include "app/report/report.h"
#include "core/units.h"
#include "survey/procedure.h"
#include "survey/report_data.h"
#include "survey/project_units.h"
#include "survey/tolerances.h"

namespace nf::report {
namespace {

// The texts, in the translation context "nf::report::OrientationPdf": the PDF comes out in the
// language of the installed translator (the UI language).
struct OrientationPdf {
    Q_DECLARE_TR_FUNCTIONS(nf::report::OrientationPdf)
};

QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }
QString dash() { return QStringLiteral("–"); }

QString azimuth(double rad, survey::ProjectUnit u) {
    return std::isfinite(rad) ? esc(survey::formatProjectAngle(rad, u)) : dash();
}
QString arcsec(double rad, int decimals = 1) {
    return std::isfinite(rad) ? QString::number(units::radToArcsec(rad), 'f', decimals) + QStringLiteral("″") : dash();
}
QString signedArcsec(double rad) {
    return std::isfinite(rad) ? (rad >= 0 ? QStringLiteral("+") : QString()) + arcsec(rad) : dash();
}
QString degrees(double rad, int decimals) {
    return std::isfinite(rad) ? QString::number(units::radToDeg(rad), 'f', decimals) + QStringLiteral("°") : dash();
}

// "2026-12-17T10:00:00.000Z" → "2026-12-17 10:00:00": the runs table has no room for more.
QString timeText(const std::string& iso) {
    const QDateTime t = QDateTime::fromString(QString::fromStdString(iso), Qt::ISODateWithMs);
    return t.isValid() ? t.toUTC().toString("yyyy-MM-dd HH:mm:ss") : esc(iso);
}

QString groupText(survey::RunGroup g) {
    switch (g) {
    case survey::RunGroup::Before: return OrientationPdf::tr("before");
    case survey::RunGroup::Middle: return OrientationPdf::tr("middle");
    case survey::RunGroup::After: return OrientationPdf::tr("after");
    }
    return {};
}

QString checkText(survey::CheckKind k) {
    switch (k) {
    case survey::CheckKind::RunSpread: return OrientationPdf::tr("Run-to-run spread on one edge");
    case survey::CheckKind::OrientationMeanError: return OrientationPdf::tr("Mean error of an orientation");
    case survey::CheckKind::ConstantDrift: return OrientationPdf::tr("Constant drift before/after");
    case survey::CheckKind::IndependentOrientations: return OrientationPdf::tr("Two independent orientations");
    }
    return {};
}

QString unitText(survey::ProjectUnit u) {
    switch (u) {
    case survey::ProjectUnit::Dms: return OrientationPdf::tr("degrees, minutes, seconds");
    case survey::ProjectUnit::Degrees: return OrientationPdf::tr("decimal degrees");
    case survey::ProjectUnit::Gon: return OrientationPdf::tr("gon (400 per circle)");
    case survey::ProjectUnit::Mil6400: return OrientationPdf::tr("mil (NATO, 6400 per circle)");
    case survey::ProjectUnit::Mil6000: return OrientationPdf::tr("mil (6000 per circle)");
    }
    return {};
}

QString presetText(const survey::Job& job) {
    switch (job.tolerancePreset) {
    case survey::TolerancePreset::Class15: return OrientationPdf::tr("15″ class");
    case survey::TolerancePreset::Class25: return OrientationPdf::tr("25″ class");
    case survey::TolerancePreset::Custom: return OrientationPdf::tr("the project's own limits");
    }
    return {};
}

QString row(const QString& key, const QString& value) {
    return QStringLiteral("<tr><td class='k'>%1</td><td>%2</td></tr>").arg(key.toHtmlEscaped(), value);
}

QString header(const QStringList& cells) {
    QString h = QStringLiteral("<table border='1' cellpadding='3' cellspacing='0' width='100%'><tr>");
    for (const QString& c : cells) h += QStringLiteral("<th>%1</th>").arg(c.toHtmlEscaped());
    return h + QStringLiteral("</tr>");
}

QString cells(const QStringList& values) {
    QString r = QStringLiteral("<tr>");
    for (const QString& v : values) r += QStringLiteral("<td>%1</td>").arg(v);
    return r + QStringLiteral("</tr>");
}

QString stationsSection(const survey::Job& job) {
    QString h = QStringLiteral("<h2>%1</h2>").arg(OrientationPdf::tr("Stations"));
    h += header({OrientationPdf::tr("Station"), OrientationPdf::tr("Latitude"), OrientationPdf::tr("Longitude"),
                 OrientationPdf::tr("Height"), OrientationPdf::tr("Easting"), OrientationPdf::tr("Northing"),
                 OrientationPdf::tr("Grid"), OrientationPdf::tr("Convergence γ"), OrientationPdf::tr("Laplace L")});
    for (const survey::Station& s : job.stations) {
        const auto& g = s.geodetic;
        h += cells({esc(s.name), g ? degrees(g->latitude_rad, 8) : dash(), g ? degrees(g->longitude_rad, 8) : dash(),
                    g ? QString::number(g->height_m, 'f', 3) + QStringLiteral(" m") : dash(),
                    s.grid ? QString::number(s.grid->easting_m, 'f', 3) : dash(),
                    s.grid ? QString::number(s.grid->northing_m, 'f', 3) : dash(), s.grid ? esc(s.grid->crs) : dash(),
                    s.convergence_rad ? azimuth(*s.convergence_rad, job.units) + QStringLiteral(" (") +
                                            signedArcsec(*s.convergence_rad) + QStringLiteral(")")
                                      : OrientationPdf::tr("not given"),
                    signedArcsec(s.laplace_rad)});
    }
    return h + QStringLiteral("</table>");
}

QString runsSection(const survey::Job& job, const survey::JobReduction& red) {
    QString h = QStringLiteral("<h2>%1</h2>").arg(OrientationPdf::tr("Runs"));
    h += header({OrientationPdf::tr("Run"), OrientationPdf::tr("Line"), OrientationPdf::tr("Group"),
                 OrientationPdf::tr("Started (UTC)"), OrientationPdf::tr("Duration"), OrientationPdf::tr("T"),
                 OrientationPdf::tr("σ_T"), OrientationPdf::tr("QA"), OrientationPdf::tr("β"),
                 OrientationPdf::tr("Δ_i"), OrientationPdf::tr("A_t"), OrientationPdf::tr("α_t"),
                 OrientationPdf::tr("σ"), OrientationPdf::tr("Decision"), OrientationPdf::tr("Flags")});
    for (std::size_t i = 0; i < job.runs.size(); ++i) {
        const survey::Run& r = job.runs[i];
        const survey::RunReduction& rr = red.runs[i];
        QStringList flags;
        for (survey::CheckKind k : rr.failedChecks) flags << checkText(k).toHtmlEscaped();
        const QString decision =
            (r.rejected ? OrientationPdf::tr("rejected") : OrientationPdf::tr("accepted")) +
            (r.reason.empty() ? QString() : QStringLiteral(": ") + QString::fromStdString(r.reason));
        h += cells({QString::number(r.id), esc(r.line), groupText(r.group), timeText(r.startedUtc),
                    QString::number(r.duration_s, 'f', 0) + QStringLiteral(" s"),
                    r.measured.valid ? azimuth(r.measured.azimuth_rad, job.units) : dash(),
                    r.measured.valid ? arcsec(r.measured.sigma_rad) : dash(),
                    r.measured.valid ? OrientationPdf::tr("pass") : esc(r.measured.problem),
                    azimuth(r.beta_rad, job.units), signedArcsec(rr.constant_rad),
                    azimuth(rr.targetTrue_rad, job.units), azimuth(rr.grid_rad, job.units), arcsec(rr.gridSigma_rad),
                    decision.toHtmlEscaped(), flags.isEmpty() ? dash() : flags.join(QStringLiteral("; "))});
    }
    return h + QStringLiteral("</table>");
}

QString constantSection(const survey::Job& job, const survey::JobReduction& red) {
    QString h = QStringLiteral("<h2>%1</h2><table>").arg(OrientationPdf::tr("Known edge and instrument constant"));
    for (const survey::Line& l : job.lines) {
        if (!l.knownEdge) continue;
        const survey::Station* s = survey::findStation(job, l.station);
        h += row(OrientationPdf::tr("Known edge"), esc(l.name) + QStringLiteral(" (") + esc(l.station) +
                                                       QStringLiteral(" → ") + esc(l.target) + QStringLiteral(")"));
        h += row(OrientationPdf::tr("Grid azimuth α₀"),
                 azimuth(*l.gridAzimuth_rad, job.units) + QStringLiteral(" ± ") + arcsec(l.gridAzimuthSigma_rad));
        h += row(OrientationPdf::tr("Convergence γ₀"),
                 s && s->convergence_rad ? azimuth(*s->convergence_rad, job.units) : OrientationPdf::tr("not given"));
    }
    const survey::InstrumentConstant& c = red.constant;
    const auto estimate = [](const survey::ConstantEstimate& e) {
        return signedArcsec(e.value_rad) + QStringLiteral(" ± ") + arcsec(e.sigma_rad, 2);
    };
    h += row(OrientationPdf::tr("Δ before"), estimate(c.before));
    h += row(OrientationPdf::tr("Δ after"), estimate(c.after));
    h += row(OrientationPdf::tr("Difference after − before"),
             signedArcsec(c.drift_rad) + QStringLiteral(" ± ") + arcsec(c.driftSigma_rad, 2));
    h += row(OrientationPdf::tr("Mean Δ applied"), QStringLiteral("<b>%1</b>").arg(estimate(c.applied)));
    return h + QStringLiteral("</table>");
}

QString orientationsSection(const survey::Job& job, const survey::JobReduction& red) {
    QString h = QStringLiteral("<h2>%1</h2>").arg(OrientationPdf::tr("Oriented lines"));
    h += header({OrientationPdf::tr("Line"), OrientationPdf::tr("Runs"), OrientationPdf::tr("T (mean)"),
                 OrientationPdf::tr("β (mean)"), OrientationPdf::tr("A_t"), OrientationPdf::tr("γ"),
                 OrientationPdf::tr("Grid azimuth α_t"), OrientationPdf::tr("σ"), OrientationPdf::tr("Back azimuth")});
    for (const survey::LineOrientation& o : red.orientations)
        h += cells({esc(o.line), QString::number(o.runs), azimuth(o.measured_rad, job.units),
                    azimuth(o.beta_rad, job.units), azimuth(o.targetTrue_rad, job.units),
                    azimuth(o.convergence_rad, job.units),
                    o.available ? QStringLiteral("<b>%1</b>").arg(azimuth(o.grid_rad, job.units))
                                : OrientationPdf::tr("not available"),
                    arcsec(o.sigma_rad, 2), azimuth(o.back_rad, job.units)});
    return h + QStringLiteral("</table>");
}

QString checksSection(const survey::JobReduction& red) {
    QString h = QStringLiteral("<h2>%1</h2>").arg(OrientationPdf::tr("Tolerance checks"));
    h += header({OrientationPdf::tr("Check"), OrientationPdf::tr("Subject"), OrientationPdf::tr("Figure"),
                 OrientationPdf::tr("Limit"), OrientationPdf::tr("Result")});
    for (const survey::ToleranceCheck& t : red.checks)
        h += cells({checkText(t.kind).toHtmlEscaped(), esc(t.subject), arcsec(t.figure_rad), arcsec(t.limit_rad),
                    t.pass ? OrientationPdf::tr("pass") : QStringLiteral("<b>%1</b>").arg(OrientationPdf::tr("FAIL"))});
    h += QStringLiteral("</table>");
    if (!red.notes.empty()) {
        h += QStringLiteral("<p>%1</p><ul>").arg(OrientationPdf::tr("Not available:"));
        for (const std::string& n : red.notes) h += QStringLiteral("<li>%1</li>").arg(esc(n));
        h += QStringLiteral("</ul>");
    }
    return h;
}

}  // namespace

QString orientationReportHtml(const survey::Job& job, const survey::JobReduction& red) {
    QString h = QStringLiteral("<h1>%1</h1><table>").arg(OrientationPdf::tr("Gyro orientation results"));
    h += row(OrientationPdf::tr("Job"), esc(job.name));
    h += row(OrientationPdf::tr("Instrument"), esc(job.instrument));
    h += row(OrientationPdf::tr("Procedure"), esc(survey::procedureText(job.procedure)));
    h += row(OrientationPdf::tr("Tolerances"), presetText(job).toHtmlEscaped());
    h += row(OrientationPdf::tr("Units"), unitText(job.units).toHtmlEscaped());
    h += row(OrientationPdf::tr("Generated"), QDateTime::currentDateTimeUtc().toString("yyyy-MM-dd HH:mm 'UTC'"));
    h += QStringLiteral("</table>");
    h += stationsSection(job) + runsSection(job, red) + constantSection(job, red) + orientationsSection(job, red) +
         checksSection(red);
    h += QStringLiteral("<p>%1</p>")
             .arg(OrientationPdf::tr(
                      "α_t = T + Δ + β − γ (+ L + δ); back azimuth = α_t ± 180°. Δ = (α₀ + γ₀) − T₀ − β₀.")
                      .toHtmlEscaped());
    return h;
}

QString writeOrientationPdf(const QString& path, const survey::Job& job, const survey::JobReduction& red) {
    QTextDocument doc;
    setReportFonts(doc);
    doc.setDefaultStyleSheet(
        "td.k { color: #444; padding-right: 12px; } h1 { font-size: 18pt; } h2 { font-size: 13pt; } "
        "th, td { font-size: 7pt; }");
    doc.setHtml(orientationReportHtml(job, red));
    // Landscape: the runs table has fifteen columns.
    return printPdf(doc, OrientationPdf::tr("Gyro orientation results"), path, QPageLayout::Landscape);
}

QString writeOrientationDeliverable(OrientationFormat format, const QString& path, const survey::Job& job,
                                    const survey::JobReduction& red, survey::GamaAngles gamaAngles) {
    std::string text;
    switch (format) {
    case OrientationFormat::Pdf: return writeOrientationPdf(path, job, red);
    case OrientationFormat::Csv: text = survey::reportCsv(job, red); break;
    case OrientationFormat::Json: text = survey::reportJson(job, red); break;
    case OrientationFormat::GamaXml: text = survey::gamaLocalXml(job, red, gamaAngles); break;
    }
    return writeFile(path, QByteArray::fromStdString(text));
}

}  // namespace nf::report
