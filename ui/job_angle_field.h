// An angle typed in a unit the operator picks (degrees/DMS, mil 6400, gon, mil 6000, and
// arcseconds for a σ): a line edit with a unit box, read into radians.
#pragma once

#include <QWidget>

#include "core/units.h"

class QComboBox;
class QLineEdit;

namespace nf::ui {

class AngleField : public QWidget {
    Q_OBJECT
public:
    /// `small`: a σ, offered in arcseconds first; otherwise an azimuth or angle, in degrees first.
    explicit AngleField(bool small, QWidget* parent = nullptr);

    void setUnit(units::AngleUnit unit);
    units::AngleUnit unit() const;
    /// "" and the angle, or why the text cannot be read (an empty field: "empty").
    QString read(double& rad) const;
    bool isEmpty() const;

    QLineEdit* edit() const { return edit_; }
    QComboBox* unitBox() const { return unit_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();

    QLineEdit* edit_;
    QComboBox* unit_;
};

}  // namespace nf::ui
