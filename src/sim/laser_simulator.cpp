#include "vsnav/sim/laser_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::sim {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * geometry::pi;

void require_laser_setting(bool condition, const std::string& message) {
  if (!condition) {
    throw InputError("laser configuration: " + message);
  }
}

// Calls visit(i) for every beam index i whose angle lies in the arc [start, start + span] (span ∈ [0, π]),
// both given relative to the first beam and measured counter-clockwise. The arc may wrap past 2π.
template <typename Visit>
void for_beams_in_arc(double start, double span, double increment, int beams, Visit visit) {
  // Widened by a hair so that a beam through the corner shared by two segments is never lost to rounding
  // in both; the range then comes from the segment's line a nanoradian past its end.
  constexpr double kArcMargin = 1e-9;
  start = std::fmod(start - kArcMargin, kTwoPi);
  span += 2.0 * kArcMargin;
  if (start < 0.0) {
    start += kTwoPi;
  }
  for (const double offset : {0.0, -kTwoPi}) {
    const double lo = start + offset;
    const double hi = lo + span;
    const int first = std::max(0, static_cast<int>(std::ceil(lo / increment)));
    const int last = std::min(beams - 1, static_cast<int>(std::floor(hi / increment)));
    for (int i = first; i <= last; ++i) {
      visit(i);
    }
  }
}

}  // namespace

void LaserConfig::validate() const {
  require_laser_setting(fov > 0.0 && fov <= kTwoPi, "fov must be in (0, 360] degrees");
  require_laser_setting(beams >= 2, "beams must be at least 2 (got " + std::to_string(beams) + ")");
  require_laser_setting(range_min >= 0.0 && std::isfinite(range_min), "range_min must be ≥ 0 m");
  require_laser_setting(range_max > range_min && std::isfinite(range_max), "range_max must be finite and > range_min");
  require_laser_setting(rate_hz > 0.0 && std::isfinite(rate_hz), "rate_hz must be > 0");
  require_laser_setting(range_sigma >= 0.0 && std::isfinite(range_sigma), "range_sigma must be ≥ 0 m");
  require_laser_setting(outlier_rate >= 0.0 && outlier_rate <= 1.0, "outlier_rate must be in [0, 1]");
  require_laser_setting(std::isfinite(mount.x) && std::isfinite(mount.y) && std::isfinite(mount.z), "mount must be finite");
}

LaserRayCaster::LaserRayCaster(const World& world, const LaserConfig& config) : config_(config) {
  config_.validate();
  segments_ = world.wall_segments();
  for (const Obstacle& obstacle : world.obstacles) {
    // A 2-D laser scans one horizontal plane: what is lower than the laser is not seen.
    if (obstacle_height(obstacle) <= config_.mount.z) {
      continue;
    }
    if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
      const auto corners = box->footprint();
      for (std::size_t k = 0; k < corners.size(); ++k) {
        segments_.push_back({corners[k], corners[(k + 1) % corners.size()]});
      }
    } else {
      const auto& cylinder = std::get<CylinderObstacle>(obstacle);
      circles_.push_back({cylinder.center, cylinder.radius});
    }
  }
  static_circles_ = circles_.size();
  people_ = world.people.size();
  place_people(world.people_at(0.0));
  const double angle_min = -0.5 * config_.fov;
  const double increment = config_.angle_increment();
  beam_cos_.resize(config_.beams);
  beam_sin_.resize(config_.beams);
  for (int i = 0; i < config_.beams; ++i) {
    beam_cos_[i] = std::cos(angle_min + i * increment);
    beam_sin_[i] = std::sin(angle_min + i * increment);
  }
}

void LaserRayCaster::place_people(const std::vector<CylinderObstacle>& people) {
  if (people.size() != people_) {
    throw InputError("laser ray caster: " + std::to_string(people.size()) + " people placed in a world of " +
                     std::to_string(people_));
  }
  circles_.resize(static_circles_);
  for (const CylinderObstacle& person : people) {
    if (person.height > config_.mount.z) {
      circles_.push_back({person.center, person.radius});
    }
  }
}

void LaserRayCaster::cast(const geometry::Pose2& world_T_laser, std::vector<double>& ranges) const {
  const int beams = config_.beams;
  const double increment = config_.angle_increment();
  const double angle_min = -0.5 * config_.fov;
  ranges.assign(beams, kInfinity);
  const geometry::Pose2 laser_T_world = world_T_laser.inverse();

  for (const WallSegment& segment : segments_) {
    const Eigen::Vector2d a = laser_T_world * segment.a;
    const Eigen::Vector2d b = laser_T_world * segment.b;
    // The line through a and b is n·p = c; a beam of direction u meets it at range c / (n·u).
    const Eigen::Vector2d n(a.y() - b.y(), b.x() - a.x());
    const double c = n.dot(a);
    if (c == 0.0) {
      continue;  // the laser lies on the segment's line: it sees the segment edge-on
    }
    const double angle_a = std::atan2(a.y(), a.x());
    double span = geometry::wrap_angle(std::atan2(b.y(), b.x()) - angle_a);
    double start = angle_a;
    if (span < 0.0) {
      start += span;
      span = -span;
    }
    for_beams_in_arc(start - angle_min, span, increment, beams, [&](int i) {
      const double along = n.x() * beam_cos_[i] + n.y() * beam_sin_[i];
      const double range = c / along;
      if (range > 0.0 && range < ranges[i]) {
        ranges[i] = range;
      }
    });
  }

  for (const Circle& circle : circles_) {
    const Eigen::Vector2d center = laser_T_world * circle.center;
    const double distance = center.norm();
    if (distance <= circle.radius) {
      continue;  // the laser is inside the cylinder: no outside surface to see
    }
    const double half_width = std::asin(circle.radius / distance);
    const double start = std::atan2(center.y(), center.x()) - half_width;
    const double c = distance * distance - circle.radius * circle.radius;
    for_beams_in_arc(start - angle_min, 2.0 * half_width, increment, beams, [&](int i) {
      // Nearest root of t² − 2 (u·p) t + |p|² − r² = 0.
      const double along = center.x() * beam_cos_[i] + center.y() * beam_sin_[i];
      const double discriminant = along * along - c;
      if (discriminant < 0.0) {
        return;
      }
      const double range = along - std::sqrt(discriminant);
      if (range > 0.0 && range < ranges[i]) {
        ranges[i] = range;
      }
    });
  }

  for (double& range : ranges) {
    if (range > config_.range_max) {
      range = kInfinity;
    }
  }
}

std::vector<double> LaserRayCaster::cast(const geometry::Pose2& world_T_laser) const {
  std::vector<double> ranges;
  cast(world_T_laser, ranges);
  return ranges;
}

SimulatedScan make_scan(const std::vector<double>& exact_ranges, const LaserConfig& config, double stamp,
                        std::mt19937_64& rng) {
  config.validate();
  if (exact_ranges.size() != static_cast<std::size_t>(config.beams)) {
    throw InputError("make_scan: " + std::to_string(exact_ranges.size()) + " ranges for a laser of " +
                     std::to_string(config.beams) + " beams");
  }
  SimulatedScan scan;
  scan.stamp = stamp;
  scan.angle_min = -0.5 * config.fov;
  scan.angle_increment = config.angle_increment();
  scan.range_min = config.range_min;
  scan.range_max = config.range_max;
  scan.ranges.resize(exact_ranges.size());

  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < exact_ranges.size(); ++i) {
    // Every beam draws the same three numbers whatever it hits, so that one beam's outcome never shifts
    // the random stream of the next: scans stay reproducible beam by beam.
    const double gaussian = noise(rng);
    const double outlier_draw = unit(rng);
    const double outlier_position = unit(rng);
    const double exact = exact_ranges[i];
    double range = exact + config.range_sigma * gaussian;
    if (outlier_draw < config.outlier_rate) {
      const double far_end = std::min(exact, config.range_max);
      range = config.range_min + outlier_position * (far_end - config.range_min);
    }
    if (range > config.range_max) {
      range = kInfinity;
    } else if (range < config.range_min) {
      range = -kInfinity;
    }
    scan.ranges[i] = static_cast<float>(range);
  }
  return scan;
}

}  // namespace vsnav::sim
