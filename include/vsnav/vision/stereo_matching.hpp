#pragma once

// Feature matching for stereo visual odometry (THESIS Appendix B.6, Fig. B.2): along image rows between the
// two images of a rectified pair, within a window between consecutive images of one camera, and "circle
// matching": a feature is kept only when following its matches prev-left → cur-left → cur-right → prev-right
// → prev-left comes back to where it started. Four independent searches must agree, which removes most
// outliers before RANSAC at the cost of a few lookups.

#include <span>
#include <vector>

#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/stereo_motion.hpp"

namespace vsnav::vision {

struct StereoMatchParams {
  double ratio = 0.8;               //!< [1] Lowe's test among the candidates in the search region: best < ratio · second best, in (0, 1]; 1 disables it
  double min_disparity_px = 1.0;    //!< [px] smallest disparity matched (farthest point f_u b / d), > 0
  double max_disparity_px = 120.0;  //!< [px] largest disparity matched (nearest point), > min_disparity_px
  double row_tolerance_px = 1.5;    //!< [px] largest |v_l − v_r| of a stereo match (keypoints of coarse pyramid levels are not on the pixel grid), ≥ 0
  double max_flow_px = 80.0;        //!< [px] farthest a feature moves in one camera's image between consecutive pairs, > 0

  /// Throws ConfigError naming the field (`stereo_odometry.matching.<field>`) and its allowed range.
  void validate() const;
};

/// Which image of a rectified pair a search starts from.
enum class StereoSide { left, right };

/// The four legs of the circle, as views of the matches StereoMatcher wrote: entry i of each is the index of
/// feature i's match in the next image of the circle, or −1.
struct CircleLegs {
  std::span<const int> prev_left_to_cur_left;
  std::span<const int> cur_left_to_cur_right;
  std::span<const int> cur_right_to_prev_right;
  std::span<const int> prev_right_to_prev_left;
};

/// Matches features by descriptor inside search regions. Holds the spatial index of the searched image and
/// reuses its memory, so that matching allocates nothing once it has seen its largest images.
class StereoMatcher {
 public:
  /// Throws ConfigError for invalid params.
  explicit StereoMatcher(const StereoMatchParams& params = {});

  /// For each feature of `from` (an image of a rectified pair, `side` says which), its match among `to` (the
  /// other image): same row within row_tolerance_px and a disparity u_l − u_r in [min, max]_disparity_px.
  /// `from` and `to` must have the same descriptor type and length (InputError otherwise).
  void match_along_rows(const Features& from, const Features& to, StereoSide side, std::vector<int>& match);

  /// For each feature of `from`, its match among `to` (the next image of the same camera) at most
  /// max_flow_px away.
  void match_within_flow(const Features& from, const Features& to, std::vector<int>& match);

  const StereoMatchParams& params() const { return params_; }

 private:
  // `to`'s keypoints sorted into square cells (counting sort: cell c holds order_[start_[c] .. start_[c+1])).
  void index(const Features& to);
  template <typename RegionOf>
  void match_in_regions(const Features& from, const Features& to, std::vector<int>& match, RegionOf&& region_of);

  StereoMatchParams params_;
  double cell_ = 16.0;  // [px]
  int columns_ = 0;
  int rows_ = 0;
  float min_x_ = 0.0f;
  float min_y_ = 0.0f;
  std::vector<int> start_;
  std::vector<int> order_;
  std::vector<int> cell_of_;
};

/// The correspondences whose circle closes (see the file comment), in increasing prev-left order, written into
/// `correspondences` (its memory reused).
void close_circles(const Features& prev_left, const Features& prev_right, const Features& cur_left,
                   const Features& cur_right, const CircleLegs& legs,
                   std::vector<StereoCorrespondence>& correspondences);

}  // namespace vsnav::vision
