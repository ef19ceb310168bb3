#pragma once

// Random polygonal obstacles for the laser property tests.

#include <algorithm>
#include <cmath>
#include <vector>

#include "laser/scan_scenes.hpp"
#include "support/random.hpp"

namespace vsnav::testutil {

/// A random star-shaped polygon (3 to 9 vertices at 0.15 to 0.7 m from its centre, so both convex and
/// concave) centred 1.2 to 3.5 m in front of the laser.
inline std::vector<Eigen::Vector2d> random_polygon(Rng& rng) {
  const double distance = uniform(rng, 1.2, 3.5);
  const double bearing = uniform(rng, -1.5, 1.5);
  const Eigen::Vector2d centre = distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const int count = static_cast<int>(uniform(rng, 3.0, 10.0));
  std::vector<double> angles;
  for (int i = 0; i < count; ++i) {
    angles.push_back(uniform(rng, -std::numbers::pi, std::numbers::pi));
  }
  std::sort(angles.begin(), angles.end());
  std::vector<Eigen::Vector2d> polygon;
  for (const double angle : angles) {
    polygon.push_back(centre + uniform(rng, 0.15, 0.7) * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  polygon.push_back(polygon.front());  // closed
  return polygon;
}

}  // namespace vsnav::testutil
