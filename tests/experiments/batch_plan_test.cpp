#include "vsnav/experiments/batch_plan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;

class BatchPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_batch_plan_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(directory_ / "scenarios");
    std::ofstream(directory_ / "scenarios" / "a.yaml") << "name: a\n";
    std::ofstream(directory_ / "scenarios" / "b.yaml") << "name: b\n";
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::filesystem::path write_suite(const std::string& text) const {
    const auto path = directory_ / "suite.yaml";
    std::ofstream(path) << text;
    return path;
  }
  std::string config_error_path(const std::string& text) const {
    try {
      load_suite(write_suite(text));
    } catch (const ConfigError& e) {
      return e.key_path();
    }
    return "(no error)";
  }

  std::filesystem::path directory_;
};

TEST_F(BatchPlan, ReadsScenarioFilesWithTheirSeedsRelativeToTheSuite) {
  const Suite suite = load_suite(write_suite(R"(scenarios:
  - file: scenarios/a.yaml
    seeds: [3, 5]
  - file: scenarios/b.yaml
    seeds: {first: 10, count: 3}
  - random: {count: 2}
methods: [full, straight-line]
)"));
  ASSERT_EQ(suite.entries.size(), 3u);
  EXPECT_EQ(suite.entries[0].file, directory_ / "scenarios/a.yaml");
  EXPECT_EQ(suite.entries[0].seeds, (std::vector<std::uint64_t>{3, 5}));
  EXPECT_EQ(suite.entries[1].seeds, (std::vector<std::uint64_t>{10, 11, 12}));
  EXPECT_TRUE(suite.entries[2].file.empty());
  EXPECT_EQ(suite.entries[2].seeds, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(suite.methods, (std::vector<std::string>{"full", "straight-line"}));
}

TEST_F(BatchPlan, ASuiteErrorNamesTheKeyPath) {
  EXPECT_EQ(config_error_path("scenarios:\n  - file: scenarios/a.yaml\n    colour: red\n"), "scenarios[0].colour");
  EXPECT_EQ(config_error_path("scenarios:\n  - file: scenarios/a.yaml\n  - file: scenarios/nope.yaml\n"),
            "scenarios[1].file");
  EXPECT_EQ(config_error_path("scenarios:\n  - file: scenarios/a.yaml\n    seeds: [1, -2]\n"),
            "scenarios[0].seeds[1]");
  EXPECT_EQ(config_error_path("scenarios:\n  - random: {first: 0}\n"), "scenarios[0].random.count");
  EXPECT_EQ(config_error_path("scenarios: []\n"), "scenarios");
  EXPECT_EQ(config_error_path("scenario: []\n"), "scenario");
  EXPECT_THROW(load_suite(directory_ / "missing.yaml"), InputError);
}

TEST_F(BatchPlan, NumbersEveryScenarioSeedAndMethodInAFixedOrder) {
  Suite suite;
  suite.entries.push_back({directory_ / "scenarios/a.yaml", {3, 5}});
  suite.entries.push_back({{}, {7}});
  const std::vector<std::string> methods{"full", "no-avoidance"};
  const auto runs = plan_batch(suite, methods);
  ASSERT_EQ(runs.size(), 6u);
  const std::vector<std::string> ids{"0000_a_s3_full",        "0001_a_s3_no-avoidance",        "0002_a_s5_full",
                                     "0003_a_s5_no-avoidance", "0004_random7_s7_full", "0005_random7_s7_no-avoidance"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].index, i);
    EXPECT_EQ(runs[i].mission, i / 2);
    EXPECT_EQ(runs[i].id(), ids[i]);
  }
  EXPECT_EQ(runs[4].scenario_label(), "random:7");
  EXPECT_EQ(runs[4].random_scenario, std::optional<std::uint64_t>(7));
}

TEST_F(BatchPlan, ARandomEntryTakesALayoutThatNamesItsRuns) {
  const Suite suite = load_suite(write_suite(R"(scenarios:
  - random: {first: 4, count: 1}
    layout: doorway
  - random: {first: 4, count: 1}
)"));
  ASSERT_EQ(suite.entries.size(), 2u);
  EXPECT_EQ(suite.entries[0].layout, "doorway");
  EXPECT_EQ(suite.entries[1].layout, "room");
  const std::vector<std::string> methods{"full"};
  const auto runs = plan_batch(suite, methods);
  EXPECT_EQ(runs[0].scenario_label(), "doorway:4");
  EXPECT_EQ(runs[0].id(), "0000_doorway4_s4_full");
  EXPECT_EQ(runs[1].scenario_label(), "random:4");
  EXPECT_EQ(config_error_path("scenarios:\n  - random: {count: 1}\n    layout: hallway\n"), "scenarios[0].layout");
  EXPECT_EQ(config_error_path("scenarios:\n  - file: scenarios/a.yaml\n    layout: office\n"), "scenarios[0].layout");
  EXPECT_EQ(random_suite(3, "office").entries[0].layout, "office");
  EXPECT_THROW(random_suite(3, "hallway"), InputError);
}

TEST_F(BatchPlan, DefaultMethodsCompareTheRouteMethodsOnRandomRoutesThePeopleOnesAmongPeopleAndTheBaselinesElsewhere) {
  const std::vector<std::string> route_methods{"full", "stop-at-each-key", "no-loss-handling"};
  EXPECT_EQ(default_methods(random_suite(3, "route")), route_methods);
  const std::vector<std::string> people_methods{"full", "static-obstacles"};
  EXPECT_EQ(default_methods(random_suite(3, "people")), people_methods);
  const std::vector<std::string> baselines{"full", "no-avoidance", "no-loss-handling", "straight-line",
                                           "potential-field"};
  EXPECT_EQ(default_methods(random_suite(3)), baselines);
  Suite named = random_suite(3, "route");
  named.methods = {"straight-line"};
  EXPECT_EQ(default_methods(named), named.methods);
}

TEST_F(BatchPlan, NeedsDistinctMethodsAndAtLeastOne) {
  const Suite suite = random_suite(2);
  EXPECT_THROW(plan_batch(suite, {}), InputError);
  const std::vector<std::string> twice{"full", "full"};
  EXPECT_THROW(plan_batch(suite, twice), InputError);
  EXPECT_THROW(random_suite(0), InputError);
}

TEST_F(BatchPlan, ParsesAShardAndRejectsAnythingElse) {
  const Shard shard = parse_shard("2/4");
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 4);
  for (const char* bad : {"0/4", "5/4", "2-4", "a/b", "2/4x", "", "1/0"}) {
    try {
      parse_shard(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("I/N")) << bad;
    }
  }
}

TEST_F(BatchPlan, ShardsSplitTheRunsWithoutOverlapKeepingAMissionsMethodsTogether) {
  const std::vector<std::string> methods{"full", "no-avoidance", "straight-line"};
  const auto runs = plan_batch(random_suite(11), methods);
  std::set<std::size_t> all;
  for (int index = 1; index <= 4; ++index) {
    const auto shard = select_shard(runs, {index, 4});
    EXPECT_GE(shard.size(), 2u * methods.size());  // 11 missions over 4 shards: 2 or 3 each
    EXPECT_LE(shard.size(), 3u * methods.size());
    std::set<std::size_t> missions;
    for (const BatchRun& run : shard) {
      EXPECT_TRUE(all.insert(run.index).second) << "run " << run.index << " in two shards";
      missions.insert(run.mission);
    }
    EXPECT_EQ(shard.size(), missions.size() * methods.size());
  }
  EXPECT_EQ(all.size(), runs.size());
}

}  // namespace
}  // namespace vsnav::experiments
