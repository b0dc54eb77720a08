#include "ui/connection_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include "app/presentation/planning.h"
#include "core/units.h"
#include "devices/gyro_profile.h"
#include "devices/modbus/turntable_profile.h"

namespace nf::ui {
namespace {

const QList<qint32> kBauds = {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600, 1000000, 2000000, 3000000};

QComboBox* baudBox(QWidget* parent) {
    auto* c = new QComboBox(parent);
    c->setEditable(true);
    for (qint32 b : kBauds) c->addItem(QString::number(b));
    return c;
}

void setPortText(QComboBox* box, const QString& text) { box->setCurrentText(text); }

QString fieldUnit(protocol::FieldQuantity q) {
    switch (q) {
    case protocol::FieldQuantity::Time: return QStringLiteral(" s");
    case protocol::FieldQuantity::EncoderAngle:
    case protocol::FieldQuantity::TiltX:
    case protocol::FieldQuantity::TiltY: return QStringLiteral(" rad");
    case protocol::FieldQuantity::Temperature: return QStringLiteral(" °C");
    default: return {};
    }
}

}  // namespace

devices::DeviceSettings deviceSettingsFor(const ConnectionChoice& choice, const Site& site,
                                          const Instrument& instrument) {
    devices::DeviceSettings s;
    s.gyroProfile = choice.gyroProfile;
    if (choice.simulator) {
        s.backend = devices::DeviceSettings::Backend::Simulated;
        s.simulation = op::simulationFor(choice.simulation, site, instrument);
        s.timeScale = choice.simulation.timeScale;
    } else {
        s.backend = devices::DeviceSettings::Backend::Serial;
        s.turntablePort = choice.turntablePort;
        s.turntableBaud = choice.turntableBaud;
        // The simulated table has no register map: a turntable profile is for serial drives.
        s.turntableProfile = choice.turntableProfile;
        s.gyroPort = choice.gyroPort;
        s.gyroBaud = choice.gyroBaud;
    }
    return s;
}

ConnectionDialog::ConnectionDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Connect the instrument"));
    auto* box = new QVBoxLayout(this);
    serial_ = new QRadioButton(tr("Instrument on serial ports"), this);
    serial_->setObjectName(QStringLiteral("backendSerial"));
    simulator_ = new QRadioButton(tr("Simulator (no hardware needed)"), this);
    simulator_->setObjectName(QStringLiteral("backendSimulator"));
    box->addWidget(simulator_);
    box->addWidget(serial_);

    serialBox_ = new QGroupBox(tr("Serial ports"), this);
    auto* sf = new QFormLayout(serialBox_);
    turntablePort_ = new QComboBox(serialBox_);
    turntablePort_->setObjectName(QStringLiteral("turntablePort"));
    gyroPort_ = new QComboBox(serialBox_);
    gyroPort_->setObjectName(QStringLiteral("gyroPort"));
    for (QComboBox* c : {turntablePort_, gyroPort_}) {
        c->setEditable(true);
        c->setInsertPolicy(QComboBox::NoInsert);
        c->lineEdit()->setPlaceholderText(tr("/dev/ttyUSB0, or a path such as /dev/pts/3"));
        c->setMinimumContentsLength(22);
    }
    turntableBaud_ = baudBox(serialBox_);
    turntableBaud_->setObjectName(QStringLiteral("turntableBaud"));
    gyroBaud_ = baudBox(serialBox_);
    gyroBaud_->setObjectName(QStringLiteral("gyroBaud"));
    sf->addRow(tr("Turntable controller:"), turntablePort_);
    sf->addRow(tr("Turntable baud rate:"), turntableBaud_);
    sf->addRow(tr("Gyro acquisition board:"), gyroPort_);
    sf->addRow(tr("Gyro baud rate:"), gyroBaud_);
    gyroBaud_->setToolTip(tr("1 kHz sample frames need at least 460800 baud."));
    box->addWidget(serialBox_);

    simBox_ = new QGroupBox(tr("Simulated instrument"), this);
    auto* mf = new QFormLayout(simBox_);
    azimuth_ = new QDoubleSpinBox(simBox_);
    azimuth_->setObjectName(QStringLiteral("simAzimuth"));
    azimuth_->setRange(0.0, 359.9999);
    azimuth_->setDecimals(4);
    azimuth_->setSuffix(QStringLiteral(" °"));
    azimuth_->setWrapping(true);
    arw_ = new QDoubleSpinBox(simBox_);
    arw_->setObjectName(QStringLiteral("simArw"));
    arw_->setRange(0.0, 1.0);
    arw_->setDecimals(5);
    arw_->setSingleStep(0.0001);
    arw_->setSuffix(QStringLiteral(" °/√h"));
    encoderError_ = new QCheckBox(tr("The paper's turntable (eq. 12 angle error, up to about 1° of azimuth bias "
                                     "uncompensated); loads its calibration and compensates"),
                                  simBox_);
    encoderError_->setObjectName(QStringLiteral("simEncoderError"));
    timeScale_ = new QComboBox(simBox_);
    timeScale_->setObjectName(QStringLiteral("simTimeScale"));
    for (double s : {1.0, 10.0, 60.0}) timeScale_->addItem(tr("%1× real time").arg(s), s);
    mf->addRow(tr("True azimuth:"), azimuth_);
    mf->addRow(tr("Gyro noise (ARW):"), arw_);
    mf->addRow(QString(), encoderError_);
    mf->addRow(tr("Speed:"), timeScale_);
    timeScale_->setToolTip(tr("Faster than real time for demonstrations; sessions keep their board-time length."));
    box->addWidget(simBox_);

    auto* profiles = new QGroupBox(tr("Device profiles"), this);
    auto* pf = new QFormLayout(profiles);
    const auto profileRow = [&](const QString& label, QLabel*& shown, QString& path, const QString& name,
                                const QString& title) {
        auto* row = new QHBoxLayout;
        shown = new QLabel(profiles);
        shown->setObjectName(name + QStringLiteral("Label"));
        shown->setWordWrap(true);
        shown->setTextInteractionFlags(Qt::TextSelectableByMouse);
        auto* file = new QPushButton(tr("File…"), profiles);
        file->setObjectName(name + QStringLiteral("File"));
        auto* builtin = new QPushButton(tr("Built-in"), profiles);
        builtin->setObjectName(name + QStringLiteral("Builtin"));
        row->addWidget(shown, 1);
        row->addWidget(file);
        row->addWidget(builtin);
        pf->addRow(label, row);
        connect(file, &QPushButton::clicked, this, [this, &path, title] { chooseProfile(path, title); });
        connect(builtin, &QPushButton::clicked, this, [this, &path] {
            path.clear();
            showProfiles();
        });
    };
    profileRow(tr("Gyro board frames:"), gyroProfileLabel_, gyroProfile_, QStringLiteral("gyroProfile"),
               tr("Frame profile of the acquisition board"));
    profileRow(tr("Turntable controller:"), turntableProfileLabel_, turntableProfile_,
               QStringLiteral("turntableProfile"), tr("Device profile of the turntable controller"));
    box->addWidget(profiles);

    auto* test = new QHBoxLayout;
    testButton_ = new QPushButton(tr("Test connection"), this);
    testButton_->setObjectName(QStringLiteral("testConnection"));
    testButton_->setToolTip(
        tr("Open the ports, read the board for two seconds without moving the table, and show "
           "what arrived."));
    test->addWidget(testButton_);
    test->addStretch(1);
    box->addLayout(test);
    testResult_ = new QLabel(this);
    testResult_->setObjectName(QStringLiteral("testResult"));
    testResult_->setWordWrap(true);
    testResult_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    testResult_->setVisible(false);
    box->addWidget(testResult_);
    connect(testButton_, &QPushButton::clicked, this, &ConnectionDialog::testConnection);

    error_ = new QLabel(this);
    error_->setStyleSheet(QStringLiteral("color: #b00020;"));
    error_->setWordWrap(true);
    box->addWidget(error_);
    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("Connect"));
    box->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(serial_, &QRadioButton::toggled, this, &ConnectionDialog::updateEnabled);
    for (QComboBox* c : {turntablePort_, gyroPort_, turntableBaud_, gyroBaud_})
        connect(c, &QComboBox::currentTextChanged, this, &ConnectionDialog::validate);

    refresh_.setInterval(1000);
    connect(&refresh_, &QTimer::timeout, this, &ConnectionDialog::refreshPorts);
    setChoice(ConnectionChoice{});
    refreshPorts();
}

void ConnectionDialog::showEvent(QShowEvent* event) {
    refreshPorts();
    refresh_.start();
    QDialog::showEvent(event);
}

void ConnectionDialog::hideEvent(QHideEvent* event) {
    refresh_.stop();
    QDialog::hideEvent(event);
}

void ConnectionDialog::refreshPorts() {
    const QStringList now = op::availableSerialPorts();
    if (now == ports_ && turntablePort_->count() == now.size()) return;
    ports_ = now;
    // Keep what the operator typed or picked while the list changes under it.
    for (QComboBox* c : {turntablePort_, gyroPort_}) {
        const QString text = c->currentText();
        const QSignalBlocker block(c);
        c->clear();
        c->addItems(ports_);
        c->setCurrentText(text);
    }
}

QStringList ConnectionDialog::listedPorts() const { return ports_; }

void ConnectionDialog::setSimulationContext(const Site& site, const Instrument& instrument) {
    site_ = site;
    instrument_ = instrument;
}

void ConnectionDialog::chooseProfile(QString& path, const QString& title) {
    const QString start = path.isEmpty() ? QString() : QFileInfo(path).absolutePath();
    const QString chosen = QFileDialog::getOpenFileName(this, title, start, tr("Profiles (*.json);;All files (*)"));
    if (chosen.isEmpty()) return;
    path = chosen;
    showProfiles();
}

// A gyro profile is read at once: a bad file is named here, not at connection time.
void ConnectionDialog::showProfiles() {
    gyroProfileError_.clear();
    if (gyroProfile_.isEmpty()) {
        gyroProfileLabel_->setText(tr("Built-in frame (docs/protocol.md)"));
    } else {
        devices::GyroProfile p;
        if (QString e = devices::loadGyroProfile(gyroProfile_, p); !e.isEmpty()) {
            gyroProfileError_ = e;
            gyroProfileLabel_->setText(QFileInfo(gyroProfile_).fileName());
        } else {
            gyroProfileLabel_->setText(
                tr("%1 — %2 (SHA-256 %3…)").arg(p.name, QFileInfo(p.path).fileName(), p.sha256.left(12)));
        }
    }
    turntableProfileError_.clear();
    if (turntableProfile_.isEmpty()) {
        turntableProfileLabel_->setText(tr("Built-in line protocol (docs/protocol.md)"));
    } else {
        devices::TurntableProfile p;
        if (QString e = devices::loadTurntableProfile(turntableProfile_, p); !e.isEmpty()) {
            turntableProfileError_ = e;
            turntableProfileLabel_->setText(QFileInfo(turntableProfile_).fileName());
        } else {
            turntableProfileLabel_->setText(tr("%1 — %2 (SHA-256 %3…)")
                                                .arg(p.name, QFileInfo(turntableProfile_).fileName(),
                                                     devices::turntableProfileSha256(turntableProfile_).left(12)));
        }
    }
    validate();
}

void ConnectionDialog::testConnection() {
    if (probe_ && probe_->running()) return;
    probe_ = std::make_unique<op::ConnectionProbe>();
    probe_->setDuration(testDuration_ms_);
    connect(probe_.get(), &op::ConnectionProbe::finished, this, &ConnectionDialog::showTestResult);
    testButton_->setEnabled(false);
    testResult_->setVisible(true);
    testResult_->setText(tr("Reading the devices…"));
    probe_->start(deviceSettingsFor(choice(), site_, instrument_));
}

void ConnectionDialog::showTestResult(const op::ConnectionProbeResult& r) {
    QStringList lines;
    if (r.boardConnected) {
        lines << tr("Board: %1").arg(r.boardIdentity.toHtmlEscaped());
        lines << tr("%1 frames in %2 s: %3 frames/s; %4 CRC errors, %5 frames lost, %6 resyncs")
                     .arg(r.frames)
                     .arg(r.seconds, 0, 'f', 1)
                     .arg(r.framesPerSecond(), 0, 'f', 0)
                     .arg(r.crcErrors)
                     .arg(r.lostFrames)
                     .arg(r.resyncs);
        QStringList fields;
        for (const protocol::DecodedField& f : r.lastFrame)
            fields << QStringLiteral("%1 = %2%3")
                          .arg(QString::fromLatin1(protocol::quantityName(f.quantity)))
                          .arg(f.value, 0, 'g', 10)
                          .arg(fieldUnit(f.quantity));
        lines << (fields.isEmpty() ? tr("No sample frame decoded.")
                                   : tr("Last frame: %1").arg(fields.join(QStringLiteral(", "))));
    } else {
        lines << tr("Board: not connected.");
    }
    if (r.turntableConnected)
        lines << tr("Turntable: %1, %2")
                     .arg(r.turntableIdentity.toHtmlEscaped(),
                          r.haveTurntableStatus ? tr("%1 at %2 °/s")
                                                      .arg(devices::stateName(r.turntableStatus.state))
                                                      .arg(units::radToDeg(r.turntableStatus.rate_rad_s), 0, 'f', 3)
                                                : tr("no status reply"));
    else lines << tr("Turntable: not connected.");
    for (const QString& e : r.errors)
        lines << QStringLiteral("<span style=\"color:#b00020\">%1</span>").arg(e.toHtmlEscaped());
    testResult_->setText(lines.join(QStringLiteral("<br>")));
    testButton_->setEnabled(true);
    emit testFinished();
}

QString ConnectionDialog::testReport() const { return testResult_->text(); }

void ConnectionDialog::setChoice(const ConnectionChoice& c) {
    (c.simulator ? simulator_ : serial_)->setChecked(true);
    gyroProfile_ = c.gyroProfile;
    turntableProfile_ = c.turntableProfile;
    setPortText(turntablePort_, c.turntablePort);
    setPortText(gyroPort_, c.gyroPort);
    turntableBaud_->setCurrentText(QString::number(c.turntableBaud));
    gyroBaud_->setCurrentText(QString::number(c.gyroBaud));
    azimuth_->setValue(units::radToDeg(units::wrapTwoPi(c.simulation.azimuth_rad)));
    arw_->setValue(units::radPerSqrtSecToDegPerSqrtHour(c.simulation.arw_rad_sqrt_s));
    encoderError_->setChecked(c.simulation.paperEncoderError);
    const int i = timeScale_->findData(c.simulation.timeScale);
    timeScale_->setCurrentIndex(i >= 0 ? i : 0);
    showProfiles();
    updateEnabled();
}

ConnectionChoice ConnectionDialog::choice() const {
    ConnectionChoice c;
    c.simulator = simulator_->isChecked();
    c.turntablePort = turntablePort_->currentText().trimmed();
    c.gyroPort = gyroPort_->currentText().trimmed();
    c.turntableBaud = turntableBaud_->currentText().toInt();
    c.gyroBaud = gyroBaud_->currentText().toInt();
    c.simulation.azimuth_rad = units::degToRad(azimuth_->value());
    c.simulation.arw_rad_sqrt_s = units::degPerSqrtHourToRadPerSqrtSec(arw_->value());
    c.simulation.paperEncoderError = encoderError_->isChecked();
    c.simulation.timeScale = timeScale_->currentData().toDouble();
    c.gyroProfile = gyroProfile_;
    c.turntableProfile = turntableProfile_;
    return c;
}

void ConnectionDialog::updateEnabled() {
    serialBox_->setEnabled(serial_->isChecked());
    simBox_->setEnabled(simulator_->isChecked());
    validate();
}

void ConnectionDialog::validate() {
    QString problem = gyroProfileError_.isEmpty() ? turntableProfileError_ : gyroProfileError_;
    if (problem.isEmpty() && serial_->isChecked()) {
        bool ok1 = false, ok2 = false;
        const int b1 = turntableBaud_->currentText().toInt(&ok1), b2 = gyroBaud_->currentText().toInt(&ok2);
        if (turntablePort_->currentText().trimmed().isEmpty()) problem = tr("Choose or type the turntable's port.");
        else if (gyroPort_->currentText().trimmed().isEmpty()) problem = tr("Choose or type the gyro board's port.");
        else if (turntablePort_->currentText().trimmed() == gyroPort_->currentText().trimmed())
            problem = tr("The turntable and the gyro board need two different ports.");
        else if (!ok1 || b1 < 50 || b1 > 20000000) problem = tr("Turntable baud rate: not a valid number.");
        else if (!ok2 || b2 < 50 || b2 > 20000000) problem = tr("Gyro baud rate: not a valid number.");
    }
    error_->setText(problem);
    error_->setVisible(!problem.isEmpty());
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
    testButton_->setEnabled(problem.isEmpty() && !(probe_ && probe_->running()));
}

}  // namespace nf::ui
