#include "vsnav/sim/odometry_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace {

using vsnav::sim::OdometryConfig;
using vsnav::sim::OdometryModel;
using vsnav::geometry::UnicycleVelocity;

OdometryConfig noise_free() {
  OdometryConfig config;
  config.v_sigma = 0.0;
  config.w_sigma = 0.0;
  config.wheel_radius_error = 0.0;
  config.track_width_error = 0.0;
  return config;
}

TEST(OdometryModel, WithoutErrorsIntegratesTheTrueMotion) {
  OdometryModel odometry(noise_free(), 1);
  vsnav::geometry::Pose2 truth;
  for (int k = 0; k < 500; ++k) {
    const UnicycleVelocity velocity{0.3, 0.4 * std::sin(0.01 * k)};
    truth = vsnav::geometry::integrate_unicycle(truth, velocity, 0.02);
    odometry.measure(velocity, 0.02, 0.02 * (k + 1));
  }
  EXPECT_NEAR(odometry.odom_T_robot().x, truth.x, 1e-9);
  EXPECT_NEAR(odometry.odom_T_robot().y, truth.y, 1e-9);
  EXPECT_NEAR(odometry.odom_T_robot().theta, truth.theta, 1e-9);
}

TEST(OdometryModel, WheelRadiusErrorScalesTheDistanceTravelled) {
  OdometryConfig config = noise_free();
  config.wheel_radius_error = 0.02;
  OdometryModel odometry(config, 1);
  for (int k = 0; k < 250; ++k) {
    odometry.measure({0.4, 0.0}, 0.02, 0.02 * (k + 1));  // 2 m straight ahead
  }
  EXPECT_NEAR(odometry.odom_T_robot().x, 2.0 * 1.02, 1e-9);
}

TEST(OdometryModel, TrackWidthErrorSkewsTheHeadingOnEveryTurn) {
  OdometryConfig config = noise_free();
  config.track_width_error = 0.05;
  OdometryModel odometry(config, 1);
  for (int k = 0; k < 100; ++k) {
    odometry.measure({0.0, 0.5 * vsnav::geometry::pi}, 0.01, 0.01 * (k + 1));  // a true quarter turn
  }
  EXPECT_NEAR(odometry.odom_T_robot().theta, 0.5 * vsnav::geometry::pi / 1.05, 1e-9);
}

TEST(OdometryModel, MeasurementNoiseHasTheConfiguredStatistics) {
  OdometryConfig config;
  config.v_sigma = 0.02;
  config.w_sigma = 0.03;
  OdometryModel odometry(config, 9);
  const UnicycleVelocity truth{0.3, 0.2};
  const UnicycleVelocity expected = odometry.biased(truth);
  const int n = 40000;
  double sum_v = 0.0, sum_vv = 0.0, sum_w = 0.0, sum_ww = 0.0, sum_vw = 0.0;
  for (int k = 0; k < n; ++k) {
    const auto reading = odometry.measure(truth, 0.02, 0.02 * k);
    const double ev = reading.velocity.linear - expected.linear;
    const double ew = reading.velocity.angular - expected.angular;
    sum_v += ev;
    sum_vv += ev * ev;
    sum_w += ew;
    sum_ww += ew * ew;
    sum_vw += ev * ew;
  }
  // Standard errors for n = 40 000: mean σ/200, standard deviation σ/283.
  EXPECT_NEAR(sum_v / n, 0.0, 4.0 * 0.02 / 200.0);
  EXPECT_NEAR(sum_w / n, 0.0, 4.0 * 0.03 / 200.0);
  EXPECT_NEAR(std::sqrt(sum_vv / n), 0.02, 4.0 * 0.02 / 283.0);
  EXPECT_NEAR(std::sqrt(sum_ww / n), 0.03, 4.0 * 0.03 / 283.0);
  EXPECT_NEAR(sum_vw / n / (0.02 * 0.03), 0.0, 4.0 / 200.0);  // independent
  EXPECT_NEAR(expected.linear, 0.3 * 1.01, 1e-12);                  // the default radius bias
}

TEST(OdometryModel, SameSeedGivesBitIdenticalReadings) {
  OdometryModel first(OdometryConfig{}, 77);
  OdometryModel second(OdometryConfig{}, 77);
  for (int k = 0; k < 100; ++k) {
    const auto a = first.measure({0.3, 0.1}, 0.02, 0.02 * k);
    const auto b = second.measure({0.3, 0.1}, 0.02, 0.02 * k);
    ASSERT_EQ(a.odom_T_robot.x, b.odom_T_robot.x);
    ASSERT_EQ(a.odom_T_robot.y, b.odom_T_robot.y);
    ASSERT_EQ(a.odom_T_robot.theta, b.odom_T_robot.theta);
  }
}

TEST(OdometryConfig, RejectsANegativeSigma) {
  OdometryConfig config;
  config.v_sigma = -1.0;
  EXPECT_THROW(OdometryModel(config, 0), vsnav::InputError);
}

}  // namespace
