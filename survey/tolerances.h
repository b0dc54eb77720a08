// The tolerances of an orientation survey: presets from mine-survey rules (15″ and 25″
// instrument classes) or the project's own limits, and the checks made against them. A check
// that fails flags its runs; it never drops one (the surveyor decides).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nf::survey {

enum class TolerancePreset { Class15, Class25, Custom };

std::string_view tolerancePresetName(TolerancePreset preset);  ///< "15\"", "25\"", "custom"
std::optional<TolerancePreset> parseTolerancePreset(std::string_view name);

struct ToleranceLimits {
    double runSpread_rad = 0.0;                ///< two determinations on the same edge differ by at most
    double orientationMeanError_rad = 0.0;     ///< σ of one orientation (its mean error) at most
    double constantDrift_rad = 0.0;            ///< |Δ after − Δ before| at most
    double independentOrientations_rad = 0.0;  ///< two independent orientations of a line differ by at most
};

/// The preset's limits. 15″ class: 40″, 10″, 40″, 40″; 25″ class: 70″, 15″, 70″, 60″ (the
/// rules give no figure for the drift; the same-edge limit is used, since Δ before and after
/// are two determinations on the same edge). Custom has no limits of its own: nullopt.
std::optional<ToleranceLimits> presetLimits(TolerancePreset preset);

/// "" or the limit that is not a positive finite angle below 1°.
[[nodiscard]] std::string validate(const ToleranceLimits& limits);

enum class CheckKind { RunSpread, OrientationMeanError, ConstantDrift, IndependentOrientations };
std::string_view checkKindName(CheckKind kind);  ///< "run_spread", ... (report keys)

struct ToleranceCheck {
    CheckKind kind = CheckKind::RunSpread;
    std::string subject;  ///< the line (and group) checked: "K1-K2 before", "P1-P2"
    double figure_rad = 0.0;
    double limit_rad = 0.0;
    bool pass = true;       ///< figure ≤ limit ("at most")
    std::vector<int> runs;  ///< the runs the figure comes from (flagged when it fails)
};

/// A check with its verdict.
ToleranceCheck makeCheck(CheckKind kind, std::string subject, double figure_rad, double limit_rad,
                         std::vector<int> runs);

}  // namespace nf::survey
