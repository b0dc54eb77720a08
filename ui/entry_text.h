// Reading what an operator typed into a dialog's fields: numbers in the C locale, angles as
// decimal degrees or DMS (or in a chosen unit), each returning why a text was refused.
#pragma once

#include <QString>

#include <string_view>

#include "core/units.h"

namespace nf::ui {

/// A finite number in the C locale (like files and the command line, so a value typed on one
/// desktop reads the same on another).
bool parseNumber(const QString& text, double& v);

/// An angle typed as decimal degrees or DMS; "" or why it was refused. `parse` is
/// nf::units::parseAngle, or parseLatitude / parseLongitude for coordinates.
QString parseAngleText(const QString& text, double& rad,
                       units::ParseResult (*parse)(std::string_view) = units::parseAngle);

/// An angle in `unit` (DMS forms for degrees); "" or why it was refused.
QString parseAngleText(const QString& text, units::AngleUnit unit, double& rad);

}  // namespace nf::ui
