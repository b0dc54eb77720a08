// The angle units a survey project reports in: DMS, decimal degrees, gon, and the two mil
// circles (NATO 6400 and the 6000 of the former Warsaw Pact and Finland).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/units.h"

namespace nf::survey {

enum class ProjectUnit { Dms, Degrees, Gon, Mil6400, Mil6000 };

/// "dms", "deg", "gon", "mil6400", "mil6000": the names the job file uses.
std::string_view projectUnitName(ProjectUnit unit);
std::optional<ProjectUnit> parseProjectUnit(std::string_view name);

/// The same unit among core's angle units (which the entry fields and the text formats use).
units::AngleUnit angleUnitOf(ProjectUnit unit);

/// An azimuth in the project's unit, to about 0.01″ (DMS "123°27'21.60\"", "123.456000°",
/// "137.1733 gon", "2194.6 mil", "2057.6 mil6000").
std::string formatProjectAngle(double rad, ProjectUnit unit);

}  // namespace nf::survey
