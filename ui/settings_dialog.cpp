#include "ui/settings_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>

#include "app/settings/translation_loader.h"
#include "core/units.h"
#include "ui/characterise_dialog.h"
#include "ui/entry_text.h"
#include "ui/gnss_position_dialog.h"
#include "ui/office_fields.h"
#include "ui/unit_labels.h"

namespace nf::ui {
namespace {

using nf::units::AngleUnit;

QString fromStd(const std::string& s) { return QString::fromStdString(s); }

// Numbers in entries are C locale, like everywhere in files and on the command line, so a
// value typed on one desktop reads the same on another.
QString numberText(double v) { return QString::number(v, 'g', 12); }

}  // namespace

SettingsDialog::SettingsDialog(nf::op::AppSettings& settings, QWidget* parent) : QDialog(parent), settings_(settings) {
    setObjectName(QStringLiteral("SettingsDialog"));
    auto* layout = new QVBoxLayout(this);
    tabs_ = new QTabWidget(this);
    layout->addWidget(tabs_);

    // General
    auto* general = new QWidget(tabs_);
    auto* generalForm = new QFormLayout(general);
    unitLabel_ = new QLabel(general);
    unit_ = new QComboBox(general);
    unit_->setObjectName(QStringLiteral("angleUnit"));
    for (AngleUnit u : azimuthUnits()) unit_->addItem(QString(), static_cast<int>(u));
    languageLabel_ = new QLabel(general);
    language_ = new QComboBox(general);
    language_->setObjectName(QStringLiteral("language"));
    for (const QString& code : nf::op::supportedLanguages()) language_->addItem(QString(), code);
    unitLabel_->setBuddy(unit_);
    languageLabel_->setBuddy(language_);
    generalForm->addRow(unitLabel_, unit_);
    generalForm->addRow(languageLabel_, language_);
    openGl_ = new QCheckBox(general);
    openGl_->setObjectName(QStringLiteral("openGlPlots"));
    generalForm->addRow(QString(), openGl_);
    tabs_->addTab(general, QString());

    // Site
    auto* site = new QWidget(tabs_);
    auto* siteForm = new QFormLayout(site);
    siteNameLabel_ = new QLabel(site);
    siteName_ = new QLineEdit(site);
    siteName_->setObjectName(QStringLiteral("siteName"));
    siteNameLabel_->setBuddy(siteName_);
    siteForm->addRow(siteNameLabel_, siteName_);
    latitude_ = addLine(siteForm, Field::Latitude, "latitude", latitudeLabel_);
    longitude_ = addLine(siteForm, Field::Longitude, "longitude", longitudeLabel_);
    heightLabel_ = new QLabel(site);
    height_ = new QDoubleSpinBox(site);
    height_->setObjectName(QStringLiteral("height"));
    height_->setRange(-1000.0, 10000.0);
    height_->setDecimals(1);
    height_->setSuffix(QStringLiteral(" m"));
    heightLabel_->setBuddy(height_);
    siteForm->addRow(heightLabel_, height_);
    gnssButton_ = new QPushButton(site);
    gnssButton_->setObjectName(QStringLiteral("positionFromGnss"));
    connect(gnssButton_, &QPushButton::clicked, this, &SettingsDialog::positionFromGnss);
    siteForm->addRow(QString(), gnssButton_);
    siteNote_ = new QLabel(site);
    siteNote_->setWordWrap(true);
    siteForm->addRow(siteNote_);
    tabs_->addTab(site, QString());

    // Instrument
    auto* instrument = new QWidget(tabs_);
    auto* instrumentForm = new QFormLayout(instrument);
    tilt_ = addLine(instrumentForm, Field::Tilt, "tilt", tiltLabel_);
    scale_ = addLine(instrumentForm, Field::ScaleFactor, "scaleFactor", scaleLabel_);
    arw_ = addLine(instrumentForm, Field::Arw, "arw", arwLabel_);
    counts_ = addLine(instrumentForm, Field::CountsPerTurn, "countsPerTurn", countsLabel_);
    sampleRate_ = addLine(instrumentForm, Field::SampleRate, "sampleRate", sampleLabel_);
    tableRate_ = addLine(instrumentForm, Field::TableRate, "tableRate", rateLabel_);
    auto* combined = new QLabel(instrument);
    combined->setObjectName(QStringLiteral("instrumentError"));
    combined->setWordWrap(true);
    combined->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
    combined->hide();
    errors_[Field::Instrument] = combined;
    instrumentForm->addRow(combined);
    characterisation_ = new QLabel(instrument);
    characterisation_->setObjectName(QStringLiteral("characterisation"));
    characterisation_->setWordWrap(true);
    characterisation_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    instrumentForm->addRow(characterisation_);
    tabs_->addTab(instrument, QString());

    // Archive
    auto* archive = new QWidget(tabs_);
    auto* archiveForm = new QFormLayout(archive);
    archiveLabel_ = new QLabel(archive);
    archive_ = new QLineEdit(archive);
    archive_->setObjectName(QStringLiteral("archivePath"));
    archiveBrowse_ = new QPushButton(archive);
    archiveBrowse_->setObjectName(QStringLiteral("archiveBrowse"));
    archiveDefault_ = new QPushButton(archive);
    archiveDefault_->setObjectName(QStringLiteral("archiveDefault"));
    auto* archiveRow = new QHBoxLayout;
    archiveRow->addWidget(archive_, 1);
    archiveRow->addWidget(archiveBrowse_);
    archiveRow->addWidget(archiveDefault_);
    archiveLabel_->setBuddy(archive_);
    archiveForm->addRow(archiveLabel_, archiveRow);
    auto* archiveError = new QLabel(archive);
    archiveError->setObjectName(QStringLiteral("archivePathError"));
    archiveError->setWordWrap(true);
    archiveError->hide();
    errors_[Field::Archive] = archiveError;
    archiveForm->addRow(QString(), archiveError);
    archiveNote_ = new QLabel(archive);
    archiveNote_->setWordWrap(true);
    archiveForm->addRow(archiveNote_);
    office_ = new OfficeFields(archive);
    archiveForm->addRow(office_);
    connect(office_, &OfficeFields::edited, this, &SettingsDialog::revalidate);
    connect(archive_, &QLineEdit::textChanged, this, &SettingsDialog::revalidate);
    connect(archiveBrowse_, &QPushButton::clicked, this, &SettingsDialog::browseArchive);
    connect(archiveDefault_, &QPushButton::clicked, this,
            [this] { archive_->setText(nf::op::AppSettings::defaultArchivePath()); });
    tabs_->addTab(archive, QString());

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);

    retranslate();
    load();
    resize(560, 420);
}

SettingsDialog::~SettingsDialog() = default;

QLineEdit* SettingsDialog::addLine(QFormLayout* form, Field field, const char* objectName, QLabel*& label) {
    QWidget* page = form->parentWidget();
    label = new QLabel(page);
    auto* edit = new QLineEdit(page);
    edit->setObjectName(QString::fromLatin1(objectName));
    label->setBuddy(edit);
    auto* message = new QLabel(page);
    message->setObjectName(QString::fromLatin1(objectName) + QStringLiteral("Error"));
    message->setWordWrap(true);
    message->hide();
    errors_[field] = message;
    form->addRow(label, edit);
    form->addRow(QString(), message);
    connect(edit, &QLineEdit::textChanged, this, &SettingsDialog::revalidate);
    return edit;
}

QPushButton* SettingsDialog::okButton() const { return buttons_->button(QDialogButtonBox::Ok); }

void SettingsDialog::setArchivePathText(const QString& path) { archive_->setText(path); }

void SettingsDialog::load() {
    using namespace nf::units;
    unit_->setCurrentIndex(std::max(0, unit_->findData(static_cast<int>(settings_.angleUnit()))));
    language_->setCurrentIndex(std::max(0, language_->findData(settings_.language())));
    openGl_->setChecked(settings_.openGlPlots());
    const nf::op::SiteSettings s = settings_.defaultSite();
    siteName_->setText(s.name);
    latitude_->setText(numberText(radToDeg(s.latitude_rad)));
    longitude_->setText(numberText(radToDeg(s.longitude_rad)));
    height_->setValue(s.height_m);
    const nf::Instrument in = settings_.instrument();
    tilt_->setText(numberText(radToDeg(in.tilt_rad)));
    scale_->setText(numberText(radToArcsec(in.scale_factor_rad)));
    arw_->setText(numberText(radPerSqrtSecToDegPerSqrtHour(in.arw_rad_sqrt_s)));
    counts_->setText(QString::number(in.counts_per_turn));
    sampleRate_->setText(numberText(in.sample_rate_hz));
    tableRate_->setText(numberText(radToDeg(in.table_rate_rad_s)));
    archive_->setText(settings_.archivePath());
    office_->setConnection(settings_.officeConnection());
    revalidate();
}

void SettingsDialog::setError(Field field, const QString& message) {
    QLabel* label = errors_.value(field);
    label->setStyleSheet(QStringLiteral("QLabel { color: #b00020; }"));
    label->setProperty("isError", !message.isEmpty());
    label->setText(message);
    label->setVisible(!message.isEmpty());
}

void SettingsDialog::setHint(Field field, const QString& hint) {
    QLabel* label = errors_.value(field);
    label->setStyleSheet(QStringLiteral("QLabel { color: palette(mid); }"));
    label->setProperty("isError", false);
    label->setText(hint);
    label->setVisible(!hint.isEmpty());
}

bool SettingsDialog::readSite(nf::op::SiteSettings& site) const {
    site.name = siteName_->text().trimmed();
    site.height_m = height_->value();
    return parseAngleText(latitude_->text(), site.latitude_rad, nf::units::parseLatitude).isEmpty() &&
           parseAngleText(longitude_->text(), site.longitude_rad, nf::units::parseLongitude).isEmpty() &&
           nf::op::validate(site).isEmpty();
}

bool SettingsDialog::readInstrument(nf::Instrument& in) const {
    using namespace nf::units;
    double scale = 0.0, arw = 0.0, sample = 0.0, rate = 0.0;
    bool countsOk = false;
    const qlonglong counts = counts_->text().trimmed().toLongLong(&countsOk);
    if (!parseAngleText(tilt_->text(), in.tilt_rad).isEmpty() || !parseNumber(scale_->text(), scale) ||
        !parseNumber(arw_->text(), arw) || !countsOk || !parseNumber(sampleRate_->text(), sample) ||
        !parseNumber(tableRate_->text(), rate))
        return false;
    in.scale_factor_rad = arcsecToRad(scale);
    in.arw_rad_sqrt_s = degPerSqrtHourToRadPerSqrtSec(arw);
    in.counts_per_turn = counts;
    in.sample_rate_hz = sample;
    in.table_rate_rad_s = degPerSecToRadPerSec(rate);
    return nf::validate(in).empty();
}

void SettingsDialog::revalidate() {
    using namespace nf::units;
    // Site: each angle alone, and the interpretation shown back so "30 30" is seen as 30.5 deg.
    const struct {
        Field field;
        QLineEdit* edit;
        bool latitude;
    } angles[] = {{Field::Latitude, latitude_, true}, {Field::Longitude, longitude_, false}};
    for (const auto& a : angles) {
        double rad = 0.0;
        QString e = parseAngleText(a.edit->text(), rad, a.latitude ? parseLatitude : parseLongitude);
        if (e.isEmpty()) {
            nf::op::SiteSettings one;
            (a.latitude ? one.latitude_rad : one.longitude_rad) = rad;
            e = nf::op::validate(one);
        }
        if (!e.isEmpty()) setError(a.field, e);
        else if (a.latitude) setHint(a.field, fromStd(formatLatitude(rad)));
        else setHint(a.field, fromStd(formatAngle(rad, AngleUnit::Dms, 1)) + (rad < 0 ? tr(" (west)") : tr(" (east)")));
    }

    // Instrument: each field against its own rule, then the combination.
    nf::Instrument in;
    const auto number = [this](Field f, QLineEdit* edit, double& v) {
        if (parseNumber(edit->text(), v)) return true;
        setError(f, tr("not a number (use '.' as the decimal point)"));
        return false;
    };
    const auto check = [this, &in](Field f, nf::op::InstrumentField which) {
        setError(f, nf::op::validateInstrumentField(which, in));
    };
    bool all = true;
    if (QString e = parseAngleText(tilt_->text(), in.tilt_rad); !e.isEmpty()) {
        setError(Field::Tilt, e);
        all = false;
    } else {
        check(Field::Tilt, nf::op::InstrumentField::Tilt);
    }
    double v = 0.0;
    if (number(Field::ScaleFactor, scale_, v)) {
        in.scale_factor_rad = arcsecToRad(v);
        check(Field::ScaleFactor, nf::op::InstrumentField::ScaleFactor);
    } else {
        all = false;
    }
    if (number(Field::Arw, arw_, v)) {
        in.arw_rad_sqrt_s = degPerSqrtHourToRadPerSqrtSec(v);
        check(Field::Arw, nf::op::InstrumentField::Arw);
    } else {
        all = false;
    }
    bool countsOk = false;
    const qlonglong counts = counts_->text().trimmed().toLongLong(&countsOk);
    if (countsOk) {
        in.counts_per_turn = counts;
        check(Field::CountsPerTurn, nf::op::InstrumentField::CountsPerTurn);
    } else {
        setError(Field::CountsPerTurn, tr("not a whole number"));
        all = false;
    }
    if (number(Field::SampleRate, sampleRate_, v)) {
        in.sample_rate_hz = v;
        check(Field::SampleRate, nf::op::InstrumentField::SampleRate);
    } else {
        all = false;
    }
    if (number(Field::TableRate, tableRate_, v)) {
        in.table_rate_rad_s = degPerSecToRadPerSec(v);
        check(Field::TableRate, nf::op::InstrumentField::TableRate);
    } else {
        all = false;
    }
    bool fieldsOk = all;
    for (Field f :
         {Field::Tilt, Field::ScaleFactor, Field::Arw, Field::CountsPerTurn, Field::SampleRate, Field::TableRate})
        fieldsOk = fieldsOk && errors_.value(f)->text().isEmpty();
    // Only a combination of valid fields can contradict itself (rate / sample rate).
    setError(Field::Instrument, fieldsOk ? fromStd(nf::validate(in)) : QString());

    setError(Field::Archive, nf::op::validateArchivePath(archive_->text()));
    okButton()->setEnabled(firstError().isEmpty() && (!office_ || office_->problem().isEmpty()));
}

QString SettingsDialog::firstError() const {
    for (auto it = errors_.cbegin(); it != errors_.cend(); ++it)
        if (it.value()->property("isError").toBool()) return it.value()->text();
    return {};
}

void SettingsDialog::browseArchive() {
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Archive location"), archive_->text(),
                                     tr("Session archive (*.sqlite)") + QStringLiteral(";;") + tr("All files (*)"),
                                     nullptr, QFileDialog::DontConfirmOverwrite);
    if (!path.isEmpty()) archive_->setText(path);
}

void SettingsDialog::accept() {
    revalidate();
    nf::op::SiteSettings site;
    nf::Instrument in;
    if (!firstError().isEmpty() || !readSite(site) || !readInstrument(in)) return;

    const QString oldLanguage = settings_.language(), oldArchive = settings_.archivePath();
    const AngleUnit oldUnit = settings_.angleUnit();
    const nf::op::SiteSettings oldSite = settings_.defaultSite();
    const nf::Instrument oldIn = settings_.instrument();

    const auto unit = static_cast<AngleUnit>(unit_->currentData().toInt());
    const QString language = language_->currentData().toString();
    // Every value was checked above; a refusal here would be a disagreement between the
    // dialog's checks and the store's, shown rather than swallowed.
    for (const QString& e :
         {settings_.setAngleUnit(unit), settings_.setLanguage(language), settings_.setDefaultSite(site),
          settings_.setInstrument(in), settings_.setArchivePath(archive_->text().trimmed())}) {
        if (!e.isEmpty()) {
            setError(Field::Instrument, e);
            okButton()->setEnabled(false);
            return;
        }
    }
    if (office_->problem().isEmpty()) {
        if (office_->isEmpty()) settings_.clearOfficeConnection();
        else if (QString e = settings_.setOfficeConnection(office_->connection()); !e.isEmpty()) return;
    } else {
        return;
    }
    const bool oldOpenGl = settings_.openGlPlots();
    settings_.setOpenGlPlots(openGl_->isChecked());
    settings_.sync();

    const nf::Instrument newIn = settings_.instrument();
    changes_ = {};
    changes_.language = settings_.language() != oldLanguage;
    changes_.angleUnit = settings_.angleUnit() != oldUnit;
    changes_.site = !(settings_.defaultSite() == oldSite);
    changes_.instrument =
        newIn.tilt_rad != oldIn.tilt_rad || newIn.scale_factor_rad != oldIn.scale_factor_rad ||
        newIn.arw_rad_sqrt_s != oldIn.arw_rad_sqrt_s || newIn.counts_per_turn != oldIn.counts_per_turn ||
        newIn.sample_rate_hz != oldIn.sample_rate_hz || newIn.table_rate_rad_s != oldIn.table_rate_rad_s;
    changes_.archivePath = settings_.archivePath() != oldArchive;
    changes_.openGlPlots = settings_.openGlPlots() != oldOpenGl;
    if (changes_.language) emit languageChanged(settings_.language());
    if (changes_.angleUnit) emit angleUnitChanged(settings_.angleUnit());
    if (changes_.site) emit siteChanged();
    if (changes_.instrument) emit instrumentChanged();
    if (changes_.archivePath) emit archivePathChanged(settings_.archivePath());
    QDialog::accept();
}

void SettingsDialog::retranslate() {
    setWindowTitle(tr("Settings"));
    tabs_->setTabText(0, tr("General"));
    tabs_->setTabText(1, tr("Site"));
    tabs_->setTabText(2, tr("Instrument"));
    tabs_->setTabText(3, tr("Archive"));
    office_->retranslate();
    unitLabel_->setText(tr("Angle &unit:"));
    for (int i = 0; i < unit_->count(); ++i)
        unit_->setItemText(i, angleUnitLabel(static_cast<AngleUnit>(unit_->itemData(i).toInt())));
    languageLabel_->setText(tr("&Language:"));
    for (int i = 0; i < language_->count(); ++i)
        language_->setItemText(i, nf::op::languageDisplayName(language_->itemData(i).toString()));
    language_->setToolTip(tr("Applied as soon as you press OK"));
    openGl_->setText(tr("Draw the plots with &OpenGL (after a restart)"));
    openGl_->setToolTip(
        tr("Only with a hardware OpenGL driver: a software one (virtual machines, remote "
           "desktops) costs far more CPU than the default drawing"));
    siteNameLabel_->setText(tr("Site &name:"));
    latitudeLabel_->setText(tr("&Latitude:"));
    longitudeLabel_->setText(tr("L&ongitude:"));
    heightLabel_->setText(tr("&Height:"));
    gnssButton_->setText(tr("Position from &GNSS…"));
    latitude_->setPlaceholderText(tr("e.g. 30.5, 30°30'00\"N or 30 30 0"));
    longitude_->setPlaceholderText(tr("e.g. 114.3, 114°18'E or -0.5"));
    siteNote_->setText(
        tr("Angles accept decimal degrees or degrees, minutes and seconds; N/S and E/W may follow. "
           "This site is preselected for new sessions."));
    tiltLabel_->setText(tr("Gyro &tilt \u03b8 (\u00b0):"));
    scaleLabel_->setText(tr("&Scale factor (\u2033/pulse):"));
    arwLabel_->setText(tr("&ARW (\u00b0/\u221ah):"));
    arw_->setToolTip(tr("Angle random walk of the gyro: sets the expected 1\u03c3 for a session length"));
    countsLabel_->setText(tr("Encoder &counts per turn:"));
    sampleLabel_->setText(tr("Sa&mple rate (Hz):"));
    rateLabel_->setText(tr("Table &rate (\u00b0/s):"));
    characterisation_->setText(CharacteriseDialog::profileLine(settings_.characterisation()));
    archiveLabel_->setText(tr("Archive &file:"));
    archiveBrowse_->setText(tr("&Browse\u2026"));
    archiveDefault_->setText(tr("&Default"));
    archiveDefault_->setToolTip(nf::op::AppSettings::defaultArchivePath());
    archiveNote_->setText(
        tr("Sessions are recorded in this file. Sessions already recorded stay in the previous "
           "file; a new file is created when it does not exist."));
    okButton()->setText(tr("OK"));
    buttons_->button(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
    if (latitude_) revalidate();  // the hints and messages are texts too
}

void SettingsDialog::positionFromGnss() {
    auto* dialog = new GnssPositionDialog(settings_, gnssFactory_, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        const std::optional<nf::devices::GnssPosition> p = dialog->acceptedPosition();
        if (!p) return;
        latitude_->setText(numberText(nf::units::radToDeg(p->latitude_rad)));
        longitude_->setText(numberText(nf::units::radToDeg(p->longitude_rad)));
        if (const std::optional<double> h = GnssPositionDialog::siteHeight(*p)) height_->setValue(*h);
        revalidate();
    });
    dialog->open();
}

void SettingsDialog::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QDialog::changeEvent(event);
}

}  // namespace nf::ui
