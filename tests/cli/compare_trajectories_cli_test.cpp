// scripts/compare-trajectories.sh, which a behaviour-preserving change is checked with: one build against itself
// is identical, and a build that drives differently is caught, trajectory by trajectory.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_vsnav.hpp"
#include "support/short_mission_suite.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_shell;

class CompareTrajectories : public vsnav::testutil::BatchFolderTest {
 protected:
  // The script on the short mission and one random scenario, OLD against NEW.
  vsnav::testutil::CliOutcome compare(const std::string& old_vsnav, const std::string& new_vsnav) const {
    return run_shell("'" VSNAV_SOURCE_DIR "/scripts/compare-trajectories.sh' '" + old_vsnav + "' '" + new_vsnav +
                     "' --random 1 --scenarios '" VSNAV_TEST_DATA_DIR "/short_mission.yaml' --out " + path("out"));
  }
};

TEST_F(CompareTrajectories, FindsABuildIdenticalToItself) {
  const auto outcome = compare(VSNAV_EXECUTABLE, VSNAV_EXECUTABLE);
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("identical: all 2 trajectories"));
}

TEST_F(CompareTrajectories, NamesEveryTrajectoryOfABuildThatDrivesDifferently) {
  // A "build" whose missions all stop after 5 s.
  const std::filesystem::path shorter = directory_ / "vsnav-shorter";
  std::ofstream(shorter) << "#!/bin/sh\nexec '" VSNAV_EXECUTABLE "' \"$@\" --set mission.timeout_s=5\n";
  std::filesystem::permissions(shorter, std::filesystem::perms::owner_all);
  const auto outcome = compare(VSNAV_EXECUTABLE, shorter.string());
  EXPECT_EQ(outcome.exit_code, 1) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("differs: scenarios/short_mission/trajectory.csv"));
  EXPECT_THAT(outcome.output, HasSubstr("differs: batch/runs/0000_random0_s0_full/trajectory.csv"));
  EXPECT_THAT(outcome.output, HasSubstr("2 of 2 trajectories differ"));
}

TEST_F(CompareTrajectories, RefusesABinaryThatIsNotThere) {
  const auto outcome = compare(VSNAV_EXECUTABLE, (directory_ / "no-such-vsnav").string());
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("no-such-vsnav' is not an executable vsnav"));
}

}  // namespace
