#include "vsnav/navigation/behavior_machine.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "vsnav/error.hpp"

namespace {

using vsnav::navigation::Behavior;
using vsnav::navigation::BehaviorInputs;
using vsnav::navigation::BehaviorMachine;
using vsnav::navigation::TargetState;

BehaviorInputs at(double stamp, TargetState target) {
  BehaviorInputs inputs;
  inputs.stamp = stamp;
  inputs.target = target;
  inputs.moving = true;
  return inputs;
}

TEST(BehaviorMachine, RecognizesFirstThenServoesOnTheSeenTarget) {
  BehaviorMachine machine;
  EXPECT_EQ(machine.update(at(0.0, TargetState::visible)), Behavior::recognize);
  EXPECT_EQ(machine.update(at(0.1, TargetState::visible)), Behavior::goal_driven);
  EXPECT_FALSE(machine.finished());
}

TEST(BehaviorMachine, FollowsTheThesisFlowThroughALoss) {
  BehaviorMachine machine;
  machine.update(at(0.0, TargetState::visible));
  machine.update(at(0.1, TargetState::visible));
  BehaviorInputs avoiding = at(0.2, TargetState::visible);
  avoiding.avoiding = true;
  EXPECT_EQ(machine.update(avoiding), Behavior::avoid);
  avoiding = at(0.3, TargetState::estimated);
  avoiding.avoiding = true;
  EXPECT_EQ(machine.update(avoiding), Behavior::estimate);
  // Obstacle avoided, target still lost: turn towards the virtual target ...
  EXPECT_EQ(machine.update(at(0.4, TargetState::estimated)), Behavior::reacquire);
  EXPECT_EQ(machine.update(at(0.5, TargetState::estimated)), Behavior::reacquire);
  // ... until it is in front; then servo on it while the detector looks for the real one.
  BehaviorInputs aligned = at(0.6, TargetState::estimated);
  aligned.heading_aligned = true;
  EXPECT_EQ(machine.update(aligned), Behavior::goal_driven);
  EXPECT_EQ(machine.reacquisitions(), 0);
  EXPECT_EQ(machine.update(at(0.7, TargetState::visible)), Behavior::goal_driven);
  EXPECT_TRUE(machine.reacquired_now());
  EXPECT_EQ(machine.reacquisitions(), 1);
  BehaviorInputs arrived = at(0.8, TargetState::visible);
  arrived.at_goal = true;
  EXPECT_EQ(machine.update(arrived), Behavior::stop);
  EXPECT_TRUE(machine.finished());
  EXPECT_EQ(machine.update(at(0.9, TargetState::visible)), Behavior::stop);
  EXPECT_EQ(machine.stops_for_recognition(), 0);
}

TEST(BehaviorMachine, ReacquiresWithoutTurningWhenTheTargetComesBackDuringTheTurn) {
  BehaviorMachine machine;
  machine.update(at(0.0, TargetState::visible));
  BehaviorInputs avoiding = at(0.1, TargetState::estimated);
  avoiding.avoiding = true;
  machine.update(avoiding);
  EXPECT_EQ(machine.update(at(0.2, TargetState::estimated)), Behavior::reacquire);
  EXPECT_EQ(machine.update(at(0.3, TargetState::visible)), Behavior::goal_driven);
  EXPECT_EQ(machine.reacquisitions(), 1);
}

TEST(BehaviorMachine, ReachingTheGoalNeedsTheRealTarget) {
  BehaviorMachine machine;
  machine.update(at(0.0, TargetState::visible));
  BehaviorInputs virtual_arrival = at(0.1, TargetState::estimated);
  virtual_arrival.at_goal = true;
  EXPECT_EQ(machine.update(virtual_arrival), Behavior::goal_driven);
  EXPECT_FALSE(machine.finished());
}

TEST(BehaviorMachine, ADockedArrivalStopsAnAvoidanceUnderWayAndAnotherStopDoesNot) {
  BehaviorMachine machine;
  machine.update(at(0.0, TargetState::visible));
  BehaviorInputs arrival = at(0.1, TargetState::visible);
  arrival.avoiding = true;
  arrival.at_goal = true;
  EXPECT_EQ(machine.update(arrival), Behavior::avoid);  // e.g. the error-growth stop: the avoidance goes on
  arrival.stamp = 0.2;
  arrival.docked = true;  // the final approach within its tolerances
  EXPECT_EQ(machine.update(arrival), Behavior::stop);
  EXPECT_TRUE(machine.finished());
}

TEST(BehaviorMachine, SearchesWhenNeverSeenAndFailsAfterTheTimeout) {
  BehaviorMachine machine({.search_timeout = 5.0, .lost_timeout = 60.0});
  EXPECT_EQ(machine.update(at(0.0, TargetState::absent)), Behavior::recognize);
  EXPECT_EQ(machine.update(at(0.1, TargetState::absent)), Behavior::search);
  EXPECT_EQ(machine.update(at(5.0, TargetState::absent)), Behavior::search);
  EXPECT_EQ(machine.update(at(5.2, TargetState::absent)), Behavior::failed);
  EXPECT_TRUE(machine.finished());
  EXPECT_THAT(machine.failure_reason(), ::testing::HasSubstr("not found within 5 s"));
}

TEST(BehaviorMachine, FailsWhenTheTargetStaysLostTooLong) {
  BehaviorMachine machine({.search_timeout = 30.0, .lost_timeout = 2.0});
  machine.update(at(0.0, TargetState::visible));
  machine.update(at(1.0, TargetState::estimated));
  EXPECT_EQ(machine.update(at(2.9, TargetState::estimated)), Behavior::goal_driven);
  EXPECT_EQ(machine.update(at(3.1, TargetState::estimated)), Behavior::failed);
  EXPECT_THAT(machine.failure_reason(), ::testing::HasSubstr("lost for more than 2 s"));
}

TEST(BehaviorMachine, StaleLaserStopsSafelyAndResumes) {
  BehaviorMachine machine;
  machine.update(at(0.0, TargetState::visible));
  machine.update(at(0.1, TargetState::visible));
  BehaviorInputs stale = at(0.2, TargetState::visible);
  stale.laser_ok = false;
  EXPECT_EQ(machine.update(stale), Behavior::safe_stop);
  stale.stamp = 0.3;
  EXPECT_EQ(machine.update(stale), Behavior::safe_stop);
  EXPECT_EQ(machine.update(at(0.4, TargetState::visible)), Behavior::goal_driven);
}

TEST(BehaviorMachine, WithoutLossHandlingALossStopsTheRobotToRecognizeAndIsCounted) {
  BehaviorMachine machine;
  machine.update(at(0.0, TargetState::visible));
  machine.update(at(0.1, TargetState::visible));
  BehaviorInputs lost = at(0.2, TargetState::absent);
  lost.loss_handling = false;
  EXPECT_EQ(machine.update(lost), Behavior::recognize);
  EXPECT_TRUE(machine.stopped_for_recognition_now());
  lost.stamp = 0.3;
  lost.moving = false;
  EXPECT_EQ(machine.update(lost), Behavior::recognize);
  EXPECT_EQ(machine.stops_for_recognition(), 1);
  EXPECT_EQ(machine.update(at(0.4, TargetState::visible)), Behavior::goal_driven);
}

TEST(BehaviorMachine, WithoutLossHandlingALossDuringAnAvoidanceAlsoStopsTheRobotToRecognize) {
  BehaviorMachine machine;
  machine.update(at(0.0, TargetState::visible));
  BehaviorInputs avoiding = at(0.1, TargetState::visible);
  avoiding.avoiding = true;
  avoiding.loss_handling = false;
  EXPECT_EQ(machine.update(avoiding), Behavior::avoid);
  avoiding.stamp = 0.2;
  avoiding.target = TargetState::absent;
  EXPECT_EQ(machine.update(avoiding), Behavior::recognize);
  EXPECT_EQ(machine.stops_for_recognition(), 1);
}

TEST(BehaviorMachine, RejectsTimeoutsThatAreNotPositive) {
  EXPECT_THROW(BehaviorMachine({.search_timeout = 0.0, .lost_timeout = 1.0}), vsnav::ConfigError);
  EXPECT_THROW(BehaviorMachine({.search_timeout = 1.0, .lost_timeout = -1.0}), vsnav::ConfigError);
}

}  // namespace
