#include <QCommandLineParser>
#include <QJsonArray>

#include <cmath>

#include "cli_common.h"
#include "commands.h"
#include "core/analysis.h"
#include "core/constants.h"
#include "core/units.h"

namespace nf::cli {
namespace {

void addGeometry(QCommandLineParser& p) {
    p.addOption(QCommandLineOption("latitude", "Site latitude (default 30).", "deg"));
    p.addOption(QCommandLineOption("tilt", "Gyro axis tilt theta (default 30).", "deg"));
    p.addOption(QCommandLineOption("json", "Print one JSON object."));
}

void readGeometry(const QCommandLineParser& p, Site& site, Instrument& in) {
    site.latitude_rad = units::degToRad(30.0);
    if (p.isSet("latitude")) site.latitude_rad = readLatitude(p, "latitude");
    if (p.isSet("tilt")) in.tilt_rad = readAngle(p, "tilt");
    if (std::string e = validate(site); !e.empty()) throw UsageError{QString::fromStdString(e)};
    if (std::string e = validate(in); !e.empty()) throw UsageError{QString::fromStdString(e)};
}

int analyzeBias(const QStringList& args) {
    QCommandLineParser p;
    addGeometry(p);
    p.addOption(QCommandLineOption("rate", "Signed table rate (default 10).", "deg/s"));
    p.addOption(QCommandLineOption("calibration", "Encoder error from a calibration file (JSON).", "file"));
    p.addOption(
        QCommandLineOption("encoder-harmonic", "Encoder error term k:sin:cos in arcsec (repeatable).", "K:A:B"));
    p.addOption(QCommandLineOption("encoder-a0", "Constant term (no effect on the bias).", "arcsec"));
    p.addOption(QCommandLineOption("points", "Azimuths in the curve (default 36).", "N"));
    p.addOption(QCommandLineOption("simulate", "Also simulate each point (noise-free sessions)."));
    p.addOption(QCommandLineOption("duration", "Length of each simulated session (default 600).", "s"));
    if (!parseOrHelp(p, "analyze bias", args, "Azimuth bias caused by the encoder's periodic error (paper Fig. 2)."))
        return 0;
    const auto series = readHarmonics(p, true);
    if (!series) throw UsageError{"give --calibration FILE or --encoder-harmonic K:A:B"};
    Site site;
    Instrument in;
    readGeometry(p, site, in);
    double omega = in.table_rate_rad_s;
    if (p.isSet("rate")) {
        omega = units::degPerSecToRadPerSec(readNumber(p, "rate"));
        in.table_rate_rad_s = std::abs(omega);
        if (std::string e = validate(in); !e.empty()) throw UsageError{QString::fromStdString(e)};
    }
    int points = 36;
    if (p.isSet("points")) {
        const double n = readNumber(p, "points");
        if (n < 1 || n > 3600 || n != std::floor(n))
            throw UsageError{"--points: must be a whole number from 1 to 3600"};
        points = static_cast<int>(n);
    }
    std::vector<BiasPoint> curve = biasCurve(*series, site.latitude_rad, in.tilt_rad, omega, points);
    const bool simulated = p.isSet("simulate");
    if (simulated) {
        SimulationConfig base;
        base.site = site;
        base.instrument = in;
        base.direction = omega < 0 ? -1 : 1;
        if (p.isSet("duration")) base.duration_s = readNumber(p, "duration");
        if (std::string e = validate(base); !e.empty()) throw UsageError{QString::fromStdString(e)};
        if (base.duration_s * in.table_rate_rad_s < 2.0 * kTwoPi)
            throw UsageError{"--duration: a simulated point needs at least two turns of the table"};
        simulateBiasCurve(curve, *series, base);
    }
    const double maxBias = predictedMaxBias(*series, site.latitude_rad, in.tilt_rad, omega);
    if (p.isSet("json")) {
        QJsonObject o;
        o["max_bias_deg"] = units::radToDeg(maxBias);
        QJsonArray rows;
        for (const BiasPoint& b : curve) {
            QJsonObject r;
            r["azimuth_deg"] = units::radToDeg(b.azimuth_rad);
            r["analytic_bias_deg"] = units::radToDeg(b.analytic_rad);
            if (simulated) r["simulated_bias_deg"] = units::radToDeg(b.simulated_rad);
            rows.append(r);
        }
        o["curve"] = rows;
        printJson(o);
        return 0;
    }
    std::printf("Maximum azimuth bias %.4f° (%.1f\")\n", units::radToDeg(maxBias), units::radToArcsec(maxBias));
    std::printf("%12s %14s%s\n", "azimuth °", "bias °", simulated ? "   simulated °" : "");
    for (const BiasPoint& b : curve) {
        std::printf("%12.3f %14.5f", units::radToDeg(b.azimuth_rad), units::radToDeg(b.analytic_rad));
        if (simulated) std::printf(" %14.5f", units::radToDeg(b.simulated_rad));
        std::printf("\n");
    }
    return 0;
}

int analyzeCrlb(const QStringList& args) {
    QCommandLineParser p;
    addGeometry(p);
    p.addOption(QCommandLineOption("arw", "Angle random walk.", "deg/sqrt(h)"));
    p.addOption(QCommandLineOption("duration", "Session length.", "s"));
    p.addOption(QCommandLineOption("sigma", "Target 1-sigma: print the duration it needs instead.", "arcsec"));
    if (!parseOrHelp(p, "analyze crlb", args, "Cramer-Rao bound of the azimuth for white rate noise.")) return 0;
    if (!p.isSet("arw")) throw UsageError{"--arw is required"};
    if (p.isSet("duration") == p.isSet("sigma")) throw UsageError{"give exactly one of --duration and --sigma"};
    Site site;
    Instrument in;
    readGeometry(p, site, in);
    const double arwDeg = readNumber(p, "arw");
    if (!(arwDeg > 0)) throw UsageError{"--arw: must be positive"};
    const double arw = units::degPerSqrtHourToRadPerSqrtSec(arwDeg);
    QJsonObject o;
    if (p.isSet("duration")) {
        const double t = readNumber(p, "duration");
        if (!(t > 0)) throw UsageError{"--duration: must be positive"};
        const double sigma = cramerRaoSigma(arw, site.latitude_rad, in.tilt_rad, t);
        o["duration_s"] = t;
        o["sigma_arcsec"] = units::radToArcsec(sigma);
        o["sigma_deg"] = units::radToDeg(sigma);
        if (!p.isSet("json")) {
            std::printf("Cramer-Rao 1σ for %.1f s: %.2f\" (%.5f°)\n", t, units::radToArcsec(sigma),
                        units::radToDeg(sigma));
            return 0;
        }
    } else {
        const double sigma = units::arcsecToRad(readNumber(p, "sigma"));
        if (!(sigma > 0)) throw UsageError{"--sigma: must be positive"};
        const double t = durationForSigma(arw, site.latitude_rad, in.tilt_rad, sigma);
        o["sigma_arcsec"] = units::radToArcsec(sigma);
        o["duration_s"] = t;
        if (!p.isSet("json")) {
            std::printf("Duration for 1σ = %.2f\": %.1f s (%.1f min)\n", units::radToArcsec(sigma), t, t / 60.0);
            return 0;
        }
    }
    printJson(o);
    return 0;
}

}  // namespace

int runAnalyze(const QStringList& args) {
    if (args.isEmpty() || args[0] == "--help" || args[0] == "-h") {
        std::fputs("Usage: northfinder-cli analyze bias|crlb [options]  (see --help of each)\n",
                   args.isEmpty() ? stderr : stdout);
        return args.isEmpty() ? 2 : 0;
    }
    QStringList rest = args;
    const QString what = rest.takeFirst();
    if (what == "bias") return analyzeBias(rest);
    if (what == "crlb") return analyzeCrlb(rest);
    throw UsageError{QStringLiteral("unknown analysis '%1' (bias or crlb)").arg(what)};
}

}  // namespace nf::cli
