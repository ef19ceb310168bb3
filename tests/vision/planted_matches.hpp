#pragma once

// Putative matches with a planted homography: inliers are reference points inside a poster region mapped
// by the true homography (plus Gaussian pixel noise), outliers are uniform over the current image.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "support/random.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/homography.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/vision/point_match.hpp"

namespace vsnav::testutil {

inline constexpr int kImageWidth = 640;
inline constexpr int kImageHeight = 480;

inline Eigen::Matrix3d test_camera_K() {
  Eigen::Matrix3d K;
  K << 500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0;
  return K;
}

// The poster's corners in the reference image (the robot at its goal sees it large and centred).
inline std::array<Eigen::Vector2d, 4> reference_poster_corners() {
  return {Eigen::Vector2d(170.0, 40.0), Eigen::Vector2d(470.0, 40.0), Eigen::Vector2d(470.0, 440.0),
          Eigen::Vector2d(170.0, 440.0)};
}

// The pixel homography of a camera pitched down by `tilt` [rad] that moves on the floor: the planar
// homography of THESIS §2.1 in the level frame, seen through the tilted camera.
inline Eigen::Matrix3d tilted_pixel_homography(const Eigen::Matrix3d& level_H, double tilt) {
  const Eigen::Matrix3d level_R_cam = geometry::rotation_x(-tilt);
  const Eigen::Matrix3d K = test_camera_K();
  return K * level_R_cam.transpose() * level_H * level_R_cam * K.inverse();
}

// A random floor motion away from the goal that keeps the poster in view: rotation up to ±15°, the
// camera up to 0.3 d sideways and 0.3–2 d further back, the wall at up to ±20° from fronto-parallel.
inline Eigen::Matrix3d random_planar_level_homography(Rng& rng) {
  geometry::PlanarHomographyMotion motion;
  motion.theta = uniform(rng, -geometry::deg_to_rad(15.0), geometry::deg_to_rad(15.0));
  motion.tx_over_d = uniform(rng, -0.3, 0.3);
  motion.tz_over_d = uniform(rng, 0.3, 2.0);
  const double wall = uniform(rng, -geometry::deg_to_rad(20.0), geometry::deg_to_rad(20.0));
  motion.nx = std::sin(wall);
  motion.nz = std::cos(wall);
  return geometry::planar_homography(motion);
}

struct PlantedMatches {
  std::vector<vision::PointMatch> matches;
  std::vector<bool> is_inlier;
};

// `count` matches of which a fraction `outlier_ratio` are outliers, shuffled. Inliers whose image leaves
// the current image are drawn again.
inline PlantedMatches planted_matches(const Eigen::Matrix3d& cur_H_ref, int count, double outlier_ratio,
                                      double noise_px, Rng& rng) {
  const auto corners = reference_poster_corners();
  const int outliers = static_cast<int>(std::lround(outlier_ratio * count));
  std::normal_distribution<double> noise(0.0, noise_px);
  PlantedMatches planted;
  while (static_cast<int>(planted.matches.size()) < count - outliers) {
    const Eigen::Vector2d ref(uniform(rng, corners[0].x(), corners[1].x()), uniform(rng, corners[0].y(), corners[2].y()));
    const auto cur = geometry::transfer(cur_H_ref, ref);
    if (!cur || cur->x() < 0.0 || cur->y() < 0.0 || cur->x() > kImageWidth - 1 || cur->y() > kImageHeight - 1) {
      continue;
    }
    planted.matches.push_back({ref, *cur + Eigen::Vector2d(noise(rng), noise(rng))});
    planted.is_inlier.push_back(true);
  }
  for (int i = 0; i < outliers; ++i) {
    const Eigen::Vector2d ref(uniform(rng, corners[0].x(), corners[1].x()), uniform(rng, corners[0].y(), corners[2].y()));
    const Eigen::Vector2d cur(uniform(rng, 0.0, kImageWidth - 1.0), uniform(rng, 0.0, kImageHeight - 1.0));
    planted.matches.push_back({ref, cur});
    planted.is_inlier.push_back(false);
  }
  std::vector<std::size_t> order(planted.matches.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    order[i] = i;
  }
  std::shuffle(order.begin(), order.end(), rng);
  PlantedMatches shuffled;
  for (const std::size_t i : order) {
    shuffled.matches.push_back(planted.matches[i]);
    shuffled.is_inlier.push_back(planted.is_inlier[i]);
  }
  return shuffled;
}

// Mean distance [px] between the poster's corners mapped by two homographies.
inline double mean_corner_error_px(const Eigen::Matrix3d& estimated, const Eigen::Matrix3d& truth) {
  double sum = 0.0;
  for (const Eigen::Vector2d& corner : reference_poster_corners()) {
    const auto a = geometry::transfer(estimated, corner);
    const auto b = geometry::transfer(truth, corner);
    if (!a || !b) {
      return 1e9;
    }
    sum += (*a - *b).norm();
  }
  return sum / 4.0;
}

}  // namespace vsnav::testutil
