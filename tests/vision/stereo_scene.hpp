#pragma once

// Synthetic correspondences for the stereo odometry tests and benchmarks: points seen by a rectified pair
// before and after a known motion of the left camera, with pixel noise and wrong temporal matches planted.

#include <Eigen/Geometry>
#include <numbers>
#include <vector>

#include "support/random.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/vision/stereo_motion.hpp"
#include "vsnav/vision/stereo_rig.hpp"

namespace vsnav::testutil {

/// The simulator's default stereo camera: 640 × 480, 60° horizontal field of view, 0.12 m baseline.
inline vision::StereoRig simulator_stereo_rig() {
  return {geometry::PinholeCamera::from_horizontal_fov(640, 480, std::numbers::pi / 3.0), 0.12};
}

/// A motion of the left camera (pose of the current frame in the previous one): a rotation about a random
/// axis by up to `max_angle` [rad] and a translation in a random direction of length in [min_t, max_t] [m].
inline Eigen::Isometry3d random_camera_motion(Rng& rng, double max_angle, double min_t, double max_t) {
  return geometry::make_isometry(random_rotation(rng, max_angle), uniform(rng, min_t, max_t) * random_unit_vector(rng));
}

struct PlantedStereoScene {
  std::vector<vision::StereoCorrespondence> correspondences;
  std::vector<bool> outlier;  //!< per correspondence: its current pixels belong to another point
};

/// `n` correspondences of points at depths [near, far] [m] in the previous pair, visible in all four images,
/// every pixel coordinate perturbed by Gaussian noise `sigma` [px]. A fraction `outlier_ratio` are wrong
/// temporal matches: their current pixels are those of a random other point (a consistent stereo match of the
/// wrong point, so that only the motion can reject them).
inline PlantedStereoScene planted_stereo_scene(const vision::StereoRig& rig, const Eigen::Isometry3d& prev_T_cur,
                                               int n, double outlier_ratio, double sigma, Rng& rng,
                                               double near = 1.0, double far = 8.0) {
  const geometry::PinholeCamera& camera = rig.left();
  const Eigen::Isometry3d cur_T_prev = prev_T_cur.inverse();
  std::normal_distribution<double> noise(0.0, sigma);
  const auto noisy = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(p.x() + noise(rng), p.y() + noise(rng)); };
  const auto random_visible_point = [&]() {
    while (true) {
      const Eigen::Vector2d pixel(uniform(rng, 0.0, camera.width() - 1.0), uniform(rng, 0.0, camera.height() - 1.0));
      const Eigen::Vector3d prev_point = uniform(rng, near, far) * camera.unproject(pixel);
      const Eigen::Vector3d cur_point = cur_T_prev * prev_point;
      const auto prev_right = rig.project_right(prev_point);
      const auto cur_left = rig.project_left(cur_point);
      const auto cur_right = rig.project_right(cur_point);
      if (prev_right && cur_left && cur_right && camera.in_image(*prev_right) && camera.in_image(*cur_left) &&
          camera.in_image(*cur_right)) {
        return vision::StereoCorrespondence{pixel, *prev_right, *cur_left, *cur_right};
      }
    }
  };
  PlantedStereoScene scene;
  for (int i = 0; i < n; ++i) {
    vision::StereoCorrespondence c = random_visible_point();
    const bool outlier = uniform(rng, 0.0, 1.0) < outlier_ratio;
    if (outlier) {
      const vision::StereoCorrespondence other = random_visible_point();
      c.cur_left = other.cur_left;
      c.cur_right = other.cur_right;
    }
    scene.correspondences.push_back(
        {noisy(c.prev_left), noisy(c.prev_right), noisy(c.cur_left), noisy(c.cur_right)});
    scene.outlier.push_back(outlier);
  }
  return scene;
}

/// [rad] angle of the rotation between two poses' orientations.
inline double rotation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.rotation().transpose() * b.rotation()).angle();
}

}  // namespace vsnav::testutil
