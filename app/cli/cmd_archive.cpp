// northfinder-cli archive list | show ID | reprocess ID [options] | export ID --pdf|--csv|--json FILE
// (push and pull: cmd_archive_sync.cpp)
#include <QCommandLineParser>

#include <cmath>
#include <cstdio>

#include "archive_store.h"
#include "cli_common.h"
#include "commands.h"
#include "app/station/reprocess.h"
#include "core/calibration_file.h"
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

report::ReportSession load(archive::Archive& a, qint64 id, bool withPlots = false) {
    report::ReportSession r;
    // A session without plots still exports (the report then has no plots).
    if (QString e = op::loadReportSession(a, id, withPlots, r); !e.isEmpty()) throw UsageError{e};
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
    const auto session = a.session(id);
    if (!session) throw UsageError{a.lastError()};
    op::ReprocessOptions o;
    o.wholeTurns = p.isSet("whole-turns");
    o.biasTerm = !p.isSet("no-bias-term");
    o.driftTerm = p.isSet("drift-term");
    if (p.isSet("latitude")) {
        Site site;
        site.latitude_rad = readLatitude(p, "latitude");
        if (std::string e = validate(site); !e.empty()) throw UsageError{QString::fromStdString(e)};
        o.latitude_rad = site.latitude_rad;
    }
    if (p.isSet("calibration")) {
        Calibration cal;
        if (std::string e = readCalibrationFile(p.value("calibration").toStdString(), cal); !e.empty())
            throw UsageError{QStringLiteral("--calibration: %1").arg(QString::fromStdString(e))};
        o.compensation = cal.series;
        o.calibrationName = p.value("calibration");
    } else if (!p.isSet("no-compensation") && session->plan.compensation) {
        // As recorded: the calibration stored with the session.
        if (QString e = op::storedCalibration(*session, o.compensation); !e.isEmpty()) return failure("archive", e);
        o.calibrationName = session->calibration.name;
    }
    op::ReprocessOutcome out;
    if (QString e = op::reprocess(a, id, o, &out); !e.isEmpty()) return failure("archive", e);
    std::printf("session %lld, result %lld: %s ± %s%s\n", static_cast<long long>(id),
                static_cast<long long>(out.resultId),
                units::formatAngle(out.result.azimuth_rad, AngleUnit::Degrees, 6).c_str(),
                units::formatAngle(out.result.sigma_rad, AngleUnit::Arcsec, 1).c_str(),
                out.record.compensated ? " (compensated)" : "");
    return 0;
}

int exportSession(archive::Archive& a, const QList<qint64>& ids, const QCommandLineParser& p) {
    QList<report::ReportSession> sessions;
    for (qint64 id : ids) sessions << load(a, id, p.isSet("pdf"));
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
        std::fputs(
            "Usage: northfinder-cli archive list|show ID|reprocess ID|export ID...|push --to URI|pull --from URI "
            "--instrument ID [options]  (--help of each)\n",
            args.isEmpty() ? stderr : stdout);
        return args.isEmpty() ? 2 : 0;
    }
    QStringList rest = args;
    const QString verb = rest.takeFirst();
    if (verb == "push" || verb == "pull") return runArchiveSync(verb, rest);
    QCommandLineParser p;
    p.addOption(QCommandLineOption("archive", "The archive file (default: the platform's data location).", "db"));
    if (verb == "reprocess") {
        p.addOption(QCommandLineOption("calibration", "Compensate with this calibration file.", "file"));
        p.addOption(QCommandLineOption("no-compensation", "Do not compensate (even if the session was)."));
        p.addOption(QCommandLineOption("whole-turns", "Whole turns only."));
        p.addOption(QCommandLineOption("no-bias-term", "Leave out the constant column."));
        p.addOption(QCommandLineOption("drift-term", "Add a linear bias-drift column."));
        p.addOption(QCommandLineOption("latitude", "Another latitude.", "deg"));
    } else if (verb == "export") {
        p.addOption(QCommandLineOption("pdf", "PDF report (several ids: with a repeatability table).", "file"));
        p.addOption(QCommandLineOption("csv", "CSV of the sessions.", "file"));
        p.addOption(QCommandLineOption("json", "JSON of one session.", "file"));
        p.addOption(QCommandLineOption("samples-csv", "CSV of the raw samples of one session.", "file"));
        p.addOption(QCommandLineOption("nfr", "The raw recording of one session (.nfr).", "file"));
    } else if (verb != "list" && verb != "show") {
        throw UsageError{QStringLiteral("unknown verb '%1' (list, show, reprocess, export, push, pull)").arg(verb)};
    }
    if (!parseOrHelp(p, "archive " + verb, rest, "The session archive.")) return 0;
    // The ids first: a usage error must not depend on the archive.
    const QStringList pos = p.positionalArguments();
    QList<qint64> ids;
    if (verb != "list") {
        if (pos.isEmpty()) throw UsageError{QStringLiteral("archive %1 needs a session id").arg(verb)};
        for (const QString& s : pos) ids << sessionId(s);
    }
    archive::Archive a;
    // Only reprocess stores anything; the others read, and must work on a read-only archive.
    if (verb == "reprocess") openArchive(a, p.value("archive"));
    else openArchiveForReading(a, p.value("archive"));
    if (verb == "list") return list(a);
    if (verb == "show") return show(a, ids.first());
    if (verb == "reprocess") return reprocess(a, ids.first(), p);
    return exportSession(a, ids, p);
}

}  // namespace nf::cli
