#include "app/station/reprocess.h"

#include "app/presentation/quality_of_record.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/archive/result_from_find.h"
#include "core/calibration_file.h"
#include "core/epoch_builder.h"
#include "core/find_pipeline.h"
#include "core/increment_guard.h"
#include "core/residuals.h"
#include "core/units.h"

namespace nf::op {
namespace {

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

// The series as a calibration file's JSON (arcsec, rounded to 1e-9"), and that text read
// back: a reprocess uses the read-back series, so that its result and the plots recomputed
// later from the stored options use exactly the same coefficients.
QString seriesRoundTrip(const HarmonicSeries& series, QJsonObject& file, HarmonicSeries& used) {
    Calibration cal;
    cal.series = series;
    const std::string text = calibrationToJson(cal);
    Calibration back;
    if (std::string e = parseCalibration(text, back); !e.empty())
        return QStringLiteral("the calibration cannot be used: %1").arg(fromStd(e));
    file = QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
    used = back.series;
    return {};
}

// The epochs as the live session formed them: counters differenced, impossible increments
// refused (the same guard as live and file sessions).
std::vector<Epoch> epochsOf(const archive::SessionRecord& session, std::span<const Sample> samples,
                            LinkGapStats* link = nullptr) {
    EpochBuilder builder(session.instrument.counts_per_turn);
    std::vector<Epoch> epochs = builder.convert(samples);
    IncrementGuard guard(session.instrument);
    guard.apply(epochs);
    if (link) {
        *link = builder.stats();
        link->implausible = guard.refused();
    }
    return epochs;
}

}  // namespace

QString storedCalibration(const archive::SessionRecord& session, HarmonicSeries& out) {
    out = HarmonicSeries();
    if (session.calibration.json.isEmpty()) return {};
    Calibration cal;
    if (std::string e = parseCalibration(session.calibration.json.toStdString(), cal); !e.empty())
        return QStringLiteral("session %1: its stored calibration '%2' is unreadable: %3")
            .arg(session.id)
            .arg(session.calibration.name, fromStd(e));
    out = cal.series;
    return {};
}

QString setupOf(const archive::SessionRecord& session, const archive::ResultRecord& result, ResultSetup& out) {
    const QJsonObject opts = QJsonDocument::fromJson(result.optionsJson.toUtf8()).object();
    ResultSetup s;
    s.site.name = session.siteName.toStdString();
    s.site.latitude_rad = opts.contains(QLatin1String("latitude_deg"))
                              ? units::degToRad(opts.value(QLatin1String("latitude_deg")).toDouble())
                              : session.latitude_rad;
    s.options.wholeTurns = opts.value(QLatin1String("whole_turns")).toBool(session.plan.wholeTurns);
    s.options.biasTerm = opts.value(QLatin1String("bias_term")).toBool(true);
    s.options.driftTerm = opts.value(QLatin1String("drift_term")).toBool(false);
    s.options.fallbackArw_rad_sqrt_s =
        opts.contains(QLatin1String("fallback_arw_deg_sqrt_h"))
            ? units::degPerSqrtHourToRadPerSqrtSec(opts.value(QLatin1String("fallback_arw_deg_sqrt_h")).toDouble())
            : session.instrument.arw_rad_sqrt_s;
    if (result.compensated) {
        if (opts.value(QLatin1String("calibration_file")).isObject()) {
            Calibration cal;
            const QByteArray text = QJsonDocument(opts.value(QLatin1String("calibration_file")).toObject()).toJson();
            if (std::string e = parseCalibration(text.toStdString(), cal); !e.empty())
                return QStringLiteral("result %1: its calibration is unreadable: %2").arg(result.id).arg(fromStd(e));
            s.options.compensation = cal.series;
        } else {
            if (QString e = storedCalibration(session, s.options.compensation); !e.isEmpty()) return e;
            if (s.options.compensation.empty())
                return QStringLiteral("result %1 is compensated, but session %2 has no stored calibration")
                    .arg(result.id)
                    .arg(session.id);
        }
    }
    out = std::move(s);
    return {};
}

QString reprocess(archive::Archive& archive, qint64 sessionId, const ReprocessOptions& options,
                  ReprocessOutcome* outcome) {
    const auto session = archive.session(sessionId);
    if (!session) return archive.lastError();
    Site site;
    site.name = session->siteName.toStdString();
    site.latitude_rad = options.latitude_rad.value_or(session->latitude_rad);
    if (std::string e = validate(site); !e.empty()) return QStringLiteral("reprocess: %1").arg(fromStd(e));

    EstimatorOptions o;
    o.wholeTurns = options.wholeTurns;
    o.biasTerm = options.biasTerm;
    o.driftTerm = options.driftTerm;
    o.fallbackArw_rad_sqrt_s = options.fallbackArw_rad_sqrt_s.value_or(session->instrument.arw_rad_sqrt_s);
    if (!(o.fallbackArw_rad_sqrt_s >= 0) || !std::isfinite(o.fallbackArw_rad_sqrt_s))
        return QStringLiteral("reprocess: the fallback ARW must be a non-negative number");
    QJsonObject opts{{QStringLiteral("whole_turns"), o.wholeTurns},
                     {QStringLiteral("bias_term"), o.biasTerm},
                     {QStringLiteral("drift_term"), o.driftTerm},
                     {QStringLiteral("latitude_deg"), units::radToDeg(site.latitude_rad)}};
    if (options.fallbackArw_rad_sqrt_s)
        opts[QStringLiteral("fallback_arw_deg_sqrt_h")] =
            units::radPerSqrtSecToDegPerSqrtHour(o.fallbackArw_rad_sqrt_s);
    if (!options.compensation.empty()) {
        if (std::string e = options.compensation.validate(); !e.empty())
            return QStringLiteral("reprocess: the calibration is invalid: %1").arg(fromStd(e));
        QJsonObject file;
        if (QString e = seriesRoundTrip(options.compensation, file, o.compensation); !e.isEmpty())
            return QStringLiteral("reprocess: %1").arg(e);
        opts[QStringLiteral("calibration")] = options.calibrationName;
        opts[QStringLiteral("calibration_file")] = file;
    }

    std::vector<Sample> samples;
    if (QString e = archive.readSamples(sessionId, samples); !e.isEmpty()) return e;
    if (samples.size() < 2) return QStringLiteral("session %1 has no raw samples to reprocess").arg(sessionId);
    LinkGapStats link;
    const std::vector<Epoch> epochs = epochsOf(*session, samples, &link);
    const qint64 dropped = static_cast<qint64>(link.dropped);
    PipelineRun run = runFinder(epochs, site, session->instrument, o);
    run.link = link;
    gateRun(run, site, session->instrument, options.quality);
    if (!run.result.valid)
        return QStringLiteral("session %1: no azimuth: %2").arg(sessionId).arg(fromStd(run.result.problem));

    // The table-rate stability is a property of the data, not of the options: keep the
    // figure the session's latest result measured.
    const QList<archive::ResultRecord> earlier = archive.results(sessionId);
    const double rateStability = earlier.isEmpty() ? 0.0 : earlier.last().rateStability;
    const bool compensated = !o.compensation.empty();
    archive::ResultRecord record = archive::toResult(
        run.result, compensated, run.uncompensated, dropped, rateStability, QStringLiteral("reprocess"),
        QString::fromUtf8(QJsonDocument(opts).toJson(QJsonDocument::Compact)));
    record.tilt_rad = archive::meanTilt(samples);
    const qint64 rid = archive.addResult(sessionId, record);
    if (rid <= 0) return archive.lastError();
    if (outcome) {
        record.id = rid;
        record.sessionId = sessionId;
        outcome->resultId = rid;
        outcome->record = record;
        outcome->result = run.result;
    }
    return {};
}

QString computePlots(const archive::SessionRecord& session, const archive::ResultRecord& result,
                     std::span<const Sample> samples, report::ReportSession& out) {
    out.convergence.clear();
    out.residuals.clear();
    if (samples.size() < 2) return QStringLiteral("session %1 has no raw samples").arg(session.id);
    ResultSetup setup;
    if (QString e = setupOf(session, result, setup); !e.isEmpty()) return e;
    const std::vector<Epoch> epochs = epochsOf(session, samples);
    if (epochs.size() < 2) return QStringLiteral("session %1 has too few samples for plots").arg(session.id);

    // Streaming estimate fed in about 200 steps: each step's result is a convergence point,
    // and the last one is the batch estimate over all the data (streaming equals batch).
    Estimator est(setup.site, session.instrument, setup.options);
    const double t0 = epochs.front().time_s;
    const double step = std::max(1.0, (epochs.back().time_s - t0) / 200.0);
    double next = t0 + step;
    std::size_t from = 0;
    for (std::size_t i = 0; i < epochs.size(); ++i) {
        if (epochs[i].time_s < next && i + 1 < epochs.size()) continue;
        est.add(std::span<const Epoch>(epochs.data() + from, i + 1 - from));
        from = i + 1;
        next += step;
        const FindResult r = est.result();
        if (r.valid) out.convergence.push_back({epochs[i].time_s - t0, r.azimuth_rad, r.sigma_rad});
    }
    const FindResult final = est.result();
    if (!final.valid) {
        out.convergence.clear();
        return QStringLiteral("session %1: no azimuth: %2").arg(session.id).arg(fromStd(final.problem));
    }
    ResidualSeries series(setup.site, session.instrument, setup.options, final, t0,
                          std::max(1, static_cast<int>(std::lround(session.instrument.sample_rate_hz))));
    series.add(epochs);
    for (const ResidualPoint& pt : series.points()) out.residuals.push_back({pt.time_s - t0, pt.residual_rad_s});
    TurntableHarmonicsTest harmonics(session.instrument, setup.site, setup.options.compensation);
    harmonics.add(epochs);
    out.harmonics = harmonics.result();
    return {};
}

QString loadReportSession(archive::Archive& archive, qint64 sessionId, bool withPlots, report::ReportSession& out,
                          QString* plotProblem) {
    const auto session = archive.session(sessionId);
    if (!session) return archive.lastError();
    report::ReportSession rs;
    rs.session = *session;
    rs.results = archive.results(sessionId);
    if (!archive.lastError().isEmpty()) return archive.lastError();
    if (!rs.results.isEmpty()) rs.quality = qaMarks(qualityChecks(rs.session, rs.results.last()));
    QString problem;
    if (withPlots) {
        if (rs.results.isEmpty()) {
            problem = QStringLiteral("session %1 has no result").arg(sessionId);
        } else {
            std::vector<Sample> samples;
            problem = archive.readSamples(sessionId, samples);
            if (problem.isEmpty()) problem = computePlots(rs.session, rs.results.last(), samples, rs);
        }
    }
    if (plotProblem) *plotProblem = problem;
    out = std::move(rs);
    return {};
}

}  // namespace nf::op
