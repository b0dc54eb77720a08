#include "survey/tolerances.h"

#include <array>
#include <cmath>

#include "core/units.h"
#include "survey/name_table.h"

namespace nf::survey {
namespace {
constexpr std::array<NamedValue<TolerancePreset>, 3> kPresetNames = {
    {{TolerancePreset::Class15, "15\""}, {TolerancePreset::Class25, "25\""}, {TolerancePreset::Custom, "custom"}}};

ToleranceLimits arcsecLimits(double spread, double meanError, double drift, double independent) {
    return {units::arcsecToRad(spread), units::arcsecToRad(meanError), units::arcsecToRad(drift),
            units::arcsecToRad(independent)};
}
}  // namespace

std::string_view tolerancePresetName(TolerancePreset preset) { return nameIn<TolerancePreset>(kPresetNames, preset); }

std::optional<TolerancePreset> parseTolerancePreset(std::string_view name) {
    return valueIn<TolerancePreset>(kPresetNames, name);
}

std::optional<ToleranceLimits> presetLimits(TolerancePreset preset) {
    switch (preset) {
    case TolerancePreset::Class15: return arcsecLimits(40.0, 10.0, 40.0, 40.0);
    case TolerancePreset::Class25: return arcsecLimits(70.0, 15.0, 70.0, 60.0);
    case TolerancePreset::Custom: return std::nullopt;
    }
    return std::nullopt;
}

std::string validate(const ToleranceLimits& limits) {
    struct Named {
        const char* name;
        double value;
    };
    const std::array<Named, 4> all = {{{"run_spread", limits.runSpread_rad},
                                       {"orientation_mean_error", limits.orientationMeanError_rad},
                                       {"constant_drift", limits.constantDrift_rad},
                                       {"independent_orientations", limits.independentOrientations_rad}}};
    for (const Named& n : all)
        if (!(std::isfinite(n.value) && n.value > 0.0 && n.value < units::degToRad(1.0)))
            return std::string("tolerance ") + n.name + ": must be a positive angle below 1°";
    return {};
}

std::string_view checkKindName(CheckKind kind) {
    switch (kind) {
    case CheckKind::RunSpread: return "run_spread";
    case CheckKind::OrientationMeanError: return "orientation_mean_error";
    case CheckKind::ConstantDrift: return "constant_drift";
    case CheckKind::IndependentOrientations: return "independent_orientations";
    }
    return {};
}

ToleranceCheck makeCheck(CheckKind kind, std::string subject, double figure_rad, double limit_rad,
                         std::vector<int> runs) {
    return {kind, std::move(subject), figure_rad, limit_rad, figure_rad <= limit_rad, std::move(runs)};
}

}  // namespace nf::survey
