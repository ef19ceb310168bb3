#pragma once

// The simulation loop: the robot moves in the world under velocity commands and its sensors sample the
// world at their own rates, each with its own random stream. What the robot's software may read (images,
// scans, odometry) is kept apart from the ground truth (true pose, true landmark corners, clearance).

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/faults.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/odometry_model.hpp"
#include "vsnav/sim/pedestrians.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::sim {

/// The sensor data that fell due during one step: the latest reading of each sensor, stamped with the
/// time it was taken, or nothing for a sensor that did not fire.
struct SimulatedReadings {
  std::optional<double> image_stamp;     //!< [s] when the image (and the right image) was taken
  std::optional<cv::Mat> image;          //!< 8-bit grey, the (left) camera
  std::optional<cv::Mat> right_image;    //!< the right camera of a stereo pair, when configured
  std::optional<SimulatedScan> scan;     //!< the laser
  std::optional<OdometryReading> odometry;
};

/// The robot's first contact with something.
struct Contact {
  double stamp = 0.0;                 //!< [s]
  std::optional<std::size_t> person;  //!< the World::people index of the person touched; none: a wall or obstacle
  /// [m/s] how fast the robot was moving towards what it touched (its velocity along the direction to it; ≤ 0: it
  /// stood, or moved away, and a person walked into it)
  double approach_speed = 0.0;
};

/// What is true, for tests and metrics only.
struct GroundTruth {
  double stamp = 0.0;                 //!< [s]
  geometry::Pose2 world_T_robot;      //!< true pose
  geometry::UnicycleVelocity velocity;          //!< the velocity the motors executed
  std::array<std::optional<Eigen::Vector2d>, 4> landmark_corners;  //!< [px] true corners in the camera image
  bool landmark_fully_visible = false;  //!< all corners in the image and in sight
  double clearance = 0.0;             //!< [m] from the robot's footprint to the nearest surface
  bool collided = false;              //!< the robot touched something at some point (it then stopped there)
  /// [m] where each person of the scenario's faults stands now (world frame, in the faults' order); nothing for
  /// one not there (not yet come, or gone)
  std::vector<std::optional<Eigen::Vector2d>> people;
  std::vector<WalkerState> walkers;  //!< each person of the world (World::people) now, in order
  std::optional<Contact> contact;    //!< the first contact, once `collided`
};

class Simulation {
 public:
  /// Throws InputError when the scenario's sensors are invalid or its landmark has no texture.
  Simulation(Scenario scenario, std::uint64_t seed);

  /// Executes `command` (clamped to the robot's limits) for `dt` [s] ≥ 0 and returns what the sensors
  /// produced in [now, now + dt] (a sensor due exactly now fires first), changed by the scenario's sensor
  /// faults. A motion that would overlap a wall, an obstacle or a walking person is refused: the robot stays where
  /// it touched and `collided` becomes true, as it does when a person walks into it. The world's people walk
  /// (sim::Pedestrians: the attentive ones wait while the robot is in their way) and the sensors see them where they
  /// are at each reading's time. A person of the scenario's
  /// faults appears (and leaves) at the start of the step that begins at or after its time.
  SimulatedReadings step(const geometry::UnicycleVelocity& command, double dt);

  double time() const { return time_; }
  GroundTruth ground_truth() const;
  /// The scenario, its world holding the people that stand in it now.
  const Scenario& scenario() const { return scenario_; }
  /// Where each person of the scenario's faults stood or stands (in order; nothing for one not yet come).
  const std::vector<std::optional<Eigen::Vector2d>>& person_positions() const { return person_positions_; }

  /// The noise-free image the camera would take with the robot at `world_T_robot` and nobody walking about, e.g.
  /// the reference image at the mission's goal.
  cv::Mat render_view(const geometry::Pose2& world_T_robot) const;

 private:
  Scenario scenario_;
  geometry::PinholeCamera camera_;
  CameraRenderer renderer_;
  LaserRayCaster laser_;
  OdometryModel odometry_;
  std::mt19937_64 camera_rng_;
  std::mt19937_64 laser_rng_;
  double time_ = 0.0;
  geometry::Pose2 world_T_robot_;
  geometry::UnicycleVelocity velocity_;
  bool collided_ = false;
  std::optional<Contact> contact_;
  double next_image_ = 0.0;
  double next_scan_ = 0.0;
  double next_odometry_ = 0.0;
  double last_odometry_ = 0.0;
  void update_people();
  void place_walkers();
  double clearance_at(const Eigen::Vector2d& position) const;
  void touch(const Eigen::Vector2d& position);

  std::vector<Obstacle> static_obstacles_;  // the scenario's own obstacles, without the people
  std::vector<std::optional<Eigen::Vector2d>> person_positions_;
  std::vector<bool> person_present_;
  Pedestrians pedestrians_;                    // the world's people walking
  std::vector<CylinderObstacle> walkers_now_;  // where they are at time_
  SensorFaults faults_;
  cv::Mat image_buffer_;        // the last (left) image, its memory reused once callers let it go
  cv::Mat right_image_buffer_;  // the same for the right camera
};

}  // namespace vsnav::sim
