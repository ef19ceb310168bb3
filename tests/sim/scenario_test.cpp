#include "vsnav/sim/scenario.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "support/random.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::geometry::deg_to_rad;
using vsnav::sim::parse_scenario;

// The example of issue #6, key for key.
const std::string kExample = R"(
name: thesis_experiment
world:
  wall_height: 2.5
  walls:
    - [[-1, -3], [9, -3], [9, 3], [-1, 3], [-1, -3]]
  posters:
    - id: goal
      image: procedural:7
      size: [0.558, 0.735]
      center: [9.0, 0.0, 1.25]
      facing_deg: 180
  obstacles:
    - box: {center: [4.5, 0.1], size: [0.6, 1.0], yaw_deg: 0, height: 0.9}
    - cylinder: {center: [2.0, -1.5], radius: 0.25, height: 1.0}
robot:
  start: {x: 0.0, y: 0.0, heading_deg: 5}
  radius: 0.25
  max_speed: 0.4
  max_turn_rate_deg: 60
sensors:
  camera: {width: 640, height: 480, hfov_deg: 60, rate_hz: 15, mount: {x: 0.1, y: 0.0, z: 0.9}, noise_sigma: 2.0}
  laser: {fov_deg: 240, beams: 682, range_max: 5.0, rate_hz: 10, mount: {x: 0.15, y: 0.0, z: 0.3}, range_sigma: 0.01, outlier_rate: 0.002}
  odometry: {rate_hz: 50, v_sigma: 0.02, w_sigma: 0.02, wheel_radius_error: 0.01}
  stereo: {baseline: 0.12}
mission:
  landmark: goal
  goal: {x: 7.8, y: 0.0, heading_deg: 0}
  timeout_s: 180
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Parses `text` expecting a ConfigError at `key_path` whose message contains `words`.
void expect_config_error(const std::string& text, const std::string& key_path, const std::string& words) {
  try {
    parse_scenario(text, ".");
    ADD_FAILURE() << "no ConfigError; expected one at " << key_path;
  } catch (const vsnav::ConfigError& e) {
    EXPECT_EQ(e.key_path(), key_path) << e.what();
    EXPECT_THAT(e.what(), HasSubstr(words));
  }
}

TEST(Scenario, ReadsEveryKeyOfTheIssueExampleInSiUnits) {
  const auto scenario = parse_scenario(kExample, ".");
  EXPECT_EQ(scenario.name, "thesis_experiment");
  EXPECT_EQ(scenario.world.wall_height, 2.5);
  ASSERT_EQ(scenario.world.walls.size(), 1u);
  EXPECT_EQ(scenario.world.wall_segments().size(), 4u);
  ASSERT_EQ(scenario.world.posters.size(), 1u);
  const auto& poster = scenario.world.posters[0];
  EXPECT_EQ(poster.id, "goal");
  EXPECT_EQ(poster.width, 0.558);
  EXPECT_EQ(poster.height, 0.735);
  EXPECT_NEAR(std::abs(poster.facing), vsnav::geometry::pi, 1e-12);
  // A procedural texture is generated when a scene is shaded, not when the scenario is read.
  EXPECT_TRUE(poster.texture.empty());
  const cv::Mat texture = vsnav::sim::poster_texture(poster);
  EXPECT_EQ(texture.type(), CV_8UC1);
  EXPECT_EQ(texture.cols, 558);
  EXPECT_EQ(texture.rows, 735);
  EXPECT_EQ(cv::norm(texture, vsnav::sim::load_poster_texture(poster.image, 0.558, 0.735, ".", "image"), cv::NORM_INF),
            0.0);
  ASSERT_EQ(scenario.world.obstacles.size(), 2u);
  const auto& box = std::get<vsnav::sim::BoxObstacle>(scenario.world.obstacles[0]);
  EXPECT_EQ(box.size, Eigen::Vector2d(0.6, 1.0));
  EXPECT_EQ(box.height, 0.9);
  EXPECT_EQ(std::get<vsnav::sim::CylinderObstacle>(scenario.world.obstacles[1]).radius, 0.25);
  EXPECT_NEAR(scenario.robot.start.theta, deg_to_rad(5.0), 1e-15);
  EXPECT_NEAR(scenario.robot.limits.max_turn_rate, deg_to_rad(60.0), 1e-15);
  EXPECT_NEAR(scenario.sensors.camera.hfov, deg_to_rad(60.0), 1e-15);
  EXPECT_EQ(scenario.sensors.camera.mount.z, 0.9);
  EXPECT_NEAR(scenario.sensors.laser.fov, deg_to_rad(240.0), 1e-15);
  EXPECT_EQ(scenario.sensors.laser.beams, 682);
  EXPECT_EQ(scenario.sensors.odometry.rate_hz, 50.0);
  ASSERT_TRUE(scenario.sensors.stereo.has_value());
  EXPECT_EQ(scenario.sensors.stereo->baseline, 0.12);
  EXPECT_EQ(scenario.mission.landmark, "goal");
  EXPECT_EQ(scenario.mission.goal.x, 7.8);
  EXPECT_EQ(scenario.mission.timeout_s, 180.0);
}

TEST(Scenario, OptionalSectionsTakeTheThesisRobotDefaults) {
  const auto scenario = parse_scenario(R"(
world:
  walls: [[[-1, -2], [6, -2], [6, 2], [-1, 2], [-1, -2]]]
  posters: [{id: goal, center: [6, 0, 1.2], facing_deg: 180}]
mission: {landmark: goal, goal: {x: 5, y: 0}}
)",
                                       ".", "fallback");
  EXPECT_EQ(scenario.name, "fallback");
  EXPECT_EQ(scenario.sensors.camera.width, 640);
  EXPECT_EQ(scenario.sensors.laser.beams, 682);
  EXPECT_EQ(scenario.sensors.laser.range_max, 5.0);
  EXPECT_FALSE(scenario.sensors.stereo.has_value());
  EXPECT_EQ(scenario.world.posters[0].width, 0.558);
  EXPECT_EQ(scenario.robot.radius, 0.25);
}

TEST(Scenario, UnknownKeysAreErrorsNamingTheirPath) {
  expect_config_error(replaced(kExample, "radius: 0.25\n", "radius: 0.25\n  wheels: 2\n"), "robot.wheels",
                      "unknown key");
  expect_config_error(replaced(kExample, "yaw_deg: 0,", "yaw: 0,"), "world.obstacles[0].box.yaw", "yaw_deg");
  expect_config_error(replaced(kExample, "stereo: {baseline: 0.12}", "stereo: {base: 0.12}"),
                      "sensors.stereo.base", "unknown key");
}

TEST(Scenario, KeysThatAreNotNamesAreErrorsNamingTheMap) {
  // Found by the scenario fuzz harness: `{&center: [4.5, 0.1]}` anchors the list (an anchor's name may hold a
  // colon) and makes it the key, and converting that key made yaml-cpp throw its own exception.
  expect_config_error(replaced(kExample, "box: {center: [4.5, 0.1]", "box: {&center: [4.5, 0.1]"),
                      "world.obstacles[0].box", "keys must be names, got a list as a key");
  expect_config_error(replaced(kExample, "radius: 0.25\n", "radius: 0.25\n  ~: 2\n"), "robot", "got nothing");
  expect_config_error(replaced(kExample, "radius: 0.25\n", "radius: 0.25\n  [a, b]: 2\n"), "robot", "got a list");
  expect_config_error(replaced(kExample, "radius: 0.25\n", "radius: 0.25\n  {a: 1}: 2\n"), "robot", "got a map");
  expect_config_error("? [a]\n: 1\n", "(file)", "keys must be names");
}

TEST(Scenario, WrongTypesAndRangesNameTheKey) {
  expect_config_error(replaced(kExample, "max_speed: 0.4", "max_speed: fast"), "robot.max_speed", "number");
  expect_config_error(replaced(kExample, "max_speed: 0.4", "max_speed: -1"), "robot.max_speed", "(0, 10] m/s");
  expect_config_error(replaced(kExample, "beams: 682", "beams: 68.5"), "sensors.laser.beams", "whole number");
  expect_config_error(replaced(kExample, "size: [0.6, 1.0]", "size: [0.6]"), "world.obstacles[0].box.size",
                      "2 numbers");
  expect_config_error(replaced(kExample, "center: [9.0, 0.0, 1.25]", "center: [9.0, 0.0]"),
                      "world.posters[0].center", "3 numbers");
  expect_config_error(replaced(kExample, "landmark: goal", "landmark: [goal]"), "mission.landmark", "text");
}

TEST(Scenario, APosterOffEveryWallIsAnError) {
  expect_config_error(replaced(kExample, "center: [9.0, 0.0, 1.25]", "center: [8.5, 0.0, 1.25]"),
                      "world.posters[0].center", "not on a wall");
  expect_config_error(replaced(kExample, "facing_deg: 180", "facing_deg: 135"), "world.posters[0].facing_deg",
                      "not perpendicular");
  expect_config_error(replaced(kExample, "center: [9.0, 0.0, 1.25]", "center: [9.0, 2.9, 1.25]"),
                      "world.posters[0].center", "past the end");
  expect_config_error(replaced(kExample, "center: [9.0, 0.0, 1.25]", "center: [9.0, 0.0, 2.3]"),
                      "world.posters[0].center", "outside the wall");
}

TEST(Scenario, ARobotOrGoalInsideAnObstacleIsAnError) {
  expect_config_error(replaced(kExample, "start: {x: 0.0, y: 0.0", "start: {x: 4.4, y: 0.0"), "robot.start",
                      "world.obstacles[0]");
  expect_config_error(replaced(kExample, "goal: {x: 7.8, y: 0.0,", "goal: {x: 2.2, y: -1.4,"),
                      "mission.goal", "world.obstacles[1]");
  expect_config_error(replaced(kExample, "start: {x: 0.0, y: 0.0", "start: {x: -0.9, y: 0.0"), "robot.start",
                      "wall");
}

TEST(Scenario, TheLandmarkMustNameAPoster) {
  expect_config_error(replaced(kExample, "landmark: goal", "landmark: door"), "mission.landmark", "'door'");
}

// kExample as a route: past the box on its left, then to the goal.
std::string route_example() {
  return replaced(kExample, "  landmark: goal\n  goal: {x: 7.8, y: 0.0, heading_deg: 0}\n",
                  "  route:\n    - {landmark: goal, goal: {x: 3.0, y: 1.5, heading_deg: -10}}\n"
                  "    - {landmark: goal, goal: {x: 7.8, y: 0.0, heading_deg: 0}}\n");
}

TEST(Scenario, ARouteListsItsKeyViewsInOrderTheLastOneTheGoal) {
  const auto scenario = parse_scenario(route_example(), ".");
  ASSERT_EQ(scenario.mission.route.size(), 2u);
  EXPECT_EQ(scenario.mission.route[0].landmark, "goal");
  EXPECT_NEAR(scenario.mission.route[0].goal.x, 3.0, 1e-12);
  EXPECT_NEAR(scenario.mission.route[0].goal.theta, deg_to_rad(-10.0), 1e-12);
  EXPECT_EQ(scenario.mission.landmark, "goal");
  EXPECT_NEAR(scenario.mission.goal.x, 7.8, 1e-12);
  EXPECT_TRUE(parse_scenario(kExample, ".").mission.route.empty());
}

TEST(Scenario, RouteErrorsNameTheKeyView) {
  const std::string route = route_example();
  expect_config_error(replaced(route, "    - {landmark: goal, goal: {x: 3.0, y: 1.5, heading_deg: -10}}\n", ""),
                      "mission.route", "two key views or more");
  expect_config_error(replaced(route, "  route:\n", "  landmark: goal\n  route:\n"), "mission.landmark",
                      "not both");
  expect_config_error(replaced(route, "{landmark: goal, goal: {x: 3.0", "{landmark: door, goal: {x: 3.0"),
                      "mission.route[0].landmark", "'door'");
  expect_config_error(replaced(route, "goal: {x: 3.0, y: 1.5", "goal: {x: 4.5, y: 0.3"), "mission.route[0].goal",
                      "world.obstacles[0]");
  expect_config_error(replaced(route, "{landmark: goal, goal: {x: 7.8", "{landmark: goal, pose: {x: 7.8"),
                      "mission.route[1].pose", "unknown key");
}

// kExample with the issue's walker (#23) crossing the room at x = 5.6 and a person standing by the poster.
std::string people_example() {
  return replaced(kExample, "robot:\n",
                  "  people:\n"
                  "    - {radius: 0.25, speed: 1.1, start_s: 8.0, path: [[5.6, -2.6], [5.6, 2.6]], pause_s: [0, 4.0]}\n"
                  "    - {path: [[8.0, 2.0]], repeat: true, attentive: true}\n"
                  "robot:\n");
}

TEST(Scenario, PeopleWalkTheirPathsAtTheirSpeedsWithDefaultsForWhatIsLeftOut) {
  const auto scenario = parse_scenario(people_example(), ".");
  ASSERT_EQ(scenario.world.people.size(), 2u);
  const vsnav::sim::Walker& walker = scenario.world.people[0];
  EXPECT_EQ(walker.speed, 1.1);
  EXPECT_EQ(walker.start_s, 8.0);
  ASSERT_EQ(walker.path.size(), 2u);
  EXPECT_EQ(walker.path[1], Eigen::Vector2d(5.6, 2.6));
  EXPECT_EQ(walker.pause_s, (std::vector<double>{0.0, 4.0}));
  EXPECT_FALSE(walker.repeat);
  EXPECT_FALSE(walker.attentive);  // walks into what stands in its way
  const vsnav::sim::Walker& standing = scenario.world.people[1];
  EXPECT_EQ(standing.radius, 0.25);
  EXPECT_EQ(standing.height, 1.75);
  EXPECT_TRUE(standing.repeat);
  EXPECT_TRUE(standing.attentive);
  EXPECT_TRUE(parse_scenario(kExample, ".").world.people.empty());
}

TEST(Scenario, PeopleErrorsNameThePersonAndTheKey) {
  const std::string people = people_example();
  expect_config_error(replaced(people, "pause_s: [0, 4.0]", "pause_s: [4.0]"), "world.people[0].pause_s",
                      "one pause per waypoint");
  expect_config_error(replaced(people, "speed: 1.1", "speed: 0"), "world.people[0].speed", "(0, 3]");
  expect_config_error(replaced(people, "radius: 0.25, speed", "radius: 0.7, speed"), "world.people[0].radius",
                      "(0, 0.5]");
  expect_config_error(replaced(people, "repeat: true", "repeat: often"), "world.people[1].repeat", "true or false");
  expect_config_error(replaced(people, "attentive: true", "attentive: 2"), "world.people[1].attentive",
                      "true or false");
  expect_config_error(replaced(people, "{path: [[8.0, 2.0]]", "{path: [[8.0, 2.0]], name: bob"),
                      "world.people[1].name", "unknown key");
  // Through the box at (4.5, 0.1) and into the wall at y = 3.
  expect_config_error(replaced(people, "[[5.6, -2.6], [5.6, 2.6]]", "[[4.5, -2.6], [4.5, 2.6]]"),
                      "world.people[0].path[0]", "world.obstacles[0]");
  expect_config_error(replaced(people, "[[5.6, -2.6], [5.6, 2.6]]", "[[5.6, -2.6], [5.6, 2.9]]"),
                      "world.people[0].path[0]", "the wall");
  expect_config_error(replaced(people, "[[8.0, 2.0]]", "[[0.3, 0.2]]"), "world.people[1].path[0]",
                      "starts on the robot");
}

TEST(Scenario, ATeachPathListsWaypointsSomeWithAHeadingToStopAndLookAt) {
  const auto scenario = parse_scenario(
      replaced(kExample, "  landmark: goal\n", "  landmark: goal\n  teach_path: [[3.0, 1.5], [7.8, 0.0, -90]]\n"), ".");
  ASSERT_EQ(scenario.mission.teach_path.size(), 2u);
  EXPECT_NEAR((scenario.mission.teach_path[0].position - Eigen::Vector2d(3.0, 1.5)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(scenario.mission.teach_path[0].heading.has_value());
  ASSERT_TRUE(scenario.mission.teach_path[1].heading.has_value());
  EXPECT_NEAR(*scenario.mission.teach_path[1].heading, deg_to_rad(-90.0), 1e-12);
  EXPECT_TRUE(parse_scenario(kExample, ".").mission.teach_path.empty());
  expect_config_error(replaced(kExample, "  landmark: goal\n", "  landmark: goal\n  teach_path: [[3.0]]\n"),
                      "mission.teach_path[0]", "[x, y, heading_deg]");
  expect_config_error(replaced(kExample, "  landmark: goal\n", "  landmark: goal\n  teach_path: []\n"),
                      "mission.teach_path", "");
  expect_config_error(replaced(kExample, "  landmark: goal\n", "  landmark: goal\n  teach_path: [[1, x]]\n"),
                      "mission.teach_path[0][1]", "");
}

TEST(Scenario, ARouteFileIsAFolderBesideTheScenario) {
  const auto scenario =
      parse_scenario(replaced(kExample, "  landmark: goal\n", "  landmark: goal\n  route_file: taught\n"), "/data/x");
  EXPECT_EQ(scenario.mission.route_file, "taught");
  EXPECT_EQ(scenario.mission.route_folder, std::filesystem::path("/data/x/taught"));
  EXPECT_TRUE(scenario.mission.route.empty());
  const auto with_truth =
      parse_scenario(replaced(route_example(), "  route:\n", "  route_file: taught\n  route:\n"), ".");
  EXPECT_EQ(with_truth.mission.route.size(), 2u);
  expect_config_error(replaced(kExample, "  landmark: goal\n", "  landmark: goal\n  route_file: ''\n"),
                      "mission.route_file", "route folder");
}

TEST(Scenario, PosterImagesComeFromFilesBesideTheScenario) {
  const auto directory = std::filesystem::temp_directory_path() / "vsnav_scenario_test";
  std::filesystem::create_directories(directory);
  cv::imwrite((directory / "poster.png").string(), cv::Mat(40, 30, CV_8UC1, cv::Scalar(77)));
  const auto scenario = parse_scenario(replaced(kExample, "procedural:7", "poster.png"), directory);
  EXPECT_EQ(scenario.world.posters[0].texture.cols, 30);
  EXPECT_EQ(scenario.world.posters[0].texture.at<std::uint8_t>(5, 5), 77);
  expect_config_error(replaced(kExample, "procedural:7", "missing.png"), "world.posters[0].image", "cannot read");
  expect_config_error(replaced(kExample, "procedural:7", "procedural:x"), "world.posters[0].image", "SEED");
}

TEST(Scenario, LoadingAMissingFileIsAnInputError) {
  EXPECT_THROW(vsnav::sim::load_scenario("/nonexistent/scenario.yaml"), vsnav::InputError);
}

TEST(Scenario, InvalidYamlIsAConfigError) {
  EXPECT_THROW(parse_scenario("world: [unclosed", "."), vsnav::ConfigError);
}

TEST(Scenario, KeepsTheNavigatorSectionAsOpaqueText) {
  EXPECT_EQ(parse_scenario(kExample, ".").navigator_yaml, "");
  const auto scenario = parse_scenario(kExample + "navigator:\n  avoidance: {d0: 0.7}\n  motion: odometry\n", ".");
  EXPECT_THAT(scenario.navigator_yaml, HasSubstr("d0: 0.7"));
  EXPECT_THAT(scenario.navigator_yaml, HasSubstr("motion: odometry"));
  try {
    parse_scenario(kExample + "navigator: 3\n", ".");
    FAIL() << "a navigator section that is not a map must be refused";
  } catch (const vsnav::ConfigError& error) {
    EXPECT_EQ(error.key_path(), "navigator");
  }
}

}  // namespace

namespace {

TEST(ScenarioToYaml, ReadsBackIntoTheSameScenario) {
  auto original = parse_scenario(kExample, ".");
  original.sensors.camera.exposure_jitter = 0.05;
  const auto copy = parse_scenario(vsnav::sim::scenario_to_yaml(original), ".");
  EXPECT_EQ(copy.name, original.name);
  ASSERT_EQ(copy.world.walls.size(), original.world.walls.size());
  for (std::size_t i = 0; i < copy.world.walls[0].size(); ++i) {
    EXPECT_NEAR((copy.world.walls[0][i] - original.world.walls[0][i]).norm(), 0.0, 1e-12);
  }
  EXPECT_EQ(copy.world.posters[0].image, "procedural:7");
  EXPECT_EQ(cv::norm(vsnav::sim::poster_texture(copy.world.posters[0]),
                     vsnav::sim::poster_texture(original.world.posters[0]), cv::NORM_INF),
            0.0);
  EXPECT_NEAR(copy.world.posters[0].facing, original.world.posters[0].facing, 1e-12);
  const auto& box = std::get<vsnav::sim::BoxObstacle>(copy.world.obstacles[0]);
  EXPECT_NEAR((box.center - std::get<vsnav::sim::BoxObstacle>(original.world.obstacles[0]).center).norm(), 0.0, 1e-12);
  EXPECT_NEAR(copy.robot.start.theta, original.robot.start.theta, 1e-12);
  EXPECT_NEAR(copy.robot.limits.max_turn_rate, original.robot.limits.max_turn_rate, 1e-12);
  EXPECT_NEAR(copy.sensors.laser.fov, original.sensors.laser.fov, 1e-12);
  EXPECT_EQ(copy.sensors.laser.beams, original.sensors.laser.beams);
  EXPECT_NEAR(copy.sensors.odometry.track_width_error, original.sensors.odometry.track_width_error, 1e-15);
  EXPECT_NEAR(copy.sensors.camera.exposure_jitter, 0.05, 1e-15);
  ASSERT_TRUE(copy.sensors.stereo.has_value());
  EXPECT_NEAR(copy.mission.goal.x, original.mission.goal.x, 1e-12);
  EXPECT_EQ(copy.mission.timeout_s, original.mission.timeout_s);
  EXPECT_EQ(copy.navigator_yaml, "");
}

TEST(ScenarioToYaml, KeepsARoute) {
  const auto original = parse_scenario(route_example(), ".");
  const auto copy = parse_scenario(vsnav::sim::scenario_to_yaml(original), ".");
  ASSERT_EQ(copy.mission.route.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(copy.mission.route[i].landmark, original.mission.route[i].landmark);
    EXPECT_EQ(copy.mission.route[i].goal.x, original.mission.route[i].goal.x);
    EXPECT_EQ(copy.mission.route[i].goal.y, original.mission.route[i].goal.y);
    EXPECT_EQ(copy.mission.route[i].goal.theta, original.mission.route[i].goal.theta);
  }
  EXPECT_EQ(copy.mission.goal.x, original.mission.goal.x);
}

TEST(ScenarioToYaml, KeepsThePeople) {
  const auto original = parse_scenario(people_example(), ".");
  const auto copy = parse_scenario(vsnav::sim::scenario_to_yaml(original), ".");
  ASSERT_EQ(copy.world.people.size(), original.world.people.size());
  for (std::size_t i = 0; i < copy.world.people.size(); ++i) {
    const vsnav::sim::Walker& a = copy.world.people[i];
    const vsnav::sim::Walker& b = original.world.people[i];
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.speed, b.speed);
    EXPECT_EQ(a.start_s, b.start_s);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.pause_s, b.pause_s);
    EXPECT_EQ(a.repeat, b.repeat);
    EXPECT_EQ(a.attentive, b.attentive);
  }
}

TEST(ScenarioToYaml, KeepsATeachPathAndARouteFile) {
  const auto original = parse_scenario(
      replaced(route_example(), "  route:\n",
               "  route_file: ../taught\n  teach_path: [[3.0, 1.5], [7.8, 0.0, 12.5]]\n  route:\n"),
      ".");
  const auto copy = parse_scenario(vsnav::sim::scenario_to_yaml(original), ".");
  EXPECT_EQ(copy.mission.route_file, "../taught");
  ASSERT_EQ(copy.mission.teach_path.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(copy.mission.teach_path[i].position, original.mission.teach_path[i].position);
    EXPECT_EQ(copy.mission.teach_path[i].heading, original.mission.teach_path[i].heading);
  }
  EXPECT_EQ(copy.mission.route.size(), 2u);
}

TEST(ScenarioToYaml, KeepsTheNavigatorSection) {
  const auto original = parse_scenario(kExample + "navigator: {avoidance: {d0: 0.7}}\n", ".");
  const auto copy = parse_scenario(vsnav::sim::scenario_to_yaml(original), ".");
  EXPECT_EQ(copy.navigator_yaml, original.navigator_yaml);
}

}  // namespace

namespace {

TEST(FileDegrees, GivesTheDegreesAPersonWouldWrite) {
  // Every value typed with up to one decimal, e.g. 240 (a laser's field of view) or -12.5, comes back as typed.
  for (int tenths = -3600; tenths <= 3600; ++tenths) {
    const double degrees = tenths / 10.0;
    EXPECT_EQ(vsnav::sim::file_degrees(deg_to_rad(degrees)), degrees) << degrees;
  }
}

TEST(FileAngle, IsReadBackExactlyIsIdempotentAndStaysWithinAFewUlps) {
  vsnav::testutil::Rng rng(42);
  int moved = 0;
  const int cases = vsnav::testutil::property_cases(20000);
  for (int i = 0; i < cases; ++i) {
    const double radians = vsnav::testutil::uniform(rng, -2.0 * vsnav::geometry::pi, 2.0 * vsnav::geometry::pi);
    const double held = vsnav::sim::file_angle(radians);
    ASSERT_EQ(deg_to_rad(vsnav::sim::file_degrees(held)), held) << "angle " << radians;
    ASSERT_EQ(vsnav::sim::file_angle(held), held) << "angle " << radians;
    ASSERT_LE(std::abs(held - radians), 4.0 * std::numeric_limits<double>::epsilon() * std::abs(radians));
    moved += held != radians ? 1 : 0;
  }
  // About one radian value in ten is deg_to_rad of no double: those are the ones file_angle moves.
  EXPECT_GT(moved, cases / 50);
  EXPECT_LT(moved, cases / 4);
}

TEST(SensorDefaults, AreTheAnglesTheirDegreesReadAs) {
  EXPECT_EQ(vsnav::sim::LaserConfig{}.fov, deg_to_rad(240.0));
  EXPECT_EQ(vsnav::sim::CameraConfig{}.hfov, deg_to_rad(60.0));
  EXPECT_EQ(vsnav::sim::MotionLimits{}.max_turn_rate, deg_to_rad(60.0));
}

}  // namespace
