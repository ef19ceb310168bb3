#include "vsnav_ros/tick_drawing.hpp"

#include <optional>

#include "vsnav/control/unicycle.hpp"
#include "vsnav/error.hpp"
#include "vsnav/geometry/cubic_bspline.hpp"
#include "vsnav/laser/obstacle_boundary.hpp"
#include "vsnav/navigation/navigator_config.hpp"

namespace vsnav::ros_adapter {

namespace {

constexpr int kSamplesPerSegment = 12;

// The curve of the de Boor points B₀ … B_n (THESIS §4 step 7) passes through S₀ = B₀, S_n = B_n and
// S_i = (B_{i−1} + 4B_i + B_{i+1})/6: it is the B-spline through those points.
std::optional<geometry::CubicBSpline> boundary_spline(const std::vector<Eigen::Vector2d>& b) {
  const std::size_t n = b.size();
  if (n < 2) {
    return std::nullopt;
  }
  std::vector<Eigen::Vector2d> s(n);
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = i == 0 || i == n - 1 ? b[i] : Eigen::Vector2d((b[i - 1] + 4.0 * b[i] + b[i + 1]) / 6.0);
  }
  try {
    return geometry::CubicBSpline(s);
  } catch (const InputError&) {
    return std::nullopt;  // every point in one place: nothing to draw
  }
}

}  // namespace

DrawingSettings drawing_settings(const navigation::NavigatorConfig& config) {
  return {config.avoidance.envelopes.d0, config.avoidance.envelopes.d_plus, config.safety.prediction.horizon,
          config.safety.prediction.control_period};
}

TickDrawing tick_drawing(const navigation::TickReport& tick, const DrawingSettings& settings) {
  TickDrawing drawing;
  for (const std::vector<Eigen::Vector2d>& de_boor : tick.obstacle_boundaries) {
    Polyline boundary;
    Polyline inner;
    Polyline outer;
    if (const std::optional<geometry::CubicBSpline> spline = boundary_spline(de_boor)) {
      const int samples = static_cast<int>(spline->segment_count()) * kSamplesPerSegment;
      for (int k = 0; k <= samples; ++k) {
        boundary.push_back(spline->point(spline->max_parameter() * k / samples));
      }
      inner = laser::envelope_polyline(*spline, settings.d0);
      outer = laser::envelope_polyline(*spline, settings.d_plus);
    }
    drawing.boundaries.push_back(std::move(boundary));
    drawing.inner_envelopes.push_back(std::move(inner));
    drawing.outer_envelopes.push_back(std::move(outer));
  }
  geometry::Pose2 tick_T_robot;
  drawing.predicted_path.push_back(tick_T_robot.translation());
  for (double t = 0.0; t < settings.horizon - 1e-9; t += settings.period) {
    tick_T_robot = geometry::integrate_unicycle(tick_T_robot, tick.command, settings.period);
    drawing.predicted_path.push_back(tick_T_robot.translation());
  }
  return drawing;
}

void draw_key_views(TickDrawing& drawing, const std::vector<geometry::Pose2>& odom_T_keys,
                    const navigation::TickReport& tick) {
  const geometry::Pose2 robot_T_odom = tick.odom_T_robot.inverse();
  drawing.key_views.clear();
  for (const geometry::Pose2& odom_T_key : odom_T_keys) {
    drawing.key_views.push_back(robot_T_odom * odom_T_key);
  }
  drawing.leg = tick.leg;
}

}  // namespace vsnav::ros_adapter
