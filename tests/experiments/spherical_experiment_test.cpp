// Scenario tests: the spherical IBVS reproductions of THESIS Appendix C and §3.6, and the switching scheme's target.
#include "vsnav/experiments/spherical_experiment.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/se3.hpp"

namespace vsnav::experiments {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("vsnav_spherical_experiment_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

nlohmann::json read_summary(const std::filesystem::path& dir) {
  std::ifstream file(dir / "summary.json");
  return nlohmann::json::parse(file);
}

// Every case names the thesis's observation, what was measured and a `reproduced` flag, and has its plot.
std::map<std::string, nlohmann::json> check_cases(const std::filesystem::path& dir, const nlohmann::json& summary) {
  std::map<std::string, nlohmann::json> by_name;
  for (const nlohmann::json& c : summary["cases"]) {
    SCOPED_TRACE(c["name"].get<std::string>());
    EXPECT_FALSE(c["thesis_observation"].get<std::string>().empty());
    EXPECT_FALSE(c["criterion"].get<std::string>().empty());
    EXPECT_TRUE(c["reproduced"].is_boolean());
    EXPECT_TRUE(c["measured"].is_object());
    EXPECT_TRUE(std::filesystem::exists(dir / c["plot"].get<std::string>()));
    by_name[c["name"].get<std::string>()] = c;
  }
  return by_name;
}

TEST(SphericalExperiment, AppendixCReproducesTheThesisObservationsFromMeasurements) {
  const auto dir = fresh_directory("appendix_c");
  const ExperimentOutcome outcome = run_spherical_appendix_c_experiment(dir);
  EXPECT_TRUE(std::filesystem::exists(dir / "spherical_appendix_c.csv"));
  const nlohmann::json summary = read_summary(dir);
  auto cases = check_cases(dir, summary);
  ASSERT_EQ(cases.size(), 8u);
  // Pure z translation: the azimuths stay put and only υ_z is used.
  EXPECT_LT(cases["pure-z-translation"]["measured"]["max_longitude_drift_rad"].get<double>(), 1e-6);
  EXPECT_TRUE(cases["pure-z-translation"]["reproduced"].get<bool>());
  // Pure z rotation: no retreat on the sphere, a retreat of the perspective camera.
  EXPECT_LT(cases["pure-z-rotation"]["measured"]["max_camera_displacement_m"].get<double>(), 1e-3);
  EXPECT_GT(cases["pure-z-rotation-perspective"]["measured"]["max_camera_displacement_m"].get<double>(), 0.1);
  // Pure x rotation: the camera translates although it only needs to turn.
  EXPECT_GT(cases["pure-x-rotation"]["measured"]["max_camera_displacement_m"].get<double>(), 0.01);
  EXPECT_EQ(outcome.targets_met, summary["all_reproduced"].get<bool>());
}

TEST(SphericalExperiment, LawsCompareFramesPointLayoutsAndTheRobotLaws) {
  const auto dir = fresh_directory("laws");
  run_spherical_laws_experiment(dir);
  const nlohmann::json summary = read_summary(dir);
  auto cases = check_cases(dir, summary);
  // Symmetric points (real or virtual) keep the camera's motion in the floor's plane; shifted ones do not.
  EXPECT_LT(cases["symmetric-points"]["measured"]["out_of_plane_over_planar"].get<double>(), 1e-6);
  EXPECT_LT(cases["arbitrary-points-made-symmetric"]["measured"]["out_of_plane_over_planar"].get<double>(), 1e-6);
  EXPECT_GT(cases["shifted-points"]["measured"]["out_of_plane_over_planar"].get<double>(), 0.01);
  EXPECT_EQ(cases["arbitrary-points-planar-matrix"]["measured"]["out_of_plane_over_planar"].get<double>(), 0.0);
  // One law with constant υ cannot end at the desired pose from the offset start; the switching scheme does.
  EXPECT_TRUE(cases["robot-sibvs"]["reproduced"].get<bool>());
  EXPECT_TRUE(cases["robot-switching"]["reproduced"].get<bool>());
  EXPECT_LE(cases["robot-switching"]["measured"]["final_position_error_m"].get<double>(), 0.02);
}

TEST(SphericalExperiment, SwitchingRecordsTheFinalErrorOfEveryStart) {
  const auto dir = fresh_directory("switching");
  const ExperimentOutcome outcome = run_spherical_switching_experiment(dir, 6, 3);
  const nlohmann::json summary = read_summary(dir);
  ASSERT_EQ(summary["records"].size(), 4u + 6u);
  for (const nlohmann::json& record : summary["records"]) {
    SCOPED_TRACE(record["start"].get<std::string>());
    EXPECT_LE(record["final_position_error_m"].get<double>(), 0.02);
    EXPECT_LE(record["final_heading_error_deg"].get<double>(), 1.0);
    EXPECT_EQ(record["stop_reason"], "goal reached");
  }
  EXPECT_TRUE(summary["targets_met"].get<bool>());
  EXPECT_TRUE(outcome.targets_met);
  for (const char* file : {"spherical_switching.csv", "spherical_switching_trajectories.png",
                           "switching_thesis-x-and-z-translation.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
}

TEST(SphericalExperiment, SwitchingStartsAreTheThesisOnesThenSeededRandomOnes) {
  const std::vector<SwitchingStart> a = switching_starts(5, 11);
  const std::vector<SwitchingStart> b = switching_starts(5, 11);
  ASSERT_EQ(a.size(), 9u);
  EXPECT_EQ(a.front().label, "thesis-z-translation");
  EXPECT_EQ(a[4].label, "random-000");
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].goal_T_robot.x, b[i].goal_T_robot.x);
    EXPECT_LE(std::abs(a[i].goal_T_robot.theta), 0.5 * geometry::pi);
  }
  EXPECT_THAT([] { switching_starts(-1, 1); }, ThrowsMessage<InputError>(HasSubstr("random_starts must be >= 0")));
}

TEST(SphericalSimulation, UnknownRobotMethodListsTheKnownOnes) {
  EXPECT_THAT([] { simulate_spherical_robot("ibvs", {-2.0, 0.0, 0.0}); },
              ThrowsMessage<ConfigError>(HasSubstr("allowed: sibvs, sibvs-scaled-error, sibvs-scaled-velocity, switching")));
}

TEST(SphericalSimulation, EveryFreeCameraModelConvergesFromANearbyStart) {
  // A small planar displacement (a turn about the vertical, a step in the floor's plane): every model, the
  // perspective one and eq. 3.37's planar one included, ends at the desired pose.
  CameraServoCase servo_case;
  servo_case.world_points = {{-1.0, 0.0, -1.0}, {-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0}};
  servo_case.world_T_desired = thesis_camera_pose({0.0, 2.5, 0.0}, 0.5 * geometry::pi, 0.0, geometry::pi);
  servo_case.world_T_start = geometry::make_isometry(
      geometry::rotation_z(0.2) * servo_case.world_T_desired.linear(), {0.3, 3.0, 0.0});
  for (const auto model : {CameraServoModel::sphere_conventional, CameraServoModel::sphere_modified,
                           CameraServoModel::sphere_modified_planar, CameraServoModel::perspective}) {
    SCOPED_TRACE(camera_servo_model_name(model));
    servo_case.model = model;
    const CameraServoRun run = simulate_camera_servo(servo_case, {0.5, 0.1, 120.0, 1e-9, 100.0});
    EXPECT_LT(run.final_position_error_m, 1e-4);
    EXPECT_LT(run.final_rotation_error_deg, 1e-3);
  }
}

}  // namespace
}  // namespace vsnav::experiments
