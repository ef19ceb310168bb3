#include "vsnav/laser/frozen_scan_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace {

using vsnav::laser::FrozenScanDetector;
using vsnav::laser::LaserScan;

constexpr double kNoReturn = std::numeric_limits<double>::infinity();  // a beam that hit nothing in range

// A 240° scan of 682 beams with `noise` [m] of Gaussian range noise on a 2 m wall, a few beams without return.
LaserScan noisy_scan(std::mt19937_64& rng, double stamp, double noise) {
  LaserScan scan;
  scan.stamp = stamp;
  scan.angle_min = -2.0943951023931953;
  scan.angle_increment = 4.1887902047863905 / 681.0;
  scan.range_min = 0.02;
  scan.range_max = 5.0;
  std::normal_distribution<double> gaussian(0.0, noise);
  for (int i = 0; i < 682; ++i) {
    scan.ranges.push_back(i % 50 == 0 ? kNoReturn : 2.0 + gaussian(rng));
  }
  return scan;
}

TEST(FrozenScanDetector, NoisyScansOfAMovingRobotAreNeverFrozen) {
  for (int seed = 0; seed < vsnav::testutil::property_cases(20); ++seed) {
    SCOPED_TRACE(seed);
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    FrozenScanDetector detector(2);
    for (int k = 0; k < 200; ++k) {
      EXPECT_TRUE(detector.update(noisy_scan(rng, 0.1 * k, 0.01), true));
      EXPECT_FALSE(detector.frozen());
    }
  }
}

TEST(FrozenScanDetector, TheNthIdenticalScanWhileMovingMeansFrozenAndANewOneEndsIt) {
  std::mt19937_64 rng(1);
  FrozenScanDetector detector(4);
  LaserScan scan = noisy_scan(rng, 0.0, 0.01);
  EXPECT_TRUE(detector.update(scan, true));
  for (int k = 1; k < 4; ++k) {
    scan.stamp = 0.1 * k;  // new stamps, the same ranges: a hung driver
    EXPECT_FALSE(detector.update(scan, true)) << k;  // nothing new in it
    EXPECT_EQ(detector.repeats(), k);
    EXPECT_EQ(detector.frozen(), k == 3) << k;  // the 4th scan in a row that is the same
  }
  scan.stamp = 0.4;
  EXPECT_FALSE(detector.update(scan, false));  // standing still: stays frozen, counts no more
  EXPECT_TRUE(detector.frozen());
  EXPECT_EQ(detector.repeats(), 3);
  EXPECT_TRUE(detector.update(noisy_scan(rng, 0.5, 0.01), true));
  EXPECT_FALSE(detector.frozen());
  EXPECT_EQ(detector.repeats(), 0);
}

TEST(FrozenScanDetector, IdenticalScansOfARobotStandingStillOrOfAnEmptyRoomAreNotAFreeze) {
  std::mt19937_64 rng(2);
  FrozenScanDetector still(2);
  const LaserScan exact = noisy_scan(rng, 0.0, 0.0);  // a noise-free simulator, the robot at rest
  still.update(exact, false);
  for (int k = 0; k < 20; ++k) {
    still.update(exact, false);
  }
  EXPECT_FALSE(still.frozen());

  LaserScan empty = exact;
  empty.ranges.assign(682, kNoReturn);  // nothing within range_max: the same from everywhere
  FrozenScanDetector open_space(2);
  for (int k = 0; k < 20; ++k) {
    open_space.update(empty, true);
  }
  EXPECT_FALSE(open_space.frozen());
}

TEST(FrozenScanDetector, NaNRangesRepeatedBitForBitAreTheSameScan) {
  std::mt19937_64 rng(3);
  LaserScan scan = noisy_scan(rng, 0.0, 0.01);
  scan.ranges[7] = std::nan("");
  FrozenScanDetector detector(2);
  detector.update(scan, true);
  EXPECT_FALSE(detector.update(scan, true));
  EXPECT_TRUE(detector.frozen());
}

TEST(FrozenScanDetector, RefusesACountBelowTwo) {
  EXPECT_THROW(FrozenScanDetector(1), vsnav::InputError);
  EXPECT_NO_THROW(FrozenScanDetector(2));
}

}  // namespace
