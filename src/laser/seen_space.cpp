#include "vsnav/laser/seen_space.hpp"

#include <cmath>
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
  while (!views_.empty() && scan.stamp - views_.back().stamp > params_.max_age) {
    views_.pop_back();
  }
  bool keep = views_.empty();
  if (!keep) {
    const geometry::Pose2 last_kept = views_.front().laser_T_odom.inverse();
    keep = (odom_T_laser.translation() - last_kept.translation()).norm() >= params_.view_spacing ||
           std::abs(geometry::angle_difference(odom_T_laser.theta, last_kept.theta)) >= params_.view_turn;
  }
  const geometry::Pose2 laser_T_odom = odom_T_laser.inverse();
  views_.push_front({scan.angle_min, scan.angle_increment, scan.ranges.size(), scan.range_max, scan.stamp,
                     laser_T_odom, laser_T_odom.rotation()});
  latest_is_kept_ = keep;
  // Kept views beyond the bound go, the oldest first; the latest view is never dropped.
  while (views_.size() > static_cast<std::size_t>(params_.max_views) + (keep ? 0 : 1)) {
    views_.pop_back();
  }
}

bool SeenSpace::sees(const View& view, const Eigen::Vector2d& odom_point) {
  const Eigen::Vector2d local = view.laser_R_odom * odom_point + view.laser_T_odom.translation();
  if (!(local.norm() < view.range_max)) {
    return false;
  }
  // Within the sweep, by half a beam at either end; the bearing may need one more turn (a sweep from below −π).
  const double beams_from_first = (geometry::fast_atan2(local.y(), local.x()) - view.angle_min) / view.angle_increment;
  const double turn = 2.0 * std::numbers::pi / view.angle_increment;
  const double beams = static_cast<double>(view.beams);
  for (const double beam : {beams_from_first, beams_from_first + turn}) {
    if (beam > -0.5 && beam < beams - 0.5) {
      return true;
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
