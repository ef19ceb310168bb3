// `vsnav run --bag` and `vsnav replay` as a user runs them (tests/data/short_mission.yaml: 1.4 m in a small room).
// With ROS built: the bag is read back with `rosbag info` and replayed; without: both say that ROS is needed.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/run_vsnav.hpp"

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
  const std::string command = "ROS_HOME='" + dir.string() + "' /usr/bin/python3 /usr/bin/rosbag info '" +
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

TEST(RunBagCli, RecordsTheMissionForRosbagAndReplaysItToTheSameCommands) {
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
  EXPECT_THAT(info, ::testing::HasSubstr("sensor_msgs/LaserScan"));
  EXPECT_THAT(info, ::testing::HasSubstr("visualization_msgs/MarkerArray"));

  const fs::path replay_dir = dir / "replay";
  const auto replay = vsnav::testutil::run_vsnav("replay '" + bag.string() + "' --scenario " + kShortMission +
                                                 " --out '" + replay_dir.string() + "'");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  for (const char* file : {"trajectory.csv", "commands.csv", "timeseries.png", "replay.json"}) {
    EXPECT_TRUE(fs::is_regular_file(replay_dir / file)) << file;
  }
  std::ifstream json_file(replay_dir / "replay.json");
  const nlohmann::json summary = nlohmann::json::parse(json_file);
  EXPECT_EQ(summary.at("ticks"), images);
  EXPECT_EQ(summary.at("recorded_commands"), images);
  // The navigator is deterministic and the bag holds what it read (scan ranges as float): the replay commands
  // what the run commanded, to float rounding and what it changes in the laser pipeline.
  EXPECT_LT(summary.at("max_linear_difference_mps").get<double>(), 1e-3) << replay.output;
  EXPECT_LT(summary.at("max_angular_difference_radps").get<double>(), 1e-3) << replay.output;
  EXPECT_EQ(summary.at("final_state"), "reached");
  if (!HasFailure()) {
    fs::remove_all(dir);  // the bag is ~80 MB; a failed run keeps it to look at
  }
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
    GTEST_SKIP() << "vsnav was built with ROS: --bag works (RecordsTheMissionForRosbagAndReplaysItToTheSameCommands)";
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
