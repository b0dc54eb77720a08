// northfinder-cli archive list | show ID | reprocess ID [options] | export ID --pdf|--csv|--json FILE
#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstdio>

#include "archive_store.h"
#include "cli_common.h"
#include "commands.h"
#include "core/calibration_file.h"
#include "core/epoch_builder.h"
#include "core/estimator.h"
#include "core/residuals.h"
#include "core/units.h"

namespace nf::cli {
namespace {

using units::AngleUnit;

qint64 sessionId(const QString& text) {
    bool ok = false;
    const qint64 id = text.toLongLong(&ok);
    if (!ok || id <= 0) throw UsageError{QStringLiteral("'%1' is not a session id").arg(text)};
    return id;
}

report::ReportSession load(archive::Archive& a, qint64 id) {
    const auto s = a.session(id);
    if (!s) throw UsageError{a.lastError()};
    report::ReportSession r;
    r.session = *s;
    r.results = a.results(id);
    return r;
}

int list(archive::Archive& a) {
    for (const archive::SessionSummary& s : a.listSessions()) {
        std::printf("%lld  %s  %-20s  %-11s  %s\n", static_cast<long long>(s.id),
                    s.createdUtc.toString("yyyy-MM-dd HH:mm").toUtf8().constData(), s.siteName.toUtf8().constData(),
                    archive::stateName(s.state).toUtf8().constData(),
                    s.azimuth_rad ? (units::formatAngle(*s.azimuth_rad, AngleUnit::Degrees, 5) + " ± " +
                                     units::formatAngle(s.sigma_rad.value_or(0), AngleUnit::Arcsec, 1))
                                        .c_str()
                                  : "-");
    }
    return 0;
}

int show(archive::Archive& a, qint64 id) {
    std::fputs(report::sessionJson(load(a, id)).constData(), stdout);
    return 0;
}

// Another look at stored raw data: other compensation, whole turns, latitude. Stored as a new
// result; nothing is overwritten.
int reprocess(archive::Archive& a, qint64 id, const QCommandLineParser& p) {
    report::ReportSession rs = load(a, id);
    std::vector<Sample> samples;
    if (QString e = a.readSamples(id, samples); !e.isEmpty()) return failure("archive", e);
    Site site;
    site.name = rs.session.siteName.toStdString();
    site.latitude_rad = rs.session.latitude_rad;
    if (p.isSet("latitude")) site.latitude_rad = readAngle(p, "latitude");
    if (std::string e = validate(site); !e.empty()) throw UsageError{QString::fromStdString(e)};
    EstimatorOptions o;
    o.wholeTurns = p.isSet("whole-turns");
    o.biasTerm = !p.isSet("no-bias-term");
    o.fallbackArw_rad_sqrt_s = rs.session.instrument.arw_rad_sqrt_s;
    QJsonObject opts;
    opts["whole_turns"] = o.wholeTurns;
    opts["bias_term"] = o.biasTerm;
    opts["latitude_deg"] = units::radToDeg(site.latitude_rad);
    if (p.isSet("calibration")) {
        Calibration cal;
        if (std::string e = readCalibrationFile(p.value("calibration").toStdString(), cal); !e.empty())
            throw UsageError{QStringLiteral("--calibration: %1").arg(QString::fromStdString(e))};
        o.compensation = cal.series;
        opts["calibration"] = p.value("calibration");
    } else if (!p.isSet("no-compensation") && rs.session.plan.compensation && !rs.session.calibration.json.isEmpty()) {
        Calibration cal;
        if (std::string e = parseCalibration(rs.session.calibration.json.toStdString(), cal); e.empty()) o.compensation = cal.series;
        opts["calibration"] = rs.session.calibration.name;
    }
    EpochBuilder builder(rs.session.instrument.counts_per_turn);
    const std::vector<Epoch> epochs = builder.convert(samples);
    const PipelineRun run = runFinder(epochs, site, rs.session.instrument, o);
    if (!run.result.valid) return failure("archive", QStringLiteral("no azimuth: %1").arg(QString::fromStdString(run.result.problem)));
    const bool compensated = !o.compensation.empty();
    archive::ResultRecord record = toResult(run.result, compensated, run.uncompensated,
                                            static_cast<qint64>(builder.stats().dropped), 0.0, QStringLiteral("reprocess"),
                                            QString::fromUtf8(QJsonDocument(opts).toJson(QJsonDocument::Compact)));
    record.tilt_rad = meanTilt(samples);
    const qint64 rid = a.addResult(id, record);
    if (rid <= 0) return failure("archive", a.lastError());
    std::printf("session %lld, result %lld: %s ± %s%s\n", static_cast<long long>(id), static_cast<long long>(rid),
                units::formatAngle(run.result.azimuth_rad, AngleUnit::Degrees, 6).c_str(),
                units::formatAngle(run.result.sigma_rad, AngleUnit::Arcsec, 1).c_str(),
                compensated ? " (compensated)" : "");
    return 0;
}

// The convergence of the azimuth and the residuals, recomputed from the raw data with the
// options of the session's latest result, for the report's plots.
void addPlots(archive::Archive& a, report::ReportSession& rs) {
    if (rs.results.isEmpty()) return;
    std::vector<Sample> samples;
    if (!a.readSamples(rs.session.id, samples).isEmpty() || samples.size() < 2) return;
    Site site;
    site.latitude_rad = rs.session.latitude_rad;
    const QJsonObject opts = QJsonDocument::fromJson(rs.results.last().optionsJson.toUtf8()).object();
    if (opts.contains("latitude_deg")) site.latitude_rad = units::degToRad(opts["latitude_deg"].toDouble());
    EstimatorOptions o;
    o.wholeTurns = opts["whole_turns"].toBool(false);
    o.biasTerm = opts["bias_term"].toBool(true);
    o.fallbackArw_rad_sqrt_s = rs.session.instrument.arw_rad_sqrt_s;
    if (rs.results.last().compensated && !rs.session.calibration.json.isEmpty()) {
        Calibration cal;
        if (parseCalibration(rs.session.calibration.json.toStdString(), cal).empty()) o.compensation = cal.series;
    }
    EpochBuilder builder(rs.session.instrument.counts_per_turn);
    const std::vector<Epoch> epochs = builder.convert(samples);
    Estimator est(site, rs.session.instrument, o);
    const double t0 = epochs.front().time_s;
    const double step = std::max(1.0, (epochs.back().time_s - t0) / 200.0);  // about 200 points
    double next = t0 + step;
    std::size_t from = 0;
    for (std::size_t i = 0; i < epochs.size(); ++i) {
        if (epochs[i].time_s < next && i + 1 < epochs.size()) continue;
        est.add(std::span<const Epoch>(epochs.data() + from, i + 1 - from));
        from = i + 1;
        next += step;
        const FindResult r = est.result();
        if (r.valid) rs.convergence.push_back({epochs[i].time_s - t0, r.azimuth_rad, r.sigma_rad});
    }
    const FindResult final = est.result();
    if (!final.valid) return;
    ResidualSeries series(site, rs.session.instrument, o, final, t0,
                          std::max(1, static_cast<int>(std::lround(rs.session.instrument.sample_rate_hz))));
    series.add(epochs);
    for (const ResidualPoint& pt : series.points()) rs.residuals.push_back({pt.time_s - t0, pt.residual_rad_s});
}

int exportSession(archive::Archive& a, const QList<qint64>& ids, const QCommandLineParser& p) {
    QList<report::ReportSession> sessions;
    for (qint64 id : ids) sessions << load(a, id);
    if (p.isSet("pdf"))
        for (report::ReportSession& rs : sessions) addPlots(a, rs);
    int written = 0;
    auto check = [&](const QString& e) {
        if (!e.isEmpty()) throw UsageError{e};
        ++written;
    };
    if (p.isSet("json")) {
        if (ids.size() != 1) throw UsageError{"--json exports one session"};
        check(report::writeFile(p.value("json"), report::sessionJson(sessions.first())));
    }
    if (p.isSet("csv")) check(report::writeFile(p.value("csv"), report::sessionsCsv(sessions)));
    if (p.isSet("samples-csv")) {
        if (ids.size() != 1) throw UsageError{"--samples-csv exports one session"};
        std::vector<Sample> samples;
        if (QString e = a.readSamples(ids.first(), samples); !e.isEmpty()) return failure("archive", e);
        check(report::writeFile(p.value("samples-csv"), report::samplesCsv(samples)));
    }
    if (p.isSet("nfr")) {
        if (ids.size() != 1) throw UsageError{"--nfr exports one session"};
        check(a.exportRecording(ids.first(), p.value("nfr")));
    }
    if (p.isSet("pdf")) check(report::writePdf(p.value("pdf"), sessions));
    if (written == 0) throw UsageError{"give --pdf, --csv, --json, --samples-csv or --nfr FILE"};
    return 0;
}

}  // namespace

int runArchive(const QStringList& args) {
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h") {
        std::fputs("Usage: northfinder-cli archive list|show ID|reprocess ID|export ID... [options]  (--help of each)\n",
                   args.isEmpty() ? stderr : stdout);
        return args.isEmpty() ? 2 : 0;
    }
    QStringList rest = args;
    const QString verb = rest.takeFirst();
    QCommandLineParser p;
    p.addOption(QCommandLineOption("archive", "The archive file (default: the platform's data location).", "db"));
    if (verb == "reprocess") {
        p.addOption(QCommandLineOption("calibration", "Compensate with this calibration file.", "file"));
        p.addOption(QCommandLineOption("no-compensation", "Do not compensate (even if the session was)."));
        p.addOption(QCommandLineOption("whole-turns", "Whole turns only."));
        p.addOption(QCommandLineOption("no-bias-term", "Leave out the constant column."));
        p.addOption(QCommandLineOption("latitude", "Another latitude.", "deg"));
    } else if (verb == "export") {
        p.addOption(QCommandLineOption("pdf", "PDF report (several ids: with a repeatability table).", "file"));
        p.addOption(QCommandLineOption("csv", "CSV of the sessions.", "file"));
        p.addOption(QCommandLineOption("json", "JSON of one session.", "file"));
        p.addOption(QCommandLineOption("samples-csv", "CSV of the raw samples of one session.", "file"));
        p.addOption(QCommandLineOption("nfr", "The raw recording of one session (.nfr).", "file"));
    } else if (verb != "list" && verb != "show") {
        throw UsageError{QStringLiteral("unknown verb '%1' (list, show, reprocess, export)").arg(verb)};
    }
    if (!parseOrHelp(p, "archive " + verb, rest, "The session archive.")) return 0;
    archive::Archive a;
    openArchive(a, p.value("archive"));
    const QStringList pos = p.positionalArguments();
    if (verb == "list") return list(a);
    if (pos.isEmpty()) throw UsageError{QStringLiteral("archive %1 needs a session id").arg(verb)};
    if (verb == "show") return show(a, sessionId(pos.first()));
    if (verb == "reprocess") return reprocess(a, sessionId(pos.first()), p);
    QList<qint64> ids;
    for (const QString& s : pos) ids << sessionId(s);
    return exportSession(a, ids, p);
}

}  // namespace nf::cli
