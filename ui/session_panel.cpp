#include "ui/session_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSpinBox>

#include <cmath>

#include "app/presentation/planning.h"
#include "core/units.h"

namespace nf::ui {
namespace {

constexpr int kCustom = -1;  // item data of the "custom" duration entry

}  // namespace

SessionPanel::SessionPanel(QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::ExpandingFieldsGrow);
    auto label = [this] {
        auto* l = new QLabel(this);
        labels_ << l;
        return l;
    };

    site_ = new QLineEdit(this);
    site_->setObjectName(QStringLiteral("site"));
    form->addRow(label(), site_);

    latitude_ = new QLineEdit(this);
    latitude_->setObjectName(QStringLiteral("latitude"));
    latitudeError_ = new QLabel(this);
    latitudeError_->setStyleSheet(QStringLiteral("color: #b00020;"));
    latitudeError_->setWordWrap(true);
    latitudeError_->hide();
    auto* latBox = new QVBoxLayout;
    latBox->setContentsMargins(0, 0, 0, 0);
    latBox->addWidget(latitude_);
    latBox->addWidget(latitudeError_);
    form->addRow(label(), latBox);

    durationPreset_ = new QComboBox(this);
    durationPreset_->setObjectName(QStringLiteral("durationPreset"));
    for (double s : op::durationPresets()) durationPreset_->addItem(QString(), s);
    durationPreset_->addItem(QString(), kCustom);
    durationPreset_->setCurrentIndex(2);  // 10 min, the paper's session
    customMinutes_ = new QSpinBox(this);
    customMinutes_->setObjectName(QStringLiteral("customMinutes"));
    customMinutes_->setRange(1, 24 * 60);
    customMinutes_->setValue(30);
    auto* durBox = new QHBoxLayout;
    durBox->setContentsMargins(0, 0, 0, 0);
    durBox->addWidget(durationPreset_, 1);
    durBox->addWidget(customMinutes_);
    form->addRow(label(), durBox);
    expected_ = new QLabel(this);
    expected_->setObjectName(QStringLiteral("expectedSigma"));
    expected_->setWordWrap(true);
    // A wrapped label in a form row gets one line's height; room for two keeps it readable.
    expected_->setMinimumHeight(2 * expected_->fontMetrics().lineSpacing() + 2);
    form->addRow(label(), expected_);

    rate_ = new QDoubleSpinBox(this);
    rate_->setObjectName(QStringLiteral("tableRate"));
    rate_->setRange(0.1, 60.0);
    rate_->setDecimals(1);
    rate_->setValue(10.0);
    rate_->setSuffix(QStringLiteral(" °/s"));
    form->addRow(label(), rate_);

    reversal_ = new QCheckBox(this);
    reversal_->setObjectName(QStringLiteral("reversal"));
    form->addRow(QString(), reversal_);
    compensation_ = new QCheckBox(this);
    compensation_->setObjectName(QStringLiteral("compensation"));
    calibrationLabel_ = new QLabel(this);
    calibrationLabel_->setObjectName(QStringLiteral("calibrationName"));
    calibrationLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    calibrationLabel_->setWordWrap(true);
    auto* compBox = new QVBoxLayout;
    compBox->setContentsMargins(0, 0, 0, 0);
    compBox->addWidget(compensation_);
    compBox->addWidget(calibrationLabel_);
    form->addRow(QString(), compBox);

    station_ = new QLineEdit(this);
    station_->setObjectName(QStringLiteral("station"));
    form->addRow(label(), station_);
    operator_ = new QLineEdit(this);
    operator_->setObjectName(QStringLiteral("operator"));
    form->addRow(label(), operator_);
    notes_ = new QPlainTextEdit(this);
    notes_->setObjectName(QStringLiteral("notes"));
    notes_->setMaximumHeight(60);
    form->addRow(label(), notes_);

    connect(site_, &QLineEdit::textChanged, this, &SessionPanel::changed);
    connect(latitude_, &QLineEdit::textChanged, this, [this] {
        updateExpected();
        emit changed();
    });
    connect(durationPreset_, &QComboBox::currentIndexChanged, this, [this] {
        updateDurationMode();
        updateExpected();
        emit changed();
    });
    connect(customMinutes_, &QSpinBox::valueChanged, this, [this] {
        updateExpected();
        emit changed();
    });
    connect(rate_, &QDoubleSpinBox::valueChanged, this, &SessionPanel::changed);
    connect(reversal_, &QCheckBox::toggled, this, &SessionPanel::changed);
    connect(compensation_, &QCheckBox::toggled, this, &SessionPanel::changed);

    setCalibration({}, {});
    retranslate();
    updateDurationMode();
    updateExpected();
}

void SessionPanel::retranslate() {
    const QStringList names = {tr("Site:"),       tr("Latitude:"), tr("Duration:"), tr("Expected 1σ:"),
                               tr("Table rate:"), tr("Station:"),  tr("Operator:"), tr("Notes:")};
    for (int i = 0; i < labels_.size() && i < names.size(); ++i) labels_[i]->setText(names[i]);
    site_->setPlaceholderText(tr("site name"));
    latitude_->setPlaceholderText(tr("e.g. 30.5 or 30°30'00\"N"));
    latitude_->setToolTip(
        tr("Geodetic latitude of the site: decimal degrees or degrees, minutes, seconds; "
           "N/S or a sign."));
    const QList<double> presets = op::durationPresets();
    for (int i = 0; i < presets.size(); ++i)
        durationPreset_->setItemText(i, tr("%1 min").arg(presets[i] / 60.0, 0, 'f', 0));
    durationPreset_->setItemText(presets.size(), tr("Custom"));
    durationPreset_->setToolTip(tr("Acquisition time. Longer sessions are more precise: sigma falls as 1/sqrt(T)."));
    customMinutes_->setSuffix(tr(" min"));
    rate_->setToolTip(tr("Turntable rate during acquisition (the paper uses 10 °/s)."));
    reversal_->setText(tr("Reversal (half the time each way, combined)"));
    reversal_->setToolTip(
        tr("Turn one way, then the other, and combine: cancels the encoder's first harmonic "
           "and a gyro/encoder latency without any calibration."));
    compensation_->setText(tr("Compensate the turntable angle error"));
    compensation_->setToolTip(
        tr("Remove the loaded calibration's periodic angle error f(α) from the encoder "
           "angles. Both results are shown."));
    station_->setPlaceholderText(tr("station or mark id (optional)"));
    operator_->setPlaceholderText(tr("your name (optional)"));
    calibrationLabel_->setText(calibrationName_.isEmpty() ? tr("No calibration loaded (File ▸ Load calibration)")
                                                          : tr("Calibration: %1").arg(calibrationName_));
    updateExpected();
}

void SessionPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void SessionPanel::setInstrument(const Instrument& instrument) {
    instrument_ = instrument;
    updateExpected();
}

void SessionPanel::setSite(const QString& name, double latitude_rad) {
    site_->setText(name);
    latitude_->setText(QString::fromStdString(units::formatLatitude(latitude_rad, 1)));
}

void SessionPanel::setCalibration(const HarmonicSeries& series, const QString& name) {
    calibration_ = series;
    calibrationName_ = series.empty() ? QString() : name;
    compensation_->setEnabled(!series.empty());
    if (series.empty()) compensation_->setChecked(false);
    retranslate();
}

void SessionPanel::setDuration(double seconds) {
    const int i = durationPreset_->findData(seconds);
    if (i >= 0) {
        durationPreset_->setCurrentIndex(i);
    } else {
        durationPreset_->setCurrentIndex(durationPreset_->count() - 1);
        customMinutes_->setValue(std::max(1, static_cast<int>(std::lround(seconds / 60.0))));
    }
}

void SessionPanel::setTableRate(double rad_s) { rate_->setValue(units::radToDeg(rad_s)); }
void SessionPanel::setReversal(bool on) { reversal_->setChecked(on); }
void SessionPanel::setCompensation(bool on) { compensation_->setChecked(on && !calibration_.empty()); }

void SessionPanel::setRunning(bool running) {
    for (QWidget* w : std::initializer_list<QWidget*>{site_, latitude_, durationPreset_, customMinutes_, rate_,
                                                      reversal_, station_, operator_, notes_})
        w->setEnabled(!running);
    compensation_->setEnabled(!running && !calibration_.empty());
}

void SessionPanel::updateDurationMode() {
    customMinutes_->setVisible(durationPreset_->currentData().toInt() == kCustom);
}

QString SessionPanel::siteName() const { return site_->text().trimmed(); }

double SessionPanel::latitude() const {
    const units::ParseResult r = units::parseLatitude(latitude_->text().trimmed().toStdString());
    return r.ok() ? r.value : NAN;
}

double SessionPanel::duration() const {
    const double d = durationPreset_->currentData().toDouble();
    return d == kCustom ? customMinutes_->value() * 60.0 : d;
}

double SessionPanel::tableRate() const { return units::degToRad(rate_->value()); }
bool SessionPanel::reversal() const { return reversal_->isChecked(); }
bool SessionPanel::compensation() const { return compensation_->isChecked(); }
QString SessionPanel::expectedSigmaText() const { return expected_->text(); }

void SessionPanel::updateExpected() {
    const std::string text = latitude_->text().trimmed().toStdString();
    const units::ParseResult lat = units::parseLatitude(text);
    if (!text.empty() && (!lat.ok() || std::abs(lat.value) >= units::degToRad(89.0))) {
        latitudeError_->setText(lat.ok() ? tr("North finding needs a latitude below 89° (the horizontal Earth "
                                              "rate vanishes at the poles).")
                                         : QString::fromStdString(lat.error));
        latitudeError_->show();
    } else {
        latitudeError_->hide();
    }
    const double sigma = lat.ok() ? op::expectedSigma(instrument_, lat.value, duration()) : NAN;
    if (std::isfinite(sigma))
        // The figure on its own line: wrapped at the label's width, the unit °/√h was split.
        expected_->setText(tr("± %1\n(Cramér–Rao, ARW %2 °/√h)")
                               .arg(QString::fromStdString(units::formatAngle(sigma, units::AngleUnit::Arcsec, 1)))
                               .arg(units::radPerSqrtSecToDegPerSqrtHour(instrument_.arw_rad_sqrt_s), 0, 'g', 3));
    else if (!(instrument_.arw_rad_sqrt_s > 0))
        expected_->setText(tr("unknown: set the gyro's ARW in Settings ▸ Instrument"));
    else expected_->setText(tr("enter the latitude"));
}

QString SessionPanel::buildPlan(session::SessionPlan& out) const {
    session::SessionPlan p;
    p.site.name = siteName().toStdString();
    const std::string latText = latitude_->text().trimmed().toStdString();
    if (latText.empty()) return tr("Latitude: enter the site's latitude");
    const units::ParseResult lat = units::parseLatitude(latText);
    if (!lat.ok()) return tr("Latitude: %1").arg(QString::fromStdString(lat.error));
    if (std::abs(lat.value) >= units::degToRad(89.0))
        return tr(
            "Latitude: north finding needs |latitude| below 89° (the horizontal Earth rate vanishes at the poles)");
    p.site.latitude_rad = lat.value;
    p.duration_s = duration();
    p.tableRate_rad_s = tableRate();
    p.reversal = reversal();
    p.compensation = compensation() && !calibration_.empty();
    p.calibration = calibration_;
    p.calibrationName = calibrationName_;
    p.station = station_->text().trimmed();
    p.operatorName = operator_->text().trimmed();
    p.notes = notes_->toPlainText().trimmed();
    if (QString e = session::validate(p); !e.isEmpty()) return e;
    out = p;
    return {};
}

}  // namespace nf::ui
