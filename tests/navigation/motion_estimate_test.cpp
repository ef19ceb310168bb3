#include "vsnav/navigation/motion_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "vsnav/error.hpp"

namespace {

using vsnav::navigation::OdometryReading;
using vsnav::navigation::SensorFrame;
using vsnav::navigation::WheelOdometry;

SensorFrame frame(double stamp, std::optional<OdometryReading> odom) {
  SensorFrame f;
  f.stamp = stamp;
  f.odom = odom;
  return f;
}

TEST(WheelOdometry, IsInvalidUntilTheFirstReading) {
  WheelOdometry odometry;
  EXPECT_FALSE(odometry.update(frame(0.0, std::nullopt)).valid);
  EXPECT_TRUE(odometry.update(frame(0.1, OdometryReading{0.1, {1.0, 2.0, 0.5}, 0.0, 0.0})).valid);
}

TEST(WheelOdometry, MovesTheLastReadingToTheTickWithItsVelocity) {
  WheelOdometry odometry;
  odometry.update(frame(1.0, OdometryReading{1.0, {0.0, 0.0, 0.0}, 0.2, 0.0}));
  const auto estimate = odometry.update(frame(1.5, std::nullopt));
  EXPECT_NEAR(estimate.odom_T_robot.x, 0.1, 1e-12);  // 0.5 s at 0.2 m/s
  EXPECT_NEAR(estimate.odom_T_robot.y, 0.0, 1e-12);
  // A turn on the spot: the heading moves, the position does not.
  odometry.update(frame(2.0, OdometryReading{1.9, {0.0, 0.0, 0.0}, 0.0, 0.5}));
  const auto turned = odometry.update(frame(2.1, std::nullopt));
  EXPECT_NEAR(turned.odom_T_robot.theta, 0.1, 1e-12);  // 0.2 s since the reading at 0.5 rad/s
}

TEST(WheelOdometry, IgnoresReadingsOlderThanTheLast) {
  WheelOdometry odometry;
  odometry.update(frame(1.0, OdometryReading{1.0, {1.0, 0.0, 0.0}, 0.0, 0.0}));
  const auto estimate = odometry.update(frame(1.1, OdometryReading{0.5, {5.0, 0.0, 0.0}, 0.0, 0.0}));
  EXPECT_NEAR(estimate.odom_T_robot.x, 1.0, 1e-12);
}

TEST(WheelOdometry, RefusesNonFiniteReadings) {
  WheelOdometry odometry;
  EXPECT_THROW(odometry.update(frame(0.0, OdometryReading{0.0, {std::nan(""), 0.0, 0.0}, 0.0, 0.0})),
               vsnav::InputError);
}

TEST(MotionSource, NamesTheAvailableSources) {
  EXPECT_EQ(vsnav::navigation::motion_source_from_name("odometry"), vsnav::navigation::MotionSource::wheel_odometry);
  EXPECT_THROW(vsnav::navigation::motion_source_from_name("gps"), vsnav::ConfigError);
  EXPECT_EQ(vsnav::navigation::make_motion_estimator(vsnav::navigation::MotionSource::wheel_odometry)->name(),
            "odometry");
}

}  // namespace
