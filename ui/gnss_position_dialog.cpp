#include "ui/gnss_position_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/presentation/planning.h"
#include "core/units.h"

namespace nf::ui {

using nf::devices::GnssPosition;
using nf::devices::GnssState;

namespace {

QLabel* valueLabel(QWidget* parent, const char* name) {
    auto* l = new QLabel(QStringLiteral("–"), parent);
    l->setObjectName(QString::fromLatin1(name));
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}

QString degreesText(double rad) { return QString::number(nf::units::radToDeg(rad), 'f', 8) + QStringLiteral("°"); }

}  // namespace

GnssPositionDialog::GnssPositionDialog(nf::op::AppSettings& settings, nf::devices::GnssReceiverFactory factory,
                                       QWidget* parent)
    : QDialog(parent), settings_(settings), factory_(std::move(factory)) {
    setWindowTitle(tr("Position from GNSS"));
    auto* box = new QVBoxLayout(this);
    auto* portForm = new QFormLayout;
    port_ = new QComboBox(this);
    port_->setObjectName(QStringLiteral("gnssPort"));
    port_->setEditable(true);
    port_->setInsertPolicy(QComboBox::NoInsert);
    port_->setMinimumContentsLength(22);
    port_->addItems(nf::op::availableSerialPorts());
    port_->lineEdit()->setPlaceholderText(tr("/dev/ttyUSB0, or a path such as /dev/pts/3"));
    baud_ = new QComboBox(this);
    baud_->setObjectName(QStringLiteral("gnssBaud"));
    baud_->setEditable(true);
    for (int b : {4800, 9600, 19200, 38400, 57600, 115200, 230400}) baud_->addItem(QString::number(b));
    const nf::op::GnssPortChoice remembered = settings_.gnssPort();
    port_->setCurrentText(remembered.port);
    baud_->setCurrentText(QString::number(remembered.baud));
    open_ = new QPushButton(tr("&Open"), this);
    open_->setObjectName(QStringLiteral("gnssOpen"));
    portForm->addRow(tr("Receiver &port:"), port_);
    portForm->addRow(tr("&Baud rate:"), baud_);
    portForm->addRow(QString(), open_);
    box->addLayout(portForm);

    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("gnssStatus"));
    status_->setWordWrap(true);
    box->addWidget(status_);

    auto* fix = new QFormLayout;
    quality_ = valueLabel(this, "gnssQuality");
    satellites_ = valueLabel(this, "gnssSatellites");
    hdop_ = valueLabel(this, "gnssHdop");
    latitude_ = valueLabel(this, "gnssLatitude");
    longitude_ = valueLabel(this, "gnssLongitude");
    height_ = valueLabel(this, "gnssHeight");
    age_ = valueLabel(this, "gnssAge");
    refused_ = valueLabel(this, "gnssRefused");
    refused_->setWordWrap(true);
    fix->addRow(tr("Fix quality:"), quality_);
    fix->addRow(tr("Satellites in use:"), satellites_);
    fix->addRow(tr("HDOP:"), hdop_);
    fix->addRow(tr("Latitude:"), latitude_);
    fix->addRow(tr("Longitude:"), longitude_);
    fix->addRow(tr("Height:"), height_);
    fix->addRow(tr("Fix age:"), age_);
    fix->addRow(tr("Refused:"), refused_);
    box->addLayout(fix);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    accept_ = buttons->addButton(tr("&Accept position"), QDialogButtonBox::AcceptRole);
    accept_->setObjectName(QStringLiteral("gnssAccept"));
    box->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &GnssPositionDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &GnssPositionDialog::reject);
    connect(open_, &QPushButton::clicked, this, &GnssPositionDialog::openReceiver);
    connect(&tick_, &QTimer::timeout, this, &GnssPositionDialog::refresh);
    tick_.setInterval(500);
    refresh();
}

GnssPositionDialog::~GnssPositionDialog() { closeReceiver(); }

std::optional<double> GnssPositionDialog::siteHeight(const GnssPosition& p) {
    if (const std::optional<double> h = p.ellipsoidalHeight_m()) return h;
    return p.mslHeight_m;
}

void GnssPositionDialog::openReceiver() {
    closeReceiver();
    const QString port = port_->currentText().trimmed();
    bool ok = false;
    const int baud = baud_->currentText().trimmed().toInt(&ok);
    if (port.isEmpty()) {
        status_->setText(tr("Enter the receiver's serial port."));
        return;
    }
    if (!ok || baud <= 0) {
        status_->setText(tr("Baud rate: '%1' is not a positive whole number.").arg(baud_->currentText()));
        return;
    }
    receiver_ = factory_(port, baud);
    QString error;
    if (!receiver_->open(&error)) {
        receiver_.reset();
        status_->setText(tr("Cannot open the receiver: %1").arg(error));
        refresh();
        return;
    }
    (void)settings_.setGnssPort({port, baud});  // in range: checked above
    connect(receiver_.get(), &nf::devices::GnssReceiver::updated, this, &GnssPositionDialog::refresh);
    connect(receiver_.get(), &nf::devices::GnssReceiver::disconnected, this, [this](const QString& reason) {
        receiver_.reset();
        tick_.stop();
        status_->setText(tr("The receiver was lost: %1").arg(reason));
        refresh();
    });
    status_->setText(tr("Reading %1 …").arg(receiver_->description()));
    tick_.start();
    refresh();
}

void GnssPositionDialog::closeReceiver() {
    tick_.stop();
    if (receiver_) receiver_->close();
    receiver_.reset();
}

QString GnssPositionDialog::qualityText(nf::gnss::FixQuality q) const {
    using Q = nf::gnss::FixQuality;
    switch (q) {
    case Q::None: return tr("no fix");
    case Q::Gps: return tr("GPS fix");
    case Q::Dgps: return tr("differential GPS fix");
    case Q::Pps: return tr("PPS fix");
    case Q::RtkFixed: return tr("RTK fixed");
    case Q::RtkFloat: return tr("RTK float");
    case Q::Estimated: return tr("estimated (dead reckoning): not a fix");
    case Q::Manual: return tr("manual input: not a fix");
    case Q::Simulation: return tr("simulation mode: not a fix");
    }
    return tr("unknown");
}

void GnssPositionDialog::refresh() {
    const GnssState s = receiver_ ? receiver_->state() : GnssState{};
    const std::optional<GnssPosition> usable = s.usablePosition();
    const QString none = QStringLiteral("–");
    quality_->setText(s.receiving ? qualityText(s.quality) : (receiver_ ? tr("waiting for GGA sentences") : none));
    satellites_->setText(s.satellites >= 0 ? QString::number(s.satellites) : none);
    hdop_->setText(s.hdop ? QString::number(*s.hdop, 'f', 1) : none);
    latitude_->setText(usable ? degreesText(usable->latitude_rad) + QStringLiteral("  (") +
                                    QString::fromStdString(nf::units::formatLatitude(usable->latitude_rad, 3)) +
                                    QStringLiteral(")")
                              : none);
    longitude_->setText(usable ? degreesText(usable->longitude_rad) : none);
    if (!usable) height_->setText(none);
    else if (const std::optional<double> h = usable->ellipsoidalHeight_m())
        height_->setText(tr("%1 m ellipsoidal (%2 m above sea level, geoid separation %3 m)")
                             .arg(*h, 0, 'f', 2)
                             .arg(*usable->mslHeight_m, 0, 'f', 2)
                             .arg(*usable->geoidSeparation_m, 0, 'f', 2));
    else if (usable->mslHeight_m)
        height_->setText(tr("%1 m above mean sea level (the receiver sends no geoid separation: the site takes "
                            "this height)")
                             .arg(*usable->mslHeight_m, 0, 'f', 2));
    else height_->setText(tr("not sent (the site's height is kept)"));
    age_->setText(s.fixAge_s && s.position ? tr("%1 s").arg(*s.fixAge_s, 0, 'f', 1) : none);
    const nf::devices::GnssCounters c = receiver_ ? receiver_->counters() : nf::devices::GnssCounters{};
    refused_->setText(c.problems() == 0 ? tr("nothing")
                                        : tr("%1 bad checksums, %2 without checksum, %3 over-long, %4 malformed, "
                                             "%5 garbage bytes; last: %6")
                                              .arg(c.badChecksum)
                                              .arg(c.noChecksum)
                                              .arg(c.overlong)
                                              .arg(c.malformed)
                                              .arg(c.garbageBytes)
                                              .arg(c.lastProblem));
    accept_->setEnabled(usable.has_value());
    open_->setText(receiver_ ? tr("Re&open") : tr("&Open"));
}

void GnssPositionDialog::accept() {
    const std::optional<GnssPosition> usable = receiver_ ? receiver_->state().usablePosition() : std::nullopt;
    if (!usable) return;  // the fix went while the button was pressed
    accepted_ = usable;
    closeReceiver();
    QDialog::accept();
}

}  // namespace nf::ui
