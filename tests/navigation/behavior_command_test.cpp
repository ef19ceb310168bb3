#include "vsnav/navigation/behavior_command.hpp"

#include <gtest/gtest.h>

namespace {

using vsnav::navigation::Behavior;
using vsnav::navigation::behavior_command;
using vsnav::navigation::Command;
using vsnav::navigation::goal_task_drives;
using vsnav::navigation::SearchParams;
using vsnav::navigation::TaskCommands;

const TaskCommands kTasks{.goal = {0.3, 0.2}, .avoidance = {0.2, -0.6}, .lambda = 0.25, .reacquire = {0.05, 0.4}};

TEST(BehaviorCommand, EachBehaviourCommandsItsTask) {
  const SearchParams search;
  const Command goal = behavior_command(Behavior::goal_driven, kTasks, search);
  EXPECT_EQ(goal.linear, 0.3);
  EXPECT_EQ(goal.angular, 0.2);
  const Command turn = behavior_command(Behavior::search, kTasks, search);
  EXPECT_EQ(turn.linear, 0.0);
  EXPECT_EQ(turn.angular, search.turn_rate);
  const Command reacquire = behavior_command(Behavior::reacquire, kTasks, search);
  EXPECT_EQ(reacquire.linear, 0.05);
  EXPECT_EQ(reacquire.angular, 0.4);
  for (const Behavior still : {Behavior::recognize, Behavior::stop, Behavior::failed, Behavior::safe_stop}) {
    const Command command = behavior_command(still, kTasks, search);
    EXPECT_EQ(command.linear, 0.0) << vsnav::navigation::to_string(still);
    EXPECT_EQ(command.angular, 0.0) << vsnav::navigation::to_string(still);
  }
}

TEST(BehaviorCommand, AvoidanceBlendsTheTwoTasksByLambda) {
  for (const Behavior behavior : {Behavior::avoid, Behavior::estimate}) {
    const Command command = behavior_command(behavior, kTasks, {});
    EXPECT_NEAR(command.linear, 0.75 * 0.3 + 0.25 * 0.2, 1e-12);  // eq. 2.12
    EXPECT_NEAR(command.angular, 0.75 * 0.2 + 0.25 * -0.6, 1e-12);
  }
  TaskCommands without_goal = kTasks;
  without_goal.goal_in_blend = false;  // the no-loss-handling method while the target is lost
  const Command command = behavior_command(Behavior::estimate, without_goal, {});
  EXPECT_NEAR(command.linear, 0.25 * 0.2, 1e-12);
  EXPECT_NEAR(command.angular, 0.25 * -0.6, 1e-12);
}

TEST(GoalTaskDrives, WhenGoalDrivenOrInABlendWithAlmostNoAvoidance) {
  EXPECT_TRUE(goal_task_drives(Behavior::goal_driven, kTasks));
  TaskCommands slight = kTasks;
  slight.lambda = 0.01;
  for (const Behavior behavior : {Behavior::avoid, Behavior::estimate}) {
    EXPECT_FALSE(goal_task_drives(behavior, kTasks)) << vsnav::navigation::to_string(behavior);  // λ = 0.25
    EXPECT_TRUE(goal_task_drives(behavior, slight)) << vsnav::navigation::to_string(behavior);
  }
  TaskCommands without_goal = slight;
  without_goal.goal_in_blend = false;
  EXPECT_FALSE(goal_task_drives(Behavior::estimate, without_goal));
  for (const Behavior other : {Behavior::reacquire, Behavior::search, Behavior::recognize, Behavior::stop,
                               Behavior::failed, Behavior::safe_stop}) {
    EXPECT_FALSE(goal_task_drives(other, kTasks)) << vsnav::navigation::to_string(other);
  }
}

}  // namespace
