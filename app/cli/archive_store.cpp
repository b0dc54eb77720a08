#include "archive_store.h"

#include <cmath>

#include "cli_common.h"

namespace nf::cli {

void openArchive(archive::Archive& a, const QString& path) {
    const QString p = path.isEmpty() ? archive::Archive::defaultPath() : path;
    if (QString e = a.open(p); !e.isEmpty()) throw UsageError{QStringLiteral("--archive: %1").arg(e)};
    a.recoverInterrupted();
}

archive::ResultRecord toResult(const FindResult& r, bool compensated, const std::optional<FindResult>& uncompensated,
                               qint64 dropped, double rateStability, const QString& label, const QString& optionsJson) {
    archive::ResultRecord out;
    out.label = label;
    out.optionsJson = optionsJson;
    out.compensated = compensated;
    out.azimuth_rad = r.azimuth_rad;
    out.sigma_rad = r.sigma_rad;
    out.earthRateRatio = r.earthRateRatio;
    out.residualRms_rad = r.residualRms_rad;
    out.samples = static_cast<qint64>(r.samples);
    out.turns = r.turns;
    out.droppedSamples = dropped;
    out.rateStability = rateStability;
    if (compensated && uncompensated && uncompensated->valid) {
        out.uncompensatedAzimuth_rad = uncompensated->azimuth_rad;
        out.uncompensatedSigma_rad = uncompensated->sigma_rad;
    }
    return out;
}

double meanTilt(std::span<const Sample> samples) {
    if (samples.empty()) return 0.0;
    double x = 0.0, y = 0.0;
    for (const Sample& s : samples) {
        x += static_cast<double>(s.tilt_x_rad);
        y += static_cast<double>(s.tilt_y_rad);
    }
    return std::hypot(x, y) / static_cast<double>(samples.size());
}

QString storeRun(archive::Archive& a, const StoredRun& run, std::span<const Sample> samples, qint64* id) {
    const qint64 sid = a.createSession(run.session);
    if (sid <= 0) return a.lastError();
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
    if (QString e = a.finishSession(sid, run.state, run.reason); !e.isEmpty()) return e;
    if (id) *id = sid;
    return {};
}

}  // namespace nf::cli
