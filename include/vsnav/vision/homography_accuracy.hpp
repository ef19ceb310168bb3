#pragma once

// How far an estimated homography is from a ground truth (e.g. the Oxford affine-covariant sequences'
// H1to3p), measured where it matters. The usual figure, the mean error of REF's four image corners, is
// an extrapolation for corners that CUR does not see (graf1's top-left and bottom-right corners fall
// outside graf3): there it weighs the perspective terms of H that no pixel constrains. The error over the
// overlap region (REF pixels whose true image lies inside CUR) is what the images themselves can confirm.

#include <Eigen/Core>
#include <opencv2/core/types.hpp>
#include <string>

namespace vsnav::vision {

struct HomographyAccuracy {
  double corner_mean_px = 0.0;         //!< [px] mean of ‖H c − H_true c‖ over REF's four image corners
  double corner_max_px = 0.0;          //!< [px] the largest of the four
  int corners_inside = 0;              //!< [1] REF corners that the truth maps inside CUR
  double inside_corner_mean_px = 0.0;  //!< [px] mean over those corners only (0 when none)
  int overlap_samples = 0;             //!< [1] grid points of REF whose true image lies inside CUR
  double overlap_mean_px = 0.0;        //!< [px] mean error over the overlap region
  double overlap_max_px = 0.0;         //!< [px] its largest error
};

/// The accuracy of `cur_H_ref` against `true_cur_H_ref` (both pixel homographies REF → CUR, pixel centres
/// at integer coordinates) for images of the given sizes. The overlap region is sampled on a grid of
/// `grid_step_px` [px] in REF. A corner mapped to (near) infinity counts as an infinite error. Throws
/// InputError for an empty size or a grid step below 1.
HomographyAccuracy homography_accuracy(const Eigen::Matrix3d& cur_H_ref, const Eigen::Matrix3d& true_cur_H_ref,
                                       cv::Size ref_size, cv::Size cur_size, int grid_step_px = 4);

/// A 3×3 homography from a file: an OpenCV storage file (.xml, .yml, .yaml, .json; the first matrix in
/// it, as in opencv-doc's H1to3p.xml) or plain text with nine numbers, row by row (the Oxford
/// sequences' H1to3p). Throws InputError naming the file when it is missing, unreadable or not a 3×3
/// finite matrix.
Eigen::Matrix3d load_homography(const std::string& path);

}  // namespace vsnav::vision
