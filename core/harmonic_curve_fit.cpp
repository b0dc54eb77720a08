// Least-squares harmonic fit of a sampled error curve, and the curve CSV reader.
//
// The fit accumulates the normal equations H'H x = H'y point by point (memory O(p^2) whatever
// the file length) and solves them by LDLT. The coverage rule keeps H'H well conditioned: with
// no gap wider than half the period of the highest harmonic the columns stay far from
// dependent, and equally spaced points make H'H diagonal. The residuals are recomputed from
// the points in a second pass rather than from y'y - x'H'y, which would cancel.
//
// Numbers are read with the strict parser (core/strict_number.h), which is locale-free.
#include "core/harmonic_curve_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string_view>
#include <system_error>

#include "core/constants.h"
#include "core/csv_fields.h"
#include "core/printable_excerpt.h"
#include "core/strict_number.h"
#include "core/units.h"

namespace nf {
namespace {

// Angles closer than this (0.2 milliarcsec) count as one angle for the distinct-angle rule.
constexpr double kSameAngle_rad = 1e-9;
constexpr double kLimitArcsec = 3600.0;   // the calibration file's limit on any coefficient
constexpr double kLimitAngleDeg = 360.0;  // 0..360, -180..180 and -360..0 are all in use
constexpr std::size_t kMaxFileBytes = 16u << 20;

std::string degText(double rad) { return units::formatAngle(rad, units::AngleUnit::Degrees, 2); }

std::string numberText(double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
    return std::string(buf, r.ptr);
}

// The largest gap between neighbouring angles around the circle; `start` is where it begins.
double largestGap(const std::vector<double>& sortedWrapped, double& start) {
    double gap = sortedWrapped.front() + kTwoPi - sortedWrapped.back();
    start = sortedWrapped.back();
    for (std::size_t i = 1; i < sortedWrapped.size(); ++i) {
        const double g = sortedWrapped[i] - sortedWrapped[i - 1];
        if (g > gap) {
            gap = g;
            start = sortedWrapped[i - 1];
        }
    }
    return gap;
}

// Regressor row [1, sin a, cos a, sin 2a, cos 2a, ...]; sin(k*a) directly, not a recurrence,
// so that high orders keep full accuracy.
void regressors(double angle, int order, Eigen::VectorXd& h) {
    h[0] = 1.0;
    for (int k = 1; k <= order; ++k) {
        h[2 * k - 1] = std::sin(k * angle);
        h[2 * k] = std::cos(k * angle);
    }
}

std::string checkCoverage(const std::vector<CurvePoint>& points, int order, int p) {
    std::vector<double> wrapped;
    wrapped.reserve(points.size());
    for (const CurvePoint& c : points) wrapped.push_back(units::wrapTwoPi(c.angle_rad));
    std::sort(wrapped.begin(), wrapped.end());
    std::vector<double> distinct;
    for (double a : wrapped)
        if (distinct.empty() || a - distinct.back() > kSameAngle_rad) distinct.push_back(a);
    if (distinct.size() > 1 && distinct.front() + kTwoPi - distinct.back() <= kSameAngle_rad)
        distinct.pop_back();  // 0 deg and 360 deg are one angle
    if (static_cast<int>(distinct.size()) < p)
        return "too few distinct angles: order " + std::to_string(order) + " needs at least " + std::to_string(p) +
               " (found " + std::to_string(distinct.size()) + ")";
    double start = 0.0;
    const double gap = largestGap(distinct, start);
    const double allowed = std::min(kPi / 2.0, kPi / order);
    if (gap > allowed * (1.0 + 1e-12))
        return "the points do not cover the circle: none between " + degText(units::wrapTwoPi(start)) + " and " +
               degText(units::wrapTwoPi(start + gap)) + " (a gap of " + degText(gap) + "; order " +
               std::to_string(order) + " allows at most " + degText(allowed) + ")";
    return {};
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

bool startsWithNoCase(std::string_view s, std::string_view prefix) {
    if (s.size() < prefix.size()) return false;
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        char c = s[i];
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c != prefix[i]) return false;
    }
    return true;
}

enum class Number { Ok, NotANumber, NotFinite };

Number parseNumber(std::string_view field, double& v) {
    // Curve files have always taken an explicit '+' before any number, a negative one too
    // ("+-180", as a spreadsheet's ="+"&A1 writes it); the strict parser takes one sign only.
    if (field.starts_with("+-")) field.remove_prefix(1);
    const StrictNumber r = parseStrictNumber(field);
    v = r.value;
    switch (r.error) {
    case NumberError::None: return Number::Ok;
    case NumberError::OutOfRange:
    case NumberError::NotFinite: return Number::NotFinite;
    case NumberError::NotANumber: break;
    }
    return Number::NotANumber;
}

std::string quoted(std::string_view s) { return "\"" + printableExcerpt(s, 43) + "\""; }

const char* const kColumnNames[2] = {"angle_deg", "error_arcsec"};

std::string where(int line, int column) {
    return "line " + std::to_string(line) + ", column " + std::to_string(column) + " (" + kColumnNames[column - 1] +
           ")";
}

// One data line into a point, or a message naming the line and column.
std::string parseDataLine(std::string_view a, std::string_view e, int line, CurvePoint& out) {
    const std::string_view fields[2] = {a, e};
    double v[2] = {0.0, 0.0};
    for (int c = 0; c < 2; ++c) {
        switch (parseNumber(fields[c], v[c])) {
        case Number::Ok: break;
        case Number::NotFinite: return where(line, c + 1) + ": not a finite number (found " + quoted(fields[c]) + ")";
        case Number::NotANumber: return where(line, c + 1) + ": not a number (found " + quoted(fields[c]) + ")";
        }
    }
    if (std::fabs(v[0]) > kLimitAngleDeg)
        return where(line, 1) + ": must be between -360 and 360 degrees (found " + numberText(v[0]) + ")";
    if (!(std::fabs(v[1]) < kLimitArcsec))
        return where(line, 2) + ": |value| must be below 3600 arcsec (found " + numberText(v[1]) + ")";
    out.angle_rad = units::degToRad(v[0]);
    out.error_rad = units::arcsecToRad(v[1]);
    return {};
}

void readComment(std::string_view comment, int line, CurveFileInfo& info) {
    comment = trim(comment);
    if (startsWithNoCase(comment, "turntable:")) {
        info.turntable = std::string(trim(comment.substr(10)));
    } else if (startsWithNoCase(comment, "date:")) {
        info.date = std::string(trim(comment.substr(5)));
        info.dateLine = line;
    }
}

std::string readAll(const std::string& path, std::string& text, const std::string& whereFile) {
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) return "cannot read " + whereFile + ": no such file";
    if (std::filesystem::is_directory(status)) return "cannot read " + whereFile + ": it is a directory";
    std::ifstream in(path, std::ios::binary);
    if (!in) return "cannot read " + whereFile + ": " + std::generic_category().message(errno);
    // One byte past the limit instead of trusting the size: a FIFO or a growing file has none.
    text.assign(kMaxFileBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad()) return "cannot read " + whereFile + ": read error";
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes) return "cannot read " + whereFile + ": larger than 16 MiB";
    return {};
}

}  // namespace

std::string fitHarmonics(const std::vector<CurvePoint>& points, int order, HarmonicFit& out) {
    if (order < 1 || order > kMaxFitOrder)
        return "order: must be an integer from 1 to 64 (found " + std::to_string(order) + ")";
    const int p = 2 * order + 1;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!std::isfinite(points[i].angle_rad))
            return "point " + std::to_string(i + 1) + ": angle is not a finite number";
        if (!std::isfinite(points[i].error_rad))
            return "point " + std::to_string(i + 1) + ": error is not a finite number";
    }
    const int n = static_cast<int>(points.size());
    if (n <= p)
        return "too few points: order " + std::to_string(order) + " has " + std::to_string(p) +
               " coefficients, so at least " + std::to_string(p + 1) + " points are needed (found " +
               std::to_string(n) + ")";
    if (std::string e = checkCoverage(points, order, p); !e.empty()) return e;

    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(p, p);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(p);
    Eigen::VectorXd h(p);
    for (const CurvePoint& c : points) {
        regressors(c.angle_rad, order, h);
        normal.selfadjointView<Eigen::Lower>().rankUpdate(h);
        rhs.noalias() += c.error_rad * h;
    }
    normal.triangularView<Eigen::StrictlyUpper>() = normal.transpose();
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
    // The coverage rule should make this unreachable; it guards against what it cannot see.
    if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12))
        return "the points do not determine the series: the normal equations are singular";
    const Eigen::VectorXd x = ldlt.solve(rhs);

    HarmonicFitQuality q;
    q.order = order;
    q.points = n;
    q.dof = n - p;
    q.residuals_rad.reserve(points.size());
    double ssr = 0.0;
    for (const CurvePoint& c : points) {
        regressors(c.angle_rad, order, h);
        const double r = c.error_rad - h.dot(x);
        q.residuals_rad.push_back(r);
        ssr += r * r;
        q.maxResidual_rad = std::max(q.maxResidual_rad, std::fabs(r));
    }
    q.rmsResidual_rad = std::sqrt(ssr / n);
    q.sigma_rad = std::sqrt(ssr / q.dof);
    const Eigen::MatrixXd inverse = ldlt.solve(Eigen::MatrixXd::Identity(p, p));
    q.a0StdError_rad = q.sigma_rad * std::sqrt(inverse(0, 0));

    std::vector<Harmonic> harmonics;
    for (int k = 1; k <= order; ++k) {
        harmonics.push_back({k, x[2 * k - 1], x[2 * k]});
        q.stdErrors.push_back({k, q.sigma_rad * std::sqrt(inverse(2 * k - 1, 2 * k - 1)),
                               q.sigma_rad * std::sqrt(inverse(2 * k, 2 * k))});
    }
    out.series = HarmonicSeries(x[0], std::move(harmonics));
    out.quality = std::move(q);
    return {};
}

std::string parseCurveCsv(const std::string& text, std::vector<CurvePoint>& points, CurveFileInfo& info) {
    std::vector<CurvePoint> parsed;
    CurveFileInfo meta;
    std::string_view rest(text);
    if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // a UTF-8 BOM (spreadsheets write one)
    bool sawData = false;
    int line = 0;
    while (!rest.empty()) {
        ++line;
        const std::size_t eol = rest.find('\n');
        const std::string_view s = trim(rest.substr(0, eol));
        rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
        if (s.empty()) continue;
        if (s.front() == '#') {
            readComment(s.substr(1), line, meta);
            continue;
        }
        const std::vector<std::string_view> fields = splitCsvFields(s);
        if (fields.size() != 2)
            return "line " + std::to_string(line) +
                   ": expected 2 comma-separated columns (angle_deg, error_arcsec), found " +
                   std::to_string(fields.size());
        const std::string_view a = trim(fields[0]), e = trim(fields[1]);
        double dummy = 0.0;
        if (!sawData && !meta.hasHeader && parseNumber(a, dummy) == Number::NotANumber &&
            parseNumber(e, dummy) == Number::NotANumber) {
            meta.hasHeader = true;  // a header: only before the first point, and only once
            sawData = true;
            continue;
        }
        sawData = true;
        CurvePoint point;
        if (std::string err = parseDataLine(a, e, line, point); !err.empty()) return err;
        parsed.push_back(point);
    }
    points = std::move(parsed);
    info = std::move(meta);
    return {};
}

std::string curveCsvToCalibration(const std::string& text, int order, const std::string& defaultName,
                                  CurveCalibration& out) {
    std::vector<CurvePoint> points;
    CurveFileInfo info;
    if (std::string e = parseCurveCsv(text, points, info); !e.empty()) return e;
    if (points.empty()) return "no data points (expected lines of angle_deg,error_arcsec)";
    HarmonicFit fit;
    if (std::string e = fitHarmonics(points, order, fit); !e.empty()) return e;

    Calibration cal;
    cal.turntable = info.turntable.empty() ? defaultName : info.turntable;
    cal.date = info.date;
    cal.series = fit.series;
    // The fit's provenance and standard errors travel with the calibration, so a JSON file
    // saved from it still says where its numbers came from: "fit" here, the per-harmonic
    // "sin_sigma"/"cos_sigma" keys from Calibration::sigmas (the in-situ fit writes the same).
    nlohmann::ordered_json extra;
    extra["fit"] = {{"source", "curve"},
                    {"order", order},
                    {"points", fit.quality.points},
                    {"rms_residual_arcsec", units::radToArcsec(fit.quality.rmsResidual_rad)},
                    {"a0_sigma_arcsec", units::radToArcsec(fit.quality.a0StdError_rad)}};
    cal.extraJson = extra.dump();
    for (const Harmonic& se : fit.quality.stdErrors) cal.sigmas.push_back({se.k, se.sin, se.cos});

    // Exactly what a calibration file must satisfy: the result can always be saved and re-read.
    Calibration check;
    if (std::string e = parseCalibration(calibrationToJson(cal), check); !e.empty()) {
        if (e.rfind("date:", 0) == 0 && info.dateLine > 0) return "line " + std::to_string(info.dateLine) + ": " + e;
        return "the fitted series is not a valid calibration: " + e;
    }
    out.calibration = std::move(cal);
    out.quality = std::move(fit.quality);
    out.points = std::move(points);
    return {};
}

std::string readCurveCsvFile(const std::string& path, int order, CurveCalibration& out) {
    const std::string whereFile = "calibration curve \"" + path + "\"";
    std::string text;
    if (std::string e = readAll(path, text, whereFile); !e.empty()) return e;
    const std::string name = std::filesystem::path(path).filename().string();
    if (std::string e = curveCsvToCalibration(text, order, name, out); !e.empty()) return whereFile + ": " + e;
    return {};
}

}  // namespace nf
