#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "output_files.hpp"
#include "spherical_cases.hpp"
#include "vsnav/control/spherical_switching.hpp"
#include "vsnav/experiments/spherical_experiment.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/report/plot.hpp"

namespace vsnav::experiments {

std::vector<SwitchingStart> switching_starts(int random_starts, std::uint64_t seed) {
  if (random_starts < 0) {
    throw InputError("switching experiment: random_starts must be >= 0 (got " + std::to_string(random_starts) + ")");
  }
  // Appendix C's planar camera poses in the goal frame of the robot (the target 2.5 m ahead of the goal camera):
  // (0, 8, 0) is 5.5 m behind on the axis; (2, 2.5, 0) 2 m to the camera's left at the goal's depth, facing the
  // target's plane (pure x translation) or with the optical axis along −x (§3.6.3.1, a 90° turn clockwise).
  std::vector<SwitchingStart> starts{{"thesis-z-translation", {-5.5, 0.0, 0.0}},
                                     {"thesis-x-translation", {0.0, 2.0, 0.0}},
                                     {"thesis-coordinate-selection", {0.0, 2.0, -0.5 * geometry::pi}},
                                     {"thesis-x-and-z-translation", {-5.5, 2.0, 0.0}}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> behind(0.5, 5.5);
  std::uniform_real_distribution<double> lateral(-2.5, 2.5);
  std::uniform_real_distribution<double> heading(-0.5 * geometry::pi, 0.5 * geometry::pi);
  for (int i = 0; i < random_starts; ++i) {
    const double x = -behind(rng);
    const double y = lateral(rng);
    const double h = heading(rng);
    std::array<char, 32> label{};
    std::snprintf(label.data(), label.size(), "random-%03d", i);
    starts.push_back({label.data(), {x, y, h}});
  }
  return starts;
}

SwitchingTargets switching_targets(const std::vector<SwitchingRecord>& records) {
  SwitchingTargets targets;
  targets.all_reached = !records.empty();
  for (const SwitchingRecord& r : records) {
    targets.max_position_error_m = std::max(targets.max_position_error_m, r.run.final_position_error_m);
    targets.max_heading_error_deg = std::max(targets.max_heading_error_deg, r.run.final_heading_error_deg);
    targets.all_reached = targets.all_reached && r.run.stop_reason == "goal reached";
  }
  return targets;
}

ExperimentOutcome run_spherical_switching_experiment(const std::filesystem::path& out_dir, int random_starts,
                                                     std::uint64_t seed) {
  detail::ensure_directory(out_dir);
  spherical::Outputs out{out_dir, {}};
  const SphericalRobotScenario scenario;
  std::vector<SwitchingRecord> records;
  for (const SwitchingStart& start : switching_starts(random_starts, seed)) {
    records.push_back({start, simulate_spherical_robot("switching", start.goal_T_robot, scenario)});
  }
  std::ofstream csv = detail::open_for_writing(out.add("spherical_switching.csv"));
  csv << "start,x0,y0,theta0,final_position_error_m,final_heading_error_deg,duration_s,stop_reason\n";
  nlohmann::json list = nlohmann::json::array();
  for (const SwitchingRecord& r : records) {
    const geometry::Pose2& p = r.start.goal_T_robot;
    csv << r.start.label << "," << p.x << "," << p.y << "," << p.theta << "," << r.run.final_position_error_m << ","
        << r.run.final_heading_error_deg << "," << r.run.duration_s << "," << r.run.stop_reason << "\n";
    list.push_back({{"start", r.start.label},
                    {"start_pose", {p.x, p.y, p.theta}},
                    {"final_position_error_m", r.run.final_position_error_m},
                    {"final_heading_error_deg", r.run.final_heading_error_deg},
                    {"duration_s", r.run.duration_s},
                    {"stop_reason", r.run.stop_reason}});
  }
  report::Figure figure(1, 1, 1200, 900);
  const SwitchingTargets targets = switching_targets(records);
  figure.title("Switching scheme from " + std::to_string(records.size()) +
               " starts: green ends within 2 cm and 1 deg of the goal (x), red does not");
  report::Axes& map = figure.axes();
  map.xlabel("x [m]").ylabel("y [m]").equal_aspect();
  std::vector<Eigen::Vector2d> target;
  for (const Eigen::Vector3d& point : scenario.target_points) {
    target.emplace_back(point.x(), point.y());
  }
  map.line(target, {report::colors::black, 3.0, report::Dash::solid, ""});
  for (const SwitchingRecord& r : records) {
    std::vector<Eigen::Vector2d> path;
    for (const SphericalRobotSample& s : r.run.samples) {
      path.emplace_back(s.pose.x, s.pose.y);
    }
    const bool ok = r.run.final_position_error_m <= 0.02 && r.run.final_heading_error_deg <= 1.0;
    const report::Color color = ok ? report::palette(2).with_alpha(0.6) : report::palette(3);
    map.line(path, {color, 1.0, report::Dash::solid, ""});
    map.scatter(std::span<const Eigen::Vector2d>(&path.front(), 1), {color, 2.5, report::Marker::circle, ""});
  }
  map.scatter(std::vector<Eigen::Vector2d>{{0.0, 0.0}}, {report::colors::black, 5.0, report::Marker::cross, "goal"});
  figure.save(out.add("spherical_switching_trajectories.png"));
  for (const SwitchingRecord& r : records) {
    if (r.start.label.rfind("thesis-", 0) == 0) {
      spherical::plot_robot_run(out.add("switching_" + r.start.label + ".png"), "switching scheme, " + r.start.label,
                                r.run, scenario);
    }
  }
  const control::SphericalSwitchingParams& p = scenario.switching;
  detail::write_json(out.add("summary.json"),
                     {{"experiment", "spherical-switching"},
                      {"random_starts", random_starts},
                      {"seed", seed},
                      {"parameters",
                       {{"rotation_gain", p.rotation_gain},
                        {"translation_gain", p.translation_gain},
                        {"skip_cone_rad", p.skip_cone},
                        {"heading_tolerance_rad", p.heading_tolerance},
                        {"axis_tolerance_m", p.axis_tolerance},
                        {"goal_tolerance_rad", p.goal_tolerance},
                        {"max_linear_velocity_m_s", p.max_linear_velocity},
                        {"max_angular_velocity_rad_s", p.max_angular_velocity},
                        {"sample_time_s", scenario.sample_time}}},
                      {"records", list},
                      {"max_position_error_m", targets.max_position_error_m},
                      {"max_heading_error_deg", targets.max_heading_error_deg},
                      {"all_reached", targets.all_reached},
                      {"targets", "every start ends within 0.02 m and 1 deg of the desired pose"},
                      {"targets_met", targets.met()}});
  out.outcome.targets_met = targets.met();
  out.outcome.report_lines.push_back("switching scheme from " + std::to_string(records.size()) +
                                     " starts (2 cm / 1 deg): " + (targets.met() ? "PASS" : "FAIL") + " (max " +
                                     spherical::format(targets.max_position_error_m) + " m, " +
                                     spherical::format(targets.max_heading_error_deg) + " deg)");
  return out.outcome;
}

}  // namespace vsnav::experiments
