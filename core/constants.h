// Physical constants and the conventions of the whole program, written once.
//
// Conventions (see docs/conventions.md for the geometric picture):
//  * Inside core every quantity is SI: angles in rad, times in s, rates in rad/s,
//    angle random walk in rad/sqrt(s). Degrees, arcseconds, mils, gons, deg/h and
//    deg/sqrt(h) exist only at the edges (units.h).
//  * The table angle alpha is the encoder angle: it increases in the direction in
//    which the encoder count increases ("positive table rate"), alpha = 0 at the
//    zero index.
//  * phi is the angle of the paper's eq. (1):
//        Omega_G = Omega*sin(theta) + w_ie*sin(L)*sin(theta) + w_ie*cos(L)*cos(theta)*cos(alpha + phi)
//    i.e. true north lies at encoder angle alpha = -phi. Equivalently phi is the angle
//    from true north to the zero reference edge, measured in the encoder's positive
//    sense. It is reported in [0, 2*pi).
#pragma once

#include <numbers>

namespace nf {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * kPi;

/// Earth rotation rate relative to inertial space (WGS-84), rad/s.
inline constexpr double kEarthRate = 7.2921150e-5;

inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
inline constexpr double kArcsecToRad = kPi / (180.0 * 3600.0);
inline constexpr double kRadToArcsec = 1.0 / kArcsecToRad;

}  // namespace nf
