#include "vsnav/vision/stereo_odometry.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "vsnav/error.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {

void StereoOdometryParams::validate() const {
  stereo_odometry_parameters().validate(*this, "stereo_odometry");
}

StereoOdometry::StereoOdometry(const StereoRig& rig, const StereoOdometryParams& params)
    : rig_(rig),
      params_((params.validate(), params)),
      extractor_(make_feature_extractor(params_.features, FeatureParams{.max_features = params_.max_features})),
      matcher_(params_.matching),
      rng_(params_.seed) {}

void StereoOdometry::reset() {
  has_keyframe_ = false;
  keyframe_T_previous_.setIdentity();
  rng_.seed(params_.seed);
  stats_ = {};
}

std::optional<StereoMotion> StereoOdometry::update(const cv::Mat& left, const cv::Mat& right) {
  const geometry::PinholeCamera& camera = rig_.left();
  for (const cv::Mat* image : {&left, &right}) {
    if (image->empty() || image->type() != CV_8UC1 || image->cols != camera.width() ||
        image->rows != camera.height()) {
      throw InputError("StereoOdometry::update: both images must be 8-bit grey of the rig's size " +
                       std::to_string(camera.width()) + "×" + std::to_string(camera.height()) + " px (got " +
                       std::to_string(image->cols) + "×" + std::to_string(image->rows) + ", type " +
                       std::to_string(image->type()) + ")");
    }
  }
  left.copyTo(current_.left_image);
  right.copyTo(current_.right_image);
  current_.left = extractor_->extract(left);
  current_.right = extractor_->extract(right);
  matcher_.match_along_rows(current_.left, current_.right, StereoSide::left, current_.left_to_right);
  matcher_.match_along_rows(current_.right, current_.left, StereoSide::right, current_.right_to_left);

  stats_ = {};
  stats_.left_features = static_cast<int>(current_.left.keypoints.size());
  stats_.right_features = static_cast<int>(current_.right.keypoints.size());
  stats_.stereo_matches = static_cast<int>(
      std::count_if(current_.left_to_right.begin(), current_.left_to_right.end(), [](int j) { return j >= 0; }));

  std::optional<StereoMotion> keyframe_motion;
  if (has_keyframe_) {
    matcher_.match_within_flow(keyframe_.left, current_.left, key_left_to_cur_left_);
    matcher_.match_within_flow(current_.right, keyframe_.right, cur_right_to_key_right_);
    const CircleLegs legs{key_left_to_cur_left_, current_.left_to_right, cur_right_to_key_right_,
                          keyframe_.right_to_left};
    close_circles(keyframe_.left, keyframe_.right, current_.left, current_.right, legs, correspondences_);
    stats_.circles = static_cast<int>(correspondences_.size());
    if (params_.subpixel_refinement) {
      refine_circles();
    }
    stats_.refined = static_cast<int>(correspondences_.size());
    keyframe_motion = estimate_stereo_motion(correspondences_, rig_, params_.ransac, rng_, scratch_);
    stats_.inliers = keyframe_motion ? keyframe_motion->inliers : 0;
  }
  if (!keyframe_motion) {
    std::swap(keyframe_, current_);
    has_keyframe_ = true;
    keyframe_T_previous_.setIdentity();
    stats_.new_keyframe = true;
    return std::nullopt;
  }
  const Eigen::Isometry3d keyframe_T_current = keyframe_motion->prev_T_cur;
  StereoMotion motion = *keyframe_motion;
  motion.prev_T_cur = keyframe_T_previous_.inverse() * keyframe_T_current;
  const double turned = Eigen::AngleAxisd(keyframe_T_current.rotation()).angle();
  if (keyframe_T_current.translation().norm() > params_.keyframe_translation || turned > params_.keyframe_rotation ||
      keyframe_motion->inliers < params_.keyframe_min_inliers) {
    std::swap(keyframe_, current_);
    keyframe_T_previous_.setIdentity();
    stats_.new_keyframe = true;
  } else {
    keyframe_T_previous_ = keyframe_T_current;
  }
  return motion;
}

void StereoOdometry::refine_circles() {
  // Every position is refined against the patch around the keyframe's left point, the feature's definition:
  // the keyframe-right and current-left ones directly, the current-right one through the refined current-left
  // point. A rectified pair keeps the row of the left point. A circle whose refinement fails is dropped.
  const SubpixelParams& p = params_.subpixel;
  std::size_t kept = 0;
  for (const StereoCorrespondence& c : correspondences_) {
    const auto prev_right = refine_match(keyframe_.left_image, c.prev_left, keyframe_.right_image,
                                         {c.prev_right.x(), c.prev_left.y()}, RefineAxes::row_only, p);
    const auto cur_left = refine_match(keyframe_.left_image, c.prev_left, current_.left_image, c.cur_left,
                                       RefineAxes::both, p);
    if (!prev_right || !cur_left) {
      continue;
    }
    const auto cur_right = refine_match(current_.left_image, *cur_left, current_.right_image,
                                        {c.cur_right.x(), cur_left->y()}, RefineAxes::row_only, p);
    if (cur_right) {
      correspondences_[kept++] = {c.prev_left, *prev_right, *cur_left, *cur_right};
    }
  }
  correspondences_.resize(kept);
}

}  // namespace vsnav::vision
