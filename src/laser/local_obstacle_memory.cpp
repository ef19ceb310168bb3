#include "vsnav/laser/local_obstacle_memory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

void validate(const LocalObstacleMemoryParams& params, std::string_view key_path) {
  local_obstacle_memory_parameters().validate(params, std::string(key_path));
}

LocalObstacleMemory::LocalObstacleMemory(const LocalObstacleMemoryParams& params) : params_(params) {
  validate(params_);
  grid_half_ = static_cast<int>(std::ceil(params_.max_distance / params_.cell_size)) + 1;
  grid_side_ = 2 * grid_half_ + 1;
  claimed_by_.assign(static_cast<std::size_t>(grid_side_) * static_cast<std::size_t>(grid_side_), 0);
}

void LocalObstacleMemory::clear() {
  points_.clear();
  latest_stamp_ = 0.0;
}

bool LocalObstacleMemory::looked_at(const LaserScan& scan, const Eigen::Vector2d& local) const {
  const double range = local.norm();
  const double beams_from_first = (geometry::fast_atan2(local.y(), local.x()) - scan.angle_min) / scan.angle_increment;
  // The bearing may be reached by going round once more (a sweep that starts below −π).
  const double turn = 2.0 * std::numbers::pi / scan.angle_increment;
  const double beams = static_cast<double>(scan.ranges.size());
  for (const double beam : {beams_from_first, beams_from_first + turn}) {
    if (!(beam > -0.5 && beam < beams - 0.5)) {
      continue;
    }
    const double measured = scan.ranges[static_cast<std::size_t>(beam + 0.5)];  // the nearest beam
    // Only a return is evidence (no echo may be a dark or shiny surface, not free space); NaN fails every test.
    if (measured > range - params_.occlusion_margin && measured >= scan.range_min && measured < scan.range_max) {
      return true;
    }
  }
  return false;
}

bool LocalObstacleMemory::claim_cell(const Eigen::Vector2d& point, const Eigen::Vector2d& laser_position) {
  // Cells of the odometry frame, counted from the laser's in double: a point within max_distance is inside the grid
  // wherever the odometry has drifted, and no cell number has to fit an int.
  const auto cells_from_laser = [&](double coordinate, double laser) {
    return std::floor(coordinate / params_.cell_size) - std::floor(laser / params_.cell_size);
  };
  const double dx = cells_from_laser(point.x(), laser_position.x());
  const double dy = cells_from_laser(point.y(), laser_position.y());
  if (!(std::abs(dx) <= grid_half_ && std::abs(dy) <= grid_half_)) {
    return true;  // coordinates too large for a cell to be told apart (beyond 1e15 m): kept without merging
  }
  std::uint32_t& claimed = claimed_by_[static_cast<std::size_t>(dx + grid_half_) * static_cast<std::size_t>(grid_side_) +
                                       static_cast<std::size_t>(dy + grid_half_)];
  if (claimed == update_count_) {
    return false;
  }
  claimed = update_count_;
  return true;
}

void LocalObstacleMemory::update(const LaserScan& scan, const geometry::Pose2& odom_T_laser,
                                 std::span<const Eigen::Vector2d> odom_points) {
  validate(scan);
  const geometry::Pose2 laser_T_odom = odom_T_laser.inverse();
  const Eigen::Matrix2d laser_R_odom = laser_T_odom.rotation();  // once: Pose2's product takes a sincos
  const Eigen::Vector2d laser_t_odom = laser_T_odom.translation();
  const Eigen::Vector2d laser_position = odom_T_laser.translation();
  const auto near = [&](const Eigen::Vector2d& point) {
    return (point - laser_position).norm() <= params_.max_distance;
  };
  if (++update_count_ == 0) {  // wrapped: no cell may look claimed by this update
    std::fill(claimed_by_.begin(), claimed_by_.end(), 0);
    update_count_ = 1;
  }
  older_.clear();
  for (const RememberedPoint& remembered : points_) {
    const bool forgotten = scan.stamp - remembered.stamp > params_.max_age || !near(remembered.position) ||
                           looked_at(scan, laser_R_odom * remembered.position + laser_t_odom);
    if (!forgotten && claim_cell(remembered.position, laser_position)) {
      older_.push_back(remembered);
    }
  }
  points_.clear();
  // The scan's points follow its beams: of points closer together than a cell, one is enough.
  const double cell_squared = params_.cell_size * params_.cell_size;
  for (const Eigen::Vector2d& point : odom_points) {
    const bool apart = points_.empty() || (point - points_.back().position).squaredNorm() >= cell_squared;
    if (apart && near(point)) {
      points_.push_back({point, scan.stamp});
    }
  }
  points_.insert(points_.end(), older_.begin(), older_.end());
  // Newest first throughout: the points beyond the bound are the oldest.
  points_.resize(std::min(points_.size(), static_cast<std::size_t>(params_.max_points)));
  latest_stamp_ = scan.stamp;
}

}  // namespace vsnav::laser
