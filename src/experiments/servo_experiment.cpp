#include "vsnav/experiments/servo_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "output_files.hpp"
#include "vsnav/control/servo_law.hpp"
#include "vsnav/report/plot.hpp"

namespace vsnav::experiments {

namespace {

constexpr double kNoisePx = 0.5;  // [px] the feature noise

void write_trajectories_csv(const std::filesystem::path& path, const std::vector<ServoRecord>& records) {
  std::ofstream csv = detail::open_for_writing(path);
  csv << "law,noise_px,start,t,x,y,theta,v,omega,image_error\n";
  for (const ServoRecord& r : records) {
    for (const ServoSample& s : r.run.samples) {
      csv << r.law << "," << r.noise_px << "," << r.start << ",";
      detail::write_row(csv, {s.t, s.pose.x, s.pose.y, s.pose.theta, s.command.linear, s.command.angular,
                              s.image_error});
    }
  }
}

void write_final_errors_csv(const std::filesystem::path& path, const std::vector<ServoRecord>& records) {
  std::ofstream csv = detail::open_for_writing(path);
  csv << "law,noise_px,start,final_position_error_m,final_heading_error_deg,duration_s,stop_reason,"
         "target_visible_throughout\n";
  for (const ServoRecord& r : records) {
    csv << r.law << "," << r.noise_px << "," << r.start << "," << r.run.final_position_error_m << ","
        << r.run.final_heading_error_deg << "," << r.run.duration_s << "," << r.run.stop_reason << ","
        << (r.run.target_visible_throughout ? 1 : 0) << "\n";
  }
}

void write_trajectory_plot(const std::filesystem::path& path, const std::vector<ServoRecord>& records,
                           const std::vector<std::string>& laws) {
  const int cols = static_cast<int>((laws.size() + 1) / 2);
  report::Figure figure(2, cols, 380 * cols, 900);
  figure.title("Servo laws from the 27 starts, exact features: green ends within 2 cm of the goal (x), red farther "
               "(a single law cannot reach the desired pose: nonholonomy); black bar: the poster");
  for (std::size_t i = 0; i < laws.size(); ++i) {
    report::Axes& axes = figure.axes(static_cast<int>(i) / cols, static_cast<int>(i) % cols);
    axes.title(laws[i]).xlabel("x [m]").ylabel("y [m]").equal_aspect().x_limits(-5.5, 1.5).y_limits(-2.5, 2.5);
    const std::vector<Eigen::Vector2d> poster{{1.2, -0.279}, {1.2, 0.279}};
    axes.line(poster, {report::colors::black, 3.0, report::Dash::solid, ""});
    for (const ServoRecord& r : records) {
      if (r.law != laws[i] || r.noise_px != 0.0) {
        continue;
      }
      std::vector<Eigen::Vector2d> trajectory;
      for (const ServoSample& s : r.run.samples) {
        trajectory.emplace_back(s.pose.x, s.pose.y);
      }
      const report::Color color =
          r.run.final_position_error_m <= 0.02 ? report::palette(2) : report::palette(3).with_alpha(0.7);
      axes.line(trajectory, {color, 1.0, report::Dash::solid, ""});
      axes.scatter(std::span<const Eigen::Vector2d>(&trajectory.back(), 1), {color, 2.5, report::Marker::circle, ""});
    }
    axes.scatter(std::vector<Eigen::Vector2d>{{0.0, 0.0}}, {report::colors::black, 4.0, report::Marker::cross, "goal"});
  }
  figure.save(path);
}

void write_error_plot(const std::filesystem::path& path, const std::vector<ServoRecord>& records,
                      const std::vector<std::string>& laws) {
  std::vector<double> median_exact;
  std::vector<double> median_noisy;
  std::vector<double> heading_exact;
  std::vector<double> heading_noisy;
  for (const std::string& law : laws) {
    std::vector<double> pe, pn, he, hn;
    for (const ServoRecord& r : records) {
      if (r.law != law) {
        continue;
      }
      (r.noise_px == 0.0 ? pe : pn).push_back(r.run.final_position_error_m);
      (r.noise_px == 0.0 ? he : hn).push_back(r.run.final_heading_error_deg);
    }
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0 : v[v.size() / 2];
    };
    median_exact.push_back(median(pe));
    median_noisy.push_back(median(pn));
    heading_exact.push_back(median(he));
    heading_noisy.push_back(median(hn));
  }
  report::Figure figure(2, 1, 1600, 900);
  figure.title("Final pose error per law (median over the 27 starts)");
  figure.axes(0, 0).title("position error [m]").ylabel("m").legend()
      .bars(laws, {{"exact features", median_exact, report::palette(0)},
                   {"0.5 px noise", median_noisy, report::palette(1)}});
  figure.axes(1, 0).title("heading error [deg]").ylabel("deg").legend()
      .bars(laws, {{"exact features", heading_exact, report::palette(0)},
                   {"0.5 px noise", heading_noisy, report::palette(1)}});
  figure.save(path);
}

}  // namespace

bool GoalReachingTargets::met() const {
  return all_reached && max_position_error_exact_m <= 0.02 && max_heading_error_exact_deg <= 1.0 &&
         max_position_error_noisy_m <= 0.05 && max_heading_error_noisy_deg <= 2.0;
}

std::vector<ServoRecord> run_servo_laws(const std::vector<std::string>& laws, double noise_px, std::uint64_t seed) {
  std::vector<ServoRecord> records;
  const std::vector<ServoStart> starts = servo_law_starts();
  for (std::size_t l = 0; l < laws.size(); ++l) {
    const std::string& law = laws[l];
    for (const double noise : {0.0, noise_px}) {
      for (std::size_t i = 0; i < starts.size(); ++i) {
        ServoScenario scenario;
        scenario.pixel_noise = noise;
        scenario.seed = seed + 1000 * i + l;  // one noise sequence per (start, law), the same on every platform
        records.push_back({law, starts[i].label, noise, simulate_servo(law, starts[i], scenario)});
      }
    }
  }
  return records;
}

GoalReachingTargets goal_reaching_targets(const std::vector<ServoRecord>& records) {
  GoalReachingTargets t;
  t.all_reached = true;
  for (const ServoRecord& r : records) {
    if (r.law != "goal-reaching") {
      continue;
    }
    const bool exact = r.noise_px == 0.0;
    double& position = exact ? t.max_position_error_exact_m : t.max_position_error_noisy_m;
    double& heading = exact ? t.max_heading_error_exact_deg : t.max_heading_error_noisy_deg;
    position = std::max(position, r.run.final_position_error_m);
    heading = std::max(heading, r.run.final_heading_error_deg);
    t.all_reached = t.all_reached && r.run.stop_reason == "goal reached";
  }
  return t;
}

ExperimentOutcome run_servo_experiment(const std::filesystem::path& out_dir) {
  detail::ensure_directory(out_dir);
  const std::vector<std::string>& laws = control::servo_law_names();
  const std::vector<ServoRecord> records = run_servo_laws(laws, kNoisePx, 1);
  ExperimentOutcome outcome;
  const auto add = [&](const std::string& file) {
    outcome.files.push_back(out_dir / file);
    return out_dir / file;
  };
  write_trajectories_csv(add("servo_trajectories.csv"), records);
  write_final_errors_csv(add("servo_final_errors.csv"), records);
  write_trajectory_plot(add("servo_trajectories.png"), records, laws);
  write_error_plot(add("servo_final_errors.png"), records, laws);

  nlohmann::json list = nlohmann::json::array();
  for (const ServoRecord& r : records) {
    list.push_back({{"law", r.law},
                    {"start", r.start},
                    {"noise_px", r.noise_px},
                    {"final_position_error_m", r.run.final_position_error_m},
                    {"final_heading_error_deg", r.run.final_heading_error_deg},
                    {"duration_s", r.run.duration_s},
                    {"stop_reason", r.run.stop_reason},
                    {"target_visible_throughout", r.run.target_visible_throughout}});
  }
  const GoalReachingTargets targets = goal_reaching_targets(records);
  const ServoScenario defaults;
  nlohmann::json summary{
      {"experiment", "servo-laws"},
      {"laws", laws},
      {"parameters", {{"image_px", {defaults.camera.width(), defaults.camera.height()}},
                      {"focal_px", defaults.camera.intrinsics().fu},
                      {"camera_forward_m", defaults.robot_T_cam.translation().x()},
                      {"camera_height_m", defaults.robot_T_cam.translation().z()},
                      {"goal_distance_m", defaults.goal_distance},
                      {"poster_m", {defaults.poster_width, defaults.poster_height}},
                      {"sample_time_s", defaults.sample_time},
                      {"max_duration_s", defaults.max_duration},
                      {"gain", defaults.law_params.gain},
                      {"linear_velocity_m_s", defaults.law_params.linear_velocity},
                      {"uniform_depth_m", defaults.law_params.uniform_depth},
                      {"noise_px", kNoisePx}}},
      {"records", list},
      {"goal_reaching", {{"max_position_error_exact_m", targets.max_position_error_exact_m},
                         {"max_heading_error_exact_deg", targets.max_heading_error_exact_deg},
                         {"max_position_error_noisy_m", targets.max_position_error_noisy_m},
                         {"max_heading_error_noisy_deg", targets.max_heading_error_noisy_deg},
                         {"all_reached", targets.all_reached},
                         {"targets", "<= 0.02 m and <= 1 deg exact, <= 0.05 m and <= 2 deg with 0.5 px noise"},
                         {"targets_met", targets.met()}}},
      {"targets_met", targets.met()}};
  detail::write_json(add("summary.json"), summary);

  outcome.targets_met = targets.met();
  for (const std::string& law : laws) {
    for (const double noise : {0.0, kNoisePx}) {
      double worst = 0.0;
      double worst_heading = 0.0;
      double sum = 0.0;
      int count = 0;
      int visible = 0;
      for (const ServoRecord& r : records) {
        if (r.law == law && r.noise_px == noise) {
          worst = std::max(worst, r.run.final_position_error_m);
          worst_heading = std::max(worst_heading, r.run.final_heading_error_deg);
          sum += r.run.final_position_error_m;
          visible += r.run.target_visible_throughout ? 1 : 0;
          ++count;
        }
      }
      std::ostringstream line;
      line.precision(3);
      line << law << (noise == 0.0 ? " exact" : " 0.5px") << ": final position error mean " << sum / count
           << " m, max " << worst << " m; max heading error " << worst_heading << " deg; poster in view throughout "
           << visible << "/" << count;
      outcome.report_lines.push_back(line.str());
    }
  }
  std::ostringstream verdict;
  verdict.precision(3);
  verdict << "goal-reaching targets (<= 2 cm / 1 deg exact, <= 5 cm / 2 deg noisy): "
          << (targets.met() ? "PASS" : "FAIL") << " (exact " << targets.max_position_error_exact_m << " m / "
          << targets.max_heading_error_exact_deg << " deg, noisy " << targets.max_position_error_noisy_m << " m / "
          << targets.max_heading_error_noisy_deg << " deg)";
  outcome.report_lines.push_back(verdict.str());
  return outcome;
}

}  // namespace vsnav::experiments
