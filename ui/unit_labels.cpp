#include "ui/unit_labels.h"

#include <QCoreApplication>
#include <QList>

namespace nf::ui {

QString angleUnitLabel(units::AngleUnit unit) {
    switch (unit) {
    case units::AngleUnit::Degrees: return QCoreApplication::translate("nf::ui::UnitLabels", "Degrees (°)");
    case units::AngleUnit::Dms: return QCoreApplication::translate("nf::ui::UnitLabels", "Degrees, minutes, seconds");
    case units::AngleUnit::Mil: return QCoreApplication::translate("nf::ui::UnitLabels", "Mils (6400 per turn)");
    case units::AngleUnit::Mil6000: return QCoreApplication::translate("nf::ui::UnitLabels", "Mils (6000 per turn)");
    case units::AngleUnit::Gon: return QCoreApplication::translate("nf::ui::UnitLabels", "Gons (400 per turn)");
    case units::AngleUnit::Arcsec: return QCoreApplication::translate("nf::ui::UnitLabels", "Arcseconds");
    case units::AngleUnit::Radians: return QCoreApplication::translate("nf::ui::UnitLabels", "Radians");
    }
    return {};
}

QList<units::AngleUnit> azimuthUnits() {
    // The 6000 circle last: Ctrl+1..4 keep the units they always had.
    return {units::AngleUnit::Degrees, units::AngleUnit::Dms, units::AngleUnit::Mil, units::AngleUnit::Gon,
            units::AngleUnit::Mil6000};
}

}  // namespace nf::ui
