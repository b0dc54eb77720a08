#include "ui/job_new_dialog.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>

#include "ui/job_angle_field.h"

namespace nf::ui {

JobNewDialog::JobNewDialog(const QString& instrument, Apply apply, QWidget* parent)
    : JobEntryDialog(parent), apply_(std::move(apply)) {
    setObjectName(QStringLiteral("newJobDialog"));
    setWindowTitle(tr("New orientation job"));
    auto* form = new QFormLayout;
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("jobName"));
    instrument_ = new QLineEdit(instrument, this);
    instrument_->setObjectName(QStringLiteral("jobInstrument"));
    procedure_ = new QLineEdit(QStringLiteral("3-2-3"), this);
    procedure_->setObjectName(QStringLiteral("jobProcedure"));
    procedure_->setToolTip(tr("Runs on the known edge before, on each edge to orient, on the known edge after"));
    preset_ = new QComboBox(this);
    preset_->setObjectName(QStringLiteral("jobTolerance"));
    preset_->addItem(tr("15″ class (40″, 10″, 40″, 40″)"), static_cast<int>(survey::TolerancePreset::Class15));
    preset_->addItem(tr("25″ class (70″, 15″, 70″, 60″)"), static_cast<int>(survey::TolerancePreset::Class25));
    preset_->addItem(tr("custom limits"), static_cast<int>(survey::TolerancePreset::Custom));
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("jobUnit"));
    unit_->addItem(tr("degrees, minutes, seconds"), static_cast<int>(survey::ProjectUnit::Dms));
    unit_->addItem(tr("decimal degrees"), static_cast<int>(survey::ProjectUnit::Degrees));
    unit_->addItem(tr("gon (400 per turn)"), static_cast<int>(survey::ProjectUnit::Gon));
    unit_->addItem(tr("mil (6400 per turn)"), static_cast<int>(survey::ProjectUnit::Mil6400));
    unit_->addItem(tr("mil (6000 per turn)"), static_cast<int>(survey::ProjectUnit::Mil6000));
    form->addRow(tr("Job name"), name_);
    form->addRow(tr("Instrument"), instrument_);
    form->addRow(tr("Procedure (before-middle-after)"), procedure_);
    form->addRow(tr("Tolerances"), preset_);
    form->addRow(tr("Unit of the report"), unit_);
    fieldsLayout()->addLayout(form);

    custom_ = new QGroupBox(tr("Custom limits"), this);
    auto* cf = new QFormLayout(custom_);
    const QStringList names = {tr("Two runs on one edge differ by at most"), tr("Mean error of an orientation at most"),
                               tr("Constant before/after differs by at most"),
                               tr("Two orientations of a line differ by at most")};
    for (int i = 0; i < 4; ++i) {
        limits_[i] = new AngleField(true, custom_);
        limits_[i]->setObjectName(QStringLiteral("limit%1").arg(i));
        cf->addRow(names[i], limits_[i]);
    }
    fieldsLayout()->addWidget(custom_);
    connect(preset_, &QComboBox::currentIndexChanged, this, &JobNewDialog::showPreset);
    showPreset();
}

void JobNewDialog::showPreset() {
    custom_->setVisible(preset_->currentData().toInt() == static_cast<int>(survey::TolerancePreset::Custom));
}

QString JobNewDialog::submit() {
    NewJobEntry e;
    e.name = name_->text().trimmed().toStdString();
    if (e.name.empty()) return tr("Job name: enter a name.");
    e.instrument = instrument_->text().trimmed().toStdString();
    if (const std::string why = survey::parseProcedure(procedure_->text().trimmed().toStdString(), e.procedure);
        !why.empty())
        return tr("Procedure: %1").arg(QString::fromStdString(why));
    e.preset = static_cast<survey::TolerancePreset>(preset_->currentData().toInt());
    e.unit = static_cast<survey::ProjectUnit>(unit_->currentData().toInt());
    if (e.preset == survey::TolerancePreset::Custom) {
        const QStringList names = {tr("Run spread limit"), tr("Mean error limit"), tr("Drift limit"),
                                   tr("Independent orientations limit")};
        double* values[4] = {&e.customLimits.runSpread_rad, &e.customLimits.orientationMeanError_rad,
                             &e.customLimits.constantDrift_rad, &e.customLimits.independentOrientations_rad};
        for (int i = 0; i < 4; ++i)
            if (QString why = limits_[i]->read(*values[i]); !why.isEmpty()) return tr("%1: %2").arg(names[i], why);
    }
    return apply_(e);
}

}  // namespace nf::ui
