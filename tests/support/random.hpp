#pragma once

// Random inputs for property tests. Every generator takes the test's seeded engine, so a failure
// reproduces from the seed that SCOPED_TRACE prints.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdlib>
#include <numbers>
#include <random>
#include <string>

namespace vsnav::testutil {

using Rng = std::mt19937_64;

/// How many random cases a property test runs: VSNAV_PROPERTY_CASES from the environment when set (to
/// run a longer search), else `fallback`.
inline int property_cases(int fallback = 1000) {
  if (const char* value = std::getenv("VSNAV_PROPERTY_CASES")) {
    return std::stoi(value);
  }
  return fallback;
}

inline double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

inline Eigen::Vector3d random_unit_vector(Rng& rng) {
  std::normal_distribution<double> normal;
  Eigen::Vector3d v;
  do {
    v = {normal(rng), normal(rng), normal(rng)};
  } while (v.norm() < 1e-6);
  return v.normalized();
}

/// A rotation about a uniformly random axis by an angle uniform in [0, max_angle] [rad].
inline Eigen::Matrix3d random_rotation(Rng& rng, double max_angle = std::numbers::pi) {
  return Eigen::AngleAxisd(uniform(rng, 0.0, max_angle), random_unit_vector(rng)).toRotationMatrix();
}

inline Eigen::Vector2d random_point(Rng& rng, double half_extent) {
  return {uniform(rng, -half_extent, half_extent), uniform(rng, -half_extent, half_extent)};
}

}  // namespace vsnav::testutil
