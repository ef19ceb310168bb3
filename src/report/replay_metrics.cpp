#include "vsnav/report/replay_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "vsnav/error.hpp"
#include "vsnav/version.hpp"
#include "text_file.hpp"

namespace vsnav::report {

namespace {

using Json = nlohmann::ordered_json;

template <typename T>
Json optional_value(const std::optional<T>& value) {
  return value ? Json(*value) : Json(nullptr);
}

}  // namespace

ReplayMetrics compute_replay_metrics(std::span<const MissionTick> ticks, const ReplayFacts& facts) {
  if (ticks.empty()) {
    throw InputError("compute_replay_metrics: a replay needs at least one tick");
  }
  // What vsnav run's metrics compute the same way: behaviours, time out of sight, re-acquisitions, and from the
  // poses (true ones only with a ground truth) the path length and the final errors.
  MissionVerdict verdict;
  verdict.stops_for_recognition = facts.stops_for_recognition;
  const MissionMetrics shared = compute_mission_metrics(ticks, facts.world_T_goal.value_or(geometry::Pose2{}), verdict);

  ReplayMetrics m;
  m.facts = facts;
  m.ticks = static_cast<int>(ticks.size());
  m.duration_s = ticks.back().t - ticks.front().t;
  m.behaviors = shared.behaviors;
  m.target_lost_s = shared.target_lost_s;
  m.reacquisitions = shared.reacquisitions;
  double linear_integral = 0.0;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const MissionTick& tick = ticks[i];
    m.max_linear_mps = std::max(m.max_linear_mps, tick.v);
    m.max_abs_angular_radps = std::max(m.max_abs_angular_radps, std::abs(tick.omega));
    m.max_lambda = std::max(m.max_lambda, tick.lambda);
    if (i == 0) {
      continue;
    }
    // A tick's command holds until the next tick (the base applies it that long).
    const MissionTick& previous = ticks[i - 1];
    const double dt = tick.t - previous.t;
    linear_integral += previous.v * dt;
    if (previous.v == 0.0 && previous.omega == 0.0) {
      m.stopped_s += dt;
    }
    if (previous.lambda > 0.0) {
      m.avoiding_s += dt;
    }
    m.odometry_path_length_m +=
        (tick.world_T_robot_estimated.translation() - previous.world_T_robot_estimated.translation()).norm();
  }
  m.mean_linear_mps = m.duration_s > 0.0 ? linear_integral / m.duration_s : 0.0;
  if (facts.ground_truth) {
    m.path_length_m = shared.path_length_m;
    if (facts.world_T_goal) {
      m.final_position_error_m = shared.final_position_error_m;
      m.final_heading_error_deg = shared.final_heading_error_deg;
    }
  }
  if (facts.ground_truth && facts.clearance_known) {
    m.min_clearance_m = shared.min_clearance_m;
    m.collided = shared.min_clearance_m <= 0.0;
    if (m.final_position_error_m && facts.goal_tolerance_m) {
      m.success = facts.final_state == "reached" && !*m.collided && *m.final_position_error_m <= *facts.goal_tolerance_m;
    }
  }
  return m;
}

std::string replay_metrics_json(const ReplayMetrics& m) {
  Json behaviors = Json::array();
  for (const BehaviorChange& change : m.behaviors) {
    behaviors.push_back({{"t", change.t}, {"name", change.name}});
  }
  const ReplayFacts& f = m.facts;
  const Json json = {
      {"source", "replay"},
      {"bag", f.bag},
      {"scenario", f.scenario.empty() ? Json(nullptr) : Json(f.scenario)},
      {"version", std::string(vsnav::version)},
      {"ticks", m.ticks},
      {"duration_s", m.duration_s},
      {"final_state", f.final_state},
      {"failure_reason", f.failure_reason.empty() ? Json(nullptr) : Json(f.failure_reason)},
      {"behaviors", behaviors},
      {"target_lost_s", m.target_lost_s},
      {"reacquisitions", m.reacquisitions},
      {"stops_for_recognition", f.stops_for_recognition},
      {"max_linear_mps", m.max_linear_mps},
      {"mean_linear_mps", m.mean_linear_mps},
      {"max_abs_angular_radps", m.max_abs_angular_radps},
      {"stopped_s", m.stopped_s},
      {"max_lambda", m.max_lambda},
      {"avoiding_s", m.avoiding_s},
      {"odometry_path_length_m", m.odometry_path_length_m},
      {"recorded_commands", f.recorded_commands},
      {"max_linear_difference_mps", f.max_linear_difference_mps},
      {"max_angular_difference_radps", f.max_angular_difference_radps},
      {"ground_truth", f.ground_truth},
      {"path_length_m", optional_value(m.path_length_m)},
      {"final_position_error_m", optional_value(m.final_position_error_m)},
      {"final_heading_error_deg", optional_value(m.final_heading_error_deg)},
      {"min_clearance_m", optional_value(m.min_clearance_m)},
      {"collided", optional_value(m.collided)},
      {"success", optional_value(m.success)},
  };
  return json.dump(2) + "\n";
}

void write_replay_metrics(const ReplayMetrics& metrics, const std::filesystem::path& path) {
  write_text_file(path, replay_metrics_json(metrics));
}

}  // namespace vsnav::report
