#include "vsnav/geometry/cubic_bspline.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::geometry {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

// Points like the vertices of a convex chain from a laser scan: 2 to 12 points, 0.1 to 1 m apart, turning
// by at most 90° at each vertex.
std::vector<Eigen::Vector2d> random_chain(Rng& rng) {
  const int count = static_cast<int>(uniform(rng, 2.0, 13.0));
  std::vector<Eigen::Vector2d> points{vsnav::testutil::random_point(rng, 3.0)};
  double heading = uniform(rng, -pi, pi);
  for (int i = 1; i < count; ++i) {
    heading += uniform(rng, -pi / 2.0, pi / 2.0);
    points.push_back(points.back() + uniform(rng, 0.1, 1.0) * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  }
  return points;
}

TEST(CubicBSpline, BothMethodsGiveTheSameCurve) {
  Rng rng(1);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const auto points = random_chain(rng);
    const CubicBSpline by_de_boor(points, SplineMethod::de_boor_points);
    const CubicBSpline by_tangents(points, SplineMethod::tangents);
    ASSERT_EQ(by_de_boor.segment_count(), by_tangents.segment_count());
    for (std::size_t s = 0; s < by_de_boor.segment_count(); ++s) {
      for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_LT((by_de_boor.segments()[s][k] - by_tangents.segments()[s][k]).norm(), 1e-9);
      }
    }
  }
}

TEST(CubicBSpline, PassesThroughEveryPoint) {
  Rng rng(2);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const auto points = random_chain(rng);
    const CubicBSpline spline(points);
    for (std::size_t k = 0; k < points.size(); ++k) {
      EXPECT_LT((spline.point(static_cast<double>(k)) - points[k]).norm(), 1e-12);
    }
  }
}

TEST(CubicBSpline, IsTwiceContinuouslyDifferentiableAtTheJoints) {
  Rng rng(3);
  constexpr double before = 1e-10;  // left limit: the end of the previous segment
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const auto points = random_chain(rng);
    const CubicBSpline spline(points);
    for (std::size_t k = 1; k + 1 < points.size(); ++k) {
      const double u = static_cast<double>(k);
      EXPECT_LT((spline.derivative(u - before) - spline.derivative(u)).norm(), 1e-8);
      EXPECT_LT((spline.second_derivative(u - before) - spline.second_derivative(u)).norm(), 1e-8);
    }
  }
}

TEST(CubicBSpline, SecondDerivativeVanishesAtBothEnds) {
  Rng rng(4);
  for (int i = 0; i < vsnav::testutil::property_cases(); ++i) {
    const CubicBSpline spline(random_chain(rng));
    EXPECT_LT(spline.second_derivative(0.0).norm(), 1e-9);
    EXPECT_LT(spline.second_derivative(spline.max_parameter()).norm(), 1e-9);
  }
}

// The distance from `query` to the curve by brute force: 2 000 samples per segment, the best one refined by
// golden-section search between its neighbours (independent of the Newton iteration in project()).
double brute_force_distance(const CubicBSpline& spline, const Eigen::Vector2d& query) {
  const int total = 2000 * static_cast<int>(spline.segment_count());
  const double step = spline.max_parameter() / total;
  int best = 0;
  for (int k = 1; k <= total; ++k) {
    if ((spline.point(k * step) - query).squaredNorm() < (spline.point(best * step) - query).squaredNorm()) {
      best = k;
    }
  }
  const auto distance = [&](double u) { return (spline.point(u) - query).norm(); };
  double a = std::max(0.0, (best - 1) * step);
  double b = std::min(spline.max_parameter(), (best + 1) * step);
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double c = b - ratio * (b - a);
    const double d = a + ratio * (b - a);
    if (distance(c) < distance(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return std::min({distance(0.5 * (a + b)), distance(best * step)});
}

TEST(CubicBSpline, ProjectionAgreesWithDenseSampling) {
  Rng rng(5);
  for (int i = 0; i < vsnav::testutil::property_cases() / 10; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    const CubicBSpline spline(random_chain(rng));
    for (int q = 0; q < 5; ++q) {
      const Eigen::Vector2d query = spline.point(uniform(rng, 0.0, spline.max_parameter())) +
                                    vsnav::testutil::random_point(rng, 1.5);
      const double expected = brute_force_distance(spline, query);
      const CurveProjection projection = spline.project(query);
      EXPECT_NEAR(std::abs(projection.signed_distance), expected, 1e-6);
      EXPECT_LT((projection.point - spline.point(projection.parameter)).norm(), 1e-12);
      EXPECT_NEAR(std::abs(projection.signed_distance), (query - projection.point).norm(), 1e-12);
      EXPECT_NEAR(projection.tangent_angle, spline.tangent_angle(projection.parameter), 1e-12);
      EXPECT_NEAR(projection.curvature, spline.curvature(projection.parameter), 1e-9);
    }
  }
}

TEST(CubicBSpline, SignedDistanceIsPositiveOnTheLeft) {
  const std::vector<Eigen::Vector2d> points{{0.0, 0.0}, {1.0, 0.0}};
  const CubicBSpline segment(points);
  EXPECT_NEAR(segment.project({0.5, 0.3}).signed_distance, 0.3, 1e-12);
  EXPECT_NEAR(segment.project({0.5, -0.2}).signed_distance, -0.2, 1e-12);
  EXPECT_NEAR(segment.project({0.5, -0.2}).parameter, 0.5, 1e-12);
  // Beyond the end the closest point is the end itself.
  const CurveProjection beyond = segment.project({2.0, 0.5});
  EXPECT_NEAR(beyond.parameter, 1.0, 1e-15);
  EXPECT_NEAR(beyond.signed_distance, std::hypot(1.0, 0.5), 1e-12);
}

TEST(CubicBSpline, CurvatureIsPositiveWhenTurningLeft) {
  std::vector<Eigen::Vector2d> counter_clockwise;
  for (int k = 0; k <= 8; ++k) {
    const double a = pi * k / 8.0;
    counter_clockwise.emplace_back(std::cos(a), std::sin(a));
  }
  const CubicBSpline left(counter_clockwise);
  // A natural spline through nine points of a unit half circle is within 2 % of its curvature mid-way.
  EXPECT_NEAR(left.curvature(4.0), 1.0, 0.02);
  const std::vector<Eigen::Vector2d> clockwise(counter_clockwise.rbegin(), counter_clockwise.rend());
  EXPECT_NEAR(CubicBSpline(clockwise).curvature(4.0), -1.0, 0.02);
  // Inside the arc is left of the counter-clockwise direction.
  EXPECT_GT(left.project({0.0, 0.5}).signed_distance, 0.0);
}

TEST(CubicBSpline, ArcLengthMatchesAFinePolyline) {
  Rng rng(6);
  for (int i = 0; i < 50; ++i) {
    const CubicBSpline spline(random_chain(rng));
    const int total = 20000 * static_cast<int>(spline.segment_count());
    double polyline = 0.0;
    for (int k = 1; k <= total; ++k) {
      polyline += (spline.point(spline.max_parameter() * k / total) -
                   spline.point(spline.max_parameter() * (k - 1) / total)).norm();
    }
    EXPECT_NEAR(spline.length(), polyline, 1e-7 * polyline);
    const double half = 0.5 * spline.max_parameter();
    EXPECT_NEAR(spline.length(0.0, half) + spline.length(half, spline.max_parameter()), spline.length(), 1e-12);
    EXPECT_NEAR(spline.length(half, 0.0), -spline.length(0.0, half), 1e-15);
  }
}

TEST(CubicBSpline, TwoPointsGiveTheStraightSegment) {
  const std::vector<Eigen::Vector2d> points{{1.0, 1.0}, {4.0, 5.0}};
  const CubicBSpline spline(points);
  EXPECT_EQ(spline.segment_count(), 1u);
  EXPECT_NEAR(spline.length(), 5.0, 1e-12);
  EXPECT_LT((spline.point(0.5) - Eigen::Vector2d(2.5, 3.0)).norm(), 1e-12);
  EXPECT_NEAR(spline.curvature(0.3), 0.0, 1e-12);
}

TEST(CubicBSpline, CollinearPointsGiveAStraightCurve) {
  const std::vector<Eigen::Vector2d> points{{0.0, 0.0}, {1.0, 1.0}, {1.5, 1.5}, {4.0, 4.0}};
  const CubicBSpline spline(points);
  for (double u = 0.0; u <= spline.max_parameter(); u += 0.1) {
    EXPECT_NEAR(spline.point(u).x(), spline.point(u).y(), 1e-12);
    EXPECT_NEAR(spline.curvature(u), 0.0, 1e-9);
  }
}

TEST(CubicBSpline, RepeatedPointsAreMerged) {
  const std::vector<Eigen::Vector2d> with_repeats{{0, 0}, {1, 0}, {1, 0}, {2, 1}, {2, 1}, {2, 1}};
  const std::vector<Eigen::Vector2d> distinct{{0, 0}, {1, 0}, {2, 1}};
  const CubicBSpline a(with_repeats);
  const CubicBSpline b(distinct);
  ASSERT_EQ(a.points().size(), 3u);
  for (double u = 0.0; u <= 2.0; u += 0.25) {
    EXPECT_LT((a.point(u) - b.point(u)).norm(), 1e-15);
  }
}

TEST(CubicBSpline, FewerThanTwoDistinctPointsAreAnInputError) {
  const std::vector<Eigen::Vector2d> one{{1.0, 2.0}};
  const std::vector<Eigen::Vector2d> same{{1.0, 2.0}, {1.0, 2.0}};
  EXPECT_THAT([&] { CubicBSpline{one}; }, ThrowsMessage<InputError>(HasSubstr("at least 2 distinct points")));
  EXPECT_THAT([&] { CubicBSpline{same}; }, ThrowsMessage<InputError>(HasSubstr("2 points, 1 distinct")));
  EXPECT_THAT([] { CubicBSpline{std::vector<Eigen::Vector2d>{}}; }, ThrowsMessage<InputError>(HasSubstr("got 0 points")));
}

TEST(CubicBSpline, NonFinitePointIsAnInputError) {
  const std::vector<Eigen::Vector2d> points{{0.0, 0.0}, {std::numeric_limits<double>::quiet_NaN(), 1.0}};
  EXPECT_THAT([&] { CubicBSpline{points}; }, ThrowsMessage<InputError>(HasSubstr("spline point 1")));
}

TEST(CubicBSpline, AssignGivesTheCurveTheConstructorGives) {
  Rng rng(9);
  CubicBSpline reused(random_chain(rng));
  for (int i = 0; i < vsnav::testutil::property_cases(200); ++i) {
    const auto points = random_chain(rng);
    for (const SplineMethod method : {SplineMethod::de_boor_points, SplineMethod::tangents}) {
      reused.assign(points, method);
      const CubicBSpline fresh(points, method);
      ASSERT_EQ(reused.segment_count(), fresh.segment_count());
      for (std::size_t s = 0; s < fresh.segment_count(); ++s) {
        for (std::size_t k = 0; k < 4; ++k) {
          EXPECT_EQ(reused.segments()[s][k], fresh.segments()[s][k]);
        }
      }
    }
  }
}

TEST(CubicBSpline, FailedAssignLeavesTheCurveUnchanged) {
  const std::vector<Eigen::Vector2d> points{{0.0, 0.0}, {1.0, 1.0}, {2.0, 0.0}};
  CubicBSpline spline(points);
  const std::vector<Eigen::Vector2d> bad{{0.0, 0.0}, {std::nan(""), 1.0}};
  EXPECT_THROW(spline.assign(bad), InputError);
  EXPECT_EQ(spline.points().size(), 3U);
  EXPECT_LT((spline.point(1.0) - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-12);
}

}  // namespace
}  // namespace vsnav::geometry
