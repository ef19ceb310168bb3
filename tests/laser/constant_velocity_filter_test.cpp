#include "vsnav/laser/constant_velocity_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <random>
#include <vector>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace {

using vsnav::laser::ConstantVelocityFilter;
using vsnav::laser::ConstantVelocityNoise;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

TEST(ConstantVelocityFilter, ConvergesOnTheVelocityOfAPointMovingStraightFromNoisyPositions) {
  Rng rng(5);
  std::normal_distribution<double> noise(0.0, 0.03);
  std::vector<double> errors;
  for (int c = 0; c < 50; ++c) {
    SCOPED_TRACE(c);
    const Eigen::Vector2d velocity(uniform(rng, -1.4, 1.4), uniform(rng, -1.4, 1.4));
    const Eigen::Vector2d start(uniform(rng, -4.0, 4.0), uniform(rng, -4.0, 4.0));
    ConstantVelocityFilter filter(start, {});
    double error_at_2s = 0.0;
    for (int k = 1; k <= 50; ++k) {  // 5 s at 10 Hz
      filter.predict(0.1);
      filter.update(start + 0.1 * k * velocity + Eigen::Vector2d(noise(rng), noise(rng)));
      if (k == 20) {
        error_at_2s = (filter.velocity() - velocity).norm();
      }
    }
    EXPECT_LT(error_at_2s, 0.25);
    errors.push_back((filter.velocity() - velocity).norm());
    EXPECT_LT(errors.back(), 0.15);
    EXPECT_LT((filter.position() - (start + 5.0 * velocity)).norm(), 0.07);
    const Eigen::Matrix4d& covariance = filter.covariance();
    EXPECT_LT((covariance - covariance.transpose()).norm(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(covariance).eigenvalues().minCoeff(), 0.0);
  }
  std::nth_element(errors.begin(), errors.begin() + 25, errors.end());
  EXPECT_LT(errors[25], 0.06);  // the median after 5 s
}

TEST(ConstantVelocityFilter, PredictsAlongItsVelocityAndItsUncertaintyGrowsWithTime) {
  ConstantVelocityFilter filter({0.0, 0.0}, {});
  for (int k = 1; k <= 20; ++k) {
    filter.predict(0.1);
    filter.update({0.1 * k, 0.0});  // 1 m/s along x
  }
  const double before = filter.covariance()(0, 0);
  filter.predict(1.0);
  EXPECT_NEAR(filter.position().x(), 3.0, 0.05);
  EXPECT_GT(filter.covariance()(0, 0), 10.0 * before);
}

TEST(ConstantVelocityFilter, MeasuresTheMahalanobisDistanceOfAPositionFromItsPrediction) {
  ConstantVelocityNoise noise;
  noise.measurement_sigma = 0.1;
  ConstantVelocityFilter filter({1.0, 2.0}, noise);
  EXPECT_NEAR(filter.mahalanobis({1.0, 2.0}), 0.0, 1e-12);
  // At birth the predicted position's variance is the measurement's: S = 2 σ² per axis.
  EXPECT_NEAR(filter.mahalanobis({1.0 + 0.1 * std::sqrt(2.0), 2.0}), 1.0, 1e-9);
}

TEST(ConstantVelocityFilter, BadNoiseIsAConfigErrorAndATimeBackwardsAnInputError) {
  ConstantVelocityNoise noise;
  noise.measurement_sigma = 0.0;
  try {
    vsnav::laser::validate(noise);
    ADD_FAILURE() << "no ConfigError";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_EQ(error.key_path(), "laser.tracking.noise.measurement_sigma");
  }
  ConstantVelocityFilter filter({0.0, 0.0}, {});
  EXPECT_THROW(filter.predict(-0.1), vsnav::InputError);
}

}  // namespace
