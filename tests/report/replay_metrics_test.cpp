#include "vsnav/report/replay_metrics.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mission_trace.hpp"
#include "vsnav/error.hpp"
#include "vsnav/report/replay_report.hpp"

namespace vsnav::report {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The hand-made trace (mission_trace.hpp) as a replay of a bag without ground truth: the poses are the odometry's.
ReplayFacts facts_without_ground_truth() {
  ReplayFacts facts;
  facts.bag = "robot.bag";
  facts.final_state = "reached";
  facts.stops_for_recognition = 1;
  return facts;
}

// ... and of a bag of vsnav run --bag: the true poses, the goal; with a scenario the clearance and a tolerance.
ReplayFacts facts_with_ground_truth(bool scenario) {
  ReplayFacts facts = facts_without_ground_truth();
  facts.ground_truth = true;
  facts.world_T_goal = geometry::Pose2{1.43, 0.04, 0.0};
  if (scenario) {
    facts.scenario = "short_mission";
    facts.clearance_known = true;
    facts.goal_tolerance_m = 0.3;
  }
  return facts;
}

TEST(ReplayMetrics, JudgesTheNavigatorsCommandsBehavioursAndLossesWithoutGroundTruth) {
  const ReplayMetrics m = compute_replay_metrics(testtrace::mission_ticks(), facts_without_ground_truth());
  EXPECT_EQ(m.ticks, 81);
  EXPECT_NEAR(m.duration_s, 8.0, 1e-9);
  EXPECT_NEAR(m.target_lost_s, 2.0, 1e-9);  // estimated from t = 3 s to 5 s
  EXPECT_EQ(m.reacquisitions, 1);
  ASSERT_EQ(m.behaviors.size(), 6U);
  EXPECT_EQ(m.behaviors[3].name, "reacquisition");
  EXPECT_NEAR(m.behaviors[3].t, 5.0, 1e-9);
  EXPECT_NEAR(m.max_linear_mps, 0.2, 1e-12);
  EXPECT_NEAR(m.mean_linear_mps, 0.2 * 7.0 / 8.0, 1e-9);  // 0.2 m/s from t = 1 s to 8 s
  EXPECT_NEAR(m.max_abs_angular_radps, 0.1, 1e-12);
  EXPECT_NEAR(m.stopped_s, 1.0, 1e-9);   // recognising, the first second (the stop is the last tick)
  EXPECT_NEAR(m.max_lambda, 1.0, 1e-12);
  EXPECT_NEAR(m.avoiding_s, 2.0, 1e-9);  // λ = 1 while avoiding
  // The odometry (world_T_robot_estimated) runs 1 % long and drifts 0.2 % sideways over the true 1.4 m.
  EXPECT_NEAR(m.odometry_path_length_m, 1.4 * std::hypot(1.01, 0.002), 1e-6);
  EXPECT_FALSE(m.path_length_m);
  EXPECT_FALSE(m.final_position_error_m);
  EXPECT_FALSE(m.min_clearance_m);
  EXPECT_FALSE(m.collided);
  EXPECT_FALSE(m.success);
}

TEST(ReplayMetrics, GivesThePathAndFinalErrorsFromTheGroundTruthAndTheVerdictOnlyWithAScenario) {
  const ReplayMetrics truth = compute_replay_metrics(testtrace::mission_ticks(), facts_with_ground_truth(false));
  ASSERT_TRUE(truth.path_length_m);
  EXPECT_NEAR(*truth.path_length_m, 1.4, 1e-9);
  ASSERT_TRUE(truth.final_position_error_m);
  EXPECT_NEAR(*truth.final_position_error_m, 0.05, 1e-9);  // (1.40, 0) to (1.43, 0.04)
  EXPECT_NEAR(*truth.final_heading_error_deg, 0.0, 1e-9);
  EXPECT_FALSE(truth.min_clearance_m) << "no scenario: no walls to measure the clearance to";
  EXPECT_FALSE(truth.success);

  const ReplayMetrics judged = compute_replay_metrics(testtrace::mission_ticks(), facts_with_ground_truth(true));
  ASSERT_TRUE(judged.min_clearance_m);
  EXPECT_NEAR(*judged.min_clearance_m, 0.8, 1e-9);
  EXPECT_EQ(judged.collided, false);
  EXPECT_EQ(judged.success, true);
}

TEST(ReplayMetrics, FailsAStopOutsideTheToleranceAStopThatWasNotTheNavigatorsAndACollision) {
  ReplayFacts far = facts_with_ground_truth(true);
  far.goal_tolerance_m = 0.04;  // the stop is 0.05 m off
  EXPECT_EQ(compute_replay_metrics(testtrace::mission_ticks(), far).success, false);

  ReplayFacts running = facts_with_ground_truth(true);
  running.final_state = "running";  // the bag ended before the replayed navigator stopped
  EXPECT_EQ(compute_replay_metrics(testtrace::mission_ticks(), running).success, false);

  std::vector<MissionTick> ticks = testtrace::mission_ticks();
  ticks[40].clearance = -0.01;
  const ReplayMetrics touched = compute_replay_metrics(ticks, facts_with_ground_truth(true));
  EXPECT_EQ(touched.collided, true);
  EXPECT_EQ(touched.success, false);
}

TEST(ReplayMetrics, RefusesNoTicks) {
  EXPECT_THROW(compute_replay_metrics({}, facts_without_ground_truth()), InputError);
}

TEST(ReplayMetrics, WritesDesignKeysWithNullForWhatTheReplayCannotKnow) {
  const nlohmann::json json = nlohmann::json::parse(
      replay_metrics_json(compute_replay_metrics(testtrace::mission_ticks(), facts_without_ground_truth())));
  EXPECT_EQ(json.at("source"), "replay");
  EXPECT_EQ(json.at("final_state"), "reached");
  EXPECT_TRUE(json.at("failure_reason").is_null());
  EXPECT_NEAR(json.at("target_lost_s").get<double>(), 2.0, 1e-9);
  EXPECT_EQ(json.at("stops_for_recognition"), 1);
  EXPECT_EQ(json.at("behaviors").size(), 6U);
  EXPECT_EQ(json.at("ground_truth"), false);
  for (const char* key : {"success", "collided", "min_clearance_m", "final_position_error_m",
                          "final_heading_error_deg", "path_length_m", "scenario"}) {
    EXPECT_TRUE(json.at(key).is_null()) << key;
  }
  const nlohmann::json judged = nlohmann::json::parse(
      replay_metrics_json(compute_replay_metrics(testtrace::mission_ticks(), facts_with_ground_truth(true))));
  EXPECT_EQ(judged.at("success"), true);
  EXPECT_NEAR(judged.at("final_position_error_m").get<double>(), 0.05, 1e-9);
  EXPECT_EQ(judged.at("scenario"), "short_mission");
}

TEST(ReplayReport, ShowsTheNavigatorsStateAndSaysWhenThereIsNoGroundTruth) {
  const ReplayMetrics m = compute_replay_metrics(testtrace::mission_ticks(), facts_without_ground_truth());
  const std::string html = replay_report_html(m, {});
  EXPECT_THAT(html, HasSubstr("navigator reached"));
  EXPECT_THAT(html, HasSubstr("<th>target_lost_s</th><td>2.00</td>"));
  EXPECT_THAT(html, HasSubstr("<th>avoiding_s</th><td>2.00</td>"));
  EXPECT_THAT(html, HasSubstr("<td>reacquisition</td>"));
  EXPECT_THAT(html, HasSubstr("no ground truth"));
  EXPECT_THAT(html, Not(HasSubstr("<img src=\"map")));  // no scenario, no map
  EXPECT_THAT(html, HasSubstr("<img src=\"timeseries.png\""));
  EXPECT_THAT(html, HasSubstr("href=\"commands.csv\""));
}

TEST(ReplayReport, ShowsTheGroundTruthAndTheMapWithAScenario) {
  ReplayFacts facts = facts_with_ground_truth(true);
  facts.bag = "<odd> & \"name\".bag";
  const ReplayMetrics m = compute_replay_metrics(testtrace::mission_ticks(), facts);
  ReplayReportFiles files;
  files.map = "map.svg";
  const std::string html = replay_report_html(m, files);
  EXPECT_THAT(html, HasSubstr("<th>final_position_error_m</th><td>0.0500</td>"));
  EXPECT_THAT(html, HasSubstr("<th>success</th><td>true</td>"));
  EXPECT_THAT(html, HasSubstr("<img src=\"map.svg\""));
  EXPECT_THAT(html, HasSubstr("&lt;odd&gt; &amp; &quot;name&quot;.bag"));
  EXPECT_THAT(html, Not(HasSubstr("<odd>")));
}

}  // namespace
}  // namespace vsnav::report
