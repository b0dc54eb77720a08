// Pieces the `job` subcommands share: the archive and the job named by --archive and --job,
// angles in the unit of --unit, and the job's summary as text or JSON.
#pragma once

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <initializer_list>
#include <memory>

#include "app/archive/archive.h"
#include "app/station/orientation_job.h"
#include "core/units.h"

namespace nf::cli {

/// --archive DB (default: the shared archive) and --job ID|NAME.
void addJobOptions(QCommandLineParser& p);

/// An option: name, help, value name ("" for a flag).
struct OptionSpec {
    const char* name;
    const char* help;
    const char* value;
};
void addOptionSpecs(QCommandLineParser& p, std::initializer_list<OptionSpec> options);
/// Parse `job VERB`'s arguments: --archive, --job and `options`, no positional argument;
/// false when --help was printed (the caller exits 0). Throws UsageError.
bool parseJobCommand(QCommandLineParser& p, const QString& verb, const QStringList& args, const QString& description,
                     std::initializer_list<OptionSpec> options);

/// The archive of --archive and, once open(), the job of --job in it.
class JobContext {
public:
    /// Opens the archive read-write (throws UsageError when it is refused).
    explicit JobContext(const QCommandLineParser& p);
    /// Opens the job named by --job (required); throws UsageError when there is none.
    void openJob(const QCommandLineParser& p);
    archive::Archive& archive() { return archive_; }
    runs::OrientationJob& job() { return *job_; }

private:
    archive::Archive archive_;
    std::unique_ptr<runs::OrientationJob> job_;
};

/// --unit (dms, deg, gon, mil, mil6000); without it, `fallback`.
units::AngleUnit readJobUnit(const QCommandLineParser& p, units::AngleUnit fallback);
/// An angle option in `unit` (DMS forms accepted for deg and dms); UsageError naming the option.
double readAngleIn(const QCommandLineParser& p, const QString& name, units::AngleUnit unit);
/// A small angle in arcseconds (σ, corrections): finite, |value| < 3600.
double readArcsec(const QCommandLineParser& p, const QString& name);

/// The job's reduction and next step as survey's report JSON (what `job show --json` prints).
QJsonObject jobReportJson(const runs::OrientationJob& job);
/// The job as text: stations, lines, runs, Δ, the orientations, the checks and the next step.
QString jobText(const runs::OrientationJob& job);

}  // namespace nf::cli
