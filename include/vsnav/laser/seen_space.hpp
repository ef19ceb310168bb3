#pragma once

// Where the laser has looked recently: the fields of view of the scans of the last `max_age` seconds, out to their
// range_max, in the odometry frame. Everything else around the robot is unknown, above all the laser's blind sector
// behind it. Space in the shadow of an obstacle counts as looked at: what casts the shadow is an obstacle the robot
// knows (LocalObstacleMemory), and going round it forward brings the shadow into view. A robot that moves only
// where the laser has looked never puts its body where an obstacle could be that no scan had in its view.

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <string_view>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::laser {

struct SeenSpaceParams {
  /// [s] a view older than this is forgotten (odometry drift, things that move), > 0, at most the obstacle
  /// memory's max_age (what was looked at and forgotten would count as free)
  double max_age = 30.0;
  double view_spacing = 0.1;    //!< [m] a scan becomes a kept view once the laser has moved this far from the last, > 0
  double view_turn = 0.3;       //!< [rad] … or turned this much, > 0
  int max_views = 60;           //!< [1] the oldest views beyond this many are forgotten, ≥ 1
};

/// Throws ConfigError (`<key_path>.<field>`) for a value out of its range.
void validate(const SeenSpaceParams& params, std::string_view key_path = "safety.seen_space");

class SeenSpace {
 public:
  /// Throws ConfigError for invalid params.
  explicit SeenSpace(const SeenSpaceParams& params = {});

  /// Takes a scan taken with the laser at `odom_T_laser`: it is always the latest view, and is kept once the laser
  /// has moved or turned enough since the last kept one. Validates the scan (InputError).
  void update(const LaserScan& scan, const geometry::Pose2& odom_T_laser);

  /// Whether `odom_point` [m] lies in the field of view of a view, nearer than its range_max.
  bool seen(const Eigen::Vector2d& odom_point) const;

  std::size_t views() const { return views_.size(); }
  void clear() { views_.clear(); }

 private:
  // A scan's sweep (not its ranges) and where it was taken.
  struct View {
    double angle_min;        // [rad]
    double angle_increment;  // [rad]
    std::size_t beams;
    double range_max;  // [m]
    double stamp;      // [s]
    geometry::Pose2 laser_T_odom;
    Eigen::Matrix2d laser_R_odom;  // laser_T_odom's rotation, computed once
  };

  static bool sees(const View& view, const Eigen::Vector2d& odom_point);

  SeenSpaceParams params_;
  std::deque<View> views_;  // newest first; views_[0] is the latest scan, kept or not
  bool latest_is_kept_ = false;
};

}  // namespace vsnav::laser
