#include "vsnav_ros/sensor_cache.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "vsnav/error.hpp"

namespace vsnav::ros_adapter {
namespace {

laser::LaserScan scan_at(double stamp) {
  laser::LaserScan scan;
  scan.stamp = stamp;
  scan.angle_increment = 0.01;
  scan.range_max = 10.0;
  scan.ranges.assign(10, 2.0);
  return scan;
}

navigation::OdometryReading odometry_at(double stamp) {
  navigation::OdometryReading reading;
  reading.stamp = stamp;
  return reading;
}

const cv::Mat kImage(4, 4, CV_8UC1, cv::Scalar(0));

TEST(SensorCache, JoinsTheLatestScanAndOdometryWithEachImage) {
  SensorCache cache(FreshnessLimits{});
  cache.add_scan(scan_at(9.9));
  cache.add_odometry(odometry_at(9.95));
  cache.add_odometry(odometry_at(10.0));
  const auto frame = cache.frame_for_image(kImage, 10.02);
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->stamp, 10.02);
  ASSERT_TRUE(frame->scan && frame->odom && frame->image);
  EXPECT_EQ(frame->scan->stamp, 9.9);
  EXPECT_EQ(frame->odom->stamp, 10.0);
  EXPECT_EQ(cache.stale_data(10.02), "");
}

TEST(SensorCache, GivesEachReadingToOneFrameOnly) {
  SensorCache cache(FreshnessLimits{});
  cache.add_scan(scan_at(1.0));
  cache.add_odometry(odometry_at(1.0));
  ASSERT_TRUE(cache.frame_for_image(kImage, 1.01)->scan);
  const auto next = cache.frame_for_image(kImage, 1.07);  // a 15 Hz camera is faster than a 10 Hz laser
  ASSERT_TRUE(next);
  EXPECT_FALSE(next->scan);
  EXPECT_FALSE(next->odom);
  EXPECT_EQ(cache.stale_data(1.07), "");  // the readings are not new, but still fresh
}

TEST(SensorCache, NamesEachSensorThatIsMissingOrTooOld) {
  SensorCache cache(FreshnessLimits{0.35, 0.25, 0.5});
  EXPECT_EQ(cache.stale_data(1.0), "no laser scan received; no odometry received");
  cache.add_scan(scan_at(1.0));
  cache.add_odometry(odometry_at(1.0));
  EXPECT_EQ(cache.stale_data(1.3), "odometry 0.30 s old (limit 0.25 s)");
  EXPECT_EQ(cache.stale_data(1.4), "laser scan 0.40 s old (limit 0.35 s); odometry 0.40 s old (limit 0.25 s)");
}

TEST(SensorCache, RefusesAnImageNotAfterThePreviousOne) {
  SensorCache cache(FreshnessLimits{});
  EXPECT_TRUE(cache.frame_for_image(kImage, 2.0));
  EXPECT_FALSE(cache.frame_for_image(kImage, 2.0));
  EXPECT_FALSE(cache.frame_for_image(kImage, 1.0));
  cache.reset();
  EXPECT_TRUE(cache.frame_for_image(kImage, 1.0));  // a new mission may start at any time
}

TEST(SensorCache, WatchdogSaysWhenImagesStopArriving) {
  SensorCache cache(FreshnessLimits{0.35, 0.25, 0.5});
  EXPECT_EQ(cache.missing_images(100.0), "no camera image received");
  cache.image_received(100.0);
  EXPECT_EQ(cache.missing_images(100.4), "");
  EXPECT_EQ(cache.missing_images(100.6), "last camera image 0.60 s old (limit 0.50 s)");
}

TEST(FreshnessLimits, RejectsANonPositiveTimeoutNamingTheParameter) {
  EXPECT_THAT([] { validate(FreshnessLimits{0.35, 0.0, 0.5}); },
              ::testing::ThrowsMessage<ConfigError>(::testing::HasSubstr("~odom_timeout")));
  EXPECT_THROW(SensorCache(FreshnessLimits{0.35, 0.25, -1.0}), ConfigError);
}

}  // namespace
}  // namespace vsnav::ros_adapter
