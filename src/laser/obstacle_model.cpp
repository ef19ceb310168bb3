#include "vsnav/laser/obstacle_model.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/laser/laser_parameters.hpp"

namespace vsnav::laser {

namespace {

// Calls `emit` with B₀ … B_n of `spline` (see de_boor_points).
template <typename Emit>
void for_each_de_boor_point(const geometry::CubicBSpline& spline, Emit&& emit) {
  const auto& segments = spline.segments();
  for (const auto& bezier : segments) {
    emit(Eigen::Vector2d(2.0 * bezier[1] - bezier[2]));
  }
  const auto& last = segments.back();
  emit(Eigen::Vector2d(2.0 * last[2] - last[1]));
}

// [m] A cluster narrower than this is one point for the boundary: every return on one spot, from beams that
// share an angle or from returns at the sensor itself. Far below any laser's resolution (~1 mm).
constexpr double kPointObstacleSpan = 1e-6;
// [m] The boundary of a point obstacle: a segment this long across the line of sight, through which a spline
// passes (it needs two distinct points); the envelopes around it are those of a thin pole.
constexpr double kPointObstacleWidth = 1e-3;

bool spans_a_length(std::span<const Eigen::Vector2d> points) {
  return std::any_of(points.begin(), points.end(),
                     [&](const Eigen::Vector2d& p) { return (p - points.front()).norm() > kPointObstacleSpan; });
}

// The boundary of the point obstacle at `at`, seen from `from`.
std::array<Eigen::Vector2d, 2> point_obstacle_boundary(const Eigen::Vector2d& at, const Eigen::Vector2d& from) {
  const Eigen::Vector2d sight = at - from;
  const Eigen::Vector2d across =
      sight.norm() > kPointObstacleSpan ? Eigen::Vector2d(-sight.y(), sight.x()).normalized() : Eigen::Vector2d::UnitY();
  return {at - 0.5 * kPointObstacleWidth * across, at + 0.5 * kPointObstacleWidth * across};
}

}  // namespace

void validate(const ObstacleModelParams& params) { obstacle_model_parameters().validate(params, "laser"); }

void set_parameter(ObstacleModelParams& params, std::string_view key, std::string_view value) {
  if (key.starts_with("laser.")) {
    key.remove_prefix(6);
  }
  ObstacleModelParams updated = params;
  obstacle_model_parameters().set(updated, key, value, "laser");
  validate(updated);
  params = updated;
}

ObstacleModel::ObstacleModel(const ObstacleModelParams& params, const geometry::Pose2& robot_T_laser)
    : params_(params), robot_T_laser_(robot_T_laser) {
  validate(params_);
}

std::size_t ObstacleModel::update(const LaserScan& scan) {
  laser::valid_points(scan, robot_T_laser_, valid_points_);                           // step 1: invalid returns
  remove_isolated_points(valid_points_, params_.filter, filtered_points_);            // step 1: salt and pepper
  segment_scan(filtered_points_, params_.segmentation, segments_);                    // step 2
  merge_segments(filtered_points_, segments_, params_.merge, clusters_);              // step 3
  chains_.clear();
  convex_chains_.clear();
  control_points_.clear();
  const Eigen::Vector2d from = viewpoint();
  try {
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const auto cluster = clusters_[c];
      polygonal_chain(cluster, params_.polygonal_chain, chain_scratch_);              // step 5
      chains_.add_group(chain_scratch_.vertices);
      laser::convex_chain(cluster, from, params_.convex_chain, convex_scratch_);      // step 6
      for (const std::size_t index : convex_scratch_) {
        convex_chains_.add_point(cluster[index]);
      }
      convex_chains_.close_group();
      std::span<const Eigen::Vector2d> through = convex_chains_[c];
      std::array<Eigen::Vector2d, 2> point_boundary;
      if (!spans_a_length(through)) {
        point_boundary = point_obstacle_boundary(through.front(), from);
        through = point_boundary;
      }
      if (c < splines_.size()) {                                                      // step 7
        splines_[c].assign(through, params_.spline_method);
      } else {
        splines_.emplace_back(through, params_.spline_method);
      }
      for_each_de_boor_point(splines_[c], [&](const Eigen::Vector2d& b) { control_points_.add_point(b); });
      control_points_.close_group();
    }
  } catch (...) {
    // Every step's groups must describe the same clusters (obstacle i is cluster i everywhere): a scan that
    // cannot be modelled leaves no obstacle rather than a model whose steps disagree.
    clusters_.clear();
    chains_.clear();
    convex_chains_.clear();
    control_points_.clear();
    throw;
  }
  return clusters_.size();
}

void de_boor_points(const geometry::CubicBSpline& spline, std::vector<Eigen::Vector2d>& control_points) {
  control_points.clear();
  for_each_de_boor_point(spline, [&](const Eigen::Vector2d& b) { control_points.push_back(b); });
}

}  // namespace vsnav::laser
