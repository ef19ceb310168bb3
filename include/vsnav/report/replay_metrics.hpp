#pragma once

// metrics.json of `vsnav replay`: a recorded bag run through the navigator open loop. The robot moved as recorded,
// whatever the replayed navigator commanded, so what the replay judges is the navigator's side: its commands,
// behaviours, λ, how long the target was out of sight, its stops. Where the robot really was is known only when
// the bag has a ground truth (`vsnav run --bag` records one; a real robot's bag may have a motion-capture topic):
// then the path length and, with the goal, the final errors; with a scenario (its walls, obstacles and goal
// tolerance) also the clearance, collisions and the verdict. Keys shared with vsnav run's metrics.json
// (DESIGN.md) mean the same; what the replay cannot know is null.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/report/mission_metrics.hpp"
#include "vsnav/report/mission_record.hpp"

namespace vsnav::report {

/// What a replay knows beside its ticks.
struct ReplayFacts {
  std::string bag;                 //!< the bag's path
  std::string scenario;            //!< the scenario's name; empty: none given
  std::string final_state;         //!< the navigator's mission state at the end ("running", "reached", "failed")
  std::string failure_reason;      //!< the navigator's, empty when it did not fail
  int stops_for_recognition = 0;   //!< [1] the navigator's count
  bool ground_truth = false;       //!< the ticks' world_T_robot is the true pose (else the bag's odometry)
  std::optional<geometry::Pose2> world_T_goal;  //!< [m, m, rad] the true goal (the bag's or the scenario's)
  std::optional<double> goal_tolerance_m;       //!< [m] the scenario's: a stop farther from the goal fails
  bool clearance_known = false;    //!< the ticks' clearance is the true one (ground truth and a scenario)
  int recorded_commands = 0;       //!< recorded cmd_vel at the ticks' times
  double max_linear_difference_mps = 0.0;     //!< [m/s] largest |υ_replay − υ_recorded| over those
  double max_angular_difference_radps = 0.0;  //!< [rad/s] largest |ω_replay − ω_recorded| over those
};

struct ReplayMetrics {
  ReplayFacts facts;
  int ticks = 0;                        //!< [1] navigator ticks, one per image
  double duration_s = 0.0;              //!< [s] first image to last
  std::vector<BehaviorChange> behaviors;  //!< every change of behaviour, the first at t = 0
  double target_lost_s = 0.0;           //!< [s] target out of sight after it was first seen
  int reacquisitions = 0;               //!< [1] times tracked again after a loss
  double max_linear_mps = 0.0;          //!< [m/s] largest commanded υ
  double mean_linear_mps = 0.0;         //!< [m/s] commanded υ averaged over time
  double max_abs_angular_radps = 0.0;   //!< [rad/s] largest commanded |ω|
  double stopped_s = 0.0;               //!< [s] time with a zero command (υ = ω = 0)
  double max_lambda = 0.0;              //!< [1] largest weight of the avoidance task (THESIS §5)
  double avoiding_s = 0.0;              //!< [s] time with λ > 0
  double odometry_path_length_m = 0.0;  //!< [m] length of the path in the bag's odometry
  std::optional<double> path_length_m;            //!< [m] true path length (ground truth)
  std::optional<double> final_position_error_m;   //!< [m] last true position to the goal (ground truth, goal)
  std::optional<double> final_heading_error_deg;  //!< [deg] |last true heading − goal heading|, in [0, 180]
  std::optional<double> min_clearance_m;          //!< [m] least true gap to any surface (ground truth, scenario)
  std::optional<bool> collided;                   //!< the true clearance went to 0 (ground truth, scenario)
  /// The navigator stopped at the goal within the scenario's tolerance, without collision (ground truth, goal and
  /// scenario).
  std::optional<bool> success;
};

/// The metrics of replayed ticks (in time order, at least one): per tick the replayed command, behaviour, λ and
/// target state; world_T_robot the true pose when facts.ground_truth, world_T_robot_estimated the odometry's.
/// Throws InputError for no ticks.
ReplayMetrics compute_replay_metrics(std::span<const MissionTick> ticks, const ReplayFacts& facts);

/// metrics.json's text (2-space indented; unknown values null).
std::string replay_metrics_json(const ReplayMetrics& metrics);

/// Writes metrics.json; throws InputError when it cannot.
void write_replay_metrics(const ReplayMetrics& metrics, const std::filesystem::path& path);

}  // namespace vsnav::report
