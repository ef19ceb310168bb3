// `vsnav batch --set KEY=VALUE`: the same change to every run (a suite's scenario files and random scenarios),
// checked before any run starts, recorded in summary.json and summary.md.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "support/run_vsnav.hpp"
#include "support/short_mission_suite.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::read_json;
using vsnav::testutil::run_vsnav;

class BatchSettings : public vsnav::testutil::BatchFolderTest {
 protected:
  void SetUp() override {
    BatchFolderTest::SetUp();
    vsnav::testutil::write_short_mission_suite(directory_, VSNAV_TEST_DATA_DIR, "[0]", "[full]");
  }

  std::string suite() const { return path("suite.yaml"); }
};

TEST_F(BatchSettings, ApplyToEveryRunAndAreRecordedInTheSummary) {
  // The suite's scenario has a 12 s timeout: 2 s shows the change reached the run, and the navigator's d₀ too.
  const auto outcome = run_vsnav("batch " + suite() + " --set mission.timeout_s=2 --set avoidance.d0=0.65 --quiet --out " +
                                 path("out"));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto summary = read_json(directory_ / "out" / "summary.json");
  EXPECT_EQ(summary["settings"], nlohmann::json::array({"mission.timeout_s=2", "avoidance.d0=0.65"}));
  ASSERT_EQ(summary["runs"].size(), 1u);
  const auto& metrics = summary["runs"][0]["metrics"];
  EXPECT_LE(metrics["duration_s"].get<double>(), 2.0 + 2.0 / 15.0);  // a camera tick or so past the timeout
  EXPECT_THAT(metrics["failure_reason"].get<std::string>(), HasSubstr("mission.timeout_s = 2 s"));
  std::ifstream md(directory_ / "out" / "summary.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("Every run with `--set mission.timeout_s=2` `--set avoidance.d0=0.65`."));
}

TEST_F(BatchSettings, ApplyToRandomScenariosToo) {
  const auto outcome =
      run_vsnav("batch --random 1 --method full --set mission.timeout_s=1.5 --quiet --out " + path("random"));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto summary = read_json(directory_ / "random" / "summary.json");
  ASSERT_EQ(summary["runs"].size(), 1u);
  EXPECT_LE(summary["runs"][0]["metrics"]["duration_s"].get<double>(), 1.5 + 2.0 / 15.0);
}

TEST_F(BatchSettings, ABadSettingIsExit2WithItsKeyPathBeforeAnyRun) {
  auto outcome = run_vsnav("batch " + suite() + " --set avoidance.d0=-1 --quiet --out " + path("bad"));
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("navigator.avoidance.d0"));
  EXPECT_THAT(outcome.output, HasSubstr("with the --set changes"));
  EXPECT_FALSE(std::filesystem::exists(directory_ / "bad" / "summary.json"));

  outcome = run_vsnav("batch --random 3 --set avoidance.no_such_key=1 --quiet --out " + path("bad_random"));
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("no_such_key"));
  EXPECT_THAT(outcome.output, HasSubstr("random scenario 0"));
  EXPECT_FALSE(std::filesystem::exists(directory_ / "bad_random" / "summary.json"));

  outcome = run_vsnav("batch " + suite() + " --set timeout --quiet --out " + path("bad_form"));
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("timeout"));
}

TEST_F(BatchSettings, ResumeRefusesOtherSettingsAndMergeTakesNone) {
  auto outcome = run_vsnav("batch " + suite() + " --set mission.timeout_s=1 --quiet --out " + path("out"));
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  outcome = run_vsnav("batch " + suite() + " --set mission.timeout_s=2 --resume --quiet --out " + path("out"));
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("other --set changes"));
  outcome = run_vsnav("batch --merge " + path("out") + " --set mission.timeout_s=1 --out " + path("merged"));
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
}

}  // namespace
