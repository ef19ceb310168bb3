#include "vsnav/geometry/angle.hpp"

#include <cmath>

namespace vsnav::geometry {

double wrap_angle(double angle) {
  // std::remainder is exact (no loss for large angles) and returns a value in [−π, π].
  return std::remainder(angle, 2.0 * pi);
}

double angle_difference(double to, double from) { return wrap_angle(to - from); }

}  // namespace vsnav::geometry
