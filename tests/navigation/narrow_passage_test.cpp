#include "vsnav/navigation/narrow_passage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vsnav/geometry/angle.hpp"

namespace {

using vsnav::geometry::PathError;
using vsnav::geometry::Pose2;
using vsnav::laser::PointGroups;
using vsnav::navigation::find_narrow_passage;
using vsnav::navigation::NarrowPassage;
using vsnav::navigation::passage_middle_error;
using vsnav::navigation::lies_ahead;

constexpr double kD0 = 0.6;

// Returns every `step` [m] along y = `y` from x = `from` to `to`, added to the group being built.
void add_face(PointGroups& groups, double y, double from, double to, double step) {
  for (double x = from; x <= to + 1e-9; x += step) {
    groups.add_point({x, y});
  }
}

// Group 0: the face y = 0 of a square post 0.2 m wide (the avoided obstacle); group 1: a wall along y = `wall_y`.
PointGroups post_and_wall(double wall_y) {
  PointGroups groups;
  add_face(groups, 0.0, -0.1, 0.1, 0.01);
  groups.close_group();
  add_face(groups, wall_y, -2.0, 2.0, 0.01);
  groups.close_group();
  return groups;
}

TEST(NarrowPassage, TheWidthIsTheSameWhereverTheRobotStandsInIt) {
  const PointGroups groups = post_and_wall(0.875);
  for (const double y : {0.3, 0.4375, 0.55}) {
    const auto passage = find_narrow_passage({0.0, y}, groups, 0, nullptr, kD0);
    ASSERT_TRUE(passage.has_value()) << y;
    EXPECT_NEAR(passage->width, 0.875, 1e-9) << y;
    EXPECT_NEAR(passage->across_point.y(), 0.875, 1e-12) << y;
  }
}

TEST(NarrowPassage, APassageWiderThanTwoEnvelopesIsNone) {
  EXPECT_FALSE(find_narrow_passage({0.0, 0.5}, post_and_wall(1.21), 0, nullptr, kD0).has_value());
  EXPECT_TRUE(find_narrow_passage({0.0, 0.5}, post_and_wall(1.19), 0, nullptr, kD0).has_value());
}

TEST(NarrowPassage, OnlyWhatIsAcrossCountsNotTheAvoidedObstacleOrWhatIsBeside) {
  PointGroups groups;
  add_face(groups, 0.0, -0.1, 0.1, 0.01);
  add_face(groups, 0.9, 0.0, 0.1, 0.01);  // the avoided obstacle's own face, across from the robot: not the other side
  groups.close_group();
  add_face(groups, 0.17, 0.47, 0.52, 0.01);  // beside the obstacle, 70° off its normal through the robot
  groups.close_group();
  EXPECT_FALSE(find_narrow_passage({0.0, 0.4}, groups, 0, nullptr, kD0).has_value());
}

TEST(NarrowPassage, RememberedPointsCloseAPassageToo) {
  PointGroups post;
  add_face(post, 0.0, -0.1, 0.1, 0.01);
  post.close_group();
  PointGroups remembered;
  remembered.add_point({0.1, 0.9});  // 6° off the normal through the robot
  remembered.close_group();
  const auto passage = find_narrow_passage({0.0, 0.4}, post, 0, &remembered, kD0);
  ASSERT_TRUE(passage.has_value());
  // From the post's face, between its point nearest the robot and its point nearest the remembered one.
  EXPECT_GT(passage->width, 0.9);
  EXPECT_LT(passage->width, std::hypot(0.1, 0.9));
}

TEST(NarrowPassage, BetweenParallelSidesTheMiddleLineRunsAlongThemHalfWayAcross) {
  const NarrowPassage passage{{0.0, 0.0}, {0.0, 1.0}, 1.0};
  for (const double y : {0.2, 0.5, 0.9}) {
    for (const double heading : {-0.4, 0.0, 0.3}) {
      const PathError ahead = passage_middle_error({0.0, y, heading}, passage, 0.1);
      EXPECT_NEAR(ahead.lateral_distance, y - 0.5, 1e-12) << y;  // > 0: left of a path going +x
      EXPECT_NEAR(ahead.heading_error, heading, 1e-12);
      EXPECT_EQ(ahead.curvature, 0.0);
      const PathError back = passage_middle_error({0.0, y, heading}, passage, 3.0);
      EXPECT_NEAR(back.lateral_distance, 0.5 - y, 1e-12) << y;
    }
  }
}

// Between a post's point at the origin and the wall y = −1, the middle is the parabola y = (x² − 1) / 2.
TEST(NarrowPassage, BesideAPostTheMiddleLineIsTheParabolasTangentAndItsDistanceToFirstOrder) {
  for (const double x : {-0.8, -0.4, 0.0, 0.3, 0.7}) {
    const double middle_y = 0.5 * (x * x - 1.0);
    const double slope_angle = std::atan(x);  // dy/dx = x
    const Eigen::Vector2d across(x, -1.0);
    const PathError on = passage_middle_error({x, middle_y, 0.0}, {{0.0, 0.0}, across, 1.0}, 0.0);
    EXPECT_NEAR(on.lateral_distance, 0.0, 1e-12) << x;
    EXPECT_NEAR(on.heading_error, -slope_angle, 1e-12) << x;
    const double normal_step = 0.01;  // off the middle, towards the post
    const Eigen::Vector2d off =
        Eigen::Vector2d(x, middle_y) + normal_step * Eigen::Vector2d(-std::sin(slope_angle), std::cos(slope_angle));
    const Eigen::Vector2d off_across(off.x(), -1.0);
    const PathError near = passage_middle_error({off.x(), off.y(), 0.0}, {{0.0, 0.0}, off_across, 1.0}, 0.0);
    EXPECT_NEAR(near.lateral_distance, normal_step, 1e-3) << x;
  }
}

// A door 1 m wide in the wall x = 0, its jambs at y = ±0.5: the upper wall is avoided, the lower one is across.
PointGroups door_in_a_wall() {
  PointGroups groups;
  for (int i = 0; i <= 200; ++i) {
    groups.add_point({0.0, 0.5 + 0.01 * i});
  }
  groups.close_group();
  for (int i = 0; i <= 200; ++i) {
    groups.add_point({0.0, -0.5 - 0.01 * i});
  }
  groups.close_group();
  return groups;
}

TEST(NarrowPassage, ADoorIsCrossedAlongItsMiddleFromJustBeforeIt) {
  const PointGroups door = door_in_a_wall();
  const auto passage = find_narrow_passage({-0.5, 0.1}, door, 0, nullptr, kD0);  // the jamb 51° off
  ASSERT_TRUE(passage.has_value());
  // Each jamb is a wall's end seen along the wall: the lower quartile of the returns within 5 cm is 1 cm behind it.
  EXPECT_NEAR(passage->width, 1.02, 1e-9);
  const PathError error = passage_middle_error({-0.5, 0.1, 0.0}, *passage, 0.3);
  EXPECT_NEAR(error.lateral_distance, 0.1, 0.005);  // left of the door's middle line y = 0
  EXPECT_NEAR(error.heading_error, 0.0, 0.15);  // through the door: linearised 0.5 m before it, within 6°
  EXPECT_FALSE(find_narrow_passage({-1.0, 0.1}, door, 0, nullptr, kD0).has_value());  // 68° off the normal
}

TEST(NarrowPassage, TheAvoidedObstaclesOwnPointsRememberedOffByDriftAreNotTheOtherSide) {
  PointGroups wall;  // the avoided wall y = 0 up to its end at the origin
  for (int i = 0; i <= 100; ++i) {
    wall.add_point({-0.01 * i, 0.0});
  }
  wall.close_group();
  PointGroups remembered;  // the same wall seen 3 cm nearer from an odometry that has drifted, one point per cell
  for (int i = 0; i <= 20; ++i) {
    remembered.add_point({-0.05 * i, 0.03});
  }
  remembered.close_group();
  const Eigen::Vector2d robot(-0.2, 0.5);
  EXPECT_FALSE(find_narrow_passage(robot, wall, 0, &remembered, kD0).has_value());
  remembered.add_point({-0.3, 0.8});  // something across
  remembered.close_group();
  const auto passage = find_narrow_passage(robot, wall, 0, &remembered, kD0);
  ASSERT_TRUE(passage.has_value());
  EXPECT_NEAR(passage->width, std::hypot(0.1, 0.8), 0.005);  // from the wall's point nearest the robot
}

TEST(NarrowPassage, ACylinderSeenAsAFewReturnsNowAndTheRestRememberedIsNotAPassageAcrossItself) {
  // A cylinder of 0.25 m radius at the origin, the robot beside it turned away: the scan shows its top, 60°…92°;
  // the memory its side, 100°…254°, one point per 0.05 m cell. From the top to the side at 188° is a chord 0.36 m
  // long with the robot beside it, inside the cylinder.
  const auto on_cylinder = [](double degrees) {
    const double angle = degrees * vsnav::geometry::pi / 180.0;
    return Eigen::Vector2d(0.25 * std::cos(angle), 0.25 * std::sin(angle));
  };
  PointGroups seen;
  for (double degrees = 60.0; degrees <= 92.0; degrees += 0.5) {
    seen.add_point(on_cylinder(degrees));
  }
  seen.close_group();
  PointGroups remembered;
  for (double degrees = 100.0; degrees <= 254.0; degrees += 11.0) {  // 0.048 m apart
    remembered.add_point(on_cylinder(degrees));
  }
  remembered.close_group();
  const Eigen::Vector2d robot(-0.56, 0.335);
  EXPECT_FALSE(find_narrow_passage(robot, seen, 0, &remembered, kD0).has_value());
  // With a post across, 0.6 m from the cylinder's top, there is a passage.
  remembered.add_point({-0.45, 0.75});
  remembered.close_group();
  const auto passage = find_narrow_passage(robot, seen, 0, &remembered, kD0);
  ASSERT_TRUE(passage.has_value());
  EXPECT_NEAR(passage->across_point.x(), -0.45, 1e-9);
}

// Two faces 0.74 m apart, each return σ = 1 cm off its face (a laser's range noise, along the normal here).
PointGroups noisy_faces(unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  PointGroups groups;
  for (double x = -0.5; x <= 0.5; x += 0.005) {
    groups.add_point({x, noise(random)});
  }
  groups.close_group();
  for (double x = -0.5; x <= 0.5; x += 0.005) {
    groups.add_point({x, 0.74 + noise(random)});
  }
  groups.close_group();
  return groups;
}

TEST(NarrowPassage, NoisyReturnsLocateEachSideNotTheirNearestExtreme) {
  double sum = 0.0;
  constexpr int kSeeds = 100;
  for (unsigned seed = 0; seed < kSeeds; ++seed) {
    const PointGroups groups = noisy_faces(seed);
    const auto passage = find_narrow_passage({0.0, 0.37}, groups, 0, nullptr, kD0);
    ASSERT_TRUE(passage.has_value()) << seed;
    // The nearest returns across are about 5 cm nearer than the faces: a gap the robot fits through with its
    // 0.70 m refused. The lower quartile is about 0.7 σ in front of each face.
    EXPECT_GT(passage->width, 0.70) << seed;
    EXPECT_LT(passage->width, 0.745) << seed;
    sum += passage->width;
  }
  EXPECT_NEAR(sum / kSeeds, 0.74 - 2 * 0.67 * 0.01, 0.005);
}

TEST(NarrowPassage, AnOutlierReturnIsNotASide) {
  PointGroups groups;
  add_face(groups, 0.0, -0.5, 0.5, 0.005);
  groups.add_point({0.0, 0.1});  // the avoided side's outlier, nearest the robot
  groups.close_group();
  add_face(groups, 0.74, -0.5, 0.5, 0.005);
  groups.add_point({0.02, 0.66});  // an outlier 8 cm short of the wall across
  groups.close_group();
  const auto passage = find_narrow_passage({0.0, 0.37}, groups, 0, nullptr, kD0);
  ASSERT_TRUE(passage.has_value());
  EXPECT_NEAR(passage->width, 0.74, 1e-9);
  EXPECT_NEAR(passage->avoided_point.y(), 0.0, 1e-12);
  EXPECT_NEAR(passage->across_point.y(), 0.74, 1e-12);
}

TEST(NarrowPassage, APassageLiesAheadOnlyWithItsFarSideAheadOfTheRobot) {
  // A gap 0.5 m wide between a post and a wall, the robot 0.3 m before it: going on, it lies ahead; going back, it
  // does not.
  const PointGroups gap = post_and_wall(0.5);
  const auto passage = find_narrow_passage({-0.4, 0.25}, gap, 0, nullptr, kD0);
  ASSERT_TRUE(passage.has_value());
  EXPECT_TRUE(lies_ahead({-0.4, 0.25}, 0.0, *passage));
  EXPECT_TRUE(lies_ahead({-0.4, 0.25}, 0.6, *passage));
  EXPECT_FALSE(lies_ahead({-0.4, 0.25}, M_PI, *passage));

  // Along a corridor's wall (y = 0, avoided) 0.7 m from it, past the end of a box standing against it
  // (x = −0.45, 0.38 m deep): the passage found runs diagonally from the wall below the robot back to the box's
  // corner; its middle is ahead along a way round converging on the wall by 25°, the box behind.
  PointGroups corridor;
  add_face(corridor, 0.0, -0.43, 2.0, 0.01);
  corridor.close_group();
  for (double y = 0.02; y <= 0.38 + 1e-9; y += 0.01) {
    corridor.add_point({-0.45, y});
  }
  corridor.close_group();
  const Eigen::Vector2d robot(-0.07, 0.7);
  const auto diagonal = find_narrow_passage(robot, corridor, 0, nullptr, 0.35);
  ASSERT_TRUE(diagonal.has_value());
  EXPECT_LT(diagonal->width, 0.7);
  const double converging = -0.44;  // [rad] −25°
  const Eigen::Vector2d way(std::cos(converging), std::sin(converging));
  EXPECT_GT((diagonal->middle() - robot).dot(way), 0.0);
  EXPECT_FALSE(lies_ahead(robot, converging, *diagonal));
  EXPECT_TRUE(lies_ahead(robot, M_PI + 0.5, *diagonal));  // back along the corridor, down towards the box
}

TEST(NarrowPassage, APassageTheRobotHasComeOutOfGivesWayToTheOneAhead) {
  // A post's face (y = 0, avoided) with the robot 0.6 m above it; a jamb's face 0.95 m from the post 59° to the
  // left, a wall's end 1 m from it 30° to the right. Going round to the right and away from the post (65° off
  // its normal), the passage to the jamb is behind the robot by more than half its width.
  PointGroups groups;
  add_face(groups, 0.0, -0.1, 0.1, 0.01);
  groups.close_group();
  const Eigen::Vector2d jamb(-0.95 * std::sin(59.0 * M_PI / 180.0), 0.95 * std::cos(59.0 * M_PI / 180.0));
  for (double y = jamb.y(); y <= 1.2; y += 0.01) {
    groups.add_point({jamb.x(), y});
  }
  groups.close_group();
  add_face(groups, std::cos(M_PI / 6.0), 0.5, 2.0, 0.01);
  groups.close_group();
  const Eigen::Vector2d robot(0.0, 0.6);
  const Eigen::Vector2d way_round(std::sin(65.0 * M_PI / 180.0), std::cos(65.0 * M_PI / 180.0));

  const auto nearest = find_narrow_passage(robot, groups, 0, nullptr, kD0);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_NEAR(nearest->across_point.x(), jamb.x(), 0.02);
  const auto ahead = find_narrow_passage(robot, groups, 0, nullptr, kD0, way_round);
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(ahead->across_point.x(), 0.5, 0.02);
  EXPECT_NEAR(ahead->across_point.y(), std::cos(M_PI / 6.0), 0.02);
  EXPECT_NEAR(ahead->width, 1.0, 0.03);
  // Going back towards the jamb, it is the passage the robot is in.
  const auto back = find_narrow_passage(robot, groups, 0, nullptr, kD0, -way_round);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->across_point.x(), jamb.x(), 0.02);
}

}  // namespace
