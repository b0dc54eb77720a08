#include "cli_common.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <cstdio>

#include "app/archive/archive.h"
#include "core/calibration_file.h"
#include "core/constants.h"
#include "core/strict_number.h"
#include "core/units.h"

namespace nf::cli {

int failure(const QString& command, const QString& message) {
    std::fprintf(stderr, "northfinder-cli %s: %s\n", command.toUtf8().constData(), message.toUtf8().constData());
    return 1;
}

}  // namespace nf::cli

namespace nf::cli {
namespace {

using units::AngleUnit;

QCommandLineOption opt(const QString& name, const QString& help, const QString& valueName = {}) {
    return valueName.isEmpty() ? QCommandLineOption(name, help) : QCommandLineOption(name, help, valueName);
}

double parseNumberText(const QString& option, const QString& text) {
    const std::optional<double> v = parseFiniteNumber(text.trimmed().toStdString());
    if (!v) throw UsageError{QStringLiteral("--%1: '%2' is not a number").arg(option, text)};
    return *v;
}

void check(const std::string& problem) {
    if (!problem.empty()) throw UsageError{QString::fromStdString(problem)};
}

}  // namespace

bool parseOrHelp(QCommandLineParser& parser, const QString& command, const QStringList& args,
                 const QString& description) {
    parser.setApplicationDescription(description);
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QCommandLineOption help(QStringList{"h", "help"}, "Show this help.");
    parser.addOption(help);
    QStringList full{QStringLiteral("northfinder-cli %1").arg(command)};
    full += args;
    if (!parser.parse(full)) throw UsageError{parser.errorText()};
    if (parser.isSet(help)) {
        // Qt names the executable's path; name the subcommand instead.
        QString text = parser.helpText();
        const int end = text.indexOf(" [options]");
        if (text.startsWith("Usage: ") && end > 0)
            text.replace(7, end - 7, QStringLiteral("northfinder-cli ") + command);
        std::fputs(text.toUtf8().constData(), stdout);
        return false;
    }
    return true;
}

CalibrationFileIdentity calibrationIdentity(const QCommandLineParser& p) {
    CalibrationFileIdentity id;
    if (!p.isSet("calibration")) return id;
    QFile f(p.value("calibration"));
    if (!f.open(QIODevice::ReadOnly)) return id;
    const QByteArray bytes = f.readAll();
    id.name = QFileInfo(f.fileName()).fileName();
    id.sha256 = archive::Archive::sha256Hex(bytes);
    id.json = QString::fromUtf8(bytes);
    return id;
}

double readNumber(const QCommandLineParser& p, const QString& name) { return parseNumberText(name, p.value(name)); }

namespace {

double readAngleWith(const QCommandLineParser& p, const QString& name, units::ParseResult (*parse)(std::string_view)) {
    const units::ParseResult r = parse(p.value(name).toStdString());
    if (!r.ok()) throw UsageError{QStringLiteral("--%1: %2").arg(name, QString::fromStdString(r.error))};
    return r.value;
}

}  // namespace

double readAngle(const QCommandLineParser& p, const QString& name) { return readAngleWith(p, name, units::parseAngle); }

double readLatitude(const QCommandLineParser& p, const QString& name) {
    return readAngleWith(p, name, units::parseLatitude);
}

double readLongitude(const QCommandLineParser& p, const QString& name) {
    return readAngleWith(p, name, units::parseLongitude);
}

void addSiteOptions(QCommandLineParser& p) {
    p.addOption(opt("latitude", "Site latitude (decimal degrees or DMS, N/S allowed; E/W refused).", "deg"));
    p.addOption(opt("site", "Site name.", "name"));
}

void addDeviceOptions(QCommandLineParser& p, const QString& what) {
    p.addOption(opt("turntable", what + ": the turntable controller's serial port.", "port"));
    p.addOption(opt("gyro", what + ": the acquisition board's serial port.", "port"));
    p.addOption(opt("turntable-baud", "Turntable baud rate (default 115200).", "N"));
    p.addOption(opt("turntable-profile",
                    what + ": the turntable is a Modbus RTU drive with this register map (JSON profile, "
                           "docs/devices.md); default: the built-in line protocol.",
                    "file"));
    p.addOption(opt("gyro-baud", "Acquisition board baud rate (default 921600).", "N"));
    p.addOption(
        opt("gyro-profile", what + ": the board's frame profile, a JSON file (default: the built-in frame).", "file"));
    p.addOption(opt("turntable-watchdog",
                    what + ": the controller stops the table after this long without a command (default 3; 0: off).",
                    "s"));
}

void addOperatorOptions(QCommandLineParser& p, const QString& purpose) {
    p.addOption(opt("station", "Station / mark id" + purpose + ".", "id"));
    p.addOption(opt("operator", "Operator name" + purpose + ".", "name"));
    p.addOption(opt("notes", "Notes" + purpose + ".", "text"));
}

qint32 readBaud(const QCommandLineParser& p, const QString& name, qint32 fallback) {
    if (!p.isSet(name)) return fallback;
    const double b = readNumber(p, name);
    if (!(b >= 50 && b <= 20e6)) throw UsageError{QStringLiteral("--%1: out of range").arg(name)};
    return static_cast<qint32>(b);
}

QString readTurntableProfileOption(const QCommandLineParser& p) {
    if (!p.isSet("turntable-profile")) return {};
    if (p.isSet("turntable-baud"))
        throw UsageError{"--turntable-baud does not apply with --turntable-profile: the profile gives the baud rate"};
    return p.value("turntable-profile");
}

devices::DeviceSettings readSerialDevices(const QCommandLineParser& p, const QString& what) {
    if (!p.isSet("turntable") || !p.isSet("gyro"))
        throw UsageError{QStringLiteral("a %1 needs both --turntable and --gyro").arg(what)};
    devices::DeviceSettings settings;
    settings.backend = devices::DeviceSettings::Backend::Serial;
    settings.turntablePort = p.value("turntable");
    settings.gyroPort = p.value("gyro");
    settings.turntableBaud = readBaud(p, "turntable-baud", 115200);
    settings.turntableProfile = readTurntableProfileOption(p);
    settings.gyroBaud = readBaud(p, "gyro-baud", 921600);
    settings.gyroProfile = readGyroProfileOption(p).path;
    return settings;
}

devices::GyroProfile readGyroProfileOption(const QCommandLineParser& p) {
    devices::GyroProfile profile;
    if (!p.isSet("gyro-profile")) return profile;
    if (QString e = devices::loadGyroProfile(p.value("gyro-profile"), profile); !e.isEmpty())
        throw UsageError{QStringLiteral("--gyro-profile: %1").arg(e)};
    return profile;
}

void addInstrumentOptions(QCommandLineParser& p) {
    p.addOption(opt("tilt", "Gyro axis tilt theta above the table plane (default 30).", "deg"));
    p.addOption(opt("scale-factor", "Gyro scale factor Q (default 0.466).", "arcsec/pulse"));
    p.addOption(opt("sample-rate", "Sample rate (default 1000).", "Hz"));
    p.addOption(opt("counts-per-turn", "Encoder counts per turn (default 16777216).", "N"));
    p.addOption(opt("rate", "Table rate; negative turns the other way (default 10).", "deg/s"));
}

void addSimulationOptions(QCommandLineParser& p) {
    p.addOption(opt("azimuth", "True azimuth phi (default 226.54).", "deg"));
    p.addOption(opt("duration", "Session length (default 600).", "s"));
    p.addOption(opt("arw", "Angle random walk (default 0).", "deg/sqrt(h)"));
    p.addOption(opt("bias", "Constant gyro bias (default 0).", "deg/h"));
    p.addOption(opt("bias-instability", "Gauss-Markov bias sigma (default 0).", "deg/h"));
    p.addOption(opt("bias-correlation", "Gauss-Markov correlation time (default 100).", "s"));
    p.addOption(opt("rate-random-walk", "Rate random walk (default 0).", "deg/h/sqrt(h)"));
    p.addOption(opt("scale-factor-error", "Gyro scale-factor error (default 0).", "ppm"));
    p.addOption(opt("flicker", "Flicker (1/f) bias instability B; its Allan floor is 0.664 B (default 0).", "deg/h"));
    p.addOption(opt("flicker-shortest", "Shortest correlation time of the flicker bias (default 1).", "s"));
    p.addOption(opt("flicker-longest", "Longest correlation time of the flicker bias (default 100000).", "s"));
    p.addOption(opt("encoder-harmonic", "Encoder periodic error term k:sin:cos in arcsec (repeatable).", "K:A:B"));
    p.addOption(opt("encoder-a0", "Constant term of the encoder error (default 0).", "arcsec"));
    p.addOption(opt("encoder-noise", "Random encoder error per reading, 1 sigma (default 0).", "arcsec"));
    p.addOption(opt("rate-ripple", "Table rate ripple amplitude, relative (default 0).", "fraction"));
    p.addOption(opt("ripple-frequency", "Rate ripple frequency; 0 = once per turn (default 0).", "Hz"));
    p.addOption(opt("latency", "Encoder latched after the gyro by this much (default 0).", "ms"));
    p.addOption(opt("level-tilt", "Rotation-axis tilt about the base x and y axes (default 0:0).", "X:Y arcsec"));
    p.addOption(opt("acceleration", "Table acceleration limit (default 20).", "deg/s^2"));
    p.addOption(opt("start-angle", "True table angle at the start (default 0).", "deg"));
    p.addOption(opt("reverse", "Reverse the direction of rotation half way (CW then CCW)."));
    p.addOption(opt("start-at-rest", "Spin the table up from rest at the start."));
    p.addOption(opt("seed", "Random seed (default 1).", "N"));
    p.addOption(opt("gyro-counter-start", "Raw gyro counter at the start (tests wrap-around).", "N"));
}

void addEstimatorOptions(QCommandLineParser& p) {
    p.addOption(opt("no-bias-term", "Leave out the unknown-constant column (the paper's plain model)."));
    p.addOption(opt("drift-term", "Add a linear bias-drift column."));
    p.addOption(opt("whole-turns", "Use whole turns of each direction only."));
    p.addOption(opt("calibration", "Compensate the encoder error with this calibration file (JSON).", "file"));
    p.addOption(
        opt("nominal-arw", "Instrument ARW, used for sigma when the data cannot resolve the noise.", "deg/sqrt(h)"));
}

void addQualityOptions(QCommandLineParser& p) {
    const QualityLimits d;
    p.addOption(
        opt("max-earth-rate-error",
            QStringLiteral("Largest |Earth-rate ratio - 1| of a valid result (default %1).").arg(d.earthRateTolerance),
            "fraction"));
    p.addOption(opt("max-residual-factor",
                    QStringLiteral("Largest residual RMS of a valid result, in units of the instrument's (default %1).")
                        .arg(d.residualFactor),
                    "factor"));
    p.addOption(
        opt("max-sigma-factor",
            QStringLiteral("Largest sigma of a valid result, in units of the planned (Cramer-Rao) sigma for the "
                           "instrument's ARW (default %1).")
                .arg(d.sigmaFactor),
            "factor"));
}

QualityLimits readQualityLimits(const QCommandLineParser& p) {
    QualityLimits l;
    if (p.isSet("max-earth-rate-error")) l.earthRateTolerance = readNumber(p, "max-earth-rate-error");
    if (p.isSet("max-residual-factor")) l.residualFactor = readNumber(p, "max-residual-factor");
    if (p.isSet("max-sigma-factor")) l.sigmaFactor = readNumber(p, "max-sigma-factor");
    if (std::string e = validate(l); !e.empty())
        throw UsageError{QStringLiteral("quality limits: %1").arg(QString::fromStdString(e))};
    return l;
}

void applySiteOptions(const QCommandLineParser& p, Site& site) {
    if (p.isSet("latitude")) site.latitude_rad = readLatitude(p, "latitude");
    if (p.isSet("site")) site.name = p.value("site").toStdString();
    check(validate(site));
}

void applyInstrumentOptions(const QCommandLineParser& p, Instrument& in) {
    if (p.isSet("tilt")) in.tilt_rad = readAngle(p, "tilt");
    if (p.isSet("scale-factor")) in.scale_factor_rad = units::arcsecToRad(readNumber(p, "scale-factor"));
    if (p.isSet("sample-rate")) in.sample_rate_hz = readNumber(p, "sample-rate");
    if (p.isSet("counts-per-turn")) {
        const double n = readNumber(p, "counts-per-turn");
        if (n != std::floor(n)) throw UsageError{"--counts-per-turn: must be a whole number"};
        in.counts_per_turn = static_cast<std::int64_t>(std::clamp(n, -1.0, 1e12));
    }
    if (p.isSet("rate")) in.table_rate_rad_s = std::abs(units::degPerSecToRadPerSec(readNumber(p, "rate")));
    check(validate(in));
}

std::optional<HarmonicSeries> readHarmonics(const QCommandLineParser& p, bool includeCalibrationFile,
                                            QString* sourceName) {
    std::vector<Harmonic> harmonics;
    double a0 = 0.0;
    bool any = false;
    if (includeCalibrationFile && p.isSet("calibration")) {
        Calibration cal;
        const QString path = p.value("calibration");
        if (std::string e = readCalibrationFile(path.toStdString(), cal); !e.empty())
            throw UsageError{QStringLiteral("--calibration: %1").arg(QString::fromStdString(e))};
        a0 = cal.series.a0();
        harmonics = cal.series.harmonics();
        any = true;
        if (sourceName) *sourceName = path;
    }
    for (const QString& term : p.values("encoder-harmonic")) {
        const QStringList parts = term.split(':');
        if (parts.size() != 3)
            throw UsageError{
                QStringLiteral("--encoder-harmonic: '%1' is not K:A:B (order:sin:cos in arcsec)").arg(term)};
        const double k = parseNumberText("encoder-harmonic", parts[0]);
        if (k != std::floor(k) || k < 1 || k > 64)
            throw UsageError{
                QStringLiteral("--encoder-harmonic: order '%1' must be a whole number from 1 to 64").arg(parts[0])};
        harmonics.push_back({static_cast<int>(k), units::arcsecToRad(parseNumberText("encoder-harmonic", parts[1])),
                             units::arcsecToRad(parseNumberText("encoder-harmonic", parts[2]))});
        any = true;
        if (sourceName && sourceName->isEmpty()) *sourceName = QStringLiteral("--encoder-harmonic");
    }
    if (p.isSet("encoder-a0")) {
        a0 = units::arcsecToRad(readNumber(p, "encoder-a0"));
        any = true;
    }
    if (!any) return std::nullopt;
    HarmonicSeries series(a0, harmonics);
    if (std::string e = series.validate(); !e.empty())
        throw UsageError{QStringLiteral("encoder error: %1").arg(QString::fromStdString(e))};
    return series;
}

namespace {

// The message names the option that broke the bias: validate() checks B, then the shortest
// time, then the longest against the shortest.
void applyFlickerOptions(const QCommandLineParser& p, FlickerBias& flicker) {
    FlickerBias f = flicker;
    if (p.isSet("flicker")) f.instability_rad_s = units::degPerHourToRadPerSec(readNumber(p, "flicker"));
    if (p.isSet("flicker-shortest")) f.shortest_s = readNumber(p, "flicker-shortest");
    if (p.isSet("flicker-longest")) f.longest_s = readNumber(p, "flicker-longest");
    if (std::string e = validate(f); !e.empty()) {
        FlickerBias shortestOnly = f;
        shortestOnly.longest_s = f.shortest_s;
        const char* option = !validate(FlickerBias{f.instability_rad_s}).empty() ? "flicker"
                             : !validate(shortestOnly).empty()                   ? "flicker-shortest"
                                                                                 : "flicker-longest";
        throw UsageError{QStringLiteral("--%1: %2").arg(option, QString::fromStdString(e))};
    }
    flicker = f;
}

}  // namespace

void applySimulationOptions(const QCommandLineParser& p, SimulationConfig& c, bool calibrationIsTruth) {
    if (p.isSet("azimuth")) c.azimuth_rad = units::wrapTwoPi(readAngle(p, "azimuth"));
    if (p.isSet("duration")) c.duration_s = readNumber(p, "duration");
    if (p.isSet("rate")) c.direction = readNumber(p, "rate") < 0 ? -1 : 1;
    GyroErrors& g = c.gyro;
    if (p.isSet("arw")) g.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(readNumber(p, "arw"));
    if (p.isSet("bias")) g.bias_rad_s = units::degPerHourToRadPerSec(readNumber(p, "bias"));
    if (p.isSet("bias-instability"))
        g.bias_instability_rad_s = units::degPerHourToRadPerSec(readNumber(p, "bias-instability"));
    if (p.isSet("bias-correlation")) g.bias_correlation_s = readNumber(p, "bias-correlation");
    if (p.isSet("rate-random-walk"))
        g.rate_random_walk_rad_s_sqrt_s = units::degPerHourSqrtHourToSi(readNumber(p, "rate-random-walk"));
    if (p.isSet("scale-factor-error")) g.scale_factor_error = readNumber(p, "scale-factor-error") * 1e-6;
    applyFlickerOptions(p, c.flicker);
    TableErrors& t = c.table;
    if (auto series = readHarmonics(p, calibrationIsTruth)) t.periodic = *series;
    if (p.isSet("encoder-noise")) t.encoder_noise_rad = units::arcsecToRad(readNumber(p, "encoder-noise"));
    if (p.isSet("rate-ripple")) t.rate_ripple_relative = readNumber(p, "rate-ripple");
    if (p.isSet("ripple-frequency")) t.rate_ripple_hz = readNumber(p, "ripple-frequency");
    if (p.isSet("latency")) t.latency_s = readNumber(p, "latency") * 1e-3;
    if (p.isSet("level-tilt")) {
        const QStringList xy = p.value("level-tilt").split(':');
        if (xy.size() != 2) throw UsageError{"--level-tilt: expected X:Y in arcsec"};
        t.level_tilt_x_rad = units::arcsecToRad(parseNumberText("level-tilt", xy[0]));
        t.level_tilt_y_rad = units::arcsecToRad(parseNumberText("level-tilt", xy[1]));
    }
    if (p.isSet("acceleration")) t.acceleration_rad_s2 = units::degToRad(readNumber(p, "acceleration"));
    if (p.isSet("start-angle")) c.start_angle_rad = readAngle(p, "start-angle");
    c.reverse = p.isSet("reverse");
    c.start_at_rest = p.isSet("start-at-rest");
    if (p.isSet("seed")) {
        const double s = readNumber(p, "seed");
        if (s < 0 || s != std::floor(s) || s > 1.8e19) throw UsageError{"--seed: must be a whole number >= 0"};
        c.seed = static_cast<std::uint64_t>(s);
    }
    if (p.isSet("gyro-counter-start")) {
        const double s = readNumber(p, "gyro-counter-start");
        if (s < 0 || s != std::floor(s) || s > 4294967295.0)
            throw UsageError{"--gyro-counter-start: must be a whole number from 0 to 4294967295"};
        c.gyro_counter_start = static_cast<std::uint32_t>(s);
    }
    check(validate(c));
}

SimulationConfig readSimulationConfig(const QCommandLineParser& p, bool calibrationIsTruth) {
    SimulationConfig config;
    config.azimuth_rad = units::degToRad(226.54);
    config.site.latitude_rad = units::degToRad(30.0);
    applySiteOptions(p, config.site);
    applyInstrumentOptions(p, config.instrument);
    applySimulationOptions(p, config, calibrationIsTruth);
    // The simulated instrument's profile knows its own gyro.
    config.instrument.arw_rad_sqrt_s = config.gyro.arw_rad_sqrt_s;
    return config;
}

EstimatorOptions readEstimatorOptions(const QCommandLineParser& p, const Instrument& instrument,
                                      QString* calibrationName) {
    EstimatorOptions o;
    o.biasTerm = !p.isSet("no-bias-term");
    o.driftTerm = p.isSet("drift-term");
    o.wholeTurns = p.isSet("whole-turns");
    o.fallbackArw_rad_sqrt_s = instrument.arw_rad_sqrt_s;
    if (p.isSet("nominal-arw"))
        o.fallbackArw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(readNumber(p, "nominal-arw"));
    if (p.isSet("calibration")) {
        Calibration cal;
        const QString path = p.value("calibration");
        if (std::string e = readCalibrationFile(path.toStdString(), cal); !e.empty())
            throw UsageError{QStringLiteral("--calibration: %1").arg(QString::fromStdString(e))};
        o.compensation = cal.series;
        if (calibrationName) *calibrationName = path;
    }
    return o;
}

// ---- printing ----------------------------------------------------------------------------

namespace {

const char* noiseSourceName(DirectionFit::NoiseSource s) {
    switch (s) {
    case DirectionFit::NoiseSource::Residuals: return "residuals";
    case DirectionFit::NoiseSource::Instrument: return "instrument";
    case DirectionFit::NoiseSource::Bound: return "bound";
    }
    return "residuals";
}

const DirectionFit& dominant(const FindResult& r) {
    return r.positive.valid && (!r.negative.valid || r.positive.samples >= r.negative.samples) ? r.positive
                                                                                               : r.negative;
}

QJsonObject directionJson(const DirectionFit& d) {
    QJsonObject o;
    o["valid"] = d.valid;
    if (!d.valid) {
        o["problem"] = QString::fromStdString(d.problem);
        return o;
    }
    o["azimuth_deg"] = units::radToDeg(d.azimuth_rad);
    o["sigma_deg"] = units::radToDeg(d.sigma_rad);
    o["earth_rate_ratio"] = d.earthRateRatio;
    o["bias_deg_h"] = units::radPerSecToDegPerHour(d.bias_rad_s);
    o["samples"] = d.samples;
    o["turns"] = d.turns;
    o["duration_s"] = d.duration_s;
    return o;
}

QJsonObject estimateJson(const FindResult& r) {
    QJsonObject o;
    o["valid"] = r.valid;
    if (!r.valid) {
        o["problem"] = QString::fromStdString(r.problem);
        return o;
    }
    o["azimuth_deg"] = units::radToDeg(r.azimuth_rad);
    o["azimuth_dms"] = QString::fromStdString(units::formatAngle(r.azimuth_rad, AngleUnit::Dms, 2));
    o["azimuth_mil"] = units::radToMil(r.azimuth_rad);
    o["azimuth_mil6000"] = units::radToMil6000(r.azimuth_rad);
    o["azimuth_gon"] = units::radToGon(r.azimuth_rad);
    o["sigma_deg"] = units::radToDeg(r.sigma_rad);
    o["sigma_arcsec"] = units::radToArcsec(r.sigma_rad);
    o["earth_rate_ratio"] = r.earthRateRatio;
    o["samples"] = r.samples;
    o["turns"] = r.turns;
    o["residual_rms"] = units::radToArcsec(r.residualRms_rad);
    o["residual_rms_unit"] = QStringLiteral("arcsec per sample interval");
    o["noise_arw_deg_sqrt_h"] = units::radPerSqrtSecToDegPerSqrtHour(r.noiseArw_rad_sqrt_s);
    o["noise_source"] = noiseSourceName(dominant(r).noiseSource);
    o["encoder_noise_arcsec"] = units::radToArcsec(r.encoderNoise_rad);
    o["reversal"] = r.reversal;
    o["positive_direction"] = directionJson(r.positive);
    o["negative_direction"] = directionJson(r.negative);
    o["excluded_increments"] = static_cast<double>(r.excludedIncrements);
    return o;
}

QString angleLine(double az, double sigma) {
    return QStringLiteral("%1 ± %2 (1σ)\n            %3 ± %4\n            %5 ± %6 mil")
        .arg(QString::fromStdString(units::formatAngle(az, AngleUnit::Degrees, 6)),
             QString::fromStdString(units::formatAngle(sigma, AngleUnit::Degrees, 6)),
             QString::fromStdString(units::formatAngle(az, AngleUnit::Dms, 2)),
             QString::fromStdString(units::formatAngle(sigma, AngleUnit::Arcsec, 2)))
        .arg(units::radToMil(az), 0, 'f', 2)
        .arg(units::radToMil(sigma), 0, 'f', 2);
}

}  // namespace

// Encoder harmonics k >= 2 in the residuals: `significant` means an uncalibrated turntable.
static QJsonObject harmonicsJson(const TurntableHarmonicsVerdict& v) {
    QJsonObject h;
    h["tested"] = v.tested;
    h["significant"] = v.significant;
    h["statistic"] = v.statistic;
    h["threshold"] = v.threshold;
    h["false_alarm"] = v.falseAlarm;
    if (v.tested) {
        h["strongest_order"] = v.strongestOrder;
        h["strongest_amplitude_arcsec"] = units::radToArcsec(v.strongestAmplitude_rad);
    }
    return h;
}

static QJsonObject qualityJson(const PipelineRun& run) {
    QJsonObject q;
    const QualityVerdict& v = run.quality;
    q["valid"] = v.valid;
    if (!v.valid) q["reason"] = QString::fromStdString(v.reason);
    auto figure = [&](const char* key, double x) {
        if (std::isfinite(x)) q[key] = x;
    };
    figure("earth_rate_error", v.earthRateOff);
    figure("residual_factor", v.residualFactor);
    figure("sigma_factor", v.sigmaFactor);
    q["implausible_increments"] = static_cast<double>(run.link.implausible);
    return q;
}

QJsonObject resultJson(const PipelineRun& run, bool compensated, const std::optional<double>& truth) {
    QJsonObject o = estimateJson(run.result);
    o["quality"] = qualityJson(run);
    o["turntable_harmonics"] = harmonicsJson(run.harmonics);
    o["implausible_increments"] = static_cast<double>(run.link.implausible);
    if (run.rejected) o["rejected"] = estimateJson(*run.rejected);
    o["compensated"] = compensated;
    o["dropped_samples"] = static_cast<double>(run.link.dropped);
    o["sequence_gaps"] = static_cast<double>(run.link.gaps);
    o["epochs"] = static_cast<double>(run.epochs);
    o["truncated"] = run.truncated;
    if (run.uncompensated) o["uncompensated"] = estimateJson(*run.uncompensated);
    if (truth) {
        o["truth_azimuth_deg"] = units::radToDeg(*truth);
        if (run.result.valid)
            o["error_arcsec"] = units::radToArcsec(std::remainder(run.result.azimuth_rad - *truth, kTwoPi));
    }
    return o;
}

QString resultText(const PipelineRun& run, bool compensated, const QString& calibrationName,
                   const std::optional<double>& truth) {
    const FindResult& r = run.result;
    QString s;
    if (!r.valid) return QStringLiteral("No azimuth: %1\n").arg(QString::fromStdString(r.problem));

    s += QStringLiteral("Azimuth     %1\n").arg(angleLine(r.azimuth_rad, r.sigma_rad));
    if (r.reversal) {
        s += QStringLiteral("Reversal    mean of + %1 and − %2\n")
                 .arg(QString::fromStdString(units::formatAngle(r.positive.azimuth_rad, AngleUnit::Degrees, 5)),
                      QString::fromStdString(units::formatAngle(r.negative.azimuth_rad, AngleUnit::Degrees, 5)));
    }
    s += QStringLiteral("Data        %1 samples, %2 turns, %3 dropped, %5 implausible increments left out%4\n")
             .arg(static_cast<qulonglong>(r.samples))
             .arg(r.turns, 0, 'f', 2)
             .arg(static_cast<qulonglong>(run.link.dropped))
             .arg(run.truncated ? QStringLiteral(", recording truncated") : QString())
             .arg(static_cast<qulonglong>(run.link.implausible));
    s += QStringLiteral(
             "QA          Earth-rate ratio %1, residual RMS %2\"/sample, white noise %3 °/√h (%4), "
             "encoder noise %5\"\n")
             .arg(r.earthRateRatio, 0, 'f', 4)
             .arg(units::radToArcsec(r.residualRms_rad), 0, 'f', 3)
             .arg(units::radPerSqrtSecToDegPerSqrtHour(r.noiseArw_rad_sqrt_s), 0, 'f', 5)
             .arg(QString::fromLatin1(noiseSourceName(dominant(r).noiseSource)))
             .arg(units::radToArcsec(r.encoderNoise_rad), 0, 'f', 2);
    if (run.harmonics.significant)
        s += QStringLiteral(
                 "Turntable   harmonic k = %1 of %2\" in the residuals: an uncalibrated turntable "
                 "(sigma does not include it)\n")
                 .arg(run.harmonics.strongestOrder)
                 .arg(units::radToArcsec(run.harmonics.strongestAmplitude_rad), 0, 'f', 2);
    if (compensated) {
        s += QStringLiteral("Compensated with %1").arg(calibrationName);
        if (run.uncompensated && run.uncompensated->valid)
            s += QStringLiteral("; uncompensated %1 ± %2")
                     .arg(QString::fromStdString(
                              units::formatAngle(run.uncompensated->azimuth_rad, AngleUnit::Degrees, 6)),
                          QString::fromStdString(
                              units::formatAngle(run.uncompensated->sigma_rad, AngleUnit::Degrees, 6)));
        s += '\n';
    } else {
        s += QStringLiteral("Compensated no\n");
    }
    if (truth) {
        s += QStringLiteral("Truth       %1, error %2\"\n")
                 .arg(QString::fromStdString(units::formatAngle(*truth, AngleUnit::Degrees, 6)))
                 .arg(units::radToArcsec(std::remainder(r.azimuth_rad - *truth, kTwoPi)), 0, 'f', 2);
    }
    return s;
}

void printLine(const QString& text) {
    std::fputs(text.toUtf8().constData(), stdout);
    if (!text.endsWith('\n')) std::fputc('\n', stdout);
}

void printJson(const QJsonObject& object) {
    std::fputs(QJsonDocument(object).toJson(QJsonDocument::Indented).constData(), stdout);
}

}  // namespace nf::cli
