// The file is read once, here, so that the bytes hashed for the archive's identity are the
// bytes parsed; core does the parsing and fitting (and owns the message wording after the
// "calibration file/curve "<path>": " prefix).
#include "app/station/calibration_loader.h"

#include <QFile>
#include <QFileInfo>

#include <cmath>

#include "app/archive/archive.h"
#include "core/analysis.h"
#include "core/constants.h"
#include "core/params.h"
#include "core/units.h"

namespace nf::op {
namespace {

constexpr qint64 kMaxJsonBytes = qint64{1} << 20;  // the calibration file's own limit
constexpr qint64 kMaxCsvBytes = qint64{16} << 20;  // the curve file's limit (harmonic_curve_fit.h)

// Reads at most limit + 1 bytes: a FIFO or a growing file reports no honest size.
QString readBytes(const QString& path, const QString& what, qint64 limit, QByteArray& bytes) {
    const QFileInfo info(path);
    if (!info.exists()) return QStringLiteral("cannot read %1: no such file").arg(what);
    if (info.isDir()) return QStringLiteral("cannot read %1: it is a directory").arg(what);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return QStringLiteral("cannot read %1: %2").arg(what, file.errorString());
    bytes = file.read(limit + 1);
    if (file.error() != QFileDevice::NoError) return QStringLiteral("cannot read %1: %2").arg(what, file.errorString());
    if (bytes.size() > limit) return QStringLiteral("cannot read %1: larger than %2 MiB").arg(what).arg(limit >> 20);
    return {};
}

bool looksLikeJson(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("json")) return true;
    if (suffix == QLatin1String("csv")) return false;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return true;  // the JSON reader gives the error message
    const QByteArray head = file.read(256).trimmed();
    return head.startsWith('{');
}

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

nf::archive::CalibrationIdentity LoadedCalibration::identity() const { return {name, sha256, json}; }

QString loadCalibration(const QString& path, int csvOrder, LoadedCalibration& out) {
    LoadedCalibration loaded;
    loaded.path = path;
    const QString fileName = QFileInfo(path).fileName();
    QByteArray bytes;
    if (looksLikeJson(path)) {
        const QString what = QStringLiteral("calibration file \"%1\"").arg(path);
        if (QString e = readBytes(path, what, kMaxJsonBytes, bytes); !e.isEmpty()) return e;
        if (std::string e = nf::parseCalibration(bytes.toStdString(), loaded.cal); !e.empty())
            return what + QStringLiteral(": ") + fromStd(e);
        loaded.sourceKind = QStringLiteral("json");
        loaded.json = QString::fromUtf8(bytes);
    } else {
        const QString what = QStringLiteral("calibration curve \"%1\"").arg(path);
        if (QString e = readBytes(path, what, kMaxCsvBytes, bytes); !e.isEmpty()) return e;
        nf::CurveCalibration curve;
        if (std::string e = nf::curveCsvToCalibration(bytes.toStdString(), csvOrder, fileName.toStdString(), curve);
            !e.empty())
            return what + QStringLiteral(": ") + fromStd(e);
        loaded.cal = std::move(curve.calibration);
        loaded.fit = std::move(curve.quality);
        loaded.points = std::move(curve.points);
        loaded.sourceKind = QStringLiteral("csv");
        loaded.json = fromStd(nf::calibrationToJson(loaded.cal));
    }
    loaded.name = loaded.cal.turntable.empty() ? fileName : fromStd(loaded.cal.turntable);
    loaded.sha256 = nf::archive::Archive::sha256Hex(bytes);
    out = std::move(loaded);
    return {};
}

QList<QPointF> errorCurvePoints(const nf::HarmonicSeries& series, int points) {
    QList<QPointF> curve;
    if (points < 2) return curve;
    curve.reserve(points);
    for (int i = 0; i < points; ++i) {
        const double deg = 360.0 * i / (points - 1);
        curve.append(QPointF(deg, nf::units::radToArcsec(series(nf::units::degToRad(deg)))));
    }
    return curve;
}

QList<QPointF> measuredPoints(const LoadedCalibration& loaded) {
    QList<QPointF> pts;
    pts.reserve(static_cast<qsizetype>(loaded.points.size()));
    for (const nf::CurvePoint& p : loaded.points)
        pts.append(
            QPointF(nf::units::radToDeg(nf::units::wrapTwoPi(p.angle_rad)), nf::units::radToArcsec(p.error_rad)));
    return pts;
}

std::vector<HarmonicRow> harmonicRows(const LoadedCalibration& loaded) {
    using nf::units::radToArcsec;
    // A fitted file (CSV now, or an in-situ calibration saved earlier) carries its standard errors.
    const std::vector<nf::HarmonicSigma>& sigmas = loaded.cal.sigmas;
    std::vector<HarmonicRow> rows;
    for (const nf::Harmonic& h : loaded.cal.series.harmonics()) {
        HarmonicRow r;
        r.k = h.k;
        r.sin_arcsec = radToArcsec(h.sin);
        r.cos_arcsec = radToArcsec(h.cos);
        double amplitude = 0.0, psi = 0.0;
        loaded.cal.series.amplitudePhase(h.k, amplitude, psi);
        r.amplitude_arcsec = radToArcsec(amplitude);
        r.phase_deg = nf::units::radToDeg(nf::units::wrapTwoPi(psi));
        for (const nf::HarmonicSigma& s : sigmas) {
            if (s.k != h.k) continue;
            r.sinSigma_arcsec = radToArcsec(s.sin);
            r.cosSigma_arcsec = radToArcsec(s.cos);
        }
        rows.push_back(r);
    }
    return rows;
}

QString predictBias(const nf::HarmonicSeries& series, double latitude, double tilt, double rate, BiasUnit unit,
                    BiasPrediction& out, int points) {
    nf::Site site;
    site.latitude_rad = latitude;
    if (std::string e = nf::validate(site); !e.empty()) return fromStd(e);
    nf::Instrument instrument;  // defaults, except what the prediction depends on
    instrument.tilt_rad = tilt;
    instrument.table_rate_rad_s = std::fabs(rate);
    if (std::string e = nf::validate(instrument); !e.empty()) return fromStd(e);
    if (points < 2) return QStringLiteral("points: at least 2 needed (found %1)").arg(points);

    // biasCurve spreads its points over [0, 360); the closing point at 360 deg repeats the
    // first so the plot spans the whole turn.
    const std::vector<nf::BiasPoint> curve = nf::biasCurve(series, latitude, tilt, rate, points - 1);
    BiasPrediction prediction;
    prediction.curve.reserve(points);
    const auto y = [unit](double rad) {
        return unit == BiasUnit::Degrees ? nf::units::radToDeg(rad) : nf::units::radToArcsec(rad);
    };
    for (const nf::BiasPoint& p : curve)
        prediction.curve.append(QPointF(nf::units::radToDeg(p.azimuth_rad), y(p.analytic_rad)));
    prediction.curve.append(QPointF(360.0, prediction.curve.front().y()));
    prediction.maxBias_rad = nf::predictedMaxBias(series, latitude, tilt, rate);
    out = std::move(prediction);
    return {};
}

}  // namespace nf::op
