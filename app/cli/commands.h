// The northfinder-cli subcommands. Each takes its arguments (after the subcommand name),
// returns the process exit code, and throws cli::UsageError for bad arguments.
#pragma once

#include <QCommandLineParser>
#include <QStringList>

namespace nf::cli {

int runSimulate(const QStringList& args);
int runFind(const QStringList& args);
/// The live form of find (cmd_find_live.cpp; runLiveFind in find_run.h).
void addLiveOptions(QCommandLineParser& p);
bool isLive(const QCommandLineParser& p);
int runAnalyze(const QStringList& args);
int runEmulate(const QStringList& args);
int runMonitor(const QStringList& args);
int runArchive(const QStringList& args);
/// archive push / pull: the office archive (cmd_archive_sync.cpp).
int runArchiveSync(const QString& verb, const QStringList& args);
int runCalibrate(const QStringList& args);     ///< the in-situ turntable calibration (cmd_calibrate.cpp)
int runCharacterize(const QStringList& args);  ///< gyro Allan deviation and noise figures (cmd_characterize.cpp)
int runConvergence(const QStringList& args);   ///< meridian convergence and grid coordinates (cmd_convergence.cpp)
int runPosition(const QStringList& args);      ///< a GNSS receiver's fix (cmd_position.cpp)
int runJob(const QStringList& args);           ///< orientation jobs (cmd_job*.cpp)

/// Report a runtime failure (file unreadable, no usable data) as one line; returns 1.
int failure(const QString& command, const QString& message);

}  // namespace nf::cli
