#pragma once

// Synthetic laser scans of known scenes for the laser tests: exact ray casting against segments and circles,
// then optional noise. Scenes are in the laser frame.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::testutil {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

struct Circle {
  Eigen::Vector2d centre;
  double radius;
};

struct Scene {
  std::vector<Segment> segments;
  std::vector<Circle> circles;

  /// An axis-aligned box of size (length × width) centred at `centre`, turned by `yaw` [rad].
  Scene& box(const Eigen::Vector2d& centre, double length, double width, double yaw) {
    const Eigen::Matrix2d r = (Eigen::Matrix2d() << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw)).finished();
    const std::array<Eigen::Vector2d, 4> corners{Eigen::Vector2d(length / 2, width / 2), Eigen::Vector2d(-length / 2, width / 2),
                                                 Eigen::Vector2d(-length / 2, -width / 2), Eigen::Vector2d(length / 2, -width / 2)};
    for (std::size_t i = 0; i < 4; ++i) {
      segments.push_back({centre + r * corners[i], centre + r * corners[(i + 1) % 4]});
    }
    return *this;
  }
  Scene& polyline(const std::vector<Eigen::Vector2d>& points) {
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      segments.push_back({points[i], points[i + 1]});
    }
    return *this;
  }
  Scene& circle(const Eigen::Vector2d& centre, double radius) {
    circles.push_back({centre, radius});
    return *this;
  }
};

/// `world` (in frame W) as a laser at `world_T_laser` sees it: the same scene in the laser frame.
inline Scene seen_from(const Scene& world, const geometry::Pose2& world_T_laser) {
  const geometry::Pose2 laser_T_world = world_T_laser.inverse();
  Scene local;
  for (const Segment& segment : world.segments) {
    local.segments.push_back({laser_T_world * segment.a, laser_T_world * segment.b});
  }
  for (const Circle& circle : world.circles) {
    local.circles.push_back({laser_T_world * circle.centre, circle.radius});
  }
  return local;
}

/// The URG-04LX of the thesis: 682 beams over 240°, 5 m.
inline laser::LaserScan urg04lx_scan_header(std::size_t beams = 682) {
  laser::LaserScan scan;
  scan.angle_min = -geometry::deg_to_rad(120.0);
  scan.angle_increment = geometry::deg_to_rad(240.0) / static_cast<double>(beams - 1);
  scan.range_min = 0.02;
  scan.range_max = 5.0;
  scan.ranges.assign(beams, std::numeric_limits<double>::infinity());
  return scan;
}

/// Distance along the unit ray from the origin in `direction` to the first hit, or +inf.
inline double cast_ray(const Scene& scene, const Eigen::Vector2d& direction) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : scene.segments) {
    const Eigen::Vector2d e = s.b - s.a;
    const double denominator = direction.x() * e.y() - direction.y() * e.x();
    if (std::abs(denominator) < 1e-15) {
      continue;
    }
    const double t = (s.a.x() * e.y() - s.a.y() * e.x()) / denominator;  // along the ray
    const double u = (s.a.x() * direction.y() - s.a.y() * direction.x()) / denominator;  // along the segment
    if (t > 0.0 && u >= 0.0 && u <= 1.0) {
      best = std::min(best, t);
    }
  }
  for (const Circle& c : scene.circles) {
    const double along = direction.dot(c.centre);
    const double discriminant = along * along - (c.centre.squaredNorm() - c.radius * c.radius);
    if (discriminant >= 0.0) {
      const double t = along - std::sqrt(discriminant);
      if (t > 0.0) {
        best = std::min(best, t);
      }
    }
  }
  return best;
}

/// The noise-free scan of `scene`; misses read +inf, hits beyond range_max too (no echo).
inline laser::LaserScan cast_scan(const Scene& scene, laser::LaserScan scan = urg04lx_scan_header()) {
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double angle = scan.beam_angle(i);
    const double range = cast_ray(scene, {std::cos(angle), std::sin(angle)});
    scan.ranges[i] = range < scan.range_max ? range : std::numeric_limits<double>::infinity();
  }
  return scan;
}

/// Replaces a `fraction` of the beams by a uniformly random range (salt and pepper) and as many by NaN.
inline void add_salt_pepper_and_nan(laser::LaserScan& scan, double fraction, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double& range : scan.ranges) {
    const double draw = unit(rng);
    if (draw < fraction) {
      range = scan.range_min + unit(rng) * (scan.range_max - scan.range_min);
    } else if (draw < 2.0 * fraction) {
      range = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

}  // namespace vsnav::testutil
