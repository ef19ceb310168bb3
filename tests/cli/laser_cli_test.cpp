// `vsnav laser` run as a user would: scan files in, JSON and PNG files out, clear errors on bad input.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "laser/scan_scenes.hpp"
#include "support/run_vsnav.hpp"
#include "vsnav/laser/scan_file.hpp"

namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using vsnav::testutil::run_vsnav;
namespace fs = std::filesystem;

class LaserCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vsnav_laser_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A CSV of the given scenes, one scan each.
  fs::path write_csv(const std::vector<vsnav::testutil::Scene>& scenes) {
    std::vector<vsnav::laser::LaserScan> scans;
    for (const auto& scene : scenes) {
      scans.push_back(vsnav::testutil::cast_scan(scene));
      scans.back().stamp = 0.1 * static_cast<double>(scans.size());
    }
    const fs::path path = dir_ / "scans.csv";
    std::ofstream out(path);
    vsnav::laser::write_scan_csv(out, scans);
    return path;
  }

  static nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
  }

  fs::path dir_;
};

vsnav::testutil::Scene box_scene() { return vsnav::testutil::Scene().box({2.0, 0.3}, 0.6, 0.4, 0.4); }

TEST_F(LaserCli, WritesJsonAndAPngPerScan) {
  vsnav::testutil::Scene two;
  two.box({2.0, 1.0}, 0.5, 0.5, 0.0).circle({2.0, -1.0}, 0.3);
  const auto scans = write_csv({box_scene(), two});
  const auto outcome = run_vsnav("laser '" + scans.string() + "' --out '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, AllOf(HasSubstr("scan 0"), HasSubstr("1 obstacle(s)"), HasSubstr("2 obstacle(s)")));
  for (const char* name : {"scan_0000.json", "scan_0000.png", "scan_0001.json", "scan_0001.png"}) {
    EXPECT_TRUE(fs::exists(dir_ / "out" / name)) << name;
  }
  EXPECT_GT(fs::file_size(dir_ / "out" / "scan_0000.png"), 10000U);  // a drawing, not an empty page
  const auto second = read_json(dir_ / "out" / "scan_0001.json");
  ASSERT_EQ(second["obstacles"].size(), 2U);
  const auto& obstacle = second["obstacles"][0];
  for (const char* key : {"points", "chain", "convex_chain", "spline_control_points"}) {
    ASSERT_TRUE(obstacle.contains(key)) << key;
    EXPECT_GE(obstacle[key].size(), 2U) << key;
    EXPECT_EQ(obstacle[key][0].size(), 2U) << key;  // [x, y]
  }
  EXPECT_EQ(obstacle["spline_control_points"].size(), obstacle["convex_chain"].size());
  EXPECT_DOUBLE_EQ(second["stamp"].get<double>(), 0.2);
}

TEST_F(LaserCli, JsonFlagPrintsOneDocumentOnStdout) {
  const auto scans = write_csv({box_scene()});
  const auto outcome =
      run_vsnav("laser '" + scans.string() + "' --json --no-plot --out '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto document = nlohmann::json::parse(outcome.output);
  ASSERT_EQ(document["scans"].size(), 1U);
  EXPECT_EQ(document["scans"][0]["obstacles"].size(), 1U);
  EXPECT_EQ(document["scans"][0]["beams"], 682);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "scan_0000.png"));
}

TEST_F(LaserCli, ReadsYamlScans) {
  const fs::path path = dir_ / "scan.yaml";
  std::ofstream(path) << "angle_min: -1.0\nangle_increment: 0.01\nrange_min: 0.02\nrange_max: 5.0\nranges: [" << [] {
    std::string ranges;
    for (int i = 0; i < 201; ++i) {
      ranges += (i ? ", " : "") + std::string(i >= 80 && i <= 120 ? "2.0" : ".inf");
    }
    return ranges;
  }() << "]\n";
  const auto outcome = run_vsnav("laser '" + path.string() + "' --no-plot --out '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("1 obstacle(s)"));
}

TEST_F(LaserCli, SetOverridesAPipelineParameter) {
  vsnav::testutil::Scene near;
  near.box({2.0, 0.325}, 0.4, 0.5, 0.0).box({2.0, -0.325}, 0.4, 0.5, 0.0);  // 0.15 m apart: merged by default
  const auto scans = write_csv({near});
  const std::string base = "laser '" + scans.string() + "' --no-plot --out '" + (dir_ / "out").string() + "'";
  EXPECT_THAT(run_vsnav(base).output, HasSubstr("1 obstacle(s)"));
  // Apart once neither SEF (0.2 m) nor the large-gap merge (0.2 m) bridges 0.15 m.
  EXPECT_THAT(run_vsnav(base + " --set segmentation.break_distance=0.1 --set merge.large_gap_distance=0.1").output,
              HasSubstr("2 obstacle(s)"));
}

TEST_F(LaserCli, LaserPoseMovesTheResultToTheRobotFrame) {
  const auto scans = write_csv({box_scene()});
  const auto outcome = run_vsnav("laser '" + scans.string() + "' --json --no-plot --laser-pose 0.3,0,0 --out '" +
                                 (dir_ / "out").string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto document = nlohmann::json::parse(outcome.output);
  EXPECT_DOUBLE_EQ(document["scans"][0]["robot_T_laser"]["x"].get<double>(), 0.3);
  const auto first = document["scans"][0]["obstacles"][0]["points"][0];
  const auto plain = nlohmann::json::parse(
      run_vsnav("laser '" + scans.string() + "' --json --no-plot --out '" + (dir_ / "out").string() + "'").output);
  EXPECT_NEAR(first[0].get<double>(), plain["scans"][0]["obstacles"][0]["points"][0][0].get<double>() + 0.3, 1e-12);
}

TEST_F(LaserCli, AScanWithNoValidReturnHasNoObstacle) {
  const fs::path path = dir_ / "empty.csv";
  std::ofstream(path) << "0, -1, 0.1, 0.02, 5, nan, inf, 7, 0\n";
  const auto outcome = run_vsnav("laser '" + path.string() + "' --out '" + (dir_ / "out").string() + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("0 valid, 0 kept, 0 obstacle(s)"));
  EXPECT_TRUE(fs::exists(dir_ / "out" / "scan_0000.png"));
}

TEST_F(LaserCli, AMalformedFileIsABadInputNamingTheLine) {
  const fs::path path = dir_ / "bad.csv";
  std::ofstream(path) << "# comment\n0, -1, 0.1, 0.02, 5, 1, 1, 1\n0.1, -1, 0.1, 0.02, 5, 1, oops, 1\n";
  const auto outcome = run_vsnav("laser '" + path.string() + "' --out '" + (dir_ / "out").string() + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, AllOf(HasSubstr("bad.csv:3"), HasSubstr("'oops' is not a number")));
  EXPECT_THAT(outcome.output, Not(HasSubstr("internal error")));
}

TEST_F(LaserCli, BadArgumentsAreUsageErrors) {
  const auto scans = write_csv({box_scene()});
  const auto missing = run_vsnav("laser '" + (dir_ / "missing.csv").string() + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("missing.csv"));
  const auto unknown = run_vsnav("laser '" + scans.string() + "' --set merge.gap=1 --out '" + (dir_ / "o").string() + "'");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_THAT(unknown.output, AllOf(HasSubstr("laser.merge.gap"), HasSubstr("unknown parameter")));
  const auto out_of_range =
      run_vsnav("laser '" + scans.string() + "' --set filter.isolated_point_threshold=-1 --out '" + (dir_ / "o").string() + "'");
  EXPECT_EQ(out_of_range.exit_code, 2);
  EXPECT_THAT(out_of_range.output, HasSubstr("must be > 0 m (got -1)"));
  const auto unwritable = run_vsnav("laser '" + scans.string() + "' --out /dev/null/out");
  EXPECT_EQ(unwritable.exit_code, 2);
  EXPECT_THAT(unwritable.output, HasSubstr("cannot create the output directory /dev/null/out"));
  const auto envelopes = run_vsnav("laser '" + scans.string() + "' --envelopes 0.7,0.45 --out '" + (dir_ / "o").string() + "'");
  EXPECT_EQ(envelopes.exit_code, 2);
  EXPECT_THAT(envelopes.output, HasSubstr("laser.envelopes.outer"));
  const auto no_file = run_vsnav("laser");
  EXPECT_EQ(no_file.exit_code, 2);
  EXPECT_THAT(no_file.output, HasSubstr("SCAN_FILE"));
}

TEST_F(LaserCli, HelpExplainsTheFormatsAndOutputs) {
  const auto outcome = run_vsnav("laser --help");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, AllOf(HasSubstr("sensor_msgs/LaserScan"), HasSubstr("--out"), HasSubstr("--json"),
                                    HasSubstr("spline_control_points"), HasSubstr("--laser-pose")));
}

}  // namespace
