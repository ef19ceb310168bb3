#include "vsnav/control/potential_field.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::control {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const AvoidanceEnvelopes kFieldEnvelopes{0.6, 1.1};
const PotentialFieldGains kGains{};

TEST(PotentialField, ForceIsMinusTheDerivativeOfThePotential) {
  for (double distance = 0.1; distance < 1.09; distance += 0.05) {
    SCOPED_TRACE(distance);
    const double h = 1e-6;
    const double numeric = -(repulsive_potential(distance + h, kFieldEnvelopes.d_plus, kGains) -
                             repulsive_potential(distance - h, kFieldEnvelopes.d_plus, kGains)) /
                           (2.0 * h);
    EXPECT_NEAR(repulsive_force(distance, kFieldEnvelopes.d_plus, kGains), numeric, 1e-6 * std::max(1.0, std::abs(numeric)));
  }
}

TEST(PotentialField, RepelsOnlyInsideDPlusAndMoreWhenCloser) {
  EXPECT_EQ(repulsive_force(1.2, kFieldEnvelopes.d_plus, kGains), 0.0);
  EXPECT_EQ(repulsive_potential(1.2, kFieldEnvelopes.d_plus, kGains), 0.0);
  EXPECT_NEAR(repulsive_force(kFieldEnvelopes.d_plus, kFieldEnvelopes.d_plus, kGains), 0.0, 1e-15);  // continuous at d+
  double previous = 0.0;
  for (double distance = 1.05; distance > 0.1; distance -= 0.05) {
    const double force = repulsive_force(distance, kFieldEnvelopes.d_plus, kGains);
    EXPECT_GT(force, previous);
    previous = force;
  }
}

TEST(PotentialField, PushedDirectionIsAwayAtContactAndAlongTheBoundaryOnD0) {
  // Clockwise: the obstacle is on the right; robot parallel to the boundary (α = 0).
  EXPECT_NEAR(force_direction({0.6, 0.0, 0.0}, Circumnavigation::clockwise, 0.6), 0.0, 1e-15);
  EXPECT_NEAR(force_direction({1e-6, 0.0, 0.0}, Circumnavigation::clockwise, 0.6), geometry::pi / 2.0, 1e-5);
  EXPECT_NEAR(force_direction({-1e-6, 0.0, 0.0}, Circumnavigation::counter_clockwise, 0.6), -geometry::pi / 2.0, 1e-5);
  // Heading 0.3 rad towards the obstacle (right, α < 0) on ξ₀: turn back left by 0.3 rad.
  EXPECT_NEAR(force_direction({0.6, -0.3, 0.0}, Circumnavigation::clockwise, 0.6), 0.3, 1e-15);
}

TEST(PotentialField, TurnsARobotHeadingAtTheObstacleAwayFromIt) {
  // Counter-clockwise (obstacle on the left), heading 60° towards it, 0.4 m from it.
  const std::array<ObstacleError, 1> one{ObstacleError{{-0.4, 1.05, 0.0}, Circumnavigation::counter_clockwise}};
  const geometry::UnicycleVelocity command = potential_field_command(one, kFieldEnvelopes, kGains);
  EXPECT_LT(command.angular, 0.0);  // turns right, away
}

TEST(PotentialField, SeveralObstaclesAddUpAndFarOnesDoNothing) {
  const ObstacleError left{{-0.5, 0.0, 0.0}, Circumnavigation::counter_clockwise};
  const ObstacleError right{{0.5, 0.0, 0.0}, Circumnavigation::clockwise};
  const ObstacleError far{{3.0, 0.0, 0.0}, Circumnavigation::clockwise};
  const std::array<ObstacleError, 1> only_left{left};
  const std::array<ObstacleError, 3> all{left, right, far};
  const geometry::UnicycleVelocity single = potential_field_command(only_left, kFieldEnvelopes, kGains);
  const geometry::UnicycleVelocity sum = potential_field_command(all, kFieldEnvelopes, kGains);
  // A corridor: the turns cancel, the forward pushes add.
  EXPECT_NEAR(sum.angular, 0.0, 1e-12);
  EXPECT_NEAR(sum.linear, 2.0 * single.linear, 1e-12);
  EXPECT_LT(single.angular, 0.0);
}

TEST(PotentialField, GainsMustBePositive) {
  PotentialFieldGains gains;
  gains.control_point_offset = 0.0;
  EXPECT_THAT([&] { validate(gains); },
              ThrowsMessage<ConfigError>(HasSubstr("potential_field.control_point_offset: must be > 0")));
  EXPECT_THAT([] { repulsive_force(0.0, 1.1, kGains); }, ThrowsMessage<InputError>(HasSubstr("must be > 0")));
}

}  // namespace
}  // namespace vsnav::control
