// The small dialog of the archive browser's "Reprocess...": which options to run the
// estimator again with on a stored session. It only collects choices; the browser runs
// op::reprocess with them.
#pragma once

#include <QDialog>

#include "app/station/reprocess.h"

class QCheckBox;

namespace nf::ui {

class ReprocessDialog : public QDialog {
    Q_OBJECT
public:
    /// `calibrationName` empty: no calibration is loaded, compensation cannot be chosen.
    /// `initial` preselects the choices (its compensation series is ignored; a non-empty
    /// calibrationName with initialCompensation checks the box).
    ReprocessDialog(const QString& sessionLabel, const QString& calibrationName, const op::ReprocessOptions& initial,
                    bool initialCompensation, QWidget* parent = nullptr);

    /// The choices, without the calibration series (the caller adds it when compensate()).
    op::ReprocessOptions options() const;
    bool compensate() const;

    QCheckBox* compensationBox() const { return compensate_; }
    QCheckBox* wholeTurnsBox() const { return wholeTurns_; }
    QCheckBox* driftBox() const { return drift_; }
    QCheckBox* biasBox() const { return bias_; }

private:
    QCheckBox* compensate_;
    QCheckBox* wholeTurns_;
    QCheckBox* drift_;
    QCheckBox* bias_;
};

}  // namespace nf::ui
