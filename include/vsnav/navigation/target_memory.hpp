#pragma once

// Visual data estimation (THESIS §7): what the robot knows of its target at every tick, seen or not.
//
// Unknown planar target (the thesis method): while the poster is tracked, the homography cur_H_ref is
// decomposed into (R, t/d*, n*) — d* the poster plane's distance from the camera at the goal, n* its normal
// there. d* itself is measured from odometry (PlaneDistanceEstimator): between two views the poster's centre
// gives the camera's travel in units of d*, odometry gives it in metres, and d* is their ratio (the thesis's
// d = ‖λ t̂‖ / ‖t_H‖ with λ = 1 for metric odometry), the median over the latest `plane_distance_pairs` pairs
// of views `min_baseline` to `max_baseline` apart. When the poster is lost, the plane in the camera frame at
// the loss, (n_rem, d_rem), is remembered; with the camera motion since the loss from odometry (R̂_lost, t̂_lost)
//     H_lost = R̂_lost + t̂_lost n_remᵀ / d_rem
// maps the poster as last seen into the current view: the virtual target, whose corners may fall outside
// the image (or behind the camera).
//
// Known target: the poster's size is known, so its pose comes from PnP on its four corners while visible;
// while lost, the remembered pose of the poster in the odometry frame is projected into the current view.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/mission_target.hpp"
#include "vsnav/navigation/plane_distance_estimator.hpp"
#include "vsnav/navigation/plane_normal_vote.hpp"
#include "vsnav/navigation/tick_report.hpp"
#include "vsnav/vision/landmark_tracker.hpp"

namespace vsnav::navigation {

enum class TargetModel {
  unknown_plane,  //!< "unknown-plane": decompose H, d* from odometry (THESIS §7, the thesis method)
  known_target,   //!< "known-target": PnP on the poster's model (needs MissionTarget::poster_size)
};

/// "unknown-plane" or "known-target"; throws ConfigError (`<key_path>`) naming both for anything else.
TargetModel target_model_from_name(std::string_view name, const std::string& key_path = "memory.model");
std::string_view to_string(TargetModel model);

struct TargetMemoryParams {
  bool loss_handling = true;  //!< estimate the target while it is lost (false: the no-loss-handling method)
  TargetModel model = TargetModel::unknown_plane;
  double initial_plane_distance = 2.0;  //!< [m] d* assumed until odometry has measured it (unknown plane), > 0
  double min_baseline = 0.4;  //!< [m] camera travel between the two views of a pair that measures d*, > 0
  /// [1] d* is the median of the latest this many pairs, in [1, 1000]: one pair per 0.4 m of travel is a
  /// dozen in a mission; the window bounds the memory of a long one and forgets the far, coarse pairs.
  int plane_distance_pairs = 32;
  double max_baseline = 2.0;  //!< [m] a pair whose camera travel is longer than this restarts from the newer view (odometry drift), > min_baseline
  /// [1] weight of each tracked view in the goal's position in the odometry frame, (0, 1]; 1: every view
  /// alone (no filtering). The goal does not move, so between views its pose in the odometry frame changes
  /// only by odometry drift, while one view's pose from the homography jitters by ±15 cm sideways and ±3° at
  /// 3 m from a 0.5 m poster (a sideways shift and a turn change the image by well under a pixel): 0.1
  /// averages over about 20 views (1.3 s at 15 Hz) and leaves a quarter of the jitter.
  double goal_filter_gain = 0.1;
  /// [px] mean shift of the poster's corners from the reference at which a view alone weighs one half in the
  /// goal's filter, > 0: a view weighs max(goal_filter_gain, 1 / (1 + (shift / this)²)). The tracker's error is
  /// a bias that grows with the image's difference from the reference (0.1 px at the corners 30 cm behind a
  /// goal 2.65 m from a 0.55 m poster: 2.3 cm sideways and 0.45°) and vanishes at the goal, where its jitter is
  /// 0.5 mm and 0.01°: the views near the goal decide where it is, and the average of the far ones does not hold
  /// their bias there.
  double trusted_view_shift = 3.0;
};

/// Throws ConfigError (`<key_path>.<field>`) for a value out of its range.
void validate(const TargetMemoryParams& params, const std::string& key_path = "memory");

/// The target at one tick.
struct TargetEstimate {
  TargetState state = TargetState::absent;
  /// Normalized-coordinate homography reference → current view (x_cur ∝ H x_ref), tracked or virtual.
  Eigen::Matrix3d cur_H_ref = Eigen::Matrix3d::Identity();
  std::optional<vision::Quad> corners;  //!< [px] the poster's corners in the current view; absent if one is behind the camera
  Eigen::Isometry3d desired_T_current = Eigen::Isometry3d::Identity();  //!< [m] current camera in the goal camera frame
  std::array<Eigen::Vector3d, 4> cam_corners{};  //!< [m] the poster's corners in the current camera frame
  Eigen::Vector3d cam_centre = Eigen::Vector3d::UnitZ();  //!< [m] the poster's centre in the current camera frame
  /// The corners on the unit sphere (THESIS §8), current optical frame: the tracked pixels lifted through K⁻¹,
  /// or the directions of the virtual corners (the remembered plane carried by odometry), behind the camera
  /// and near its image plane included, where `corners` has no pixels.
  std::array<Eigen::Vector3d, 4> bearings{};
  double plane_distance = 0.0;          //!< [m] d* used
  bool plane_distance_measured = false;  //!< d* measured (or known), not the initial guess
};

/// State: the reference's plane (desired corners, normal), the d* estimate and its last anchor view, and
/// what was remembered at the loss.
class TargetMemory {
 public:
  /// Throws InputError for an invalid target, ConfigError for invalid params or for the known-target model
  /// without a poster size.
  TargetMemory(const MissionTarget& target, const TargetMemoryParams& params = {});

  /// One tick. `observation`: the tracker's result on this tick's image (nothing when no image was looked
  /// at); `odom_T_cam`: the camera's pose in the odometry frame at the image (motion estimate · robot_T_cam).
  TargetEstimate update(const std::optional<vision::LandmarkObservation>& observation,
                        const Eigen::Isometry3d& odom_T_cam);

  /// Where the goal camera is expected in the odometry frame before the target has been seen (a route's next key
  /// view, by the pose taught from the one passed). Until the tracker finds the target, it is estimated as if it
  /// had been tracked from there, in the reference view itself, and lost at once: the virtual target and the goal
  /// come from odometry. With the poster's size known, the reference's plane (n*, d*) is PnP's on its corners;
  /// else the initial guess. The goal's filter starts there, and each view then weighs goal_filter_gain × its
  /// area over the reference's (at most 1): a view from twice the key view's distance, whose pose is four times
  /// less certain, a quarter. Nothing once the target has been seen.
  void expect_at(const Eigen::Isometry3d& odom_T_goal_cam);

  /// The estimate of the last update.
  const TargetEstimate& estimate() const { return estimate_; }
  bool has_seen() const { return has_seen_; }
  /// [m] d* (the initial guess until measured).
  double plane_distance() const { return plane_distance_; }
  bool plane_distance_measured() const { return plane_distance_measured_; }
  /// Unit normal n* of the poster plane in the goal camera frame (points from the camera to the plane).
  const Eigen::Vector3d& plane_normal() const { return normal_; }

  /// The poster's corners [m] in a camera frame at `desired_T_camera` (goal camera frame), from the
  /// reference's plane and d*: what the camera there would see (prediction, virtual targets).
  std::array<Eigen::Vector3d, 4> corners_in(const Eigen::Isometry3d& desired_T_camera) const;

 private:
  std::optional<Eigen::Isometry3d> decompose(const Eigen::Matrix3d& cur_H_ref_normalized, double precision);
  double area_ratio(const vision::Quad& corners) const;
  std::optional<Eigen::Isometry3d> pnp(const vision::Quad& corners) const;
  TargetEstimate estimate_at(TargetState state, const Eigen::Isometry3d& desired_T_current) const;
  double corner_shift(const vision::Quad& corners) const;
  Eigen::Isometry3d filter_goal(const Eigen::Isometry3d& current_T_desired, const Eigen::Isometry3d& odom_T_cam,
                                double gain);

  MissionTarget target_;
  TargetMemoryParams params_;
  Eigen::Matrix3d K_;
  Eigen::Matrix3d K_inverse_;
  std::array<Eigen::Vector3d, 4> ref_rays_{};  // reference corners as rays (x, y, 1), normalized
  Eigen::Vector3d ref_centre_ray_ = Eigen::Vector3d::UnitZ();  // the diagonals' intersection, as a ray
  Eigen::Vector3d normal_ = Eigen::Vector3d::UnitZ();
  bool normal_known_ = false;
  double plane_distance_ = 2.0;
  bool plane_distance_measured_ = false;
  PlaneDistanceEstimator plane_distance_estimator_;
  PlaneNormalVote normal_vote_;  // n* from the views that observe it
  // At the loss: the camera in the odometry frame and in the goal camera frame (metric), the plane there.
  std::optional<Eigen::Isometry3d> loss_odom_T_cam_;
  Eigen::Isometry3d loss_desired_T_cam_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d loss_H_ref_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d loss_normal_ = Eigen::Vector3d::UnitZ();
  double loss_distance_ = 1.0;
  vision::Quad loss_corners_{};  // [px] the poster as last tracked
  // The goal robot pose in the odometry frame, averaged over the tracked views (goal_filter_gain).
  std::optional<geometry::Pose2> odom_T_goal_;
  double filtered_plane_distance_ = 0.0;  // [m] the d* odom_T_goal_ was computed with
  bool has_seen_ = false;
  bool goal_taught_ = false;  // the goal's filter began at the pose a route taught (expect_at)
  bool visible_ = false;
  // Known target: the poster frame (centre, x right, y down, z into the wall) in the goal camera frame.
  Eigen::Isometry3d desired_T_poster_ = Eigen::Isometry3d::Identity();
  TargetEstimate estimate_;
};

}  // namespace vsnav::navigation
