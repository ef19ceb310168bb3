#pragma once

// The end of a docking: the last half metre to the goal pose, lateral offset included. A unicycle cannot move
// sideways, so an offset y from the goal's axis (the line through the goal along its heading) is removed only by
// driving along that axis. The approach law brings the robot to a staging pose on the axis, staging_distance
// behind the goal; from near it (or from anywhere closer to the goal) the robot follows the axis towards the goal,
// heading off it by θ_ref = −atan(y/L), which makes y decay as e^(−d/L) over the distance d driven; L is long
// and the bound on θ_ref small because the visual estimate's sideways error grows with the robot's heading off
// the goal's (a steeper, shorter funnel was tried: 19 % of its runs gave up on an offset the estimate could not
// settle). When the distance left cannot remove the offset, the robot backs away along the axis until it can (at
// least 2 L, or as far as it can go), then comes in again (a parallel-parking manoeuvre); a back-off held short
// (by a guard that will not back into space the laser has not seen, by something behind) makes the next one go
// forwards through the goal to beyond it (within the corridor the approach drives in), from where the robot comes
// in backwards; a back-off slowed to a crawl ends there, while the robot still moves; the views near the goal
// say where it is (navigation::TargetMemoryParams::trusted_view_shift), backing off carries their estimate. At the
// goal's position it turns on the spot to the goal heading. It stops once it has arrived (the offset along the axis
// within a quarter of the position tolerance) with the position and the heading within their tolerances.
//
// Everything is in the goal frame: the robot at (x, y) with heading θ, the goal at the origin facing +x (the
// robot's frame at the desired pose, from the visual estimate). The poster stays ahead: the heading never leaves
// the axis by more than max_approach_angle.

#include <optional>
#include <string>
#include <string_view>

#include "vsnav/control/servo_law.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/geometry/unicycle_velocity.hpp"

namespace vsnav::control {

struct FinalApproachParams {
  double staging_distance = 0.5;    //!< [m] the staging pose is this far behind the goal on its axis, > 0
  double staging_radius = 0.2;      //!< [m] the final approach takes over this close to the staging pose or the axis, > 0
  double lateral_length = 0.1;      //!< L [m]: the offset decays as e^(−d/L) over the distance d driven, > 0
  double max_approach_angle = 0.35; //!< [rad] bound on the heading off the axis (≈ 20°), in (0, π/2)
  double heading_gain = 3.0;        //!< [1/s] ω = −k (θ − θ_ref), > 0
  double speed_gain = 0.5;          //!< [1/s] υ = γ |x| towards the goal …, > 0
  double min_speed = 0.03;          //!< [m/s] … at least this until the last centimetre (then |x| / 0.2 s), > 0
  double back_off_speed = 0.1;      //!< [m/s] the speed backing away, > 0
  /// back-offs before the approach gives up, ≥ 1; one whose offset to the side is under ¾ of the last back-off's
  /// does not count (the pass before it made progress)
  int max_back_offs = 4;
  double timeout = 60.0;            //!< [s] driving the robot this long without arriving, it gives up, > 0
  /// [m] motion prediction grows the body by this (at most safety.prediction_margin) while the robot docks (within
  /// staging_distance + 2 staging_radius of the goal, or the approach driving, navigation::GoalTask::docking):
  /// along the goal's axis at docking speeds the guard's margin keeps the robot clear, and the wider margin made a
  /// wall 0.4 m beside the goal a dangerous obstacle that the avoidance took the robot away from, over and over, ≥ 0
  double prediction_margin = 0.03;
};

/// Throws ConfigError naming the first field out of its range; `key_path` prefixes the names.
void validate(const FinalApproachParams& params, const std::string& key_path = "servo.final_approach");

enum class FinalApproachPhase {
  approach,  //!< driving along the axis to the goal
  /// driving away from the goal along the axis, to have the distance that removes the offset: behind it, or, once
  /// a back-off was held short, through it to beyond it (and back behind it once one beyond is held short)
  back_off,
  turn,      //!< at the goal's position, turning on the spot to the goal heading
  reached,   //!< arrived within both tolerances: the command is zero
  given_up,  //!< max_back_offs used up, or the timeout passed: the command is zero
};

std::string_view to_string(FinalApproachPhase phase);

/// The staging pose's frame: the robot at `goal_T_robot` seen from the staging pose.
geometry::Pose2 staging_T_robot(const geometry::Pose2& goal_T_robot, const FinalApproachParams& params);

/// Whether the final approach drives the robot at `goal_T_robot`: within staging_radius of the staging pose or of
/// the axis between it and the goal, and, once `approaching`, until it is twice as far (an avoidance took it away;
/// a robot far beside the goal cannot back off along the axis through space it has seen).
bool final_approach_drives(const geometry::Pose2& goal_T_robot, bool approaching, const FinalApproachParams& params);

/// The lateral offset [m] left of `lateral` when the robot, `distance` [m] from the goal along its axis, has driven
/// to it (0 or less: |lateral|), steering by θ_ref bounded by max_approach_angle.
double offset_on_arrival(double lateral, double distance, const FinalApproachParams& params);

/// State: the phase, the back-offs made and when the approach took over.
class FinalApproach {
 public:
  /// The tolerances are `law.goal`'s, the speed bounds `law`'s max_linear_velocity and max_angular_velocity;
  /// `key_path` is where both sit in the configuration (for the failure's message). Throws ConfigError for
  /// invalid parameters.
  FinalApproach(const FinalApproachParams& params, const ServoLawParams& law, std::string key_path = "servo");

  /// This tick's command for the robot at `goal_T_robot` at time `stamp` [s]; advances the phase.
  geometry::UnicycleVelocity update(const geometry::Pose2& goal_T_robot, double stamp);

  /// This tick's command while something else drives the robot (an avoidance): reached if the robot is within
  /// the tolerances (whoever brought it there), else back to the approach phase (from an arrival too: the robot may
  /// be taken off it), the back-off in progress, if any, given up without counting; the clock stops.
  geometry::UnicycleVelocity hold(const geometry::Pose2& goal_T_robot, double stamp);

  /// Back to the approach phase (the robot left the approach's radius); the back-offs and the clock go on.
  void interrupt() { phase_ = FinalApproachPhase::approach; }

  FinalApproachPhase phase() const { return phase_; }
  /// The back-offs counted against max_back_offs.
  int back_offs() const { return back_offs_; }
  /// Why the approach gave up (empty unless phase() is given_up).
  const std::string& failure() const { return failure_; }

 private:
  // The phase for this pose: arrival, turn, back-off or approach, or given up.
  void advance(const geometry::Pose2& goal_T_robot, double stamp);
  // The command of the phase.
  geometry::UnicycleVelocity command(const geometry::Pose2& goal_T_robot) const;
  // Arrived at the goal's position (`turning`: the turn on the spot, which keeps it within the tolerance) …
  bool at_position(const geometry::Pose2& goal_T_robot, bool turning) const;
  // … and at its heading, within the tolerances.
  bool heading_within(const geometry::Pose2& goal_T_robot) const;
  // Follows the axis in direction `direction` (+1 forward, −1 backward) at most at `speed`.
  geometry::UnicycleVelocity along_axis(const geometry::Pose2& goal_T_robot, int direction, double speed) const;
  void give_up(const geometry::Pose2& goal_T_robot, std::string why);

  FinalApproachParams params_;
  ServoLawParams law_;
  std::string key_path_;
  FinalApproachPhase phase_ = FinalApproachPhase::approach;
  int back_offs_ = 0;
  double started_ = -1.0;  // [s] stamp of the first update, < 0 before it
  double last_stamp_ = 0.0;  // [s] of the last update or hold
  double held_ = 0.0;        // [s] time held since started_
  std::optional<double> last_back_off_lateral_;  // [m] the offset to the side when the last back-off began
  int back_off_direction_ = -1;       // −1: back-offs go behind the goal, +1: through it, beyond it
  double back_off_mark_out_ = 0.0;    // [m] how far beyond the goal the back-off last made progress …
  double back_off_mark_stamp_ = 0.0;  // [s] … and when
  std::string failure_;
};

}  // namespace vsnav::control
