#include "vsnav/navigation/obstacle_sensing.hpp"

#include <algorithm>
#include <utility>

#include "vsnav/geometry/pose2.hpp"

namespace vsnav::navigation {

std::vector<std::vector<Eigen::Vector2d>> ObstacleView::boundaries_in_robot_frame() const {
  std::vector<std::vector<Eigen::Vector2d>> boundaries;
  if (!obstacles) {
    return boundaries;
  }
  const geometry::Pose2 robot_T_scan = scan_T_robot.inverse();
  for (std::size_t i = 0; i < obstacles->size(); ++i) {
    std::vector<Eigen::Vector2d> points;
    for (const Eigen::Vector2d& p : obstacles->spline_control_points(i)) {
      points.push_back(robot_T_scan * p);
    }
    boundaries.push_back(std::move(points));
  }
  return boundaries;
}

std::vector<TrackedObstacle> ObstacleView::tracks_in_robot_frame(const geometry::Pose2& odom_T_robot) const {
  std::vector<TrackedObstacle> robot_tracks;
  if (!tracks) {
    return robot_tracks;
  }
  const geometry::Pose2 robot_T_odom = odom_T_robot.inverse();
  for (const laser::Track& track : *tracks) {
    if (track.confirmed) {
      robot_tracks.push_back({track.id, robot_T_odom * track.filter.position(),
                              robot_T_odom.rotation() * track.filter.velocity(), track.moving, track.radius});
    }
  }
  return robot_tracks;
}

ObstacleSensing::ObstacleSensing(const laser::ObstacleModelParams& laser, const geometry::Pose2& robot_T_laser,
                                 const SafetyParams& safety, const std::optional<laser::TrackingParams>& tracking)
    : obstacles_(laser, robot_T_laser),
      memory_(safety.memory),
      seen_space_(safety.seen_space),
      watchdog_(safety.laser_timeout, safety.frozen_scans) {
  if (tracking) {
    tracker_.emplace(*tracking);
  }
}

// The tracker on the model's clusters; each cluster's velocity in the scan's frame, a moving track's or zero.
void ObstacleSensing::track(const laser::LaserScan& scan) {
  tracker_->update(scan.stamp, obstacles_.clusters(), obstacles_.viewpoint(), odom_T_scan_, scan,
                   obstacles_.robot_T_laser());
  const Eigen::Matrix2d scan_R_odom = odom_T_scan_.rotation().transpose();
  velocities_.assign(obstacles_.clusters().size(), Eigen::Vector2d::Zero());
  for (std::size_t c = 0; c < velocities_.size(); ++c) {
    const std::optional<std::size_t> t = tracker_->track_of_cluster(c);
    if (t && tracker_->tracks()[*t].moving) {
      velocities_[c] = scan_R_odom * tracker_->tracks()[*t].filter.velocity();
    }
  }
}

// The scan's obstacle points into the memory, but a moving track's: where a person was is no obstacle.
void ObstacleSensing::remember(const laser::LaserScan& scan) {
  // Rotations computed once: Pose2's product with a point takes a sincos.
  const Eigen::Matrix2d odom_R_scan = odom_T_scan_.rotation();
  odom_points_.clear();
  const laser::PointGroups& clusters = obstacles_.clusters();
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (c < velocities_.size() && !velocities_[c].isZero()) {
      continue;
    }
    for (const Eigen::Vector2d& point : clusters[c]) {
      odom_points_.push_back(odom_R_scan * point + odom_T_scan_.translation());
    }
  }
  const geometry::Pose2 odom_T_laser = odom_T_scan_ * obstacles_.robot_T_laser();
  memory_.update(scan, odom_T_laser, odom_points_);
  seen_space_.update(scan, odom_T_laser);
  const Eigen::Matrix2d scan_R_odom = odom_R_scan.transpose();
  remembered_.clear();
  for (const laser::RememberedPoint& point : memory_.points()) {
    if (point.stamp < memory_.latest_stamp()) {
      remembered_.add_point(scan_R_odom * (point.position - odom_T_scan_.translation()));
    }
  }
  remembered_.close_group();
}

ObstacleView ObstacleSensing::update(const std::optional<laser::LaserScan>& scan, double stamp,
                                     const MotionEstimate& motion) {
  if (scan && watchdog_.admit(*scan, motion.odom_T_robot)) {
    obstacles_.update(*scan);
    // The scan may be older than the tick: the robot where it was then.
    odom_T_scan_ = geometry::unicycle_motion(motion.odom_T_robot, motion.linear, motion.angular,
                                             std::min(0.0, scan->stamp - stamp));
    if (tracker_) {
      track(*scan);
    }
    remember(*scan);
  }
  ObstacleView view;
  view.obstacles = watchdog_.has_scan() ? &obstacles_ : nullptr;
  view.remembered = watchdog_.has_scan() ? &remembered_ : nullptr;
  view.seen_space = watchdog_.has_scan() ? &seen_space_ : nullptr;
  if (tracker_ && watchdog_.has_scan()) {
    view.velocities = velocities_;
    view.tracks = &tracker_->tracks();
  }
  view.odom_T_scan = odom_T_scan_;
  view.scan_T_robot = odom_T_scan_.inverse() * motion.odom_T_robot;
  view.laser = watchdog_.health(stamp);
  return view;
}

}  // namespace vsnav::navigation
