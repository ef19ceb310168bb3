#pragma once

// `vsnav teach` in the simulator (docs/navigation.md, "Teaching a route"): a plain path follower drives the
// scenario's `mission.teach_path` in its world without the obstacles (and without faults), as a person would at the
// joystick; the robot's camera images and drifting odometry go to a navigation::RouteTeacher, which knows every
// poster by its picture and picks the key views. The outputs: the route folder, a map of the key views, and a
// scenario that repeats the taught route in the world with its obstacles.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/navigator_config.hpp"
#include "vsnav/navigation/route.hpp"
#include "vsnav/navigation/route_teacher.hpp"
#include "vsnav/sim/scenario.hpp"

namespace vsnav::experiments {

struct TeachRun {
  navigation::Route route;                        //!< what the teacher recorded (relative poses by odometry)
  std::vector<navigation::TaughtKeyView> taught;  //!< why and from which image, one per key view
  std::vector<geometry::Pose2> world_T_keys;      //!< where each key view truly was (the simulator's truth)
  std::vector<geometry::Pose2> trajectory;        //!< the true pose at each image of the drive
  double duration_s = 0.0;                        //!< [s] simulated time of the drive
  int images = 0;                                 //!< [1] camera images given to the teacher
};

/// Called after each camera image with the simulated time [s] and the key views recorded so far.
using TeachProgress = std::function<void(double t, std::size_t key_views)>;

/// Drives `scenario`'s teach path with noise streams from `seed` and teaches the route with `config`'s `teach.*`
/// and `tracker.*` (and its robot limits). Every poster of the world is a landmark, known by its picture and size.
/// Throws ConfigError at `mission.teach_path` when the scenario has none, InputError when the drive touches a wall
/// (naming where and when), does not reach the path's end within mission.timeout_s, or RouteTeacher::finish refuses
/// what it saw.
TeachRun teach_route(const sim::Scenario& scenario, std::uint64_t seed, const navigation::NavigatorConfig& config,
                     const TeachProgress& progress = {});

/// The scenario that repeats `run`'s route from the folder `route_file` (as written in the scenario file): the same
/// world, obstacles and faults included, `mission.route_file` set, `mission.route` the true key views, no teach path.
/// `from_folder` is the taught scenario's folder and `to_folder` the new file's: poster images given as files are
/// made relative to it.
sim::Scenario repeat_scenario(const sim::Scenario& scenario, const TeachRun& run, const std::string& route_file,
                              const std::filesystem::path& from_folder, const std::filesystem::path& to_folder);

/// A top view (.png, .svg or .pdf by extension): the world as taught (no obstacles), the drive, each key view at its
/// true pose numbered with its landmark and why it was taken, and where the odometry put it.
void save_teach_map(const sim::Scenario& scenario, const TeachRun& run, const std::filesystem::path& path);

/// A top view of a teach without a world (`vsnav teach --bag`), in the odometry frame: the drive (`drive`, the
/// odometry at each image), and each key view of `taught` with its heading, numbered with its landmark and why it
/// was taken. Throws InputError unless `taught` has one entry per key view of `route`.
void save_odometry_teach_map(const navigation::Route& route, const std::vector<navigation::TaughtKeyView>& taught,
                             const std::vector<geometry::Pose2>& drive, const std::string& title,
                             const std::filesystem::path& path);

}  // namespace vsnav::experiments
