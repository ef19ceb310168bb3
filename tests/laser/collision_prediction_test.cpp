#include "vsnav/laser/collision_prediction.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::laser {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using geometry::pi;

ControlFunction constant(double v, double omega) {
  return [=](const geometry::Pose2&, double) { return geometry::UnicycleVelocity{v, omega}; };
}

PointGroups groups(const std::vector<std::vector<Eigen::Vector2d>>& clusters) {
  PointGroups result;
  for (const auto& cluster : clusters) {
    result.add_group(cluster);
  }
  return result;
}

// A wall of points every 1 cm along x = x0, |y| ≤ 1.
std::vector<Eigen::Vector2d> wall_at(double x0) {
  std::vector<Eigen::Vector2d> points;
  for (int k = -100; k <= 100; ++k) {
    points.emplace_back(x0, 0.01 * k);
  }
  return points;
}

TEST(CollisionPrediction, DiskDrivingAtAWallTouchesItAfterTheClearanceOverTheSpeed) {
  const auto contact = predict_collision({}, constant(0.2, 0.0), Footprint::disk(0.25), groups({wall_at(1.0)}));
  ASSERT_TRUE(contact.has_value());
  EXPECT_NEAR(contact->time, (1.0 - 0.25) / 0.2, 1e-3 / 0.2);  // exact to the contact tolerance
  EXPECT_NEAR(contact->point.y(), 0.0, 0.005);
  EXPECT_EQ(contact->obstacle, 0U);
  EXPECT_NEAR(contact->frame_T_robot.x, 0.75, 1e-3);
}

// A person (a disk of points, radius 0.25 m) at `centre`.
std::vector<Eigen::Vector2d> person_at(const Eigen::Vector2d& centre) {
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 36; ++k) {
    points.push_back(centre + 0.25 * Eigen::Vector2d(std::cos(k * pi / 18), std::sin(k * pi / 18)));
  }
  return points;
}

TEST(CollisionPrediction, APersonCrossingAheadIsMetWhereItsVelocityTakesItAndNotWhereItWas) {
  // The robot drives along x at 0.3 m/s; the person, 1 m ahead and 1.5 m to the right, walks left at 0.75 m/s
  // and is on the robot's way at t = 2 s, when the robot is 0.4 m short of it.
  const Footprint footprint = Footprint::disk(0.25);
  const PointGroups people = groups({person_at({1.0, -1.5})});
  EXPECT_FALSE(predict_collision({}, constant(0.3, 0.0), footprint, people).has_value());
  const std::vector<Eigen::Vector2d> walking{{0.0, 0.75}};
  const auto contact = predict_collision({}, constant(0.3, 0.0), footprint, people, walking);
  ASSERT_TRUE(contact.has_value());
  // The centres 0.5 m apart: (1 − 0.3 t)² + (1.5 − 0.75 t)² = 0.5².
  const double a = 0.3 * 0.3 + 0.75 * 0.75;
  const double b = -2.0 * (1.0 * 0.3 + 1.5 * 0.75);
  const double c = 1.0 * 1.0 + 1.5 * 1.5 - 0.25;
  const double expected = (-b - std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  EXPECT_NEAR(contact->time, expected, 0.03);  // the person's points are 10° apart on its circle
  EXPECT_NEAR((contact->point - (Eigen::Vector2d(1.0, -1.5) + expected * walking[0])).norm(), 0.25, 0.01);
  // Walking the other way, it is gone before the robot gets there.
  const std::vector<Eigen::Vector2d> away{{0.0, -0.75}};
  EXPECT_FALSE(predict_collision({}, constant(0.3, 0.0), footprint, people, away).has_value());
}

TEST(CollisionPrediction, APersonComingHeadOnIsMetAfterTheGapOverTheClosingSpeed) {
  const std::vector<Eigen::Vector2d> towards{{-1.0, 0.0}};
  const auto contact =
      predict_collision({}, constant(0.3, 0.0), Footprint::disk(0.25), groups({person_at({3.0, 0.0})}), towards);
  ASSERT_TRUE(contact.has_value());
  EXPECT_NEAR(contact->time, (3.0 - 0.5) / 1.3, 1e-3);
}

TEST(CollisionPrediction, VelocitiesOtherThanOnePerObstacleAreAnInputError) {
  const std::vector<Eigen::Vector2d> two{{0.0, 0.0}, {1.0, 0.0}};
  EXPECT_THROW(predict_collision({}, constant(0.3, 0.0), Footprint::disk(0.25), groups({wall_at(1.0)}), two),
               InputError);
}

TEST(CollisionPrediction, NoContactBeyondTheHorizon) {
  CollisionPredictionParams params;
  params.horizon = 3.0;  // 0.6 m at 0.2 m/s, the wall is 0.75 m away
  EXPECT_FALSE(predict_collision({}, constant(0.2, 0.0), Footprint::disk(0.25), groups({wall_at(1.0)}), params));
}

TEST(CollisionPrediction, TurningAwayOnACircleMissesAPointOutsideIt) {
  // The centre of the disk runs on a circle of radius 0.5 about (0, 0.5); a point at (0, 1.9) stays 0.9 m
  // from it, a point at (0.5, 0.5) lies on it a quarter turn ahead.
  const auto footprint = Footprint::disk(0.2);
  CollisionPredictionParams params;
  params.horizon = 20.0;
  EXPECT_FALSE(predict_collision({}, constant(0.2, 0.4), footprint, groups({{{0.0, 1.9}}}), params));
  const auto contact = predict_collision({}, constant(0.2, 0.4), footprint, groups({{{0.5, 0.5}}}), params);
  ASSERT_TRUE(contact.has_value());
  // Contact when the centre's angle φ about (0, 0.5) brings it within 0.2 of the point: chord 0.2 on radius
  // 0.5 short of the quarter turn, φ = π/2 − 2 asin(0.2 / (2 · 0.5)); time φ / ω.
  const double expected = (pi / 2.0 - 2.0 * std::asin(0.2)) / 0.4;
  EXPECT_NEAR(contact->time, expected, 0.01);
}

TEST(CollisionPrediction, ThinObstaclesAreNotSteppedOver) {
  // 1 m/s with a 0.5 s control period: one period covers 0.5 m, more than the 0.1 m disk and the post.
  CollisionPredictionParams params;
  params.control_period = 0.5;
  const auto contact = predict_collision({}, constant(1.0, 0.0), Footprint::disk(0.05), groups({{{0.6, 0.0}}}), params);
  ASSERT_TRUE(contact.has_value());
  EXPECT_NEAR(contact->time, 0.55, 1e-3);
}

TEST(CollisionPrediction, SelectsTheObstacleTouchedFirstAsTheDangerousOne) {
  const auto contact = predict_collision({}, constant(0.2, 0.0), Footprint::disk(0.25),
                                         groups({wall_at(2.0), {{1.0, 0.1}, {1.0, 0.12}}, wall_at(3.0)}));
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->obstacle, 1U);
}

TEST(CollisionPrediction, AsksTheControllerAtEveryPeriod) {
  // A controller that stops the robot once it is 0.3 m along: the wall whose contact a constant command
  // predicts at 0.75 m is never reached.
  const ControlFunction turn_after = [](const geometry::Pose2& pose, double) {
    return pose.x < 0.3 ? geometry::UnicycleVelocity{0.2, 0.0} : geometry::UnicycleVelocity{0.0, 0.0};
  };
  const auto contact = predict_collision({}, turn_after, Footprint::disk(0.25), groups({wall_at(1.0)}));
  EXPECT_FALSE(contact.has_value());
}

TEST(CollisionPrediction, ARectangularFootprintTouchesWithItsFrontEdge) {
  // 0.6 × 0.4 m, origin 0.1 m behind its centre: the front edge is 0.4 m ahead.
  const auto footprint = Footprint::polygon({{0.4, 0.2}, {-0.2, 0.2}, {-0.2, -0.2}, {0.4, -0.2}});
  const auto contact = predict_collision({}, constant(0.2, 0.0), footprint, groups({wall_at(1.0)}));
  ASSERT_TRUE(contact.has_value());
  EXPECT_NEAR(contact->time, 0.6 / 0.2, 1e-3 / 0.2);
}

TEST(CollisionPrediction, ARotatingPolygonSweepsItsCorners) {
  // Turning in place: a long rectangle's corner reaches a point beside it; a disk of the same width would not.
  const auto footprint = Footprint::polygon({{0.5, 0.1}, {-0.5, 0.1}, {-0.5, -0.1}, {0.5, -0.1}});
  const PointGroups post = groups({{{0.0, 0.4}}});
  const auto contact = predict_collision({}, constant(0.0, 0.5), footprint, post);
  ASSERT_TRUE(contact.has_value());
  // At the reported pose the point is on the footprint's outline.
  const geometry::Pose2 robot_T_frame = contact->frame_T_robot.inverse();
  EXPECT_LE(footprint.clearance(robot_T_frame.transform(contact->point)), 1e-3);
  EXPECT_FALSE(predict_collision({}, constant(0.0, 0.5), Footprint::disk(0.1), post));
}

TEST(Footprint, ClearanceIsTheDistanceToTheOutlineAndZeroInside) {
  const auto square = Footprint::polygon({{0.3, 0.3}, {-0.3, 0.3}, {-0.3, -0.3}, {0.3, -0.3}});
  EXPECT_EQ(square.clearance({0.1, -0.2}), 0.0);
  EXPECT_NEAR(square.clearance({1.0, 0.0}), 0.7, 1e-12);
  EXPECT_NEAR(square.clearance({0.6, 0.7}), std::hypot(0.3, 0.4), 1e-12);  // nearest to the corner
  EXPECT_NEAR(square.reach(), std::hypot(0.3, 0.3), 1e-12);
  const auto clockwise = Footprint::polygon({{0.3, -0.3}, {-0.3, -0.3}, {-0.3, 0.3}, {0.3, 0.3}});
  EXPECT_EQ(clockwise.clearance({0.0, 0.0}), 0.0);  // either orientation
  EXPECT_NEAR(Footprint::disk(0.25).clearance({1.0, 0.0}), 0.75, 1e-12);
}

TEST(CollisionPrediction, AlreadyTouchingIsAContactAtTimeZero) {
  const auto contact = predict_collision({}, constant(0.2, 0.0), Footprint::disk(0.25), groups({{{0.1, 0.0}}}));
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->time, 0.0);
}

TEST(CollisionPrediction, NoObstacleNoContact) {
  EXPECT_FALSE(predict_collision({}, constant(0.2, 0.0), Footprint::disk(0.25), PointGroups{}));
}

TEST(CollisionPrediction, RejectsBadInput) {
  EXPECT_THAT([] { Footprint::disk(0.0); }, ThrowsMessage<ConfigError>(HasSubstr("radius")));
  EXPECT_THAT([] { Footprint::polygon({{0.0, 0.0}, {1.0, 0.0}}); },
              ThrowsMessage<ConfigError>(HasSubstr("at least 3 vertices")));
  EXPECT_THAT([] { Footprint::polygon({{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}}); },
              ThrowsMessage<ConfigError>(HasSubstr("zero area")));
  const auto nan_control = constant(std::nan(""), 0.0);
  EXPECT_THAT([&] { predict_collision({}, nan_control, Footprint::disk(0.2), groups({wall_at(1.0)})); },
              ThrowsMessage<InputError>(HasSubstr("non-finite command")));
  CollisionPredictionParams params;
  params.horizon = -1.0;
  EXPECT_THAT([&] { predict_collision({}, constant(0.2, 0.0), Footprint::disk(0.2), groups({wall_at(1.0)}), params); },
              ThrowsMessage<ConfigError>(HasSubstr("laser.collision.horizon")));
}

}  // namespace
}  // namespace vsnav::laser
