#include "vsnav/vision/image_pair_homography.hpp"

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

ImagePairHomography estimate_image_pair_homography(const cv::Mat& ref, const cv::Mat& cur, const ImagePairParams& params,
                                                   const std::optional<PlanarCamera>& camera) {
  params.ransac.validate();
  params.matching.validate();
  params.esm.validate();
  if (params.min_inliers < 4) {
    throw ConfigError("homography.min_inliers", "must be ≥ 4 (got " + std::to_string(params.min_inliers) + ")");
  }
  if (params.ransac.model != HomographyModel::full && !camera) {
    throw InputError("the '" + std::string(to_string(params.ransac.model)) + "' model needs the camera intrinsics");
  }
  auto extractor = make_feature_extractor(params.features, params.feature_params);
  ImagePairHomography result;
  auto start = std::chrono::steady_clock::now();
  const Features ref_features = extractor->extract(ref);
  const Features cur_features = extractor->extract(cur);
  result.features_ms = milliseconds_since(start);
  result.ref_keypoints = static_cast<int>(ref_features.keypoints.size());
  result.cur_keypoints = static_cast<int>(cur_features.keypoints.size());
  if (ref_features.keypoints.empty() || cur_features.keypoints.empty()) {
    return result;
  }
  start = std::chrono::steady_clock::now();
  FeatureMatcher matcher(ref_features, params.matching);
  const std::vector<cv::DMatch> matches = matcher.match(cur_features);
  result.matching_ms = milliseconds_since(start);
  result.matches = static_cast<int>(matches.size());
  std::vector<PointMatch> points;
  points.reserve(matches.size());
  for (const cv::DMatch& m : matches) {
    const cv::Point2f& r = ref_features.keypoints[static_cast<std::size_t>(m.trainIdx)].pt;
    const cv::Point2f& c = cur_features.keypoints[static_cast<std::size_t>(m.queryIdx)].pt;
    points.push_back({Eigen::Vector2d(r.x, r.y), Eigen::Vector2d(c.x, c.y)});
  }
  start = std::chrono::steady_clock::now();
  std::mt19937_64 rng(params.seed);
  result.estimate = estimate_homography(points, params.ransac, camera, rng);
  result.ransac_ms = milliseconds_since(start);
  if (result.estimate && static_cast<int>(result.estimate->inliers.size()) < params.min_inliers) {
    result.estimate.reset();  // a handful of chance agreements, not a plane seen in both images
  }
  if (!result.estimate || !params.refine_with_esm) {
    return result;
  }
  start = std::chrono::steady_clock::now();
  // The template is the bounding box of the inliers in the reference image (2 px in from its border,
  // where the pyramid is defined): the part of the image known to lie on the plane. Parts that CUR does
  // not see are masked by the tracker itself.
  double x_min = ref.cols - 3.0;
  double y_min = ref.rows - 3.0;
  double x_max = 2.0;
  double y_max = 2.0;
  for (const int i : result.estimate->inliers) {
    const Eigen::Vector2d& p = points[static_cast<std::size_t>(i)].ref;
    x_min = std::min(x_min, p.x());
    y_min = std::min(y_min, p.y());
    x_max = std::max(x_max, p.x());
    y_max = std::max(y_max, p.y());
  }
  x_min = std::max(x_min, 2.0);
  y_min = std::max(y_min, 2.0);
  x_max = std::min(x_max, ref.cols - 3.0);
  y_max = std::min(y_max, ref.rows - 3.0);
  if (x_max - x_min < 16.0 || y_max - y_min < 16.0) {
    return result;  // inliers too close together for a template: keep the RANSAC homography
  }
  EsmTracker esm(ref,
                 Quad{Eigen::Vector2d(x_min, y_min), Eigen::Vector2d(x_max, y_min), Eigen::Vector2d(x_max, y_max),
                      Eigen::Vector2d(x_min, y_max)},
                 params.esm);
  const EsmResult refined = esm.track(cur, result.estimate->cur_H_ref);
  result.esm_ms = milliseconds_since(start);
  result.esm_zncc = refined.zncc;
  if (refined.status == TrackStatus::tracked) {
    result.estimate->cur_H_ref = refined.cur_H_ref;
    result.esm_refined = true;
  }
  return result;
}

}  // namespace vsnav::vision
