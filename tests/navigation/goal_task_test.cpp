#include "vsnav/navigation/goal_task.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "navigation_scene.hpp"
#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/target_memory.hpp"

namespace {

namespace scene = vsnav::navigation::testscene;
using vsnav::geometry::Pose2;
using vsnav::navigation::GoalOutput;
using vsnav::navigation::GoalTask;
using vsnav::navigation::ServoParams;
using vsnav::navigation::TargetEstimate;
using vsnav::navigation::TargetMemory;
using vsnav::navigation::TargetMemoryParams;

// The target memory fed the exact corners of the scene's poster (its size known: PnP), the odometry exact.
struct ExactTarget {
  ExactTarget() : memory(scene::target(true), params()) {}

  static TargetMemoryParams params() {
    TargetMemoryParams params;
    params.model = vsnav::navigation::TargetModel::known_target;
    return params;
  }

  const TargetEstimate& seen_from(const Pose2& world_T_robot) {
    estimate = memory.update(scene::exact_observation(world_T_robot), scene::odom_T_cam(world_T_robot));
    return estimate;
  }

  TargetMemory memory;
  TargetEstimate estimate;
};

TEST(GoalTask, EstimatesTheRobotsPoseRelativeToTheGoalFromTheCorners) {
  ExactTarget target;
  GoalTask task(ServoParams{}, scene::target(true));
  const Pose2 pose{3.4, -0.2, 0.15};
  const GoalOutput output = task.compute(0.0, target.seen_from(pose), target.memory);
  ASSERT_TRUE(output.goal_T_robot.has_value());
  const Pose2 truth = scene::kGoal.inverse() * pose;
  EXPECT_NEAR(output.goal_T_robot->x, truth.x, 1e-6);
  EXPECT_NEAR(output.goal_T_robot->y, truth.y, 1e-6);
  EXPECT_NEAR(output.goal_T_robot->theta, truth.theta, 1e-6);
  EXPECT_GT(output.visual_error, 0.05);
  EXPECT_FALSE(output.at_goal);
  EXPECT_GT(output.command.linear, 0.0);  // the goal is ahead
}

TEST(GoalTask, WithoutATargetCommandsNothing) {
  TargetMemory memory(scene::target(), {});
  GoalTask task(ServoParams{}, scene::target());
  const GoalOutput output = task.compute(0.0, memory.estimate(), memory);
  EXPECT_FALSE(output.goal_T_robot.has_value());
  EXPECT_EQ(output.command.linear, 0.0);
  EXPECT_EQ(output.command.angular, 0.0);
  EXPECT_FALSE(output.at_goal);
}

// The goal task alone drives the robot: each tick's corners from where its commands took it.
struct GoalTaskDrive {
  std::optional<int> stopped_at;  // the tick at which the task said at_goal
  Pose2 pose;
};

GoalTaskDrive drive(GoalTask& task, ExactTarget& target, Pose2 pose, int ticks) {
  GoalTaskDrive result;
  for (int k = 0; k < ticks; ++k) {
    const GoalOutput output = task.compute(0.1 * k, target.seen_from(pose), target.memory);
    if (output.at_goal) {
      result.stopped_at = k;
      break;
    }
    pose = vsnav::geometry::unicycle_motion(pose, output.command.linear, output.command.angular, 0.1);
  }
  result.pose = pose;
  return result;
}

TEST(GoalTask, TheGoalReachingLawWithItsFinalApproachStopsAtTheGoal) {
  for (const Pose2& offset : {Pose2{-2.0, 0.0, 0.0}, Pose2{-1.5, 0.3, -0.2}, Pose2{-1.5, -0.3, 0.2}}) {
    ExactTarget target;
    GoalTask task(ServoParams{}, scene::target(true));
    const GoalTaskDrive result = drive(task, target, scene::kGoal * offset, 600);
    ASSERT_TRUE(result.stopped_at.has_value()) << offset.x << " " << offset.y;
    const Pose2 error = scene::kGoal.inverse() * result.pose;
    EXPECT_LT(error.translation().norm(), 0.03) << offset.y;
    EXPECT_LT(std::abs(error.theta), 0.03) << offset.y;
  }
}

TEST(GoalTask, APointLawStopsOnceTheVisualErrorGrowsAfterDecreasing) {
  ServoParams params;
  params.law = "ijp";
  ExactTarget target;
  GoalTask task(params, scene::target(true));
  // Straight at the goal with a constant υ: the robot passes its closest approach, and the growth stop ends it.
  const GoalTaskDrive result = drive(task, target, scene::kGoal * Pose2{-1.5, 0.0, 0.0}, 400);
  ASSERT_TRUE(result.stopped_at.has_value());
  EXPECT_LT((scene::kGoal.inverse() * result.pose).translation().norm(), 0.15);
}

TEST(GoalTask, MotionPredictionDoesNotAdvanceTheSwitchingScheme) {
  ServoParams params;
  params.law = std::string(vsnav::navigation::kSwitchingLawName);
  ExactTarget target;
  GoalTask predicted(params, scene::target(true));
  GoalTask alone(params, scene::target(true));
  Pose2 pose = scene::kGoal * Pose2{-1.5, 0.4, 0.1};
  for (int k = 0; k < 50; ++k) {
    const TargetEstimate& estimate = target.seen_from(pose);
    const vsnav::laser::ControlFunction controller = predicted.predicted_controller(estimate, target.memory, Pose2{});
    Pose2 ahead;
    for (int step = 0; step < 40; ++step) {  // 4 s ahead, as the collision prediction goes
      const vsnav::navigation::Command command = controller(ahead, 0.1 * step);
      ahead = vsnav::geometry::unicycle_motion(ahead, command.linear, command.angular, 0.1);
    }
    const GoalOutput with_prediction = predicted.compute(0.0, estimate, target.memory);
    const GoalOutput without = alone.compute(0.0, estimate, target.memory);
    ASSERT_EQ(with_prediction.command.linear, without.command.linear) << k;
    ASSERT_EQ(with_prediction.command.angular, without.command.angular) << k;
    pose = vsnav::geometry::unicycle_motion(pose, without.command.linear, without.command.angular, 0.1);
  }
}

TEST(GoalTask, OnlyTheSphericalTaskPlansAgainAfterADetour) {
  ExactTarget target;
  const TargetEstimate& estimate = target.seen_from(scene::kGoal * Pose2{-1.5, 0.4, 0.1});
  GoalTask point_law(ServoParams{}, scene::target(true));
  EXPECT_FALSE(point_law.replan(estimate, target.memory).has_value());
  ServoParams params;
  params.law = std::string(vsnav::navigation::kSwitchingLawName);
  GoalTask switching(params, scene::target(true));
  const GoalOutput first = switching.compute(0.0, estimate, target.memory);
  const std::optional<vsnav::navigation::Command> replanned = switching.replan(estimate, target.memory);
  ASSERT_TRUE(replanned.has_value());
  EXPECT_EQ(replanned->linear, first.command.linear);  // from the same view, the first step again
  EXPECT_EQ(replanned->angular, first.command.angular);
}

}  // namespace
