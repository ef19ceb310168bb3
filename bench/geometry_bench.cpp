// Hot paths of the geometry module, each beside a named baseline measured in the same run:
//   decompose_homography  vs  cv::decomposeHomographyMat (OpenCV's Malis–Vargas decomposition)
//   CubicBSpline::project vs  brute-force sampling at 1 mm (what a naive controller would do)
// Run: build/<preset>/bench/vsnav_geometry_bench; the ratios follow the table.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <vector>

#include "ratio_reporter.hpp"
#include "vsnav/geometry/cubic_bspline.hpp"
#include "vsnav/geometry/homography.hpp"
#include "vsnav/geometry/se3.hpp"

namespace {

using namespace vsnav::geometry;

Eigen::Matrix3d example_homography() {
  return homography_from_motion(rotation_y(0.3), Eigen::Vector3d(0.4, 0.0, -1.2), Eigen::Vector3d(0.2, 0.0, 0.98).normalized(),
                                3.0);
}

void BM_DecomposeHomography(benchmark::State& state) {
  const Eigen::Matrix3d H = example_homography();
  for (auto _ : state) {
    benchmark::DoNotOptimize(decompose_homography(H));
  }
}
BENCHMARK(BM_DecomposeHomography);

void BM_DecomposeHomography_Baseline_OpenCvDecomposeHomographyMat(benchmark::State& state) {
  cv::Mat H;
  cv::eigen2cv(example_homography(), H);
  const cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
  std::vector<cv::Mat> rotations, translations, normals;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cv::decomposeHomographyMat(H, K, rotations, translations, normals));
  }
}
BENCHMARK(BM_DecomposeHomography_Baseline_OpenCvDecomposeHomographyMat);

// A boundary like one a laser scan of a box gives: 8 vertices over ~2.5 m.
CubicBSpline example_boundary() {
  const std::vector<Eigen::Vector2d> points{{0.0, 0.0}, {0.3, 0.1}, {0.6, 0.15}, {0.9, 0.15},
                                            {1.2, 0.1}, {1.4, 0.0}, {1.5, -0.3}, {1.5, -0.8}};
  return CubicBSpline(points);
}

void BM_SplineProject(benchmark::State& state) {
  const CubicBSpline spline = example_boundary();
  const Eigen::Vector2d query(0.7, 0.8);
  for (auto _ : state) {
    benchmark::DoNotOptimize(spline.project(query));
  }
}
BENCHMARK(BM_SplineProject);

void BM_SplineProject_Baseline_SamplingAt1mm(benchmark::State& state) {
  const CubicBSpline spline = example_boundary();
  const Eigen::Vector2d query(0.7, 0.8);
  const int samples = static_cast<int>(std::ceil(spline.length() / 1e-3));
  for (auto _ : state) {
    double best = 1e300;
    for (int k = 0; k <= samples; ++k) {
      best = std::min(best, (spline.point(spline.max_parameter() * k / samples) - query).squaredNorm());
    }
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_SplineProject_Baseline_SamplingAt1mm);

}  // namespace

int main(int argc, char** argv) { return vsnav::bench::run_benchmarks_with_ratios(argc, argv); }
