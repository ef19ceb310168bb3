// `vsnav teach` run as a user would: the route folder, its map and the repeat scenario written, the repeat run by
// `vsnav run`, exit codes and messages on bad input.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_vsnav.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_vsnav;

const std::string kShortRoute = std::string(VSNAV_TEST_DATA_DIR) + "/short_route.yaml";

class TeachCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_teach_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }

  std::filesystem::path directory_;
};

TEST_F(TeachCommand, WritesTheRouteFolderItsMapAndARepeatScenarioThatVsnavRunRepeats) {
  const auto taught = run_vsnav("teach '" + kShortRoute + "' --quiet --out '" + path("route") + "'");
  ASSERT_EQ(taught.exit_code, 0) << taught.output;
  // The drive stops to look at the side poster, then arcs to the goal: the goal poster nears the image's edge on the
  // arc (a key view where it showed best, which replaces the side poster's 0.2 m before it), and the drive's end is
  // the goal's key view.
  EXPECT_THAT(taught.output, HasSubstr("2 key views"));
  EXPECT_THAT(taught.output, HasSubstr("key view 1: goal (leaving)"));
  EXPECT_THAT(taught.output, HasSubstr("key view 2: goal (end)"));
  for (const char* file : {"route.yaml", "key_00.png", "key_01.png", "map.png", "map.svg", "repeat.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(directory_ / "route" / file)) << file;
  }
  const auto repeated = run_vsnav("run '" + path("route/repeat.yaml") + "' --quiet --out '" + path("repeat") + "'");
  ASSERT_EQ(repeated.exit_code, 0) << repeated.output;
  std::ifstream in(directory_ / "repeat" / "metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(in);
  EXPECT_EQ(metrics["success"], true);
  EXPECT_EQ(metrics["legs"], 2);
  EXPECT_EQ(metrics["legs_completed"], 2);
}

TEST_F(TeachCommand, AScenarioWithoutATeachPathExits2NamingTheKey) {
  std::ifstream in(kShortRoute);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.erase(text.find("  teach_path:"), text.find('\n', text.find("  teach_path:")) - text.find("  teach_path:") + 1);
  std::ofstream(path("no_teach.yaml")) << text;
  const auto outcome = run_vsnav("teach '" + path("no_teach.yaml") + "' --quiet --out '" + path("route") + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("mission.teach_path"));
  EXPECT_FALSE(std::filesystem::exists(directory_ / "route" / "route.yaml"));
}

TEST_F(TeachCommand, ABadTeachParameterExits2NamingItsKey) {
  const auto outcome =
      run_vsnav("teach '" + kShortRoute + "' --quiet --set teach.area_growth=1 --out '" + path("route") + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("teach.area_growth"));
}

TEST_F(TeachCommand, ARouteFileThatIsNoRouteFolderExits2NamingIt) {
  std::ifstream in(kShortRoute);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("  route:\n"), 9, "  route_file: nowhere\n  route:\n");
  std::ofstream(path("bad_route.yaml")) << text;
  const auto outcome = run_vsnav("run '" + path("bad_route.yaml") + "' --quiet --out '" + path("run") + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("nowhere"));
  EXPECT_THAT(outcome.output, HasSubstr("route.yaml"));
}

TEST_F(TeachCommand, HelpSaysWhatIsTaughtAndWritten) {
  const auto outcome = run_vsnav("teach --help");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("mission.teach_path"));
  EXPECT_THAT(outcome.output, HasSubstr("repeat.yaml"));
  EXPECT_THAT(outcome.output, HasSubstr("teach.area_growth"));
}

}  // namespace
