#pragma once

// Feature matching on a synthetic image pair with a known homography: the fraction of putative matches
// that the truth confirms (the thesis's "percent of true matches", against the putative matches).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/core/mat.hpp>

#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/feature_matcher.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace vsnav::testutil {

// The poster the feature tests describe (vision::procedural_poster(640, 480, 3)), made once.
inline const cv::Mat& feature_test_poster() {
  static const cv::Mat texture = vision::procedural_poster(640, 480, 3);
  return texture;
}

// A similarity about the image centre: scale s, rotation φ [rad].
inline Eigen::Matrix3d similarity_about_centre(double s, double phi) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M.topLeftCorner<2, 2>() << s * std::cos(phi), -s * std::sin(phi), s * std::sin(phi), s * std::cos(phi);
  Eigen::Matrix3d to_centre = Eigen::Matrix3d::Identity();
  to_centre.topRightCorner<2, 1>() << -319.5, -239.5;
  return to_centre.inverse() * M * to_centre;
}

// The fraction of ratio-test matches that the true homography maps within 3 px: the thesis's "percent of
// true matches" measured against the putative matches.
inline double correct_match_fraction(vision::FeatureExtractor& extractor, const cv::Mat& ref, const cv::Mat& cur,
                              const Eigen::Matrix3d& cur_H_ref, int* correct_count) {
  const vision::Features a = extractor.extract(ref);
  const vision::Features b = extractor.extract(cur);
  vision::FeatureMatcher matcher(a);
  const auto matches = matcher.match(b);
  int correct = 0;
  for (const cv::DMatch& m : matches) {
    const cv::Point2f& r = a.keypoints[static_cast<std::size_t>(m.trainIdx)].pt;
    const cv::Point2f& c = b.keypoints[static_cast<std::size_t>(m.queryIdx)].pt;
    const Eigen::Vector2d mapped = (cur_H_ref * Eigen::Vector3d(r.x, r.y, 1.0)).hnormalized();
    correct += (mapped - Eigen::Vector2d(c.x, c.y)).norm() < 3.0 ? 1 : 0;
  }
  *correct_count = correct;
  return matches.empty() ? 0.0 : static_cast<double>(correct) / static_cast<double>(matches.size());
}

}  // namespace vsnav::testutil
