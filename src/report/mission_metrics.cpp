#include "vsnav/report/mission_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/version.hpp"
#include "text_file.hpp"

namespace vsnav::report {

namespace {

using Json = nlohmann::ordered_json;

Json optional_number(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? Json(*value) : Json(nullptr);
}

// The entry `key` of `object`, converted to T; InputError naming the key when it is missing or mistyped.
template <typename T>
T required(const Json& object, const char* key) {
  const auto found = object.find(key);
  if (found == object.end()) {
    throw InputError(std::string("metrics.json: the key '") + key + "' is missing");
  }
  try {
    return found->get<T>();
  } catch (const Json::exception& e) {
    throw InputError(std::string("metrics.json: the key '") + key + "' has the wrong type: " + e.what());
  }
}

template <typename T>
T optional_key(const Json& object, const char* key, T fallback) {
  return object.contains(key) && !object.at(key).is_null() ? required<T>(object, key) : fallback;
}

std::optional<double> optional_double(const Json& object, const char* key) {
  if (!object.contains(key) || object.at(key).is_null()) {
    return std::nullopt;
  }
  return required<double>(object, key);
}

// The people keys of a mission whose ticks carry the people's clearance.
PeopleMetrics people_metrics(std::span<const MissionTick> ticks, const MissionVerdict& verdict) {
  PeopleMetrics people;
  people.min_clearance_people_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    people.min_clearance_people_m = std::min(people.min_clearance_people_m, ticks[i].people_clearance.value_or(
                                                                                 people.min_clearance_people_m));
    if (i > 0 && ticks[i - 1].yielding) {
      people.time_yielding_s += ticks[i].t - ticks[i - 1].t;  // a state holds until the next tick
    }
  }
  if (verdict.collided) {
    (verdict.contact_approach_speed > kMovingTowardsSpeed ? people.collisions_robot_moving
                                                          : people.collisions_while_stopped) = 1;
  }
  return people;
}

}  // namespace

MissionMetrics compute_mission_metrics(std::span<const MissionTick> ticks, const geometry::Pose2& world_T_goal,
                                       const MissionVerdict& verdict) {
  if (ticks.empty()) {
    throw InputError("compute_mission_metrics: a mission needs at least one tick");
  }
  MissionMetrics metrics;
  metrics.success = verdict.success;
  metrics.collided = verdict.collided;
  metrics.failure_reason = verdict.failure_reason;
  metrics.stops_for_recognition = verdict.stops_for_recognition;
  metrics.stereo_fallbacks = verdict.stereo_fallbacks;
  metrics.interrupted = verdict.interrupted;
  metrics.version = std::string(vsnav::version);
  metrics.min_clearance_m = ticks.front().clearance;
  metrics.duration_s = ticks.back().t;
  bool seen = false;
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const MissionTick& tick = ticks[i];
    metrics.min_clearance_m = std::min(metrics.min_clearance_m, tick.clearance);
    if (i == 0 || tick.behavior != ticks[i - 1].behavior) {
      metrics.behaviors.push_back({tick.t, tick.behavior});
    }
    if (i > 0) {
      const MissionTick& previous = ticks[i - 1];
      const double step = (tick.world_T_robot.translation() - previous.world_T_robot.translation()).norm();
      metrics.path_length_m += step;
      if (previous.leading_edge_unseen) {
        metrics.blind_motion_m += step;
      }
      // A state holds from its tick to the next one.
      if (seen && out_of_sight(previous.target)) {
        metrics.target_lost_s += tick.t - previous.t;
      }
      if (tick.target == TargetState::tracked && out_of_sight(previous.target)) {
        ++metrics.reacquisitions;
      }
    }
    seen = seen || tick.target == TargetState::tracked;
  }
  if (ticks.front().people_clearance) {
    metrics.people = people_metrics(ticks, verdict);
  }
  const geometry::Pose2& final_pose = ticks.back().world_T_robot;
  metrics.final_position_error_m = (final_pose.translation() - world_T_goal.translation()).norm();
  metrics.final_heading_error_deg =
      std::abs(geometry::rad_to_deg(geometry::angle_difference(final_pose.theta, world_T_goal.theta)));
  return metrics;
}

std::string mission_metrics_json(const MissionMetrics& m) {
  Json behaviors = Json::array();
  for (const BehaviorChange& change : m.behaviors) {
    behaviors.push_back({{"t", change.t}, {"name", change.name}});
  }
  Json json = {
      {"success", m.success},
      {"collided", m.collided},
      {"min_clearance_m", m.min_clearance_m},
      {"final_position_error_m", m.final_position_error_m},
      {"final_heading_error_deg", m.final_heading_error_deg},
      {"duration_s", m.duration_s},
      {"path_length_m", m.path_length_m},
      {"target_lost_s", m.target_lost_s},
      {"reacquisitions", m.reacquisitions},
      {"stops_for_recognition", m.stops_for_recognition},
      {"behaviors", behaviors},
      {"seed", m.seed},
      {"version", m.version},
      {"real_time_factor", m.real_time_factor},
      {"method", m.method},
      {"scenario", m.scenario},
      {"failure_reason", m.failure_reason.empty() ? Json(nullptr) : Json(m.failure_reason)},
      {"shortest_path_m", optional_number(m.shortest_path_m)},
      {"path_length_ratio", optional_number(m.path_length_ratio)},
      {"stereo_fallbacks", m.stereo_fallbacks},
      {"blind_motion_m", m.blind_motion_m},
      {"interrupted", m.interrupted},
  };
  if (m.people) {
    json["collisions_robot_moving"] = m.people->collisions_robot_moving;
    json["collisions_while_stopped"] = m.people->collisions_while_stopped;
    json["min_clearance_people_m"] = optional_number(m.people->min_clearance_people_m);
    json["time_yielding_s"] = m.people->time_yielding_s;
  }
  if (m.route) {
    Json legs = Json::array();
    for (const LegRecord& leg : m.route->leg_records) {
      legs.push_back({{"time_s", leg.time_s},
                      {"path_length_m", leg.path_length_m},
                      {"lost_s", leg.lost_s},
                      {"switch_error_m", leg.switch_error_m}});
    }
    json["legs"] = m.route->legs;
    json["legs_completed"] = m.route->legs_completed;
    json["stops_between_legs"] = m.route->stops_between_legs;
    json["stops_at_final_goal"] = m.route->stops_at_final_goal;
    json["leg_records"] = legs;
  }
  return json.dump(2) + "\n";
}

MissionMetrics parse_mission_metrics(const std::string& json_text) {
  Json json;
  try {
    json = Json::parse(json_text);
  } catch (const Json::exception& e) {
    throw InputError(std::string("metrics.json: not valid JSON: ") + e.what());
  }
  if (!json.is_object()) {
    throw InputError("metrics.json: expected a JSON object");
  }
  MissionMetrics m;
  m.success = required<bool>(json, "success");
  m.collided = required<bool>(json, "collided");
  m.min_clearance_m = required<double>(json, "min_clearance_m");
  m.final_position_error_m = required<double>(json, "final_position_error_m");
  m.final_heading_error_deg = required<double>(json, "final_heading_error_deg");
  m.duration_s = required<double>(json, "duration_s");
  m.path_length_m = required<double>(json, "path_length_m");
  m.target_lost_s = required<double>(json, "target_lost_s");
  m.reacquisitions = required<int>(json, "reacquisitions");
  m.stops_for_recognition = required<int>(json, "stops_for_recognition");
  for (const Json& change : required<Json>(json, "behaviors")) {
    m.behaviors.push_back({required<double>(change, "t"), required<std::string>(change, "name")});
  }
  m.seed = required<std::uint64_t>(json, "seed");
  m.version = required<std::string>(json, "version");
  m.real_time_factor = optional_key<double>(json, "real_time_factor", 0.0);
  m.method = optional_key<std::string>(json, "method", "");
  m.scenario = optional_key<std::string>(json, "scenario", "");
  m.failure_reason = optional_key<std::string>(json, "failure_reason", "");
  m.shortest_path_m = optional_double(json, "shortest_path_m");
  m.path_length_ratio = optional_double(json, "path_length_ratio");
  m.stereo_fallbacks = optional_key<int>(json, "stereo_fallbacks", 0);
  m.blind_motion_m = optional_key<double>(json, "blind_motion_m", 0.0);
  m.interrupted = optional_key<bool>(json, "interrupted", false);
  if (json.contains("collisions_robot_moving")) {
    PeopleMetrics people;
    people.collisions_robot_moving = required<int>(json, "collisions_robot_moving");
    people.collisions_while_stopped = required<int>(json, "collisions_while_stopped");
    people.min_clearance_people_m =
        optional_double(json, "min_clearance_people_m").value_or(std::numeric_limits<double>::infinity());
    people.time_yielding_s = required<double>(json, "time_yielding_s");
    m.people = people;
  }
  if (json.contains("legs")) {
    RouteMetrics route;
    route.legs = required<int>(json, "legs");
    route.legs_completed = required<int>(json, "legs_completed");
    route.stops_between_legs = required<int>(json, "stops_between_legs");
    route.stops_at_final_goal = optional_key<int>(json, "stops_at_final_goal", 0);  // absent before it was counted
    for (const Json& leg : required<Json>(json, "leg_records")) {
      route.leg_records.push_back({required<double>(leg, "time_s"), required<double>(leg, "path_length_m"),
                                   required<double>(leg, "lost_s"), required<double>(leg, "switch_error_m")});
    }
    m.route = route;
  }
  return m;
}

void write_mission_metrics(const MissionMetrics& metrics, const std::filesystem::path& path) {
  write_text_file(path, mission_metrics_json(metrics));
}

MissionMetrics read_mission_metrics(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot read '" + path.string() + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    return parse_mission_metrics(text.str());
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (in " + path.string() + ")");
  }
}

}  // namespace vsnav::report
