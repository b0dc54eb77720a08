// Connect: the turntable and gyro serial ports (enumerated, refreshed while the dialog is
// open, or typed, such as /dev/pts/N) with their baud rates, or the simulator with its
// parameters (true azimuth, gyro noise, encoder error, time scale); a device profile for each
// device (built-in, or a file); "Test connection" reads the devices for two seconds before
// any session (app/station/connection_probe.h) and shows what came.
#pragma once

#include <QDialog>
#include <QTimer>

#include <memory>

#include "app/station/connection_probe.h"
#include "app/station/simulator_presets.h"
#include "core/params.h"
#include "devices/device_factory.h"

class QCheckBox;
class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QRadioButton;

namespace nf::ui {

struct ConnectionChoice {
    bool simulator = true;
    QString turntablePort, gyroPort;
    qint32 turntableBaud = 115200, gyroBaud = 921600;
    /// Frame profile of the board and device profile of the turntable: files, "" = built-in.
    /// The gyro profile applies to the simulator too (the simulated board becomes one of its
    /// kind); the turntable profile to serial devices only.
    QString gyroProfile, turntableProfile;
    op::SimulatorChoice simulation;
};

/// The devices a choice describes; the simulator runs at `site` with `instrument`.
devices::DeviceSettings deviceSettingsFor(const ConnectionChoice& choice, const Site& site,
                                          const Instrument& instrument);

class ConnectionDialog : public QDialog {
    Q_OBJECT
public:
    explicit ConnectionDialog(QWidget* parent = nullptr);

    void setChoice(const ConnectionChoice& choice);
    ConnectionChoice choice() const;
    /// Re-read the serial ports now (also done every second while the dialog is shown).
    void refreshPorts();
    QStringList listedPorts() const;
    /// The site and instrument a simulated test connection runs with (default: the defaults).
    void setSimulationContext(const Site& site, const Instrument& instrument);
    /// How long "Test connection" reads (default 2000 ms; tests shorten it).
    void setTestDuration(int ms) { testDuration_ms_ = ms; }
    /// Start the test (the button's action); testFinished() follows.
    void testConnection();
    QString testReport() const;

signals:
    void testFinished();

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void updateEnabled();
    void validate();
    void chooseProfile(QString& path, const QString& title);
    void showProfiles();
    void showTestResult(const op::ConnectionProbeResult& r);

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
    QLabel* gyroProfileLabel_;
    QLabel* turntableProfileLabel_;
    QString gyroProfile_, turntableProfile_;
    QString gyroProfileError_;
    QString turntableProfileError_;
    QPushButton* testButton_;
    QLabel* testResult_;
    std::unique_ptr<op::ConnectionProbe> probe_;
    int testDuration_ms_ = 2000;
    Site site_;
    Instrument instrument_;
    QLabel* error_;
    QDialogButtonBox* buttons_;
    QTimer refresh_;
    QStringList ports_;
};

}  // namespace nf::ui
