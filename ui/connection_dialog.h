// Connect: the turntable and gyro serial ports (enumerated, refreshed while the dialog is
// open, or typed, such as /dev/pts/N) with their baud rates, or the simulator with its
// parameters (true azimuth, gyro noise, encoder error, time scale).
#pragma once

#include <QDialog>
#include <QTimer>

#include "app/station/simulator_presets.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QRadioButton;

namespace nf::ui {

struct ConnectionChoice {
    bool simulator = true;
    QString turntablePort, gyroPort;
    qint32 turntableBaud = 115200, gyroBaud = 921600;
    op::SimulatorChoice simulation;
};

class ConnectionDialog : public QDialog {
    Q_OBJECT
public:
    explicit ConnectionDialog(QWidget* parent = nullptr);

    void setChoice(const ConnectionChoice& choice);
    ConnectionChoice choice() const;
    /// Re-read the serial ports now (also done every second while the dialog is shown).
    void refreshPorts();
    QStringList listedPorts() const;

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void updateEnabled();
    void validate();

    QRadioButton* serial_;
    QRadioButton* simulator_;
    QGroupBox* serialBox_;
    QGroupBox* simBox_;
    QComboBox* turntablePort_;
    QComboBox* gyroPort_;
    QComboBox* turntableBaud_;
    QComboBox* gyroBaud_;
    QDoubleSpinBox* azimuth_;
    QDoubleSpinBox* arw_;
    QCheckBox* encoderError_;
    QComboBox* timeScale_;
    QLabel* error_;
    QDialogButtonBox* buttons_;
    QTimer refresh_;
    QStringList ports_;
};

}  // namespace nf::ui
