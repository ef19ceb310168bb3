#include "vsnav/laser/laser_parameters.hpp"

#include <string>

namespace vsnav::laser {

namespace {

geometry::SplineMethod spline_method_from_name(const std::string& name, const std::string& key_path) {
  if (name == "de_boor_points") {
    return geometry::SplineMethod::de_boor_points;
  }
  if (name == "tangents") {
    return geometry::SplineMethod::tangents;
  }
  throw ConfigError(key_path, "must be de_boor_points or tangents (got '" + name + "')");
}

std::string_view to_name(geometry::SplineMethod method) {
  return method == geometry::SplineMethod::de_boor_points ? "de_boor_points" : "tangents";
}

}  // namespace

const ParameterTable<IsolatedPointFilterParams>& isolated_point_filter_parameters() {
  static const auto table = ParameterTable<IsolatedPointFilterParams>().number(
      "isolated_point_threshold", [](auto& p) -> auto& { return p.isolated_point_threshold; }, Range::positive(), "m",
      "a point farther than this from both neighbours is noise (§4 step 1, eq. 2.3)");
  return table;
}

const ParameterTable<SegmentationParams>& segmentation_parameters() {
  static const auto table =
      ParameterTable<SegmentationParams>()
          .number(
              "break_distance", [](auto& p) -> auto& { return p.break_distance; }, Range::positive(), "m",
              "SEF: a new segment starts where adjacent points are farther apart (§4 step 2)")
          .whole(
              "min_points", [](auto& p) -> auto& { return p.min_points; }, Range::at_least(1),
              "segments with fewer points are dropped");
  return table;
}

const ParameterTable<MergeParams>& merge_parameters() {
  static const auto table =
      ParameterTable<MergeParams>()
          .number(
              "small_gap_max_angle", [](auto& p) -> auto& { return p.small_gap_max_angle; }, Range::positive(), "rad",
              "angular gaps up to this (≈ 2.9°, 8 URG-04LX beams) are small (§4 step 3; the thesis gives no value)")
          .number(
              "small_gap_distance", [](auto& p) -> auto& { return p.small_gap_distance; }, Range::positive(), "m",
              "merge distance across a small gap (Fig. 2.5)")
          .number(
              "large_gap_distance", [](auto& p) -> auto& { return p.large_gap_distance; }, Range::positive(), "m",
              "merge distance across a large gap (Fig. 2.5)");
  return table;
}

const ParameterTable<PolygonalChainParams>& polygonal_chain_parameters() {
  static const auto table =
      ParameterTable<PolygonalChainParams>()
          .number(
              "split_threshold", [](auto& p) -> auto& { return p.split_threshold; }, Range::positive(), "m",
              "thr_p of split-and-merge: above the range noise out to 3 m (§4 step 5)")
          .flag(
              "least_squares_refinement", [](auto& p) -> auto& { return p.least_squares_refinement; },
              "refine each segment by total least squares");
  return table;
}

const ParameterTable<ConvexChainParams>& convex_chain_parameters() {
  static const auto table = ParameterTable<ConvexChainParams>().number(
      "split_threshold", [](auto& p) -> auto& { return p.split_threshold; }, Range::positive(), "m",
      "thr_p of the convex split: a point this far in front of a chord becomes a vertex (§4 step 6, eq. 2.4)");
  return table;
}

const ParameterTable<ObstacleModelParams>& obstacle_model_parameters() {
  static const auto table =
      ParameterTable<ObstacleModelParams>()
          .include(
              "filter", [](auto& p) -> auto& { return p.filter; }, isolated_point_filter_parameters())
          .include(
              "segmentation", [](auto& p) -> auto& { return p.segmentation; }, segmentation_parameters())
          .include(
              "merge", [](auto& p) -> auto& { return p.merge; }, merge_parameters())
          .include(
              "polygonal_chain", [](auto& p) -> auto& { return p.polygonal_chain; }, polygonal_chain_parameters())
          .include(
              "convex_chain", [](auto& p) -> auto& { return p.convex_chain; }, convex_chain_parameters())
          .choice(
              "spline_method", [](auto& p) -> auto& { return p.spline_method; }, spline_method_from_name, to_name,
              "de_boor_points or tangents",
              "construction of the boundary B-spline, the same curve (§4 step 7, App. A)");
  return table;
}

const ParameterTable<CollisionPredictionParams>& collision_prediction_parameters() {
  static const auto table =
      ParameterTable<CollisionPredictionParams>()
          .number(
              "horizon", [](auto& p) -> auto& { return p.horizon; }, Range::positive(), "s",
              "how far ahead the motion is predicted: 0.8 m at 0.2 m/s, beyond d₊ (§4 step 4)")
          .number(
              "control_period", [](auto& p) -> auto& { return p.control_period; }, Range::positive(), "s",
              "the controller is evaluated every period and held between (T_s)")
          .number(
              "contact_tolerance", [](auto& p) -> auto& { return p.contact_tolerance; }, Range::positive(), "m",
              "a clearance below this is contact");
  return table;
}

const ParameterTable<LocalObstacleMemoryParams>& local_obstacle_memory_parameters() {
  static const auto table =
      ParameterTable<LocalObstacleMemoryParams>()
          .number(
              "max_age", [](auto& p) -> auto& { return p.max_age; }, Range::positive(), "s",
              "a remembered obstacle point older than this is forgotten")
          .number(
              "max_distance", [](auto& p) -> auto& { return p.max_distance; }, Range::positive(), "m",
              "a remembered point farther than this from the laser is forgotten")
          .number(
              "cell_size", [](auto& p) -> auto& { return p.cell_size; }, Range::positive(), "m",
              "one older point is kept per square cell of this side")
          .number(
              "occlusion_margin", [](auto& p) -> auto& { return p.occlusion_margin; }, Range::positive(), "m",
              "a remembered point is kept only where a newer beam towards it returns from this much nearer")
          .whole(
              "max_points", [](auto& p) -> auto& { return p.max_points; }, Range::closed(1, 1000000),
              "the oldest points beyond this many are forgotten")
          .rule([](const LocalObstacleMemoryParams& p, std::string_view root) {
            if (!(p.cell_size * 500.0 >= p.max_distance)) {
              throw ConfigError(join_key(root, "cell_size"), "must be at least max_distance / 500 = " +
                                                                 format_number(p.max_distance / 500.0) + " m (got " +
                                                                 format_number(p.cell_size) + ")");
            }
          });
  return table;
}

const ParameterTable<SeenSpaceParams>& seen_space_parameters() {
  static const auto table =
      ParameterTable<SeenSpaceParams>()
          .number(
              "max_age", [](auto& p) -> auto& { return p.max_age; }, Range::positive(), "s",
              "a view of the laser older than this no longer counts as seen space")
          .number(
              "view_spacing", [](auto& p) -> auto& { return p.view_spacing; }, Range::positive(), "m",
              "a scan is kept as a view once the laser has moved this far from the last kept one")
          .number(
              "view_turn", [](auto& p) -> auto& { return p.view_turn; }, Range::positive(), "rad",
              "… or turned this much")
          .whole(
              "max_views", [](auto& p) -> auto& { return p.max_views; }, Range::closed(1, 10000),
              "the oldest views beyond this many are forgotten");
  return table;
}

const ParameterTable<ConstantVelocityNoise>& constant_velocity_noise_parameters() {
  static const auto table =
      ParameterTable<ConstantVelocityNoise>()
          .number(
              "acceleration_sigma", [](auto& p) -> auto& { return p.acceleration_sigma; }, Range::positive(), "m/s²",
              "white acceleration of a tracked obstacle (people start, stop and turn)")
          .number(
              "measurement_sigma", [](auto& p) -> auto& { return p.measurement_sigma; }, Range::positive(), "m",
              "of each coordinate of a cluster's centre as measured")
          .number(
              "initial_speed_sigma", [](auto& p) -> auto& { return p.initial_speed_sigma; }, Range::positive(),
              "m/s", "of each velocity coordinate of a new track");
  return table;
}

const ParameterTable<TrackingParams>& tracking_parameters() {
  static const auto table =
      ParameterTable<TrackingParams>()
          .number(
              "max_extent", [](auto& p) -> auto& { return p.max_extent; }, Range::positive(), "m",
              "a cluster reaching farther from its end points is structure (a wall), not tracked")
          .number(
              "gate", [](auto& p) -> auto& { return p.gate; }, Range::positive(), "1",
              "a cluster within this Mahalanobis distance of a track's prediction may be its")
          .number(
              "max_jump", [](auto& p) -> auto& { return p.max_jump; }, Range::positive(), "m",
              "… and within this distance")
          .whole(
              "confirm_hits", [](auto& p) -> auto& { return p.confirm_hits; }, Range::closed(1, 1000),
              "associations that confirm a track")
          .number(
              "retire_after", [](auto& p) -> auto& { return p.retire_after; }, Range::positive(), "s",
              "a track without an association for this long is retired")
          .number(
              "moving_speed", [](auto& p) -> auto& { return p.moving_speed; }, Range::positive(), "m/s",
              "a confirmed track faster than this is moving (static again under half of it)")
          .number(
              "moving_distance", [](auto& p) -> auto& { return p.moving_distance; }, Range::positive(), "m",
              "… once this far from where it was born or last stopped")
          .number(
              "coast_unseen", [](auto& p) -> auto& { return p.coast_unseen; }, Range::positive(), "s",
              "a moving track the laser cannot see (its blind sector, behind an obstacle) is predicted this long")
          .number(
              "free_space_lag", [](auto& p) -> auto& { return p.free_space_lag; }, Range::positive(), "s",
              "a track moves only where its returns lie in free space a scan this long before saw, or left it")
          .number(
              "free_space_margin", [](auto& p) -> auto& { return p.free_space_margin; }, Range::positive(), "m",
              "… by more than this")
          .include(
              "noise", [](auto& p) -> auto& { return p.noise; }, constant_velocity_noise_parameters());
  return table;
}

}  // namespace vsnav::laser
