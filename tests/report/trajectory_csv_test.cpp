#include "vsnav/report/trajectory_csv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "mission_trace.hpp"
#include "vsnav/error.hpp"

namespace vsnav::report {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

class TrajectoryCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = std::filesystem::temp_directory_path() /
            ("vsnav_trajectory_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
             ".csv");
  }
  void TearDown() override { std::filesystem::remove(file_); }

  std::string contents() const {
    std::ifstream in(file_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  int lines() const {
    const std::string text = contents();
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  }

  std::filesystem::path file_;
};

TEST_F(TrajectoryCsv, HasAHeaderAndOneRowPerTick) {
  const auto ticks = testtrace::mission_ticks();
  {
    TrajectoryCsvWriter writer(file_);
    for (const MissionTick& tick : ticks) {
      writer.write(tick);
    }
  }
  EXPECT_THAT(contents(), StartsWith(std::string(trajectory_csv_header()) + "\n"));
  EXPECT_EQ(lines(), 1 + static_cast<int>(ticks.size()));
}

TEST_F(TrajectoryCsv, EveryRowIsOnDiskAsSoonAsItIsWritten) {
  const auto ticks = testtrace::mission_ticks();
  TrajectoryCsvWriter writer(file_);
  writer.write(ticks[0]);
  writer.write(ticks[1]);
  writer.write(ticks[2]);
  EXPECT_EQ(lines(), 4);  // the writer is still open: an interrupted run keeps these
}

TEST_F(TrajectoryCsv, ReadsBackTheTicksItWrote) {
  const auto ticks = testtrace::mission_ticks();
  {
    TrajectoryCsvWriter writer(file_);
    for (const MissionTick& tick : ticks) {
      writer.write(tick);
    }
  }
  const auto back = read_trajectory_csv(file_);
  ASSERT_EQ(back.size(), ticks.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    SCOPED_TRACE("tick " + std::to_string(i));
    // 9 significant digits
    EXPECT_NEAR(back[i].t, ticks[i].t, 1e-8);
    EXPECT_NEAR(back[i].world_T_robot.x, ticks[i].world_T_robot.x, 1e-8);
    EXPECT_NEAR(back[i].world_T_robot_estimated.y, ticks[i].world_T_robot_estimated.y, 1e-8);
    EXPECT_NEAR(back[i].omega, ticks[i].omega, 1e-8);
    EXPECT_EQ(back[i].behavior, ticks[i].behavior);
    EXPECT_EQ(back[i].target, ticks[i].target);
    EXPECT_EQ(std::isnan(back[i].visual_error_px), std::isnan(ticks[i].visual_error_px));
    EXPECT_NEAR(back[i].clearance, ticks[i].clearance, 1e-8);
  }
}

TEST_F(TrajectoryCsv, TheSameTicksGiveTheSameBytes) {
  const auto ticks = testtrace::mission_ticks();
  const auto write_all = [&] {
    TrajectoryCsvWriter writer(file_);
    for (const MissionTick& tick : ticks) {
      writer.write(tick);
    }
  };
  write_all();
  const std::string first = contents();
  write_all();
  EXPECT_EQ(contents(), first);
  EXPECT_THAT(first, HasSubstr(",avoidance,1,150,estimated,"));
  EXPECT_THAT(first, HasSubstr(",recognition,0,nan,unseen,"));
}

TEST_F(TrajectoryCsv, AFolderThatIsNotThereIsAnInputErrorNamingThePath) {
  const auto missing = std::filesystem::temp_directory_path() / "vsnav_no_such_folder" / "trajectory.csv";
  try {
    TrajectoryCsvWriter writer(missing);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(missing.string()));
  }
}

TEST_F(TrajectoryCsv, ReadingAnotherFileNamesTheLine) {
  std::ofstream(file_) << trajectory_csv_header() << "\n0,1,2\n";
  try {
    read_trajectory_csv(file_);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(":2:"));
    EXPECT_THAT(e.what(), HasSubstr("14 columns"));
  }
}

}  // namespace
}  // namespace vsnav::report
