// The quality checks behind the result panel's traffic lights: each figure of a finished (or
// live) session judged against what the instrument model expects, with a sentence saying what
// is wrong and what to do. The thresholds live here, once, with the reasons for them.
#pragma once

#include <QList>
#include <QString>

#include "app/session/session_controller.h"
#include "core/result_quality.h"

namespace nf::op {

enum class QaLevel { Good, Warning, Bad, Unknown };

struct QaCheck {
    QString key;    ///< stable id: "earth_rate", "residual", "dropped", "rate_stability", "tilt"
    QString title;  ///< short label
    QString value;  ///< the figure as shown
    QaLevel level = QaLevel::Unknown;
    QString advice;  ///< what it means and what to do (the tooltip)
};

/// The checks of a session outcome: Earth-rate ratio, residual RMS, sigma against the plan,
/// implausible increments, dropped samples, table-rate stability, level tilt (meanTilt_rad
/// from the board's tilt sensor). The red thresholds of the first three are the quality
/// gate's `limits` (the same that make a result invalid). An estimate the gate refused
/// (outcome.rejected) is judged on its own figures.
/// `calibration` is the loaded turntable calibration (empty: none), for the periodic-error
/// check of an uncompensated session without reversal.
QList<QaCheck> qualityChecks(const session::SessionOutcome& outcome, double meanTilt_rad, double latitude_rad,
                             const QualityLimits& limits = {}, const HarmonicSeries& calibration = {});

/// Every check qualityChecks() gives, in its order, with its key and title and nothing judged
/// (what a panel shows before a session has ended).
QList<QaCheck> blankQualityChecks();

/// The worst level of a list (Unknown counts below Good).
QaLevel worstLevel(const QList<QaCheck>& checks);

}  // namespace nf::op
