// northfinder-cli calibrate: the in-situ turntable calibration (docs/calibration.md).
//   calibrate --cw FILE --ccw FILE [--order N] [site/instrument options] --out CAL.json
//   calibrate --simulate --turns N [simulation options] [--archive DB] --out CAL.json
//   calibrate --turntable PORT --gyro PORT --turns N --latitude L [--archive DB] --out CAL.json
// Recordings are read as `find` reads them: a .nfr header supplies site and instrument, a CSV
// needs --latitude. The fit, its warnings and (with --compare) the change against a loaded
// file are printed; the file is written only for a valid fit.
#include <QCommandLineParser>
#include <QFile>
#include <QCoreApplication>
#include <QDateTime>
#include <QJsonArray>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/session/archive_state.h"
#include "app/station/calibration_run.h"
#include "app/station/session_record.h"
#include "app/station/session_recorder.h"
#include "app/session/calibration_controller.h"
#include "archive_store.h"
#include "cli_common.h"
#include "core/atomic_file.h"
#include "live_loop.h"
#include "commands.h"
#include "core/analysis.h"
#include "core/calibration_fit.h"
#include "core/epoch_builder.h"
#include "core/find_pipeline.h"
#include "core/recording/binary_recording.h"
#include "core/recording/csv_recording.h"
#include "core/simulator.h"
#include "core/units.h"
#include "devices/device_factory.h"

namespace nf::cli {
namespace {

const QString kCommand = QStringLiteral("calibrate");

struct Source {
    Site site;
    Instrument instrument;
    std::string identity;
    bool hasHeader = false;
};

Source prepare(const QCommandLineParser& p, const QString& option, const QString& path) {
    Source s;
    const auto kind = recordingKindOf(path.toStdString());
    if (!kind) throw UsageError{QStringLiteral("--%1: '%2' is not a .nfr or .csv recording").arg(option, path)};
    if (*kind == RecordingKind::Binary) {
        RecordingHeader header;
        if (std::string e = readRecordingHeaderOnly(path.toStdString(), header); !e.empty())
            throw UsageError{QStringLiteral("--%1: %2").arg(option, QString::fromStdString(e))};
        s.site = header.site;
        s.instrument = header.instrument;
        s.identity = header.device_identity;
        s.hasHeader = true;
    } else if (!p.isSet("latitude")) {
        throw UsageError{QStringLiteral("--%1: '%2' is a CSV recording, which does not carry the site: give --latitude")
                             .arg(option, path)};
    }
    applySiteOptions(p, s.site);
    applyInstrumentOptions(p, s.instrument);
    return s;
}

// The two runs must come from one instrument at one site: otherwise the fit mixes two tables.
QString mismatch(const Source& a, const Source& b) {
    auto differs = [](double x, double y, double tol) { return std::abs(x - y) > tol; };
    if (differs(a.site.latitude_rad, b.site.latitude_rad, units::arcsecToRad(1.0)))
        return QStringLiteral("latitude %1 against %2")
            .arg(units::radToDeg(a.site.latitude_rad))
            .arg(units::radToDeg(b.site.latitude_rad));
    if (differs(a.instrument.tilt_rad, b.instrument.tilt_rad, units::arcsecToRad(1.0)))
        return QStringLiteral("gyro tilt %1 deg against %2 deg")
            .arg(units::radToDeg(a.instrument.tilt_rad))
            .arg(units::radToDeg(b.instrument.tilt_rad));
    if (differs(a.instrument.scale_factor_rad / b.instrument.scale_factor_rad, 1.0, 1e-6))
        return QStringLiteral("scale factor %1\"/pulse against %2\"/pulse")
            .arg(units::radToArcsec(a.instrument.scale_factor_rad))
            .arg(units::radToArcsec(b.instrument.scale_factor_rad));
    if (a.instrument.counts_per_turn != b.instrument.counts_per_turn)
        return QStringLiteral("encoder counts per turn %1 against %2")
            .arg(a.instrument.counts_per_turn)
            .arg(b.instrument.counts_per_turn);
    if (differs(a.instrument.sample_rate_hz / b.instrument.sample_rate_hz, 1.0, 0.01))
        return QStringLiteral("sample rate %1 Hz against %2 Hz")
            .arg(a.instrument.sample_rate_hz)
            .arg(b.instrument.sample_rate_hz);
    if (!a.identity.empty() && !b.identity.empty() && a.identity != b.identity)
        return QStringLiteral("device '%1' against '%2'")
            .arg(QString::fromStdString(a.identity), QString::fromStdString(b.identity));
    return {};
}

class AccumulatorSink final : public EpochSink {
public:
    explicit AccumulatorSink(CalibrationAccumulator& acc) : acc_(acc) {}
    void consume(std::span<const Epoch> epochs) override { acc_.add(epochs); }

private:
    CalibrationAccumulator& acc_;
};

// Streams a recording into the accumulator; "" or an error.
// *truncated: the file ends early (a cut copy, a recording killed mid-write).
std::string readInto(const QString& path, CalibrationAccumulator& acc, bool* truncated) {
    acc.beginRecording();
    *truncated = false;
    if (*recordingKindOf(path.toStdString()) == RecordingKind::Binary) {
        BinaryRecordingReader reader;
        if (std::string e = reader.open(path.toStdString()); !e.empty()) return e;
        EpochBuilder builder(acc.instrument().counts_per_turn);
        std::vector<Sample> block;
        Epoch e;
        while (reader.readBlock(block))
            for (const Sample& s : block)
                if (builder.push(s, e)) acc.add(e);
        *truncated = reader.truncated();
        return reader.error();
    }
    AccumulatorSink sink(acc);
    const CsvReadResult r = readCsvRecording(path.toStdString(), 1, [&](int) -> EpochSink* { return &sink; });
    return r.error;
}

// Which way the rows added since `from` turned (+1 / -1, 0: none), by angle covered.
int directionOf(const CalibrationAccumulator& acc, std::size_t from) {
    double pos = 0, neg = 0;
    for (std::size_t i = from; i < acc.rows().size(); ++i) {
        const auto& r = acc.rows()[i];
        (r.direction > 0 ? pos : neg) += std::abs(r.a1 - r.a0);
    }
    if (pos == 0 && neg == 0) return 0;
    return pos >= neg ? 1 : -1;
}

const char* directionWord(int d) { return d > 0 ? "positive (CW)" : d < 0 ? "negative (CCW)" : "no"; }

void checkDirection(const CalibrationAccumulator& acc, std::size_t from, const QString& option, const QString& path,
                    int expected, bool truncated) {
    const int d = directionOf(acc, from);
    // Nothing to say a direction from: say what is missing instead of "turns in the no direction".
    if (d == 0) {
        const std::size_t rows = acc.rows().size() - from;
        const QString cut =
            truncated ? QStringLiteral(" (the file is truncated: it ends in the middle of a block)") : QString();
        if (rows == 0)
            throw UsageError{QStringLiteral("--%1: '%2' holds no table motion: not one sample increment to fit%3")
                                 .arg(option, path, cut)};
        throw UsageError{QStringLiteral("--%1: '%2' holds %3 increments but the table never turned in them%4")
                             .arg(option, path)
                             .arg(rows)
                             .arg(cut)};
    }
    if (d != expected)
        throw UsageError{QStringLiteral("--%1: '%2' turns in the %3 direction, expected %4")
                             .arg(option, path, QString::fromLatin1(directionWord(d)),
                                  QString::fromLatin1(directionWord(expected)))};
}

CalibrationFitOptions fitOptions(const QCommandLineParser& p) {
    CalibrationFitOptions o;
    if (p.isSet("order")) {
        const double n = readNumber(p, "order");
        if (n != std::floor(n) || n < 1 || n > 64) throw UsageError{"--order: must be a whole number from 1 to 64"};
        o.order = static_cast<int>(n);
    }
    if (p.isSet("min-turns")) {
        o.minTurns = readNumber(p, "min-turns");
        if (!(o.minTurns >= 1)) throw UsageError{"--min-turns: must be at least 1"};
    }
    if (p.isSet("max-bias")) {
        const double b = readNumber(p, "max-bias");
        if (!(b > 0)) throw UsageError{"--max-bias: must be positive (arcsec)"};
        o.maxBiasWarning_rad = units::arcsecToRad(b);
    }
    return o;
}

int turnsOption(const QCommandLineParser& p) {
    if (!p.isSet("turns")) throw UsageError{"--turns N (whole turns per direction) is required"};
    const double n = readNumber(p, "turns");
    if (n != std::floor(n) || n < 1 || n > 100000) throw UsageError{"--turns: must be a whole number from 1 to 100000"};
    return static_cast<int>(n);
}

QJsonObject fitJson(const CalibrationFit& fit) {
    QJsonObject o;
    o["valid"] = fit.valid;
    if (!fit.valid) {
        o["problem"] = QString::fromStdString(fit.problem);
        return o;
    }
    QJsonArray harmonics;
    for (const FittedHarmonic& h : fit.harmonics)
        harmonics.append(QJsonObject{{"k", h.k},
                                     {"sin_arcsec", units::radToArcsec(h.sin)},
                                     {"cos_arcsec", units::radToArcsec(h.cos)},
                                     {"sin_sigma_arcsec", units::radToArcsec(h.sigmaSin)},
                                     {"cos_sigma_arcsec", units::radToArcsec(h.sigmaCos)}});
    o["order"] = fit.order;
    o["harmonics"] = harmonics;
    const double rate = std::abs(fit.positive.rate_rad_s);
    const double lat = fit.site.latitude_rad, tilt = fit.instrument.tilt_rad;
    o["predicted_max_bias_deg"] = units::radToDeg(predictedMaxBias(fit.series, lat, tilt, rate));
    o["first_harmonic_bias_sigma_arcsec"] = units::radToArcsec(fit.firstHarmonicBiasSigma(lat, tilt, rate));
    o["earth_rate_ratio"] = fit.earthRateRatio;
    o["azimuth_deg"] = units::radToDeg(fit.azimuth_rad);
    o["arw_deg_sqrt_h"] = units::radPerSqrtSecToDegPerSqrtHour(fit.arw_rad_sqrt_s);
    o["residual_rms_arcsec"] = units::radToArcsec(fit.residualRms_rad);
    for (const CalibrationRunSummary* r : {&fit.positive, &fit.negative})
        o[r->direction > 0 ? "cw" : "ccw"] = QJsonObject{{"turns", r->turns},
                                                         {"duration_s", r->duration_s},
                                                         {"rate_deg_s", units::radToDeg(r->rate_rad_s)},
                                                         {"bias_deg_h", units::radPerSecToDegPerHour(r->bias_rad_s)}};
    QJsonArray warnings;
    for (const std::string& w : fit.warnings) warnings.append(QString::fromStdString(w));
    o["warnings"] = warnings;
    return o;
}

void printFitText(const CalibrationFit& fit) {
    const double rate = std::abs(fit.positive.rate_rad_s);
    const double lat = fit.site.latitude_rad, tilt = fit.instrument.tilt_rad;
    std::printf("fitted harmonics (arcsec, 1 sigma) from %.2f turns CW and %.2f turns CCW:\n", fit.positive.turns,
                fit.negative.turns);
    for (const FittedHarmonic& h : fit.harmonics)
        std::printf("  k=%-2d sin %+9.4f +- %.4f   cos %+9.4f +- %.4f\n", h.k, units::radToArcsec(h.sin),
                    units::radToArcsec(h.sigmaSin), units::radToArcsec(h.cos), units::radToArcsec(h.sigmaCos));
    std::printf("predicted north-finding bias uncompensated: up to %.4f deg\n",
                units::radToDeg(predictedMaxBias(fit.series, lat, tilt, rate)));
    std::printf("bias left by the first-harmonic uncertainty: %.1f\" (1 sigma)\n",
                units::radToArcsec(fit.firstHarmonicBiasSigma(lat, tilt, rate)));
    std::printf("earth-rate ratio %.4f, residual rms %.4f\", gyro noise %.5f deg/sqrt(h)\n", fit.earthRateRatio,
                units::radToArcsec(fit.residualRms_rad), units::radPerSqrtSecToDegPerSqrtHour(fit.arw_rad_sqrt_s));
}

// Fit, compare, print, write. Returns the exit code.
int conclude(const QCommandLineParser& p, const CalibrationFit& fit, const std::vector<std::string>& sessions) {
    QJsonObject json;
    std::optional<CalibrationComparison> comparison;
    if (fit.valid && p.isSet("compare")) {
        Calibration old;
        if (std::string e = readCalibrationFile(p.value("compare").toStdString(), old); !e.empty())
            throw UsageError{QStringLiteral("--compare: %1").arg(QString::fromStdString(e))};
        comparison = compareCalibrations(fit.series, old.series, fit.site.latitude_rad, fit.instrument.tilt_rad,
                                         std::abs(fit.positive.rate_rad_s));
    }
    if (p.isSet("json")) {
        json = fitJson(fit);
        if (comparison)
            json["comparison"] =
                QJsonObject{{"rms_difference_arcsec", units::radToArcsec(comparison->rmsDifference_rad)},
                            {"max_difference_arcsec", units::radToArcsec(comparison->maxDifference_rad)},
                            {"max_bias_change_deg", units::radToDeg(comparison->maxBiasChange_rad)}};
        QJsonArray ids;
        for (const std::string& s : sessions) ids.append(QString::fromStdString(s));
        json["source_sessions"] = ids;
        printJson(json);
    } else if (fit.valid) {
        printFitText(fit);
        if (comparison)
            std::printf("against %s: rms difference %.4f\", largest %.4f\", bias change up to %.4f deg\n",
                        p.value("compare").toUtf8().constData(), units::radToArcsec(comparison->rmsDifference_rad),
                        units::radToArcsec(comparison->maxDifference_rad),
                        units::radToDeg(comparison->maxBiasChange_rad));
    }
    if (!fit.valid)
        return failure(kCommand, QStringLiteral("no calibration: %1").arg(QString::fromStdString(fit.problem)));
    for (const std::string& w : fit.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const QString date =
        p.isSet("date") ? p.value("date") : QDateTime::currentDateTimeUtc().date().toString(Qt::ISODate);
    const Calibration cal =
        calibrationFromFit(fit, p.value("turntable-name").toStdString(), date.toStdString(), sessions);
    if (std::string e = writeCalibrationFile(p.value("out").toStdString(), cal); !e.empty())
        return failure(kCommand, QString::fromStdString(e));
    if (p.isSet("curve")) {
        std::string text = "angle_deg,fitted_arcsec,sigma_arcsec,observed_arcsec,residual_arcsec,count\n";
        for (const CalibrationCurvePoint& c : fit.curve) {
            char line[192];
            const int n =
                std::snprintf(line, sizeof line, "%.4f,%.6f,%.6f,%.6f,%.6f,%d\n", units::radToDeg(c.angle_rad),
                              units::radToArcsec(c.fitted_rad), units::radToArcsec(c.sigma_rad),
                              units::radToArcsec(c.observed_rad), units::radToArcsec(c.residual_rad), c.count);
            text.append(line, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof line) - 1)));
        }
        if (std::string e = writeFileAtomically(QFile::encodeName(p.value("curve")).toStdString(), text); !e.empty())
            return failure(kCommand, QStringLiteral("--curve: %1").arg(QString::fromLocal8Bit(e.c_str())));
    }
    std::fprintf(stderr, "wrote %s\n", p.value("out").toUtf8().constData());
    return 0;
}

// The archive record of one calibration run (as the GUI's wizard writes it).
archive::SessionRecord calibrationSession(const QCommandLineParser& p, const Site& site, const Instrument& in,
                                          const session::AcquisitionPlan& run, const QString& source) {
    runs::RecordLabels labels;
    labels.stationId = p.value("station");
    labels.operatorName = p.value("operator");
    labels.notes = runs::calibrationRunNotes(run.direction, p.value("notes"));
    labels.source = source;
    return runs::sessionRecordOf(site, run, in, labels);
}

int runFiles(const QCommandLineParser& p) {
    if (!p.isSet("cw") || !p.isSet("ccw"))
        throw UsageError{
            QStringLiteral("the calibration needs one run in each direction: give both --cw FILE and --ccw FILE")};
    const Source cw = prepare(p, "cw", p.value("cw")), ccw = prepare(p, "ccw", p.value("ccw"));
    if (QString m = mismatch(cw, ccw); !m.isEmpty())
        return failure(kCommand,
                       QStringLiteral("the --cw and --ccw recordings are not from one instrument and site: %1").arg(m));
    CalibrationAccumulator acc(cw.site, cw.instrument);
    for (const auto& [option, path, expected] :
         {std::tuple{QStringLiteral("cw"), p.value("cw"), 1}, std::tuple{QStringLiteral("ccw"), p.value("ccw"), -1}}) {
        const std::size_t from = acc.rows().size();
        bool truncated = false;
        if (std::string e = readInto(path, acc, &truncated); !e.empty())
            return failure(kCommand, QString::fromStdString(e));
        checkDirection(acc, from, option, path, expected, truncated);
    }
    return conclude(p, fitCalibration(acc, fitOptions(p)), {});
}

int runSimulated(const QCommandLineParser& p) {
    const int turns = turnsOption(p);
    SimulationConfig base = readSimulationConfig(p, /*calibrationIsTruth=*/true);
    const CalibrationFitOptions options = fitOptions(p);
    base.duration_s = turns * kTwoPi / base.instrument.table_rate_rad_s;
    base.reverse = false;
    CalibrationAccumulator acc(base.site, base.instrument);
    std::unique_ptr<archive::Archive> store;
    if (p.isSet("archive")) {
        store = std::make_unique<archive::Archive>();
        openArchive(*store, p.value("archive"));
    }
    std::vector<std::string> sessions;
    for (int direction : {1, -1}) {
        SimulationConfig c = base;
        c.direction = direction;
        c.seed = base.seed + (direction > 0 ? 0 : 1);  // two independent runs
        const std::vector<Sample> samples = simulate(c);
        EpochBuilder builder(c.instrument.counts_per_turn);
        const std::vector<Epoch> epochs = builder.convert(samples);
        acc.beginRecording();
        acc.add(epochs);
        if (store) {
            StoredRun run;
            session::CalibrationPlan plan;
            plan.turns = turns;
            plan.tableRate_rad_s = c.instrument.table_rate_rad_s;
            run.session = calibrationSession(p, c.site, c.instrument, runs::calibrationRunPlan(plan, direction),
                                             QStringLiteral("simulator"));
            run.result = runFinder(epochs, c.site, c.instrument, EstimatorOptions{}).result;
            run.state = archive::SessionState::Done;
            qint64 id = 0;
            if (QString e = storeRun(*store, run, samples, &id); !e.isEmpty()) return failure(kCommand, e);
            sessions.push_back(std::to_string(id));
            std::fprintf(stderr, "stored the %s run as session %lld in %s\n", direction > 0 ? "CW" : "CCW",
                         static_cast<long long>(id), store->path().toUtf8().constData());
        }
    }
    return conclude(p, fitCalibration(acc, options), sessions);
}

int runLive(const QCommandLineParser& p) {
    const devices::DeviceSettings settings = readSerialDevices(p, QStringLiteral("live calibration"));
    if (!p.isSet("latitude")) throw UsageError{"a live calibration needs the site's --latitude"};
    session::CalibrationPlan plan;
    applySiteOptions(p, plan.site);
    Instrument instrument;
    applyInstrumentOptions(p, instrument);
    plan.turns = turnsOption(p);
    if (p.isSet("turntable-watchdog")) plan.turntableWatchdog_s = readNumber(p, "turntable-watchdog");
    plan.fit = fitOptions(p);
    plan.tableRate_rad_s = instrument.table_rate_rad_s;
    if (p.isSet("acceleration")) plan.acceleration_rad_s2 = units::degToRad(readNumber(p, "acceleration"));
    if (QString e = session::validate(plan); !e.isEmpty()) throw UsageError{e};

    std::unique_ptr<archive::Archive> store;
    if (p.isSet("archive")) {
        store = std::make_unique<archive::Archive>();
        openArchive(*store, p.value("archive"));
    }
    devices::Devices d;
    if (QString e = devices::createDevices(settings, d); !e.isEmpty()) throw UsageError{e};
    session::CalibrationController controller(d.turntable.get(), d.acquisition.get(), instrument);
    controller.setKeepRecorded(false);  // the recorders store the samples as they arrive
    int exitCode = 1;
    bool turntableUp = false, boardUp = false, started = false;
    runs::SessionRecorder recorders[2] = {runs::SessionRecorder(store.get()), runs::SessionRecorder(store.get())};
    ArchiveProblems archiveProblems(kCommand);
    auto tryStart = [&] {
        if (started || !turntableUp || !boardUp) return;
        started = true;
        if (QString e = controller.start(plan); !e.isEmpty()) {
            std::fprintf(stderr, "northfinder-cli calibrate: %s\n", e.toUtf8().constData());
            QCoreApplication::quit();
        }
    };
    QObject::connect(d.turntable.get(), &devices::Turntable::connected, [&](const QString&) {
        turntableUp = true;
        tryStart();
    });
    QObject::connect(d.acquisition.get(), &devices::Acquisition::connected, [&](const devices::BoardInfo&) {
        boardUp = true;
        tryStart();
    });
    auto onConnectError = [&](const QString& m) {
        if (started) return;
        std::fprintf(stderr, "northfinder-cli calibrate: %s\n", m.toUtf8().constData());
        QCoreApplication::quit();
    };
    QObject::connect(d.turntable.get(), &devices::Turntable::errorOccurred, onConnectError);
    QObject::connect(d.acquisition.get(), &devices::Acquisition::errorOccurred, onConnectError);
    QObject::connect(&controller, &session::CalibrationController::stateChanged,
                     [](session::CalibrationState s, const QString& detail) {
                         std::fprintf(stderr, "[%s]%s%s\n", session::stateName(s).toUtf8().constData(),
                                      detail.isEmpty() ? "" : " ", detail.toUtf8().constData());
                     });
    QObject::connect(&controller, &session::CalibrationController::progress, [](int run, double done, double planned) {
        std::fprintf(stderr, "  run %d: %.2f of %.0f turns\n", run + 1, done, planned);
    });
    // Each run is an archive session of its own, its samples stored as they arrive.
    QObject::connect(&controller, &session::CalibrationController::runStarted, [&](int run, int direction) {
        archive::SessionRecord rec =
            calibrationSession(p, plan.site, controller.outcome().instrument, runs::calibrationRunPlan(plan, direction),
                               QStringLiteral("device"));
        rec.turntableIdentity = d.turntable->identity();
        rec.boardIdentity = d.acquisition->info().identity;
        rec.gyroProfile = runs::gyroProfileOf(d.acquisition.get());
        rec.turntableProfile = runs::turntableProfileOf(d.turntable.get());
        archiveProblems.report(recorders[run == 0 ? 0 : 1].begin(rec));
    });
    QObject::connect(&controller, &session::CalibrationController::samplesRecorded,
                     [&](int run, const QVector<Sample>& v) {
                         archiveProblems.report(recorders[run == 0 ? 0 : 1].append(
                             std::span<const Sample>(v.constData(), static_cast<std::size_t>(v.size()))));
                     });
    QObject::connect(&controller, &session::CalibrationController::finished, [&](const session::CalibrationOutcome& o) {
        std::vector<std::string> sessions;
        for (runs::SessionRecorder& r : recorders) {
            if (r.id() > 0) sessions.push_back(std::to_string(r.id()));
            archiveProblems.report(r.finish(op::archiveStateOf(o.state), o.reason));
        }
        if (o.state == session::CalibrationState::Done) {
            exitCode = conclude(p, o.fit, sessions);
        } else {
            exitCode =
                failure(kCommand, QStringLiteral("calibration %1: %2").arg(session::stateName(o.state), o.reason));
        }
        // Runs the archive did not keep whole are not a success (as find does).
        if (exitCode == 0 && archiveProblems.any()) exitCode = 1;
        QTimer::singleShot(0, [] { QCoreApplication::quit(); });
    });
    d.turntable->connectDevice();
    d.acquisition->connectDevice();
    runUntilFinishedOrInterrupted(liveSessionOf(controller, started));
    return exitCode;
}

}  // namespace

int runCalibrate(const QStringList& args) {
    QCommandLineParser p;
    addSiteOptions(p);
    addInstrumentOptions(p);
    addSimulationOptions(p);
    p.addOption(QCommandLineOption("calibration", "With --simulate: the simulated encoder error (a calibration file).",
                                   "file"));
    p.addOption(
        QCommandLineOption("cw", "Recording of the positive (CW, encoder-increasing) run (.nfr or .csv).", "file"));
    p.addOption(QCommandLineOption("ccw", "Recording of the negative (CCW) run (.nfr or .csv).", "file"));
    p.addOption(QCommandLineOption("simulate", "Simulate both runs (the simulation options give the truth)."));
    p.addOption(QCommandLineOption("turns", "Whole turns per direction (--simulate, live).", "N"));
    p.addOption(QCommandLineOption("order", "Highest harmonic fitted (default 8).", "N"));
    p.addOption(QCommandLineOption("min-turns", "Whole turns each direction must have (default 1).", "N"));
    p.addOption(QCommandLineOption("max-bias", "Warn when the first harmonic's uncertainty leaves more azimuth bias.",
                                   "arcsec"));
    p.addOption(
        QCommandLineOption("compare", "Compare the new calibration with this file (difference, bias change).", "file"));
    p.addOption(QCommandLineOption("out", "The calibration file to write (JSON).", "file"));
    p.addOption(QCommandLineOption("curve", "Also write the fitted curve and binned residuals (CSV).", "file"));
    p.addOption(QCommandLineOption("turntable-name", "Turntable name or serial number for the file.", "text"));
    p.addOption(QCommandLineOption("date", "Calibration date for the file (default today, UTC).", "YYYY-MM-DD"));
    p.addOption(QCommandLineOption("archive", "Archive the runs in this database.", "db"));
    p.addOption(QCommandLineOption("json", "Print the fit as JSON."));
    addDeviceOptions(p, QStringLiteral("Live"));
    addOperatorOptions(p, QStringLiteral(" (archive)"));
    if (!parseOrHelp(p, kCommand, args,
                     "Calibrate the turntable's periodic angle error with the gyro: whole turns CW and CCW, "
                     "fitted harmonics with standard errors, written as a calibration file."))
        return 0;
    if (!p.positionalArguments().isEmpty())
        throw UsageError{QStringLiteral("unexpected argument '%1'").arg(p.positionalArguments().first())};
    if (!p.isSet("out")) throw UsageError{"--out CAL.json is required"};
    const bool live = p.isSet("turntable") || p.isSet("gyro");
    const bool files = p.isSet("cw") || p.isSet("ccw");
    if (int(live) + int(files) + int(p.isSet("simulate")) > 1)
        throw UsageError{"give recordings (--cw, --ccw), --simulate or live ports (--turntable, --gyro), not several"};
    if (p.isSet("simulate")) return runSimulated(p);
    if (live) return runLive(p);
    return runFiles(p);
}

}  // namespace nf::cli
