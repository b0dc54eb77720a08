#include "ui/job_line_dialog.h"

#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include "ui/job_angle_field.h"

namespace nf::ui {

JobLineDialog::JobLineDialog(bool knownEdge, Apply apply, QWidget* parent)
    : JobEntryDialog(parent), knownEdge_(knownEdge), apply_(std::move(apply)) {
    setObjectName(knownEdge ? QStringLiteral("knownEdgeDialog") : QStringLiteral("edgeToOrientDialog"));
    auto* form = new QFormLayout;
    nameLabel_ = new QLabel(this);
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("lineName"));
    name_->setPlaceholderText(knownEdge ? QStringLiteral("K1-K2") : QStringLiteral("P1-P2"));
    form->addRow(nameLabel_, name_);
    if (knownEdge) {
        azimuthLabel_ = new QLabel(this);
        azimuth_ = new AngleField(false, this);
        azimuth_->setObjectName(QStringLiteral("gridAzimuth"));
        sigmaLabel_ = new QLabel(this);
        sigma_ = new AngleField(true, this);
        sigma_->setObjectName(QStringLiteral("gridAzimuthSigma"));
        form->addRow(azimuthLabel_, azimuth_);
        form->addRow(sigmaLabel_, sigma_);
    }
    fieldsLayout()->addLayout(form);
    auto* points = new QHBoxLayout;
    station_ = new StationFields(this);
    station_->setObjectName(QStringLiteral("stationFields"));
    target_ = new StationFields(this);
    target_->setObjectName(QStringLiteral("targetFields"));
    points->addWidget(station_);
    points->addWidget(target_);
    fieldsLayout()->addLayout(points);
    retranslate();
}

void JobLineDialog::retranslate() {
    setWindowTitle(knownEdge_ ? tr("Add a known edge") : tr("Add a line to orient"));
    nameLabel_->setText(tr("Line name"));
    if (azimuthLabel_) azimuthLabel_->setText(tr("Grid azimuth α₀"));
    if (sigmaLabel_) sigmaLabel_->setText(tr("σ of α₀"));
    station_->setRole(tr("Station"));
    target_->setRole(tr("Target"));
}

void JobLineDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    JobEntryDialog::changeEvent(event);
}

QString JobLineDialog::submit() {
    LineEntry e;
    e.line.name = name_->text().trimmed().toStdString();
    if (e.line.name.empty()) return tr("Line name: enter a name.");
    e.line.knownEdge = knownEdge_;
    if (knownEdge_) {
        double alpha = 0.0;
        if (azimuth_->isEmpty()) return tr("Grid azimuth α₀: a known edge needs its grid azimuth.");
        if (QString why = azimuth_->read(alpha); !why.isEmpty()) return tr("Grid azimuth α₀: %1").arg(why);
        e.line.gridAzimuth_rad = alpha;
        if (!sigma_->isEmpty())
            if (QString why = sigma_->read(e.line.gridAzimuthSigma_rad); !why.isEmpty())
                return tr("σ of α₀: %1").arg(why);
    }
    if (QString why = station_->read(e.station); !why.isEmpty()) return why;
    if (QString why = target_->read(e.target); !why.isEmpty()) return why;
    e.line.station = e.station.name.toStdString();
    e.line.target = e.target.name.toStdString();
    return apply_(e);
}

}  // namespace nf::ui
