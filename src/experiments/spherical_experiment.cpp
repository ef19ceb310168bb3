#include "vsnav/experiments/spherical_experiment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "output_files.hpp"
#include "vsnav/control/spherical_switching.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/report/plot.hpp"

namespace vsnav::experiments {

namespace {

using geometry::pi;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A velocity component counts as "motion" when its peak exceeds this share of the wanted components' peak: far
// above the 1e-12 of the numerical noise of a motion that is absent by symmetry, far below a visible coupling.
constexpr double kCouplingShare = 0.01;
// Numerically absent: a component whose peak is below this share of the wanted peak.
constexpr double kAbsentShare = 1e-6;

// Appendix C's points and desired view: the camera 2.5 m from the square's centre, looking at it along −y.
const std::vector<Eigen::Vector3d>& appendix_c_points() {
  static const std::vector<Eigen::Vector3d> points{{-1.0, 0.0, -1.0}, {-1.0, 0.0, 1.0}, {1.0, 0.0, 1.0}, {1.0, 0.0, -1.0}};
  return points;
}

Eigen::Isometry3d appendix_c_desired() { return thesis_camera_pose({0.0, 2.5, 0.0}, 0.5 * pi, 0.0, pi); }

// --- measurements -------------------------------------------------------------------------------------------

double peak(const CameraServoRun& run, int component) {
  double value = 0.0;
  for (const CameraServoSample& s : run.samples) {
    value = std::max(value, std::abs(s.twist(component)));
  }
  return value;
}

double peak_of(const CameraServoRun& run, std::initializer_list<int> components) {
  double value = 0.0;
  for (const int c : components) {
    value = std::max(value, peak(run, c));
  }
  return value;
}

// Largest change of any point's azimuth from its start value [rad].
double longitude_drift(const CameraServoRun& run) {
  double drift = 0.0;
  for (const CameraServoSample& s : run.samples) {
    for (std::size_t i = 0; i < s.view.size(); ++i) {
      drift = std::max(drift, std::abs(geometry::angle_difference(s.view[i].phi, run.samples.front().view[i].phi)));
    }
  }
  return drift;
}

// Largest distance of the camera from its start [m].
double max_displacement(const CameraServoRun& run) {
  double distance = 0.0;
  for (const CameraServoSample& s : run.samples) {
    distance = std::max(distance,
                        (s.world_T_cam.translation() - run.samples.front().world_T_cam.translation()).norm());
  }
  return distance;
}

// How often a point's azimuth jumps across ±π between two samples (the broken lines of Fig. C.3).
int azimuth_cut_crossings(const CameraServoRun& run) {
  int count = 0;
  for (std::size_t k = 1; k < run.samples.size(); ++k) {
    for (std::size_t i = 0; i < run.samples[k].view.size(); ++i) {
      count += std::abs(run.samples[k].view[i].phi - run.samples[k - 1].view[i].phi) > pi ? 1 : 0;
    }
  }
  return count;
}

// Mean over the points of (length of the path on the θ–φ plane) / (distance from its start to its end): 1 for
// straight feature trajectories. φ is unwrapped across the cut.
double path_straightness(const CameraServoRun& run) {
  double sum = 0.0;
  int counted = 0;
  for (std::size_t i = 0; i < run.samples.front().view.size(); ++i) {
    double length = 0.0;
    Eigen::Vector2d travelled = Eigen::Vector2d::Zero();
    for (std::size_t k = 1; k < run.samples.size(); ++k) {
      const Eigen::Vector2d step(run.samples[k].view[i].theta - run.samples[k - 1].view[i].theta,
                                 geometry::angle_difference(run.samples[k].view[i].phi, run.samples[k - 1].view[i].phi));
      length += step.norm();
      travelled += step;
    }
    if (travelled.norm() > 1e-6) {
      sum += length / travelled.norm();
      ++counted;
    }
  }
  return counted == 0 ? 1.0 : sum / counted;
}

double peak_linear_speed(const CameraServoRun& run) {
  double value = 0.0;
  for (const CameraServoSample& s : run.samples) {
    value = std::max(value, s.twist.head<3>().norm());
  }
  return value;
}

double peak_angular_speed(const CameraServoRun& run) {
  double value = 0.0;
  for (const CameraServoSample& s : run.samples) {
    value = std::max(value, s.twist.tail<3>().norm());
  }
  return value;
}

// How often a velocity component changes sign, counting only values above 1 % of the peak linear (angular)
// speed, so that numerical noise on an absent component does not count (a "shake": one way, then back).
int velocity_reversals(const CameraServoRun& run) {
  int count = 0;
  for (int c = 0; c < 6; ++c) {
    const double threshold = kCouplingShare * (c < 3 ? peak_linear_speed(run) : peak_angular_speed(run));
    double last_sign = 0.0;
    for (const CameraServoSample& s : run.samples) {
      if (std::abs(s.twist(c)) <= threshold) {
        continue;
      }
      const double sign = s.twist(c) > 0.0 ? 1.0 : -1.0;
      count += last_sign != 0.0 && sign != last_sign ? 1 : 0;
      last_sign = sign;
    }
  }
  return count;
}

// --- outputs ------------------------------------------------------------------------------------------------

// One case of a summary: the thesis's observation, what was measured and whether that reproduces it.
struct CaseReport {
  std::string name;
  std::string observation;
  nlohmann::json measured;
  std::string criterion;  // how `reproduced` follows from `measured`
  bool reproduced = false;
  std::string plot;
};

nlohmann::json to_json(const CaseReport& c) {
  return {{"name", c.name},         {"thesis_observation", c.observation}, {"measured", c.measured},
          {"criterion", c.criterion}, {"reproduced", c.reproduced},        {"plot", c.plot}};
}

std::vector<Eigen::Vector2d> view_track(const std::vector<geometry::SphericalPoint>& points) {
  std::vector<Eigen::Vector2d> track;
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0 && std::abs(points[k].phi - points[k - 1].phi) > pi) {
      track.emplace_back(kNaN, kNaN);  // across the ±π cut: a break, not a line through the plot
    }
    track.emplace_back(geometry::rad_to_deg(points[k].phi), geometry::rad_to_deg(points[k].theta));
  }
  return track;
}

void draw_view(report::Axes& axes, const std::vector<std::vector<geometry::SphericalPoint>>& tracks,
               const std::vector<geometry::SphericalPoint>& desired) {
  axes.title("camera view on the sphere").xlabel("phi [deg]").ylabel("theta [deg]").legend(report::LegendPlace::lower_right);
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
    error.line(t, e, {report::palette(static_cast<std::size_t>(c / 2)), 1.2,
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
    velocity.line(t, v, {report::palette(static_cast<std::size_t>(c)), 1.5, c < 3 ? report::Dash::solid : report::Dash::dashed,
                         names[static_cast<std::size_t>(c)]});
  }
  figure.save(path);
}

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
    error.line(t, e, {report::palette(static_cast<std::size_t>(c / 2)), 1.2,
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

void write_camera_csv(std::ofstream& csv, const std::string& name, const CameraServoRun& run) {
  for (const CameraServoSample& s : run.samples) {
    csv << name << ",";
    const Eigen::Vector3d p = s.world_T_cam.translation();
    detail::write_row(csv, {s.t, p.x(), p.y(), p.z(), s.twist(0), s.twist(1), s.twist(2), s.twist(3), s.twist(4),
                            s.twist(5), s.error.norm()});
  }
}

struct Outputs {
  std::filesystem::path dir;
  ExperimentOutcome outcome;
  std::filesystem::path add(const std::string& file) {
    outcome.files.push_back(dir / file);
    return dir / file;
  }
};

std::string verdict_line(const CaseReport& c) {
  return c.name + ": " + (c.reproduced ? "reproduced" : "NOT reproduced") + " (" + c.criterion + ")";
}

std::string format(double value) {
  std::ostringstream stream;
  stream.precision(3);
  stream << value;
  return stream.str();
}

// A free-camera case run, plotted, written to the CSV and judged by `judge` (which fills measured, criterion
// and reproduced).
CaseReport camera_case(Outputs& out, std::ofstream& csv, const std::string& name, const std::string& observation,
                       const CameraServoCase& servo_case,
                       const std::function<void(const CameraServoRun&, CaseReport&)>& judge,
                       const CameraServoSettings& settings = {}) {
  const CameraServoRun run = simulate_camera_servo(servo_case, settings);
  CaseReport report{name, observation, {}, "", false, name + ".png"};
  judge(run, report);
  report.measured["model"] = camera_servo_model_name(servo_case.model);
  report.measured["stop_reason"] = run.stop_reason;
  report.measured["final_position_error_m"] = run.final_position_error_m;
  report.measured["final_rotation_error_deg"] = run.final_rotation_error_deg;
  report.measured["duration_s"] = run.samples.back().t;
  plot_camera_case(out.add(report.plot),
                   name + " (" + camera_servo_model_name(servo_case.model) + "): " +
                       (report.reproduced ? "reproduced" : "NOT reproduced"),
                   run, servo_case.model == CameraServoModel::perspective);
  write_camera_csv(csv, name, run);
  out.outcome.report_lines.push_back(verdict_line(report));
  return report;
}

bool converged(const CameraServoRun& run) { return run.final_position_error_m < 1e-3 && run.final_rotation_error_deg < 0.1; }

void finish(Outputs& out, const std::string& experiment, const std::vector<CaseReport>& cases,
            nlohmann::json extra = nlohmann::json::object()) {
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

CameraServoCase appendix_c_case(const Eigen::Isometry3d& start, CameraServoModel model) {
  return {appendix_c_points(), appendix_c_desired(), start, model, false};
}

}  // namespace

std::vector<SwitchingStart> switching_starts(int random_starts, std::uint64_t seed) {
  if (random_starts < 0) {
    throw InputError("switching experiment: random_starts must be >= 0 (got " + std::to_string(random_starts) + ")");
  }
  // Appendix C's planar camera poses in the goal frame of the robot (the target 2.5 m ahead of the goal camera):
  // (0, 8, 0) is 5.5 m behind on the axis; (2, 2.5, 0) 2 m to the camera's left at the goal's depth, facing the
  // target's plane (pure x translation) or with the optical axis along −x (§3.6.3.1, a 90° turn clockwise).
  std::vector<SwitchingStart> starts{{"thesis-z-translation", {-5.5, 0.0, 0.0}},
                                     {"thesis-x-translation", {0.0, 2.0, 0.0}},
                                     {"thesis-coordinate-selection", {0.0, 2.0, -0.5 * pi}},
                                     {"thesis-x-and-z-translation", {-5.5, 2.0, 0.0}}};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> behind(0.5, 5.5);
  std::uniform_real_distribution<double> lateral(-2.5, 2.5);
  std::uniform_real_distribution<double> heading(-0.5 * pi, 0.5 * pi);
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

ExperimentOutcome run_spherical_appendix_c_experiment(const std::filesystem::path& out_dir) {
  detail::ensure_directory(out_dir);
  Outputs out{out_dir, {}};
  std::ofstream csv = detail::open_for_writing(out.add("spherical_appendix_c.csv"));
  csv << "case,t,x,y,z,vx,vy,vz,wx,wy,wz,error_norm\n";
  std::vector<CaseReport> cases;
  const auto conventional = CameraServoModel::sphere_conventional;
  // A rotation of exactly π about the optical axis makes every azimuth error ±π, its sign a matter of rounding;
  // the z-rotation cases turn by π − 0.01 rad instead (the thesis's yaw 0 → 0.01).
  const double almost_pi_yaw = 0.01;

  cases.push_back(camera_case(
      out, csv, "pure-z-translation",
      "Fig. C.1: the features move along lines of constant longitude, the error decreases approximately "
      "exponentially and decoupled, the camera translates along z only",
      appendix_c_case(thesis_camera_pose({0.0, 8.0, 0.0}, 0.5 * pi, 0.0, pi), conventional),
      [](const CameraServoRun& run, CaseReport& c) {
        const double drift = longitude_drift(run);
        const double others = peak_of(run, {0, 1, 3, 4, 5}) / peak(run, 2);
        c.measured = {{"max_longitude_drift_rad", drift}, {"other_velocities_over_vz", others}};
        c.criterion = "longitude drift < 1e-6 rad, other velocity components < 1e-6 of vz, converged";
        c.reproduced = drift < 1e-6 && others < kAbsentShare && converged(run);
      }));
  const CameraServoCase z_rotation =
      appendix_c_case(thesis_camera_pose({0.0, 2.5, 0.0}, 0.5 * pi, 0.0, almost_pi_yaw), conventional);
  cases.push_back(camera_case(
      out, csv, "pure-z-rotation",
      "Fig. C.2: a pure rotation about z without the camera retreat of perspective IBVS", z_rotation,
      [](const CameraServoRun& run, CaseReport& c) {
        const double retreat = max_displacement(run);
        c.measured = {{"max_camera_displacement_m", retreat}};
        c.criterion = "the camera moves < 1 mm from its start, converged";
        c.reproduced = retreat < 1e-3 && converged(run);
      }));
  CameraServoCase z_rotation_perspective = z_rotation;
  z_rotation_perspective.model = CameraServoModel::perspective;
  cases.push_back(camera_case(
      out, csv, "pure-z-rotation-perspective",
      "§3.6.1 / Fig. C.2's contrast: perspective IBVS makes the camera retreat along its optical axis for a rotation "
      "near pi about it",
      z_rotation_perspective,
      [](const CameraServoRun& run, CaseReport& c) {
        const double retreat = max_displacement(run);
        c.measured = {{"max_camera_displacement_m", retreat}};
        c.criterion = "the camera moves > 0.1 m away from its start";
        c.reproduced = retreat > 0.1;
      }));
  cases.push_back(camera_case(
      out, csv, "z-translation-rotation",
      "Fig. C.3: the camera translates and rotates about z only; the feature trajectories are broken where phi "
      "crosses +-pi",
      appendix_c_case(thesis_camera_pose({0.0, 8.0, 0.0}, 0.5 * pi, 0.0, almost_pi_yaw), conventional),
      [](const CameraServoRun& run, CaseReport& c) {
        const double others = peak_of(run, {0, 1, 3, 4}) / peak_of(run, {2, 5});
        const int crossings = azimuth_cut_crossings(run);
        c.measured = {{"x_y_velocities_over_z", others}, {"azimuth_cut_crossings", crossings}};
        c.criterion = "x and y velocity components < 1e-6 of the z ones, phi crosses +-pi, converged";
        c.reproduced = others < kAbsentShare && crossings > 0 && converged(run);
      }));
  cases.push_back(camera_case(
      out, csv, "pure-x-translation",
      "Fig. C.4: the feature trajectories are approximately straight, but the camera makes an unexpected translation "
      "along z and rotation about y",
      appendix_c_case(thesis_camera_pose({2.0, 2.5, 0.0}, 0.5 * pi, 0.0, pi), conventional),
      [](const CameraServoRun& run, CaseReport& c) {
        const double vz = peak(run, 2) / peak(run, 0);
        const double wy = peak(run, 4) / peak(run, 0);
        c.measured = {{"vz_over_vx", vz}, {"wy_over_vx", wy}, {"feature_path_straightness", path_straightness(run)}};
        c.criterion = "peak |vz| and |wy| each > 1 % of peak |vx|";
        c.reproduced = vz > kCouplingShare && wy > kCouplingShare;
      }));
  const Eigen::Isometry3d x_rotation_start = thesis_camera_pose({0.0, 2.5, 0.0}, 0.0, 0.0, pi);
  cases.push_back(camera_case(
      out, csv, "pure-x-rotation",
      "Fig. C.5: an unexpected translation along y and z (cross-coupling in the interaction matrix), as with "
      "perspective IBVS",
      appendix_c_case(x_rotation_start, conventional), [](const CameraServoRun& run, CaseReport& c) {
        const double moved = max_displacement(run);
        c.measured = {{"max_camera_displacement_m", moved}, {"vy_over_wx", peak(run, 1) / peak(run, 3)},
                      {"vz_over_wx", peak(run, 2) / peak(run, 3)}};
        c.criterion = "the camera, which only needs to turn, moves > 1 cm";
        c.reproduced = moved > 0.01;
      }));
  cases.push_back(camera_case(
      out, csv, "x-translation-rotation",
      "Fig. C.7: unwanted translation and rotation about the y and z axes",
      appendix_c_case(thesis_camera_pose({2.0, 2.5, 0.0}, 0.0, 0.0, pi), conventional),
      [](const CameraServoRun& run, CaseReport& c) {
        const double wanted = peak_of(run, {0, 3});
        const double translation = peak_of(run, {1, 2}) / wanted;
        const double rotation = peak_of(run, {4, 5}) / wanted;
        c.measured = {{"vy_vz_over_wanted", translation}, {"wy_wz_over_wanted", rotation}};
        c.criterion = "peak |vy|, |vz| and peak |wy|, |wz| each > 1 % of the peak of vx, wx";
        c.reproduced = translation > kCouplingShare && rotation > kCouplingShare;
      }));
  // Fig. C.6: perspective IBVS cannot start from a 90° rotation (the points lie in the image plane); the thesis
  // uses R_x(π/9).
  cases.push_back(camera_case(
      out, csv, "perspective-x-rotation",
      "Fig. C.6: perspective IBVS for a rotation R_x(pi/9) also makes the unexpected translation",
      appendix_c_case(appendix_c_desired() * geometry::make_isometry(geometry::rotation_x(pi / 9.0), Eigen::Vector3d::Zero()),
                      CameraServoModel::perspective),
      [](const CameraServoRun& run, CaseReport& c) {
        const double moved = max_displacement(run);
        c.measured = {{"max_camera_displacement_m", moved}};
        c.criterion = "the camera, which only needs to turn, moves > 1 cm";
        c.reproduced = moved > 0.01;
      }));
  nlohmann::json points = nlohmann::json::array();
  for (const Eigen::Vector3d& p : appendix_c_points()) {
    points.push_back({p.x(), p.y(), p.z()});
  }
  finish(out, "spherical-appendix-c", cases,
         {{"points_m", points},
          {"desired_pose", "(0, 2.5, 0), roll-pitch-yaw (pi/2, 0, pi), R = Rx Ry Rz"},
          {"gain", CameraServoSettings{}.gain},
          {"sample_time_s", CameraServoSettings{}.sample_time}});
  return out.outcome;
}

ExperimentOutcome run_spherical_laws_experiment(const std::filesystem::path& out_dir) {
  detail::ensure_directory(out_dir);
  Outputs out{out_dir, {}};
  std::ofstream csv = detail::open_for_writing(out.add("spherical_laws_camera.csv"));
  csv << "case,t,x,y,z,vx,vy,vz,wx,wy,wz,error_norm\n";
  std::vector<CaseReport> cases;
  // §3.6.3.1's start (2, 2.5, 0) with the optical axis along −x: 2 m to the side, turned 90° about the vertical.
  const Eigen::Isometry3d start =
      geometry::make_isometry(geometry::rotation_z(-0.5 * pi) * appendix_c_desired().linear(), {2.0, 2.5, 0.0});
  const auto planar_case = [&](std::vector<Eigen::Vector3d> points, CameraServoModel model, bool symmetric) {
    return CameraServoCase{std::move(points), appendix_c_desired(), start, model, symmetric};
  };
  // In the modified frame the planar motions are (υ_x, υ_y, ω_z); the others leave the floor's plane.
  const auto out_of_plane = [](const CameraServoRun& run) {
    return peak_of(run, {2, 3, 4}) / peak_of(run, {0, 1, 5});
  };

  const CameraServoRun conventional_run =
      simulate_camera_servo(planar_case(appendix_c_points(), CameraServoModel::sphere_conventional, false));
  cases.push_back(camera_case(
      out, csv, "coordinate-selection-conventional",
      "Fig. 3.19: in the conventional frame the camera shakes strongly at the beginning and the feature "
      "trajectories are not straight",
      planar_case(appendix_c_points(), CameraServoModel::sphere_conventional, false),
      [](const CameraServoRun& run, CaseReport& c) {
        c.measured = {{"peak_linear_speed_m_s", peak_linear_speed(run)},
                      {"peak_angular_speed_rad_s", peak_angular_speed(run)},
                      {"velocity_reversals", velocity_reversals(run)},
                      {"feature_path_straightness", path_straightness(run)}};
        c.criterion = "the velocities reverse (a shake) and the feature paths are >= 5 % longer than straight";
        c.reproduced = velocity_reversals(run) > 0 && path_straightness(run) > 1.05;
      }));
  cases.push_back(camera_case(
      out, csv, "coordinate-selection-modified",
      "Fig. 3.20: in the modified frame the velocities are smoother and lower, the camera turns about z and "
      "translates in x-y only, the feature trajectories are approximately straight",
      planar_case(appendix_c_points(), CameraServoModel::sphere_modified, false),
      [&](const CameraServoRun& run, CaseReport& c) {
        c.measured = {{"peak_linear_speed_m_s", peak_linear_speed(run)},
                      {"peak_angular_speed_rad_s", peak_angular_speed(run)},
                      {"velocity_reversals", velocity_reversals(run)},
                      {"feature_path_straightness", path_straightness(run)},
                      {"out_of_plane_over_planar", out_of_plane(run)},
                      {"conventional_peak_linear_speed_m_s", peak_linear_speed(conventional_run)},
                      {"conventional_peak_angular_speed_rad_s", peak_angular_speed(conventional_run)},
                      {"conventional_velocity_reversals", velocity_reversals(conventional_run)},
                      {"conventional_feature_path_straightness", path_straightness(conventional_run)}};
        c.criterion = "fewer velocity reversals, a lower peak linear speed and straighter feature paths than in the "
                      "conventional frame, no out-of-plane motion (< 1e-6), converged (the peak angular speed is "
                      "measured, not judged)";
        c.reproduced = velocity_reversals(run) < velocity_reversals(conventional_run) &&
                       peak_linear_speed(run) < peak_linear_speed(conventional_run) &&
                       path_straightness(run) < path_straightness(conventional_run) &&
                       out_of_plane(run) < kAbsentShare && converged(run);
      }));
  const std::vector<Eigen::Vector3d> shifted{{-1.0, 0.0, 1.0}, {-1.0, 0.0, 3.0}, {1.0, 0.0, 3.0}, {1.0, 0.0, 1.0}};
  // Fig. 3.22's "arbitrary" points; three of their signs were lost in the thesis's text, these are one reading.
  const std::vector<Eigen::Vector3d> arbitrary{{2.0, 0.0, -1.0}, {1.0, 0.0, 3.0}, {-2.0, 0.0, 2.0}, {-1.0, 0.0, -1.0}};
  const auto judge_coupled = [&](const CameraServoRun& run, CaseReport& c) {
    c.measured = {{"out_of_plane_over_planar", out_of_plane(run)}};
    c.criterion = "out-of-plane velocities (vz, wx, wy) peak > 1 % of the planar ones";
    c.reproduced = out_of_plane(run) > kCouplingShare;
  };
  const auto judge_planar = [&](const CameraServoRun& run, CaseReport& c) {
    c.measured = {{"out_of_plane_over_planar", out_of_plane(run)}};
    c.criterion = "no out-of-plane motion (< 1e-6 of the planar), converged";
    c.reproduced = out_of_plane(run) < kAbsentShare && converged(run);
  };
  cases.push_back(camera_case(out, csv, "symmetric-points",
                              "§3.6.3.2: with the points symmetric about the axes the motion stays in the plane "
                              "(the Fig. 3.20 reference)",
                              planar_case(appendix_c_points(), CameraServoModel::sphere_modified, false), judge_planar));
  cases.push_back(camera_case(out, csv, "shifted-points",
                              "Fig. 3.21: points moved along z: unwanted translation along z and rotation about x and y",
                              planar_case(shifted, CameraServoModel::sphere_modified, false), judge_coupled));
  cases.push_back(camera_case(out, csv, "arbitrary-points",
                              "Fig. 3.22: arbitrary non-symmetric points: unexpected camera motion",
                              planar_case(arbitrary, CameraServoModel::sphere_modified, false), judge_coupled));
  cases.push_back(camera_case(out, csv, "arbitrary-points-planar-matrix",
                              "Fig. 3.23 / eq. 3.37: constraining v to (vx, vy, wz) keeps the motion in the plane",
                              planar_case(arbitrary, CameraServoModel::sphere_modified_planar, false), judge_planar));
  cases.push_back(camera_case(out, csv, "arbitrary-points-made-symmetric",
                              "§3.6.3.2: non-symmetric points made symmetric through the homography behave as "
                              "symmetric ones",
                              planar_case(arbitrary, CameraServoModel::sphere_modified, true), judge_planar));

  // §3.6.4: the robot, the three laws and the switching scheme, on symmetric virtual features, from (2, 8, 0).
  const SphericalRobotScenario scenario;
  const geometry::Pose2 robot_start{-5.5, 2.0, 0.0};
  std::ofstream robot_csv = detail::open_for_writing(out.add("spherical_laws_robot.csv"));
  robot_csv << "method,t,x,y,theta,v,omega,step,error_norm\n";
  const std::array<std::pair<const char*, const char*>, 4> laws{{
      {"sibvs", "Fig. 3.25: with a constant linear velocity the final configuration differs from the desired one "
                "(nonholonomy)"},
      {"sibvs-scaled-error", "Fig. 3.26 / §3.6.5: scaling the error per feature gives flexibility, but one law "
                             "still does not end at the desired pose from an offset start"},
      {"sibvs-scaled-velocity", "Fig. 3.27 / §3.6.5: scaling the velocities likewise does not end at the desired "
                                "pose from an offset start"},
      {"switching", "Fig. 3.29: the switching scheme handles the nonholonomic constraint and ends at the desired "
                    "pose"},
  }};
  for (const auto& [method, observation] : laws) {
    const SphericalRobotRun run = simulate_spherical_robot(method, robot_start, scenario);
    CaseReport c{std::string("robot-") + method, observation, {}, "", false, std::string("robot_") + method + ".png"};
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
    plot_robot_run(out.add(c.plot), c.name + " from (-5.5, 2, 0): " + (c.reproduced ? "reproduced" : "NOT reproduced"),
                   run, scenario);
    for (const SphericalRobotSample& s : run.samples) {
      robot_csv << method << ",";
      detail::write_row(robot_csv, {s.t, s.pose.x, s.pose.y, s.pose.theta, s.command.linear, s.command.angular,
                                    static_cast<double>(s.step), s.error.norm()});
    }
    out.outcome.report_lines.push_back(verdict_line(c) + ": final error " + format(run.final_position_error_m) +
                                       " m, " + format(run.final_heading_error_deg) + " deg");
    cases.push_back(c);
  }
  finish(out, "spherical-laws", cases,
         {{"robot_start_goal_frame", {robot_start.x, robot_start.y, robot_start.theta}},
          {"linear_velocity_m_s", scenario.law_params.linear_velocity},
          {"gain", scenario.law_params.gain},
          {"lambda_theta_phi", {scenario.law_params.spherical.lambda_theta, scenario.law_params.spherical.lambda_phi}},
          {"lambda_v_w", {scenario.law_params.spherical.lambda_linear, scenario.law_params.spherical.lambda_angular}}});
  return out.outcome;
}

ExperimentOutcome run_spherical_switching_experiment(const std::filesystem::path& out_dir, int random_starts,
                                                     std::uint64_t seed) {
  detail::ensure_directory(out_dir);
  Outputs out{out_dir, {}};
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
      plot_robot_run(out.add("switching_" + r.start.label + ".png"), "switching scheme, " + r.start.label, r.run,
                     scenario);
    }
  }
  const control::SphericalSwitchingParams& p = scenario.switching;
  detail::write_json(out.add("summary.json"),
                     {{"experiment", "spherical-switching"},
                      {"random_starts", random_starts},
                      {"seed", seed},
                      {"parameters", {{"rotation_gain", p.rotation_gain},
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
                                     format(targets.max_position_error_m) + " m, " +
                                     format(targets.max_heading_error_deg) + " deg)");
  return out.outcome;
}

}  // namespace vsnav::experiments
