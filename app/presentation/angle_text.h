// How the operator GUI writes azimuths and their uncertainties in the unit the operator
// chose: one place, so the archive table, the detail pane and the repeatability summary agree.
// A small angle (a sigma, a spread, a deviation) is shown in arcseconds when the chosen unit
// is degree-based, otherwise in the unit itself.
#pragma once

#include <QString>

#include "core/units.h"

namespace nf::op {

/// The unit small angles are written in for a chosen azimuth unit.
units::AngleUnit smallAngleUnit(units::AngleUnit unit);
/// rad -> the unit's number (degrees, mil, mil6000, gon, arcsec, rad; Dms as decimal degrees).
double inUnit(double rad, units::AngleUnit unit);
/// The unit's symbol or name ("°", "mil", "mil6000", "gon", "\"", "rad").
QString unitSymbol(units::AngleUnit unit);
/// An azimuth with a resolution of about 0.01-0.04″ (e.g. "226.54000°", "226°32'24.00\"").
QString azimuthText(double rad, units::AngleUnit unit);
/// A small angle in smallAngleUnit(unit) (e.g. "19.3\"", "0.094 mil").
QString smallAngleText(double rad, units::AngleUnit unit);

}  // namespace nf::op
