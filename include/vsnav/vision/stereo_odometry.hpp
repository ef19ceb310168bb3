#pragma once

// Stereo visual odometry (THESIS §7, Appendix B.6): the left camera's motion between consecutive rectified
// stereo pairs. Per pair: features in both images, matches along rows (stereo_matching.hpp); against the
// reference pair (the keyframe, below), circle matching prev-left → cur-left → cur-right → prev-right → prev-left; each circle's
// matches refined to sub-pixel precision (subpixel_refinement.hpp); then the points triangulated from the previous pair, 3-point RANSAC and Gauss–Newton on the reprojection error in the
// current left and right images (stereo_motion.hpp). The navigator selects it when the scenario has a stereo
// pair; chaining the motions gives the camera's path.
//
// Keyframes: each pair is compared with a reference pair kept until the camera has moved keyframe_translation
// or turned keyframe_rotation from it, or too few inliers remain. An estimate's error hardly depends on the
// motion it measures (it comes from the triangulated depths), so comparing with the keyframe rather than with
// the previous pair stops the error of every frame from adding up: the chained per-frame motions telescope to
// the keyframe's estimate and error accumulates once per keyframe. A robot standing still does not drift.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/stereo_matching.hpp"
#include "vsnav/vision/stereo_motion.hpp"
#include "vsnav/vision/stereo_rig.hpp"
#include "vsnav/vision/subpixel_refinement.hpp"

namespace vsnav::vision {

struct StereoOdometryParams {
  std::string features = "orb";  //!< detector + descriptor by name (feature_names(); ORB: fast, binary)
  int max_features = 1000;       //!< [1] keypoints per image, ≥ 0 (0: the method's default)
  StereoMatchParams matching{};  //!< row, disparity and flow windows, ratio test
  bool subpixel_refinement = true;  //!< refine every circle's three matches against its previous-left patch
  SubpixelParams subpixel{};        //!< patch and search sizes of that refinement
  StereoRansacParams ransac{};   //!< 3-point RANSAC and the Gauss–Newton refinement
  double keyframe_translation = 0.10;  //!< [m] a new keyframe once the camera is this far from the current one, > 0
  double keyframe_rotation = 0.087;    //!< [rad] ... or has turned this much from it (5°), > 0
  int keyframe_min_inliers = 60;       //!< [1] ... or fewer inliers than this remain, ≥ ransac.min_inliers
  std::uint64_t seed = 1;        //!< RANSAC's random stream (restarted by reset())

  /// Throws ConfigError naming the field (`stereo_odometry.<field>`) and its allowed range, e.g. for an
  /// unknown feature name.
  void validate() const;
};

/// What the last update() saw, for logs and tuning.
struct StereoOdometryStats {
  int left_features = 0;    //!< keypoints in the current left image
  int right_features = 0;   //!< keypoints in the current right image
  int stereo_matches = 0;   //!< current left features matched along their row
  int circles = 0;          //!< correspondences whose circle closed (0 on the first pair)
  int refined = 0;          //!< circles whose sub-pixel refinement succeeded (= circles without refinement)
  int inliers = 0;          //!< RANSAC inliers after the refinement (0 when the estimate failed)
  bool new_keyframe = false;  //!< this pair became the keyframe (the first pair, a failure or the criteria above)
};

class StereoOdometry {
 public:
  /// Throws ConfigError for invalid params.
  explicit StereoOdometry(const StereoRig& rig, const StereoOdometryParams& params = {});

  /// The left camera's motion since the previous pair given to update(). Nothing for the first pair (nothing
  /// to compare with) and when the estimate fails (too few circles or inliers, a degenerate scene); the pair
  /// then becomes the keyframe, so the next update measures the motion from it and the motion over the
  /// failed interval must come from elsewhere (wheel odometry). `left` and `right`: 8-bit
  /// grey images of the rig's size, rectified (InputError otherwise).
  std::optional<StereoMotion> update(const cv::Mat& left, const cv::Mat& right);

  /// Forgets the previous pair (the next update returns nothing) and restarts the random stream.
  void reset();

  const StereoRig& rig() const { return rig_; }
  const StereoOdometryParams& params() const { return params_; }
  const StereoOdometryStats& last_stats() const { return stats_; }

 private:
  // One stereo pair: its images (for the refinement), features and matches along rows in both directions.
  struct Pair {
    cv::Mat left_image;
    cv::Mat right_image;
    Features left;
    Features right;
    std::vector<int> left_to_right;
    std::vector<int> right_to_left;
  };

  StereoRig rig_;
  StereoOdometryParams params_;
  std::unique_ptr<FeatureExtractor> extractor_;
  StereoMatcher matcher_;
  std::mt19937_64 rng_;
  Pair keyframe_;
  Pair current_;
  bool has_keyframe_ = false;
  Eigen::Isometry3d keyframe_T_previous_ = Eigen::Isometry3d::Identity();  // left camera of the last pair
  std::vector<int> key_left_to_cur_left_;
  std::vector<int> cur_right_to_key_right_;
  std::vector<StereoCorrespondence> correspondences_;
  StereoMotionScratch scratch_;
  StereoOdometryStats stats_;

  void refine_circles();
};

}  // namespace vsnav::vision
