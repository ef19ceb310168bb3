#pragma once

// The obstacle-avoidance simulations of THESIS §5 (Figs. 2.16 and 2.18): the unicycle follows a straight
// line (the goal task) and goes round an obstacle on it, either by following the envelope ξ₀ of its
// B-spline boundary or by the potential field, blended with the goal task by λ (direct or smooth
// switching). The boundary is a geometry::CubicBSpline through given points, as in the thesis's own
// simulation; the errors on the envelope are computed from it as THESIS §5 states.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "vsnav/control/avoidance_blending.hpp"
#include "vsnav/control/path_following.hpp"
#include "vsnav/control/potential_field.hpp"
#include "vsnav/control/unicycle.hpp"
#include "vsnav/geometry/pose2.hpp"

namespace vsnav::experiments {

enum class AvoidanceMethod {
  path_following,   //!< follow ξ₀ (eq. 2.11 on eq. 2.10's errors)
  potential_field,  //!< repulsion of eqs. 2.16–2.19
};

/// One run. The defaults are the reference simulation of THESIS §5 read as the thesis draws it: the line
/// x = 0 followed towards +y, the obstacle centred on it at the origin, the robot starting 3 m before it
/// on the line and heading at it (the thesis writes "(−3, 0)", the offset along the line).
struct AvoidanceScenario {
  Eigen::Vector2d line_point{0.0, 0.0};      //!< [m] a point of the line to follow
  Eigen::Vector2d line_direction{0.0, 1.0};  //!< direction of travel along the line (any length)
  /// [m] the obstacle boundary's interpolation points, THESIS §5's four. The boundary is the natural spline
  /// through them; the obstacle is what it encloses with the chord from its last point to its first
  /// (contact and clearance are measured to that closed outline).
  std::vector<Eigen::Vector2d> boundary_points{{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}};
  /// The way round when the obstacle is met head-on (no side is nearer the goal): THESIS Fig. 2.16 goes
  /// round the spline's closed side, which from this start is counter-clockwise.
  control::Circumnavigation tie_direction = control::Circumnavigation::counter_clockwise;
  geometry::Pose2 start{0.0, -3.0, 1.5707963267948966};  //!< [m, m, rad] heading +y, at the obstacle
  double linear_velocity = 0.2;  //!< υ [m/s] (THESIS §9)
  double sample_time = 0.1;      //!< T_s [s] (THESIS §9)
  double duration = 120.0;       //!< [s] simulated time (24 m of travel at 0.2 m/s)
  double robot_radius = 0.3;     //!< [m] contact when the boundary is closer than this to the robot's centre
  AvoidanceMethod method = AvoidanceMethod::path_following;
  control::SwitchingMode switching = control::SwitchingMode::smooth;
  /// [s] horizon of the motion prediction that times a direct switch (docs/control.md); 0 switches at d₀
  /// only, as eq. 2.13 alone does.
  double prediction_horizon = 3.0;
  double release_step = 0.02;  //!< [1] λ decrease per step after escape (smooth switching, AvoidanceBlender)
  control::AvoidanceEnvelopes envelopes;          //!< d₀, d₊
  control::PathFollowingGains line_gains{1.0};     //!< k of the goal task (line following)
  control::PathFollowingGains envelope_gains{4.0}; //!< k of the envelope following (docs/control.md: chosen by sweep)
  control::PotentialFieldGains potential_field;    //!< k₁, k₂, k_υ, k_ω, D_x
  control::VelocityLimits limits;                  //!< what the base accepts
};

/// Throws ConfigError for a parameter out of range (the key names the field).
void validate(const AvoidanceScenario& scenario);

/// Everything one sampling instant used and decided.
struct AvoidanceSample {
  double t = 0.0;                //!< [s]
  geometry::Pose2 pose;          //!< world_T_robot
  geometry::PathError line;      //!< (δ, α, χ) of the goal task (the line)
  geometry::PathError envelope;  //!< (δ, α, χ) on ξ₀ in the direction of travel round the obstacle
  double obstacle_distance = 0.0;  //!< |δ_obs| [m] to the boundary curve
  double clearance = 0.0;          //!< [m] distance from the robot's centre to the closed obstacle outline
  double lambda = 0.0;             //!< [1]
  bool escaped = false;
  geometry::UnicycleVelocity goal;       //!< q̇_go
  geometry::UnicycleVelocity avoidance;  //!< q̇_co
  geometry::UnicycleVelocity applied;    //!< the blended command after the velocity limits
};

struct AvoidanceSummary {
  double min_clearance_m = 0.0;        //!< smallest clearance over the run
  double final_lateral_error_m = 0.0;  //!< |δ| to the line at the end
  double max_abs_omega = 0.0;          //!< [rad/s] largest |ω| applied
  double max_lambda_step = 0.0;        //!< largest |λ_k − λ_{k−1}|
  bool collided = false;               //!< the clearance fell below the robot radius
  bool went_round = false;             //!< the robot passed the obstacle (beyond it along the line)
  std::string direction;               //!< "clockwise" / "counter-clockwise" / "none"
};

struct AvoidanceRun {
  std::vector<AvoidanceSample> samples;
  AvoidanceSummary summary;
};

AvoidanceRun simulate_avoidance(const AvoidanceScenario& scenario);

}  // namespace vsnav::experiments
