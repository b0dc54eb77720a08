// Unit conversions, parsing and formatting: the only place where degrees, arcseconds,
// DMS, NATO mils (6400 per turn), mils of the 6000 circle, gons (400 per turn), deg/h and
// deg/sqrt(h) exist.
// Everything returned to core is SI (rad, rad/s, rad/sqrt(s)).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/constants.h"

namespace nf::units {

// ---- plain conversions ---------------------------------------------------------------
constexpr double degToRad(double deg) { return deg * kDegToRad; }
constexpr double radToDeg(double rad) { return rad * kRadToDeg; }
constexpr double arcsecToRad(double as) { return as * kArcsecToRad; }
constexpr double radToArcsec(double rad) { return rad * kRadToArcsec; }
constexpr double milToRad(double mil) { return mil * kTwoPi / 6400.0; }
constexpr double radToMil(double rad) { return rad * 6400.0 / kTwoPi; }
/// The 6000-mil circle (Chinese and former Warsaw Pact artillery and survey), beside NATO's 6400.
constexpr double mil6000ToRad(double mil) { return mil * kTwoPi / 6000.0; }
constexpr double radToMil6000(double rad) { return rad * 6000.0 / kTwoPi; }
constexpr double gonToRad(double gon) { return gon * kTwoPi / 400.0; }
constexpr double radToGon(double rad) { return rad * 400.0 / kTwoPi; }
/// deg/h <-> rad/s (gyro bias, Earth rate)
constexpr double degPerHourToRadPerSec(double v) { return v * kDegToRad / 3600.0; }
constexpr double radPerSecToDegPerHour(double v) { return v * kRadToDeg * 3600.0; }
/// deg/s <-> rad/s (table rate)
constexpr double degPerSecToRadPerSec(double v) { return v * kDegToRad; }
/// deg/sqrt(h) <-> rad/sqrt(s) (angle random walk): 1 deg/sqrt(h) = (pi/180)/60 rad/sqrt(s)
constexpr double degPerSqrtHourToRadPerSqrtSec(double v) { return v * kDegToRad / 60.0; }
constexpr double radPerSqrtSecToDegPerSqrtHour(double v) { return v * kRadToDeg * 60.0; }
/// deg/h/sqrt(h) <-> rad/s/sqrt(s) (rate random walk)
constexpr double degPerHourSqrtHourToSi(double v) { return v * kDegToRad / (3600.0 * 60.0); }

/// Wrap an angle to [0, 2*pi).
double wrapTwoPi(double rad);
/// Wrap an angle to (-pi, pi].
double wrapPi(double rad);

// ---- angle units at the edges ---------------------------------------------------------
/// Mil is NATO's (6400 per turn), Mil6000 the 6000-per-turn circle. New units go at the end.
enum class AngleUnit { Degrees, Dms, Mil, Gon, Arcsec, Radians, Mil6000 };

/// Parse "deg", "dms", "mil", "mil6000", "gon", "arcsec", "rad" (case-insensitive).
std::optional<AngleUnit> parseAngleUnit(std::string_view text);
std::string_view angleUnitName(AngleUnit unit);

struct ParseResult {
    double value = 0.0;  ///< rad on success
    std::string error;   ///< empty on success, otherwise why the text was refused
    bool ok() const { return error.empty(); }
};

/// Parse an angle. Accepted forms (C locale, '.' decimal point):
///   decimal degrees        "30.5", "-12.25", "30.5°", "30.5deg"
///   degrees-minutes-secs   "30°30'15.2\"", "30 30 15.2", "30:30:15.2", "-30d30m15.2s"
///   with a hemisphere      "30.5N", "30°30'S", "120E", "120W" (S and W negate)
/// Minutes and seconds must be in [0, 60). Anything else is refused with a message.
ParseResult parseAngle(std::string_view text);

/// parseAngle() for a latitude: only N and S are hemispheres ("30W" is refused: E and W
/// name longitudes, and taking W as a minus sign would silently put the site south).
ParseResult parseLatitude(std::string_view text);
/// parseAngle() for a longitude: only E and W are hemispheres.
ParseResult parseLongitude(std::string_view text);

/// Parse an angle written in the given unit (decimal number; DMS forms for Degrees/Dms).
ParseResult parseAngle(std::string_view text, AngleUnit unit);

/// Format an angle. Degrees: "226.540000°" (decimals digits); Dms: "226°32'24.00\""
/// (decimals digits on the seconds, carried correctly so that 59.999" never prints as 60");
/// Mil: "4027.4 mil"; Mil6000: "3775.7 mil6000"; Gon: "251.7111 gon"; Arcsec: "12.3\""; Radians: "3.954 rad".
std::string formatAngle(double rad, AngleUnit unit, int decimals);

/// Format a latitude as DMS with hemisphere: 30°15'00.0"N.
std::string formatLatitude(double rad, int secondDecimals = 1);
/// Format a longitude as DMS with hemisphere: 114°42'00.0"E.
std::string formatLongitude(double rad, int secondDecimals = 1);

}  // namespace nf::units
