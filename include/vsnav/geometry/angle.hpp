#pragma once

#include <numbers>

namespace vsnav::geometry {

inline constexpr double pi = std::numbers::pi;

/// The same angle in [−π, π] [rad]. NaN stays NaN.
double wrap_angle(double angle);

/// The signed smallest rotation from `from` to `to`, in [−π, π] [rad].
double angle_difference(double to, double from);

/// atan2(y, x) [rad] in [−π, π] to within 1.2e-5 rad, by a polynomial instead of libm's exact one: that of
/// Abramowitz & Stegun 4.4.49 on the octant. For a beam's index (a URG-04LX's beams are 6e-3 rad apart), not for
/// geometry that must be exact. (0, 0) gives 0; NaN gives NaN.
inline double fast_atan2(double y, double x) {
  const double ax = x < 0.0 ? -x : x;
  const double ay = y < 0.0 ? -y : y;
  const double larger = ax > ay ? ax : ay;
  if (larger == 0.0) {
    return 0.0;
  }
  const double z = (ax > ay ? ay : ax) / larger;  // in [0, 1]
  const double z2 = z * z;
  double angle = z * (0.9998660 + z2 * (-0.3302995 + z2 * (0.1801410 + z2 * (-0.0851330 + z2 * 0.0208351))));
  if (ay > ax) {
    angle = 0.5 * pi - angle;
  }
  if (x < 0.0) {
    angle = pi - angle;
  }
  return y < 0.0 ? -angle : angle;
}

constexpr double deg_to_rad(double degrees) { return degrees * (pi / 180.0); }
constexpr double rad_to_deg(double radians) { return radians * (180.0 / pi); }

}  // namespace vsnav::geometry
