#pragma once

// The simulated 2-D laser range finder: exact ray casting against walls and obstacles, then the sensor's
// imperfections (range noise, no return beyond the maximum range, spurious returns). The thesis robot
// carries a Hokuyo URG-04LX: 240°, 682 beams (0.352° steps), 5 m, 10 Hz (THESIS §1).

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/sensor_mount.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

/// What the laser sees and how well.
struct LaserConfig {
  /// [rad] field of view centred on the sensor's x axis (240°), (0, 2π]: deg_to_rad(240) to the last bit, what a
  /// scenario file's `fov_deg: 240` reads as (a literal: ROS's C++17 adapter includes this header)
  double fov = 4.1887902047863905;
  int beams = 682;                 //!< [1] number of beams, ≥ 2
  double range_min = 0.02;         //!< [m] closer returns are reported as −inf (REP-117), ≥ 0
  double range_max = 5.0;          //!< [m] no return beyond this range (+inf, REP-117), > range_min
  double rate_hz = 10.0;           //!< [Hz] scan rate, > 0
  SensorMount mount{0.15, 0.0, 0.3};  //!< mounting point; obstacles lower than z are not seen
  double range_sigma = 0.01;       //!< [m] standard deviation of the Gaussian range noise, ≥ 0
  double outlier_rate = 0.002;     //!< [1] probability that a beam returns a spurious range, in [0, 1]

  /// Throws InputError naming the field when a value is out of its range.
  void validate() const;
  /// [rad] angle between neighbouring beams, fov / (beams − 1).
  double angle_increment() const { return fov / (beams - 1); }
};

/// One scan with the meaning of ROS's sensor_msgs/LaserScan: beam i points at angle_min + i·angle_increment
/// [rad] counter-clockwise from the sensor's x axis. Ranges follow REP-117: +inf for no return within
/// range_max, −inf for a target closer than range_min.
struct SimulatedScan {
  double stamp = 0.0;            //!< [s] simulation time of the scan
  double angle_min = 0.0;        //!< [rad] angle of the first beam
  double angle_increment = 0.0;  //!< [rad] between neighbouring beams
  double range_min = 0.0;        //!< [m]
  double range_max = 0.0;        //!< [m]
  std::vector<float> ranges;     //!< [m] one per beam
};

/// Exact ranges of every beam from a laser pose, with no noise: the distance to the first wall or obstacle
/// taller than the laser, or +inf when nothing is within range_max. Built once per world; each cast visits
/// for every surface only the beams inside the angle it subtends, instead of testing every beam against
/// every surface.
class LaserRayCaster {
 public:
  /// Throws InputError for an invalid configuration.
  LaserRayCaster(const World& world, const LaserConfig& config);

  /// Ranges [m] of the `config.beams` beams from the laser at `world_T_laser`, into `ranges` (resized).
  void cast(const geometry::Pose2& world_T_laser, std::vector<double>& ranges) const;
  std::vector<double> cast(const geometry::Pose2& world_T_laser) const;

  /// Moves the world's people to where they are now (World::people_at): the next scans see them there. Throws
  /// InputError for another number of people than the world's.
  void place_people(const std::vector<CylinderObstacle>& people);

  const LaserConfig& config() const { return config_; }

 private:
  struct Circle {
    Eigen::Vector2d center;
    double radius;
  };
  LaserConfig config_;
  std::vector<WallSegment> segments_;  // walls and the sides of boxes tall enough to be seen
  std::vector<Circle> circles_;        // cylinders tall enough to be seen, then the people
  std::size_t static_circles_ = 0;     // circles_[static_circles_ ...] are the people
  std::size_t people_ = 0;             // the world's people
  std::vector<double> beam_cos_;       // per beam, in the laser frame
  std::vector<double> beam_sin_;
};

/// Adds the sensor's imperfections to exact ranges: Gaussian noise of range_sigma, with probability
/// outlier_rate a spurious return uniform between range_min and the true range (dust, mixed pixels at
/// edges), then the REP-117 codes for out-of-range values.
SimulatedScan make_scan(const std::vector<double>& exact_ranges, const LaserConfig& config, double stamp,
                        std::mt19937_64& rng);

}  // namespace vsnav::sim
