// The laser pipeline of THESIS §4 (steps 1–3, 5–7) on a room with three obstacles, as the targets
// state it: ≤ 20 µs per 682-beam URG-04LX scan and ≤ 30 µs per 1081-beam UTM-30LX scan on one core, no heap
// allocation per scan after warm-up (the `allocs/scan` counter), and the split-and-merge step against
// cv::approxPolyDP (OpenCV's Douglas–Peucker) on the same clusters; and the sense stage with the local obstacle
// memory against the obstacle model alone (target: at most twice its time, a ratio ≥ 0.5); and the obstacle tracker
// among people walking against the model alone (issue #23: ≤ 50 µs a scan, a ratio ≥ 0.5).
// Run: build/<preset>/bench/vsnav_laser_bench; the ratios follow the table.

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "laser/scan_scenes.hpp"
#include "ratio_reporter.hpp"
#include "support/allocation_counter.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/laser/local_obstacle_memory.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/laser/obstacle_tracker.hpp"
#include "vsnav/laser/polygonal_chain.hpp"

namespace {

using namespace vsnav;

// A 6 × 5.5 m room seen from near one wall, with a box, a turned box and a cylinder in front of the laser.
testutil::Scene room_with_three_obstacles() {
  testutil::Scene scene;
  scene.polyline({{-1.0, 3.0}, {4.5, 3.0}, {4.5, -2.5}, {-1.0, -2.5}});
  scene.box({2.0, 0.9}, 0.6, 0.4, 0.3).box({2.8, -1.0}, 0.5, 0.5, -0.5).circle({1.4, -0.2}, 0.2);
  return scene;
}

laser::LaserScan utm30lx_header() {
  laser::LaserScan scan;
  scan.angle_min = -geometry::deg_to_rad(135.0);
  scan.angle_increment = geometry::deg_to_rad(0.25);
  scan.range_min = 0.1;
  scan.range_max = 30.0;
  scan.ranges.assign(1081, 0.0);
  return scan;
}

void run_pipeline(benchmark::State& state, const laser::LaserScan& scan) {
  laser::ObstacleModel model;
  model.update(scan);  // warm-up: the buffers grow to this scene
  const long allocations_before = testutil::allocation_count();
  std::size_t obstacles = 0;
  for (auto _ : state) {
    obstacles = model.update(scan);
    benchmark::DoNotOptimize(obstacles);
  }
  const long allocations = testutil::allocation_count() - allocations_before;
  state.counters["obstacles"] = static_cast<double>(obstacles);
  state.counters["beams"] = static_cast<double>(scan.ranges.size());
  state.counters["allocs/scan"] = static_cast<double>(allocations) / static_cast<double>(state.iterations());
}

void BM_ObstaclePipeline_Urg04lx682Beams(benchmark::State& state) {
  run_pipeline(state, testutil::cast_scan(room_with_three_obstacles()));
}
BENCHMARK(BM_ObstaclePipeline_Urg04lx682Beams)->Unit(benchmark::kMicrosecond);

// The same room with 5 % salt-and-pepper and 5 % NaN returns (seeded): more, shorter segments to merge.
void BM_ObstaclePipeline_Urg04lx682BeamsNoisy(benchmark::State& state) {
  laser::LaserScan scan = testutil::cast_scan(room_with_three_obstacles());
  std::mt19937_64 rng(1);
  testutil::add_salt_pepper_and_nan(scan, 0.05, rng);
  run_pipeline(state, scan);
}
BENCHMARK(BM_ObstaclePipeline_Urg04lx682BeamsNoisy)->Unit(benchmark::kMicrosecond);

void BM_ObstaclePipeline_Utm30lx1081Beams(benchmark::State& state) {
  run_pipeline(state, testutil::cast_scan(room_with_three_obstacles(), utm30lx_header()));
}
BENCHMARK(BM_ObstaclePipeline_Utm30lx1081Beams)->Unit(benchmark::kMicrosecond);

// The room as the laser sees it from 40 poses of a drive along it and a turn on the spot, in the odometry frame.
struct Drive {
  std::vector<laser::LaserScan> scans;
  std::vector<geometry::Pose2> odom_T_laser;
};

Drive drive_through_room() {
  const testutil::Scene room = room_with_three_obstacles();
  Drive drive;
  for (int k = 0; k < 40; ++k) {
    const geometry::Pose2 pose{0.02 * k, 0.01 * k, 0.1 * k};
    drive.scans.push_back(testutil::cast_scan(testutil::seen_from(room, pose)));
    drive.scans.back().stamp = 0.1 * k;
    drive.odom_T_laser.push_back(pose);
  }
  return drive;
}

// The navigator's sense stage per scan: the obstacle model, and with `remember` the local obstacle memory fed
// with the model's points (laser::LocalObstacleMemory; the navigator's ObstacleSensing does the same).
void run_drive(benchmark::State& state, bool remember) {
  const Drive drive = drive_through_room();
  laser::ObstacleModel model;
  laser::LocalObstacleMemory memory;
  std::vector<Eigen::Vector2d> odom_points;
  std::size_t k = 0;
  double stamp_offset = 0.0;
  for (auto _ : state) {
    laser::LaserScan scan = drive.scans[k];
    scan.stamp += stamp_offset;
    model.update(scan);
    if (remember) {
      const Eigen::Matrix2d odom_R_laser = drive.odom_T_laser[k].rotation();
      odom_points.clear();
      for (const Eigen::Vector2d& point : model.clusters().all_points()) {
        odom_points.push_back(odom_R_laser * point + drive.odom_T_laser[k].translation());
      }
      memory.update(scan, drive.odom_T_laser[k], odom_points);
    }
    benchmark::DoNotOptimize(memory.points().data());
    if (++k == drive.scans.size()) {
      k = 0;
      stamp_offset += 4.0;
    }
  }
  state.counters["remembered"] = static_cast<double>(memory.points().size());
}

void BM_SenseScanWithMemory_Urg04lx682Beams(benchmark::State& state) { run_drive(state, true); }
BENCHMARK(BM_SenseScanWithMemory_Urg04lx682Beams)->Unit(benchmark::kMicrosecond);
void BM_SenseScanWithMemory_Urg04lx682Beams_Baseline_ModelOnly(benchmark::State& state) { run_drive(state, false); }
BENCHMARK(BM_SenseScanWithMemory_Urg04lx682Beams_Baseline_ModelOnly)->Unit(benchmark::kMicrosecond);

// The drive through the room with two people walking across it, 0.1 m a scan (1 m/s at 10 Hz).
Drive drive_among_people() {
  Drive drive;
  for (int k = 0; k < 40; ++k) {
    testutil::Scene room = room_with_three_obstacles();
    room.circle({3.6, -2.0 + 0.1 * k}, 0.25).circle({1.0 + 0.05 * k, 2.4 - 0.05 * k}, 0.22);
    const geometry::Pose2 pose{0.02 * k, 0.01 * k, 0.1 * k};
    drive.scans.push_back(testutil::cast_scan(testutil::seen_from(room, pose)));
    drive.scans.back().stamp = 0.1 * k;
    drive.odom_T_laser.push_back(pose);
  }
  return drive;
}

// Issue #23's cost: the obstacle model, and with `track` the tracker fed with its clusters and the scan, as the
// navigator runs it (free-space test, coasting; target: ≤ 50 µs per 682-beam scan, at most twice the model alone, a
// ratio ≥ 0.5).
void run_tracking(benchmark::State& state, bool track) {
  const Drive drive = drive_among_people();
  laser::ObstacleModel model;
  laser::ObstacleTracker tracker;
  std::size_t k = 0;
  double stamp_offset = 0.0;
  for (auto _ : state) {
    const laser::LaserScan& scan = drive.scans[k];
    model.update(scan);
    if (track) {
      tracker.update(scan.stamp + stamp_offset, model.clusters(), model.viewpoint(), drive.odom_T_laser[k], scan,
                     geometry::Pose2{});
    }
    benchmark::DoNotOptimize(tracker.tracks().data());
    if (++k == drive.scans.size()) {
      k = 0;
      stamp_offset += 4.0 + 1.0;  // past the last scan and every track's retirement
    }
  }
  state.counters["tracks"] = static_cast<double>(tracker.tracks().size());
}

void BM_TrackScan_Urg04lx682Beams(benchmark::State& state) { run_tracking(state, true); }
BENCHMARK(BM_TrackScan_Urg04lx682Beams)->Unit(benchmark::kMicrosecond);
void BM_TrackScan_Urg04lx682Beams_Baseline_ModelOnly(benchmark::State& state) { run_tracking(state, false); }
BENCHMARK(BM_TrackScan_Urg04lx682Beams_Baseline_ModelOnly)->Unit(benchmark::kMicrosecond);

// The clusters of the 682-beam room, as Eigen points for split_and_merge and as cv::Point2f for OpenCV.
struct Clusters {
  std::vector<std::vector<Eigen::Vector2d>> eigen;
  std::vector<std::vector<cv::Point2f>> opencv;
  std::size_t points = 0;
};

Clusters room_clusters() {
  laser::ObstacleModel model;
  model.update(testutil::cast_scan(room_with_three_obstacles()));
  Clusters clusters;
  for (std::size_t o = 0; o < model.size(); ++o) {
    const auto points = model.points(o);
    clusters.eigen.emplace_back(points.begin(), points.end());
    auto& cv_points = clusters.opencv.emplace_back();
    for (const Eigen::Vector2d& p : points) {
      cv_points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
    clusters.points += points.size();
  }
  return clusters;
}

void BM_SplitAndMerge(benchmark::State& state) {
  const Clusters clusters = room_clusters();
  const double threshold = laser::PolygonalChainParams{}.split_threshold;
  std::vector<std::size_t> vertices;
  for (auto _ : state) {
    for (const auto& cluster : clusters.eigen) {
      laser::split_and_merge(cluster, threshold, vertices);
      benchmark::DoNotOptimize(vertices.data());
    }
  }
  state.counters["points"] = static_cast<double>(clusters.points);
}
BENCHMARK(BM_SplitAndMerge)->Unit(benchmark::kMicrosecond);

void BM_SplitAndMerge_Baseline_OpenCvApproxPolyDP(benchmark::State& state) {
  const Clusters clusters = room_clusters();
  const double threshold = laser::PolygonalChainParams{}.split_threshold;
  std::vector<cv::Point2f> vertices;
  for (auto _ : state) {
    for (const auto& cluster : clusters.opencv) {
      cv::approxPolyDP(cluster, vertices, threshold, false);
      benchmark::DoNotOptimize(vertices.data());
    }
  }
  state.counters["points"] = static_cast<double>(clusters.points);
}
BENCHMARK(BM_SplitAndMerge_Baseline_OpenCvApproxPolyDP)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) { return vsnav::bench::run_benchmarks_with_ratios(argc, argv); }
