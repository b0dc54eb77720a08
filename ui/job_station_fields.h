// The fields of one point of a line (the station or the target): its name and, optionally,
// its position as latitude/longitude/height or as grid E/N with a CRS code or a central
// meridian. It reads the texts into numbers (naming the field it cannot read); whether the
// position is possible and the CRS known is runs::makeStation's check (through geodesy).
#pragma once

#include <QGroupBox>
#include <QList>

#include <optional>
#include <string>

#include "app/station/station_position.h"
#include "devices/gnss/gnss_receiver.h"

class QComboBox;
class QLineEdit;
class QStackedWidget;
class QLabel;
class QFormLayout;
class QPushButton;

namespace nf::op {
class AppSettings;
}  // namespace nf::op

namespace nf::ui {

class StationFields : public QGroupBox {
    Q_OBJECT
public:
    enum class Mode { None, Geodetic, Grid };
    enum class GridKind { CrsCode, CentralMeridian };

    explicit StationFields(QWidget* parent = nullptr);

    /// The title of the group ("Station", "Target"), used in messages too.
    void setRole(const QString& role);
    /// Read the fields; "" or "Station latitude: …" naming the field.
    QString read(runs::StationEntry& out) const;
    /// Whether a position is given (a point without one may name a station the job has).
    bool hasPosition() const;

    /// Offer "Position from GNSS…": a receiver's accepted fix fills latitude, longitude and
    /// height (the GNSS dialog accepts only a usable fix). The port is remembered in `settings`.
    void offerGnss(op::AppSettings& settings, devices::GnssReceiverFactory factory = devices::makeNmeaGnssReceiver);
    QPushButton* gnssButton() const { return gnss_; }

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
    void positionFromGnss();

    QString role_;
    QComboBox* mode_;
    QComboBox* gridKind_;
    QLineEdit *name_, *latitude_, *longitude_, *height_, *easting_, *northing_, *crs_, *centralMeridian_;
    QFormLayout* form_;
    QPushButton* gnss_ = nullptr;
    op::AppSettings* settings_ = nullptr;
    devices::GnssReceiverFactory gnssFactory_;
    QList<QLabel*> labels_;
};

}  // namespace nf::ui
