#include "vsnav/navigation/target_memory.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/homography.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/navigation/navigation_parameters.hpp"

namespace vsnav::navigation {

namespace {

// The poster's corners in its own frame (centre, x right, y down as the camera sees it, z into the wall), in
// the order of vision::Quad: top-left, top-right, bottom-right, bottom-left.
std::vector<cv::Point3d> poster_model(const Eigen::Vector2d& size) {
  const double w = 0.5 * size.x();
  const double h = 0.5 * size.y();
  return {{-w, -h, 0.0}, {w, -h, 0.0}, {w, h, 0.0}, {-w, h, 0.0}};
}

// Depths below this are behind (or at) the camera: no pixel.
constexpr double kMinDepth = 1e-3;

// [1] ‖t/d‖ above which a decomposition's normal is trusted (t/d → 0 leaves n unobservable).
constexpr double kMinNormalRatio = 0.3;

// [1] the poster's image area relative to the reference's below which its homography is too imprecise to
// measure n or d* (0.05: a poster at 4.5 times its distance at the goal, about 40 px wide for the thesis's).
constexpr double kMinAreaRatio = 0.05;

// A robot pose in 3-D as the robot's pose on the floor: position and the heading of its x axis.
geometry::Pose2 floor_pose(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& R = pose.linear();
  return {pose.translation().x(), pose.translation().y(), std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace

TargetModel target_model_from_name(std::string_view name, const std::string& key_path) {
  if (name == "unknown-plane") {
    return TargetModel::unknown_plane;
  }
  if (name == "known-target") {
    return TargetModel::known_target;
  }
  throw ConfigError(key_path, "must be unknown-plane or known-target (got '" + std::string(name) + "')");
}

std::string_view to_string(TargetModel model) {
  return model == TargetModel::unknown_plane ? "unknown-plane" : "known-target";
}

void validate(const TargetMemoryParams& params, const std::string& key_path) {
  target_memory_parameters().validate(params, key_path);
}

TargetMemory::TargetMemory(const MissionTarget& target, const TargetMemoryParams& params)
    : target_(target),
      params_(params),
      plane_distance_estimator_(params.min_baseline, params.max_baseline, params.plane_distance_pairs),
      normal_vote_(target.robot_T_cam.linear().transpose() * Eigen::Vector3d::UnitZ()) {
  validate(target_);
  validate(params_);
  K_ = target_.camera.K();
  K_inverse_ = target_.camera.K_inverse();
  for (std::size_t i = 0; i < 4; ++i) {
    ref_rays_[i] = K_inverse_ * target_.reference_corners[i].homogeneous();
  }
  // The centre of a rectangle is where its diagonals cross, in any perspective view of it.
  const Eigen::Vector3d diagonal_a = ref_rays_[0].cross(ref_rays_[2]);
  const Eigen::Vector3d diagonal_b = ref_rays_[1].cross(ref_rays_[3]);
  const Eigen::Vector3d centre = diagonal_a.cross(diagonal_b);
  if (std::abs(centre.z()) < 1e-12) {
    throw InputError("mission target: the reference corners do not form a quadrilateral");
  }
  ref_centre_ray_ = centre / centre.z();
  plane_distance_ = params_.initial_plane_distance;

  if (params_.model == TargetModel::known_target) {
    if (!target_.poster_size) {
      throw ConfigError("navigator.memory.model", "known-target needs the poster's size (MissionTarget::poster_size)");
    }
    const std::optional<Eigen::Isometry3d> desired_T_poster = pnp(target_.reference_corners);
    if (!desired_T_poster) {
      throw InputError("mission target: PnP finds no pose of the poster in the reference image");
    }
    desired_T_poster_ = *desired_T_poster;
    normal_ = desired_T_poster_.linear().col(2);
    normal_known_ = true;
    plane_distance_ = normal_.dot(desired_T_poster_.translation());
    plane_distance_measured_ = true;
  }
  estimate_.plane_distance = plane_distance_;
  estimate_.plane_distance_measured = plane_distance_measured_;
}

double TargetMemory::corner_shift(const vision::Quad& corners) const {
  double shift = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    shift += 0.25 * (corners[i] - target_.reference_corners[i]).norm();
  }
  return shift;
}

double TargetMemory::area_ratio(const vision::Quad& corners) const {
  return std::abs(vision::signed_area(corners)) / std::abs(vision::signed_area(target_.reference_corners));
}

std::optional<Eigen::Isometry3d> TargetMemory::pnp(const vision::Quad& corners) const {
  std::vector<cv::Point2d> image_points;
  for (const Eigen::Vector2d& corner : corners) {
    image_points.emplace_back(corner.x(), corner.y());
  }
  cv::Mat camera_matrix;
  cv::eigen2cv(K_, camera_matrix);
  cv::Mat rvec;
  cv::Mat tvec;
  if (!cv::solvePnP(poster_model(*target_.poster_size), image_points, camera_matrix, cv::noArray(), rvec, tvec, false,
                    cv::SOLVEPNP_IPPE)) {
    return std::nullopt;
  }
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  cv::cv2eigen(rotation, R);
  cv::cv2eigen(tvec, t);
  if (!R.allFinite() || !t.allFinite() || t.z() <= 0.0) {
    return std::nullopt;
  }
  return geometry::make_isometry(R, t);
}

std::optional<Eigen::Isometry3d> TargetMemory::decompose(const Eigen::Matrix3d& cur_H_ref_normalized, double precision) {
  std::array<Eigen::Vector2d, 4> reference_points;
  for (std::size_t i = 0; i < 4; ++i) {
    reference_points[i] = ref_rays_[i].head<2>();
  }
  std::vector<geometry::HomographyDecomposition> solutions;
  Eigen::Matrix3d H;
  try {
    H = geometry::normalize_homography(cur_H_ref_normalized);
    solutions = geometry::decompose_homography(H, reference_points);
  } catch (const InputError&) {
    return std::nullopt;  // a degenerate homography this tick
  }
  if (solutions.empty()) {
    return std::nullopt;
  }
  geometry::DecompositionPriors priors;
  // The vertical in the camera frame, from how the camera is mounted (−y for a level camera).
  priors.camera_up = target_.robot_T_cam.linear().transpose() * Eigen::Vector3d::UnitZ();
  // The reference view faces the poster; once a normal is known, the solution must agree with it.
  priors.expected_normal = normal_known_ ? normal_ : Eigen::Vector3d::UnitZ();
  const geometry::HomographyDecomposition best = geometry::select_decomposition(solutions, priors);
  // The normal is observable only with enough translation (t/d → 0 makes every n fit) and a poster big
  // enough in the image to be measured well: the views where ‖t/d‖ is large vote for it (plane_normal_vote.hpp),
  // weighted by the poster's precision (its area relative to the reference's) and by (‖t/d‖ / (1 + ‖t/d‖))², the
  // parallax relative to the current distance.
  const double ratio = best.t_over_d.norm();
  if (ratio > kMinNormalRatio && precision >= kMinAreaRatio) {
    const double parallax = ratio / (1.0 + ratio);
    normal_vote_.add(solutions, precision * parallax * parallax);
    if (const std::optional<Eigen::Vector3d> voted = normal_vote_.normal()) {
      normal_ = *voted;
      normal_known_ = true;
    }
  }
  if (!normal_known_) {
    return geometry::make_isometry(best.R, best.t_over_d);
  }
  // With n known, H = R + (t/d) nᵀ has one solution, stable however small t is: H u = R u for every u ⊥ n,
  // so R is the rotation that best maps (u₁, u₂, u₁ × u₂) to (H u₁, H u₂, H u₁ × H u₂) (orthogonal
  // Procrustes), and t/d = (H − R) n.
  Eigen::Vector3d u1 = normal_.unitOrthogonal();
  Eigen::Vector3d u2 = normal_.cross(u1);
  Eigen::Matrix3d from;
  Eigen::Matrix3d to;
  from << u1, u2, u1.cross(u2);
  const Eigen::Vector3d a1 = H * u1;
  const Eigen::Vector3d a2 = H * u2;
  to << a1, a2, a1.cross(a2);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(to * from.transpose(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0.0) {
    Eigen::Matrix3d flip = Eigen::Matrix3d::Identity();
    flip(2, 2) = -1.0;
    R = svd.matrixU() * flip * svd.matrixV().transpose();
  }
  return geometry::make_isometry(R, (H - R) * normal_);
}

std::array<Eigen::Vector3d, 4> TargetMemory::corners_in(const Eigen::Isometry3d& desired_T_camera) const {
  const Eigen::Isometry3d camera_T_desired = desired_T_camera.inverse();
  std::array<Eigen::Vector3d, 4> corners;
  for (std::size_t i = 0; i < 4; ++i) {
    // The reference ray meets the plane n*ᵀX = d* at depth d*/(n*ᵀm).
    corners[i] = camera_T_desired * (plane_distance_ / normal_.dot(ref_rays_[i]) * ref_rays_[i]);
  }
  return corners;
}

TargetEstimate TargetMemory::estimate_at(TargetState state, const Eigen::Isometry3d& desired_T_current) const {
  TargetEstimate estimate;
  estimate.state = state;
  estimate.desired_T_current = desired_T_current;
  estimate.plane_distance = plane_distance_;
  estimate.plane_distance_measured = plane_distance_measured_;
  const Eigen::Isometry3d current_T_desired = desired_T_current.inverse();
  estimate.cam_corners = corners_in(desired_T_current);
  for (std::size_t i = 0; i < 4; ++i) {
    estimate.bearings[i] = estimate.cam_corners[i].normalized();
  }
  estimate.cam_centre = current_T_desired * (plane_distance_ / normal_.dot(ref_centre_ray_) * ref_centre_ray_);
  // H = R + t n*ᵀ/d* (THESIS §2) between the goal view and this one.
  estimate.cur_H_ref =
      current_T_desired.linear() + current_T_desired.translation() * normal_.transpose() / plane_distance_;
  bool in_front = true;
  vision::Quad corners;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d& p = estimate.cam_corners[i];
    in_front = in_front && p.z() > kMinDepth;
    corners[i] = (K_ * (p / p.z())).head<2>();
  }
  if (in_front) {
    estimate.corners = corners;
  }
  return estimate;
}

Eigen::Isometry3d TargetMemory::filter_goal(const Eigen::Isometry3d& current_T_desired,
                                           const Eigen::Isometry3d& odom_T_cam, double gain) {
  // The goal robot pose this view puts in the odometry frame, on the floor (the robot moves on it).
  const Eigen::Isometry3d& robot_T_cam = target_.robot_T_cam;
  const geometry::Pose2 measured = floor_pose(odom_T_cam * current_T_desired * robot_T_cam.inverse());
  if (odom_T_goal_ && filtered_plane_distance_ != plane_distance_) {
    // d* has been measured anew: the goal as this camera sees it moves along its line of sight by the ratio
    // (t = d* · t/d*), so the average is carried over instead of being dragged by the jump.
    Eigen::Isometry3d current_T_goal_cam = odom_T_cam.inverse() * geometry::to_isometry3(*odom_T_goal_) * robot_T_cam;
    current_T_goal_cam.translation() *= plane_distance_ / filtered_plane_distance_;
    *odom_T_goal_ = floor_pose(odom_T_cam * current_T_goal_cam * robot_T_cam.inverse());
  }
  filtered_plane_distance_ = plane_distance_;
  if (!odom_T_goal_) {
    odom_T_goal_ = measured;
  } else {
    geometry::Pose2& goal = *odom_T_goal_;
    goal.x += gain * (measured.x - goal.x);
    goal.y += gain * (measured.y - goal.y);
    goal.theta = geometry::wrap_angle(goal.theta + gain * geometry::angle_difference(measured.theta, goal.theta));
  }
  // desired_T_current = (odom_T_goal · robot_T_cam)⁻¹ · odom_T_cam.
  return (geometry::to_isometry3(*odom_T_goal_) * robot_T_cam).inverse() * odom_T_cam;
}

void TargetMemory::expect_at(const Eigen::Isometry3d& odom_T_goal_cam) {
  if (has_seen_) {
    return;
  }
  if (!normal_known_ && target_.poster_size) {
    if (const std::optional<Eigen::Isometry3d> desired_T_poster = pnp(target_.reference_corners)) {
      normal_ = desired_T_poster->linear().col(2);
      plane_distance_ = normal_.dot(desired_T_poster->translation());
    }
  }
  odom_T_goal_ = floor_pose(odom_T_goal_cam * target_.robot_T_cam.inverse());
  filtered_plane_distance_ = plane_distance_;
  goal_taught_ = true;
  // The reference view as the last tracked one: the goal camera itself, H = I, the reference's corners and plane.
  loss_odom_T_cam_ = odom_T_goal_cam;
  loss_desired_T_cam_ = Eigen::Isometry3d::Identity();
  loss_H_ref_ = Eigen::Matrix3d::Identity();
  loss_corners_ = target_.reference_corners;
  loss_normal_ = normal_;
  loss_distance_ = plane_distance_;
  visible_ = false;
}

TargetEstimate TargetMemory::update(const std::optional<vision::LandmarkObservation>& observation,
                                    const Eigen::Isometry3d& odom_T_cam) {
  const bool tracked = observation && observation->status != vision::LandmarkStatus::lost;
  if (tracked) {
    const Eigen::Matrix3d cur_H_ref = geometry::normalized_homography(K_, observation->cur_H_ref, K_);
    std::optional<Eigen::Isometry3d> current_T_desired;
    if (params_.model == TargetModel::known_target) {
      if (const auto cur_T_poster = pnp(observation->corners)) {
        current_T_desired = *cur_T_poster * desired_T_poster_.inverse();
      }
    } else if (const auto unit = decompose(cur_H_ref, area_ratio(observation->corners))) {
      if (area_ratio(observation->corners) >= kMinAreaRatio) {
        // The centre in units of d*: X_cur = H X_ref for the plane's points, X_ref = d* m / (n*ᵀm).
        const Eigen::Vector3d cam_centre_unit =
            geometry::normalize_homography(cur_H_ref) * ref_centre_ray_ / normal_.dot(ref_centre_ray_);
        if (const std::optional<double> measured = plane_distance_estimator_.add_view(cam_centre_unit, odom_T_cam)) {
          plane_distance_ = *measured;
          plane_distance_measured_ = true;
        }
      } else {
        plane_distance_estimator_.restart_pair();  // too small to measure
      }
      current_T_desired = geometry::make_isometry(unit->linear(), unit->translation() * plane_distance_);
    }
    if (current_T_desired) {
      const double size_weight = goal_taught_ ? std::min(1.0, area_ratio(observation->corners)) : 1.0;
      const double shift = corner_shift(observation->corners) / params_.trusted_view_shift;
      const double gain = std::max(params_.goal_filter_gain * size_weight, 1.0 / (1.0 + shift * shift));
      estimate_ = estimate_at(TargetState::visible, filter_goal(*current_T_desired, odom_T_cam, gain));
      estimate_.cur_H_ref = cur_H_ref;
      estimate_.corners = observation->corners;
      for (std::size_t i = 0; i < 4; ++i) {
        estimate_.bearings[i] = (K_inverse_ * observation->corners[i].homogeneous()).normalized();
      }
      has_seen_ = true;
      visible_ = true;
      // What is remembered at a loss is the last view in which the target was tracked (THESIS §7): the
      // camera there, its pose relative to the goal, the homography, and the plane (n_rem, d_rem) in it.
      loss_odom_T_cam_ = odom_T_cam;
      loss_desired_T_cam_ = estimate_.desired_T_current;
      loss_H_ref_ = cur_H_ref;
      loss_corners_ = observation->corners;
      loss_normal_ = current_T_desired->linear() * normal_;
      loss_distance_ = plane_distance_ + loss_normal_.dot(current_T_desired->translation());
      return estimate_;
    }
  }
  if (observation) {
    visible_ = false;  // looked at (or deliberately not), and not tracked
  }
  if (!loss_odom_T_cam_ || (!visible_ && !params_.loss_handling)) {
    estimate_ = TargetEstimate{};
    estimate_.plane_distance = plane_distance_;
    estimate_.plane_distance_measured = plane_distance_measured_;
    return estimate_;
  }
  // The camera motion since the last tracked view, from odometry: X_now = R̂ X_loss + t̂.
  const Eigen::Isometry3d now_T_loss = odom_T_cam.inverse() * *loss_odom_T_cam_;
  estimate_ = estimate_at(visible_ ? TargetState::visible : TargetState::estimated,
                          loss_desired_T_cam_ * now_T_loss.inverse());
  // H_lost = R̂_lost + t̂_lost n_remᵀ / d_rem (THESIS §7) carries the poster as last seen into this view.
  const Eigen::Matrix3d H_lost =
      now_T_loss.linear() + now_T_loss.translation() * loss_normal_.transpose() / loss_distance_;
  estimate_.cur_H_ref = H_lost * loss_H_ref_;
  if (estimate_.corners) {
    // The virtual target: the corners as last tracked, mapped through H_lost (in pixels, K H_lost K⁻¹).
    const Eigen::Matrix3d pixel_H_lost = geometry::pixel_homography(K_, H_lost, K_);
    for (std::size_t i = 0; i < 4; ++i) {
      if (const auto corner = geometry::transfer(pixel_H_lost, loss_corners_[i])) {
        (*estimate_.corners)[i] = *corner;
      }
    }
  }
  return estimate_;
}

}  // namespace vsnav::navigation
