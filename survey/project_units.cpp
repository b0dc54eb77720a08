#include "survey/project_units.h"

#include <array>

#include "core/units.h"
#include "survey/name_table.h"

namespace nf::survey {
namespace {
constexpr std::array<NamedValue<ProjectUnit>, 5> kNames = {{{ProjectUnit::Dms, "dms"},
                                                            {ProjectUnit::Degrees, "deg"},
                                                            {ProjectUnit::Gon, "gon"},
                                                            {ProjectUnit::Mil6400, "mil6400"},
                                                            {ProjectUnit::Mil6000, "mil6000"}}};
}  // namespace

std::string_view projectUnitName(ProjectUnit unit) { return nameIn<ProjectUnit>(kNames, unit); }

std::optional<ProjectUnit> parseProjectUnit(std::string_view name) { return valueIn<ProjectUnit>(kNames, name); }

std::string formatProjectAngle(double rad, ProjectUnit unit) {
    switch (unit) {
    case ProjectUnit::Dms: return units::formatAngle(rad, units::AngleUnit::Dms, 2);
    case ProjectUnit::Degrees: return units::formatAngle(rad, units::AngleUnit::Degrees, 6);
    case ProjectUnit::Gon: return units::formatAngle(rad, units::AngleUnit::Gon, 5);
    case ProjectUnit::Mil6400: return units::formatAngle(rad, units::AngleUnit::Mil, 3);
    case ProjectUnit::Mil6000: return units::formatAngle(rad, units::AngleUnit::Mil6000, 3);
    }
    return {};
}

units::AngleUnit angleUnitOf(ProjectUnit unit) {
    switch (unit) {
    case ProjectUnit::Dms: return units::AngleUnit::Dms;
    case ProjectUnit::Degrees: return units::AngleUnit::Degrees;
    case ProjectUnit::Gon: return units::AngleUnit::Gon;
    case ProjectUnit::Mil6400: return units::AngleUnit::Mil;
    case ProjectUnit::Mil6000: return units::AngleUnit::Mil6000;
    }
    return units::AngleUnit::Dms;
}

}  // namespace nf::survey
