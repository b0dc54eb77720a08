#include "ui/job_station_fields.h"

#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "ui/entry_text.h"
#include "ui/gnss_position_dialog.h"

namespace nf::ui {
namespace {

QLineEdit* edit(QWidget* parent, const char* name, const QString& placeholder) {
    auto* e = new QLineEdit(parent);
    e->setObjectName(QLatin1String(name));
    e->setPlaceholderText(placeholder);
    return e;
}

enum Row { RowName, RowMode, RowLat, RowLon, RowHeight, RowEast, RowNorth, RowGridKind, RowCrs, RowCm };

}  // namespace

StationFields::StationFields(QWidget* parent) : QGroupBox(parent) {
    form_ = new QFormLayout(this);
    name_ = edit(this, "pointName", QStringLiteral("K1"));
    mode_ = new QComboBox(this);
    mode_->setObjectName(QStringLiteral("positionMode"));
    for (int i = 0; i < 3; ++i) mode_->addItem(QString(), i);
    gridKind_ = new QComboBox(this);
    gridKind_->setObjectName(QStringLiteral("gridKind"));
    for (int i = 0; i < 2; ++i) gridKind_->addItem(QString(), i);
    latitude_ = edit(this, "latitude", QStringLiteral("30°15'00\"N"));
    longitude_ = edit(this, "longitude", QStringLiteral("114°42'00\"E"));
    height_ = edit(this, "height", QStringLiteral("25.0"));
    easting_ = edit(this, "easting", QStringLiteral("567316.108"));
    northing_ = edit(this, "northing", QStringLiteral("3347853.227"));
    crs_ = edit(this, "crs", QStringLiteral("EPSG:4547"));
    centralMeridian_ = edit(this, "centralMeridian", QStringLiteral("114°E"));
    for (QWidget* w :
         {static_cast<QWidget*>(name_), static_cast<QWidget*>(mode_), static_cast<QWidget*>(latitude_),
          static_cast<QWidget*>(longitude_), static_cast<QWidget*>(height_), static_cast<QWidget*>(easting_),
          static_cast<QWidget*>(northing_), static_cast<QWidget*>(gridKind_), static_cast<QWidget*>(crs_),
          static_cast<QWidget*>(centralMeridian_)})
        form_->addRow(labels_.emplace_back(new QLabel(this)), w);
    connect(mode_, &QComboBox::currentIndexChanged, this, &StationFields::showMode);
    connect(gridKind_, &QComboBox::currentIndexChanged, this, &StationFields::showMode);
    retranslate();
    showMode();
}

void StationFields::setRole(const QString& role) {
    role_ = role;
    setTitle(role);
}

void StationFields::offerGnss(op::AppSettings& settings, devices::GnssReceiverFactory factory) {
    settings_ = &settings;
    gnssFactory_ = std::move(factory);
    if (gnss_) return;
    gnss_ = new QPushButton(this);
    gnss_->setObjectName(QStringLiteral("positionFromGnss"));
    connect(gnss_, &QPushButton::clicked, this, &StationFields::positionFromGnss);
    form_->addRow(QString(), gnss_);
    retranslate();
}

void StationFields::positionFromGnss() {
    auto* dialog = new GnssPositionDialog(*settings_, gnssFactory_, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] {
        const std::optional<devices::GnssPosition> p = dialog->acceptedPosition();
        if (!p) return;
        setMode(Mode::Geodetic);
        // Decimal degrees to 1e-9° (0.1 mm), finer than any fix.
        latitude_->setText(QString::number(units::radToDeg(p->latitude_rad), 'f', 9));
        longitude_->setText(QString::number(units::radToDeg(p->longitude_rad), 'f', 9));
        if (const std::optional<double> h = GnssPositionDialog::siteHeight(*p))
            height_->setText(QString::number(*h, 'f', 3));
    });
    dialog->open();
}

void StationFields::setMode(Mode mode) { mode_->setCurrentIndex(static_cast<int>(mode)); }

void StationFields::setGridKind(GridKind kind) { gridKind_->setCurrentIndex(static_cast<int>(kind)); }

void StationFields::retranslate() {
    // One label per row of the form, in the order of Row.
    const QStringList labels = {tr("Name"),       tr("Position"),        tr("Latitude"),       tr("Longitude"),
                                tr("Height (m)"), tr("Easting E (m)"),   tr("Northing N (m)"), tr("Map grid"),
                                tr("CRS code"),   tr("Central meridian")};
    for (int r = 0; r < labels.size(); ++r) labels_[r]->setText(labels[r]);
    mode_->setItemText(0, tr("no position"));
    mode_->setItemText(1, tr("latitude, longitude"));
    mode_->setItemText(2, tr("grid easting, northing"));
    gridKind_->setItemText(0, tr("CRS code (EPSG)"));
    gridKind_->setItemText(1, tr("custom central meridian"));
    if (gnss_) gnss_->setText(tr("Position from GNSS…"));
}

void StationFields::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QGroupBox::changeEvent(event);
}

void StationFields::showMode() {
    const auto mode = static_cast<Mode>(mode_->currentIndex());
    const bool geo = mode == Mode::Geodetic, grid = mode == Mode::Grid, any = mode != Mode::None;
    const bool code = static_cast<GridKind>(gridKind_->currentIndex()) == GridKind::CrsCode;
    form_->setRowVisible(RowLat, geo);
    form_->setRowVisible(RowLon, geo);
    form_->setRowVisible(RowHeight, any);
    form_->setRowVisible(RowEast, grid);
    form_->setRowVisible(RowNorth, grid);
    form_->setRowVisible(RowGridKind, any);
    form_->setRowVisible(RowCrs, any && code);
    form_->setRowVisible(RowCm, any && !code);
}

bool StationFields::hasPosition() const { return static_cast<Mode>(mode_->currentIndex()) != Mode::None; }

QString StationFields::read(runs::StationEntry& out) const {
    runs::StationEntry e;
    e.name = name_->text().trimmed();
    if (e.name.isEmpty()) return tr("%1 name: enter a name.").arg(role_);
    const auto field = [this](const QString& what, const QString& why) {
        return tr("%1 %2: %3").arg(role_, what, why);
    };
    const auto number = [&](QLineEdit* edit, const QString& what, double& v) -> QString {
        if (parseNumber(edit->text(), v)) return {};
        return field(what, tr("not a number (found \"%1\")").arg(edit->text()));
    };
    const auto mode = static_cast<Mode>(mode_->currentIndex());
    if (mode == Mode::None) {
        out = std::move(e);
        return {};
    }
    if (!height_->text().trimmed().isEmpty())
        if (QString why = number(height_, tr("height"), e.height_m); !why.isEmpty()) return why;
    if (mode == Mode::Geodetic) {
        survey::GeodeticPosition p;
        if (QString why = parseAngleText(latitude_->text(), p.latitude_rad, units::parseLatitude); !why.isEmpty())
            return field(tr("latitude"), why);
        if (QString why = parseAngleText(longitude_->text(), p.longitude_rad, units::parseLongitude); !why.isEmpty())
            return field(tr("longitude"), why);
        p.height_m = e.height_m;
        e.geodetic = p;
    } else {
        double east = 0.0, north = 0.0;
        if (QString why = number(easting_, tr("easting"), east); !why.isEmpty()) return why;
        if (QString why = number(northing_, tr("northing"), north); !why.isEmpty()) return why;
        e.easting_m = east;
        e.northing_m = north;
    }
    // The map grid the position is on, which γ comes from.
    runs::GridChoice grid;
    if (static_cast<GridKind>(gridKind_->currentIndex()) == GridKind::CrsCode) {
        grid.crs = crs_->text().trimmed();
        if (grid.crs.isEmpty()) return field(tr("CRS code"), tr("enter a code such as EPSG:4547."));
    } else {
        double cm = 0.0;
        if (QString why = parseAngleText(centralMeridian_->text(), cm, units::parseLongitude); !why.isEmpty())
            return field(tr("central meridian"), why);
        grid.centralMeridian_rad = cm;
    }
    e.grid = grid;
    out = std::move(e);
    return {};
}

}  // namespace nf::ui
