// `vsnav run --bag` and `vsnav replay` as a user runs them (tests/data/short_mission.yaml: 1.4 m in a small room).
// With ROS built: the bag is read back with `rosbag info` and replayed; without: both say that ROS is needed.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "support/run_vsnav.hpp"
#include "vsnav/sim/scenario.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kShortMission = std::string("'") + VSNAV_TEST_DATA_DIR + "/short_mission.yaml'";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vsnav_bag_cli_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// `rosbag info` through the system Python (a pyenv python3 may come first on PATH), with ROS_HOME in `dir`.
std::string rosbag_info(const fs::path& bag, const fs::path& dir) {
  const std::string command = "ROS_HOME='" + dir.string() + "' " VSNAV_PROGRAM_SYSTEM_PYTHON " " VSNAV_PROGRAM_ROSBAG
                              " info '" +
                              bag.string() + "' 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string output;
  std::array<char, 4096> buffer{};
  while (pipe && std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) {
    output += buffer.data();
  }
  return output;
}

// The message count `rosbag info` gives for a topic ("/scan   180 msgs    : sensor_msgs/LaserScan"); -1 if absent.
int message_count(const std::string& info, const std::string& topic) {
  const std::regex line(std::regex_replace(topic, std::regex("/"), "\\/") + R"(\s+(\d+) msgs?\s+:\s+(\S+))");
  std::smatch match;
  return std::regex_search(info, match, line) ? std::stoi(match[1]) : -1;
}

nlohmann::json read_json(const fs::path& path) {
  std::ifstream file(path);
  return nlohmann::json::parse(file);
}

std::string read_text(const fs::path& path) {
  std::ifstream file(path);
  return std::string((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
}

// `vsnav replay BAG --scenario SCENARIO` into `dir`/replay: it must command what the run commanded (to float
// rounding and what that changes in the laser pipeline, and in ω what the final approach makes of it: it steers at
// 30 rad/s per metre of the estimate's offset to the side: up to 3.3e-3 rad/s for 1.1e-4 m, as the approach takes
// over past the post of scenarios/narrow_corridor.yaml) and reach the goal. Its metrics.json.
nlohmann::json replay_to_the_same_commands(const fs::path& bag, const std::string& scenario, const fs::path& dir) {
  const fs::path replay_dir = dir / "replay";
  const auto replay = vsnav::testutil::run_vsnav("replay '" + bag.string() + "' --scenario " + scenario + " --out '" +
                                                 replay_dir.string() + "'");
  EXPECT_EQ(replay.exit_code, 0) << replay.output;
  const nlohmann::json replayed = read_json(replay_dir / "metrics.json");
  EXPECT_EQ(replayed.at("recorded_commands"), replayed.at("ticks"));
  EXPECT_LT(replayed.at("max_linear_difference_mps").get<double>(), 1e-3) << replay.output;
  EXPECT_LT(replayed.at("max_angular_difference_radps").get<double>(), 4e-3) << replay.output;
  EXPECT_EQ(replayed.at("final_state"), "reached");
  return replayed;
}

TEST(RunBagCli, RecordsTheMissionForRosbagAndReplaysItToTheSameCommandsAndMetrics) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS (VSNAV_ROS=OFF or ROS not installed)";
  }
  const fs::path dir = fresh_dir("round_trip");
  const fs::path bag = dir / "mission.bag";
  const auto run = vsnav::testutil::run_vsnav("run " + kShortMission + " --quiet --out '" + (dir / "run").string() +
                                              "' --bag '" + bag.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, ::testing::HasSubstr("mission.bag"));
  ASSERT_TRUE(fs::is_regular_file(bag));

  const std::string info = rosbag_info(bag, dir);
  const int images = message_count(info, "/camera/image_raw");
  EXPECT_GT(images, 10) << info;
  for (const std::string topic : {"/camera/camera_info", "/odom", "/tf", "/cmd_vel", "/vsnav/status",
                                  "/vsnav/markers", "/ground_truth/odom"}) {
    EXPECT_EQ(message_count(info, topic), images) << topic << "\n" << info;  // one per tick
  }
  // The laser's 10 Hz against the camera's 15 Hz: two scans for three images.
  EXPECT_NEAR(message_count(info, "/scan"), images * 2 / 3, 2) << info;
  EXPECT_EQ(message_count(info, "/tf_static"), 1) << info;
  EXPECT_EQ(message_count(info, "/vsnav/reference_image"), 1) << info;
  EXPECT_EQ(message_count(info, "/ground_truth/goal"), 1) << info;
  EXPECT_THAT(info, ::testing::HasSubstr("compression:  lz4")) << "lz4 is --bag-compression's default";
  EXPECT_THAT(info, ::testing::HasSubstr("sensor_msgs/LaserScan"));
  EXPECT_THAT(info, ::testing::HasSubstr("visualization_msgs/MarkerArray"));

  const fs::path replay_dir = dir / "replay";
  const auto replay = vsnav::testutil::run_vsnav("replay '" + bag.string() + "' --scenario " + kShortMission +
                                                 " --out '" + replay_dir.string() + "'");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  // What vsnav run writes, and the replay's commands beside the recorded ones.
  for (const char* file : {"metrics.json", "trajectory.csv", "map.png", "map.svg", "timeseries.png", "report.html",
                           "commands.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(replay_dir / file)) << file;
  }
  const nlohmann::json replayed = read_json(replay_dir / "metrics.json");
  EXPECT_EQ(replayed.at("ticks"), images);
  EXPECT_EQ(replayed.at("recorded_commands"), images);
  // The navigator is deterministic and the bag holds what it read (scan ranges as float): the replay commands
  // what the run commanded, to float rounding and what it changes in the laser pipeline.
  EXPECT_LT(replayed.at("max_linear_difference_mps").get<double>(), 1e-3) << replay.output;
  EXPECT_LT(replayed.at("max_angular_difference_radps").get<double>(), 4e-3) << replay.output;
  EXPECT_EQ(replayed.at("final_state"), "reached");
  // So its metrics are the run's: the navigator's from its own ticks, the rest from the bag's ground truth in the
  // scenario's world.
  const nlohmann::json recorded = read_json(dir / "run" / "metrics.json");
  EXPECT_EQ(replayed.at("success"), recorded.at("success"));
  EXPECT_EQ(replayed.at("collided"), recorded.at("collided"));
  for (const char* key : {"final_position_error_m", "final_heading_error_deg", "path_length_m", "min_clearance_m",
                          "target_lost_s", "duration_s"}) {
    EXPECT_NEAR(replayed.at(key).get<double>(), recorded.at(key).get<double>(), 1e-6) << key;
  }
  EXPECT_EQ(replayed.at("stops_for_recognition"), recorded.at("stops_for_recognition"));
  EXPECT_EQ(replayed.at("reacquisitions"), recorded.at("reacquisitions"));
  ASSERT_EQ(replayed.at("behaviors").size(), recorded.at("behaviors").size());
  for (std::size_t i = 0; i < recorded.at("behaviors").size(); ++i) {
    EXPECT_EQ(replayed.at("behaviors")[i].at("name"), recorded.at("behaviors")[i].at("name")) << i;
  }
  EXPECT_THAT(read_text(replay_dir / "report.html"), ::testing::HasSubstr("navigator reached"));

  // Without the scenario: the bag's ground truth and goal still give the path and the final errors, but neither
  // the clearance nor a verdict (no walls, no tolerance), and no map.
  const fs::path bare_dir = dir / "replay_without_scenario";
  ASSERT_EQ(vsnav::testutil::run_vsnav("replay '" + bag.string() + "' --out '" + bare_dir.string() + "'").exit_code, 0);
  const nlohmann::json bare = read_json(bare_dir / "metrics.json");
  EXPECT_NEAR(bare.at("final_position_error_m").get<double>(), recorded.at("final_position_error_m").get<double>(),
              1e-6);
  EXPECT_TRUE(bare.at("min_clearance_m").is_null());
  EXPECT_TRUE(bare.at("success").is_null());
  EXPECT_FALSE(fs::exists(bare_dir / "map.png"));
  if (!HasFailure()) {
    fs::remove_all(dir);  // the bag is ~80 MB; a failed run keeps it to look at
  }
}

// Issue #21: the node runs the same navigator, its obstacle memory and narrow-passage following included. Past the
// post of scenarios/narrow_corridor.yaml the replay of the mission's bag commands what the mission did, tick by tick.
TEST(RunBagCli, ReplaysTheNarrowCorridorPastThePostToTheSameCommands) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS";
  }
  const fs::path dir = fresh_dir("narrow_corridor");
  const fs::path bag = dir / "mission.bag";
  const std::string scenario = std::string("'") + VSNAV_SCENARIOS_DIR + "/narrow_corridor.yaml'";
  const auto run = vsnav::testutil::run_vsnav("run " + scenario + " --seed 1 --quiet --out '" +
                                              (dir / "run").string() + "' --bag '" + bag.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json recorded = read_json(dir / "run" / "metrics.json");
  const auto& behaviors = recorded.at("behaviors");
  ASSERT_TRUE(std::any_of(behaviors.begin(), behaviors.end(), [](const auto& b) { return b.at("name") == "avoid"; }));

  const nlohmann::json replayed = replay_to_the_same_commands(bag, scenario, dir);
  ASSERT_EQ(replayed.at("behaviors").size(), behaviors.size());
  for (std::size_t i = 0; i < behaviors.size(); ++i) {
    EXPECT_EQ(replayed.at("behaviors")[i].at("name"), behaviors[i].at("name")) << i;
  }
  if (!HasFailure()) {
    fs::remove_all(dir);  // the bag is ~190 MB
  }
}

// Issue #22: a route's bag carries its key views (/vsnav/route and one image each), and the replay repeats the route
// leg by leg to the commands the run sent.
TEST(RunBagCli, ARouteIsRecordedWithItsKeyViewsAndReplayedLegByLegToTheSameCommands) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS";
  }
  const fs::path dir = fresh_dir("route");
  const fs::path bag = dir / "route.bag";
  const std::string scenario = std::string("'") + VSNAV_TEST_DATA_DIR + "/short_route.yaml'";
  const auto run = vsnav::testutil::run_vsnav("run " + scenario + " --quiet --out '" + (dir / "run").string() +
                                              "' --bag '" + bag.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string info = rosbag_info(bag, dir);
  EXPECT_EQ(message_count(info, "/vsnav/route"), 1) << info;
  EXPECT_EQ(message_count(info, "/vsnav/route/key_images"), 2) << info;

  replay_to_the_same_commands(bag, scenario, dir);
  if (!HasFailure()) {
    fs::remove_all(dir);
  }
}

// Issue #22 item 3: a route taught from a bag of a drive (here the simulator's, of scenarios/route_turn_back.yaml: to
// the east wall's poster, then back to the west wall's), the landmarks given as their pictures; the taught folder is
// repeated by vsnav run in the same room.
TEST(TeachBagCli, TeachesARouteFromADrivesBagAndThePostersPicturesAndVsnavRunRepeatsIt) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS";
  }
  const fs::path dir = fresh_dir("teach_bag");
  const fs::path bag = dir / "drive.bag";
  const std::string scenario_file = std::string(VSNAV_SCENARIOS_DIR) + "/route_turn_back.yaml";
  ASSERT_EQ(vsnav::testutil::run_vsnav("run '" + scenario_file + "' --quiet --out '" + (dir / "run").string() +
                                       "' --bag '" + bag.string() + "'")
                .exit_code,
            0);
  fs::create_directories(dir / "landmarks");
  for (const auto& [name, image] : {std::pair<const char*, const char*>{"east", "procedural:21"}, {"west", "procedural:22"}}) {
    cv::imwrite((dir / "landmarks" / (std::string(name) + ".png")).string(),
                vsnav::sim::load_poster_texture(image, 0.558, 0.735, ".", name));
  }
  std::ofstream(dir / "landmarks" / "sizes.yaml") << "east: [0.558, 0.735]\n";  // west's from --landmark-size
  const fs::path route = dir / "route";
  const auto taught = vsnav::testutil::run_vsnav("teach --bag '" + bag.string() + "' --landmarks '" +
                                                 (dir / "landmarks").string() + "' --landmark-size 0.558,0.735 --out '" +
                                                 route.string() + "'");
  ASSERT_EQ(taught.exit_code, 0) << taught.output;
  EXPECT_THAT(taught.output, ::testing::HasSubstr("landmarks east west"));
  EXPECT_THAT(taught.output, ::testing::HasSubstr("key view 1: east"));
  EXPECT_THAT(taught.output, ::testing::HasSubstr("west (end)"));
  ASSERT_TRUE(fs::is_regular_file(route / "route.yaml"));
  EXPECT_GT(fs::file_size(route / "map.png"), 10000u);  // the drive and the key views by odometry
  EXPECT_GT(fs::file_size(route / "map.svg"), 10000u);
  // Every key view with its size: east's from sizes.yaml, west's from --landmark-size.
  const std::string route_text = read_text(route / "route.yaml");
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = route_text.find(what); at != std::string::npos; at = route_text.find(what, at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count("landmark_size: [0.558, 0.735]"), count("image: key_")) << route_text;

  // The drive ended docked at the west poster's key view: the repeat's true goal.
  std::string scenario = read_text(scenario_file);
  const std::size_t begin = scenario.find("  route:\n");
  const std::size_t end = scenario.find("navigator:");
  ASSERT_NE(begin, std::string::npos);
  scenario.replace(begin, end - begin,
                   "  landmark: west\n  goal: {x: 2.0, y: -0.6, heading_deg: 180}\n  route_file: route\n");
  std::ofstream(dir / "repeat.yaml") << scenario;
  const auto repeated = vsnav::testutil::run_vsnav("run '" + (dir / "repeat.yaml").string() + "' --quiet --out '" +
                                                   (dir / "repeat").string() + "'");
  EXPECT_EQ(repeated.exit_code, 0) << repeated.output;
  if (!HasFailure()) {
    fs::remove_all(dir);  // the bag is ~220 MB
  }
}

TEST(TeachBagCli, ASizeForALandmarkWithoutAPictureExits2NamingIt) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS";
  }
  const fs::path dir = fresh_dir("teach_bag_sizes");
  fs::create_directories(dir / "landmarks");
  cv::imwrite((dir / "landmarks" / "east.png").string(),
              vsnav::sim::load_poster_texture("procedural:21", 0.558, 0.735, ".", "east"));
  std::ofstream(dir / "landmarks" / "sizes.yaml") << "east: [0.558, 0.735]\nnorth: [0.5, 0.7]\n";
  std::ofstream(dir / "drive.bag") << "not a bag";
  const auto outcome = vsnav::testutil::run_vsnav("teach --bag '" + (dir / "drive.bag").string() + "' --landmarks '" +
                                                  (dir / "landmarks").string() + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, ::testing::HasSubstr("north"));
  EXPECT_THAT(outcome.output, ::testing::HasSubstr("sizes.yaml"));
  fs::remove_all(dir);
}

TEST(TeachBagCli, NeedsTheLandmarksFolderAndRefusesABagWithAScenario) {
  const auto no_landmarks = vsnav::testutil::run_vsnav("teach --bag drive.bag");
  EXPECT_EQ(no_landmarks.exit_code, 2);
  EXPECT_THAT(no_landmarks.output, ::testing::HasSubstr("--landmarks"));
  const auto both = vsnav::testutil::run_vsnav("teach x.yaml --bag drive.bag --landmarks .");
  EXPECT_EQ(both.exit_code, 2);
  const auto neither = vsnav::testutil::run_vsnav("teach");
  EXPECT_EQ(neither.exit_code, 2);
  EXPECT_THAT(neither.output, ::testing::HasSubstr("--bag FILE --landmarks DIR"));
}

TEST(ReplayCli, WithoutGroundTruthJudgesOnlyWhatTheNavigatorDid) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS";
  }
  const fs::path dir = fresh_dir("no_ground_truth");
  const fs::path bag = dir / "mission.bag";
  ASSERT_EQ(vsnav::testutil::run_vsnav("run " + kShortMission + " --quiet --set mission.timeout_s=1 --out '" +
                                       (dir / "run").string() + "' --bag '" + bag.string() + "' --bag-compression bz2")
                .exit_code,
            1);
  EXPECT_THAT(rosbag_info(bag, dir), ::testing::HasSubstr("compression:  bz2"));
  // A real robot's bag has no ground truth: here, a topic the bag lacks stands for it.
  const fs::path replay_dir = dir / "replay";
  const auto replay = vsnav::testutil::run_vsnav("replay '" + bag.string() + "' --ground-truth-topic /mocap/none --out '" +
                                                 replay_dir.string() + "'");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_THAT(replay.output, ::testing::HasSubstr("no ground truth on /mocap/none"));
  const nlohmann::json metrics = read_json(replay_dir / "metrics.json");
  EXPECT_EQ(metrics.at("ground_truth"), false);
  EXPECT_EQ(metrics.at("final_state"), "running");  // the bag ends after 1 s, the navigator still on its way
  EXPECT_GT(metrics.at("ticks").get<int>(), 10);
  EXPECT_GT(metrics.at("behaviors").size(), 0U);
  for (const char* key : {"success", "collided", "min_clearance_m", "final_position_error_m", "path_length_m"}) {
    EXPECT_TRUE(metrics.at(key).is_null()) << key;
  }
  EXPECT_THAT(read_text(replay_dir / "report.html"), ::testing::HasSubstr("no ground truth"));
  EXPECT_TRUE(fs::is_regular_file(replay_dir / "timeseries.png"));
  EXPECT_FALSE(fs::exists(replay_dir / "map.png")) << "a map needs --scenario";
  if (!HasFailure()) {
    fs::remove_all(dir);
  }
}

TEST(RunBagCli, RefusesAnUnknownCompressionNamingTheChoices) {
  const fs::path dir = fresh_dir("compression");
  const auto run = vsnav::testutil::run_vsnav("run " + kShortMission + " --quiet --out '" + (dir / "run").string() +
                                              "' --bag '" + (dir / "m.bag").string() + "' --bag-compression zip");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, ::testing::HasSubstr("--bag-compression"));
  EXPECT_THAT(run.output, ::testing::HasSubstr("lz4,bz2,none"));
  EXPECT_FALSE(fs::exists(dir / "m.bag"));
  fs::remove_all(dir);
}

TEST(ReplayCli, ExplainsABagThatIsNotThere) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS";
  }
  const auto replay = vsnav::testutil::run_vsnav("replay /nonexistent/mission.bag --out /tmp/vsnav_replay_missing");
  EXPECT_EQ(replay.exit_code, 2) << replay.output;
  EXPECT_THAT(replay.output, ::testing::HasSubstr("no bag file '/nonexistent/mission.bag'"));
}

TEST(ReplayCli, NeedsCornersWithAReferenceImage) {
  if (!VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built without ROS";
  }
  const fs::path dir = fresh_dir("corners");
  const fs::path bag = dir / "mission.bag";
  ASSERT_EQ(vsnav::testutil::run_vsnav("run " + kShortMission + " --quiet --set mission.timeout_s=1 --out '" +
                                       (dir / "run").string() + "' --bag '" + bag.string() + "'")
                .exit_code,
            1);
  const auto replay = vsnav::testutil::run_vsnav("replay '" + bag.string() + "' --reference '" +
                                                 (dir / "run" / "map.png").string() + "' --out '" +
                                                 (dir / "replay").string() + "'");
  EXPECT_EQ(replay.exit_code, 2) << replay.output;
  EXPECT_THAT(replay.output, ::testing::HasSubstr("--reference needs --corners"));
  if (!HasFailure()) {
    fs::remove_all(dir);
  }
}

TEST(RunBagCli, WithoutRosSaysHowToGetItAndExits2) {
  if (VSNAV_ROS_BUILT) {
    GTEST_SKIP() << "vsnav was built with ROS: --bag works (RecordsTheMissionForRosbagAndReplaysItToTheSameCommandsAndMetrics)";
  }
  const fs::path dir = fresh_dir("no_ros");
  const auto run = vsnav::testutil::run_vsnav("run " + kShortMission + " --quiet --out '" + (dir / "run").string() +
                                              "' --bag '" + (dir / "mission.bag").string() + "'");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, ::testing::HasSubstr("scripts/install-deps.sh --ros"));
  const auto replay = vsnav::testutil::run_vsnav("replay '" + (dir / "mission.bag").string() + "'");
  EXPECT_EQ(replay.exit_code, 2) << replay.output;
}

}  // namespace
