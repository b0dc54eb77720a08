#include "ui/reprocess_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace nf::ui {

ReprocessDialog::ReprocessDialog(const QString& sessionLabel, const QString& calibrationName,
                                 const op::ReprocessOptions& initial, bool initialCompensation, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Reprocess session"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Run the estimator again over the raw samples of %1. The result is added to the "
                                "session; earlier results are kept.")
                                 .arg(sessionLabel.toHtmlEscaped()),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);

    const bool haveCalibration = !calibrationName.isEmpty();
    compensate_ = new QCheckBox(
        haveCalibration ? tr("Compensate the encoder with the current calibration (%1)").arg(calibrationName)
                        : tr("Compensate the encoder (no calibration is loaded)"),
        this);
    compensate_->setObjectName(QStringLiteral("reprocessCompensation"));
    compensate_->setEnabled(haveCalibration);
    compensate_->setChecked(haveCalibration && initialCompensation);
    compensate_->setToolTip(haveCalibration ? tr("Remove the turntable's periodic angle error f(α) before the fit.")
                                            : tr("Load a turntable calibration first (Calibration menu)."));
    wholeTurns_ = new QCheckBox(tr("Whole turns only"), this);
    wholeTurns_->setObjectName(QStringLiteral("reprocessWholeTurns"));
    wholeTurns_->setChecked(initial.wholeTurns);
    wholeTurns_->setToolTip(tr("Use only whole turns of each direction: higher encoder harmonics then cancel."));
    drift_ = new QCheckBox(tr("Fit a linear gyro drift"), this);
    drift_->setObjectName(QStringLiteral("reprocessDrift"));
    drift_->setChecked(initial.driftTerm);
    drift_->setToolTip(
        tr("Add a bias-drift column to the fit (for long sessions with a drifting gyro); "
           "costs some precision."));
    bias_ = new QCheckBox(tr("Fit a constant gyro bias"), this);
    bias_->setObjectName(QStringLiteral("reprocessBias"));
    bias_->setChecked(initial.biasTerm);
    bias_->setToolTip(
        tr("The constant column absorbs gyro bias, scale-factor and tilt errors. Leave it on unless "
           "you know why not."));
    layout->addWidget(compensate_);
    layout->addWidget(wholeTurns_);
    layout->addWidget(drift_);
    layout->addWidget(bias_);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Reprocess"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

op::ReprocessOptions ReprocessDialog::options() const {
    op::ReprocessOptions o;
    o.wholeTurns = wholeTurns_->isChecked();
    o.driftTerm = drift_->isChecked();
    o.biasTerm = bias_->isChecked();
    return o;
}

bool ReprocessDialog::compensate() const { return compensate_->isEnabled() && compensate_->isChecked(); }

}  // namespace nf::ui
