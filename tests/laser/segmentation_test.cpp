#include "vsnav/laser/segmentation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "vsnav/error.hpp"

namespace vsnav::laser {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Points along x at the given positions (angles do not matter to segmentation).
std::vector<ScanPoint> points_at(const std::vector<double>& xs) {
  std::vector<ScanPoint> points;
  for (const double x : xs) {
    points.push_back({{x, 0.0}, x, 0.0});
  }
  return points;
}

TEST(Segmentation, BreaksWhereAdjacentPointsAreFartherThanTheThreshold) {
  const auto segments = segment_scan(points_at({0.0, 0.1, 0.2, 0.5, 0.6, 0.7, 0.8}));
  ASSERT_EQ(segments.size(), 2U);
  EXPECT_EQ(segments[0].begin, 0U);
  EXPECT_EQ(segments[0].end, 3U);
  EXPECT_EQ(segments[1].begin, 3U);
  EXPECT_EQ(segments[1].end, 7U);
}

TEST(Segmentation, AGapOfExactlyTheThresholdDoesNotBreak) {
  EXPECT_EQ(segment_scan(points_at({0.0, 0.1, 0.2, 0.4, 0.5, 0.6})).size(), 1U);
}

TEST(Segmentation, DiscardsSegmentsOfFewerThanMinPoints) {
  const auto segments = segment_scan(points_at({0.0, 0.1, 1.0, 1.1, 1.2, 2.0}));
  ASSERT_EQ(segments.size(), 1U);
  EXPECT_EQ(segments[0].begin, 2U);
  EXPECT_EQ(segments[0].size(), 3U);
}

TEST(Segmentation, NoPointsGiveNoSegment) { EXPECT_TRUE(segment_scan(points_at({})).empty()); }

TEST(Segmentation, RejectsBadParameters) {
  EXPECT_THAT([] { validate(SegmentationParams{-0.2, 3}); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.segmentation.break_distance")));
  EXPECT_THAT([] { validate(SegmentationParams{0.2, 0}); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.segmentation.min_points")));
}

}  // namespace
}  // namespace vsnav::laser
