#pragma once

#include <numbers>

namespace vsnav::geometry {

inline constexpr double pi = std::numbers::pi;

/// The same angle in [−π, π] [rad]. NaN stays NaN.
double wrap_angle(double angle);

/// The signed smallest rotation from `from` to `to`, in [−π, π] [rad].
double angle_difference(double to, double from);

constexpr double deg_to_rad(double degrees) { return degrees * (pi / 180.0); }
constexpr double rad_to_deg(double radians) { return radians * (180.0 / pi); }

}  // namespace vsnav::geometry
