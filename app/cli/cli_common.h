// Shared pieces of the northfinder-cli subcommands: option sets for the site, the
// instrument and the simulator, strict number/angle parsing at the edge (C locale, units
// named in every message), and the printing of results.
#pragma once

#include <QCommandLineParser>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>

#include "core/estimator.h"
#include "core/find_pipeline.h"
#include "core/simulation_config.h"
#include "devices/device_factory.h"
#include "devices/gyro_profile.h"

namespace nf::cli {

/// Thrown by the option readers; main() prints "northfinder-cli CMD: message" and exits 2.
struct UsageError {
    QString message;
};

/// Parse `args` (without the program and subcommand names) with the parser, handling
/// --help; throws UsageError on unknown options or a missing value.
/// Returns false when --help was printed (the caller exits 0).
bool parseOrHelp(QCommandLineParser& parser, const QString& command, const QStringList& args,
                 const QString& description);

void addSiteOptions(QCommandLineParser& p);
void addInstrumentOptions(QCommandLineParser& p);
void addSimulationOptions(QCommandLineParser& p);  // gyro, table, truth (not site/instrument)
void addEstimatorOptions(QCommandLineParser& p);
/// --max-earth-rate-error, --max-residual-factor, --max-sigma-factor: the quality gate.
void addQualityOptions(QCommandLineParser& p);
QualityLimits readQualityLimits(const QCommandLineParser& p);

/// Overwrite the fields whose options were given; validate the result.
void applySiteOptions(const QCommandLineParser& p, Site& site);
void applyInstrumentOptions(const QCommandLineParser& p, Instrument& instrument);
/// calibrationIsTruth: --calibration gives the simulated encoder error (simulate) rather
/// than the compensation (find --simulate).
void applySimulationOptions(const QCommandLineParser& p, SimulationConfig& config, bool calibrationIsTruth);
/// The simulated session the options describe: defaults are the paper's (azimuth 226.54 deg,
/// latitude 30 deg), then site, instrument and simulation options; validated.
SimulationConfig readSimulationConfig(const QCommandLineParser& p, bool calibrationIsTruth);

EstimatorOptions readEstimatorOptions(const QCommandLineParser& p, const Instrument& instrument,
                                      QString* calibrationName);

/// Encoder error from --encoder-harmonic K:A:B (repeatable), --encoder-a0 and/or a
/// --calibration file (the file first, then the explicit harmonics added).
std::optional<HarmonicSeries> readHarmonics(const QCommandLineParser& p, bool includeCalibrationFile,
                                            QString* sourceName = nullptr);

/// The calibration file named by --calibration: its name, SHA-256 and text, for the archive.
struct CalibrationFileIdentity {
    QString name, sha256, json;
};
CalibrationFileIdentity calibrationIdentity(const QCommandLineParser& p);

/// The options of a run on live devices: --turntable PORT, --gyro PORT, --turntable-baud,
/// --turntable-profile, --gyro-baud, --gyro-profile, --turntable-watchdog (`what` names the run
/// in the help: "Live session").
void addDeviceOptions(QCommandLineParser& p, const QString& what);
/// --station, --operator, --notes (`purpose` ends each help line, e.g. " (archive)").
void addOperatorOptions(QCommandLineParser& p, const QString& purpose = {});
/// A baud-rate option, 50 to 20e6; `fallback` when it is not given.
qint32 readBaud(const QCommandLineParser& p, const QString& name, qint32 fallback);
/// --turntable-profile FILE: the file, or "" for the built-in line protocol; refuses
/// --turntable-baud beside it (the profile gives the baud rate).
QString readTurntableProfileOption(const QCommandLineParser& p);
/// The serial devices of a live run: --turntable and --gyro (both required; `what` names the
/// run in the message) and their baud rates.
devices::DeviceSettings readSerialDevices(const QCommandLineParser& p, const QString& what);
/// --gyro-profile read and checked now, so that a bad file is a usage error before any port
/// opens; an empty profile (no path) without the option.
devices::GyroProfile readGyroProfileOption(const QCommandLineParser& p);

double readNumber(const QCommandLineParser& p, const QString& name);
double readAngle(const QCommandLineParser& p, const QString& name);
/// A latitude option: N/S hemisphere letters only (E/W are refused, they name longitudes).
double readLatitude(const QCommandLineParser& p, const QString& name);
/// A longitude option: E/W hemisphere letters only (N/S are refused, they name latitudes).
double readLongitude(const QCommandLineParser& p, const QString& name);

/// Result printing.
QJsonObject resultJson(const PipelineRun& run, bool compensated, const std::optional<double>& truth);
QString resultText(const PipelineRun& run, bool compensated, const QString& calibrationName,
                   const std::optional<double>& truth);

void printLine(const QString& text);        // stdout
void printJson(const QJsonObject& object);  // stdout, indented

}  // namespace nf::cli
