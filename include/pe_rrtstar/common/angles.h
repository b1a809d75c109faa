#pragma once
/// \file
/// The constant pi and degree/radian conversion, shared so that no file spells out its own.

namespace pe_rrtstar {

/// The ratio of a circle's circumference to its diameter, i.e. half a turn in radians.
inline constexpr double kPi = 3.14159265358979323846;

/// The angle `degrees`, given in degrees, converted to radians, evaluated as degrees · kPi / 180.
constexpr double radians(double degrees) { return degrees * kPi / 180.0; }

/// The angle `radians`, given in radians, converted to degrees, evaluated as radians · 180 / kPi.
constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace pe_rrtstar
