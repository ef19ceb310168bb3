// The `faults:` section of a scenario (parsed with key paths, written back) and what each fault does to the
// simulator's readings, step by step.

#include "vsnav/sim/faults.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::ConfigError;
using vsnav::sim::Scenario;
using vsnav::sim::SimulatedReadings;
using vsnav::sim::Simulation;
using vsnav::geometry::UnicycleVelocity;

// A 5 m × 4 m room, the poster ahead; the robot looks at it from 3.4 m.
Scenario room_with(const std::string& faults) {
  return vsnav::sim::parse_scenario(R"(
name: faults_test
world:
  walls: [[[-1.0, -2.0], [4.0, -2.0], [4.0, 2.0], [-1.0, 2.0], [-1.0, -2.0]]]
  posters: [{id: goal, image: procedural:7, center: [4.0, 0.0, 1.2], facing_deg: 180}]
robot: {start: {x: 0.6, y: 0.0, heading_deg: 0}}
mission: {landmark: goal, goal: {x: 2.0, y: 0.0, heading_deg: 0}}
faults:
)" + faults,
                                    ".");
}

std::string config_error(const std::string& faults) {
  try {
    room_with(faults);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// Steps the simulation from t = 0 at the camera's period until `until`, calling `check(readings)` on every step.
template <typename Check>
void step_until(Simulation& simulation, double until, const UnicycleVelocity& command, Check check) {
  check(simulation.step(command, 0.0));
  while (simulation.time() < until) {
    check(simulation.step(command, 1.0 / 15.0));
  }
}

TEST(FaultsConfig, ReadsEveryClassAndWritesItBackUnchanged) {
  const Scenario scenario = room_with(R"(
  camera_blackout: [{start_s: 1.0, end_s: 2.0}, {start_s: 5.0}]
  frame_drops: {rate: 0.3, start_s: 0.5}
  laser_dropout: {start_s: 1.0, end_s: 2.0}
  laser_stale: {start_s: 3.0, end_s: 4.0}
  laser_frozen: {start_s: 5.0, end_s: 6.0}
  spurious_returns: {rate: 0.1, max_range: 2.0}
  odometry_slip: {at_s: 2.0, x: 0.1, y: -0.05, heading_deg: 3}
  odometry_drift: {start_s: 1.0, end_s: 9.0, yaw_rate_deg_s: 2.0, speed_scale: 0.1}
  person: {at_s: 4.0, leave_s: 8.0, distance: 1.0}
)");
  const vsnav::sim::FaultsConfig& faults = scenario.faults;
  EXPECT_THAT(faults.names(),
              ::testing::ElementsAre("camera_blackout", "frame_drops", "laser_dropout", "laser_stale", "laser_frozen",
                                     "spurious_returns", "odometry_slip", "odometry_drift", "person"));
  EXPECT_DOUBLE_EQ(faults.laser_frozen[0].when.end_s, 6.0);
  ASSERT_EQ(faults.camera_blackout.size(), 2u);
  EXPECT_TRUE(std::isinf(faults.camera_blackout[1].when.end_s));  // no end: to the end of the mission
  EXPECT_DOUBLE_EQ(faults.frame_drops[0].rate, 0.3);
  EXPECT_NEAR(faults.odometry_slip[0].jump.theta, vsnav::geometry::deg_to_rad(3.0), 1e-12);
  EXPECT_NEAR(faults.odometry_drift[0].yaw_rate, vsnav::geometry::deg_to_rad(2.0), 1e-12);
  ASSERT_TRUE(faults.person[0].leave_s.has_value());
  EXPECT_DOUBLE_EQ(*faults.person[0].leave_s, 8.0);

  const Scenario again = vsnav::sim::parse_scenario(vsnav::sim::scenario_to_yaml(scenario), ".");
  EXPECT_EQ(vsnav::sim::scenario_to_yaml(again), vsnav::sim::scenario_to_yaml(scenario));
  EXPECT_EQ(again.faults.names(), faults.names());
}

TEST(FaultsConfig, NamesTheKeyPathOfABadValue) {
  EXPECT_THAT(config_error("  frame_drops: [{rate: 1.5}]\n"), HasSubstr("faults.frame_drops[0].rate"));
  EXPECT_THAT(config_error("  laser_dropout: {start_s: 3.0, end_s: 2.0}\n"),
              HasSubstr("faults.laser_dropout.end_s: must be > start_s"));
  EXPECT_THAT(config_error("  laser_frozen: {start_s: -1.0}\n"), HasSubstr("faults.laser_frozen.start_s"));
  EXPECT_THAT(config_error("  laser_blackout: {start_s: 3.0}\n"), HasSubstr("faults.laser_blackout: unknown key"));
  EXPECT_THAT(config_error("  odometry_slip: {x: 0.1}\n"), HasSubstr("faults.odometry_slip.at_s: missing"));
  EXPECT_THAT(config_error("  person: {at_s: 1.0, distance: 0.4}\n"),
              HasSubstr("faults.person[0].distance: must be > radius + robot radius"));
}

TEST(SensorFaults, LaserDropoutLeavesNoScanInItsIntervalOnly) {
  Simulation simulation(room_with("  laser_dropout: {start_s: 1.0, end_s: 2.0}\n"), 3);
  int inside = 0;
  int outside = 0;
  step_until(simulation, 3.0, {}, [&](const SimulatedReadings& readings) {
    if (readings.scan) {
      EXPECT_FALSE(readings.scan->stamp >= 1.0 && readings.scan->stamp < 2.0) << readings.scan->stamp;
      ++outside;
    } else if (simulation.time() > 1.05 && simulation.time() < 2.0) {
      ++inside;
    }
  });
  EXPECT_GE(outside, 15);  // 10 Hz outside the 1 s gap of 3 s
  EXPECT_GE(inside, 10);
}

TEST(SensorFaults, FrozenLaserRepeatsTheLastRangesBitForBitUnderNewStamps) {
  Simulation simulation(room_with("  laser_frozen: {start_s: 1.0, end_s: 2.0}\n"), 3);
  std::optional<std::vector<float>> before;  // the last scan before the interval
  std::optional<std::vector<float>> previous;
  int frozen = 0;
  int changed_after = 0;
  step_until(simulation, 3.0, {0.2, 0.0}, [&](const SimulatedReadings& readings) {
    if (!readings.scan) {
      return;
    }
    const double t = readings.scan->stamp;
    EXPECT_NEAR(t, simulation.time(), 0.1);  // the stamps keep advancing
    if (t < 1.0) {
      before = readings.scan->ranges;
    } else if (t < 2.0) {
      ASSERT_TRUE(before.has_value());
      EXPECT_TRUE(readings.scan->ranges == *before) << t;  // bit for bit: floats compared exactly
      ++frozen;
    } else if (previous && readings.scan->ranges != *previous) {
      ++changed_after;  // moving, and noisy again
    }
    previous = readings.scan->ranges;
  });
  EXPECT_GE(frozen, 9);  // 10 Hz for 1 s
  EXPECT_GE(changed_after, 9);
}

TEST(SensorFaults, StaleLaserRepeatsTheLastScanWithItsOldStamp) {
  Simulation simulation(room_with("  laser_stale: {start_s: 1.0, end_s: 2.0}\n"), 3);
  std::optional<double> frozen_stamp;
  step_until(simulation, 3.0, {0.2, 0.0}, [&](const SimulatedReadings& readings) {
    if (!readings.scan) {
      return;
    }
    const double t = simulation.time();
    if (t > 1.05 && t < 1.95) {
      EXPECT_LT(readings.scan->stamp, 1.0);
      if (frozen_stamp) {
        EXPECT_DOUBLE_EQ(readings.scan->stamp, *frozen_stamp);
      }
      frozen_stamp = readings.scan->stamp;
    } else if (t < 0.95 || t > 2.05) {  // the edges are left to the clock's rounding
      EXPECT_NEAR(readings.scan->stamp, t, 0.1);
    }
  });
  EXPECT_TRUE(frozen_stamp.has_value());
}

TEST(SensorFaults, PhantomReturnsLieInFrontOfTheTrueSurfaceAndWithinTheirRange) {
  Simulation clean(room_with("  laser_dropout: {start_s: 100.0}\n"), 5);
  Simulation dusty(room_with("  spurious_returns: {rate: 0.2, max_range: 1.5}\n"), 5);
  const auto truth = clean.step({}, 0.0).scan;
  const auto seen = dusty.step({}, 0.0).scan;
  ASSERT_TRUE(truth && seen);
  int phantoms = 0;
  for (std::size_t i = 0; i < truth->ranges.size(); ++i) {
    if (std::abs(seen->ranges[i] - truth->ranges[i]) > 0.1f) {
      ++phantoms;
      EXPECT_LE(seen->ranges[i], std::min(1.5f, truth->ranges[i]) + 1e-4f);
    }
  }
  // 682 beams at 0.2: about 136 phantoms (binomial σ ≈ 10); the room's noise (σ = 1 cm) never moves a beam 10 cm.
  EXPECT_NEAR(phantoms, 136, 45);
}

TEST(SensorFaults, CameraBlackoutGivesBlackFramesAndDropsGiveNone) {
  Simulation dark(room_with("  camera_blackout: {start_s: 0.0, end_s: 1.0}\n"), 2);
  const SimulatedReadings first = dark.step({}, 0.0);
  ASSERT_TRUE(first.image);
  EXPECT_EQ(cv::countNonZero(*first.image), 0);

  Simulation dropping(room_with("  frame_drops: {rate: 0.5}\n"), 2);
  int frames = 0;
  int dropped = 0;
  step_until(dropping, 20.0, {}, [&](const SimulatedReadings& readings) {
    ++frames;
    dropped += readings.image ? 0 : 1;
  });
  EXPECT_NEAR(static_cast<double>(dropped) / frames, 0.5, 0.08);  // 300 frames: σ ≈ 0.03
}

TEST(SensorFaults, OdometrySlipJumpsOnceThenFollowsTheWheels) {
  Simulation clean(room_with("  laser_dropout: {start_s: 100.0}\n"), 4);
  Simulation slipping(room_with("  odometry_slip: {at_s: 1.0, x: 0.2, y: 0.1, heading_deg: 10}\n"), 4);
  std::optional<vsnav::geometry::Pose2> offset_after;
  for (int i = 0; i < 45; ++i) {
    const double dt = i == 0 ? 0.0 : 1.0 / 15.0;
    const auto a = clean.step({0.3, 0.2}, dt).odometry;
    const auto b = slipping.step({0.3, 0.2}, dt).odometry;
    ASSERT_TRUE(a && b);
    const vsnav::geometry::Pose2 offset = b->odom_T_robot * a->odom_T_robot.inverse();
    if (a->stamp < 1.0) {
      EXPECT_NEAR(offset.translation().norm(), 0.0, 1e-12);
    } else if (offset_after) {
      // After the jump the faulty odometry moves as the true one does: the offset in the odometry frame stays.
      EXPECT_NEAR(offset.x, offset_after->x, 1e-9);
      EXPECT_NEAR(offset.y, offset_after->y, 1e-9);
      EXPECT_NEAR(offset.theta, offset_after->theta, 1e-9);
    } else {
      offset_after = offset;
      EXPECT_NEAR(offset.theta, vsnav::geometry::deg_to_rad(10.0), 1e-9);
    }
  }
  ASSERT_TRUE(offset_after.has_value());
}

TEST(SensorFaults, OdometryDriftTurnsTheHeadingAtItsRate) {
  Simulation clean(room_with("  laser_dropout: {start_s: 100.0}\n"), 4);
  Simulation drifting(room_with("  odometry_drift: {start_s: 0.0, end_s: 2.0, yaw_rate_deg_s: 5}\n"), 4);
  double heading_gap = 0.0;
  for (int i = 0; i < 46; ++i) {
    const double dt = i == 0 ? 0.0 : 1.0 / 15.0;
    const auto a = clean.step({0.0, 0.0}, dt).odometry;
    const auto b = drifting.step({0.0, 0.0}, dt).odometry;
    heading_gap = vsnav::geometry::angle_difference(b->odom_T_robot.theta, a->odom_T_robot.theta);
  }
  EXPECT_NEAR(vsnav::geometry::rad_to_deg(heading_gap), 10.0, 0.2);  // 5 deg/s for 2 s, then no more
}

TEST(SensorFaults, APersonAppearsAheadOfTheRobotAndLeaves) {
  Simulation simulation(room_with("  person: {at_s: 1.0, leave_s: 2.0, distance: 1.0}\n"), 1);
  const auto ahead = [&] {
    const auto scan = simulation.step({}, 1.0 / 15.0).scan;
    return scan;
  };
  simulation.step({}, 0.0);
  while (simulation.time() < 1.1) {
    ahead();
  }
  ASSERT_TRUE(simulation.person_positions()[0].has_value());
  EXPECT_NEAR((*simulation.person_positions()[0] - Eigen::Vector2d(1.6, 0.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(simulation.ground_truth().clearance, 1.0 - 0.25 - 0.25, 1e-6);
  while (simulation.time() < 2.2) {
    ahead();
  }
  EXPECT_GT(simulation.ground_truth().clearance, 1.0);  // gone: the wall is 3.4 m ahead, the side walls 2 m away
}

}  // namespace
