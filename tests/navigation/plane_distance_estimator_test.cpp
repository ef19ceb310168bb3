#include "vsnav/navigation/plane_distance_estimator.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "support/random.hpp"
#include "vsnav/geometry/se3.hpp"

namespace {

using vsnav::navigation::PlaneDistanceEstimator;
namespace testutil = vsnav::testutil;

// A camera in the odometry frame and the poster's centre Q seen from it in units of d*: p = Rᵀ(Q − c)/d*.
struct View {
  Eigen::Isometry3d odom_T_cam;
  Eigen::Vector3d cam_centre_unit;
};

View view_of(const Eigen::Vector3d& odom_centre, double plane_distance, const Eigen::Isometry3d& odom_T_cam) {
  return {odom_T_cam, odom_T_cam.linear().transpose() * (odom_centre - odom_T_cam.translation()) / plane_distance};
}

// Cameras `step` metres apart along a random direction, each turned at random: the views a robot on its way
// to the poster takes.
std::vector<View> views_along(testutil::Rng& rng, const Eigen::Vector3d& odom_centre, double plane_distance,
                              int count, double step) {
  std::vector<View> views;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  const Eigen::Vector3d direction = testutil::random_unit_vector(rng);
  for (int k = 0; k < count; ++k) {
    const auto pose = vsnav::geometry::make_isometry(testutil::random_rotation(rng, 0.5), position);
    views.push_back(view_of(odom_centre, plane_distance, pose));
    position += step * direction;
  }
  return views;
}

TEST(PlaneDistanceEstimator, ExactViewsGiveTheExactDistanceFromAnyPoseAndTravel) {
  testutil::Rng rng(20);
  for (int trial = 0; trial < testutil::property_cases(200); ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const double plane_distance = testutil::uniform(rng, 0.5, 8.0);
    const Eigen::Vector3d odom_centre(testutil::uniform(rng, 2.0, 10.0), testutil::uniform(rng, -3.0, 3.0), 0.3);
    PlaneDistanceEstimator estimator(0.4, 2.0, 32);
    std::optional<double> measured;
    for (const View& view : views_along(rng, odom_centre, plane_distance, 4, testutil::uniform(rng, 0.4, 2.0))) {
      measured = estimator.add_view(view.cam_centre_unit, view.odom_T_cam);
    }
    ASSERT_TRUE(measured.has_value());
    EXPECT_NEAR(*measured, plane_distance, 1e-9 * plane_distance);
  }
}

TEST(PlaneDistanceEstimator, APairEndsOnlyOnceTheCameraHasTravelledTheMinimumBaseline) {
  testutil::Rng rng(21);
  PlaneDistanceEstimator estimator(0.4, 2.0, 32);
  const std::vector<View> views = views_along(rng, {5.0, 0.0, 0.3}, 3.0, 9, 0.0501);
  for (std::size_t k = 0; k < views.size(); ++k) {
    const std::optional<double> measured = estimator.add_view(views[k].cam_centre_unit, views[k].odom_T_cam);
    EXPECT_EQ(measured.has_value(), k == 8) << "view " << k;  // 8 × 0.0501 m: the first past 0.4 m
  }
}

TEST(PlaneDistanceEstimator, APairLongerThanTheMaximumBaselineRestartsFromTheNewerView) {
  testutil::Rng rng(22);
  PlaneDistanceEstimator estimator(0.4, 2.0, 32);
  const std::vector<View> views = views_along(rng, {5.0, 0.0, 0.3}, 3.0, 3, 2.5);
  EXPECT_FALSE(estimator.add_view(views[0].cam_centre_unit, views[0].odom_T_cam));
  EXPECT_FALSE(estimator.add_view(views[1].cam_centre_unit, views[1].odom_T_cam));  // 2.5 m: drifted
  const View near = view_of({5.0, 0.0, 0.3}, 3.0, vsnav::geometry::make_isometry(
                                                       Eigen::Matrix3d::Identity(),
                                                       views[1].odom_T_cam.translation() + Eigen::Vector3d(0.5, 0, 0)));
  const std::optional<double> measured = estimator.add_view(near.cam_centre_unit, near.odom_T_cam);
  ASSERT_TRUE(measured.has_value());
  EXPECT_NEAR(*measured, 3.0, 1e-9);
}

// The estimates after each pair, with the median over `window` pairs.
std::vector<double> estimates_of(const std::vector<View>& views, int window) {
  PlaneDistanceEstimator estimator(0.4, 2.0, window);
  std::vector<double> estimates;
  for (const View& view : views) {
    if (const std::optional<double> measured = estimator.add_view(view.cam_centre_unit, view.odom_T_cam)) {
      estimates.push_back(*measured);
    }
  }
  return estimates;
}

TEST(PlaneDistanceEstimator, TheMedianOfTheLatestPairsOutvotesOneBadView) {
  testutil::Rng rng(23);
  std::vector<View> views = views_along(rng, {5.0, 0.0, 0.3}, 3.0, 10, 0.5);
  views[4].cam_centre_unit *= 1.5;  // a poor homography: the pairs (3, 4) and (4, 5) are wrong
  const std::vector<double> single = estimates_of(views, 1);
  ASSERT_EQ(single.size(), 9u);
  EXPECT_GT(std::abs(single[3] - 3.0), 0.03);
  EXPECT_GT(std::abs(single[4] - 3.0), 0.03);
  for (const double estimate : estimates_of(views, 7)) {
    EXPECT_NEAR(estimate, 3.0, 1e-9);  // never more bad pairs than good ones in the window
  }
}

TEST(PlaneDistanceEstimator, AfterARestartTheNextViewOnlyAnchorsANewPair) {
  testutil::Rng rng(24);
  PlaneDistanceEstimator estimator(0.4, 2.0, 32);
  const std::vector<View> views = views_along(rng, {5.0, 0.0, 0.3}, 3.0, 3, 0.5);
  estimator.add_view(views[0].cam_centre_unit, views[0].odom_T_cam);
  estimator.restart_pair();
  EXPECT_FALSE(estimator.add_view(views[1].cam_centre_unit, views[1].odom_T_cam));
  EXPECT_TRUE(estimator.add_view(views[2].cam_centre_unit, views[2].odom_T_cam));
}

}  // namespace
