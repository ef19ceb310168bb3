#pragma once

// The laser module's parameters, bound once (vsnav/parameter_table.hpp): the obstacle model's THESIS §4
// thresholds (`laser.*` of the navigator's configuration and of `vsnav laser --set`) and the collision
// prediction's (the navigator's `safety.prediction.*`) the local obstacle memory's (`safety.memory.*`) and the seen space's (`safety.seen_space.*`).

#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/laser/local_obstacle_memory.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/laser/obstacle_tracker.hpp"
#include "vsnav/laser/seen_space.hpp"
#include "vsnav/parameter_table.hpp"

namespace vsnav::laser {

const ParameterTable<IsolatedPointFilterParams>& isolated_point_filter_parameters();
const ParameterTable<SegmentationParams>& segmentation_parameters();
const ParameterTable<MergeParams>& merge_parameters();
const ParameterTable<PolygonalChainParams>& polygonal_chain_parameters();
const ParameterTable<ConvexChainParams>& convex_chain_parameters();
/// Every table above under its section (`filter`, `segmentation`, …) and `spline_method`.
const ParameterTable<ObstacleModelParams>& obstacle_model_parameters();
const ParameterTable<CollisionPredictionParams>& collision_prediction_parameters();
const ParameterTable<LocalObstacleMemoryParams>& local_obstacle_memory_parameters();
const ParameterTable<SeenSpaceParams>& seen_space_parameters();
const ParameterTable<ConstantVelocityNoise>& constant_velocity_noise_parameters();
/// The obstacle tracker's (the navigator's `tracking.*`), its filters' noise under `noise`.
const ParameterTable<TrackingParams>& tracking_parameters();

}  // namespace vsnav::laser
