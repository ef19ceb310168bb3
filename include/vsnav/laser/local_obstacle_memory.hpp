#pragma once

// A short-term memory of obstacle points in the odometry frame: what the robot saw in recent scans, for the
// places the latest scan cannot see (the laser's blind sector behind the robot, or behind another obstacle). A
// point is forgotten when it is older than `max_age`, farther than `max_distance` from the laser, or when a beam of
// a newer scan towards it returns from the point or beyond: the newer scan looks there, and shows what is there now
// (the beam passed where a person stood, or the same wall without the range noise of the older scan; keeping the
// nearest of many noisy returns would bring every wall closer). One older point is kept per `cell_size` cell and at
// most `max_points` in all, so the memory is bounded whatever the robot does.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::laser {

struct LocalObstacleMemoryParams {
  double max_age = 30.0;  //!< [s] a point older than this is forgotten (odometry drift, things that move), > 0
  double max_distance = 3.0;  //!< [m] a point farther than this from the laser is forgotten, > 0
  /// [m] one older point is kept per square cell of this side, > 0, ≥ max_distance / 500 (the cells within
  /// max_distance are a grid of at most 1003² in memory)
  double cell_size = 0.05;
  /// [m] a point is hidden from a newer scan (and kept) when the beam towards it returns from more than this short
  /// of it; a return from nearer the point, or beyond it, forgets it, > 0
  double occlusion_margin = 0.1;
  int max_points = 5000;  //!< [1] the oldest points beyond this many are forgotten, ≥ 1
};

/// Throws ConfigError (`<key_path>.<field>`) for a value out of its range.
void validate(const LocalObstacleMemoryParams& params, std::string_view key_path = "safety.memory");

/// One remembered obstacle point.
struct RememberedPoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  //!< [m] in the odometry frame
  double stamp = 0.0;                                  //!< [s] of the scan that saw it
};

class LocalObstacleMemory {
 public:
  /// Throws ConfigError for invalid params.
  explicit LocalObstacleMemory(const LocalObstacleMemoryParams& params = {});

  /// Takes a scan: forgets what it sees through and what is too old or too far, then remembers `odom_points`,
  /// the scan's obstacle points in the odometry frame. `odom_T_laser` is the laser's pose when the scan was
  /// taken. Validates the scan (InputError).
  void update(const LaserScan& scan, const geometry::Pose2& odom_T_laser, std::span<const Eigen::Vector2d> odom_points);

  /// Every remembered point, newest first (the latest scan's points first).
  std::span<const RememberedPoint> points() const { return points_; }
  /// [s] the stamp of the latest scan (its points have it).
  double latest_stamp() const { return latest_stamp_; }
  /// Forgets everything.
  void clear();

 private:
  // Whether a beam of `scan` towards `laser_point` (in the laser frame of the scan) returns from it or beyond.
  bool looked_at(const LaserScan& scan, const Eigen::Vector2d& laser_point) const;
  // Whether the grid cell of `point` (within max_distance of `laser_position`) was free on this update; marks it.
  bool claim_cell(const Eigen::Vector2d& point, const Eigen::Vector2d& laser_position);

  LocalObstacleMemoryParams params_;
  std::vector<RememberedPoint> points_;
  std::vector<RememberedPoint> older_;         // reused: the older points that survive an update
  // The cells round the laser, row-major, side grid_side_: the update that last claimed each one.
  std::vector<std::uint32_t> claimed_by_;
  int grid_half_ = 0;  // cells from the centre cell to the grid's edge
  int grid_side_ = 0;
  std::uint32_t update_count_ = 0;
  double latest_stamp_ = 0.0;
};

}  // namespace vsnav::laser
