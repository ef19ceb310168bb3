#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "output_files.hpp"
#include "spherical_cases.hpp"
#include "vsnav/experiments/spherical_experiment.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::experiments {

ExperimentOutcome run_spherical_laws_experiment(const std::filesystem::path& out_dir) {
  detail::ensure_directory(out_dir);
  spherical::Outputs out{out_dir, {}};
  std::ofstream csv = detail::open_for_writing(out.add("spherical_laws_camera.csv"));
  csv << "case,t,x,y,z,vx,vy,vz,wx,wy,wz,error_norm\n";
  std::vector<spherical::CaseReport> cases;
  // §3.6.3.1's start (2, 2.5, 0) with the optical axis along −x: 2 m to the side, turned 90° about the vertical.
  const Eigen::Isometry3d start = geometry::make_isometry(
      geometry::rotation_z(-0.5 * geometry::pi) * spherical::appendix_c_desired().linear(), {2.0, 2.5, 0.0});
  const auto planar_case = [&](std::vector<Eigen::Vector3d> points, CameraServoModel model, bool symmetric) {
    return CameraServoCase{std::move(points), spherical::appendix_c_desired(), start, model, symmetric};
  };
  // In the modified frame the planar motions are (υ_x, υ_y, ω_z); the others leave the floor's plane.
  const auto out_of_plane = [](const CameraServoRun& run) {
    return spherical::peak_of(run, {2, 3, 4}) / spherical::peak_of(run, {0, 1, 5});
  };

  const CameraServoRun conventional_run =
      simulate_camera_servo(planar_case(spherical::appendix_c_points(), CameraServoModel::sphere_conventional, false));
  cases.push_back(spherical::camera_case(
      out, csv, "coordinate-selection-conventional",
      "Fig. 3.19: in the conventional frame the camera shakes strongly at the beginning and the feature "
      "trajectories are not straight",
      planar_case(spherical::appendix_c_points(), CameraServoModel::sphere_conventional, false),
      [](const CameraServoRun& run, spherical::CaseReport& c) {
        c.measured = {{"peak_linear_speed_m_s", spherical::peak_linear_speed(run)},
                      {"peak_angular_speed_rad_s", spherical::peak_angular_speed(run)},
                      {"velocity_reversals", spherical::velocity_reversals(run)},
                      {"feature_path_straightness", spherical::path_straightness(run)}};
        c.criterion = "the velocities reverse (a shake) and the feature paths are >= 5 % longer than straight";
        c.reproduced = spherical::velocity_reversals(run) > 0 && spherical::path_straightness(run) > 1.05;
      }));
  cases.push_back(spherical::camera_case(
      out, csv, "coordinate-selection-modified",
      "Fig. 3.20: in the modified frame the velocities are smoother and lower, the camera turns about z and "
      "translates in x-y only, the feature trajectories are approximately straight",
      planar_case(spherical::appendix_c_points(), CameraServoModel::sphere_modified, false),
      [&](const CameraServoRun& run, spherical::CaseReport& c) {
        c.measured = {{"peak_linear_speed_m_s", spherical::peak_linear_speed(run)},
                      {"peak_angular_speed_rad_s", spherical::peak_angular_speed(run)},
                      {"velocity_reversals", spherical::velocity_reversals(run)},
                      {"feature_path_straightness", spherical::path_straightness(run)},
                      {"out_of_plane_over_planar", out_of_plane(run)},
                      {"conventional_peak_linear_speed_m_s", spherical::peak_linear_speed(conventional_run)},
                      {"conventional_peak_angular_speed_rad_s", spherical::peak_angular_speed(conventional_run)},
                      {"conventional_velocity_reversals", spherical::velocity_reversals(conventional_run)},
                      {"conventional_feature_path_straightness", spherical::path_straightness(conventional_run)}};
        c.criterion =
            "fewer velocity reversals, a lower peak linear speed and straighter feature paths than in the "
            "conventional frame, no out-of-plane motion (< 1e-6), converged (the peak angular speed is "
            "measured, not judged)";
        c.reproduced = spherical::velocity_reversals(run) < spherical::velocity_reversals(conventional_run) &&
                       spherical::peak_linear_speed(run) < spherical::peak_linear_speed(conventional_run) &&
                       spherical::path_straightness(run) < spherical::path_straightness(conventional_run) &&
                       out_of_plane(run) < spherical::kAbsentShare && spherical::converged(run);
      }));
  const std::vector<Eigen::Vector3d> shifted{{-1.0, 0.0, 1.0}, {-1.0, 0.0, 3.0}, {1.0, 0.0, 3.0}, {1.0, 0.0, 1.0}};
  // Fig. 3.22's "arbitrary" points; three of their signs were lost in the thesis's text, these are one reading.
  const std::vector<Eigen::Vector3d> arbitrary{{2.0, 0.0, -1.0}, {1.0, 0.0, 3.0}, {-2.0, 0.0, 2.0}, {-1.0, 0.0, -1.0}};
  const auto judge_coupled = [&](const CameraServoRun& run, spherical::CaseReport& c) {
    c.measured = {{"out_of_plane_over_planar", out_of_plane(run)}};
    c.criterion = "out-of-plane velocities (vz, wx, wy) peak > 1 % of the planar ones";
    c.reproduced = out_of_plane(run) > spherical::kCouplingShare;
  };
  const auto judge_planar = [&](const CameraServoRun& run, spherical::CaseReport& c) {
    c.measured = {{"out_of_plane_over_planar", out_of_plane(run)}};
    c.criterion = "no out-of-plane motion (< 1e-6 of the planar), converged";
    c.reproduced = out_of_plane(run) < spherical::kAbsentShare && spherical::converged(run);
  };
  cases.push_back(spherical::camera_case(
      out, csv, "symmetric-points",
      "§3.6.3.2: with the points symmetric about the axes the motion stays in the plane "
      "(the Fig. 3.20 reference)",
      planar_case(spherical::appendix_c_points(), CameraServoModel::sphere_modified, false), judge_planar));
  cases.push_back(
      spherical::camera_case(out, csv, "shifted-points",
                             "Fig. 3.21: points moved along z: unwanted translation along z and rotation about x and y",
                             planar_case(shifted, CameraServoModel::sphere_modified, false), judge_coupled));
  cases.push_back(spherical::camera_case(
      out, csv, "arbitrary-points", "Fig. 3.22: arbitrary non-symmetric points: unexpected camera motion",
      planar_case(arbitrary, CameraServoModel::sphere_modified, false), judge_coupled));
  cases.push_back(
      spherical::camera_case(out, csv, "arbitrary-points-planar-matrix",
                             "Fig. 3.23 / eq. 3.37: constraining v to (vx, vy, wz) keeps the motion in the plane",
                             planar_case(arbitrary, CameraServoModel::sphere_modified_planar, false), judge_planar));
  cases.push_back(
      spherical::camera_case(out, csv, "arbitrary-points-made-symmetric",
                             "§3.6.3.2: non-symmetric points made symmetric through the homography behave as "
                             "symmetric ones",
                             planar_case(arbitrary, CameraServoModel::sphere_modified, true), judge_planar));

  // §3.6.4: the robot, the three laws and the switching scheme, on symmetric virtual features, from (2, 8, 0).
  const SphericalRobotScenario scenario;
  const geometry::Pose2 robot_start{-5.5, 2.0, 0.0};
  std::ofstream robot_csv = detail::open_for_writing(out.add("spherical_laws_robot.csv"));
  robot_csv << "method,t,x,y,theta,v,omega,step,error_norm\n";
  const std::array<std::pair<const char*, const char*>, 4> laws{{
      {"sibvs",
       "Fig. 3.25: with a constant linear velocity the final configuration differs from the desired one "
       "(nonholonomy)"},
      {"sibvs-scaled-error",
       "Fig. 3.26 / §3.6.5: scaling the error per feature gives flexibility, but one law "
       "still does not end at the desired pose from an offset start"},
      {"sibvs-scaled-velocity",
       "Fig. 3.27 / §3.6.5: scaling the velocities likewise does not end at the desired "
       "pose from an offset start"},
      {"switching",
       "Fig. 3.29: the switching scheme handles the nonholonomic constraint and ends at the desired "
       "pose"},
  }};
  for (const auto& [method, observation] : laws) {
    const SphericalRobotRun run = simulate_spherical_robot(method, robot_start, scenario);
    spherical::CaseReport c{std::string("robot-") + method,         observation, {}, "", false,
                            std::string("robot_") + method + ".png"};
    c.measured = {{"final_position_error_m", run.final_position_error_m},
                  {"final_heading_error_deg", run.final_heading_error_deg},
                  {"stop_reason", run.stop_reason},
                  {"duration_s", run.duration_s}};
    const bool at_goal = run.final_position_error_m <= 0.02 && run.final_heading_error_deg <= 1.0;
    if (std::string(method) == "switching") {
      c.criterion = "ends within 2 cm and 1 deg of the desired pose";
      c.reproduced = at_goal && run.stop_reason == "goal reached";
    } else {
      c.criterion = "ends farther than 2 cm or 1 deg from the desired pose";
      c.reproduced = !at_goal;
    }
    spherical::plot_robot_run(out.add(c.plot),
                              c.name + " from (-5.5, 2, 0): " + (c.reproduced ? "reproduced" : "NOT reproduced"), run,
                              scenario);
    for (const SphericalRobotSample& s : run.samples) {
      robot_csv << method << ",";
      detail::write_row(robot_csv, {s.t, s.pose.x, s.pose.y, s.pose.theta, s.command.linear, s.command.angular,
                                    static_cast<double>(s.step), s.error.norm()});
    }
    out.outcome.report_lines.push_back(spherical::verdict_line(c) + ": final error " +
                                       spherical::format(run.final_position_error_m) + " m, " +
                                       spherical::format(run.final_heading_error_deg) + " deg");
    cases.push_back(c);
  }
  spherical::finish(
      out, "spherical-laws", cases,
      {{"robot_start_goal_frame", {robot_start.x, robot_start.y, robot_start.theta}},
       {"linear_velocity_m_s", scenario.law_params.linear_velocity},
       {"gain", scenario.law_params.gain},
       {"lambda_theta_phi", {scenario.law_params.spherical.lambda_theta, scenario.law_params.spherical.lambda_phi}},
       {"lambda_v_w", {scenario.law_params.spherical.lambda_linear, scenario.law_params.spherical.lambda_angular}}});
  return out.outcome;
}

}  // namespace vsnav::experiments
