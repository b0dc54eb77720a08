// A new orientation job: its name, the instrument, the procedure ("3-2-3"), the tolerance
// preset (15″ class, 25″ class or the project's own four limits) and the unit of its report.
#pragma once

#include <functional>
#include <string>

#include "survey/procedure.h"
#include "survey/project_units.h"
#include "survey/tolerances.h"
#include "ui/job_entry_dialog.h"

class QComboBox;
class QLineEdit;
class QLabel;
class QGroupBox;

namespace nf::ui {

class AngleField;

struct NewJobEntry {
    std::string name;
    std::string instrument;
    survey::Procedure procedure;
    survey::TolerancePreset preset = survey::TolerancePreset::Class15;
    survey::ToleranceLimits customLimits;  ///< with the custom preset
    survey::ProjectUnit unit = survey::ProjectUnit::Dms;
};

class JobNewDialog : public JobEntryDialog {
    Q_OBJECT
public:
    /// `apply` creates the job: "" or what is wrong (the dialog then stays open).
    using Apply = std::function<QString(const NewJobEntry&)>;
    JobNewDialog(const QString& instrument, Apply apply, QWidget* parent = nullptr);

    QLineEdit* nameEdit() const { return name_; }
    QLineEdit* instrumentEdit() const { return instrument_; }
    QLineEdit* procedureEdit() const { return procedure_; }
    QComboBox* presetBox() const { return preset_; }
    QComboBox* unitBox() const { return unit_; }
    /// The custom limits: run spread, mean error, drift, independent orientations.
    AngleField* limitField(int i) const { return limits_[i]; }

protected:
    QString submit() override;

private:
    void showPreset();

    Apply apply_;
    QLineEdit* name_;
    QLineEdit* instrument_;
    QLineEdit* procedure_;
    QComboBox* preset_;
    QComboBox* unit_;
    QGroupBox* custom_;
    AngleField* limits_[4];
};

}  // namespace nf::ui
