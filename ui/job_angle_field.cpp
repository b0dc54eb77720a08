#include "ui/job_angle_field.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLineEdit>

#include "ui/entry_text.h"
#include "ui/unit_labels.h"

namespace nf::ui {

AngleField::AngleField(bool small, QWidget* parent) : QWidget(parent) {
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    edit_ = new QLineEdit(this);
    edit_->setObjectName(QStringLiteral("angleText"));
    unit_ = new QComboBox(this);
    unit_->setObjectName(QStringLiteral("angleUnit"));
    QList<units::AngleUnit> choices = azimuthUnits();
    if (small) choices.prepend(units::AngleUnit::Arcsec);
    for (units::AngleUnit u : choices) unit_->addItem(QString(), static_cast<int>(u));
    row->addWidget(edit_, 1);
    row->addWidget(unit_);
    retranslate();
}

void AngleField::retranslate() {
    for (int i = 0; i < unit_->count(); ++i)
        unit_->setItemText(i, angleUnitLabel(static_cast<units::AngleUnit>(unit_->itemData(i).toInt())));
}

void AngleField::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void AngleField::setUnit(units::AngleUnit unit) {
    const int i = unit_->findData(static_cast<int>(unit));
    if (i >= 0) unit_->setCurrentIndex(i);
}

units::AngleUnit AngleField::unit() const { return static_cast<units::AngleUnit>(unit_->currentData().toInt()); }

bool AngleField::isEmpty() const { return edit_->text().trimmed().isEmpty(); }

QString AngleField::read(double& rad) const {
    if (isEmpty()) return tr("empty");
    return parseAngleText(edit_->text(), unit(), rad);
}

}  // namespace nf::ui
