// The PDF report: QTextDocument (HTML) printed by QPdfWriter, plots drawn with QPainter.
#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QPainterPath>
#include <QTextDocument>
#include <QUrl>

#include <algorithm>
#include <cmath>

#include "app/report/pdf_document.h"
#include "app/report/report.h"
#include "core/constants.h"
#include "core/units.h"

namespace nf::report {
namespace {

using units::AngleUnit;

// The report's texts, in the translation context "nf::report::Pdf" (a class that only declares
// tr(), so that lupdate files the strings under that context): the PDF is written in the
// language of the installed translator, i.e. the UI language.
struct Pdf {
    Q_DECLARE_TR_FUNCTIONS(nf::report::Pdf)
};

// The session state as shown in the report; the archive keeps the English name as data.
QString stateText(archive::SessionState state) {
    switch (state) {
    case archive::SessionState::Running: return Pdf::tr("Running");
    case archive::SessionState::Done: return Pdf::tr("Done");
    case archive::SessionState::Failed: return Pdf::tr("Failed");
    case archive::SessionState::Aborted: return Pdf::tr("Aborted");
    case archive::SessionState::Interrupted: return Pdf::tr("Interrupted");
    }
    return archive::stateName(state);
}

QString esc(const QString& s) { return s.toHtmlEscaped(); }
QString angle(double rad, AngleUnit u, int d) { return QString::fromStdString(units::formatAngle(rad, u, d)); }

QString row(const QString& k, const QString& v) {
    return QStringLiteral("<tr><td class='k'>%1</td><td>%2</td></tr>").arg(esc(k), v);
}

// A line plot with an optional band; x in s, y in the unit given.
QImage plot(const QString& title, const QString& yUnit, const std::vector<double>& x, const std::vector<double>& y,
            const std::vector<double>& band) {
    QImage img(1400, 500, QImage::Format_RGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF area(110, 50, 1260, 390);
    p.setPen(QPen(Qt::black, 2));
    p.drawRect(area);
    QFont f = p.font();
    f.setPixelSize(26);
    p.setFont(f);
    p.drawText(QRectF(0, 5, img.width(), 40), Qt::AlignCenter, title);
    if (x.size() < 2) return img;
    double y0 = 1e300, y1 = -1e300;
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double b = band.empty() ? 0.0 : band[i];
        y0 = std::min(y0, y[i] - b);
        y1 = std::max(y1, y[i] + b);
    }
    if (!(y1 > y0)) y1 = y0 + 1;
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad;
    y1 += pad;
    const double x0 = x.front(), x1 = x.back() > x0 ? x.back() : x0 + 1;
    auto px = [&](double v) { return area.left() + (v - x0) / (x1 - x0) * area.width(); };
    auto py = [&](double v) { return area.bottom() - (v - y0) / (y1 - y0) * area.height(); };
    if (!band.empty()) {
        QPainterPath path;
        path.moveTo(px(x[0]), py(y[0] + band[0]));
        for (std::size_t i = 1; i < x.size(); ++i) path.lineTo(px(x[i]), py(y[i] + band[i]));
        for (std::size_t i = x.size(); i-- > 0;) path.lineTo(px(x[i]), py(y[i] - band[i]));
        path.closeSubpath();
        p.fillPath(path, QColor(120, 160, 230, 90));
    }
    p.setPen(QPen(QColor(20, 60, 160), 3));
    QPainterPath line;
    line.moveTo(px(x[0]), py(y[0]));
    for (std::size_t i = 1; i < x.size(); ++i) line.lineTo(px(x[i]), py(y[i]));
    p.drawPath(line);
    p.setPen(Qt::black);
    f.setPixelSize(22);
    p.setFont(f);
    p.drawText(QRectF(0, area.top() - 12, area.left() - 8, 24), Qt::AlignRight, QString::number(y1, 'f', 1));
    p.drawText(QRectF(0, area.bottom() - 12, area.left() - 8, 24), Qt::AlignRight, QString::number(y0, 'f', 1));
    p.drawText(QRectF(0, area.center().y() - 12, area.left() - 8, 24), Qt::AlignRight, yUnit);
    p.drawText(QRectF(area.left(), area.bottom() + 6, 300, 30), Qt::AlignLeft, QString::number(x0, 'f', 0) + " s");
    p.drawText(QRectF(area.right() - 300, area.bottom() + 6, 300, 30), Qt::AlignRight,
               QString::number(x1, 'f', 0) + " s");
    return img;
}

QString imageTag(QTextDocument& doc, const QImage& img, const QString& name) {
    doc.addResource(QTextDocument::ImageResource, QUrl(name), img);
    return QStringLiteral("<p><img src='%1' width='640'></p>").arg(name);
}

QString resultRows(const archive::ResultRecord& r) {
    QString h;
    h += row(Pdf::tr("Azimuth"),
             QStringLiteral("<b>%1 ± %2</b>")
                 .arg(angle(r.azimuth_rad, AngleUnit::Degrees, 5), angle(r.sigma_rad, AngleUnit::Arcsec, 1)));
    h += row(QString(), QStringLiteral("%1 &nbsp; %2 mil &nbsp; %3 gon &nbsp; %4")
                            .arg(angle(r.azimuth_rad, AngleUnit::Dms, 1))
                            .arg(units::radToMil(r.azimuth_rad), 0, 'f', 2)
                            .arg(units::radToGon(r.azimuth_rad), 0, 'f', 4)
                            .arg(angle(r.azimuth_rad, AngleUnit::Mil6000, 2)));
    h += row(Pdf::tr("Compensated"), r.compensated ? Pdf::tr("yes") : Pdf::tr("no"));
    if (r.uncompensatedAzimuth_rad)
        h += row(Pdf::tr("Uncompensated"),
                 QStringLiteral("%1 ± %2").arg(angle(*r.uncompensatedAzimuth_rad, AngleUnit::Degrees, 5),
                                               angle(r.uncompensatedSigma_rad.value_or(0), AngleUnit::Arcsec, 1)));
    h += row(Pdf::tr("Earth-rate ratio"), QString::number(r.earthRateRatio, 'f', 4));
    h += row(Pdf::tr("Residual RMS"), Pdf::tr("%1″ per sample").arg(units::radToArcsec(r.residualRms_rad), 0, 'f', 3));
    h += row(Pdf::tr("Samples / turns"), QStringLiteral("%1 / %2").arg(r.samples).arg(r.turns, 0, 'f', 2));
    h += row(Pdf::tr("Dropped samples"), QString::number(r.droppedSamples));
    h += row(Pdf::tr("Rate stability"), QStringLiteral("%1 %").arg(100.0 * r.rateStability, 0, 'f', 3));
    h += row(Pdf::tr("Level tilt"), angle(r.tilt_rad, AngleUnit::Arcsec, 1));
    return h;
}

// Each check with its mark in words (and colour), so that a red figure is not printed plainly
// and the text layer says it too.
QString qualityRows(const QList<QaMark>& marks) {
    if (marks.isEmpty()) return {};
    QString h = row(Pdf::tr("Quality checks"), QString());
    for (const QaMark& m : marks) {
        QString mark;
        const char* colour = "#444444";
        switch (m.level) {
        case QaMark::Level::Pass:
            mark = Pdf::tr("✓ pass");
            colour = "#2e7d32";
            break;
        case QaMark::Level::Warning:
            mark = Pdf::tr("⚠ warning");
            colour = "#b26a00";
            break;
        case QaMark::Level::Fail:
            mark = Pdf::tr("✗ fail");
            colour = "#b00020";
            break;
        case QaMark::Level::Unknown: mark = Pdf::tr("not judged"); break;
        }
        h += row(m.title, QStringLiteral("%1 &nbsp; <span style='color:%2'><b>%3</b></span>")
                              .arg(esc(m.value), QLatin1String(colour), esc(mark)));
    }
    return h;
}

// A device profile by name and hash, so that the exact file can be told again later.
QString profileText(const archive::ProfileIdentity& p, const QString& builtin) {
    return p.isEmpty() ? builtin : Pdf::tr("%1 (SHA-256 %2)").arg(esc(p.name), esc(p.sha256));
}

// The calibration a result was computed with: a reprocess names its own in its options
// ("calibration", "calibration_file"); a live result used the session's.
QString calibrationText(const archive::SessionRecord& s, const QList<archive::ResultRecord>& results) {
    const auto fromSession = [&s] {
        return esc(s.calibration.name) + QStringLiteral(" (SHA-256 ") + s.calibration.sha256.left(12) +
               QStringLiteral("…)");
    };
    if (!results.isEmpty() && results.last().compensated) {
        const QJsonObject opts = QJsonDocument::fromJson(results.last().optionsJson.toUtf8()).object();
        const QString name = opts.value(QLatin1String("calibration")).toString();
        if (!name.isEmpty() && name != s.calibration.name)
            return Pdf::tr("%1 (used by the reprocessed result)").arg(esc(name));
        if (!s.calibration.sha256.isEmpty()) return fromSession();
        if (opts.value(QLatin1String("calibration_file")).isObject()) return Pdf::tr("stored with the result");
    }
    // The session was planned with a calibration (an aborted one has no result to show it).
    if (!s.calibration.sha256.isEmpty()) return fromSession();
    return s.plan.compensation ? Pdf::tr("requested, but none was recorded") : Pdf::tr("none");
}

QString sessionSection(QTextDocument& doc, const ReportSession& rs, int index) {
    const archive::SessionRecord& s = rs.session;
    // An empty site name leaves no dangling dash.
    QString h = s.siteName.trimmed().isEmpty()
                    ? QStringLiteral("<h2>%1 %2</h2><table>").arg(Pdf::tr("Session"), QString::number(s.id))
                    : QStringLiteral("<h2>%1 %2 — %3</h2><table>")
                          .arg(Pdf::tr("Session"), QString::number(s.id), esc(s.siteName));
    h += row(Pdf::tr("Date (UTC)"), esc(s.createdUtc.toString("yyyy-MM-dd HH:mm:ss")));
    h += row(Pdf::tr("State"),
             esc(stateText(s.state)) + (s.failureReason.isEmpty() ? QString() : " — " + esc(s.failureReason)));
    h += row(Pdf::tr("Station"), esc(s.stationId));
    h += row(Pdf::tr("Operator"), esc(s.operatorName));
    h += row(Pdf::tr("Latitude"), QString::fromStdString(units::formatLatitude(s.latitude_rad, 1)));
    h += row(Pdf::tr("Instrument"), Pdf::tr("θ = %1, Q = %2″/pulse, %3 Hz, %4 counts/turn")
                                        .arg(angle(s.instrument.tilt_rad, AngleUnit::Degrees, 3))
                                        .arg(units::radToArcsec(s.instrument.scale_factor_rad), 0, 'f', 4)
                                        .arg(s.instrument.sample_rate_hz, 0, 'f', 0)
                                        .arg(s.instrument.counts_per_turn));
    h += row(Pdf::tr("Devices"), esc(s.turntableIdentity) + " / " + esc(s.boardIdentity));
    h += row(Pdf::tr("Board frame profile"), profileText(s.gyroProfile, Pdf::tr("built-in frame")));
    h += row(Pdf::tr("Turntable profile"), profileText(s.turntableProfile, Pdf::tr("built-in line protocol")));
    h += row(Pdf::tr("Calibration"), calibrationText(s, rs.results));
    h += row(Pdf::tr("Plan"), Pdf::tr("%1 s at %2 °/s%3%4%5")
                                  .arg(s.plan.duration_s, 0, 'f', 0)
                                  .arg(units::radToDeg(s.plan.tableRate_rad_s) * s.plan.direction, 0, 'f', 2)
                                  .arg(s.plan.reversal ? Pdf::tr(", reversal") : QString())
                                  .arg(s.plan.wholeTurns ? Pdf::tr(", whole turns") : QString())
                                  .arg(s.plan.compensation ? Pdf::tr(", compensated") : QString()));
    if (!s.notes.isEmpty()) h += row(Pdf::tr("Notes"), esc(s.notes));
    if (!rs.results.isEmpty()) h += resultRows(rs.results.last());
    if (rs.harmonics && rs.harmonics->tested)
        h += row(Pdf::tr("Turntable harmonics"),
                 rs.harmonics->significant
                     ? Pdf::tr("<b>detected</b>: k = %1, %2 — an uncalibrated turntable; σ does not include it")
                           .arg(rs.harmonics->strongestOrder)
                           .arg(angle(rs.harmonics->strongestAmplitude_rad, AngleUnit::Arcsec, 2))
                     : Pdf::tr("none detected"));
    h += qualityRows(rs.quality);
    h += "</table>";
    if (rs.convergence.size() >= 2) {
        const double final = rs.convergence.back()[1];
        const double finalSigma = rs.convergence.back()[2];
        std::vector<double> t, y, b;
        for (const auto& c : rs.convergence) {
            // The first seconds, before a turn is complete, would squash the rest of the plot.
            if (c[2] > 10.0 * finalSigma) continue;
            t.push_back(c[0]);
            y.push_back(units::radToArcsec(units::wrapPi(c[1] - final)));
            b.push_back(units::radToArcsec(c[2]));
        }
        h += imageTag(doc, plot(Pdf::tr("Azimuth convergence (minus final, ±1σ)"), "″", t, y, b),
                      QStringLiteral("conv%1.png").arg(index));
    }
    if (rs.residuals.size() >= 2) {
        std::vector<double> t, y;
        for (const auto& r : rs.residuals) {
            t.push_back(r[0]);
            y.push_back(units::radPerSecToDegPerHour(r[1]));
        }
        h += imageTag(doc, plot(Pdf::tr("Residual rate"), "°/h", t, y, {}), QStringLiteral("res%1.png").arg(index));
    }
    return h;
}

}  // namespace

QString writePdf(const QString& path, const QList<ReportSession>& sessions) {
    if (sessions.isEmpty()) return QStringLiteral("no session to report");
    QTextDocument doc;
    setReportFonts(doc);
    doc.setDefaultStyleSheet(
        "td.k { color: #444; padding-right: 12px; } h1 { font-size: 18pt; } h2 { font-size: 13pt; }");
    QString html = QStringLiteral("<h1>%1</h1><p>%2 %3</p>")
                       .arg(Pdf::tr("North-finding report"), Pdf::tr("Generated"),
                            QDateTime::currentDateTimeUtc().toString("yyyy-MM-dd HH:mm 'UTC'"));
    if (sessions.size() > 1) {
        const Repeatability r = repeatability(sessions);
        html +=
            QStringLiteral(
                "<h2>%1</h2><table border='1' cellpadding='3' "
                "cellspacing='0'><tr><th>%2</th><th>%3</th><th>%4</th><th>%5</th></tr>")
                .arg(Pdf::tr("Repeatability"), Pdf::tr("Session"), Pdf::tr("Date"), Pdf::tr("Azimuth"), Pdf::tr("1σ"));
        for (const ReportSession& s : sessions) {
            if (s.results.isEmpty()) continue;
            html += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td><td>%4</td></tr>")
                        .arg(s.session.id)
                        .arg(s.session.createdUtc.toString("yyyy-MM-dd HH:mm"))
                        .arg(angle(s.results.last().azimuth_rad, AngleUnit::Degrees, 5))
                        .arg(angle(s.results.last().sigma_rad, AngleUnit::Arcsec, 1));
        }
        html += QStringLiteral("</table><p>%1: %2 &nbsp; %3: %4 &nbsp; %5: %6 &nbsp; (n = %7)</p>")
                    .arg(Pdf::tr("Mean"), angle(r.mean_rad, AngleUnit::Degrees, 5), Pdf::tr("Std"),
                         angle(r.std_rad, AngleUnit::Arcsec, 1), Pdf::tr("Spread"),
                         angle(r.spread_rad, AngleUnit::Arcsec, 1))
                    .arg(r.sessions);
    }
    for (int i = 0; i < sessions.size(); ++i) html += sessionSection(doc, sessions[i], i);
    doc.setHtml(html);

    return printPdf(doc, Pdf::tr("North-finding report"), path);
}

}  // namespace nf::report
