#include "vsnav/vision/landmark_detector.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {
namespace {

cv::Mat poster_mask(cv::Size size, const Quad& corners, double scale) {
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  std::vector<cv::Point> polygon;
  for (const Eigen::Vector2d& c : corners) {
    // Pixel centres scale as x_s = (x + ½) s − ½.
    polygon.emplace_back(static_cast<int>(std::lround((c.x() + 0.5) * scale - 0.5)),
                         static_cast<int>(std::lround((c.y() + 0.5) * scale - 0.5)));
  }
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  return mask;
}

}  // namespace

void DetectorParams::validate() const {
  detector_parameters().validate(*this, "detector");
}

LandmarkDetector::LandmarkDetector(const cv::Mat& reference, const Quad& ref_corners, const DetectorParams& params,
                                   const std::optional<PlanarCamera>& camera)
    : params_(params), ref_corners_(ref_corners), camera_(camera) {
  params_.validate();
  if (reference.empty() || reference.type() != CV_8UC1) {
    throw InputError("the reference image must be a non-empty 8-bit grey image");
  }
  for (const Eigen::Vector2d& c : ref_corners_) {
    if (!c.allFinite() || c.x() < 0.0 || c.y() < 0.0 || c.x() > reference.cols - 1 || c.y() > reference.rows - 1) {
      throw InputError("the poster's reference corners must lie inside the reference image");
    }
  }
  if (params_.ransac.model != HomographyModel::full && !camera_) {
    throw InputError("the '" + std::string(to_string(params_.ransac.model)) +
                     "' RANSAC model needs the camera intrinsics and tilt");
  }
  extractor_ = make_feature_extractor(params_.features, params_.feature_params);
  // The reference model keeps fewer features per scale than a frame has: there are several scales, and
  // matching time grows with the model's size.
  const auto reference_extractor =
      make_feature_extractor(params_.features, FeatureParams{.max_features = params_.reference_features_per_scale});
  Features model;
  model.type = extractor_->descriptor_type();
  std::vector<cv::Mat> rows;
  for (const double scale : params_.reference_scales) {
    cv::Mat image = reference;
    if (scale < 1.0) {
      cv::resize(reference, image, cv::Size(), scale, scale, cv::INTER_AREA);
    }
    if (image.cols < 16 || image.rows < 16) {
      continue;
    }
    Features at_scale = reference_extractor->extract(image, poster_mask(image.size(), ref_corners_, scale));
    for (cv::KeyPoint k : at_scale.keypoints) {
      k.pt = cv::Point2f(static_cast<float>((k.pt.x + 0.5) / scale - 0.5), static_cast<float>((k.pt.y + 0.5) / scale - 0.5));
      k.size = static_cast<float>(k.size / scale);
      model.keypoints.push_back(k);
    }
    if (!at_scale.descriptors.empty()) {
      rows.push_back(at_scale.descriptors);
    }
    model.laplacian_sign.insert(model.laplacian_sign.end(), at_scale.laplacian_sign.begin(), at_scale.laplacian_sign.end());
  }
  if (rows.empty()) {
    throw InputError("the poster region of the reference image has no " + params_.features +
                     " features (is it textured, and large enough?)");
  }
  cv::vconcat(rows, model.descriptors);
  matcher_ = std::make_unique<FeatureMatcher>(model, params_.matching);
  if (params_.refine_with_esm) {
    for (int levels = 1; levels <= params_.esm.pyramid_levels; ++levels) {
      EsmParams esm = params_.esm;
      esm.pyramid_levels = levels;
      esm_by_levels_.emplace_back(reference, ref_corners_, esm);
    }
    if (params_.far_search.enabled) {
      far_search_.emplace(reference, ref_corners_, params_.far_search);
    }
  }
}

EsmTracker& LandmarkDetector::refinement_for(const Eigen::Matrix3d& cur_H_ref) {
  const int levels = pyramid_levels_for_poster(cur_H_ref, ref_corners_, params_.esm_min_level_size_px,
                                               static_cast<int>(esm_by_levels_.size()));
  return esm_by_levels_[static_cast<std::size_t>(levels - 1)];
}

std::optional<EsmResult> LandmarkDetector::refine(const cv::Mat& frame, const Eigen::Matrix3d& cur_H_ref_guess) {
  const EsmResult refined = refinement_for(cur_H_ref_guess).track(frame, cur_H_ref_guess);
  if (refined.status != TrackStatus::tracked || !is_plausible_poster_image(refined.cur_H_ref, ref_corners_)) {
    return std::nullopt;
  }
  return refined;
}

bool LandmarkDetector::detect_by_features(const cv::Mat& frame, LandmarkDetection& detection) {
  const Features features = extractor_->extract(frame);
  detection.keypoints = static_cast<int>(features.keypoints.size());
  const std::vector<cv::DMatch> matches = matcher_->match(features);
  detection.matches = static_cast<int>(matches.size());
  if (detection.matches < params_.min_inliers) {
    return false;
  }
  std::vector<PointMatch> points;
  points.reserve(matches.size());
  const auto& ref_keypoints = matcher_->reference().keypoints;
  for (const cv::DMatch& m : matches) {
    const cv::Point2f& r = ref_keypoints[static_cast<std::size_t>(m.trainIdx)].pt;
    const cv::Point2f& c = features.keypoints[static_cast<std::size_t>(m.queryIdx)].pt;
    points.push_back({Eigen::Vector2d(r.x, r.y), Eigen::Vector2d(c.x, c.y)});
  }
  // A fresh engine per frame: the answer for a frame must not depend on the frames detected before it.
  std::mt19937_64 rng(params_.seed);
  const auto estimate = estimate_homography(points, params_.ransac, camera_, rng);
  if (!estimate || static_cast<int>(estimate->inliers.size()) < params_.min_inliers ||
      !is_plausible_poster_image(estimate->cur_H_ref, ref_corners_)) {
    return false;
  }
  detection.inliers = static_cast<int>(estimate->inliers.size());
  detection.iterations = estimate->iterations;
  detection.rms_px = estimate->rms_px;
  detection.cur_H_ref = estimate->cur_H_ref;
  if (esm_by_levels_.empty()) {
    return true;
  }
  const auto refined = refine(frame, estimate->cur_H_ref);
  if (!refined) {
    return false;
  }
  detection.cur_H_ref = refined->cur_H_ref;
  detection.refined = true;
  detection.zncc = refined->zncc;
  return true;
}

std::optional<LandmarkDetection> LandmarkDetector::detect(const cv::Mat& frame) {
  if (frame.empty() || frame.type() != CV_8UC1) {
    throw InputError("the frame must be a non-empty 8-bit grey image");
  }
  LandmarkDetection detection;
  bool found = detect_by_features(frame, detection);
  if (!found && far_search_) {
    for (const FarCandidate& candidate : far_search_->candidates(frame)) {
      const auto refined = refine(frame, candidate.cur_H_ref);
      if (refined && refined->zncc >= params_.far_search.min_zncc) {
        detection.cur_H_ref = refined->cur_H_ref;
        detection.refined = true;
        detection.zncc = refined->zncc;
        detection.far_search = true;
        found = true;
        break;
      }
    }
  }
  if (!found) {
    return std::nullopt;
  }
  detection.corners = *map_quad(detection.cur_H_ref, ref_corners_);
  return detection;
}

}  // namespace vsnav::vision
