#pragma once

// The poster of the landmark tests: a 300 × 380 px procedural texture, seen fronto-parallel and centred in
// the 640 × 480 reference image, and views of it through a change of viewpoint about the image centre.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core/mat.hpp>

#include "vsnav/vision/synthetic_views.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::testutil {

struct LandmarkScene {
  cv::Mat poster = vision::procedural_poster(300, 380, 7);
  Eigen::Matrix3d ref_H_poster = (Eigen::Matrix3d() << 1, 0, 170, 0, 1, 50, 0, 0, 1).finished();
  cv::Mat reference = vision::render_view(poster, ref_H_poster, 640, 480, 0.0, 1);
  vision::Quad ref_corners = vision::poster_corners_in_view(poster, ref_H_poster);

  // Scale s, rotation φ [rad], projective terms (p, q) [1/px] about the image centre, then a shift [px].
  static Eigen::Matrix3d view_change(double s, double phi, double p, double q, double dx, double dy) {
    Eigen::Matrix3d M;
    M << s * std::cos(phi), -s * std::sin(phi), 0.0, s * std::sin(phi), s * std::cos(phi), 0.0, p, q, 1.0;
    Eigen::Matrix3d to_centre = Eigen::Matrix3d::Identity();
    to_centre.topRightCorner<2, 1>() << -320.0, -240.0;
    Eigen::Matrix3d back = Eigen::Matrix3d::Identity();
    back.topRightCorner<2, 1>() << 320.0 + dx, 240.0 + dy;
    return back * M * to_centre;
  }

  cv::Mat view(const Eigen::Matrix3d& cur_H_ref, double noise = 1.0, std::uint64_t seed = 2) const {
    return vision::render_view(poster, cur_H_ref * ref_H_poster, 640, 480, noise, seed);
  }

  // Largest distance [px] between the reference corners mapped by two homographies.
  double corner_error(const Eigen::Matrix3d& estimated, const Eigen::Matrix3d& truth) const {
    double worst = 0.0;
    for (const Eigen::Vector2d& c : ref_corners) {
      worst = std::max(worst, ((estimated * c.homogeneous()).hnormalized() - (truth * c.homogeneous()).hnormalized()).norm());
    }
    return worst;
  }
};

}  // namespace vsnav::testutil
