#pragma once

// A scenario: the world, the robot, its sensors and the mission, as read from a YAML file (docs/sim.md
// documents the format). Angles are degrees in files (keys ending in `_deg`) and radians here.

#include <filesystem>
#include <optional>
#include <string>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/faults.hpp"
#include "vsnav/sim/laser_simulator.hpp"
#include "vsnav/sim/odometry_model.hpp"
#include "vsnav/sim/unicycle_motion.hpp"
#include "vsnav/sim/world.hpp"

namespace vsnav::sim {

/// The robot's body and motors. Defaults: the thesis robot (Lina) as vsnav models it.
struct RobotConfig {
  geometry::Pose2 start;  //!< [m, m, rad] pose at t = 0
  double radius = 0.25;   //!< [m] radius of the circular footprint, > 0
  MotionLimits limits;    //!< speed and turn-rate limits
};

/// A stereo pair: the right camera sits `baseline` to the right of the left one, which is the camera.
struct StereoConfig {
  double baseline = 0.12;  //!< [m] distance between the optical centres, > 0
};

struct SensorsConfig {
  CameraConfig camera;                //!< the (left) camera used for servoing
  LaserConfig laser;                  //!< the 2-D laser range finder
  OdometryConfig odometry;            //!< wheel odometry
  std::optional<StereoConfig> stereo;  //!< present: render a stereo pair
};

/// A key view of a route: where its reference image is taken, and of which poster.
struct RouteKeyView {
  std::string landmark;  //!< id of the poster seen from there
  geometry::Pose2 goal;  //!< [m, m, rad] robot pose where the reference image is taken
};

/// A waypoint of a teach drive: driven through, or, with a heading, stopped at and turned to it (the last is
/// always stopped at).
struct TeachWaypoint {
  Eigen::Vector2d position;       //!< [m]
  std::optional<double> heading;  //!< [rad]
};

struct MissionConfig {
  std::string landmark = "goal";  //!< id of the poster whose reference image defines the goal
  geometry::Pose2 goal;           //!< [m, m, rad] robot pose where the reference image is taken
  /// The key views of a route in the order they are driven, two or more, the last one `landmark` at `goal`;
  /// empty for a mission to one goal.
  std::vector<RouteKeyView> route;
  /// A route taught before (`vsnav teach`), repeated with its own references instead of rendering them: the
  /// folder as the file gives it (relative to the file's folder), empty for none. `route`, when given with it, is
  /// where its key views truly were (for the metrics and the map; `vsnav teach` writes it), one per key view;
  /// without it `landmark` and `goal` are the true last key view.
  std::string route_file;
  std::filesystem::path route_folder;  //!< route_file resolved against the scenario file's folder
  /// The teach drive of `vsnav teach`: waypoints from the robot's start, in the world without its obstacles;
  /// empty for none.
  std::vector<TeachWaypoint> teach_path;
  double timeout_s = 180.0;       //!< [s] the mission fails when it takes longer, > 0
  /// [m] a stop the navigator calls the goal but farther than this from the true goal is a failure (a false
  /// success, e.g. after an odometry slip), > 0
  double goal_tolerance_m = 0.3;
};

struct Scenario {
  std::string name;        //!< used for output folders
  World world;
  RobotConfig robot;
  SensorsConfig sensors;
  MissionConfig mission;
  FaultsConfig faults;  //!< sensor faults and people to inject (none by default; docs/reliability.md)
  /// The file's `navigator:` section as YAML text, kept for the navigation layer and opaque to the
  /// simulator (which knows nothing of the robot's software); empty when the file has none.
  std::string navigator_yaml;
};

/// Reads and validates a scenario file; relative image paths are relative to the file's folder.
/// Throws ConfigError naming the key path (`world.obstacles[1].box.size: ...`) for an unknown key, a value
/// of the wrong type or out of range, and every failure of validate_scenario; InputError when the file
/// cannot be read.
Scenario load_scenario(const std::filesystem::path& file);

/// The same from YAML text; `base_directory` resolves relative image paths, `default_name` is the name when
/// the text has none.
Scenario parse_scenario(const std::string& yaml_text, const std::filesystem::path& base_directory,
                        const std::string& default_name = "scenario");

/// The checks that need the whole scenario, with ConfigError naming the offending key path: every poster
/// hangs flat on a wall (centre on it, facing perpendicular to it, inside its length and height); the robot at
/// its start, at the goal and at every key view of a route overlaps no obstacle and no wall; the mission's
/// landmarks exist; poster ids are
/// unique; the sensors sit below the ceiling; a person of the faults appears clear of the robot.
void validate_scenario(const Scenario& scenario);

/// The scenario as a YAML file that load_scenario reads back into the same scenario, to the last bit: every key
/// written, each number as the shortest decimal that reads back to the same double, each angle in degrees as
/// file_degrees gives it (exact for every angle a file can hold: file_angle). Poster images are written as given
/// (`procedural:SEED` or the path the scenario was read with, relative to its own file).
std::string scenario_to_yaml(const Scenario& scenario);

/// [deg] What a scenario file's `_deg` key holds for the angle `radians`: among the doubles nearest
/// rad_to_deg(radians), the one with the shortest decimal that load_scenario reads back (deg_to_rad) as exactly
/// `radians`; rad_to_deg(radians) itself when none does (then the file holds the angle to within an ulp or two,
/// not exactly: see file_angle).
double file_degrees(double radians);

/// [rad] The angle nearest `radians` that a scenario file holds exactly: what reading file_degrees(radians)
/// back gives. Degrees are the file's unit, and about one radian value in ten is deg_to_rad of no double at all;
/// generate_scenario passes its angles through this so that a saved random scenario is the scenario it made.
/// Idempotent; within a few ulps of `radians`.
double file_angle(double radians);

/// Writes scenario_to_yaml to `file`; throws InputError when it cannot be written.
void save_scenario(const Scenario& scenario, const std::filesystem::path& file);

/// The texture of `image` for a poster of `width` × `height` [m]: `procedural:SEED` generates one (about 1 px
/// per mm, at most 1024 px on a side); anything else is an image file, relative to `base_directory`, read
/// as grey. Throws ConfigError at `key_path` when the spec is malformed or the file cannot be read.
cv::Mat load_poster_texture(const std::string& image, double width, double height,
                            const std::filesystem::path& base_directory, const std::string& key_path);

/// `poster.texture` when it has one, else the texture its `procedural:SEED` image generates (as
/// load_poster_texture does). Throws ConfigError when it has neither.
cv::Mat poster_texture(const Poster& poster);

}  // namespace vsnav::sim
