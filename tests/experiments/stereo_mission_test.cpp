// The thesis experiment with stereo visual odometry as the motion source (scenarios/thesis_experiment_stereo.yaml):
// the mission succeeds, and while the poster is out of sight the virtual target the navigator servoes on — the
// remembered plane moved by the stereo motion since the loss — stays within a few pixels of the true poster.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "vsnav/experiments/mission.hpp"
#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::experiments {
namespace {

struct VirtualTargetErrors {
  MissionOutcome outcome;
  // Per tick while the target is estimated: the largest angle between a virtual corner's ray and the true
  // corner's, as pixels at the image centre (f · angle: the corners may lie far outside the image, where pixel
  // distances grow with tan).
  std::vector<double> ray_errors_px;
  int fallbacks = 0;
  std::map<std::string, std::pair<int, int>> fallbacks_per_behavior;  // fallbacks, ticks
};

VirtualTargetErrors run_with_virtual_target_errors(const sim::Scenario& scenario,
                                                   const navigation::NavigatorConfig& config, std::uint64_t seed) {
  const geometry::PinholeCamera camera = scenario.sensors.camera.pinhole();
  const auto ray = [&](const Eigen::Vector2d& pixel) -> Eigen::Vector3d {
    return (camera.K_inverse() * pixel.homogeneous()).normalized();
  };
  VirtualTargetErrors result;
  result.outcome = run_mission(scenario, seed, config,
                               [&](const navigation::TickReport& tick, const sim::GroundTruth& truth,
                                   const navigation::SensorFrame&) {
                                 result.fallbacks += tick.stereo_fallback ? 1 : 0;
                                 auto& [fallbacks, ticks] =
                                     result.fallbacks_per_behavior[std::string(navigation::to_string(tick.behavior))];
                                 fallbacks += tick.stereo_fallback ? 1 : 0;
                                 ++ticks;
                                 if (tick.target != navigation::TargetState::estimated || !tick.virtual_corners) {
                                   return;
                                 }
                                 double worst = 0.0;
                                 for (std::size_t i = 0; i < 4; ++i) {
                                   if (!truth.landmark_corners[i]) {
                                     return;  // a corner behind the camera: nothing to compare with
                                   }
                                   const double angle = std::acos(std::clamp(
                                       ray((*tick.virtual_corners)[i]).dot(ray(*truth.landmark_corners[i])), -1.0, 1.0));
                                   worst = std::max(worst, camera.intrinsics().fu * angle);
                                 }
                                 result.ray_errors_px.push_back(worst);
                               });
  return result;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

TEST(StereoMission, ReachesTheGoalAndKeepsTheVirtualTargetOnThePosterWhileItIsLost) {
  const sim::Scenario scenario = sim::load_scenario(std::string(VSNAV_SCENARIOS_DIR) + "/thesis_experiment_stereo.yaml");
  ASSERT_TRUE(scenario.sensors.stereo.has_value());
  ASSERT_EQ(navigator_config_for(scenario).motion, navigation::MotionSource::stereo);
  const VirtualTargetErrors run = run_with_virtual_target_errors(scenario, navigator_config_for(scenario), 1);
  ASSERT_FALSE(run.ray_errors_px.empty()) << "the target was never estimated: the box did not hide it";
  const double worst = *std::max_element(run.ray_errors_px.begin(), run.ray_errors_px.end());
  std::printf("stereo: %s in %.1f s, %zu estimated ticks: corner ray error median %.2f px, worst %.2f px; %d "
              "fallbacks in %d ticks\n",
              std::string(to_string(run.outcome.result)).c_str(), run.outcome.duration_s, run.ray_errors_px.size(),
              median(run.ray_errors_px), worst, run.fallbacks, run.outcome.ticks);
  {
    navigation::NavigatorConfig wheels = navigator_config_for(scenario);
    wheels.motion = navigation::MotionSource::wheel_odometry;
    const VirtualTargetErrors w = run_with_virtual_target_errors(scenario, wheels, 1);
    std::printf("wheels: %s, %zu estimated ticks: median %.2f px, worst %.2f px\n",
                std::string(to_string(w.outcome.result)).c_str(), w.ray_errors_px.size(), median(w.ray_errors_px),
                *std::max_element(w.ray_errors_px.begin(), w.ray_errors_px.end()));
  }
  for (const auto& [behavior, counts] : run.fallbacks_per_behavior) {
    std::printf("  %s: %d fallbacks in %d ticks\n", behavior.c_str(), counts.first, counts.second);
  }
  EXPECT_EQ(run.outcome.result, MissionResult::success) << run.outcome.reason;
  EXPECT_LT(run.outcome.final_position_error_m, 0.03);
  EXPECT_LT(run.outcome.final_heading_error_deg, 1.5);
  EXPECT_GE(run.outcome.reacquisitions, 1);
  EXPECT_EQ(run.outcome.stops_for_recognition, 0);
  EXPECT_EQ(run.outcome.stereo_fallbacks, run.fallbacks);
  EXPECT_LT(run.fallbacks, run.outcome.ticks / 20) << "the visual odometry should measure nearly every pair";
  EXPECT_LT(median(run.ray_errors_px), 5.0);
  EXPECT_LT(worst, 15.0);
}

}  // namespace
}  // namespace vsnav::experiments
