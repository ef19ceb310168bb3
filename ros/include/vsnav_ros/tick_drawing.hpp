#pragma once

// What the rviz markers and the bag draw of a tick, as polylines in the tick's robot frame: each obstacle's
// boundary B-spline (THESIS §4 step 7) with its envelopes ξ₀ and ξ₊ (THESIS §5), and the path the robot follows
// under the tick's command. Computed by C++20 code (geometry, laser) for the C++17 message code
// (message_conversions.hpp), so this header is C++17 too.

#include <Eigen/Core>
#include <vector>

#include "vsnav/geometry/pose2.hpp"
#include "vsnav/navigation/tick_report.hpp"

namespace vsnav::navigation {
struct NavigatorConfig;
}

namespace vsnav::ros_adapter {

struct DrawingSettings {
  double d0 = 0.6;       //!< [m] envelope ξ₀ (avoidance.envelopes.d0)
  double d_plus = 1.1;   //!< [m] envelope ξ₊ (avoidance.envelopes.d_plus)
  double horizon = 4.0;  //!< [s] of the predicted path (safety.prediction.horizon)
  double period = 0.1;   //!< [s] its integration step (safety.prediction.control_period)
};

/// The settings of a navigator's configuration.
DrawingSettings drawing_settings(const navigation::NavigatorConfig& config);

using Polyline = std::vector<Eigen::Vector2d>;

struct TickDrawing {
  std::vector<Polyline> boundaries;       //!< [m] per obstacle of TickReport::obstacle_boundaries (empty: degenerate)
  std::vector<Polyline> inner_envelopes;  //!< [m] ξ₀ of each, same index
  std::vector<Polyline> outer_envelopes;  //!< [m] ξ₊ of each, same index
  Polyline predicted_path;                //!< [m] from the robot, the command held over the horizon
  /// A route's taught key views in the tick's robot frame (the route's relative poses from where the mission
  /// began, by odometry), in order; empty for a mission to one goal
  std::vector<geometry::Pose2> key_views;
  std::size_t leg = 0;  //!< the key view driven to
};

TickDrawing tick_drawing(const navigation::TickReport& tick, const DrawingSettings& settings);

/// `drawing` with a route's key views: `odom_T_keys` (odometry frame) seen from the tick's robot.
void draw_key_views(TickDrawing& drawing, const std::vector<geometry::Pose2>& odom_T_keys,
                    const navigation::TickReport& tick);

}  // namespace vsnav::ros_adapter
