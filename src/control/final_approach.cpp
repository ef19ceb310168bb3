#include "vsnav/control/final_approach.hpp"

#include <algorithm>
#include <cmath>

#include "vsnav/control/control_parameters.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav::control {

namespace {

// [1] of the position tolerance: the robot has arrived with its offset along the axis below this share, so that
// it stops near the goal rather than at the edge of the tolerance.
constexpr double kArrivalShare = 0.25;
// [1] of the position tolerance: a lateral offset that would be left larger than this on arrival starts a
// back-off, which ends once the offset left would be below kBackedOffShare (hysteresis against the estimate's
// noise).
constexpr double kBackOffShare = 0.9;
constexpr double kBackedOffShare = 0.2;
// [s] in the last centimetres the speed is |x| over this, so that the robot does not step past the goal.
constexpr double kFinalTimeConstant = 0.2;
// [L] a back-off takes the robot at least this far from the goal, behind it or beyond it.
constexpr double kMinBackOff = 2.0;
// [1] a back-off that has not gained this share of what back_off_speed would in kBackOffStall [s] has stalled: it
// ends there: a guard slowing the robot to a crawl near what holds it stalls it as much as a stop, and ending while
// it still moves at 0.4 of back_off_speed leaves the robot no time standing before it comes in.
constexpr double kBackOffProgressShare = 0.4;
constexpr double kBackOffStall = 0.5;
// [1] a back-off whose offset to the side is under this share of the last one's follows a pass that made progress.
constexpr double kProgressShare = 0.75;
// [m] the step of offset_on_arrival's integration.
constexpr double kArrivalStep = 0.005;

// [m] how far the corridor of final_approach_drives reaches either side of the axis and beyond the goal.
double corridor_width(bool approaching, const FinalApproachParams& params) {
  return (approaching ? 2.0 : 1.0) * params.staging_radius;
}

std::string centimetres(double metres) { return format_number(std::round(metres * 1e4) / 1e2) + " cm"; }
std::string degrees(double radians) { return format_number(std::round(geometry::rad_to_deg(radians) * 100) / 100) + "°"; }

}  // namespace

void validate(const FinalApproachParams& params, const std::string& key_path) {
  final_approach_parameters().validate(params, key_path);
}

std::string_view to_string(FinalApproachPhase phase) {
  switch (phase) {
    case FinalApproachPhase::approach:
      return "approach";
    case FinalApproachPhase::back_off:
      return "back-off";
    case FinalApproachPhase::turn:
      return "turn";
    case FinalApproachPhase::reached:
      return "reached";
    case FinalApproachPhase::given_up:
      return "given-up";
  }
  return "unknown";
}

geometry::Pose2 staging_T_robot(const geometry::Pose2& goal_T_robot, const FinalApproachParams& params) {
  return {goal_T_robot.x + params.staging_distance, goal_T_robot.y, goal_T_robot.theta};
}

bool final_approach_drives(const geometry::Pose2& goal_T_robot, bool approaching, const FinalApproachParams& params) {
  // The corridor along the axis from behind the staging pose to the goal, as wide as the staging radius either
  // side (twice that once approaching); beside it the goal-reaching law brings the robot back to the staging pose.
  const double width = corridor_width(approaching, params);
  const bool in_corridor = std::abs(goal_T_robot.y) < width && goal_T_robot.x < width &&
                           goal_T_robot.x > -(params.staging_distance + width);
  return in_corridor || staging_T_robot(goal_T_robot, params).translation().norm() < params.staging_radius;
}

double offset_on_arrival(double lateral, double distance, const FinalApproachParams& params) {
  // dy/ds = −sin θ_ref with the robot on its reference heading, integrated in steps of kArrivalStep.
  double offset = std::abs(lateral);
  for (double left = distance; left > 0.0 && offset > 0.0; left -= kArrivalStep) {
    const double step = std::min(kArrivalStep, left);
    const double heading = std::min(std::atan(offset / params.lateral_length), params.max_approach_angle);
    offset = std::max(0.0, offset - step * std::sin(heading));
  }
  return offset;
}

FinalApproach::FinalApproach(const FinalApproachParams& params, const ServoLawParams& law, std::string key_path)
    : params_(params), law_(law), key_path_(std::move(key_path)) {
  validate(params_, join_key(key_path_, "final_approach"));
  control::validate(law_, key_path_);
}

geometry::UnicycleVelocity FinalApproach::update(const geometry::Pose2& goal_T_robot, double stamp) {
  advance(goal_T_robot, stamp);
  last_stamp_ = stamp;
  return command(goal_T_robot);
}

geometry::UnicycleVelocity FinalApproach::hold(const geometry::Pose2& goal_T_robot, double stamp) {
  if (phase_ == FinalApproachPhase::given_up) {
    return {};
  }
  if (started_ >= 0.0) {
    held_ += stamp - last_stamp_;
  }
  last_stamp_ = stamp;
  const bool arrived = at_position(goal_T_robot, false) && heading_within(goal_T_robot);
  phase_ = arrived ? FinalApproachPhase::reached : FinalApproachPhase::approach;
  return command(goal_T_robot);
}

bool FinalApproach::at_position(const geometry::Pose2& goal_T_robot, bool turning) const {
  // The offset along the axis within the aim; while turning, anywhere within the tolerance.
  const double tolerance = law_.goal.position_tolerance;
  return std::hypot(goal_T_robot.x, goal_T_robot.y) < tolerance &&
         (std::abs(goal_T_robot.x) < kArrivalShare * tolerance || turning);
}

bool FinalApproach::heading_within(const geometry::Pose2& goal_T_robot) const {
  return std::abs(geometry::wrap_angle(goal_T_robot.theta)) < law_.goal.heading_tolerance;
}

geometry::UnicycleVelocity FinalApproach::command(const geometry::Pose2& goal_T_robot) const {
  switch (phase_) {
    case FinalApproachPhase::approach: {
      const double distance = std::abs(goal_T_robot.x);
      const double speed = std::max(params_.speed_gain * distance, std::min(params_.min_speed, distance / kFinalTimeConstant));
      return along_axis(goal_T_robot, goal_T_robot.x < 0.0 ? 1 : -1, speed);
    }
    case FinalApproachPhase::back_off:
      return along_axis(goal_T_robot, back_off_direction_, params_.back_off_speed);
    case FinalApproachPhase::turn: {
      const double heading = geometry::wrap_angle(goal_T_robot.theta);
      return {0.0, std::clamp(-params_.heading_gain * heading, -law_.max_angular_velocity, law_.max_angular_velocity)};
    }
    case FinalApproachPhase::reached:
    case FinalApproachPhase::given_up:
      break;
  }
  return {};
}

void FinalApproach::advance(const geometry::Pose2& goal_T_robot, double stamp) {
  if (phase_ == FinalApproachPhase::reached || phase_ == FinalApproachPhase::given_up) {
    return;
  }
  if (started_ < 0.0) {
    started_ = stamp;
  }
  const GoalReachingGains& tolerance = law_.goal;
  const double x = goal_T_robot.x;
  const double lateral = std::abs(goal_T_robot.y);
  const double aim = kArrivalShare * tolerance.position_tolerance;
  const bool arrived_at_position = at_position(goal_T_robot, phase_ == FinalApproachPhase::turn);
  if (arrived_at_position && heading_within(goal_T_robot)) {
    phase_ = FinalApproachPhase::reached;
    return;
  }
  if (stamp - started_ - held_ > params_.timeout) {
    give_up(goal_T_robot, "it had not arrived after " + format_number(params_.timeout) + " s of driving it (" +
                              join_key(key_path_, "final_approach.timeout") + ")");
    return;
  }
  if (arrived_at_position) {
    phase_ = FinalApproachPhase::turn;
    return;
  }
  if (phase_ == FinalApproachPhase::back_off) {
    // Far enough from the goal once the offset left on arrival is small, one L kept for turning onto the axis,
    // and at least 2 L from it: the estimate's error changes from one view to the next by up to a centimetre
    // sideways, and a pass from there weighs many views. Or as far as the robot can go (a guard or an obstacle
    // holds it; beyond the goal, one L short of the end of the corridor the approach drives in, which the
    // goal-reaching law would turn the robot round from): the next back-off goes the other way.
    const double out = back_off_direction_ * x;  // [m] beyond the goal in the back-off's direction
    const double run_in = out - params_.lateral_length;
    const double left_on_arrival = offset_on_arrival(lateral, run_in, params_);
    const bool far_enough = out >= kMinBackOff * params_.lateral_length &&
                            left_on_arrival <= kBackedOffShare * tolerance.position_tolerance;
    if (out > back_off_mark_out_ + kBackOffProgressShare * params_.back_off_speed * kBackOffStall) {
      back_off_mark_out_ = out;
      back_off_mark_stamp_ = stamp;
    }
    const bool stalled = stamp - back_off_mark_stamp_ > kBackOffStall ||
                         x > corridor_width(true, params_) - params_.lateral_length;
    if (far_enough || stalled) {
      back_off_direction_ = far_enough ? back_off_direction_ : -back_off_direction_;
      phase_ = FinalApproachPhase::approach;
    }
    return;
  }
  // Backing off is for the last 2 L: farther out the robot comes in at the bound, which leaves less to remove.
  const bool near = std::abs(x) < kMinBackOff * params_.lateral_length;
  if (near && offset_on_arrival(lateral, std::abs(x) - aim, params_) > kBackOffShare * tolerance.position_tolerance) {
    // A pass that brought the offset under kProgressShare of the last back-off's is progress (a back-off held
    // short of its distance, say), not counted.
    const bool progress = last_back_off_lateral_ && lateral < kProgressShare * *last_back_off_lateral_;
    if (!progress && back_offs_ == params_.max_back_offs) {
      give_up(goal_T_robot, "the distance left could not remove its offset to the side after " +
                                std::to_string(back_offs_) + " back-offs (" +
                                join_key(key_path_, "final_approach.max_back_offs") + ")");
      return;
    }
    back_offs_ += progress ? 0 : 1;
    last_back_off_lateral_ = lateral;
    phase_ = FinalApproachPhase::back_off;
    back_off_mark_out_ = back_off_direction_ * x;
    back_off_mark_stamp_ = stamp;
    return;
  }
  phase_ = FinalApproachPhase::approach;
}

geometry::UnicycleVelocity FinalApproach::along_axis(const geometry::Pose2& goal_T_robot, int direction,
                                                     double speed) const {
  // Coming in (forward from behind the goal, backward from beyond it), the heading off the axis that removes the
  // offset over the distance left; going away, along the axis, so that the robot is ready to come in when it has
  // gone far enough.
  const double reference =
      direction * goal_T_robot.x < 0.0
          ? std::clamp(-direction * std::atan(goal_T_robot.y / params_.lateral_length), -params_.max_approach_angle,
                       params_.max_approach_angle)
          : 0.0;
  const double heading_error = geometry::wrap_angle(goal_T_robot.theta - reference);
  const double angular =
      std::clamp(-params_.heading_gain * heading_error, -law_.max_angular_velocity, law_.max_angular_velocity);
  // Along the axis only as far as the heading is: a robot turned across it turns first.
  const double linear = direction * std::min(speed, law_.max_linear_velocity) * std::max(0.0, std::cos(heading_error));
  return {linear, angular};
}

void FinalApproach::give_up(const geometry::Pose2& goal_T_robot, std::string why) {
  phase_ = FinalApproachPhase::given_up;
  const GoalReachingGains& tolerance = law_.goal;
  failure_ = "the final approach could not bring the robot within " + centimetres(tolerance.position_tolerance) +
             " (" + join_key(key_path_, "goal.position_tolerance") + ") and " + degrees(tolerance.heading_tolerance) +
             " (" + join_key(key_path_, "goal.heading_tolerance") + ") of the goal: " + std::move(why) +
             "; the estimate put it " + centimetres(std::hypot(goal_T_robot.x, goal_T_robot.y)) + " from the goal (" +
             centimetres(std::abs(goal_T_robot.y)) + " to the side) and " +
             degrees(std::abs(geometry::wrap_angle(goal_T_robot.theta))) + " off its heading";
}

}  // namespace vsnav::control
