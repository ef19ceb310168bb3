#pragma once

// d*, the poster plane's distance from the camera at the goal, measured from odometry (THESIS §7's
// d = ‖λ t̂‖ / ‖t_H‖ with λ = 1 for metric odometry). The poster's centre Q is one point of the odometry frame:
// Q = c_k + d* R_k p_k in every view k (c_k, R_k the camera's pose from odometry, p_k the centre in the camera in
// units of d*), so between an anchor view j and a view k, c_k − c_j = d* (R_j p_j − R_k p_k): d* is the ratio of
// the camera's travel in metres to the same travel in units of d*. The centre, not the goal camera, is the point
// compared: the homography puts it to a fraction of a pixel in direction and to the poster's scale in depth,
// while the goal camera's position swings by d* times every error of the decomposed rotation (a metre sideways
// for a 0.5 m poster 8 m away). Far from the poster one pair can still be a few per cent off (a poster of
// 30 px), so d* is the median of the latest pairs.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <deque>
#include <optional>

namespace vsnav::navigation {

class PlaneDistanceEstimator {
 public:
  /// `min_baseline` < `max_baseline` [m]: the camera travel between the two views of a pair; `window` ≥ 1: how
  /// many of the latest pairs the median is taken over (TargetMemoryParams, validated there).
  PlaneDistanceEstimator(double min_baseline, double max_baseline, int window);

  /// One view of the tracked poster: `cam_centre_unit`, its centre in this camera's frame in units of d*;
  /// `odom_T_cam`, the camera's pose in the odometry frame. Returns d* [m] when the view ends a pair (it is at
  /// least min_baseline from the anchor view, and then becomes the anchor); nothing otherwise. A view more
  /// than max_baseline from the anchor replaces it without a measurement (odometry drifts over long travel).
  std::optional<double> add_view(const Eigen::Vector3d& cam_centre_unit, const Eigen::Isometry3d& odom_T_cam);

  /// Forgets the anchor view (the poster too small to measure): the next view starts a new pair. The pairs
  /// measured so far are kept.
  void restart_pair() { anchor_odom_T_cam_.reset(); }

 private:
  void anchor_at(const Eigen::Isometry3d& odom_T_cam, const Eigen::Vector3d& odom_centre_unit);
  double median_of_pairs() const;

  double min_baseline_;
  double max_baseline_;
  std::size_t window_;
  std::deque<double> pair_distances_;  // [m] d* of the latest pairs of views, oldest first
  // The anchor view: the camera in the odometry frame, and the poster's centre seen from it in units of d*,
  // rotated into the odometry frame.
  std::optional<Eigen::Isometry3d> anchor_odom_T_cam_;
  Eigen::Vector3d anchor_odom_centre_unit_ = Eigen::Vector3d::Zero();
};

}  // namespace vsnav::navigation
