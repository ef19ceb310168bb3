#include "vsnav/experiments/setting_overrides.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;

const std::string kText = R"(name: demo
world:
  obstacles:
    - box: {center: [3.6, 0.1], size: [0.5, 0.8]}
mission:
  goal: {x: 5.2, y: 0.3}
  timeout_s: 180
)";

YAML::Node apply(const std::vector<std::string>& settings) {
  return YAML::Load(apply_setting_overrides(kText, settings));
}

std::string error_key(const std::vector<std::string>& settings) {
  try {
    apply(settings);
  } catch (const ConfigError& e) {
    return e.key_path();
  }
  return "(no error)";
}

TEST(SettingOverrides, ReplaceANumberInAMap) {
  const YAML::Node root = apply({"mission.timeout_s=20"});
  EXPECT_EQ(root["mission"]["timeout_s"].as<double>(), 20.0);
  EXPECT_EQ(root["mission"]["goal"]["x"].as<double>(), 5.2);  // the rest is untouched
}

TEST(SettingOverrides, ReachIntoListsAndTakeYamlValues) {
  const YAML::Node root = apply({"world.obstacles[0].box.center=[3.0, -0.2]"});
  EXPECT_EQ(root["world"]["obstacles"][0]["box"]["center"][1].as<double>(), -0.2);
  EXPECT_EQ(root["world"]["obstacles"][0]["box"]["size"][0].as<double>(), 0.5);
}

TEST(SettingOverrides, AddAMissingKeyAndApplyInOrder) {
  const YAML::Node root = apply({"robot.max_speed=0.3", "robot.max_speed=0.35", "name=other"});
  EXPECT_EQ(root["robot"]["max_speed"].as<double>(), 0.35);
  EXPECT_EQ(root["name"].as<std::string>(), "other");
}

TEST(SettingOverrides, NameTheKeyPathOfABadPath) {
  EXPECT_EQ(error_key({"world.obstacles[3].box.center=[0, 0]"}), "world.obstacles[3].box.center");
  EXPECT_EQ(error_key({"mission.timeout_s.value=3"}), "mission.timeout_s.value");
  EXPECT_EQ(error_key({"world.obstacles.box=1"}), "world.obstacles.box");
  EXPECT_EQ(error_key({"world.obstacles[x]=1"}), "world.obstacles[x]");
  EXPECT_EQ(error_key({"mission..timeout_s=1"}), "mission..timeout_s");
}

TEST(SettingOverrides, ASettingWithoutAnEqualsSignSaysWhatIsExpected) {
  try {
    apply({"mission.timeout_s"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("KEY=VALUE"));
  }
  EXPECT_THROW(apply({"=3"}), InputError);
  EXPECT_THROW(apply({"mission.timeout_s="}), InputError);
}

TEST(SettingOverrides, NoSettingsLeaveTheTextAsItIs) {
  EXPECT_EQ(apply_setting_overrides(kText, {}), kText);
}

}  // namespace
}  // namespace vsnav::experiments
