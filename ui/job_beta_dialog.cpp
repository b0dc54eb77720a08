#include "ui/job_beta_dialog.h"

#include <QFormLayout>
#include <QLabel>

#include "ui/job_angle_field.h"

namespace nf::ui {

JobBetaDialog::JobBetaDialog(const QString& where, const QString& measured, Apply apply, QWidget* parent)
    : JobEntryDialog(parent), apply_(std::move(apply)) {
    setObjectName(QStringLiteral("betaDialog"));
    setWindowTitle(tr("Angle to the target"));
    auto* form = new QFormLayout;
    auto* run = new QLabel(where, this);
    run->setObjectName(QStringLiteral("betaWhere"));
    run->setWordWrap(true);
    form->addRow(tr("Run"), run);
    form->addRow(tr("Measured T"), new QLabel(measured, this));
    beta_ = new AngleField(false, this);
    beta_->setObjectName(QStringLiteral("beta"));
    sigma_ = new AngleField(true, this);
    sigma_->setObjectName(QStringLiteral("betaSigma"));
    form->addRow(tr("β (reference direction → target, clockwise)"), beta_);
    form->addRow(tr("σ of β"), sigma_);
    fieldsLayout()->addLayout(form);
}

QString JobBetaDialog::submit() {
    BetaEntry e;
    if (beta_->isEmpty()) return tr("β: enter the angle to the target.");
    if (QString why = beta_->read(e.beta_rad); !why.isEmpty()) return tr("β: %1").arg(why);
    if (!sigma_->isEmpty())
        if (QString why = sigma_->read(e.sigma_rad); !why.isEmpty()) return tr("σ of β: %1").arg(why);
    return apply_(e);
}

}  // namespace nf::ui
