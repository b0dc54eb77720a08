#include <QCommandLineParser>
#include <QFile>

#include <cmath>
#include <cstdio>
#include <thread>

#include "app/station/session_record.h"
#include "cli_common.h"
#include "core/atomic_file.h"
#include "commands.h"
#include "find_run.h"
#include "core/epoch_builder.h"
#include "core/find_pipeline.h"
#include "core/increment_guard.h"
#include "archive_store.h"
#include "core/residuals.h"
#include "core/reversal.h"
#include "core/simulator.h"
#include "core/units.h"

namespace nf::cli {
namespace {

struct Prepared {
    Site site;
    Instrument instrument;
    std::optional<double> truth;
    std::string error;  // the file could not be read (a runtime failure, not a usage error)
};

// A .nfr header supplies the site and instrument; options override. A CSV has no header, so
// the latitude must be given (a default would silently give a wrong azimuth).
Prepared prepare(const QCommandLineParser& p, const QString& path) {
    Prepared out;
    const auto kind = recordingKindOf(path.toStdString());
    if (!kind) throw UsageError{QStringLiteral("'%1': expected a .nfr or .csv recording").arg(path)};
    if (*kind == RecordingKind::Binary) {
        RecordingHeader header;
        if (std::string e = readRecordingHeaderOnly(path.toStdString(), header); !e.empty()) {
            out.error = e;
            return out;
        }
        out.site = header.site;
        out.instrument = header.instrument;
        if (header.truth) out.truth = header.truth->azimuth_rad;
        // The sample rate is a fact of the recording, not a setting to override.
        if (p.isSet("sample-rate")) {
            const double rate = readNumber(p, "sample-rate");
            if (std::abs(rate / header.instrument.sample_rate_hz - 1.0) > 0.01)
                throw UsageError{QStringLiteral("--sample-rate %1 Hz disagrees with the header of '%2' (%3 Hz)")
                                     .arg(rate)
                                     .arg(path)
                                     .arg(header.instrument.sample_rate_hz)};
        }
    } else if (!p.isSet("latitude")) {
        throw UsageError{
            QStringLiteral("'%1' is a CSV recording, which does not carry the site: give --latitude").arg(path)};
    }
    applySiteOptions(p, out.site);
    applyInstrumentOptions(p, out.instrument);
    return out;
}

// The time column of a CSV gives the sample interval; a --sample-rate given as well must
// agree with its shortest step (gaps only lengthen steps).
void checkSampleRate(const QCommandLineParser& p, const PipelineRun& run, const QString& path) {
    if (!p.isSet("sample-rate") || run.csv.rows < 2) return;
    const double rate = readNumber(p, "sample-rate");
    if (std::abs(run.csv.min_dt_s * rate - 1.0) > 0.01)
        throw UsageError{QStringLiteral("--sample-rate %1 Hz disagrees with the time column of '%2' (%3 Hz)")
                             .arg(rate)
                             .arg(path)
                             .arg(1.0 / run.csv.min_dt_s, 0, 'f', 3)};
}

// Increments per residual point. Per-sample residuals are pulse quantisation; over a second
// it has telescoped to below the white noise of a typical gyro.
}  // namespace

archive::SessionRecord sessionRecordFor(const QCommandLineParser& p, const Site& site, const Instrument& instrument,
                                        double duration, bool reversal, int direction,
                                        const EstimatorOptions& options) {
    session::AcquisitionPlan plan;
    plan.duration_s = duration;
    plan.tableRate_rad_s = instrument.table_rate_rad_s;
    plan.direction = direction;
    plan.reversal = reversal;
    plan.wholeTurns = options.wholeTurns;
    plan.compensation = !options.compensation.empty();
    runs::RecordLabels labels;
    labels.stationId = p.value("station");
    labels.operatorName = p.value("operator");
    labels.notes = p.value("notes");
    const CalibrationFileIdentity cal = calibrationIdentity(p);
    labels.calibration = {cal.name, cal.sha256, cal.json};
    return runs::sessionRecordOf(site, plan, instrument, labels);
}

namespace {

int residualBlock(const QCommandLineParser& p, const Instrument& instrument) {
    double seconds = 1.0;
    if (p.isSet("residual-block")) {
        seconds = readNumber(p, "residual-block");
        if (!(seconds > 0) || seconds > 3600) throw UsageError{"--residual-block: must be in (0, 3600] s"};
    }
    return std::max(1, static_cast<int>(std::lround(seconds * instrument.sample_rate_hz)));
}

// time_s,residual_deg_h,direction (C locale).
int writeResiduals(const QString& path, const std::vector<ResidualPoint>& points) {
    std::string text = "time_s,residual_deg_h,direction\n";
    for (const ResidualPoint& r : points) {
        char line[96];
        const int n = std::snprintf(line, sizeof line, "%.6f,%.6f,%d\n", r.time_s,
                                    units::radPerSecToDegPerHour(r.residual_rad_s), r.direction);
        text.append(line, static_cast<std::size_t>(n));
    }
    if (std::string e = writeFileAtomically(QFile::encodeName(path).toStdString(), text); !e.empty())
        return failure("find", QStringLiteral("--residuals: %1").arg(QString::fromLocal8Bit(e.c_str())));
    return 0;
}

}  // namespace

void addFindOptions(QCommandLineParser& p) {
    p.addPositionalArgument("recording", "A .nfr or .csv recording; give two (CW and CCW) to combine them.",
                            "FILE [FILE2]");
    p.addOption(
        QCommandLineOption("simulate", "Simulate the session instead of reading a file (simulate's options apply)."));
    addSiteOptions(p);
    addInstrumentOptions(p);
    addSimulationOptions(p);
    addEstimatorOptions(p);
    addQualityOptions(p);
    addLiveOptions(p);
    p.addOption(QCommandLineOption("archive", "Store the session (simulated or live) in this archive.", "db"));
    p.addOption(QCommandLineOption("json", "Print the result as one JSON object."));
    p.addOption(QCommandLineOption("residuals", "Write the fit's residuals (block means) to this CSV file.", "file"));
    p.addOption(QCommandLineOption("residual-block", "Averaging time of --residuals (default 1).", "s"));
    p.addOption(QCommandLineOption("threads", "Threads for parsing CSV (default: all cores).", "N"));
}

int runFind(const QStringList& args) {
    QCommandLineParser p;
    addFindOptions(p);
    if (!parseOrHelp(p, "find", args, "Find north from a recording or a simulated session.")) return 0;
    return runFindParsed(p, {}, nullptr);
}

int runFindParsed(const QCommandLineParser& p, const FindRequest& request, FindOutcome* outcome) {
    const QStringList files = p.positionalArguments();
    if (isLive(p)) {
        if (!files.isEmpty() || p.isSet("simulate"))
            throw UsageError{"a live session takes no recording and no --simulate"};
        return runLiveFind(p, request, outcome);
    }
    const bool simulated = p.isSet("simulate");
    if (simulated == !files.isEmpty())
        throw UsageError{simulated ? "give either --simulate or a recording, not both"
                                   : "give a recording FILE or --simulate"};
    if (files.size() > 2) throw UsageError{"at most two recordings (CW and CCW)"};
    if (!simulated) {
        // Simulation options make no sense for a file; refuse rather than ignore them.
        for (const char* o : {"azimuth", "duration", "arw", "seed", "reverse", "encoder-harmonic"})
            if (p.isSet(o)) throw UsageError{QStringLiteral("--%1 applies to --simulate only").arg(o)};
    }
    int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (p.isSet("threads")) {
        const double t = readNumber(p, "threads");
        if (t < 1 || t > 64 || t != std::floor(t)) throw UsageError{"--threads: must be a whole number from 1 to 64"};
        threads = static_cast<int>(t);
    }

    const QualityLimits limits = readQualityLimits(p);
    QString calibrationName;
    QString storeError;  // the archive failed: reported after the result
    PipelineRun run;
    std::optional<double> truth;
    EstimatorOptions options;
    QString sessionUuid;
    const QDateTime started = QDateTime::currentDateTimeUtc();
    double duration_s = 0.0;
    if (simulated) {
        // With --simulate, --calibration is the compensation, not the simulated error; the
        // simulated error is given with --encoder-harmonic.
        SimulationConfig config = readSimulationConfig(p, /*calibrationIsTruth=*/false);
        config.azimuth_rad = units::wrapTwoPi(config.azimuth_rad + request.azimuthOffset_rad);
        duration_s = config.duration_s;
        options = readEstimatorOptions(p, config.instrument, &calibrationName);
        EpochBuilder builder(config.instrument.counts_per_turn);
        const std::vector<Sample> samples = simulate(config);
        std::vector<Epoch> epochs = builder.convert(samples);
        IncrementGuard guard(config.instrument);
        guard.apply(epochs);
        run = runFinder(epochs, config.site, config.instrument, options);
        run.link = builder.stats();
        run.link.implausible = guard.refused();
        gateRun(run, config.site, config.instrument, limits);
        truth = config.azimuth_rad;
        if (p.isSet("archive") || request.archive) {
            archive::Archive a;
            openArchive(a, p.value("archive"));
            StoredRun stored;
            stored.session = sessionRecordFor(p, config.site, config.instrument, config.duration_s, config.reverse,
                                              config.direction, options);
            stored.session.source = QStringLiteral("simulator");
            stored.state = run.result.valid ? archive::SessionState::Done : archive::SessionState::Failed;
            stored.reason = run.result.valid ? QString() : QString::fromStdString(run.result.problem);
            stored.result = run.result;
            stored.compensated = !options.compensation.empty();
            stored.uncompensated = run.uncompensated;
            qint64 id = 0;
            if (QString e = storeRun(a, stored, samples, &id); !e.isEmpty()) {
                // The result is still printed below; the session, when it exists, says why
                // it is incomplete (a full disk: "database or disk is full"), if that fits.
                storeError = QStringLiteral("the archive could not store the session: %1").arg(e);
                // storeError is reported below; failing to mark the session as well changes nothing
                // the user can act on (the next open marks a session left Running Interrupted).
                if (id > 0) (void)a.finishSession(id, archive::SessionState::Failed, storeError);
            } else {
                std::fprintf(stderr, "stored as session %lld in %s\n", static_cast<long long>(id),
                             a.path().toUtf8().constData());
                if (const auto s = a.session(id)) sessionUuid = s->uuid;
            }
        }
        if (p.isSet("residuals") && run.result.valid) {
            ResidualSeries series(config.site, config.instrument, options, run.result, run.firstTime_s,
                                  residualBlock(p, config.instrument));
            series.add(epochs);
            if (int rc = writeResiduals(p.value("residuals"), series.points())) return rc;
        }
    } else {
        std::vector<PipelineRun> runs;
        Prepared used;
        for (const QString& file : files) {
            const Prepared prep = prepare(p, file);
            used = prep;
            if (!prep.error.empty()) return failure("find", QString::fromStdString(prep.error));
            options = readEstimatorOptions(p, prep.instrument, &calibrationName);
            PipelineRun r = runFinder(file.toStdString(), prep.site, prep.instrument, options, threads);
            if (!r.error.empty()) return failure("find", QString::fromStdString(r.error));
            checkSampleRate(p, r, file);
            if (prep.truth) truth = prep.truth;
            if (p.isSet("residuals") && files.size() == 1 && r.result.valid) {
                std::vector<ResidualPoint> points;
                if (std::string e = residualsOf(file.toStdString(), prep.site, prep.instrument, options, r,
                                                residualBlock(p, prep.instrument), points);
                    !e.empty())
                    return failure("find", QString::fromStdString(e));
                if (int rc = writeResiduals(p.value("residuals"), points)) return rc;
            }
            runs.push_back(std::move(r));
        }
        run = runs.front();
        if (runs.size() == 2) {
            run.result = combineRecordings(runs[0].result, runs[1].result);
            if (runs[0].uncompensated && runs[1].uncompensated)
                run.uncompensated = combineRecordings(*runs[0].uncompensated, *runs[1].uncompensated);
            run.link.dropped += runs[1].link.dropped;
            run.link.gaps += runs[1].link.gaps;
            run.link.implausible += runs[1].link.implausible;
            run.epochs += runs[1].epochs;
            run.truncated = run.truncated || runs[1].truncated;
        }
        gateRun(run, used.site, used.instrument, limits);
    }
    const bool compensated = !options.compensation.empty();
    if (!simulated) duration_s = std::max(0.0, run.lastTime_s - run.firstTime_s);
    if (outcome) *outcome = {run.result, sessionUuid, started, duration_s};
    if (request.quiet) {
        // The caller prints.
    } else if (p.isSet("json")) {
        printJson(resultJson(run, compensated, truth));
    } else {
        printLine(resultText(run, compensated, calibrationName, truth));
    }
    if (!storeError.isEmpty()) return failure("find", storeError);
    if (!run.result.valid)
        return failure("find", QStringLiteral("no azimuth: %1").arg(QString::fromStdString(run.result.problem)));
    return 0;
}

}  // namespace nf::cli
