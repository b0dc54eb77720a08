// A line of the job: a known edge (its name, the station and target, the grid azimuth α₀ in
// any unit and its σ) or an edge to orient (name, station, target). The points may carry a
// position (latitude/longitude/height, or grid E/N with a CRS code or a central meridian).
#pragma once

#include <functional>

#include "ui/job_entry_dialog.h"
#include "ui/job_station_fields.h"

class QLineEdit;

namespace nf::ui {

class AngleField;

/// A line as typed, with its two points (a point without a position may name a station the
/// job has already).
struct LineEntry {
    survey::Line line;
    runs::StationEntry station;
    runs::StationEntry target;
};

class JobLineDialog : public JobEntryDialog {
    Q_OBJECT
public:
    /// `apply` validates and adds the line: "" or what is wrong (the dialog then stays open).
    using Apply = std::function<QString(const LineEntry&)>;
    JobLineDialog(bool knownEdge, Apply apply, QWidget* parent = nullptr);

    QLineEdit* nameEdit() const { return name_; }
    StationFields* stationFields() const { return station_; }
    StationFields* targetFields() const { return target_; }
    AngleField* azimuthField() const { return azimuth_; }
    AngleField* sigmaField() const { return sigma_; }

protected:
    QString submit() override;
    void changeEvent(QEvent* event) override;

private:
    void retranslate();

    bool knownEdge_;
    Apply apply_;
    QLineEdit* name_;
    StationFields* station_;
    StationFields* target_;
    AngleField* azimuth_ = nullptr;
    AngleField* sigma_ = nullptr;
    QLabel *nameLabel_, *azimuthLabel_ = nullptr, *sigmaLabel_ = nullptr;
};

}  // namespace nf::ui
