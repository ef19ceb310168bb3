#include "vsnav/laser/segment_merging.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "laser/scan_scenes.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/laser/isolated_point_filter.hpp"
#include "vsnav/laser/segmentation.hpp"

namespace vsnav::laser {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

PointGroups clusters_of(const testutil::Scene& scene, const MergeParams& params = {}) {
  const auto points = remove_isolated_points(valid_points(testutil::cast_scan(scene)));
  return merge_segments(points, segment_scan(points), params);
}

TEST(SegmentMerging, TwoBoxesCloserThanTheLargeGapThresholdAreOneObstacle) {
  // 0.15 m of free space between the boxes at 2 m: a gap of ≈ 4° (large), end points 0.15 m apart. With the
  // thesis's 0.2 m SEF already bridges it; a finer SEF splits them and merging joins them again.
  testutil::Scene scene;
  scene.box({2.0, 0.325}, 0.4, 0.5, 0.0).box({2.0, -0.325}, 0.4, 0.5, 0.0);
  const auto points = remove_isolated_points(valid_points(testutil::cast_scan(scene)));
  const auto segments = segment_scan(points, {0.1, 3});
  ASSERT_EQ(segments.size(), 2U);
  EXPECT_EQ(merge_segments(points, segments).size(), 1U);
  MergeParams strict;
  strict.large_gap_distance = 0.1;
  EXPECT_EQ(merge_segments(points, segments, strict).size(), 2U);
  EXPECT_EQ(clusters_of(scene).size(), 1U);
}

TEST(SegmentMerging, TwoBoxesARobotCanPassBetweenStayApart) {
  testutil::Scene scene;
  scene.box({2.0, 0.5}, 0.4, 0.5, 0.0).box({2.0, -0.5}, 0.4, 0.5, 0.0);  // 0.5 m apart
  EXPECT_EQ(clusters_of(scene).size(), 2U);
}

TEST(SegmentMerging, ADepthStepAcrossASmallGapIsMerged) {
  // A box 0.4 m in front of another, overlapping as seen from the laser: the segments meet with no beam
  // between them and a 0.4 m jump (more than SEF's 0.2 m, less than the small-gap 0.6 m).
  testutil::Scene scene;
  scene.box({2.0, 0.3}, 0.2, 0.6, 0.0).box({2.4, -0.3}, 0.2, 0.6, 0.0);
  const auto points = remove_isolated_points(valid_points(testutil::cast_scan(scene)));
  EXPECT_EQ(segment_scan(points).size(), 2U);
  EXPECT_EQ(clusters_of(scene).size(), 1U);
  MergeParams strict;
  strict.small_gap_distance = 0.3;
  EXPECT_EQ(clusters_of(scene, strict).size(), 2U);
}

TEST(SegmentMerging, AWallSplitByLostReturnsIsOneObstacle) {
  auto scan = testutil::cast_scan(testutil::Scene().polyline({{2.0, -2.0}, {2.0, 2.0}}));
  // Five lost returns in the middle: 1.76° of gap, the ends ≈ 0.06 m apart.
  for (std::size_t i = 338; i < 343; ++i) {
    scan.ranges[i] = std::numeric_limits<double>::quiet_NaN();
  }
  const auto points = valid_points(scan);
  SegmentationParams fine;
  fine.break_distance = 0.03;  // the wall's beam spacing is ≈ 0.012 m near the middle, the hole ≈ 0.074 m
  const auto segments = segment_scan(points, fine);
  ASSERT_EQ(segments.size(), 2U);
  EXPECT_EQ(merge_segments(points, segments).size(), 1U);
}

TEST(SegmentMerging, KeepsEveryPointOfMergedSegmentsInBeamOrder) {
  testutil::Scene scene;
  scene.box({2.0, 0.325}, 0.4, 0.5, 0.0).box({2.0, -0.325}, 0.4, 0.5, 0.0);
  const auto points = remove_isolated_points(valid_points(testutil::cast_scan(scene)));
  const auto segments = segment_scan(points);
  const auto clusters = merge_segments(points, segments);
  std::size_t total = 0;
  for (const IndexRange& s : segments) {
    total += s.size();
  }
  ASSERT_EQ(clusters.size(), 1U);
  EXPECT_EQ(clusters[0].size(), total);
  for (std::size_t i = 1; i < clusters[0].size(); ++i) {
    EXPECT_GT(std::atan2(clusters[0][i].y(), clusters[0][i].x()), std::atan2(clusters[0][i - 1].y(), clusters[0][i - 1].x()));
  }
}

TEST(SegmentMerging, AnObjectAcrossTheSeamOfAFullTurnScanIsOneCluster) {
  // A 360° scanner (0.25° steps from −π) and a box straight behind it, cut in two by the seam at ±π.
  LaserScan header = testutil::urg04lx_scan_header(1440);
  header.angle_min = -geometry::pi;
  header.angle_increment = 2.0 * geometry::pi / 1440.0;
  testutil::Scene scene;
  scene.box({-2.0, 0.0}, 0.4, 0.8, 0.2).box({2.0, 0.0}, 0.4, 0.8, 0.0);
  const auto points = remove_isolated_points(valid_points(testutil::cast_scan(scene, header)));
  const auto segments = segment_scan(points);
  ASSERT_EQ(segments.size(), 3U);  // the box ahead, and the one behind in two pieces
  const auto clusters = merge_segments(points, segments);
  ASSERT_EQ(clusters.size(), 2U);
  const auto behind = clusters[0];  // the joined cluster takes the first place
  EXPECT_EQ(behind.size(), segments[0].size() + segments[2].size());
  for (std::size_t i = 1; i < behind.size(); ++i) {
    EXPECT_LT((behind[i] - behind[i - 1]).norm(), 0.05);  // one run round the seam, no jump
  }
}

TEST(SegmentMerging, TheSeamOfA240DegreeScanJoinsNothingBeyondTheLaser) {
  // Walls at both ends of the sweep, 120° apart across the dead zone behind the laser.
  testutil::Scene scene;
  scene.polyline({{-1.0, 1.5}, {-0.2, 1.5}}).polyline({{-0.2, -1.5}, {-1.0, -1.5}});
  EXPECT_EQ(clusters_of(scene).size(), 2U);
}

TEST(SegmentMerging, NoSegmentGivesNoCluster) { EXPECT_TRUE(merge_segments({}, {}).empty()); }

TEST(SegmentMerging, RejectsBadParameters) {
  MergeParams params;
  params.small_gap_max_angle = -1.0;
  EXPECT_THAT([&] { validate(params); }, ThrowsMessage<ConfigError>(HasSubstr("laser.merge.small_gap_max_angle")));
}

}  // namespace
}  // namespace vsnav::laser
