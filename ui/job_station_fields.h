// The fields of one point of a line (the station or the target): its name and, optionally,
// its position as latitude/longitude/height or as grid E/N with a CRS code or a central
// meridian. It reads the texts into numbers (naming the field it cannot read); whether the
// position is possible and the CRS known is the application's check (through geodesy).
#pragma once

#include <QGroupBox>
#include <QList>

#include <optional>
#include <string>

#include "survey/job.h"

class QComboBox;
class QLineEdit;
class QStackedWidget;
class QLabel;
class QFormLayout;

namespace nf::ui {

/// A point as typed: its name and at most one kind of position, with the map grid it is on
/// (a CRS code or the central meridian of a custom transverse Mercator).
struct StationEntry {
    std::string name;
    std::optional<survey::GeodeticPosition> geodetic;
    std::optional<survey::GridPosition> grid;   ///< E/N; its `crs` is the code (as `crs` below)
    std::string crs;                            ///< "EPSG:4547" (empty with a central meridian)
    std::optional<double> centralMeridian_rad;  ///< a custom transverse Mercator's
};

class StationFields : public QGroupBox {
    Q_OBJECT
public:
    enum class Mode { None, Geodetic, Grid };
    enum class GridKind { CrsCode, CentralMeridian };

    explicit StationFields(QWidget* parent = nullptr);

    /// The title of the group ("Station", "Target"), used in messages too.
    void setRole(const QString& role);
    /// Read the fields; "" or "Station latitude: …" naming the field.
    QString read(StationEntry& out) const;

    void setMode(Mode mode);
    void setGridKind(GridKind kind);
    QLineEdit* nameEdit() const { return name_; }
    QLineEdit* latitudeEdit() const { return latitude_; }
    QLineEdit* longitudeEdit() const { return longitude_; }
    QLineEdit* heightEdit() const { return height_; }
    QLineEdit* eastingEdit() const { return easting_; }
    QLineEdit* northingEdit() const { return northing_; }
    QLineEdit* crsEdit() const { return crs_; }
    QLineEdit* centralMeridianEdit() const { return centralMeridian_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void showMode();

    QString role_;
    QComboBox* mode_;
    QComboBox* gridKind_;
    QLineEdit *name_, *latitude_, *longitude_, *height_, *easting_, *northing_, *crs_, *centralMeridian_;
    QFormLayout* form_;
    QList<QLabel*> labels_;
};

}  // namespace nf::ui
