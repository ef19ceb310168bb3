#include "vsnav/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/sim/ground_truth.hpp"

namespace vsnav::sim {

namespace {

// Independent streams for each sensor from one seed (SplitMix64 finalizer), so that changing one sensor's
// rate leaves the noise of the others unchanged.
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The buffer to render the next frame into: last frame's memory when no one else holds that frame any more
// (the caller has dropped its readings), otherwise a fresh one, so that a frame a caller keeps never changes.
cv::Mat& reusable(cv::Mat& buffer) {
  if (buffer.u != nullptr && buffer.u->refcount > 1) {
    buffer.release();
  }
  return buffer;
}

// Events closer than this are simultaneous: rates given in Hz rarely make exact binary periods.
constexpr double kTimeEpsilon = 1e-9;

}  // namespace

Simulation::Simulation(Scenario scenario, std::uint64_t seed)
    : scenario_(std::move(scenario)),
      camera_((scenario_.sensors.camera.validate(), scenario_.sensors.camera.pinhole())),
      renderer_(scenario_.world, camera_),
      laser_(scenario_.world, scenario_.sensors.laser),
      odometry_(scenario_.sensors.odometry, stream_seed(seed, 0)),
      camera_rng_(stream_seed(seed, 1)),
      laser_rng_(stream_seed(seed, 2)),
      world_T_robot_(scenario_.robot.start),
      static_obstacles_(scenario_.world.obstacles),
      person_positions_(scenario_.faults.person.size()),
      person_present_(scenario_.faults.person.size(), false),
      pedestrians_(scenario_.world.people),
      faults_(scenario_.faults, scenario_.sensors.laser, stream_seed(seed, 3)) {
  scenario_.robot.limits.validate();
  place_walkers();
  if (clearance_at(world_T_robot_.translation()) <= 0.0) {
    touch(world_T_robot_.translation());
  }
}

SimulatedReadings Simulation::step(const geometry::UnicycleVelocity& command, double dt) {
  if (!(dt >= 0.0 && std::isfinite(dt))) {
    throw InputError("Simulation::step: dt must be finite and ≥ 0 s (got " + std::to_string(dt) + ")");
  }
  velocity_ = clamp_velocity(command, scenario_.robot.limits);
  update_people();
  const SensorsConfig& sensors = scenario_.sensors;
  SimulatedReadings readings;
  const double end = time_ + dt;
  while (true) {
    const double next_event = std::min({next_image_, next_scan_, next_odometry_});
    const double until = std::min(next_event, end);
    if (until > time_) {
      const geometry::Pose2 moved = geometry::integrate_unicycle(world_T_robot_, velocity_, until - time_);
      time_ = until;
      place_walkers();
      if (clearance_at(moved.translation()) > 0.0) {
        world_T_robot_ = moved;
      } else {
        touch(moved.translation());
      }
    }
    if (next_event > end + kTimeEpsilon) {
      break;
    }
    time_ = std::max(time_, next_event);
    if (next_odometry_ <= time_ + kTimeEpsilon) {
      // Wheels measure what the motors did; while pressed against an obstacle they slip on the spot.
      const geometry::UnicycleVelocity executed = collided_ ? geometry::UnicycleVelocity{} : velocity_;
      readings.odometry = odometry_.measure(executed, time_ - last_odometry_, time_);
      last_odometry_ = time_;
      next_odometry_ += 1.0 / sensors.odometry.rate_hz;
    }
    if (next_scan_ <= time_ + kTimeEpsilon) {
      const geometry::Pose2 world_T_laser = world_T_robot_ * sensors.laser.mount.robot_T_sensor();
      readings.scan = make_scan(laser_.cast(world_T_laser), sensors.laser, time_, laser_rng_);
      next_scan_ += 1.0 / sensors.laser.rate_hz;
    }
    if (next_image_ <= time_ + kTimeEpsilon) {
      cv::Mat& image = reusable(image_buffer_);
      renderer_.render(camera_pose_on_robot(world_T_robot_, sensors.camera.mount), image);
      apply_camera_effects(image, sensors.camera, velocity_.angular, camera_rng_);
      readings.image = image;
      if (sensors.stereo) {
        cv::Mat& right = reusable(right_image_buffer_);
        renderer_.render(camera_pose_on_robot(world_T_robot_, sensors.camera.mount, sensors.stereo->baseline), right);
        apply_camera_effects(right, sensors.camera, velocity_.angular, camera_rng_);
        readings.right_image = right;
      }
      readings.image_stamp = time_;
      next_image_ += 1.0 / sensors.camera.rate_hz;
    }
  }
  time_ = end;
  faults_.apply(readings);
  return readings;
}

void Simulation::update_people() {
  bool changed = false;
  for (std::size_t i = 0; i < scenario_.faults.person.size(); ++i) {
    const PersonAppears& person = scenario_.faults.person[i];
    const bool due = person.at_s <= time_ + kTimeEpsilon && (!person.leave_s || *person.leave_s > time_ + kTimeEpsilon);
    if (due && !person_positions_[i]) {
      person_positions_[i] = world_T_robot_ * Eigen::Vector2d(person.distance, 0.0);  // straight ahead
    }
    const bool present = due && person_positions_[i].has_value();
    changed = changed || present != person_present_[i];
    person_present_[i] = present;
  }
  if (!changed) {
    return;
  }
  scenario_.world.obstacles = static_obstacles_;
  for (std::size_t i = 0; i < person_present_.size(); ++i) {
    if (person_present_[i]) {
      const PersonAppears& person = scenario_.faults.person[i];
      scenario_.world.obstacles.emplace_back(CylinderObstacle{*person_positions_[i], person.radius, person.height});
    }
  }
  // The renderer and the ray caster prepare their world once: build them again for the new one.
  renderer_ = CameraRenderer(scenario_.world, camera_);
  laser_ = LaserRayCaster(scenario_.world, scenario_.sensors.laser);
  place_walkers();
}

// The world's people where they are now, for the sensors and the clearance; one walking into the robot collides.
void Simulation::place_walkers() {
  if (scenario_.world.people.empty()) {
    return;
  }
  pedestrians_.advance(time_, world_T_robot_.translation(), scenario_.robot.radius);
  walkers_now_ = pedestrians_.cylinders();
  renderer_.place_people(walkers_now_);
  laser_.place_people(walkers_now_);
  if (clearance_at(world_T_robot_.translation()) <= 0.0) {
    touch(world_T_robot_.translation());
  }
}

// A contact of the robot's footprint at `position`: the first one is kept, with what was touched and how fast the
// robot was moving towards it.
void Simulation::touch(const Eigen::Vector2d& position) {
  collided_ = true;
  if (contact_) {
    return;
  }
  Contact contact{time_, std::nullopt, 0.0};
  Eigen::Vector2d towards = Eigen::Vector2d::Zero();
  double nearest = robot_clearance(scenario_.world, position, scenario_.robot.radius);
  for (std::size_t i = 0; i < walkers_now_.size(); ++i) {
    const Eigen::Vector2d to_person = walkers_now_[i].center - position;
    const double gap = to_person.norm() - walkers_now_[i].radius - scenario_.robot.radius;
    if (gap <= nearest) {
      nearest = gap;
      contact.person = i;
      towards = to_person.normalized();
    }
  }
  if (contact.person) {
    const Eigen::Vector2d heading(std::cos(world_T_robot_.theta), std::sin(world_T_robot_.theta));
    contact.approach_speed = velocity_.linear * heading.dot(towards);
  } else {
    contact.approach_speed = std::abs(velocity_.linear);  // a wall or an obstacle stands: the robot went into it
  }
  contact_ = contact;
}

// [m] from the robot's footprint at `position` to the nearest wall, obstacle or walking person.
double Simulation::clearance_at(const Eigen::Vector2d& position) const {
  double clearance = robot_clearance(scenario_.world, position, scenario_.robot.radius);
  for (const CylinderObstacle& walker : walkers_now_) {
    clearance = std::min(clearance, (position - walker.center).norm() - walker.radius - scenario_.robot.radius);
  }
  return clearance;
}

GroundTruth Simulation::ground_truth() const {
  GroundTruth truth;
  truth.stamp = time_;
  truth.world_T_robot = world_T_robot_;
  truth.velocity = velocity_;
  truth.clearance = clearance_at(world_T_robot_.translation());
  truth.collided = collided_;
  truth.contact = contact_;
  for (std::size_t i = 0; i < person_present_.size(); ++i) {
    truth.people.push_back(person_present_[i] ? person_positions_[i] : std::nullopt);
  }
  truth.walkers = pedestrians_.states();
  if (const Poster* landmark = scenario_.world.find_poster(scenario_.mission.landmark)) {
    const LevelCameraPose pose = camera_pose_on_robot(world_T_robot_, scenario_.sensors.camera.mount);
    truth.landmark_corners = poster_corners_in_image(*landmark, pose, camera_);
    std::optional<World> with_people;
    if (!scenario_.world.people.empty()) {
      with_people = scenario_.world.with_people_standing(walkers_now_);  // the people occlude the landmark too
    }
    truth.landmark_fully_visible = poster_fully_visible(with_people ? *with_people : scenario_.world, *landmark, pose,
                                                        camera_);
  }
  return truth;
}

cv::Mat Simulation::render_view(const geometry::Pose2& world_T_robot) const {
  const LevelCameraPose pose = camera_pose_on_robot(world_T_robot, scenario_.sensors.camera.mount);
  if (scenario_.world.people.empty()) {
    return renderer_.render(pose);
  }
  World nobody_walking = scenario_.world;
  nobody_walking.people.clear();
  return CameraRenderer(nobody_walking, camera_).render(pose);
}

}  // namespace vsnav::sim
