#pragma once

// The avoidance task (THESIS §5): going round the dangerous obstacle, blended with the goal task by λ (eq. 2.12).
// It owns everything of the avoidance under way: the blender (one per avoidance, so that each starts afresh), the
// obstacle's closest boundary point (to find it again in the next scans), the way round, the straight-line rule,
// the reversal of an avoidance that makes no progress (a wall or another obstacle across its envelope), and the
// refusal of a passage too narrow for the robot and its margin: the avoidance goes round one side of the passage on
// its far side, then round the other, and when that way too is blocked or comes back to the same passage there is
// no way through (the mission fails with that reason). The
// navigator updates a copy and keeps it unless the tick ends in a safe stop: on stale obstacles nothing of the
// avoidance is decided.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/control/avoidance_blending.hpp"
#include "vsnav/geometry/path_error.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/laser/obstacle_boundary.hpp"
#include "vsnav/navigation/margin_slide.hpp"
#include "vsnav/navigation/narrow_passage.hpp"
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
  /// The robot faces against the way round (|α| > π/2 on ξ₀): the avoidance turned round and turns it.
  bool turning_round = false;
  /// Why there is no way through, when both ways round lead to a passage too narrow for the robot.
  std::optional<std::string> no_way_through;
};

class AvoidanceTask {
 public:
  /// `min_passage_width` [m]: a passage narrower than this is not entered: 2·(robot radius + safety.min_clearance).
  AvoidanceTask(const AvoidanceParams& params, double min_passage_width);

  /// One tick of the avoidance against the obstacles of `view` (which has a model).
  AvoidanceOutput update(const ObstacleView& view, const AvoidanceInputs& inputs);

  /// The robot was held for `duration` [s] (a safe stop): that time does not count as an avoidance without
  /// progress.
  void pause(double duration) { progress_stamp_ += duration; }

 private:
  std::optional<std::size_t> obstacle_to_avoid(const ObstacleView& view,
                                               const std::optional<std::size_t>& dangerous_obstacle) const;
  bool hands_over(const ObstacleView& view, const std::optional<std::size_t>& avoided,
                  const std::optional<std::size_t>& dangerous_obstacle) const;
  std::optional<std::size_t> enveloping_obstacle(const ObstacleView& view, std::size_t avoided) const;
  control::Circumnavigation way_round(const geometry::CubicBSpline& boundary, const geometry::Pose2& scan_T_robot,
                                      const std::optional<geometry::Pose2>& goal_T_robot) const;
  // The errors the avoidance regulates, on ξ₀ or on the middle line of a passage (its width [m] then), and a
  // passage ahead too narrow to enter when there is one (its middle is not followed).
  struct AvoidedErrors {
    laser::ObstacleBoundaryErrors errors;
    std::optional<double> passage_width;
    std::optional<NarrowPassage> too_narrow;
  };
  Command avoidance_command(const ObstacleView& view, std::size_t obstacle, const laser::ObstacleBoundaryErrors& errors,
                            control::Circumnavigation direction) const;
  void slide_along_margin(const ObstacleView& view, const AvoidedErrors& avoided, Command& command) const;
  void start(const AvoidanceInputs& inputs);
  void end();
  std::optional<std::string> watch_progress(const AvoidanceInputs& inputs, bool turning_round);
  void mark_progress(const AvoidanceInputs& inputs);
  std::string no_way_through() const;
  AvoidedErrors boundary_errors(const ObstacleView& view, std::size_t obstacle,
                                control::Circumnavigation direction) const;
  // A side of a refused passage: its point on the passage (scan frame), the way round it leaving the passage and
  // the heading that sets off in.
  struct PassageSide {
    Eigen::Vector2d point;
    control::Circumnavigation direction;
    Eigen::Vector2d heading;
  };
  std::vector<PassageSide> passage_sides(const ObstacleView& view, const NarrowPassage& passage,
                                         const AvoidanceInputs& inputs) const;
  std::optional<std::string> refuse(const ObstacleView& view, const NarrowPassage& passage,
                                    const AvoidanceInputs& inputs);
  void turn_round(control::Circumnavigation direction, const AvoidanceInputs& inputs);
  bool blocked_before(const ObstacleView& view, const geometry::CubicBSpline& boundary,
                      control::Circumnavigation direction) const;
  bool leads_into_refused(const ObstacleView& view, const geometry::CubicBSpline& boundary,
                          control::Circumnavigation direction) const;

  AvoidanceParams params_;
  laser::EnvelopeDistances envelopes_;
  std::optional<control::AvoidanceBlender> blender_;   // present while an avoidance is under way
  std::optional<Eigen::Vector2d> avoided_point_odom_;  // the obstacle's closest boundary point, odometry frame
  StraightLineRule straight_line_;
  // The way round of the next blender (a blocked avoidance, or one refused a passage, goes round another way), and
  // where and when the robot last made progress.
  std::optional<control::Circumnavigation> next_direction_;
  geometry::Pose2 progress_pose_;
  double progress_stamp_ = 0.0;
  bool turned_round_ = false;  // the avoidance under way goes the other way round after one was blocked
  double turned_without_moving_ = 0.0;  // [rad] the turns counted as progress since the robot last moved
  // The way round last blocked, the obstacle's point and the robot then (odometry frame): a new avoidance nearby
  // does not go that way again (blocked_before).
  struct BlockedWay {
    Eigen::Vector2d point_odom;
    Eigen::Vector2d robot_odom;
    control::Circumnavigation direction;
  };
  std::optional<BlockedWay> blocked_way_;
  double min_passage_width_;
  MarginSlideParams margin_slide_;
  // The last passage refused: its middle and the side gone round first (odometry frame), how many times the robot
  // came to it, and its width [m] as last measured.
  struct RefusedPassage {
    Eigen::Vector2d middle_odom;
    Eigen::Vector2d first_side_odom;
    int refusals = 0;
    double width = 0.0;
  };
  std::optional<RefusedPassage> refused_passage_;
};

}  // namespace vsnav::navigation
