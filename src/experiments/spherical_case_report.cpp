#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "output_files.hpp"
#include "spherical_cases.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/report/plot.hpp"

namespace vsnav::experiments::spherical {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json to_json(const CaseReport& c) {
  return {{"name", c.name},           {"thesis_observation", c.observation}, {"measured", c.measured},
          {"criterion", c.criterion}, {"reproduced", c.reproduced},          {"plot", c.plot}};
}

std::vector<Eigen::Vector2d> view_track(const std::vector<geometry::SphericalPoint>& points) {
  std::vector<Eigen::Vector2d> track;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0 && std::abs(points[k].phi - points[k - 1].phi) > geometry::pi) {
      track.emplace_back(kNaN, kNaN);  // across the ±π cut: a break, not a line through the plot
    }
    track.emplace_back(geometry::rad_to_deg(points[k].phi), geometry::rad_to_deg(points[k].theta));
  }
  return track;
}

void draw_view(report::Axes& axes, const std::vector<std::vector<geometry::SphericalPoint>>& tracks,
               const std::vector<geometry::SphericalPoint>& desired) {
  axes.title("camera view on the sphere")
      .xlabel("phi [deg]")
      .ylabel("theta [deg]")
      .legend(report::LegendPlace::lower_right);
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const std::vector<Eigen::Vector2d> track = view_track(tracks[i]);
    axes.line(track, {report::palette(i), 1.5, report::Dash::solid, ""});
    axes.scatter(std::span<const Eigen::Vector2d>(&track.front(), 1),
                 {report::palette(i), 3.5, report::Marker::circle, i == 0 ? "start" : ""});
  }
  std::vector<Eigen::Vector2d> goal;
  for (const geometry::SphericalPoint& p : desired) {
    goal.emplace_back(geometry::rad_to_deg(p.phi), geometry::rad_to_deg(p.theta));
  }
  axes.scatter(goal, {report::colors::black, 5.0, report::Marker::cross, "desired"});
}

void plot_camera_case(const std::filesystem::path& path, const std::string& title, const CameraServoRun& run,
                      bool perspective) {
  report::Figure figure(1, 3, 1650, 520);
  figure.title(title);
  std::vector<std::vector<geometry::SphericalPoint>> tracks(run.samples.front().view.size());
  std::vector<double> t;
  for (const CameraServoSample& s : run.samples) {
    t.push_back(s.t);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      tracks[i].push_back(s.view[i]);
    }
  }
  draw_view(figure.axes(0, 0), tracks, run.desired_view);
  report::Axes& error = figure.axes(0, 1);
  error.title(perspective ? "error (image points)" : "error (theta, phi per point)")
      .xlabel("t [s]")
      .ylabel(perspective ? "normalized" : "rad");
  for (Eigen::Index c = 0; c < run.samples.front().error.size(); ++c) {
    std::vector<double> e;
    for (const CameraServoSample& s : run.samples) {
      e.push_back(s.error(c));
    }
    error.line(t, e,
               {report::palette(static_cast<std::size_t>(c / 2)), 1.2,
                c % 2 == 0 ? report::Dash::solid : report::Dash::dashed, ""});
  }
  report::Axes& velocity = figure.axes(0, 2);
  velocity.title("camera velocities").xlabel("t [s]").ylabel("m/s, rad/s").legend();
  const std::array<const char*, 6> names{"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int c = 0; c < 6; ++c) {
    std::vector<double> v;
    for (const CameraServoSample& s : run.samples) {
      v.push_back(s.twist(c));
    }
    velocity.line(t, v,
                  {report::palette(static_cast<std::size_t>(c)), 1.5,
                   c < 3 ? report::Dash::solid : report::Dash::dashed, names[static_cast<std::size_t>(c)]});
  }
  figure.save(path);
}

void write_camera_csv(std::ofstream& csv, const std::string& name, const CameraServoRun& run) {
  for (const CameraServoSample& s : run.samples) {
    csv << name << ",";
    const Eigen::Vector3d p = s.world_T_cam.translation();
    detail::write_row(csv, {s.t, p.x(), p.y(), p.z(), s.twist(0), s.twist(1), s.twist(2), s.twist(3), s.twist(4),
                            s.twist(5), s.error.norm()});
  }
}

}  // namespace

void plot_robot_run(const std::filesystem::path& path, const std::string& title, const SphericalRobotRun& run,
                    const SphericalRobotScenario& scenario) {
  report::Figure figure(2, 2, 1300, 1000);
  figure.title(title);
  report::Axes& map = figure.axes(0, 0);
  map.title("robot path (goal frame)").xlabel("x [m]").ylabel("y [m]").equal_aspect();
  std::vector<Eigen::Vector2d> path_xy;
  std::vector<double> t, v, w, step;
  std::vector<std::vector<geometry::SphericalPoint>> tracks(run.samples.front().view.size());
  for (const SphericalRobotSample& s : run.samples) {
    path_xy.emplace_back(s.pose.x, s.pose.y);
    t.push_back(s.t);
    v.push_back(s.command.linear);
    w.push_back(s.command.angular);
    step.push_back(s.step);
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      tracks[i].push_back(s.view[i]);
    }
  }
  std::vector<Eigen::Vector2d> target;
  for (const Eigen::Vector3d& p : scenario.target_points) {
    target.emplace_back(p.x(), p.y());
  }
  map.line(target, {report::colors::black, 3.0, report::Dash::solid, "target"});
  map.line(path_xy, {report::palette(0), 1.5, report::Dash::solid, "robot"});
  map.scatter(std::vector<Eigen::Vector2d>{{0.0, 0.0}}, {report::colors::black, 5.0, report::Marker::cross, "goal"});
  map.legend(report::LegendPlace::lower_left);
  std::vector<geometry::SphericalPoint> desired;
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const geometry::SphericalPoint& last = run.samples.back().view[i];
    const Eigen::Index row = static_cast<Eigen::Index>(2 * i);
    desired.push_back({last.theta - run.samples.back().error(row),
                       geometry::wrap_angle(last.phi - run.samples.back().error(row + 1))});
  }
  draw_view(figure.axes(0, 1), tracks, desired);
  report::Axes& error = figure.axes(1, 0);
  error.title("error of the virtual symmetric features").xlabel("t [s]").ylabel("rad");
  for (Eigen::Index c = 0; c < run.samples.front().error.size(); ++c) {
    std::vector<double> e;
    for (const SphericalRobotSample& s : run.samples) {
      e.push_back(s.error(c));
    }
    error.line(t, e,
               {report::palette(static_cast<std::size_t>(c / 2)), 1.2,
                c % 2 == 0 ? report::Dash::solid : report::Dash::dashed, ""});
  }
  report::Axes& command = figure.axes(1, 1);
  command.title("robot velocities").xlabel("t [s]").ylabel("m/s, rad/s").legend();
  command.line(t, v, {report::palette(0), 1.5, report::Dash::solid, "v [m/s]"});
  command.line(t, w, {report::palette(1), 1.5, report::Dash::solid, "omega [rad/s]"});
  if (run.samples.front().step > 0) {
    std::vector<double> scaled;
    for (const double s : step) {
      scaled.push_back(0.1 * s);
    }
    command.step(t, scaled, {report::colors::grey, 1.0, report::Dash::dotted, "step / 10"});
  }
  figure.save(path);
}

std::string verdict_line(const CaseReport& c) {
  return c.name + ": " + (c.reproduced ? "reproduced" : "NOT reproduced") + " (" + c.criterion + ")";
}

std::string format(double value) {
  std::ostringstream stream;
  stream.precision(3);
  stream << value;
  return stream.str();
}

CaseReport camera_case(Outputs& out, std::ofstream& csv, const std::string& name, const std::string& observation,
                       const CameraServoCase& servo_case,
                       const std::function<void(const CameraServoRun&, CaseReport&)>& judge,
                       const CameraServoSettings& settings) {
  const CameraServoRun run = simulate_camera_servo(servo_case, settings);
  CaseReport report{name, observation, {}, "", false, name + ".png"};
  judge(run, report);
  report.measured["model"] = camera_servo_model_name(servo_case.model);
  report.measured["stop_reason"] = run.stop_reason;
  report.measured["final_position_error_m"] = run.final_position_error_m;
  report.measured["final_rotation_error_deg"] = run.final_rotation_error_deg;
  report.measured["duration_s"] = run.samples.back().t;
  plot_camera_case(out.add(report.plot),
                   name + " (" + camera_servo_model_name(servo_case.model) +
                       "): " + (report.reproduced ? "reproduced" : "NOT reproduced"),
                   run, servo_case.model == CameraServoModel::perspective);
  write_camera_csv(csv, name, run);
  out.outcome.report_lines.push_back(verdict_line(report));
  return report;
}

void finish(Outputs& out, const std::string& experiment, const std::vector<CaseReport>& cases, nlohmann::json extra) {
  nlohmann::json list = nlohmann::json::array();
  bool all = true;
  for (const CaseReport& c : cases) {
    list.push_back(to_json(c));
    all = all && c.reproduced;
  }
  extra["experiment"] = experiment;
  extra["cases"] = list;
  extra["all_reproduced"] = all;
  if (!extra.contains("targets_met")) {
    extra["targets_met"] = all;
  }
  out.outcome.targets_met = extra["targets_met"].get<bool>();
  detail::write_json(out.add("summary.json"), extra);
}

}  // namespace vsnav::experiments::spherical
