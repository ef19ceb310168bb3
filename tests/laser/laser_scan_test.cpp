#include "vsnav/laser/laser_scan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::laser {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

LaserScan four_beams(std::vector<double> ranges) {
  LaserScan scan;
  scan.angle_min = -geometry::pi / 4.0;
  scan.angle_increment = geometry::pi / 6.0;
  scan.range_min = 0.1;
  scan.range_max = 5.0;
  scan.ranges = std::move(ranges);
  return scan;
}

TEST(LaserScan, BeamAnglesFollowTheIncrement) {
  const LaserScan scan = four_beams({1.0, 1.0, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(scan.beam_angle(2), -geometry::pi / 4.0 + geometry::pi / 3.0);
  EXPECT_DOUBLE_EQ(scan.angle_max(), -geometry::pi / 4.0 + geometry::pi / 2.0);
}

TEST(ValidPoints, PlacesReturnsAtRangeTimesBeamDirection) {
  const auto points = valid_points(four_beams({1.0, 2.0, 3.0, 4.0}));
  ASSERT_EQ(points.size(), 4U);
  for (std::size_t i = 0; i < 4; ++i) {
    const double angle = -geometry::pi / 4.0 + static_cast<double>(i) * geometry::pi / 6.0;
    const double range = static_cast<double>(i + 1);
    EXPECT_NEAR((points[i].position - range * Eigen::Vector2d(std::cos(angle), std::sin(angle))).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(points[i].range, range);
    EXPECT_DOUBLE_EQ(points[i].angle, angle);
  }
}

TEST(ValidPoints, DropsNanInfinityZeroBelowMinimumAndAtOrBeyondMaximum) {
  const auto points = valid_points(four_beams({kNaN, kInf, -kInf, 0.0, 0.05, 5.0, 7.0, 2.5, 0.1}));
  ASSERT_EQ(points.size(), 2U);
  EXPECT_DOUBLE_EQ(points[0].range, 2.5);
  EXPECT_DOUBLE_EQ(points[1].range, 0.1);  // range_min itself is a measurement
}

TEST(ValidPoints, AllInvalidReturnsGiveNoPointAndNoError) {
  EXPECT_TRUE(valid_points(four_beams({kNaN, kInf, 9.0, 0.0})).empty());
}

TEST(ValidPoints, MountingPoseMovesPointsToTheRobotFrame) {
  // A laser 0.2 m ahead of the robot's origin, turned left by 90°: its x axis is the robot's y axis.
  const geometry::Pose2 robot_T_laser{0.2, 0.0, geometry::pi / 2.0};
  LaserScan scan = four_beams({1.0});
  scan.angle_min = 0.0;
  const auto points = valid_points(scan, robot_T_laser);
  ASSERT_EQ(points.size(), 1U);
  EXPECT_NEAR((points[0].position - Eigen::Vector2d(0.2, 1.0)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(points[0].angle, 0.0);  // the beam angle stays the laser's
}

TEST(ValidPoints, ReusesTheCallersBuffer) {
  std::vector<ScanPoint> buffer(100);
  valid_points(four_beams({1.0, 1.0}), {}, buffer);
  EXPECT_EQ(buffer.size(), 2U);
}

TEST(ValidateScan, RejectsAnEmptyScan) {
  EXPECT_THAT([] { validate(four_beams({})); }, ThrowsMessage<InputError>(HasSubstr("ranges is empty")));
}

TEST(ValidateScan, RejectsAZeroOrNegativeIncrement) {
  for (const double increment : {0.0, -0.01}) {
    LaserScan scan = four_beams({1.0, 1.0});
    scan.angle_increment = increment;
    EXPECT_THAT([&] { validate(scan); }, ThrowsMessage<InputError>(HasSubstr("angle_increment must be > 0")));
  }
}

TEST(ValidateScan, RejectsRangeLimitsThatDoNotMakeSense) {
  LaserScan scan = four_beams({1.0});
  scan.range_max = 0.1;
  EXPECT_THAT([&] { validate(scan); }, ThrowsMessage<InputError>(HasSubstr("range_max")));
  scan = four_beams({1.0});
  scan.range_min = -1.0;
  EXPECT_THAT([&] { validate(scan); }, ThrowsMessage<InputError>(HasSubstr("range_min must be ≥ 0")));
}

TEST(ValidateScan, RejectsNonFiniteHeaderFields) {
  LaserScan scan = four_beams({1.0});
  scan.angle_min = kNaN;
  EXPECT_THAT([&] { validate(scan); }, ThrowsMessage<InputError>(HasSubstr("angle_min must be finite")));
}

TEST(ValidateScan, RejectsASweepOfMoreThanOneTurn) {
  LaserScan scan = four_beams(std::vector<double>(20, 1.0));  // 19 × 30° = 570°
  EXPECT_THAT([&] { validate(scan); }, ThrowsMessage<InputError>(HasSubstr("more than one turn")));
}

}  // namespace
}  // namespace vsnav::laser

namespace {

// 240° in 0.5° beams, every one returning `range` [m] but beam `blocked`, which returns 1 m.
vsnav::laser::LaserScan wide_scan(double range, std::size_t blocked) {
  vsnav::laser::LaserScan scan;
  scan.angle_min = -2.0 * vsnav::geometry::pi / 3.0;
  scan.angle_increment = vsnav::geometry::pi / 360.0;
  scan.range_min = 0.02;
  scan.range_max = 5.6;
  scan.ranges.assign(481, range);
  scan.ranges[blocked] = 1.0;
  return scan;
}

}  // namespace

TEST(LaserScanSees, APointInTheSweepUnlessTheBeamStopsNearerOrItIsBehind) {
  const vsnav::laser::LaserScan scan = wide_scan(4.0, 240);  // beam 240 looks straight ahead
  EXPECT_TRUE(vsnav::laser::sees(scan, {0.0, 2.0}, 0.5));    // 90° left, the beam returns from 4 m
  EXPECT_TRUE(vsnav::laser::sees(scan, {1.2, 0.0}, 0.5));    // ahead, 0.2 m beyond the return: within the slack
  EXPECT_FALSE(vsnav::laser::sees(scan, {2.0, 0.0}, 0.5));   // ahead, behind what the beam hit at 1 m
  EXPECT_FALSE(vsnav::laser::sees(scan, {-2.0, 0.0}, 0.5));  // in the blind sector behind
}

TEST(LaserScanSawThrough, APointNearerThanTheReturnByTheMarginOrWhereNothingEchoed) {
  vsnav::laser::LaserScan scan = wide_scan(4.0, 240);
  EXPECT_TRUE(vsnav::laser::saw_through(scan, {0.0, 3.0}, 0.15));
  EXPECT_FALSE(vsnav::laser::saw_through(scan, {0.0, 3.9}, 0.15));  // on the surface the beam hit
  EXPECT_FALSE(vsnav::laser::saw_through(scan, {1.5, 0.0}, 0.15));  // behind the return at 1 m
  EXPECT_FALSE(vsnav::laser::saw_through(scan, {-2.0, 0.0}, 0.15));  // never looked at
  scan.ranges.assign(scan.ranges.size(), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(vsnav::laser::saw_through(scan, {0.0, 3.0}, 0.15));   // no echo: free out to range_max
  EXPECT_FALSE(vsnav::laser::saw_through(scan, {0.0, 6.0}, 0.15));  // beyond it nothing is known
  scan.ranges.assign(scan.ranges.size(), std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(vsnav::laser::saw_through(scan, {0.0, 3.0}, 0.15));  // a lost return says nothing
}
