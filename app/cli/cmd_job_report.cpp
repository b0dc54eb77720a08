// northfinder-cli job report: the deliverables of a job: the orientation report as PDF (in
// --language, default the settings' UI language), CSV and JSON (survey/report_data) and the
// oriented lines as GNU Gama XML observations (survey/gama_xml).
#include <QCommandLineParser>

#include "app/report/orientation_report.h"
#include "app/report/report.h"
#include "app/settings/app_settings.h"
#include "app/settings/translation_loader.h"
#include "cli_common.h"
#include "cmd_job_common.h"
#include "commands.h"

namespace nf::cli {

int runJobReport(const QStringList& args) {
    QCommandLineParser p;
    if (!parseJobCommand(p, "report", args, "Write the deliverables of an orientation job.",
                         {{"pdf", "Write the orientation report as PDF.", "file"},
                          {"csv", "Write the report as CSV (one row per line and per run).", "file"},
                          {"json", "Write the report as JSON.", "file"},
                          {"gama", "Write the oriented lines as GNU Gama XML azimuth observations.", "file"},
                          {"gama-angles", "Angles of --gama: gon (default) or dms.", "unit"},
                          {"language", "Language of the PDF: en or zh_CN (default: the settings').", "code"}}))
        return 0;
    if (!p.isSet("pdf") && !p.isSet("csv") && !p.isSet("json") && !p.isSet("gama"))
        throw UsageError{"give at least one of --pdf, --csv, --json, --gama"};
    survey::GamaAngles angles = survey::GamaAngles::Gon;
    if (p.isSet("gama-angles")) {
        const QString a = p.value("gama-angles").trimmed().toLower();
        if (a == "dms") angles = survey::GamaAngles::Dms;
        else if (a != "gon")
            throw UsageError{QStringLiteral("--gama-angles: \"%1\" is not gon or dms").arg(a.left(40))};
    }
    if (p.isSet("language") && !p.isSet("pdf")) throw UsageError{"--language applies to --pdf"};
    if (p.isSet("pdf")) {
        const QString code = p.isSet("language") ? p.value("language") : op::AppSettings().language();
        QString why;
        if (!op::applyLanguage(code, &why)) throw UsageError{QStringLiteral("--language: %1").arg(why)};
    }
    JobContext ctx(p);
    ctx.openJob(p);
    survey::JobReduction red;
    if (QString e = ctx.job().reduction(red); !e.isEmpty()) return failure("job report", e);
    const survey::Job& job = ctx.job().job();
    QStringList errors;
    const auto put = [&](const QString& option, const QString& error) {
        if (!error.isEmpty()) errors << QStringLiteral("--%1: %2").arg(option, error);
    };
    using report::OrientationFormat;
    const std::pair<const char*, OrientationFormat> outputs[] = {{"pdf", OrientationFormat::Pdf},
                                                                 {"csv", OrientationFormat::Csv},
                                                                 {"json", OrientationFormat::Json},
                                                                 {"gama", OrientationFormat::GamaXml}};
    for (const auto& [option, format] : outputs)
        if (p.isSet(option))
            put(option, report::writeOrientationDeliverable(format, p.value(option), job, red, angles));
    if (!errors.isEmpty()) return failure("job report", errors.join("; "));
    return 0;
}

}  // namespace nf::cli
