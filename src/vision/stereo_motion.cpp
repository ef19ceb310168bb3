#include "vsnav/vision/stereo_motion.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "vsnav/error.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/vision/robust_homography.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Below this |(P₁ − P₀) × (P₂ − P₀)| [m²] three points are too close to a line to fix a rotation about it.
constexpr double kMinSampleArea = 1e-4;
// A Gauss–Newton step smaller than this (rotation [rad] and translation [m] together) has converged.
constexpr double kConvergedStep = 1e-10;
// Normal equations whose reciprocal condition number is below this leave a direction of motion unobserved.
constexpr double kMinReciprocalCondition = 1e-12;
// The final inlier bound: this many times the inliers' RMS error, but not below this fraction of the configured one.
constexpr double kNoiseMultiple = 4.0;
constexpr double kTightestThreshold = 0.3;
// Iterations that polish a sample's closed-form hypothesis on its own 12 residuals.
constexpr int kSampleIterations = 2;

// The motion x ↦ R x + t that takes previous-pair points to the current left optical frame, `cur_T_prev`.
struct Motion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

// The four reprojection residuals (predicted − measured: u_l, v_l, u_r, v_r) of one correspondence and their
// Jacobian with respect to the left perturbation δq = (δr, δt), Q ↦ Exp(δr) Q + δt with Q = R P + t.
// False when the point is not in front of the current camera.
bool residuals(const StereoRig& rig, const Motion& motion, const Eigen::Vector3d& prev_point,
               const StereoCorrespondence& c, Eigen::Vector4d& e, Eigen::Matrix<double, 4, 6>* jacobian) {
  const geometry::CameraIntrinsics& k = rig.left().intrinsics();
  const double b = rig.baseline();
  const Eigen::Vector3d q = motion.rotation * prev_point + motion.translation;
  if (!(q.z() > 0.0)) {
    return false;
  }
  const double inv_z = 1.0 / q.z();
  // eq. B.37–B.38: the left camera at the origin, the right one at (b, 0, 0).
  const double ul = k.fu * q.x() * inv_z + k.uc;
  const double vl = k.fv * q.y() * inv_z + k.vc;
  const double ur = k.fu * (q.x() - b) * inv_z + k.uc;
  e << ul - c.cur_left.x(), vl - c.cur_left.y(), ur - c.cur_right.x(), vl - c.cur_right.y();
  if (jacobian != nullptr) {
    Eigen::Matrix<double, 4, 3> d_pixel_d_q;
    d_pixel_d_q << k.fu * inv_z, 0.0, -k.fu * q.x() * inv_z * inv_z,  //
        0.0, k.fv * inv_z, -k.fv * q.y() * inv_z * inv_z,             //
        k.fu * inv_z, 0.0, -k.fu * (q.x() - b) * inv_z * inv_z,       //
        0.0, k.fv * inv_z, -k.fv * q.y() * inv_z * inv_z;
    // dQ/dδr = −[Q]×, dQ/dδt = I.
    jacobian->leftCols<3>() = -d_pixel_d_q * geometry::skew(q);
    jacobian->rightCols<3>() = d_pixel_d_q;
  }
  return true;
}

// Gauss–Newton on the stereo reprojection error of the listed correspondences (eq. B.39): solves
// JᵀJ δq = −Jᵀe and applies δq, `iterations` times or until the step vanishes. False when the normal equations
// are singular (the points do not fix the motion) or a point falls behind the camera.
bool gauss_newton(const StereoRig& rig, std::span<const StereoCorrespondence> correspondences,
                  const std::vector<Eigen::Vector3d>& prev_points, std::span<const int> indices, int iterations,
                  Motion& motion) {
  for (int iteration = 0; iteration < iterations; ++iteration) {
    Matrix6d normal = Matrix6d::Zero();
    Vector6d gradient = Vector6d::Zero();
    Eigen::Vector4d e;
    Eigen::Matrix<double, 4, 6> jacobian;
    for (const int i : indices) {
      if (!residuals(rig, motion, prev_points[i], correspondences[i], e, &jacobian)) {
        return false;
      }
      normal.noalias() += jacobian.transpose() * jacobian;
      gradient.noalias() += jacobian.transpose() * e;
    }
    const Eigen::LDLT<Matrix6d> solver(normal);
    if (solver.info() != Eigen::Success || !(solver.rcond() > kMinReciprocalCondition)) {
      return false;
    }
    const Vector6d step = solver.solve(-gradient);
    if (!step.allFinite()) {
      return false;
    }
    const Eigen::Matrix3d increment = geometry::rotation_from_theta_u(step.head<3>());
    motion.rotation = increment * motion.rotation;
    motion.translation = increment * motion.translation + step.tail<3>();
    if (step.squaredNorm() < kConvergedStep * kConvergedStep) {
      break;
    }
  }
  return true;
}

// Closed-form absolute orientation of three point pairs (Umeyama, no scale): cur ≈ R prev + t.
std::optional<Motion> three_point_hypothesis(const std::vector<Eigen::Vector3d>& prev_points,
                                             const std::vector<Eigen::Vector3d>& cur_points,
                                             const std::array<int, 3>& sample) {
  Eigen::Matrix3d source;
  Eigen::Matrix3d target;
  for (int column = 0; column < 3; ++column) {
    source.col(column) = prev_points[sample[column]];
    target.col(column) = cur_points[sample[column]];
  }
  const double area = (source.col(1) - source.col(0)).cross(source.col(2) - source.col(0)).norm();
  if (!(area > kMinSampleArea)) {
    return std::nullopt;
  }
  const Eigen::Matrix4d cur_T_prev = Eigen::umeyama(source, target, false);
  return Motion{cur_T_prev.topLeftCorner<3, 3>(), cur_T_prev.topRightCorner<3, 1>()};
}

// The correspondences among `usable` whose reprojection error is below the threshold in both current images.
void collect_inliers(const StereoRig& rig, const Motion& motion, std::span<const StereoCorrespondence> correspondences,
                     const std::vector<Eigen::Vector3d>& prev_points, const std::vector<int>& usable,
                     double threshold_sq, std::vector<int>& inliers) {
  inliers.clear();
  Eigen::Vector4d e;
  for (const int i : usable) {
    if (residuals(rig, motion, prev_points[i], correspondences[i], e, nullptr) &&
        e.head<2>().squaredNorm() < threshold_sq && e.tail<2>().squaredNorm() < threshold_sq) {
      inliers.push_back(i);
    }
  }
}

double rms_reprojection_error(const StereoRig& rig, const Motion& motion,
                              std::span<const StereoCorrespondence> correspondences,
                              const std::vector<Eigen::Vector3d>& prev_points, const std::vector<int>& inliers) {
  double sum_sq = 0.0;
  Eigen::Vector4d e;
  for (const int i : inliers) {
    residuals(rig, motion, prev_points[i], correspondences[i], e, nullptr);
    sum_sq += e.squaredNorm();
  }
  // Two image points per inlier: the RMS of the left and right point errors.
  return std::sqrt(sum_sq / (2.0 * static_cast<double>(inliers.size())));
}

}  // namespace

void StereoRansacParams::validate() const {
  stereo_ransac_parameters().validate(*this, "stereo_odometry.ransac");
}

std::optional<StereoMotion> estimate_stereo_motion(std::span<const StereoCorrespondence> correspondences,
                                                   const StereoRig& rig, const StereoRansacParams& params,
                                                   std::mt19937_64& rng, StereoMotionScratch& scratch) {
  params.validate();
  const int n = static_cast<int>(correspondences.size());
  scratch.prev_points.resize(correspondences.size());
  scratch.cur_points.resize(correspondences.size());
  scratch.usable.clear();
  // Capacity for the largest possible sets, so that swapping the two inlier buffers never leaves one short.
  scratch.usable.reserve(correspondences.size());
  scratch.inliers.reserve(correspondences.size());
  scratch.best_inliers.reserve(correspondences.size());
  for (int i = 0; i < n; ++i) {
    const StereoCorrespondence& c = correspondences[i];
    const std::optional<Eigen::Vector3d> prev = rig.triangulate(c.prev_left, c.prev_right);
    const std::optional<Eigen::Vector3d> cur = rig.triangulate(c.cur_left, c.cur_right);
    if (prev && cur) {
      scratch.prev_points[i] = *prev;
      scratch.cur_points[i] = *cur;
      scratch.usable.push_back(i);
    }
  }
  const int usable = static_cast<int>(scratch.usable.size());
  if (usable < params.min_inliers) {
    return std::nullopt;
  }

  const double threshold_sq = params.inlier_threshold_px * params.inlier_threshold_px;
  std::uniform_int_distribution<int> pick(0, usable - 1);
  std::optional<Motion> best;
  scratch.best_inliers.clear();
  int needed = params.max_iterations;
  for (int iteration = 0; iteration < needed; ++iteration) {
    std::array<int, 3> sample{};
    sample[0] = scratch.usable[pick(rng)];
    do {
      sample[1] = scratch.usable[pick(rng)];
    } while (sample[1] == sample[0]);
    do {
      sample[2] = scratch.usable[pick(rng)];
    } while (sample[2] == sample[0] || sample[2] == sample[1]);
    std::optional<Motion> hypothesis = three_point_hypothesis(scratch.prev_points, scratch.cur_points, sample);
    if (!hypothesis ||
        !gauss_newton(rig, correspondences, scratch.prev_points, sample, kSampleIterations, *hypothesis)) {
      continue;
    }
    collect_inliers(rig, *hypothesis, correspondences, scratch.prev_points, scratch.usable, threshold_sq,
                    scratch.inliers);
    if (scratch.inliers.size() > scratch.best_inliers.size()) {
      best = hypothesis;
      std::swap(scratch.inliers, scratch.best_inliers);
      const double inlier_ratio = static_cast<double>(scratch.best_inliers.size()) / usable;
      needed = ransac_iterations_needed(inlier_ratio, 3, params.confidence, params.max_iterations);
    }
  }
  if (!best || static_cast<int>(scratch.best_inliers.size()) < params.min_inliers) {
    return std::nullopt;
  }

  // Refine on all inliers, take the inliers of the refined motion and refine again on them: the sample's
  // motion is only as good as its three points, so it misses inliers that the refined one explains. From the
  // second round the bound follows the noise the inliers show (kNoiseMultiple × their RMS, at least
  // kTightestThreshold of the configured one): matches 1–2 px off pass a bound set for the worst images, and in
  // sharp images they are what pulls a least-squares motion along its weakest direction.
  Motion motion = *best;
  double round_threshold_sq = threshold_sq;
  for (int round = 0; round < 3; ++round) {
    if (!gauss_newton(rig, correspondences, scratch.prev_points, scratch.best_inliers, params.gauss_newton_iterations,
                      motion)) {
      return std::nullopt;
    }
    if (round == 2) {
      break;
    }
    if (round == 1) {
      const double noise_bound =
          kNoiseMultiple * rms_reprojection_error(rig, motion, correspondences, scratch.prev_points, scratch.best_inliers);
      round_threshold_sq = std::clamp(noise_bound * noise_bound, kTightestThreshold * kTightestThreshold * threshold_sq,
                                      threshold_sq);
    }
    collect_inliers(rig, motion, correspondences, scratch.prev_points, scratch.usable, round_threshold_sq,
                    scratch.best_inliers);
    if (static_cast<int>(scratch.best_inliers.size()) < params.min_inliers) {
      return std::nullopt;
    }
  }

  StereoMotion result;
  result.prev_T_cur = geometry::make_isometry(motion.rotation, motion.translation).inverse();
  result.inliers = static_cast<int>(scratch.best_inliers.size());
  result.rms_px = rms_reprojection_error(rig, motion, correspondences, scratch.prev_points, scratch.best_inliers);
  return result;
}

}  // namespace vsnav::vision
