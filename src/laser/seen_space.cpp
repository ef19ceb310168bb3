#include "vsnav/laser/seen_space.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

void validate(const SeenSpaceParams& params, std::string_view key_path) {
  seen_space_parameters().validate(params, std::string(key_path));
}

SeenSpace::SeenSpace(const SeenSpaceParams& params) : params_(params) { validate(params_); }

void SeenSpace::update(const LaserScan& scan, const geometry::Pose2& odom_T_laser) {
  validate(scan);
  if (!views_.empty() && !latest_is_kept_) {
    views_.pop_front();  // the latest view was only the latest: the new scan replaces it
  }
  while (!views_.empty() && scan.stamp - views_.back().scan.stamp > params_.max_age) {
    views_.pop_back();
  }
  bool keep = views_.empty();
  if (!keep) {
    const geometry::Pose2 last_kept = views_.front().laser_T_odom.inverse();
    keep = (odom_T_laser.translation() - last_kept.translation()).norm() >= params_.view_spacing ||
           std::abs(geometry::angle_difference(odom_T_laser.theta, last_kept.theta)) >= params_.view_turn;
  }
  const geometry::Pose2 laser_T_odom = odom_T_laser.inverse();
  views_.push_front({scan, laser_T_odom, laser_T_odom.rotation()});
  latest_is_kept_ = keep;
  // Kept views beyond the bound go, the oldest first; the latest view is never dropped.
  while (views_.size() > static_cast<std::size_t>(params_.max_views) + (keep ? 0 : 1)) {
    views_.pop_back();
  }
}

bool SeenSpace::sees(const View& view, const Eigen::Vector2d& odom_point) {
  const LaserScan& scan = view.scan;
  const Eigen::Vector2d local = view.laser_R_odom * odom_point + view.laser_T_odom.translation();
  const double range = local.norm();
  const double beams_from_first = (geometry::fast_atan2(local.y(), local.x()) - scan.angle_min) / scan.angle_increment;
  const double turn = 2.0 * std::numbers::pi / scan.angle_increment;  // a sweep that starts below −π
  const double beams = static_cast<double>(scan.ranges.size());
  for (const double beam : {beams_from_first, beams_from_first + turn}) {
    if (!(beam > -0.5 && beam < beams - 0.5)) {
      continue;
    }
    const auto nearest = static_cast<std::ptrdiff_t>(beam + 0.5);
    for (std::ptrdiff_t i = std::max<std::ptrdiff_t>(0, nearest - 1);
         i <= std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(scan.ranges.size()) - 1, nearest + 1); ++i) {
      const double measured = scan.ranges[static_cast<std::size_t>(i)];
      // No echo (+inf, or at range_max) is free space out to range_max, as ROS reads it; NaN says nothing.
      const double free_to = measured >= scan.range_max ? scan.range_max : measured;
      if (free_to > range && measured >= scan.range_min) {
        return true;
      }
    }
  }
  return false;
}

bool SeenSpace::seen(const Eigen::Vector2d& odom_point) const {
  for (const View& view : views_) {
    if (sees(view, odom_point)) {
      return true;
    }
  }
  return false;
}

}  // namespace vsnav::laser
