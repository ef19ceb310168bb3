#include "vsnav/sim/laser_simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/test_worlds.hpp"
#include "support/random.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/ray_intersection.hpp"

namespace {

using vsnav::geometry::Pose2;
using vsnav::sim::CylinderObstacle;
using vsnav::sim::LaserConfig;
using vsnav::sim::LaserRayCaster;
using vsnav::testutil::Rng;
using vsnav::testutil::uniform;

constexpr double kInf = std::numeric_limits<double>::infinity();

LaserConfig long_range_laser() {
  LaserConfig config;
  config.range_max = 30.0;
  return config;
}

// Distance from an inside point along a direction to the walls of the room x ∈ [−1, 9], y ∈ [−3, 3].
double room_range(const Eigen::Vector2d& p, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  double range = kInf;
  if (c > 0.0) range = std::min(range, (9.0 - p.x()) / c);
  if (c < 0.0) range = std::min(range, (-1.0 - p.x()) / c);
  if (s > 0.0) range = std::min(range, (3.0 - p.y()) / s);
  if (s < 0.0) range = std::min(range, (-3.0 - p.y()) / s);
  return range;
}

// Every beam against every surface: the obvious caster the fast one must agree with.
std::vector<double> brute_force_ranges(const vsnav::sim::World& world, const LaserConfig& config, const Pose2& pose) {
  std::vector<double> ranges;
  for (int i = 0; i < config.beams; ++i) {
    const double angle = pose.theta - 0.5 * config.fov + i * config.angle_increment();
    const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
    double range = kInf;
    for (const auto& wall : world.wall_segments()) {
      if (const auto hit = vsnav::sim::intersect_ray_segment(pose.translation(), direction, wall.a, wall.b)) {
        range = std::min(range, hit->t);
      }
    }
    for (const auto& obstacle : world.obstacles) {
      if (vsnav::sim::obstacle_height(obstacle) <= config.mount.z) continue;
      if (const auto hit = vsnav::sim::intersect_ray_obstacle(pose.translation(), direction, obstacle)) {
        if (hit->t_enter > 0.0) range = std::min(range, hit->t_enter);
      }
    }
    ranges.push_back(range > config.range_max ? kInf : range);
  }
  return ranges;
}

TEST(LaserRayCaster, RangesInAnEmptyRoomAreTheAnalyticWallDistances) {
  const LaserConfig config = long_range_laser();
  const LaserRayCaster caster(vsnav::sim::testworlds::room(), config);
  const Pose2 pose{2.0, 0.5, 0.3};
  const auto ranges = caster.cast(pose);
  ASSERT_EQ(ranges.size(), 682u);
  for (int i = 0; i < config.beams; ++i) {
    const double angle = pose.theta - 0.5 * config.fov + i * config.angle_increment();
    EXPECT_NEAR(ranges[i], room_range(pose.translation(), angle), 1e-9) << "beam " << i;
  }
}

TEST(LaserRayCaster, SeesACylinderAtItsAnalyticDistance) {
  auto world = vsnav::sim::testworlds::room();
  world.obstacles.emplace_back(CylinderObstacle{{4.0, 0.0}, 0.5, 1.0});
  LaserConfig config = long_range_laser();
  config.beams = 721;  // 240° in steps of 1/3°: beam 360 points straight ahead
  const LaserRayCaster caster(world, config);
  const auto ranges = caster.cast(Pose2{0.0, 0.0, 0.0});
  EXPECT_NEAR(ranges[360], 3.5, 1e-9);
  // A beam at angle a meets the circle at d cos a − √(r² − d² sin² a).
  const double a = 3.0 * config.angle_increment();
  EXPECT_NEAR(ranges[363], 4.0 * std::cos(a) - std::sqrt(0.25 - 16.0 * std::sin(a) * std::sin(a)), 1e-9);
}

TEST(LaserRayCaster, IgnoresObstaclesLowerThanTheLaser) {
  auto world = vsnav::sim::testworlds::room();
  world.obstacles.emplace_back(CylinderObstacle{{4.0, 0.0}, 0.5, 0.2});  // the laser is at 0.3 m
  const LaserConfig config = long_range_laser();
  const auto with_low = LaserRayCaster(world, config).cast(Pose2{});
  const auto without = LaserRayCaster(vsnav::sim::testworlds::room(), config).cast(Pose2{});
  EXPECT_EQ(with_low, without);
}

TEST(LaserRayCaster, ReportsNoReturnBeyondTheMaximumRange) {
  LaserConfig config;  // 5 m
  const auto ranges = LaserRayCaster(vsnav::sim::testworlds::room(), config).cast(Pose2{0.0, 0.0, 0.0});
  EXPECT_EQ(ranges[340], kInf);    // straight ahead: the wall is 9 m away
  EXPECT_NEAR(ranges[0], room_range({0.0, 0.0}, -0.5 * config.fov), 1e-9);  // −120°: a side wall within 5 m
}

TEST(LaserRayCaster, AgreesWithBruteForceInRandomWorlds) {
  Rng rng(5);
  for (int trial = 0; trial < vsnav::testutil::property_cases(200); ++trial) {
    SCOPED_TRACE(trial);
    auto world = vsnav::sim::testworlds::room();
    for (int k = 0; k < 6; ++k) {
      world.walls.push_back({vsnav::testutil::random_point(rng, 4.0) + Eigen::Vector2d(4.0, 0.0),
                             vsnav::testutil::random_point(rng, 4.0) + Eigen::Vector2d(4.0, 0.0)});
    }
    vsnav::sim::BoxObstacle box;
    box.center = vsnav::testutil::random_point(rng, 3.0) + Eigen::Vector2d(4.0, 0.0);
    box.yaw = uniform(rng, -3.0, 3.0);
    world.obstacles.emplace_back(box);
    world.obstacles.emplace_back(CylinderObstacle{vsnav::testutil::random_point(rng, 3.0) + Eigen::Vector2d(4.0, 0.0),
                                               uniform(rng, 0.1, 0.6), 1.0});
    Pose2 pose{uniform(rng, -0.5, 8.5), uniform(rng, -2.5, 2.5), uniform(rng, -3.1, 3.1)};
    const LaserConfig config = long_range_laser();
    bool inside = false;
    for (const auto& obstacle : world.obstacles) {
      inside = inside || vsnav::sim::signed_distance_to_obstacle(pose.translation(), obstacle) <= 0.0;
    }
    if (inside) continue;
    const auto fast = LaserRayCaster(world, config).cast(pose);
    const auto slow = brute_force_ranges(world, config, pose);
    for (int i = 0; i < config.beams; ++i) {
      // Beams that graze a segment end may legitimately differ (hit at the end vs. miss).
      if (std::isfinite(fast[i]) && std::isfinite(slow[i])) {
        EXPECT_NEAR(fast[i], slow[i], 1e-6 * std::max(1.0, slow[i])) << "beam " << i;
      }
    }
    int disagreements = 0;
    for (int i = 0; i < config.beams; ++i) {
      disagreements += std::isfinite(fast[i]) != std::isfinite(slow[i]) ? 1 : 0;
    }
    EXPECT_LE(disagreements, 2);
  }
}

TEST(MakeScan, NoiseHasTheConfiguredStandardDeviationAndOutliersTheirRate) {
  LaserConfig config;
  config.range_sigma = 0.01;
  config.outlier_rate = 0.05;
  const std::vector<double> exact(config.beams, 3.0);
  Rng rng(3);
  double sum = 0.0;
  double sum_squares = 0.0;
  int inliers = 0;
  int outliers = 0;
  const int scans = 100;
  for (int k = 0; k < scans; ++k) {
    const auto scan = vsnav::sim::make_scan(exact, config, 0.1 * k, rng);
    for (const float range : scan.ranges) {
      const double error = range - 3.0;
      if (std::abs(error) > 0.06) {  // 6 σ: an outlier, not noise
        ++outliers;
      } else {
        sum += error;
        sum_squares += error * error;
        ++inliers;
      }
    }
  }
  const double mean = sum / inliers;
  const double sigma = std::sqrt(sum_squares / inliers - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.01 / std::sqrt(inliers));
  EXPECT_NEAR(sigma, 0.01, 0.0005);  // ~65 000 samples: the estimate is good to ~0.3 %
  const double n = scans * config.beams;
  // Outliers land uniformly in [range_min, 3 m]; those within 6 σ of 3 m are counted as inliers (2 %).
  const double expected = n * 0.05 * (1.0 - 0.06 / (3.0 - config.range_min));
  EXPECT_NEAR(outliers, expected, 4.0 * std::sqrt(expected));
}

TEST(MakeScan, FollowsRep117AndTheLaserScanLayout) {
  LaserConfig config;
  config.outlier_rate = 0.0;
  config.range_sigma = 0.0;
  std::vector<double> exact(config.beams, 2.0);
  exact[0] = kInf;
  exact[1] = 0.01;  // closer than range_min
  Rng rng(1);
  const auto scan = vsnav::sim::make_scan(exact, config, 1.5, rng);
  EXPECT_EQ(scan.stamp, 1.5);
  EXPECT_NEAR(scan.angle_min, -vsnav::geometry::deg_to_rad(120.0), 1e-12);
  EXPECT_NEAR(scan.angle_increment, vsnav::geometry::deg_to_rad(240.0) / 681.0, 1e-15);
  EXPECT_EQ(scan.ranges[0], std::numeric_limits<float>::infinity());
  EXPECT_EQ(scan.ranges[1], -std::numeric_limits<float>::infinity());
  EXPECT_FLOAT_EQ(scan.ranges[2], 2.0f);
}

TEST(MakeScan, SameSeedGivesBitIdenticalScans) {
  const LaserConfig config;
  const auto exact = LaserRayCaster(vsnav::sim::testworlds::room(), config).cast(Pose2{1.0, 1.0, 0.4});
  Rng first(42);
  Rng second(42);
  EXPECT_EQ(vsnav::sim::make_scan(exact, config, 0.0, first).ranges,
            vsnav::sim::make_scan(exact, config, 0.0, second).ranges);
}

TEST(LaserConfig, RejectsOutOfRangeValuesByName) {
  LaserConfig config;
  config.beams = 1;
  EXPECT_THROW(
      {
        try {
          config.validate();
        } catch (const vsnav::InputError& e) {
          EXPECT_NE(std::string(e.what()).find("beams"), std::string::npos);
          throw;
        }
      },
      vsnav::InputError);
}

}  // namespace
