// Stereo visual odometry (THESIS Appendix B.6), each beside a named baseline measured in the same run:
//   estimate_stereo_motion (3-point RANSAC + Gauss–Newton on both current images; 300 circle matches, 30 %
//   outliers, σ = 0.5 px)
//       vs  cv::solvePnPRansac on the same points triangulated from the previous pair and their current-left
//           pixels (the textbook pose step: P3P samples, LM refinement, one image)
//   StereoOdometry::update on rendered 640 × 480 pairs of a drive (features in both images, matching along
//   rows and in time, circle matching, pose)
//       vs  the feature extraction of the same two images alone (the floor under a frame's time)
// Counters: rot_err_deg and trans_err_mm are the mean errors of the pose steps on their scenes.
// Run: build/<preset>/bench/vsnav_stereo_bench; the ratios follow the table.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>  // after Eigen's headers, as it requires
#include <vector>

#include "ratio_reporter.hpp"
#include "vision/stereo_room.hpp"
#include "vision/stereo_scene.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"
#include "vsnav/vision/stereo_odometry.hpp"

namespace {

using namespace vsnav;

struct PoseScene {
  Eigen::Isometry3d truth;
  testutil::PlantedStereoScene planted;
};

const std::vector<PoseScene>& pose_scenes() {
  static const std::vector<PoseScene> scenes = [] {
    const vision::StereoRig rig = testutil::simulator_stereo_rig();
    testutil::Rng rng(17);
    std::vector<PoseScene> s;
    for (int i = 0; i < 16; ++i) {
      const Eigen::Isometry3d truth =
          testutil::random_camera_motion(rng, geometry::deg_to_rad(10.0), rig.baseline(), 4.0 * rig.baseline());
      s.push_back({truth, testutil::planted_stereo_scene(rig, truth, 300, 0.3, 0.5, rng)});
    }
    return s;
  }();
  return scenes;
}

void record_errors(benchmark::State& state, double rotation_sum, double translation_sum, int count) {
  state.counters["rot_err_deg"] = geometry::rad_to_deg(rotation_sum / count);
  state.counters["trans_err_mm"] = 1000.0 * translation_sum / count;
}

void BM_StereoPoseStep(benchmark::State& state) {
  const vision::StereoRig rig = testutil::simulator_stereo_rig();
  std::mt19937_64 rng(1);
  vision::StereoMotionScratch scratch;
  double rotation_sum = 0.0;
  double translation_sum = 0.0;
  int count = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const PoseScene& scene = pose_scenes()[k++ % pose_scenes().size()];
    const auto motion = vision::estimate_stereo_motion(scene.planted.correspondences, rig, {}, rng, scratch);
    benchmark::DoNotOptimize(motion);
    if (motion) {
      rotation_sum += testutil::rotation_error(scene.truth, motion->prev_T_cur);
      translation_sum += (scene.truth.translation() - motion->prev_T_cur.translation()).norm();
      ++count;
    }
  }
  record_errors(state, rotation_sum, translation_sum, std::max(count, 1));
}
BENCHMARK(BM_StereoPoseStep)->Unit(benchmark::kMicrosecond);

void BM_StereoPoseStep_Baseline_SolvePnPRansac(benchmark::State& state) {
  const vision::StereoRig rig = testutil::simulator_stereo_rig();
  cv::Mat K;
  cv::eigen2cv(rig.left().K(), K);
  // The inputs OpenCV takes, prepared outside the timing: triangulated previous points, current-left pixels.
  std::vector<std::vector<cv::Point3d>> object_points;
  std::vector<std::vector<cv::Point2d>> image_points;
  for (const PoseScene& scene : pose_scenes()) {
    auto& objects = object_points.emplace_back();
    auto& images = image_points.emplace_back();
    for (const vision::StereoCorrespondence& c : scene.planted.correspondences) {
      if (const auto p = rig.triangulate(c.prev_left, c.prev_right)) {
        objects.emplace_back(p->x(), p->y(), p->z());
        images.emplace_back(c.cur_left.x(), c.cur_left.y());
      }
    }
  }
  const vision::StereoRansacParams params;
  double rotation_sum = 0.0;
  double translation_sum = 0.0;
  int count = 0;
  std::size_t k = 0;
  cv::Mat rvec;
  cv::Mat tvec;
  std::vector<int> inliers;
  for (auto _ : state) {
    const std::size_t i = k++ % pose_scenes().size();
    const bool found = cv::solvePnPRansac(object_points[i], image_points[i], K, cv::noArray(), rvec, tvec, false,
                                          params.max_iterations, static_cast<float>(params.inlier_threshold_px),
                                          params.confidence, inliers, cv::SOLVEPNP_P3P);
    benchmark::DoNotOptimize(found);
    if (found) {
      cv::Mat rotation;
      cv::Rodrigues(rvec, rotation);
      Eigen::Matrix3d cur_R_prev;
      Eigen::Vector3d cur_t_prev;
      cv::cv2eigen(rotation, cur_R_prev);
      cv::cv2eigen(tvec, cur_t_prev);
      const Eigen::Isometry3d prev_T_cur = geometry::make_isometry(cur_R_prev, cur_t_prev).inverse();
      rotation_sum += testutil::rotation_error(pose_scenes()[i].truth, prev_T_cur);
      translation_sum += (pose_scenes()[i].truth.translation() - prev_T_cur.translation()).norm();
      ++count;
    }
  }
  record_errors(state, rotation_sum, translation_sum, std::max(count, 1));
}
BENCHMARK(BM_StereoPoseStep_Baseline_SolvePnPRansac)->Unit(benchmark::kMicrosecond);

// 40 stereo pairs of a drive across the thesis room at 0.3 m/s, rendered once.
struct RenderedDrive {
  vision::StereoRig rig;
  std::vector<cv::Mat> left;
  std::vector<cv::Mat> right;
};

const RenderedDrive& rendered_drive() {
  static const RenderedDrive drive = [] {
    sim::Scenario scenario = testutil::stereo_room(testutil::RoomFurniture::box);
    scenario.robot.start = {1.0, 1.5, vsnav::geometry::deg_to_rad(-10.0)};
    RenderedDrive d{{scenario.sensors.camera.pinhole(), scenario.sensors.stereo->baseline}, {}, {}};
    sim::Simulation simulation(scenario, 1);
    const double period = 1.0 / scenario.sensors.camera.rate_hz;
    while (d.left.size() < 40) {
      const auto readings = simulation.step({0.3, 0.1}, period);
      if (readings.image && readings.right_image) {
        d.left.push_back(*readings.image);
        d.right.push_back(*readings.right_image);
      }
    }
    return d;
  }();
  return drive;
}

void BM_StereoOdometryFrame(benchmark::State& state) {
  const RenderedDrive& drive = rendered_drive();
  vision::StereoOdometry odometry(drive.rig);
  std::size_t k = 0;
  int failures = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % drive.left.size();
    if (i == 0) {
      odometry.reset();  // the drive starts again: the jump back is no motion to measure
    }
    const auto motion = odometry.update(drive.left[i], drive.right[i]);
    benchmark::DoNotOptimize(motion);
    failures += (i > 0 && !motion) ? 1 : 0;
  }
  state.counters["failures"] = failures;
}
BENCHMARK(BM_StereoOdometryFrame)->Unit(benchmark::kMillisecond);

void BM_StereoOdometryFrame_Baseline_FeatureExtraction(benchmark::State& state) {
  const RenderedDrive& drive = rendered_drive();
  const vision::StereoOdometryParams params;
  const auto extractor =
      vision::make_feature_extractor(params.features, vision::FeatureParams{.max_features = params.max_features});
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % drive.left.size();
    const vision::Features left = extractor->extract(drive.left[i]);
    const vision::Features right = extractor->extract(drive.right[i]);
    benchmark::DoNotOptimize(left.keypoints.data());
    benchmark::DoNotOptimize(right.keypoints.data());
  }
}
BENCHMARK(BM_StereoOdometryFrame_Baseline_FeatureExtraction)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) { return vsnav::bench::run_benchmarks_with_ratios(argc, argv); }
