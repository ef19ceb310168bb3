#include "vsnav/navigation/plane_distance_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vsnav::navigation {

PlaneDistanceEstimator::PlaneDistanceEstimator(double min_baseline, double max_baseline, int window)
    : min_baseline_(min_baseline), max_baseline_(max_baseline), window_(static_cast<std::size_t>(window)) {}

void PlaneDistanceEstimator::anchor_at(const Eigen::Isometry3d& odom_T_cam, const Eigen::Vector3d& odom_centre_unit) {
  anchor_odom_T_cam_ = odom_T_cam;
  anchor_odom_centre_unit_ = odom_centre_unit;
}

double PlaneDistanceEstimator::median_of_pairs() const {
  std::vector<double> sorted(pair_distances_.begin(), pair_distances_.end());
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  return *middle;
}

std::optional<double> PlaneDistanceEstimator::add_view(const Eigen::Vector3d& cam_centre_unit,
                                                       const Eigen::Isometry3d& odom_T_cam) {
  const Eigen::Vector3d odom_centre_unit = odom_T_cam.linear() * cam_centre_unit;
  if (!anchor_odom_T_cam_) {
    anchor_at(odom_T_cam, odom_centre_unit);
    return std::nullopt;
  }
  const double metric = (odom_T_cam.translation() - anchor_odom_T_cam_->translation()).norm();
  if (metric < min_baseline_) {
    return std::nullopt;
  }
  const double unit = (anchor_odom_centre_unit_ - odom_centre_unit).norm();
  anchor_at(odom_T_cam, odom_centre_unit);
  if (metric > max_baseline_ || !(unit > 1e-9) || !std::isfinite(unit)) {
    return std::nullopt;
  }
  pair_distances_.push_back(metric / unit);
  if (pair_distances_.size() > window_) {
    pair_distances_.pop_front();
  }
  return median_of_pairs();
}

}  // namespace vsnav::navigation
