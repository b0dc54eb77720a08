// northfinder-cli characterize FILE... : the gyro's Allan deviation and its fitted noise
// figures (ARW, bias instability, rate random walk) from binary recordings, static or on the
// turning table. Several files are joined end to end (app/station/gyro_characterisation.h,
// shared with the GUI's Tools > Characterise gyro).
#include <QCommandLineParser>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonObject>
#include <QPainter>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/station/gyro_characterisation.h"
#include "cli_common.h"
#include "commands.h"
#include "core/allan_deviation.h"
#include "core/units.h"

namespace nf::cli {
namespace {

constexpr double kDegPerHour = std::numbers::pi / 180.0 / 3600.0;  // rad/s per deg/h

QJsonObject figureJson(const NoiseFigure& f, double unit) {
    QJsonObject o;
    o["value"] = f.value / unit;
    o["low"] = f.low / unit;
    o["high"] = f.high / unit;
    o["resolved"] = f.resolved;
    return o;
}

// The log-log plot as polylines in pixels, drawn either as SVG text or with QPainter.
struct PlotGeometry {
    int width = 800, height = 560, left = 80, right = 20, top = 20, bottom = 60;
    double lx0 = 0, lx1 = 1, ly0 = 0, ly1 = 1;  // decades shown
    double x(double tau) const { return left + (std::log10(tau) - lx0) / (lx1 - lx0) * (width - left - right); }
    double y(double v) const { return top + (ly1 - std::log10(v)) / (ly1 - ly0) * (height - top - bottom); }
};

struct Line {
    std::vector<QPointF> points;
    QColor color;
    bool dashed = false;
};

std::vector<Line> plotLines(const std::vector<AllanPoint>& pts, const AllanFit& fit, PlotGeometry& g) {
    double vmin = 1e300, vmax = 0;
    for (const AllanPoint& p : pts) {
        vmin = std::min(vmin, p.low_rad_s / kDegPerHour);
        vmax = std::max(vmax, p.high_rad_s / kDegPerHour);
    }
    g.lx0 = std::floor(std::log10(pts.front().tau_s));
    g.lx1 = std::ceil(std::log10(pts.back().tau_s));
    g.ly0 = std::floor(std::log10(std::max(vmin, 1e-12)));
    g.ly1 = std::ceil(std::log10(std::max(vmax, 1e-12)));
    if (g.lx1 <= g.lx0) g.lx1 = g.lx0 + 1;
    if (g.ly1 <= g.ly0) g.ly1 = g.ly0 + 1;
    std::vector<Line> lines;
    Line adev{{}, QColor(0, 70, 160)}, low{{}, QColor(120, 150, 210), true}, high{{}, QColor(120, 150, 210), true};
    for (const AllanPoint& p : pts) {
        adev.points.emplace_back(g.x(p.tau_s), g.y(p.adev_rad_s / kDegPerHour));
        low.points.emplace_back(g.x(p.tau_s), g.y(std::max(p.low_rad_s, 1e-300) / kDegPerHour));
        high.points.emplace_back(g.x(p.tau_s), g.y(p.high_rad_s / kDegPerHour));
    }
    lines.push_back(low);
    lines.push_back(high);
    lines.push_back(adev);
    auto term = [&](op::AllanTerm t, QColor c) {
        Line l{{}, c, true};
        for (double e = g.lx0; e <= g.lx1 + 1e-9; e += 0.05) {
            const double tau = std::pow(10.0, e), v = op::fittedAllanTerm(t, fit, tau) / kDegPerHour;
            if (v > 0 && std::log10(v) >= g.ly0 && std::log10(v) <= g.ly1) l.points.emplace_back(g.x(tau), g.y(v));
        }
        if (l.points.size() > 1) lines.push_back(l);
    };
    term(op::AllanTerm::AngleRandomWalk, QColor(200, 60, 40));
    term(op::AllanTerm::BiasInstability, QColor(40, 150, 60));
    term(op::AllanTerm::RateRandomWalk, QColor(150, 60, 160));
    return lines;
}

QString writePlot(const QString& path, const std::vector<AllanPoint>& pts, const AllanFit& fit) {
    PlotGeometry g;
    const std::vector<Line> lines = plotLines(pts, fit, g);
    const bool svg = path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive);
    if (svg) {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return QStringLiteral("cannot write '%1'").arg(path);
        QTextStream s(&f);
        s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << g.width << "\" height=\"" << g.height << "\">\n";
        s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        for (double e = g.lx0; e <= g.lx1; ++e)
            s << "<line x1=\"" << g.x(std::pow(10, e)) << "\" y1=\"" << g.top << "\" x2=\"" << g.x(std::pow(10, e))
              << "\" y2=\"" << g.height - g.bottom << "\" stroke=\"#ddd\"/><text x=\"" << g.x(std::pow(10, e)) - 10
              << "\" y=\"" << g.height - g.bottom + 18 << "\" font-size=\"12\">1e" << e << "</text>\n";
        for (double e = g.ly0; e <= g.ly1; ++e)
            s << "<line x1=\"" << g.left << "\" y1=\"" << g.y(std::pow(10, e)) << "\" x2=\"" << g.width - g.right
              << "\" y2=\"" << g.y(std::pow(10, e)) << "\" stroke=\"#ddd\"/><text x=\"10\" y=\""
              << g.y(std::pow(10, e)) + 4 << "\" font-size=\"12\">1e" << e << "</text>\n";
        s << "<text x=\"" << g.width / 2 - 40 << "\" y=\"" << g.height - 15 << "\" font-size=\"13\">tau (s)</text>\n";
        s << "<text x=\"10\" y=\"14\" font-size=\"13\">Allan deviation (deg/h)</text>\n";
        for (const Line& l : lines) {
            s << "<polyline fill=\"none\" stroke=\"" << l.color.name() << "\" stroke-width=\"" << (l.dashed ? 1 : 2)
              << "\"" << (l.dashed ? " stroke-dasharray=\"5,4\"" : "") << " points=\"";
            for (const QPointF& p : l.points) s << p.x() << ',' << p.y() << ' ';
            s << "\"/>\n";
        }
        s << "</svg>\n";
        return {};
    }
    QImage image(g.width, g.height, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QColor(220, 220, 220));
    for (double e = g.lx0; e <= g.lx1; ++e)
        painter.drawLine(QPointF(g.x(std::pow(10, e)), g.top), QPointF(g.x(std::pow(10, e)), g.height - g.bottom));
    for (double e = g.ly0; e <= g.ly1; ++e)
        painter.drawLine(QPointF(g.left, g.y(std::pow(10, e))), QPointF(g.width - g.right, g.y(std::pow(10, e))));
    painter.setPen(Qt::black);
    for (double e = g.lx0; e <= g.lx1; ++e)
        painter.drawText(QPointF(g.x(std::pow(10, e)) - 10, g.height - g.bottom + 18), QStringLiteral("1e%1").arg(e));
    for (double e = g.ly0; e <= g.ly1; ++e)
        painter.drawText(QPointF(10, g.y(std::pow(10, e)) + 4), QStringLiteral("1e%1").arg(e));
    painter.drawText(QPointF(g.width / 2 - 40, g.height - 15), QStringLiteral("tau (s)"));
    painter.drawText(QPointF(10, 14), QStringLiteral("Allan deviation (deg/h)"));
    for (const Line& l : lines) {
        QPen pen(l.color, l.dashed ? 1 : 2);
        if (l.dashed) pen.setStyle(Qt::DashLine);
        painter.setPen(pen);
        painter.drawPolyline(l.points.data(), static_cast<int>(l.points.size()));
    }
    painter.end();
    if (!image.save(path)) return QStringLiteral("cannot write '%1' (use .png or .svg)").arg(path);
    return {};
}

}  // namespace

int runCharacterize(const QStringList& args) {
    QCommandLineParser p;
    addSiteOptions(p);
    p.addOption(QCommandLineOption(QStringLiteral("json"), QStringLiteral("Print the result as JSON.")));
    p.addOption(QCommandLineOption(QStringLiteral("plot"),
                                   QStringLiteral("Write the log-log Allan plot (.png or .svg)."),
                                   QStringLiteral("FILE")));
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Binary recordings (.nfr), static or turning."),
                            QStringLiteral("FILE..."));
    if (!parseOrHelp(p, QStringLiteral("characterize"), args,
                     QStringLiteral("Allan deviation of the gyro and its noise figures (IEEE 952/1431).")))
        return 0;
    const QStringList files = p.positionalArguments();
    if (files.isEmpty()) throw UsageError{QStringLiteral("give one or more .nfr recordings")};
    if (p.isSet("plot")) {
        const QString plot = p.value("plot");
        if (!plot.endsWith(".png", Qt::CaseInsensitive) && !plot.endsWith(".svg", Qt::CaseInsensitive))
            throw UsageError{QStringLiteral("--plot '%1': the file must end in .png or .svg").arg(plot)};
    }
    for (const QString& file : files)
        if (!file.endsWith(".nfr", Qt::CaseInsensitive))
            throw UsageError{QStringLiteral("'%1': expected a binary .nfr recording").arg(file)};
    op::CharacterisationSetup setup;
    if (p.isSet("latitude")) {
        Site site;
        applySiteOptions(p, site);
        setup.latitude_rad = site.latitude_rad;
    }
    op::Characterisation c;
    if (QString e = op::characterise(files, setup, c); !e.isEmpty()) return failure(QStringLiteral("characterize"), e);
    const std::vector<AllanPoint>& points = c.points;
    const AllanFit& fit = c.fit;
    const double arwUnit = kDegPerHour * 60.0;  // deg/sqrt(h) in rad/sqrt(s)
    const QString& sha = c.sha256;
    if (p.isSet("plot"))
        if (QString e = writePlot(p.value("plot"), points, fit); !e.isEmpty())
            return failure(QStringLiteral("characterize"), e);
    if (p.isSet("json")) {
        QJsonObject o;
        QJsonArray arr;
        for (const AllanPoint& pt : points) {
            QJsonObject j;
            j["tau_s"] = pt.tau_s;
            j["adev_deg_h"] = pt.adev_rad_s / kDegPerHour;
            j["low_deg_h"] = pt.low_rad_s / kDegPerHour;
            j["high_deg_h"] = pt.high_rad_s / kDegPerHour;
            j["dof"] = pt.dof;
            arr.append(j);
        }
        o["allan"] = arr;
        o["arw_deg_sqrt_h"] = figureJson(fit.arw, arwUnit);
        o["bias_instability_deg_h"] = figureJson(fit.biasInstability, kDegPerHour);
        o["rate_random_walk_deg_h_sqrt_s"] = figureJson(fit.rateRandomWalk, kDegPerHour);
        o["angle_noise_arcsec"] = units::radToArcsec(fit.angleNoise_rad);
        o["duration_s"] = c.duration_s;
        o["sha256"] = sha;
        o["confidence"] = 0.95;
        printJson(o);
        return 0;
    }
    auto line = [](const char* name, const NoiseFigure& f, double unit, const char* u) {
        return QStringLiteral("%1 %2 %3 (95 %: %4 to %5)%6")
            .arg(QString::fromLatin1(name))
            .arg(f.value / unit, 0, 'g', 4)
            .arg(QString::fromUtf8(u))
            .arg(f.low / unit, 0, 'g', 4)
            .arg(f.high / unit, 0, 'g', 4)
            .arg(f.resolved ? QString() : QStringLiteral(", not resolved by this recording"));
    };
    printLine(line("ARW               ", fit.arw, arwUnit, "°/√h"));
    printLine(line("Bias instability  ", fit.biasInstability, kDegPerHour, "°/h"));
    printLine(line("Rate random walk  ", fit.rateRandomWalk, kDegPerHour, "°/h/√s"));
    printLine(QStringLiteral("Recording         %1 s, SHA-256 %2").arg(c.duration_s, 0, 'f', 0).arg(sha));
    return 0;
}

}  // namespace nf::cli
