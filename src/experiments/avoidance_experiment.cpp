#include "vsnav/experiments/avoidance_experiment.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "output_files.hpp"
#include "vsnav/geometry/cubic_bspline.hpp"
#include "vsnav/report/plot.hpp"

namespace vsnav::experiments {

namespace {

constexpr double kClearanceTolerance = 0.02;  // [m] the "≥ d₀ − 2 cm"
constexpr double kLineTolerance = 0.02;       // [m] "back on the line |x| < 2 cm"
constexpr double kLambdaStep = 0.05;          // [1] "λ never jumps by more than 0.05 in one step"

std::vector<Eigen::Vector2d> circle_points(double radius, double gap_centre_deg, double gap_deg, int count) {
  // Points on the circle except for a gap (the side the laser does not see, away from the robot).
  std::vector<Eigen::Vector2d> points;
  const double first = gap_centre_deg + 0.5 * gap_deg;
  const double span = 360.0 - gap_deg;
  for (int i = 0; i < count; ++i) {
    const double angle = (first + span * i / (count - 1)) * 3.14159265358979323846 / 180.0;
    points.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  return points;
}

void write_csv(const std::filesystem::path& path, const AvoidanceRun& run) {
  std::ofstream csv = detail::open_for_writing(path);
  csv << "t,x,y,theta,line_delta,line_alpha,line_chi,envelope_delta,envelope_alpha,envelope_chi,"
         "obstacle_distance,clearance,lambda,escaped,v_go,omega_go,v_co,omega_co,v,omega\n";
  for (const AvoidanceSample& s : run.samples) {
    detail::write_row(csv, {s.t, s.pose.x, s.pose.y, s.pose.theta, s.line.lateral_distance, s.line.heading_error,
                            s.line.curvature, s.envelope.lateral_distance, s.envelope.heading_error,
                            s.envelope.curvature, s.obstacle_distance, s.clearance, s.lambda, s.escaped ? 1.0 : 0.0,
                            s.goal.linear, s.goal.angular, s.avoidance.linear, s.avoidance.angular, s.applied.linear,
                            s.applied.angular});
  }
}

// The boundary and its envelopes at d₀ and d₊ on the robot's side, sampled for drawing.
struct BoundaryDrawing {
  std::vector<Eigen::Vector2d> boundary;
  std::vector<Eigen::Vector2d> envelope0;
  std::vector<Eigen::Vector2d> envelope_plus;
};

BoundaryDrawing draw_boundary(const AvoidanceScenario& scenario) {
  const geometry::CubicBSpline spline(scenario.boundary_points);
  const double side = spline.project(scenario.start.translation()).signed_distance >= 0.0 ? 1.0 : -1.0;
  BoundaryDrawing drawing;
  const int samples = 400;
  for (int i = 0; i <= samples; ++i) {
    const double u = spline.max_parameter() * i / samples;
    const Eigen::Vector2d p = spline.point(u);
    const double angle = spline.tangent_angle(u);
    const Eigen::Vector2d left(-std::sin(angle), std::cos(angle));
    drawing.boundary.push_back(p);
    drawing.envelope0.push_back(p + side * scenario.envelopes.d0 * left);
    drawing.envelope_plus.push_back(p + side * scenario.envelopes.d_plus * left);
  }
  return drawing;
}

void write_plot(const std::filesystem::path& path, const AvoidanceScenario& scenario, const AvoidanceRun& run,
                const std::string& title) {
  std::vector<double> t, x, y, line_alpha, line_delta, line_chi, env_alpha, env_delta, env_chi, lambda, omega, omega_go,
      omega_co;
  for (const AvoidanceSample& s : run.samples) {
    t.push_back(s.t);
    x.push_back(s.pose.x);
    y.push_back(s.pose.y);
    line_alpha.push_back(s.line.heading_error);
    line_delta.push_back(s.line.lateral_distance);
    line_chi.push_back(s.line.curvature);
    // The envelope errors only mean something while an avoidance is under way.
    const bool avoiding = s.lambda > 0.0 || s.obstacle_distance < scenario.envelopes.d_plus;
    const double nan = std::nan("");
    env_alpha.push_back(avoiding ? s.envelope.heading_error : nan);
    env_delta.push_back(avoiding ? s.envelope.lateral_distance : nan);
    env_chi.push_back(avoiding ? s.envelope.curvature : nan);
    lambda.push_back(s.lambda);
    omega.push_back(s.applied.angular);
    omega_go.push_back(s.goal.angular);
    omega_co.push_back(avoiding ? s.avoidance.angular : nan);
  }
  const BoundaryDrawing drawing = draw_boundary(scenario);
  report::Figure figure(2, 3, 1500, 900);
  figure.title(title);
  const report::LineStyle goal_style{report::palette(0), 1.5, report::Dash::solid, "goal task (line)"};
  const report::LineStyle avoid_style{report::palette(1), 1.5, report::Dash::solid, "avoidance (envelope)"};

  report::Axes& map = figure.axes(0, 0);
  map.title("(a) trajectory").xlabel("x [m]").ylabel("y [m]").equal_aspect().legend(report::LegendPlace::upper_left);
  map.x_limits(-5.0, 5.0).y_limits(-4.0, 8.0);
  map.polygon(drawing.boundary, {report::colors::grey.with_alpha(0.4), report::colors::black, 1.5, "obstacle"});
  map.line(drawing.envelope0, {report::palette(1), 1.0, report::Dash::dashed, "envelope d0"});
  map.line(drawing.envelope_plus, {report::palette(2), 1.0, report::Dash::dotted, "envelope d+"});
  map.vertical_line(scenario.line_point.x(), {report::colors::grey, 1.0, report::Dash::dashed, "line x = 0"});
  map.line(x, y, {report::palette(3), 2.0, report::Dash::solid, "robot"});

  figure.axes(0, 1).title("(b) heading error alpha").xlabel("t [s]").ylabel("alpha [rad]").legend()
      .line(t, line_alpha, goal_style).line(t, env_alpha, avoid_style);
  figure.axes(0, 2).title("(c) lateral error delta").xlabel("t [s]").ylabel("delta [m]").legend()
      .line(t, line_delta, goal_style).line(t, env_delta, avoid_style);
  figure.axes(1, 0).title("(d) curvature chi").xlabel("t [s]").ylabel("chi [1/m]").legend()
      .line(t, line_chi, goal_style).line(t, env_chi, avoid_style);
  figure.axes(1, 1).title("(e) lambda").xlabel("t [s]").ylabel("lambda").y_limits(-0.05, 1.05)
      .line(t, lambda, {report::palette(4), 1.5, report::Dash::solid, ""});
  figure.axes(1, 2).title("(f) angular velocity").xlabel("t [s]").ylabel("omega [rad/s]").legend()
      .line(t, omega_go, {report::palette(0), 1.0, report::Dash::dashed, "omega_go"})
      .line(t, omega_co, {report::palette(1), 1.0, report::Dash::dashed, "omega_co"})
      .line(t, omega, {report::colors::black, 1.5, report::Dash::solid, "applied"});
  figure.save(path);
}

nlohmann::json parameters_json(const AvoidanceScenario& s) {
  nlohmann::json boundary = nlohmann::json::array();
  for (const Eigen::Vector2d& p : s.boundary_points) {
    boundary.push_back({p.x(), p.y()});
  }
  return {{"line_point", {s.line_point.x(), s.line_point.y()}},
          {"line_direction", {s.line_direction.x(), s.line_direction.y()}},
          {"boundary_points", boundary},
          {"start", {s.start.x, s.start.y, s.start.theta}},
          {"linear_velocity_m_s", s.linear_velocity},
          {"sample_time_s", s.sample_time},
          {"duration_s", s.duration},
          {"robot_radius_m", s.robot_radius},
          {"d0_m", s.envelopes.d0},
          {"d_plus_m", s.envelopes.d_plus},
          {"line_gain_k", s.line_gains.k},
          {"envelope_gain_k", s.envelope_gains.k},
          {"release_step", s.release_step},
          {"potential_field", {{"k1", s.potential_field.k1}, {"k2", s.potential_field.k2},
                               {"k_linear", s.potential_field.k_linear}, {"k_angular", s.potential_field.k_angular},
                               {"control_point_offset_m", s.potential_field.control_point_offset}}},
          {"max_angular_speed_rad_s", s.limits.max_angular_speed},
          {"max_angular_acceleration_rad_s2", s.limits.max_angular_acceleration}};
}

std::string pass(bool ok) { return ok ? "PASS" : "FAIL"; }

}  // namespace

bool AvoidanceTargets::all_required() const {
  return no_contact && clearance && back_on_line && (mode == control::SwitchingMode::direct || smooth_lambda);
}

AvoidanceTargets check_targets(const AvoidanceScenario& scenario, const AvoidanceSummary& summary) {
  AvoidanceTargets targets;
  targets.mode = scenario.switching;
  targets.no_contact = !summary.collided;
  targets.clearance = summary.min_clearance_m >= scenario.envelopes.d0 - kClearanceTolerance;
  targets.back_on_line = summary.went_round && summary.final_lateral_error_m < kLineTolerance;
  targets.smooth_lambda = summary.max_lambda_step <= kLambdaStep;
  return targets;
}

AvoidanceScenario thesis_avoidance_scenario(AvoidanceMethod method, control::SwitchingMode mode) {
  AvoidanceScenario scenario;
  scenario.method = method;
  scenario.switching = mode;
  if (method == AvoidanceMethod::potential_field) {
    // Fig. 2.18: a circle on the line, radius 1 m like the square of Fig. 2.16; its far side (facing +y,
    // away from the robot) is left out, as a laser would not see it.
    scenario.boundary_points = circle_points(1.0, 90.0, 40.0, 18);
  }
  return scenario;
}

ExperimentOutcome run_avoidance_experiment(AvoidanceMethod method, const std::filesystem::path& out_dir) {
  detail::ensure_directory(out_dir);
  const bool pfm = method == AvoidanceMethod::potential_field;
  const std::string name = pfm ? "avoidance-potential-field" : "avoidance-path-following";
  ExperimentOutcome outcome;
  outcome.targets_met = true;
  nlohmann::json summary{{"experiment", name},
                         {"thesis_figure", pfm ? "2.18" : "2.16"},
                         {"targets", {{"no_contact", "clearance >= robot radius"},
                                      {"clearance", "min_clearance_m >= d0 - 0.02"},
                                      {"back_on_line", "final_lateral_error_m < 0.02, past the obstacle"},
                                      {"smooth_lambda", "max_lambda_step <= 0.05 (smooth switching only)"}}}};
  for (const control::SwitchingMode mode : {control::SwitchingMode::direct, control::SwitchingMode::smooth}) {
    const AvoidanceScenario scenario = thesis_avoidance_scenario(method, mode);
    const AvoidanceRun run = simulate_avoidance(scenario);
    const AvoidanceTargets targets = check_targets(scenario, run.summary);
    const std::string mode_name(control::name_of(mode));
    const std::filesystem::path csv = out_dir / ("avoidance_" + mode_name + ".csv");
    const std::filesystem::path png = out_dir / ("avoidance_" + mode_name + ".png");
    write_csv(csv, run);
    write_plot(png, scenario, run,
               std::string(pfm ? "Potential field (Fig. 2.18)" : "Envelope following (Fig. 2.16)") + ", " + mode_name +
                   " switching");
    outcome.files.push_back(csv);
    outcome.files.push_back(png);
    const AvoidanceSummary& s = run.summary;
    summary["parameters"] = parameters_json(scenario);
    summary[mode_name] = {{"min_clearance_m", s.min_clearance_m},
                          {"final_lateral_error_m", s.final_lateral_error_m},
                          {"max_abs_omega", s.max_abs_omega},
                          {"max_lambda_step", s.max_lambda_step},
                          {"collided", s.collided},
                          {"went_round", s.went_round},
                          {"direction", s.direction},
                          {"targets", {{"no_contact", targets.no_contact},
                                       {"clearance", targets.clearance},
                                       {"back_on_line", targets.back_on_line},
                                       {"smooth_lambda", targets.smooth_lambda}}},
                          {"targets_met", targets.all_required()}};
    outcome.targets_met = outcome.targets_met && targets.all_required();
    std::ostringstream line;
    line.precision(3);
    line << mode_name << " switching: min clearance " << s.min_clearance_m << " m (" << pass(targets.clearance)
         << " >= d0 - 2 cm = " << scenario.envelopes.d0 - kClearanceTolerance << "), contact "
         << (s.collided ? "yes" : "no") << " (" << pass(targets.no_contact) << "), final |x| "
         << s.final_lateral_error_m << " m (" << pass(targets.back_on_line) << "), max lambda step "
         << s.max_lambda_step << " ("
         << (mode == control::SwitchingMode::smooth ? pass(targets.smooth_lambda) : std::string("n/a for direct"))
         << "), max |omega| " << s.max_abs_omega << " rad/s, went " << s.direction;
    outcome.report_lines.push_back(line.str());
  }
  summary["targets_met"] = outcome.targets_met;
  const std::filesystem::path json = out_dir / "summary.json";
  detail::write_json(json, summary);
  outcome.files.push_back(json);
  return outcome;
}

}  // namespace vsnav::experiments
