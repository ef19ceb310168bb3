#pragma once

// The whole laser pipeline of THESIS §4 (steps 1–3 and 5–7) behind one entry point: scan → valid points →
// noise filter → segments → clusters → polygonal and convex chains → B-spline boundaries. Step 4, collision
// prediction, uses the clusters (collision_prediction.hpp).

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "vsnav/geometry/cubic_bspline.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/convex_chain.hpp"
#include "vsnav/laser/isolated_point_filter.hpp"
#include "vsnav/laser/laser_scan.hpp"
#include "vsnav/laser/point_groups.hpp"
#include "vsnav/laser/polygonal_chain.hpp"
#include "vsnav/laser/segment_merging.hpp"
#include "vsnav/laser/segmentation.hpp"

namespace vsnav::laser {

/// Every parameter of the pipeline, thesis defaults in-class (docs/laser.md has the table).
struct ObstacleModelParams {
  IsolatedPointFilterParams filter;
  SegmentationParams segmentation;
  MergeParams merge;
  PolygonalChainParams polygonal_chain;
  ConvexChainParams convex_chain;
  geometry::SplineMethod spline_method = geometry::SplineMethod::de_boor_points;  //!< construction of step 7
};

/// Throws ConfigError naming the first parameter out of its range.
void validate(const ObstacleModelParams& params);

/// Sets one parameter from text, as `--set key=value` on the command line or a configuration file does.
/// Keys (optionally prefixed `laser.`): filter.isolated_point_threshold, segmentation.break_distance,
/// segmentation.min_points, merge.small_gap_max_angle, merge.small_gap_distance, merge.large_gap_distance,
/// polygonal_chain.split_threshold, polygonal_chain.least_squares_refinement (true/false),
/// convex_chain.split_threshold, spline_method (de_boor_points/tangents). Throws ConfigError for an unknown
/// key (listing the known ones), a value that does not parse, or one out of range.
void set_parameter(ObstacleModelParams& params, std::string_view key, std::string_view value);

/// Runs the pipeline on each scan into buffers it owns and reuses: once they have grown to the largest scene
/// seen, update() allocates nothing. Everything is expressed in the robot frame at the time of the scan
/// (the laser's mounting pose `robot_T_laser` applied). The results stay valid until the next update().
class ObstacleModel {
 public:
  /// Validates the parameters (ConfigError).
  explicit ObstacleModel(const ObstacleModelParams& params = {}, const geometry::Pose2& robot_T_laser = {});

  /// Runs steps 1–3 and 5–7 on `scan` and returns the number of obstacles. Throws InputError for a scan that
  /// cannot be interpreted (validate(const LaserScan&)); a scan with no valid return gives no obstacle.
  std::size_t update(const LaserScan& scan);

  const ObstacleModelParams& params() const { return params_; }
  const geometry::Pose2& robot_T_laser() const { return robot_T_laser_; }
  /// [m] where the scan was seen from: the laser's position in the robot frame.
  Eigen::Vector2d viewpoint() const { return robot_T_laser_.translation(); }

  std::size_t size() const { return clusters_.size(); }
  bool empty() const { return clusters_.empty(); }

  /// The valid returns of the last scan (step 1), and those kept by the isolated-point filter.
  std::span<const ScanPoint> valid_points() const { return valid_points_; }
  std::span<const ScanPoint> filtered_points() const { return filtered_points_; }
  /// The segments of step 2, as ranges into filtered_points().
  std::span<const IndexRange> segments() const { return segments_; }

  /// The clusters of step 3 (one per obstacle), points in beam order: what collision prediction checks.
  const PointGroups& clusters() const { return clusters_; }
  std::span<const Eigen::Vector2d> points(std::size_t obstacle) const { return clusters_[obstacle]; }
  /// Step 5: the polygonal chain's vertices.
  std::span<const Eigen::Vector2d> chain(std::size_t obstacle) const { return chains_[obstacle]; }
  /// Step 6: the convex chain's vertices, all of them cluster points.
  std::span<const Eigen::Vector2d> convex_chain(std::size_t obstacle) const { return convex_chains_[obstacle]; }
  /// Step 7: the natural cubic B-spline through the convex chain's vertices, in beam order (the laser is on
  /// the left of the direction of increasing parameter).
  const geometry::CubicBSpline& boundary(std::size_t obstacle) const { return splines_[obstacle]; }
  /// The de Boor control points B₀ … B_n of the boundary (eq. 2.5; B₀ = S₀, B_n = S_n).
  std::span<const Eigen::Vector2d> spline_control_points(std::size_t obstacle) const {
    return control_points_[obstacle];
  }

 private:
  ObstacleModelParams params_;
  geometry::Pose2 robot_T_laser_;

  std::vector<ScanPoint> valid_points_;
  std::vector<ScanPoint> filtered_points_;
  std::vector<IndexRange> segments_;
  PointGroups clusters_;
  PolygonalChain chain_scratch_;
  std::vector<std::size_t> convex_scratch_;
  PointGroups chains_;
  PointGroups convex_chains_;
  PointGroups control_points_;
  std::vector<geometry::CubicBSpline> splines_;  // the first size() are this scan's; the rest are kept for reuse
};

/// The de Boor control points B₀ … B_n of a cubic B-spline, recovered from its Bézier segments
/// (P₁ = (2B_i + B_{i+1})/3, P₂ = (B_i + 2B_{i+1})/3, so B_i = 2P₁ − P₂ and B_{i+1} = 2P₂ − P₁). Replaces the
/// contents of `control_points`, reusing its capacity.
void de_boor_points(const geometry::CubicBSpline& spline, std::vector<Eigen::Vector2d>& control_points);

}  // namespace vsnav::laser
