#include "archive_store.h"

#include "cli_common.h"

#include <cstdio>
#include <utility>

namespace nf::cli {

void openArchive(archive::Archive& a, const QString& path) {
    const QString p = path.isEmpty() ? archive::Archive::defaultPath() : path;
    if (QString e = a.open(p); !e.isEmpty()) throw UsageError{QStringLiteral("--archive: %1").arg(e)};
    a.recoverInterrupted();
}

void openArchiveForReading(archive::Archive& a, const QString& path) {
    archive::OpenOptions options;
    options.readOnly = true;
    const QString p = path.isEmpty() ? archive::Archive::defaultPath() : path;
    if (QString e = a.open(p, options); !e.isEmpty()) throw UsageError{QStringLiteral("--archive: %1").arg(e)};
}

QString storeRun(archive::Archive& a, const StoredRun& run, std::span<const Sample> samples, qint64* id) {
    const qint64 sid = a.createSession(run.session);
    if (sid <= 0) return a.lastError();
    if (id) *id = sid;  // known to the caller even when a later step fails
    for (std::size_t at = 0; at < samples.size(); at += 65536) {
        const std::size_t n = std::min<std::size_t>(65536, samples.size() - at);
        if (QString e = a.appendSamples(sid, samples.subspan(at, n)); !e.isEmpty()) return e;
    }
    if (QString e = a.flush(); !e.isEmpty()) return e;
    if (run.result.valid) {
        archive::ResultRecord r = toResult(run.result, run.compensated, run.uncompensated, run.droppedSamples,
                                           run.rateStability, QStringLiteral("live"), QStringLiteral("{}"));
        r.tilt_rad = meanTilt(samples);
        if (a.addResult(sid, r) <= 0) return a.lastError();
    }
    return a.finishSession(sid, run.state, run.reason);
}

void ArchiveProblems::report(const QString& error) {
    if (error.isEmpty() || seen_.contains(error)) return;
    seen_ << error;
    std::fprintf(stderr, "northfinder-cli %s: archive: %s\n", command_.toUtf8().constData(),
                 error.toUtf8().constData());
}

}  // namespace nf::cli
