// Scenario tests: the servo-laws reproduction against the issue's targets for the goal-reaching law.
#include "vsnav/experiments/servo_experiment.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/random.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::experiments {
namespace {

TEST(ServoExperiment, StartSetCoversTheIssuesRange) {
  const std::vector<ServoStart> starts = servo_law_starts();
  ASSERT_EQ(starts.size(), 27u);
  double farthest = 0.0;
  double widest = 0.0;
  double most_turned = 0.0;
  for (const ServoStart& s : starts) {
    farthest = std::max(farthest, -s.goal_T_robot.x);
    widest = std::max(widest, std::abs(s.goal_T_robot.y));
    most_turned = std::max(most_turned, std::abs(s.goal_T_robot.theta));
  }
  EXPECT_DOUBLE_EQ(farthest, 5.0);
  EXPECT_DOUBLE_EQ(widest, 1.5);
  EXPECT_NEAR(most_turned, geometry::deg_to_rad(30.0), 1e-12);
  EXPECT_EQ(starts.front().label, "d1.5_y-1.5_h-30");
}

TEST(ServoExperiment, PoseFromExactCornersIsTheTruePose) {
  testutil::Rng rng(7);
  const ServoScenario scenario;
  const Eigen::Vector3d centre = scenario.robot_T_cam.translation() + Eigen::Vector3d(scenario.goal_distance, 0, 0);
  const std::vector<Eigen::Vector3d> corners{centre + Eigen::Vector3d(0, 0.279, 0.3675),
                                             centre + Eigen::Vector3d(0, -0.279, 0.3675),
                                             centre + Eigen::Vector3d(0, -0.279, -0.3675),
                                             centre + Eigen::Vector3d(0, 0.279, -0.3675)};
  const auto image = [&](const Eigen::Isometry3d& world_T_cam) {
    std::vector<Eigen::Vector2d> points;
    for (const Eigen::Vector3d& c : corners) {
      const Eigen::Vector3d p = world_T_cam.inverse() * c;
      points.emplace_back(p.x() / p.z(), p.y() / p.z());
    }
    return points;
  };
  const Eigen::Isometry3d world_T_desired = scenario.robot_T_cam;
  for (int i = 0; i < testutil::property_cases(50); ++i) {
    SCOPED_TRACE(i);
    const geometry::Pose2 pose{-testutil::uniform(rng, 0.5, 5.0), testutil::uniform(rng, -1.5, 1.5),
                               testutil::uniform(rng, -0.5, 0.5)};
    const Eigen::Isometry3d world_T_current = geometry::to_isometry3(pose) * scenario.robot_T_cam;
    const auto estimate = desired_T_current_from_corners(image(world_T_desired), image(world_T_current),
                                                         scenario.goal_distance);
    ASSERT_TRUE(estimate.has_value());
    const Eigen::Isometry3d truth = world_T_desired.inverse() * world_T_current;
    EXPECT_LT((estimate->translation() - truth.translation()).norm(), 1e-6);
    EXPECT_LT((estimate->linear() - truth.linear()).norm(), 1e-6);
  }
}

TEST(ServoExperiment, GoalReachingEndsAtTheDesiredPoseFromEveryStart) {
  const std::vector<ServoRecord> records = run_servo_laws({"goal-reaching"}, 0.5, 1);
  ASSERT_EQ(records.size(), 54u);
  const GoalReachingTargets targets = goal_reaching_targets(records);
  EXPECT_TRUE(targets.all_reached);
  EXPECT_LE(targets.max_position_error_exact_m, 0.02);
  EXPECT_LE(targets.max_heading_error_exact_deg, 1.0);
  EXPECT_LE(targets.max_position_error_noisy_m, 0.05);
  EXPECT_LE(targets.max_heading_error_noisy_deg, 2.0);
  EXPECT_TRUE(targets.met());
}

TEST(ServoExperiment, ConstantVelocityImageLawsStopShortOfTheDesiredPose) {
  // THESIS §6: with one law and constant υ the final pose differs from the desired one (nonholonomy).
  // From an offset start the image-based law ends more than 10 cm away; a start on the axis is reached.
  ServoScenario scenario;
  const ServoRun offset = simulate_servo("ijp", {"offset", {-3.0, 1.5, 0.0}}, scenario);
  EXPECT_EQ(offset.stop_reason, "error grew");
  EXPECT_GT(offset.final_position_error_m, 0.1);
  const ServoRun aligned = simulate_servo("ijp", {"aligned", {-3.0, 0.0, 0.0}}, scenario);
  EXPECT_LT(aligned.final_position_error_m, 0.05);
}

TEST(ServoExperiment, NoisyRunsAreReproducibleFromTheirSeed) {
  ServoScenario scenario;
  scenario.pixel_noise = 0.5;
  scenario.seed = 99;
  const ServoStart start{"s", {-3.0, 1.0, 0.2}};
  const ServoRun a = simulate_servo("goal-reaching", start, scenario);
  const ServoRun b = simulate_servo("goal-reaching", start, scenario);
  EXPECT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.final_position_error_m, b.final_position_error_m);
}

}  // namespace
}  // namespace vsnav::experiments
