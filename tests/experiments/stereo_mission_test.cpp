// The thesis experiment with stereo visual odometry as the motion source (scenarios/thesis_experiment_stereo.yaml),
// on a robot whose wheels slip: the mission succeeds, and while the poster is out of sight the virtual target the
// navigator servoes on — the remembered plane moved by the stereo motion since the loss — stays within a few
// pixels of the true poster, closer than with the same wheels' odometry.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
  int fallbacks = 0;  // ticks on the wheels (stereo VO could not measure the pair)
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

double worst_of(const std::vector<double>& values) { return *std::max_element(values.begin(), values.end()); }

// The wheels of a robot on a slippery floor: radius and track width 5 % off, 2.5× the default white noise.
sim::Scenario with_poor_wheels(sim::Scenario scenario) {
  scenario.sensors.odometry.wheel_radius_error = 0.05;
  scenario.sensors.odometry.track_width_error = 0.05;
  scenario.sensors.odometry.v_sigma = 0.05;
  scenario.sensors.odometry.w_sigma = 0.05;
  return scenario;
}

TEST(StereoMission, ReachesTheGoalAndKeepsTheVirtualTargetOnThePosterWhileItIsLost) {
  const sim::Scenario scenario = with_poor_wheels(
      sim::load_scenario(std::string(VSNAV_SCENARIOS_DIR) + "/thesis_experiment_stereo.yaml"));
  ASSERT_TRUE(scenario.sensors.stereo.has_value());
  const navigation::NavigatorConfig config = navigator_config_for(scenario);
  ASSERT_EQ(config.motion, navigation::MotionSource::stereo);
  const VirtualTargetErrors stereo = run_with_virtual_target_errors(scenario, config, 1);
  ASSERT_FALSE(stereo.ray_errors_px.empty()) << "the target was never estimated: the box did not hide it";
  navigation::NavigatorConfig wheels_config = config;
  wheels_config.motion = navigation::MotionSource::wheel_odometry;
  const VirtualTargetErrors wheels = run_with_virtual_target_errors(scenario, wheels_config, 1);
  ASSERT_FALSE(wheels.ray_errors_px.empty());
  std::printf("virtual corners while lost, ray error as px at f: stereo median %.2f, worst %.2f (%zu ticks, %d of %d "
              "ticks on the wheels); wheels median %.2f, worst %.2f (%zu ticks)\n",
              median(stereo.ray_errors_px), worst_of(stereo.ray_errors_px), stereo.ray_errors_px.size(),
              stereo.fallbacks, stereo.outcome.ticks, median(wheels.ray_errors_px), worst_of(wheels.ray_errors_px),
              wheels.ray_errors_px.size());
  EXPECT_EQ(stereo.outcome.result, MissionResult::success) << stereo.outcome.reason;
  EXPECT_LT(stereo.outcome.final_position_error_m, 0.03);
  EXPECT_LT(stereo.outcome.final_heading_error_deg, 1.5);
  EXPECT_GE(stereo.outcome.reacquisitions, 1);
  EXPECT_EQ(stereo.outcome.stops_for_recognition, 0);
  EXPECT_EQ(stereo.outcome.stereo_fallbacks, stereo.fallbacks);
  EXPECT_LT(stereo.fallbacks, stereo.outcome.ticks / 20) << "the visual odometry should measure nearly every pair";
  // A few pixels (the plane's estimate at the loss and the motion since); the wheels' error grows with their
  // slip, the stereo's does not depend on them.
  EXPECT_LT(median(stereo.ray_errors_px), 5.0);
  EXPECT_LT(worst_of(stereo.ray_errors_px), 10.0);
  EXPECT_LT(worst_of(stereo.ray_errors_px), worst_of(wheels.ray_errors_px));
}

}  // namespace
}  // namespace vsnav::experiments
