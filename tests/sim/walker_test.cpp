#include "vsnav/sim/walker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace {

using vsnav::sim::Walker;
using vsnav::sim::walker_state;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

// Along x from (0, 0) to (2, 0), then along y to (2, 1): 3 m at 1 m/s from t = 5 s, 1 s at the corner.
Walker corner_walker() {
  Walker walker;
  walker.speed = 1.0;
  walker.start_s = 5.0;
  walker.path = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}};
  walker.pause_s = {0.0, 1.0, 0.0};
  return walker;
}

TEST(Walker, StandsAtItsFirstWaypointUntilItSetsOff) {
  for (const double t : {0.0, 2.5, 5.0}) {
    const auto state = walker_state(corner_walker(), t);
    EXPECT_EQ(state.position, Eigen::Vector2d(0.0, 0.0)) << t;
    EXPECT_EQ(state.velocity, Eigen::Vector2d::Zero()) << t;
  }
}

TEST(Walker, WalksEachLegAtItsSpeedAndStandsForThePauseAtAWaypoint) {
  const Walker walker = corner_walker();
  const auto walking = walker_state(walker, 6.5);
  EXPECT_NEAR((walking.position - Eigen::Vector2d(1.5, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((walking.velocity - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
  const auto pausing = walker_state(walker, 7.5);  // arrived at 7 s, sets off again at 8 s
  EXPECT_NEAR((pausing.position - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(pausing.velocity, Eigen::Vector2d::Zero());
  const auto turned = walker_state(walker, 8.25);
  EXPECT_NEAR((turned.position - Eigen::Vector2d(2.0, 0.25)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((turned.velocity - Eigen::Vector2d(0.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(Walker, StandsAtTheEndOfItsPathUnlessItRepeats) {
  Walker walker = corner_walker();
  const auto arrived = walker_state(walker, 30.0);
  EXPECT_EQ(arrived.position, Eigen::Vector2d(2.0, 1.0));
  EXPECT_EQ(arrived.velocity, Eigen::Vector2d::Zero());
  walker.repeat = true;
  // There (3 m, 1 s at the corner) and back: 8 s a period; at 5 + 8 + 6.5 s it walks the first leg again.
  const auto back = walker_state(walker, 10.0);  // 1 s after reaching the end, on its way back
  EXPECT_NEAR((back.position - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, 1e-12);
  const auto again = walker_state(walker, 5.0 + 8.0 + 1.5);
  EXPECT_NEAR((again.position - Eigen::Vector2d(1.5, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((again.velocity - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, 1e-12);
}

TEST(Walker, MovesContinuouslyAtItsSpeedOrNotAtAllOnRandomPaths) {
  Rng rng(23);
  for (int c = 0; c < 100; ++c) {
    SCOPED_TRACE(c);
    Walker walker;
    walker.speed = uniform(rng, 0.5, 1.4);
    walker.start_s = uniform(rng, 0.0, 3.0);
    walker.repeat = c % 2 == 0;
    const int waypoints = 1 + c % 5;
    for (int k = 0; k < waypoints; ++k) {
      walker.path.emplace_back(uniform(rng, -5.0, 5.0), uniform(rng, -5.0, 5.0));
      walker.pause_s.push_back(k % 2 == 0 ? 0.0 : uniform(rng, 0.0, 2.0));
    }
    constexpr double kDt = 0.01;
    auto previous = walker_state(walker, 0.0);
    for (double t = kDt; t < 60.0; t += kDt) {
      const auto state = walker_state(walker, t);
      const double speed = state.velocity.norm();
      ASSERT_TRUE(speed == 0.0 || std::abs(speed - walker.speed) < 1e-9) << t;
      // Never faster than its speed between two samples (a pause or a corner makes it slower).
      ASSERT_LE((state.position - previous.position).norm(), walker.speed * kDt + 1e-9) << t;
      previous = state;
    }
  }
}

TEST(Walker, WithoutAWaypointOrWithAPauseCountOtherThanTheWaypointsIsAnInputError) {
  Walker walker;
  EXPECT_THROW(walker_state(walker, 1.0), vsnav::InputError);
  walker = corner_walker();
  walker.pause_s = {1.0};
  EXPECT_THROW(walker_state(walker, 1.0), vsnav::InputError);
  walker = corner_walker();
  walker.speed = 0.0;
  EXPECT_THROW(walker_state(walker, 1.0), vsnav::InputError);
}

}  // namespace
