#pragma once

// Where the laser has looked recently: the free space in front of each return, for the views of the last
// `max_age` seconds, in the odometry frame. A point is seen when one of these views had it in its field of view
// and a return from farther along the same bearing (or no echo within range, as ROS reads +inf); everything else
// around the robot is unknown (behind it, in the shadow of an obstacle, along a beam that returned NaN). A robot that moves only through seen space never moves its
// body where an unseen obstacle could be.

#include <Eigen/Core>
#include <cstddef>
#include <deque>
#include <string_view>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::laser {

struct SeenSpaceParams {
  double max_age = 10.0;        //!< [s] a view older than this is forgotten (odometry drift, things that move), > 0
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

  /// Whether `odom_point` [m] lies in the free space of a view: in its field of view, with a return farther along
  /// the nearest beam or one of its two neighbours (a single dropped return does not blind a bearing), or no
  /// echo there within range_max.
  bool seen(const Eigen::Vector2d& odom_point) const;

  std::size_t views() const { return views_.size(); }
  void clear() { views_.clear(); }

 private:
  struct View {
    LaserScan scan;
    geometry::Pose2 laser_T_odom;
    Eigen::Matrix2d laser_R_odom;  // laser_T_odom's rotation, computed once
  };

  static bool sees(const View& view, const Eigen::Vector2d& odom_point);

  SeenSpaceParams params_;
  std::deque<View> views_;  // newest first; views_[0] is the latest scan, kept or not
  bool latest_is_kept_ = false;
};

}  // namespace vsnav::laser
