// northfinder-cli archive push --to URI [--archive DB] | pull --from URI --instrument ID [--archive DB]:
// copying sessions (with their results and raw chunks) and jobs between the laptop's archive and
// the office archive (app/archive/archive_sync.h). Progress lines on stderr, the totals on stdout.
#include <QCommandLineParser>

#include <cstdio>

#include "archive_store.h"
#include "cli_common.h"
#include "commands.h"
#include "app/archive/archive_sync.h"
#include "app/archive/office_uri.h"

namespace nf::cli {
namespace {

QString officeUri(const QCommandLineParser& p, const char* option) {
    const QString uri = p.value(option);
    if (uri.isEmpty()) throw UsageError{QStringLiteral("give --%1 postgresql://user@host/database").arg(option)};
    archive::OfficeConnection ignored;
    if (QString e = archive::parseOfficeUri(uri, ignored); !e.isEmpty())
        throw UsageError{QStringLiteral("--%1: %2").arg(option, e)};
    return uri;
}

void printTotals(const char* verb, const archive::SyncCounts& c) {
    std::printf(
        "%s: %d sessions (%lld samples), %d results, %d jobs sent; %d sessions were there already, %d still "
        "Running not sent\n",
        verb, c.sessions, static_cast<long long>(c.samples), c.results, c.jobs, c.alreadyThere, c.stillRunning);
}

}  // namespace

int runArchiveSync(const QString& verb, const QStringList& args) {
    const bool push = verb == QLatin1String("push");
    QCommandLineParser p;
    p.addOption(QCommandLineOption("archive", "The local archive file (default: the platform's data location).", "db"));
    if (push) {
        p.addOption(QCommandLineOption("to", "The office archive: postgresql://user@host[:port]/database.", "uri"));
    } else {
        p.addOption(QCommandLineOption("from", "The office archive: postgresql://user@host[:port]/database.", "uri"));
        p.addOption(QCommandLineOption(
            "instrument", "Only the sessions whose board identity contains this text, and their jobs.", "id"));
    }
    if (!parseOrHelp(p, "archive " + verb, args,
                     push ? "Send the sessions, results and jobs the office archive lacks (the password: ~/.pgpass)."
                          : "Bring one instrument's sessions, results and jobs from the office archive."))
        return 0;
    if (!p.positionalArguments().isEmpty())
        throw UsageError{QStringLiteral("archive %1 takes no arguments, only options").arg(verb)};
    const QString uri = officeUri(p, push ? "to" : "from");
    archive::SyncFilter filter;
    if (!push) {
        filter.instrument = p.value("instrument").trimmed();
        if (filter.instrument.isEmpty()) throw UsageError{"give --instrument ID (a board identity or part of one)"};
    }
    const auto progress = [](const QString& line) {
        std::fprintf(stderr, "%s\n", line.toUtf8().constData());
        std::fflush(stderr);
    };
    // The office first: an unreachable server or a refused password leaves the local archive
    // as it was (a pull would otherwise create the local file). The local archive is only read
    // by a push.
    archive::Archive office, local;
    archive::OpenOptions officeOptions;
    officeOptions.readOnly = !push;
    if (QString e = office.open(uri, officeOptions); !e.isEmpty()) return failure("archive " + verb, e);
    if (push) openArchiveForReading(local, p.value("archive"));
    else openArchive(local, p.value("archive"));
    archive::SyncCounts counts;
    archive::ArchiveSync sync(push ? local : office, push ? office : local);
    const QString e = sync.run(filter, counts, progress);
    printTotals(push ? "pushed" : "pulled", counts);
    if (!e.isEmpty()) return failure("archive " + verb, e);
    return 0;
}

}  // namespace nf::cli
