#include "vsnav/report/mission_metrics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "mission_trace.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/version.hpp"

namespace vsnav::report {
namespace {

using ::testing::HasSubstr;

const geometry::Pose2 kGoal{1.43, 0.04, geometry::deg_to_rad(2.0)};

MissionMetrics trace_metrics() {
  const auto ticks = testtrace::mission_ticks();
  return compute_mission_metrics(ticks, kGoal, MissionVerdict{true, false, "", 0});
}

TEST(MissionMetrics, MeasureThePathTheTimeAndTheFinalErrors) {
  const MissionMetrics m = trace_metrics();
  EXPECT_NEAR(m.path_length_m, 1.4, 1e-9);  // 7 s at 0.2 m/s
  EXPECT_NEAR(m.duration_s, 8.0, 1e-9);
  EXPECT_NEAR(m.final_position_error_m, 0.05, 1e-9);  // (0.03, 0.04) from the goal
  EXPECT_NEAR(m.final_heading_error_deg, 2.0, 1e-9);
  EXPECT_NEAR(m.min_clearance_m, 0.8, 1e-9);
  EXPECT_TRUE(m.success);
  EXPECT_EQ(m.version, std::string(vsnav::version));
}

TEST(MissionMetrics, CountTheTimeOutOfSightAndTheReacquisitions) {
  const MissionMetrics m = trace_metrics();
  EXPECT_NEAR(m.target_lost_s, 2.0, 1e-9);  // estimated from t = 3 s to t = 5 s
  EXPECT_EQ(m.reacquisitions, 1);
}

TEST(MissionMetrics, DoNotCountTheTimeBeforeTheTargetWasFirstSeenAsLost) {
  auto ticks = testtrace::mission_ticks();
  for (int i = 0; i < 10; ++i) {
    ticks[static_cast<std::size_t>(i)].target = TargetState::unseen;
  }
  const MissionMetrics m = compute_mission_metrics(ticks, kGoal, {});
  EXPECT_NEAR(m.target_lost_s, 2.0, 1e-9);
  EXPECT_EQ(m.reacquisitions, 1);
}

TEST(MissionMetrics, ListEveryChangeOfBehaviourWithItsStart) {
  const MissionMetrics m = trace_metrics();
  ASSERT_EQ(m.behaviors.size(), 6u);
  const std::vector<std::pair<double, std::string>> expected{{0.0, "recognition"}, {1.0, "goal-driven"},
                                                             {3.0, "avoidance"},   {5.0, "reacquisition"},
                                                             {5.5, "goal-driven"}, {8.0, "stop"}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(m.behaviors[i].t, expected[i].first, 1e-9);
    EXPECT_EQ(m.behaviors[i].name, expected[i].second);
  }
}

TEST(MissionMetrics, MeasureTheHeadingErrorAcrossTheCut) {
  std::vector<MissionTick> ticks(1);
  ticks[0].world_T_robot = {0.0, 0.0, std::numbers::pi - 0.01};
  const MissionMetrics m = compute_mission_metrics(ticks, {0.0, 0.0, -std::numbers::pi + 0.01}, {});
  EXPECT_NEAR(m.final_heading_error_deg, geometry::rad_to_deg(0.02), 1e-9);
}

TEST(MissionMetrics, NeedAtLeastOneTick) {
  EXPECT_THROW(compute_mission_metrics({}, kGoal, {}), InputError);
}

TEST(MissionMetrics, JsonHasEveryKeyOfTheDesignContract) {
  const auto json = nlohmann::json::parse(mission_metrics_json(trace_metrics()));
  for (const char* key : {"success", "collided", "min_clearance_m", "final_position_error_m", "final_heading_error_deg",
                          "duration_s", "path_length_m", "target_lost_s", "reacquisitions", "stops_for_recognition",
                          "behaviors", "seed", "version", "real_time_factor", "method", "scenario", "failure_reason",
                          "shortest_path_m", "path_length_ratio"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["behaviors"][2]["name"], "avoidance");
  EXPECT_TRUE(json["failure_reason"].is_null());
  EXPECT_TRUE(json["path_length_ratio"].is_null());
}

TEST(MissionMetrics, ReadBackWhatWasWritten) {
  MissionMetrics m = trace_metrics();
  m.seed = 42;
  m.method = "full";
  m.scenario = "thesis_experiment";
  m.failure_reason = "timeout after 180 s";
  m.shortest_path_m = 1.25;
  m.path_length_ratio = 1.12;
  m.real_time_factor = 23.5;
  m.blind_motion_m = 0.125;
  const auto file = std::filesystem::temp_directory_path() / "vsnav_mission_metrics_test.json";
  write_mission_metrics(m, file);
  const MissionMetrics back = read_mission_metrics(file);
  std::filesystem::remove(file);
  EXPECT_EQ(mission_metrics_json(back), mission_metrics_json(m));
}

TEST(MissionMetrics, CountTheStereoFallbacksTheMissionLoopReports) {
  MissionVerdict verdict;
  verdict.stereo_fallbacks = 7;
  const std::vector<MissionTick> ticks(2);
  const MissionMetrics m = compute_mission_metrics(ticks, {}, verdict);
  EXPECT_EQ(m.stereo_fallbacks, 7);
  auto json = nlohmann::json::parse(mission_metrics_json(m));
  EXPECT_EQ(json["stereo_fallbacks"], 7);
  json.erase("stereo_fallbacks");  // a metrics.json written before stereo odometry existed
  EXPECT_EQ(parse_mission_metrics(json.dump()).stereo_fallbacks, 0);
}

TEST(MissionMetrics, AddUpTheDistanceDrivenWithTheLeadingEdgeUnseen) {
  std::vector<MissionTick> ticks(4);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ticks[i].t = 0.1 * static_cast<double>(i);
    ticks[i].world_T_robot = {-0.02 * static_cast<double>(i), 0.0, 0.0};  // backing up 2 cm per tick
  }
  ticks[1].leading_edge_unseen = true;  // the step from tick 1 to tick 2 went where the laser had not looked
  ticks[3].leading_edge_unseen = true;  // the last tick: no step after it
  const MissionMetrics m = compute_mission_metrics(ticks, {}, {});
  EXPECT_NEAR(m.blind_motion_m, 0.02, 1e-12);
  auto json = nlohmann::json::parse(mission_metrics_json(m));
  EXPECT_NEAR(json["blind_motion_m"].get<double>(), 0.02, 1e-12);
  json.erase("blind_motion_m");  // a metrics.json written before the seen space existed
  EXPECT_EQ(parse_mission_metrics(json.dump()).blind_motion_m, 0.0);
}

TEST(MissionMetrics, AmongPeopleTellACollisionWhileMovingFromOneWhileStoppedAndAddUpTheTimeYielding) {
  std::vector<MissionTick> ticks(5);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    ticks[i].t = 0.1 * static_cast<double>(i);
    ticks[i].people_clearance = 1.0 - 0.2 * static_cast<double>(i);
  }
  ticks[1].yielding = true;
  ticks[2].yielding = true;
  MissionVerdict verdict;
  verdict.collided = true;
  verdict.contact_approach_speed = 0.2;
  const MissionMetrics moving = compute_mission_metrics(ticks, {}, verdict);
  ASSERT_TRUE(moving.people.has_value());
  EXPECT_EQ(moving.people->collisions_robot_moving, 1);
  EXPECT_EQ(moving.people->collisions_while_stopped, 0);
  EXPECT_NEAR(moving.people->min_clearance_people_m, 0.2, 1e-12);
  EXPECT_NEAR(moving.people->time_yielding_s, 0.2, 1e-12);  // ticks 1 and 2 hold until the next ones
  verdict.contact_approach_speed = 0.03;  // under 0.05 m/s: the person walked into it
  const MissionMetrics stopped = compute_mission_metrics(ticks, {}, verdict);
  EXPECT_EQ(stopped.people->collisions_robot_moving, 0);
  EXPECT_EQ(stopped.people->collisions_while_stopped, 1);
  const MissionMetrics read = parse_mission_metrics(mission_metrics_json(stopped));
  ASSERT_TRUE(read.people.has_value());
  EXPECT_EQ(read.people->collisions_while_stopped, 1);
  EXPECT_NEAR(read.people->min_clearance_people_m, 0.2, 1e-12);
  EXPECT_NEAR(read.people->time_yielding_s, 0.2, 1e-12);
  // Without people, none of their keys.
  ticks.assign(2, MissionTick{});
  EXPECT_FALSE(compute_mission_metrics(ticks, {}, verdict).people.has_value());
  EXPECT_THAT(mission_metrics_json(compute_mission_metrics(ticks, {}, verdict)),
              testing::Not(HasSubstr("collisions_robot_moving")));
}

TEST(MissionMetrics, ReadingNamesAMissingKey) {
  auto json = nlohmann::json::parse(mission_metrics_json(trace_metrics()));
  json.erase("target_lost_s");
  try {
    parse_mission_metrics(json.dump());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("target_lost_s"));
  }
  EXPECT_THROW(parse_mission_metrics("{ not json"), InputError);
}

}  // namespace
}  // namespace vsnav::report
