#include "vsnav/vision/stereo_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/hal/hal.hpp>
#include <string>
#include <string_view>

#include "vsnav/error.hpp"
#include "vsnav/parameter_checks.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {

namespace {

// A search window in pixels, inclusive.
struct Region {
  double x0, y0, x1, y1;
};

void require_comparable(const Features& a, const Features& b) {
  // An image without features (a blank wall filling the view) has an empty descriptor matrix of no particular
  // type: nothing to compare, and nothing that can match.
  const bool either_empty = a.keypoints.empty() || b.keypoints.empty();
  if (!either_empty && (a.type != b.type || a.descriptors.cols != b.descriptors.cols ||
                        a.descriptors.type() != b.descriptors.type())) {
    throw InputError("stereo matching: both images' features must have the same descriptor type and length");
  }
  if (static_cast<int>(a.keypoints.size()) != a.descriptors.rows ||
      static_cast<int>(b.keypoints.size()) != b.descriptors.rows) {
    throw InputError("stereo matching: every keypoint needs one descriptor row");
  }
}

double descriptor_distance(const Features& a, int i, const Features& b, int j) {
  if (a.type == DescriptorType::binary_hamming) {
    return cv::hal::normHamming(a.descriptors.ptr<uchar>(i), b.descriptors.ptr<uchar>(j), a.descriptors.cols);
  }
  return std::sqrt(cv::hal::normL2Sqr_(a.descriptors.ptr<float>(i), b.descriptors.ptr<float>(j), a.descriptors.cols));
}

}  // namespace

void StereoMatchParams::validate() const {
  stereo_match_parameters().validate(*this, "stereo_odometry.matching");
}

StereoMatcher::StereoMatcher(const StereoMatchParams& params) : params_(params) { params_.validate(); }

void StereoMatcher::index(const Features& to) {
  const std::vector<cv::KeyPoint>& points = to.keypoints;
  float max_x = 0.0f;
  float max_y = 0.0f;
  min_x_ = std::numeric_limits<float>::max();
  min_y_ = std::numeric_limits<float>::max();
  for (const cv::KeyPoint& k : points) {
    min_x_ = std::min(min_x_, k.pt.x);
    min_y_ = std::min(min_y_, k.pt.y);
    max_x = std::max(max_x, k.pt.x);
    max_y = std::max(max_y, k.pt.y);
  }
  if (points.empty()) {
    min_x_ = min_y_ = 0.0f;
  }
  columns_ = static_cast<int>((max_x - min_x_) / cell_) + 1;
  rows_ = static_cast<int>((max_y - min_y_) / cell_) + 1;
  start_.assign(static_cast<std::size_t>(columns_ * rows_ + 1), 0);
  cell_of_.resize(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    const int column = static_cast<int>((points[j].pt.x - min_x_) / cell_);
    const int row = static_cast<int>((points[j].pt.y - min_y_) / cell_);
    cell_of_[j] = row * columns_ + column;
    ++start_[cell_of_[j] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) {
    start_[c] += start_[c - 1];
  }
  order_.resize(points.size());
  // Fill each cell from its start; start_[c] ends at the next cell's start and is shifted back below.
  for (std::size_t j = 0; j < points.size(); ++j) {
    order_[start_[cell_of_[j]]++] = static_cast<int>(j);
  }
  for (std::size_t c = start_.size() - 1; c > 0; --c) {
    start_[c] = start_[c - 1];
  }
  start_[0] = 0;
}

template <typename RegionOf>
void StereoMatcher::match_in_regions(const Features& from, const Features& to, std::vector<int>& match,
                                     RegionOf&& region_of) {
  require_comparable(from, to);
  index(to);
  match.assign(from.keypoints.size(), -1);
  if (to.keypoints.empty()) {
    return;
  }
  for (std::size_t i = 0; i < from.keypoints.size(); ++i) {
    const Region region = region_of(from.keypoints[i].pt);
    const int c0 = std::max(0, static_cast<int>(std::floor((region.x0 - min_x_) / cell_)));
    const int c1 = std::min(columns_ - 1, static_cast<int>(std::floor((region.x1 - min_x_) / cell_)));
    const int r0 = std::max(0, static_cast<int>(std::floor((region.y0 - min_y_) / cell_)));
    const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((region.y1 - min_y_) / cell_)));
    double best = std::numeric_limits<double>::infinity();
    double second = best;
    int best_index = -1;
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const int cell = r * columns_ + c;
        for (int k = start_[cell]; k < start_[cell + 1]; ++k) {
          const int j = order_[k];
          const cv::Point2f& p = to.keypoints[j].pt;
          if (p.x < region.x0 || p.x > region.x1 || p.y < region.y0 || p.y > region.y1) {
            continue;
          }
          const double distance = descriptor_distance(from, static_cast<int>(i), to, j);
          if (distance < best) {
            second = best;
            best = distance;
            best_index = j;
          } else if (distance < second) {
            second = distance;
          }
        }
      }
    }
    // Lowe's test; a lone candidate passes (nothing to confuse it with in its region).
    if (best_index >= 0 && (params_.ratio >= 1.0 || best < params_.ratio * second)) {
      match[i] = best_index;
    }
  }
}

void StereoMatcher::match_along_rows(const Features& from, const Features& to, StereoSide side,
                                     std::vector<int>& match) {
  const double tolerance = params_.row_tolerance_px;
  const double d_min = params_.min_disparity_px;
  const double d_max = params_.max_disparity_px;
  // d = u_l − u_r: a right point lies left of its left point, a left point right of its right point.
  match_in_regions(from, to, match, [&](const cv::Point2f& p) {
    if (side == StereoSide::left) {
      return Region{p.x - d_max, p.y - tolerance, p.x - d_min, p.y + tolerance};
    }
    return Region{p.x + d_min, p.y - tolerance, p.x + d_max, p.y + tolerance};
  });
}

void StereoMatcher::match_within_flow(const Features& from, const Features& to, std::vector<int>& match) {
  const double radius = params_.max_flow_px;
  match_in_regions(from, to, match, [&](const cv::Point2f& p) {
    return Region{p.x - radius, p.y - radius, p.x + radius, p.y + radius};
  });
}

void close_circles(const Features& prev_left, const Features& prev_right, const Features& cur_left,
                   const Features& cur_right, const CircleLegs& legs,
                   std::vector<StereoCorrespondence>& correspondences) {
  if (legs.prev_left_to_cur_left.size() != prev_left.keypoints.size() ||
      legs.cur_left_to_cur_right.size() != cur_left.keypoints.size() ||
      legs.cur_right_to_prev_right.size() != cur_right.keypoints.size() ||
      legs.prev_right_to_prev_left.size() != prev_right.keypoints.size()) {
    throw InputError("close_circles: each leg needs one entry per feature of the image it starts from");
  }
  const auto pixel = [](const Features& f, int i) {
    const cv::Point2f& p = f.keypoints[i].pt;
    return Eigen::Vector2d(p.x, p.y);
  };
  correspondences.clear();
  for (int i = 0; i < static_cast<int>(prev_left.keypoints.size()); ++i) {
    const int j = legs.prev_left_to_cur_left[i];
    const int k = j < 0 ? -1 : legs.cur_left_to_cur_right[j];
    const int l = k < 0 ? -1 : legs.cur_right_to_prev_right[k];
    if (l < 0 || legs.prev_right_to_prev_left[l] != i) {
      continue;
    }
    correspondences.push_back({pixel(prev_left, i), pixel(prev_right, l), pixel(cur_left, j), pixel(cur_right, k)});
  }
}

}  // namespace vsnav::vision
