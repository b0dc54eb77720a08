// Storing a finished find (simulated or live) in the archive, and turning archive records
// back into what the reports need.
#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <optional>
#include <span>

#include "app/archive/archive.h"
#include "app/archive/result_from_find.h"
#include "app/report/report.h"
#include "core/estimator.h"

namespace nf::cli {

struct StoredRun {
    archive::SessionRecord session;  ///< operator fields, plan, instrument, calibration
    archive::SessionState state = archive::SessionState::Done;
    QString reason;
    FindResult result;
    bool compensated = false;
    std::optional<FindResult> uncompensated;
    qint64 droppedSamples = 0;
    double rateStability = 0.0;
};

/// The archive at --archive DB (or the default location), opened, with interrupted
/// sessions recovered. Throws UsageError when it is refused.
void openArchive(archive::Archive& a, const QString& path);
/// The same for commands that only read (list, show, export): opened read only, never
/// created (a mistyped path says that the file does not exist), nothing recovered.
void openArchiveForReading(archive::Archive& a, const QString& path);

/// Store session, samples and result; "" or an error. Sets *id once the session exists
/// (also when a later step fails, so that the caller can name the failure in it).
[[nodiscard]] QString storeRun(archive::Archive& a, const StoredRun& run, std::span<const Sample> samples, qint64* id);

/// The archive problems of a live command (find, calibrate), each reported once on stderr as
/// "northfinder-cli COMMAND: archive: WHY": a full disk refuses every block of samples after the
/// first. Any problem fails the command, since the archive did not keep the run whole.
class ArchiveProblems {
public:
    explicit ArchiveProblems(QString command) : command_(std::move(command)) {}
    /// "" (no problem) is ignored.
    void report(const QString& error);
    bool any() const { return !seen_.isEmpty(); }

private:
    QString command_;
    QStringList seen_;
};

using archive::meanTilt;
using archive::toResult;

/// The session record of a find from its options (site, plan, instrument, calibration).
archive::SessionRecord sessionRecordFor(const QCommandLineParser& p, const Site& site, const Instrument& instrument,
                                        double duration, bool reversal, int direction, const EstimatorOptions& options);

}  // namespace nf::cli
