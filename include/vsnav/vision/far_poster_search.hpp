#pragma once

// Where a far poster may be, when keypoints cannot say: a poster 11 m away is under 30 px wide, smaller than
// an ORB or SIFT descriptor's patch, so the feature path finds no match. Its grey levels still carry its
// picture: the reference poster, shrunk to the sizes a far poster has (a geometric series of widths, a few
// horizontal compressions for oblique views of a vertical poster), is correlated with the frame reduced as
// far as the template stays min_template_px wide (½ or ¼ resolution; zero-mean normalized
// cross-correlation, cv::matchTemplate), and the strongest separate peaks become candidate homographies (a
// scale and a shift of the reference). They are only guesses: the landmark
// detector refines each with ESM on the poster's pixels and accepts it only when ESM's ZNCC check passes.

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::vision {

struct FarSearchParams {
  bool enabled = true;              //!< run the search when the feature path finds nothing
  double min_width_px = 18.0;       //!< [px] narrowest poster image searched for (full resolution; the thesis's
                                    //!< poster 14 m away, or 13 m and 40° off its normal), ≥ 8
  double max_width_px = 40.0;       //!< [px] widest one (the feature path finds wider ones), ≥ min_width_px
  double width_step = 1.2;          //!< [1] ratio of successive template widths, in (1, 2]
  std::vector<double> compressions{1.0, 0.8};  //!< [1] horizontal compressions of the template (a vertical poster
                                               //!< seen 37° off its normal is 0.8 as wide), each in (0, 1]
  double min_template_px = 5.0;     //!< [px] each template is correlated on the coarsest of the full, ½ and ¼
                                    //!< resolution frames where it is still this wide, ≥ 4
  double min_score = 0.65;          //!< [1] correlation peak below this is no candidate (far posters score
                                    //!< 0.78–0.97, walls and other posters up to 0.68), in (0, 1)
  int max_candidates = 3;           //!< [1] candidates returned (refined by the detector) per frame, ≥ 1
  double min_zncc = 0.85;           //!< [1] ESM's ZNCC a refined candidate needs to be accepted: stricter than the
                                    //!< tracker's esm.min_zncc, since a 20-px template fits some wall texture
                                    //!< well enough for that, in (0, 1)

  /// Throws ConfigError naming the field (`detector.far_search.<field>`) and its allowed range.
  void validate() const;
};

struct FarCandidate {
  Eigen::Matrix3d cur_H_ref = Eigen::Matrix3d::Identity();  //!< pixel homography reference → frame (scale + shift)
  double score = 0.0;                                       //!< [1] correlation peak, in [−1, 1]
};

/// State: the shrunk templates of the reference poster, made once.
class FarPosterSearch {
 public:
  /// `reference`: 8-bit grey; `ref_corners`: the poster in it. Templates are shrunk from the reference, so a
  /// reference poster narrower than max_width_px gets the widths up to its own. Throws InputError for a bad
  /// image or a poster region that gives no template, ConfigError for invalid params.
  FarPosterSearch(const cv::Mat& reference, const Quad& ref_corners, const FarSearchParams& params = {});

  /// The candidates in `frame` (8-bit grey, InputError otherwise), strongest first, at most
  /// params.max_candidates, at least half a template apart; empty when no peak reaches params.min_score.
  std::vector<FarCandidate> candidates(const cv::Mat& frame) const;

  const FarSearchParams& params() const { return params_; }

 private:
  struct Template {
    cv::Mat image;    // CV_8UC1, at the search resolution
    int level;        // the search resolution: 2^−level of the frame's
    double scale_x;   // frame pixels (full resolution) per reference pixel, horizontally
    double scale_y;   // … vertically
  };
  static constexpr int kLevels = 3;  // full, ½ and ¼ resolution

  FarSearchParams params_;
  cv::Rect2d ref_box_;  // [px] the rectangle inside the reference poster that the templates show
  std::vector<Template> templates_;
};

}  // namespace vsnav::vision
