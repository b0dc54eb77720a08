// "Position from GNSS…": opens a GNSS receiver's port (remembered in the settings), shows its
// fix quality, satellites, HDOP and position live, and offers the position with "Accept" only
// while there is a usable fix. The receiver comes from a factory (the NMEA receiver of
// devices/gnss, or a test's fake): the dialog sees the interface only, never a port.
#pragma once

#include <QDialog>
#include <QTimer>

#include <memory>
#include <optional>

#include "app/settings/app_settings.h"
#include "devices/gnss/gnss_receiver.h"

class QComboBox;
class QLabel;
class QPushButton;

namespace nf::ui {

class GnssPositionDialog : public QDialog {
    Q_OBJECT
public:
    GnssPositionDialog(nf::op::AppSettings& settings, nf::devices::GnssReceiverFactory factory,
                       QWidget* parent = nullptr);
    ~GnssPositionDialog() override;

    /// The position accepted (set when the dialog was accepted with a fix).
    std::optional<nf::devices::GnssPosition> acceptedPosition() const { return accepted_; }
    /// The height the site should take: ellipsoidal when the receiver gives the geoid
    /// separation, otherwise the height above mean sea level.
    static std::optional<double> siteHeight(const nf::devices::GnssPosition& p);

    /// Open (or reopen) the port shown in the fields.
    void openReceiver();
    void closeReceiver();
    QPushButton* acceptButton() const { return accept_; }

    void accept() override;

private:
    void refresh();
    QString qualityText(nf::gnss::FixQuality quality) const;

    nf::op::AppSettings& settings_;
    nf::devices::GnssReceiverFactory factory_;
    std::unique_ptr<nf::devices::GnssReceiver> receiver_;
    std::optional<nf::devices::GnssPosition> accepted_;
    QTimer tick_;  // the fix ages even when nothing arrives
    QComboBox *port_ = nullptr, *baud_ = nullptr;
    QPushButton *open_ = nullptr, *accept_ = nullptr;
    QLabel *status_ = nullptr, *quality_ = nullptr, *satellites_ = nullptr, *hdop_ = nullptr, *latitude_ = nullptr,
           *longitude_ = nullptr, *height_ = nullptr, *age_ = nullptr, *refused_ = nullptr;
};

}  // namespace nf::ui
