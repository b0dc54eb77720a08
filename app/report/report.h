// What leaves the program about sessions: a PDF report (one session, or a selection with a
// repeatability table), CSV of sessions (RFC 4180, C-locale numbers), JSON of one session,
// CSV of raw samples. Everything shown is converted from SI here, at the edge.
#pragma once

#include <QList>
#include <QString>

#include <array>
#include <span>
#include <vector>

#include <optional>

#include "app/archive/records.h"
#include "core/sample.h"
#include "core/turntable_harmonics.h"

namespace nf::report {

/// One quality check as the report prints it: the figure and its pass / warning / fail mark
/// (judged by the application's quality checks, which the report does not know).
struct QaMark {
    enum class Level { Unknown, Pass, Warning, Fail };
    QString title;
    QString value;
    Level level = Level::Unknown;
};

struct ReportSession {
    archive::SessionRecord session;
    QList<archive::ResultRecord> results;  ///< oldest first; the newest is "the" result
    /// Optional plots: azimuth convergence (time s, azimuth rad, sigma rad) and residuals
    /// (time s, rad/s), as recomputed from the raw data.
    std::vector<std::array<double, 3>> convergence;
    std::vector<std::array<double, 2>> residuals;
    /// Encoder harmonics k >= 2 in the residuals, recomputed from the raw data with the plots.
    std::optional<TurntableHarmonicsVerdict> harmonics;
    /// The quality checks of the newest result (empty: none printed).
    QList<QaMark> quality;
};

/// Mean, standard deviation and spread of the latest azimuths of sessions (circular mean).
struct Repeatability {
    int sessions = 0;
    double mean_rad = 0.0, std_rad = 0.0, spread_rad = 0.0;
};
Repeatability repeatability(const QList<ReportSession>& sessions);

/// JSON of one session with all its results (UTF-8, indented).
QByteArray sessionJson(const ReportSession& s);
/// CSV of sessions, one row each with its latest result; RFC 4180 quoting.
QByteArray sessionsCsv(const QList<ReportSession>& sessions);
/// CSV of raw samples: sequence,time_us,gyro_count,encoder_count,flags,temperature_c,tilt_x_rad,tilt_y_rad.
QByteArray samplesCsv(std::span<const Sample> samples);

/// The PDF report. Needs a QGuiApplication (offscreen is fine). "" or an error naming the file.
[[nodiscard]] QString writePdf(const QString& path, const QList<ReportSession>& sessions);

/// Write bytes to a file atomically (nf::writeFileAtomically: complete or absent, a device
/// or FIFO written in place, never replaced); "" or an error naming the file and the cause.
[[nodiscard]] QString writeFile(const QString& path, const QByteArray& bytes);

}  // namespace nf::report
