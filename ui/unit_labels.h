// What the unit menus call each angle unit (translated).
#pragma once

#include <QString>

#include "core/units.h"

namespace nf::ui {

QString angleUnitLabel(units::AngleUnit unit);
/// The units an operator picks from for azimuths: degrees, DMS, mils (6400), gons, mils (6000).
QList<units::AngleUnit> azimuthUnits();

}  // namespace nf::ui
