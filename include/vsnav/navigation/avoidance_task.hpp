#pragma once

// The avoidance task (THESIS §5): going round the dangerous obstacle, blended with the goal task by λ (eq. 2.12).
// It owns everything of the avoidance under way: the blender (one per avoidance, so that each starts afresh), the
// obstacle's closest boundary point (to find it again in the next scans), the way round, the straight-line rule,
// and the reversal of an avoidance that makes no progress (a wall or another obstacle across its envelope). The
// navigator updates a copy and keeps it unless the tick ends in a safe stop: on stale obstacles nothing of the
// avoidance is decided.

#include <Eigen/Core>
#include <optional>

#include "vsnav/control/avoidance_blending.hpp"
#include "vsnav/geometry/path_error.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/obstacle_boundary.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/obstacle_sensing.hpp"
#include "vsnav/navigation/sensor_frame.hpp"
#include "vsnav/navigation/straight_line_rule.hpp"

namespace vsnav::navigation {

/// What the rest of the tick tells the avoidance.
struct AvoidanceInputs {
  double stamp = 0.0;            //!< [s] the tick's time
  geometry::Pose2 odom_T_robot;  //!< the robot now
  /// The obstacle motion prediction finds the goal task's path touching first (THESIS §4 step 4).
  std::optional<std::size_t> dangerous_obstacle;
  std::optional<geometry::Pose2> goal_T_robot;  //!< the goal as estimated (the way round, the straight line)
  double goal_angular = 0.0;                    //!< ω_go [rad/s], for the escape condition (eq. 2.15)
};

struct AvoidanceOutput {
  double lambda = 0.0;    //!< [1] λ of eq. 2.12
  bool avoiding = false;  //!< an avoidance is under way
  Command command;        //!< q̇_co (zero when not avoiding)
  /// About the obstacle gone round on this tick, when there is one: (δ, α, χ) on its envelope ξ₀ (eq. 2.10), the
  /// distance |δ_obs| [m] to its boundary, its index in the obstacle model and the way round.
  std::optional<geometry::PathError> path_error;
  std::optional<double> obstacle_distance;
  std::optional<std::size_t> obstacle;
  bool clockwise = false;
};

class AvoidanceTask {
 public:
  explicit AvoidanceTask(const AvoidanceParams& params);

  /// One tick of the avoidance against the obstacles of `view` (which has a model).
  AvoidanceOutput update(const ObstacleView& view, const AvoidanceInputs& inputs);

  /// The robot was held for `duration` [s] (a safe stop): that time does not count as an avoidance without
  /// progress.
  void pause(double duration) { progress_stamp_ += duration; }

 private:
  std::optional<std::size_t> obstacle_to_avoid(const ObstacleView& view,
                                               const std::optional<std::size_t>& dangerous_obstacle) const;
  control::Circumnavigation way_round(const geometry::CubicBSpline& boundary, const geometry::Pose2& scan_T_robot,
                                      const std::optional<geometry::Pose2>& goal_T_robot) const;
  Command avoidance_command(const ObstacleView& view, std::size_t obstacle, const laser::ObstacleBoundaryErrors& errors,
                            control::Circumnavigation direction) const;
  void start(const AvoidanceInputs& inputs);
  void end();
  void watch_progress(const AvoidanceInputs& inputs);
  laser::ObstacleBoundaryErrors boundary_errors(const ObstacleView& view, std::size_t obstacle,
                                                control::Circumnavigation direction) const;

  AvoidanceParams params_;
  laser::EnvelopeDistances envelopes_;
  std::optional<control::AvoidanceBlender> blender_;   // present while an avoidance is under way
  std::optional<Eigen::Vector2d> avoided_point_odom_;  // the obstacle's closest boundary point, odometry frame
  StraightLineRule straight_line_;
  // A blocked avoidance goes round the other way: the way round of the next blender, and where and when the robot
  // last made progress.
  std::optional<control::Circumnavigation> reversed_direction_;
  Eigen::Vector2d progress_point_ = Eigen::Vector2d::Zero();
  double progress_stamp_ = 0.0;
};

}  // namespace vsnav::navigation
