// The tracker on the simulator's rendered views near a goal, against the ground truth of the poster's corners.

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/indoor_scenarios.hpp"
#include "vsnav/sim/simulation.hpp"
#include "vsnav/vision/landmark_tracker.hpp"

namespace {

using vsnav::geometry::Pose2;

// The true corners [px] of the scenario's poster seen with the robot at `pose`.
vsnav::vision::Quad true_corners(vsnav::sim::Scenario scenario, const Pose2& pose) {
  scenario.robot.start = pose;
  const vsnav::sim::GroundTruth truth = vsnav::sim::Simulation(scenario, 1).ground_truth();
  vsnav::vision::Quad corners;
  for (std::size_t i = 0; i < 4; ++i) {
    corners[i] = *truth.landmark_corners[i];
  }
  return corners;
}

// [px] the mean distance of the tracked corners from the truth over views 2 to 30 cm behind the goal, 1 cm beside
// it and turned by 0.3° to 3°, each found by a new tracker (detection, its ESM refinement, the fine one).
double mean_corner_error(const vsnav::vision::LandmarkTrackerParams& params) {
  const vsnav::sim::Scenario scenario = vsnav::sim::generate_random_scenario(1021);  // a goal 2.65 m from the poster
  const vsnav::sim::Simulation simulation(scenario, 1);
  const Pose2 goal = scenario.mission.goal;
  const cv::Mat reference = simulation.render_view(goal);
  const vsnav::vision::Quad reference_corners = true_corners(scenario, goal);
  // (behind [m], beside [m], turned [deg]) in the goal frame.
  const double offsets[][3] = {{0.02, 0.0, 0.0}, {0.05, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.3, 0.0, 0.0},
                               {0.0, 0.01, 0.0}, {0.0, 0.0, 0.3}, {0.0, 0.0, 1.0}, {0.0, 0.0, 3.0}};
  double error = 0.0;
  int corners = 0;
  for (const auto& [behind, beside, turned] : offsets) {
    const Pose2 pose = goal * Pose2{-behind, beside, vsnav::geometry::deg_to_rad(turned)};
    vsnav::vision::LandmarkTracker tracker(reference, reference_corners, params);
    const vsnav::vision::LandmarkObservation seen = tracker.update(simulation.render_view(pose));
    EXPECT_NE(seen.status, vsnav::vision::LandmarkStatus::lost);
    const vsnav::vision::Quad truth = true_corners(scenario, pose);
    for (std::size_t i = 0; i < 4; ++i) {
      error += (seen.corners[i] - truth[i]).norm();
      ++corners;
    }
  }
  return error / corners;
}

TEST(LandmarkTrackerOnRenderedViews, TheFineRefinementNearTheReferenceSizeRemovesMostOfTheSparseGridsBias) {
  vsnav::vision::LandmarkTrackerParams coarse;
  coarse.fine_refinement = false;
  const double coarse_error = mean_corner_error(coarse);
  const double fine_error = mean_corner_error({});
  EXPECT_GT(coarse_error, 0.06);  // esm.sampling_step 2: about 0.1 px, 2 cm sideways at this goal
  EXPECT_LT(fine_error, 0.5 * coarse_error);
  EXPECT_LT(fine_error, 0.04);
}

}  // namespace
