#pragma once

// Sensor faults and world events injected into a simulated mission (a scenario's `faults:` section,
// docs/reliability.md): between the simulated sensors and whoever reads them, the readings of a step are
// blacked out, dropped, frozen, sprinkled with phantom returns or made to slip and drift; and a person may
// step in front of the robot. Every fault acts on an interval of simulation time and every random choice
// comes from the seed, so a faulty mission is as reproducible as a clean one.

#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/odometry_model.hpp"

namespace vsnav::sim {

struct SimulatedReadings;

/// When a fault acts: start_s ≤ t < end_s.
struct FaultInterval {
  double start_s = 0.0;                                      //!< [s] first instant, ≥ 0
  double end_s = std::numeric_limits<double>::infinity();    //!< [s] first instant it no longer acts, > start_s
  bool contains(double t) const { return t >= start_s && t < end_s; }
};

/// The camera gives black frames (lens covered, exposure failure): images still come, with nothing in them.
struct CameraBlackout {
  FaultInterval when;
};

/// Camera frames are lost (a driver or bus dropping frames): each image is missing with probability `rate`.
struct FrameDrops {
  FaultInterval when;
  double rate = 0.5;  //!< [1] probability that an image is dropped, in (0, 1]
};

/// No laser scan arrives (cable, driver crash).
struct LaserDropout {
  FaultInterval when;
};

/// The laser driver repeats its last scan taken before the interval, with that scan's stamp (a hung driver
/// republishing a latched message).
struct LaserStale {
  FaultInterval when;
};

/// The laser driver hangs behind a live wrapper: it keeps publishing the ranges of its last scan taken before the
/// interval, bit for bit, under new stamps (the navigator must see through the fresh stamps).
struct LaserFrozen {
  FaultInterval when;
};

/// Phantom returns (dust, rain, reflections): each beam reads, with probability `rate`, a range drawn
/// uniformly in [laser range_min, max_range].
struct SpuriousReturns {
  FaultInterval when;
  double rate = 0.05;      //!< [1] probability that a beam reads a phantom range, in (0, 1]
  double max_range = 3.0;  //!< [m] phantom ranges are at most this, > 0
};

/// The wheels slip: at `at_s` the odometry pose jumps by `jump` (in the robot frame) and goes on from there.
struct OdometrySlip {
  double at_s = 0.0;      //!< [s] when, ≥ 0
  geometry::Pose2 jump;   //!< [m, m, rad] the false motion the odometry integrates at once
};

/// The odometry drifts: over the interval its heading turns by an extra `yaw_rate` and its distances are
/// (1 + speed_scale)× the true ones (a wheel losing pressure, a slippery floor).
struct OdometryDrift {
  FaultInterval when;
  double yaw_rate = 0.0349065850398866;  //!< [rad/s] extra turn rate read by the odometry (2 deg/s), |·| ≤ 90 deg/s
  double speed_scale = 0.0;              //!< [1] relative error of the distances read, in (−0.9, 0.9)
};

/// A person steps in front of the robot: at `at_s` a cylinder of `radius` stands `distance` ahead of the
/// robot's centre, on its heading; it leaves at `leave_s` (never when absent).
struct PersonAppears {
  double at_s = 0.0;               //!< [s] when it appears, ≥ 0
  std::optional<double> leave_s;   //!< [s] when it leaves, > at_s
  double distance = 1.2;           //!< [m] from the robot's centre to the person's, > radius + robot radius
  double radius = 0.25;            //!< [m] of the person (shoulders), > 0
  double height = 1.75;            //!< [m] of the person, > 0
};

/// A scenario's `faults:` section. Each entry may be one map or a list of them.
struct FaultsConfig {
  std::vector<CameraBlackout> camera_blackout;
  std::vector<FrameDrops> frame_drops;
  std::vector<LaserDropout> laser_dropout;
  std::vector<LaserStale> laser_stale;
  std::vector<LaserFrozen> laser_frozen;
  std::vector<SpuriousReturns> spurious_returns;
  std::vector<OdometrySlip> odometry_slip;
  std::vector<OdometryDrift> odometry_drift;
  std::vector<PersonAppears> person;

  bool empty() const;
  /// The names of the fault classes present ("laser_dropout", "person", ...), in the order above.
  std::vector<std::string> names() const;
};

/// The sensor faults of one mission, applied to each step's readings. State: the scan held by a stale laser,
/// the odometry as the faulty wheels have integrated it, and the random stream of the drops and phantoms.
class SensorFaults {
 public:
  /// `laser` gives the phantom returns' minimum range.
  SensorFaults(FaultsConfig config, const LaserConfig& laser, std::uint64_t seed);

  /// Changes `readings` as the faults acting at each reading's own stamp do.
  void apply(SimulatedReadings& readings);

  const FaultsConfig& config() const { return config_; }

 private:
  void apply_to_camera(SimulatedReadings& readings);
  void apply_to_laser(SimulatedReadings& readings);
  void apply_to_odometry(OdometryReading& reading);

  FaultsConfig config_;
  double laser_range_min_;
  std::mt19937_64 rng_;
  std::optional<SimulatedScan> last_good_scan_;  // what a stale or frozen laser repeats
  std::optional<OdometryReading> last_true_odometry_;
  geometry::Pose2 odom_T_robot_reported_;        // the odometry as the faulty wheels integrate it
};

}  // namespace vsnav::sim
