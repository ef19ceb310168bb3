#include "vsnav/geometry/path_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(PathError, RobotLeftOfTheLineHasPositiveLateralDistance) {
  // The line x = 0 followed towards +y (the avoidance simulation of THESIS §5).
  const auto projection = project_on_line({-0.5, 2.0}, {0.0, 0.0}, {0.0, 3.0});
  EXPECT_NEAR(projection.signed_distance, 0.5, 1e-15);
  EXPECT_NEAR(projection.parameter, 2.0, 1e-15);
  EXPECT_NEAR(projection.tangent_angle, pi / 2.0, 1e-15);
  EXPECT_LT((projection.point - Eigen::Vector2d(0.0, 2.0)).norm(), 1e-15);
  EXPECT_NEAR(project_on_line({0.25, 1.0}, {0.0, 0.0}, {0.0, 1.0}).signed_distance, -0.25, 1e-15);
}

TEST(PathError, HeadingErrorIsRobotHeadingMinusPathDirection) {
  const auto projection = project_on_line({0.0, 0.0}, {0.0, 0.0}, {0.0, 1.0});
  const PathError e = path_error(projection, deg_to_rad(-170.0));
  EXPECT_NEAR(e.heading_error, deg_to_rad(100.0), 1e-12);  // wrapped: −170° − 90° = −260° ≡ 100°
  EXPECT_NEAR(e.lateral_distance, 0.0, 1e-15);
  EXPECT_EQ(e.curvature, 0.0);
}

TEST(PathError, LineNeedsADirection) {
  EXPECT_THAT([] { project_on_line({0, 0}, {0, 0}, {0, 0}); }, ThrowsMessage<InputError>(HasSubstr("zero vector")));
}

}  // namespace
}  // namespace vsnav::geometry
