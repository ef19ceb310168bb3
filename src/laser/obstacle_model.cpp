#include "vsnav/laser/obstacle_model.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <span>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::laser {

namespace {

double parse_double(std::string_view key, std::string_view value) {
  double result = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (error != std::errc() || end != value.data() + value.size()) {
    throw ConfigError("laser." + std::string(key), "'" + std::string(value) + "' is not a number");
  }
  return result;
}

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

void validate(const ObstacleModelParams& params) {
  validate(params.filter);
  validate(params.segmentation);
  validate(params.merge);
  validate(params.polygonal_chain);
  validate(params.convex_chain);
}

void set_parameter(ObstacleModelParams& params, std::string_view key, std::string_view value) {
  if (key.starts_with("laser.")) {
    key.remove_prefix(6);
  }
  ObstacleModelParams updated = params;
  const auto number = [&] { return parse_double(key, value); };
  if (key == "filter.isolated_point_threshold") {
    updated.filter.isolated_point_threshold = number();
  } else if (key == "segmentation.break_distance") {
    updated.segmentation.break_distance = number();
  } else if (key == "segmentation.min_points") {
    const double count = number();
    if (!(count >= 1.0 && count <= 1e6) || count != static_cast<double>(static_cast<std::size_t>(count))) {
      throw ConfigError("laser.segmentation.min_points", "must be a whole number ≥ 1 (got " + std::string(value) + ")");
    }
    updated.segmentation.min_points = static_cast<std::size_t>(count);
  } else if (key == "merge.small_gap_max_angle") {
    updated.merge.small_gap_max_angle = number();
  } else if (key == "merge.small_gap_distance") {
    updated.merge.small_gap_distance = number();
  } else if (key == "merge.large_gap_distance") {
    updated.merge.large_gap_distance = number();
  } else if (key == "polygonal_chain.split_threshold") {
    updated.polygonal_chain.split_threshold = number();
  } else if (key == "polygonal_chain.least_squares_refinement") {
    if (value != "true" && value != "false") {
      throw ConfigError("laser.polygonal_chain.least_squares_refinement", "must be true or false (got '" +
                                                                            std::string(value) + "')");
    }
    updated.polygonal_chain.least_squares_refinement = value == "true";
  } else if (key == "convex_chain.split_threshold") {
    updated.convex_chain.split_threshold = number();
  } else if (key == "spline_method") {
    if (value == "de_boor_points") {
      updated.spline_method = geometry::SplineMethod::de_boor_points;
    } else if (value == "tangents") {
      updated.spline_method = geometry::SplineMethod::tangents;
    } else {
      throw ConfigError("laser.spline_method", "must be de_boor_points or tangents (got '" + std::string(value) + "')");
    }
  } else {
    throw ConfigError("laser." + std::string(key),
                      "unknown parameter; known: filter.isolated_point_threshold, segmentation.break_distance, "
                      "segmentation.min_points, merge.small_gap_max_angle, merge.small_gap_distance, "
                      "merge.large_gap_distance, polygonal_chain.split_threshold, "
                      "polygonal_chain.least_squares_refinement, convex_chain.split_threshold, spline_method");
  }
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
