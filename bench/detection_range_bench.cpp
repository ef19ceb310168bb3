// Detection success against distance: the thesis's poster rendered by the simulator from 2 to 15 m, three
// bearings off its normal, two headings, three poster textures (tests/vision/poster_range_scene.hpp). For
// each detector configuration it prints a markdown table (docs/vision.md quotes it): the fraction of views
// where the poster was found with every corner within the tolerance, the worst corner error of those found,
// wrong detections, and the mean time per frame. The last tables say whether ESM, started from the true
// homography, keeps tracking the poster at each distance (what the tracker needs after a far detection);
// the true homography is divided by its h33 because EsmTracker::track reports a guess with h33 < 0 lost
// (the same homography up to scale; fit_full_homography returns unit Frobenius norm of either sign).

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "vision/poster_range_scene.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/homography_fit.hpp"
#include "vsnav/vision/landmark_detector.hpp"

namespace {

using vsnav::geometry::deg_to_rad;
using vsnav::testutil::PosterRangeScene;
using vsnav::testutil::PosterRangeView;
using vsnav::vision::DetectorParams;
using vsnav::vision::LandmarkDetector;

const std::vector<double> kDistances{2.0, 4.0, 6.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0};  // [m]
const std::vector<double> kBearingsDeg{0.0, 20.0, 40.0};
const std::vector<double> kHeadingOffsetsDeg{0.0, 12.0};
const std::vector<std::uint64_t> kPosterSeeds{11, 23, 37};
constexpr double kToleranceFraction = 0.08;  // [1] of the poster's image width: 2.2 px at 11 m, 8 px at 4 m
constexpr double kToleranceMinPx = 1.5;      // [px]

struct Cell {
  int views = 0;
  int correct = 0;
  int wrong = 0;
  double worst_error_px = 0.0;
  double seconds = 0.0;
};

double image_width_px(const vsnav::vision::Quad& corners) {
  return 0.5 * ((corners[1] - corners[0]).norm() + (corners[2] - corners[3]).norm());
}

void print_table(const std::string& title, const DetectorParams& params, const std::vector<PosterRangeScene>& scenes) {
  std::vector<std::vector<Cell>> cells(kDistances.size(), std::vector<Cell>(kBearingsDeg.size()));
  std::vector<double> widths(kDistances.size(), 0.0);
  for (const PosterRangeScene& scene : scenes) {
    LandmarkDetector detector(scene.reference(), scene.reference_corners(), params);
    for (std::size_t d = 0; d < kDistances.size(); ++d) {
      for (std::size_t b = 0; b < kBearingsDeg.size(); ++b) {
        for (const double offset : kHeadingOffsetsDeg) {
          const std::uint64_t noise_seed = 1 + d * 100 + b * 10 + static_cast<std::uint64_t>(offset);
          const PosterRangeView view =
              scene.view(kDistances[d], deg_to_rad(kBearingsDeg[b]), deg_to_rad(offset), noise_seed);
          if (!view.whole) {
            continue;
          }
          const double tolerance = std::max(kToleranceMinPx, kToleranceFraction * image_width_px(view.corners));
          if (b == 0) {
            widths[d] = image_width_px(view.corners);
          }
          const auto start = std::chrono::steady_clock::now();
          const auto found = detector.detect(view.image);
          Cell& cell = cells[d][b];
          cell.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          ++cell.views;
          if (found) {
            const double error = PosterRangeScene::corner_error(found->corners, view.corners);
            if (error <= tolerance) {
              ++cell.correct;
              cell.worst_error_px = std::max(cell.worst_error_px, error);
            } else {
              ++cell.wrong;
            }
          }
        }
      }
    }
  }
  std::printf("\n### %s\n\n| distance [m] | poster width [px] |", title.c_str());
  for (const double b : kBearingsDeg) {
    std::printf(" found at %.0f° (worst corner error) |", b);
  }
  std::printf(" wrong | ms/frame |\n| --- | --- |");
  for (std::size_t b = 0; b < kBearingsDeg.size(); ++b) {
    std::printf(" --- |");
  }
  std::printf(" --- | --- |\n");
  for (std::size_t d = 0; d < kDistances.size(); ++d) {
    std::printf("| %.0f | %.0f |", kDistances[d], widths[d]);
    int wrong = 0;
    int views = 0;
    double seconds = 0.0;
    for (const Cell& cell : cells[d]) {
      std::printf(" %d/%d (%.2f px) |", cell.correct, cell.views, cell.worst_error_px);
      wrong += cell.wrong;
      views += cell.views;
      seconds += cell.seconds;
    }
    std::printf(" %d | %.1f |\n", wrong, 1e3 * seconds / std::max(1, views));
  }
  std::fflush(stdout);
}

// What a frame costs when the poster is not in it (the detector runs on every such frame while the target
// is lost or not yet seen): the camera turned 40° away from it, and turned so that only another poster,
// 1.5 m beside it, is in view. Any detection is a false one.
void print_absent_table(const std::string& title, const DetectorParams& params) {
  std::printf("\n### No poster in view: %s\n\n| view | frames | false detections | ms/frame |\n| --- | --- | --- | --- |\n",
              title.c_str());
  for (const bool other_poster : {false, true}) {
    int frames = 0;
    int false_detections = 0;
    double seconds = 0.0;
    for (const std::uint64_t seed : kPosterSeeds) {
      const PosterRangeScene scene(seed, other_poster ? seed + 100 : 0);
      LandmarkDetector detector(scene.reference(), scene.reference_corners(), params);
      for (const double distance : {4.0, 8.0, 11.0, 14.0}) {
        // The other poster is 1.5 m to the right: turning right by its bearing + 24° keeps it in view and
        // the poster out.
        const double turn = other_poster ? -(std::atan2(1.5, distance) + deg_to_rad(24.0)) : deg_to_rad(40.0);
        const PosterRangeView view = scene.view(distance, 0.0, turn, 5 + seed);
        if (view.whole) {
          continue;
        }
        const auto start = std::chrono::steady_clock::now();
        false_detections += detector.detect(view.image).has_value() ? 1 : 0;
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++frames;
      }
    }
    std::printf("| %s | %d | %d | %.1f |\n", other_poster ? "another poster only" : "walls and floor", frames,
                false_detections, 1e3 * seconds / std::max(1, frames));
  }
  std::fflush(stdout);
}

// ESM (the tracker's default settings) started on the true homography of a noisy view: does its health
// check keep the poster at this distance?
void print_tracking_table(const std::string& title, const vsnav::vision::EsmParams& params,
                          const std::vector<PosterRangeScene>& scenes) {
  std::printf("\n### ESM tracking from the true homography (%s)\n\n| distance [m] | tracked | min ZNCC |\n"
              "| --- | --- | --- |\n", title.c_str());
  for (const double distance : kDistances) {
    int tracked = 0;
    int views = 0;
    double min_zncc = 1.0;
    for (const PosterRangeScene& scene : scenes) {
      vsnav::vision::EsmTracker esm(scene.reference(), scene.reference_corners(), params);
      for (const double bearing : kBearingsDeg) {
        const PosterRangeView view = scene.view(distance, deg_to_rad(bearing), 0.0, 7);
        if (!view.whole) {
          continue;
        }
        std::vector<vsnav::vision::PointMatch> matches;
        for (std::size_t i = 0; i < 4; ++i) {
          matches.push_back({scene.reference_corners()[i], view.corners[i]});
        }
        const auto truth = vsnav::vision::fit_full_homography(matches);
        if (!truth) {
          continue;
        }
        const auto result = esm.track(view.image, *truth / (*truth)(2, 2));
        ++views;
        tracked += result.status == vsnav::vision::TrackStatus::tracked ? 1 : 0;
        min_zncc = std::min(min_zncc, result.zncc);
      }
    }
    std::printf("| %.0f | %d/%d | %.2f |\n", distance, tracked, views, min_zncc);
  }
}

}  // namespace

int main() {
  std::vector<PosterRangeScene> scenes;
  for (const std::uint64_t seed : kPosterSeeds) {
    scenes.emplace_back(seed);
  }
  std::printf("Poster 0.558 × 0.735 m, reference at %.1f m, 640 × 480 camera with 60° field of view, noise σ = 2;\n"
              "%zu textures × %zu headings per cell; found = every corner within max(%.1f px, %.0f %% of the poster's "
              "width).\n",
              PosterRangeScene::kGoalDistance, kPosterSeeds.size(), kHeadingOffsetsDeg.size(), kToleranceMinPx,
              100.0 * kToleranceFraction);
  DetectorParams every_level;
  every_level.esm_min_level_size_px = 1e-3;
  every_level.far_search.enabled = false;
  print_table("Refinement on every ESM level whatever the poster's size (the detector before the range work)",
              every_level, scenes);
  DetectorParams features_only;
  features_only.far_search.enabled = false;
  print_table("Feature path, refined on the levels where the poster is >= 16 px, no far search", features_only, scenes);
  print_table("Feature path, then the far search (default)", DetectorParams{}, scenes);
  print_absent_table("feature path only", features_only);
  print_absent_table("feature path, then the far search (default)", DetectorParams{});
  print_tracking_table("tracker defaults: 3 levels", {}, scenes);
  vsnav::vision::EsmParams two_levels;
  two_levels.pyramid_levels = 2;
  print_tracking_table("2 pyramid levels", two_levels, scenes);
  return 0;
}
