// People walking in a simulation (sim::Pedestrians): the attentive ones wait for a robot in their way, the others
// walk their schedule whatever stands in it.

#include "vsnav/sim/pedestrians.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "vsnav/error.hpp"

namespace {

using vsnav::sim::Pedestrians;
using vsnav::sim::Walker;

constexpr double kStep = 1.0 / 30.0;   // [s]
constexpr double kRobotRadius = 0.25;  // [m]

// From x = 2 to x = −2 along y = 0 at 1 m/s, from t = 0.
Walker walking_at_the_origin(bool attentive) {
  Walker walker;
  walker.speed = 1.0;
  walker.path = {{2.0, 0.0}, {-2.0, 0.0}};
  walker.attentive = attentive;
  return walker;
}

TEST(Pedestrians, AnAttentivePersonWaitsWhileTheRobotStandsInItsWayThenWalksOn) {
  Pedestrians people({walking_at_the_origin(true)});
  Eigen::Vector2d robot(0.0, 0.0);
  for (int k = 1; k <= 90; ++k) {  // the robot stands at the origin for 3 s
    people.advance(k * kStep, robot, kRobotRadius);
  }
  // It stopped where its body came within the notice gap of the robot's: x = 0.25 + 0.25 + 0.3.
  const double stop_x = walking_at_the_origin(true).radius + kRobotRadius + Pedestrians::kNoticeGap;
  EXPECT_NEAR(people.states()[0].position.x(), stop_x, 1.0 * kStep + 1e-9);
  EXPECT_EQ(people.states()[0].velocity.norm(), 0.0);
  const double waited = people.waited()[0];
  EXPECT_NEAR(waited, 3.0 - (2.0 - stop_x), 2.0 * kStep);
  robot = {0.0, 2.0};  // out of its way
  for (int k = 91; k <= 120; ++k) {
    people.advance(k * kStep, robot, kRobotRadius);
  }
  EXPECT_DOUBLE_EQ(people.waited()[0], waited);
  EXPECT_NEAR(people.states()[0].position.x(), 2.0 - (120 * kStep - waited), 1e-9);  // its schedule, later by the wait
  EXPECT_NEAR(people.states()[0].velocity.x(), -1.0, 1e-12);
}

TEST(Pedestrians, ADistractedPersonWalksItsScheduleIntoTheRobot) {
  Pedestrians people({walking_at_the_origin(false)});
  for (int k = 1; k <= 60; ++k) {
    people.advance(k * kStep, Eigen::Vector2d::Zero(), kRobotRadius);
  }
  EXPECT_NEAR(people.states()[0].position.x(), 2.0 - 60 * kStep, 1e-9);
  EXPECT_EQ(people.waited()[0], 0.0);
}

TEST(Pedestrians, ARobotBesideOrBehindAnAttentivePersonDoesNotStopIt) {
  // Beside its way by more than the gap allows at 60°, and behind it once it has passed.
  for (const Eigen::Vector2d& robot : {Eigen::Vector2d(0.0, 0.9), Eigen::Vector2d(2.3, 0.0)}) {
    Pedestrians people({walking_at_the_origin(true)});
    for (int k = 1; k <= 90; ++k) {
      people.advance(k * kStep, robot, kRobotRadius);
    }
    EXPECT_EQ(people.waited()[0], 0.0) << robot.transpose();
  }
}

TEST(Pedestrians, TimeCannotGoBack) {
  Pedestrians people({walking_at_the_origin(true)});
  people.advance(1.0, Eigen::Vector2d(5.0, 5.0), kRobotRadius);
  EXPECT_THROW(people.advance(0.5, Eigen::Vector2d(5.0, 5.0), kRobotRadius), vsnav::InputError);
}

}  // namespace
