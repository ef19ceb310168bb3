#pragma once

// Motion prediction (THESIS §4 step 4) against what the robot knows of its surroundings: the obstacles of the latest
// scan and the points of earlier ones it does not see now (LocalObstacleMemory), so that a motion into the blind
// sector, towards what the robot passed, is predicted to touch it too. The re-acquisition drives its arc only
// where this prediction finds the arc free.

#include <optional>

#include "vsnav/control/heading_controller.hpp"
#include "vsnav/laser/collision_prediction.hpp"
#include "vsnav/laser/point_groups.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"

namespace vsnav::navigation {

/// The first contact of `footprint` moved by `control` from the robot of `view` with a cluster of its model or a
/// remembered point. A remembered point stands for the cluster of the scan with a point within 0.5 m of it (the
/// same obstacle, part of it out of view now): its index is the contact's obstacle, whose boundary the avoidance
/// goes round. With no cluster that near, the obstacle is out of view, left to the safety guard, and the clusters
/// alone are predicted against. `buffer` holds the clusters and the memory together (reused tick after tick).
/// Needs `view.obstacles`; throws as laser::predict_collision.
std::optional<laser::PredictedContact> predict_contact(const ObstacleView& view, const laser::ControlFunction& control,
                                                       const laser::Footprint& footprint,
                                                       const laser::CollisionPredictionParams& params,
                                                       laser::PointGroups& buffer);

/// The re-acquisition turn (THESIS §7) `heading` as its arc where the arc, held, touches nothing that
/// predict_contact knows of within `params.horizon`; else the same turn rate with the linear speed scaled by the
/// time to that contact over the horizon, on the spot (as in the thesis) where the contact is now.
Command reacquisition_command(const control::HeadingCommand& heading, const ObstacleView& view,
                              const laser::Footprint& footprint, const laser::CollisionPredictionParams& params,
                              laser::PointGroups& buffer);

}  // namespace vsnav::navigation
