// vsnav homography REF CUR [--model planar|planar-refit|full] [--features NAME] [--json]
// The pixel homography from REF to CUR, the four corners of REF mapped into CUR, the inliers, RANSAC's
// iterations and the time taken.

#include <CLI/CLI.hpp>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "vsnav/geometry/angle.hpp"
#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/homography_accuracy.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav/vision/image_pair_homography.hpp"
#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::cli {
namespace {

struct HomographyOptions {
  std::string ref_path;
  std::string cur_path;
  std::string model = "full";
  std::string features = "sift";
  std::string matcher = "brute-force";
  double ratio = 0.8;
  double threshold_px = 3.0;
  double hfov_deg = 60.0;
  double tilt_deg = 0.0;
  std::uint64_t seed = 1;
  bool json = false;
  bool no_esm = false;
  std::string truth_path;
};

std::string join(const std::vector<std::string>& names) {
  std::string all;
  for (const std::string& n : names) {
    all += (all.empty() ? "" : ", ") + n;
  }
  return all;
}

int run_homography(const HomographyOptions& o) {
  const cv::Mat ref = vision::load_grey_image(o.ref_path);
  const cv::Mat cur = vision::load_grey_image(o.cur_path);
  const std::optional<Eigen::Matrix3d> truth =
      o.truth_path.empty() ? std::nullopt : std::optional<Eigen::Matrix3d>(vision::load_homography(o.truth_path));
  vision::ImagePairParams params;
  params.features = o.features;
  params.matching.matcher = vision::matcher_kind_from_string(o.matcher);
  params.matching.ratio = o.ratio;
  params.ransac.model = vision::homography_model_from_string(o.model);
  params.ransac.inlier_threshold_px = o.threshold_px;
  params.seed = o.seed;
  params.refine_with_esm = !o.no_esm;
  // Square pixels, principal point at the centre, the given field of view: what the planar models need.
  const auto camera_model = geometry::PinholeCamera::from_horizontal_fov(ref.cols, ref.rows, geometry::deg_to_rad(o.hfov_deg));
  const vision::PlanarCamera camera{camera_model.K(), geometry::deg_to_rad(o.tilt_deg)};

  const auto start = std::chrono::steady_clock::now();
  const vision::ImagePairHomography result = vision::estimate_image_pair_homography(ref, cur, params, camera);
  const double time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  if (!result.estimate) {
    std::cerr << "vsnav homography: no homography found (" << result.ref_keypoints << " and " << result.cur_keypoints
              << " keypoints, " << result.matches
              << " matches): the images may not show the same plane; try --features sift or a larger --threshold\n";
    return kExitMissionFailed;
  }
  const Eigen::Matrix3d& H = result.estimate->cur_H_ref;
  const vision::Quad ref_corners{Eigen::Vector2d(0, 0), Eigen::Vector2d(ref.cols - 1, 0),
                                 Eigen::Vector2d(ref.cols - 1, ref.rows - 1), Eigen::Vector2d(0, ref.rows - 1)};
  const auto corners = vision::map_quad(H, ref_corners);
  const int inliers = static_cast<int>(result.estimate->inliers.size());

  if (o.json) {
    nlohmann::json out;
    out["H"] = nlohmann::json::array();
    for (int r = 0; r < 3; ++r) {
      out["H"].push_back({H(r, 0), H(r, 1), H(r, 2)});
    }
    out["corners"] = nlohmann::json::array();
    if (corners) {
      for (const Eigen::Vector2d& c : *corners) {
        out["corners"].push_back({c.x(), c.y()});
      }
    }
    out["inliers"] = inliers;
    out["iterations"] = result.estimate->iterations;
    out["time_ms"] = time_ms;
    out["matches"] = result.matches;
    out["ref_keypoints"] = result.ref_keypoints;
    out["cur_keypoints"] = result.cur_keypoints;
    out["rms_px"] = result.estimate->rms_px;
    out["model"] = o.model;
    out["features"] = o.features;
    out["time_features_ms"] = result.features_ms;
    out["time_matching_ms"] = result.matching_ms;
    out["time_ransac_ms"] = result.ransac_ms;
    out["time_esm_ms"] = result.esm_ms;
    out["esm_refined"] = result.esm_refined;
    out["esm_zncc"] = result.esm_zncc;
    if (truth) {
      const vision::HomographyAccuracy a = vision::homography_accuracy(H, *truth, ref.size(), cur.size());
      out["truth_error"] = {{"corner_mean_px", a.corner_mean_px},
                            {"corner_max_px", a.corner_max_px},
                            {"corners_inside", a.corners_inside},
                            {"inside_corner_mean_px", a.inside_corner_mean_px},
                            {"overlap_mean_px", a.overlap_mean_px},
                            {"overlap_max_px", a.overlap_max_px},
                            {"overlap_samples", a.overlap_samples}};
    }
    std::cout << out.dump(2) << "\n";
    return kExitSuccess;
  }
  std::ostringstream text;
  text << std::setprecision(9);
  text << "cur_H_ref (pixels, " << o.model << " model, " << o.features << " features):\n";
  for (int r = 0; r < 3; ++r) {
    text << "  " << std::setw(16) << H(r, 0) << " " << std::setw(16) << H(r, 1) << " " << std::setw(16) << H(r, 2) << "\n";
  }
  text << std::fixed << std::setprecision(2);
  text << "reference corners in the current image [px]:\n";
  if (corners) {
    const char* names[] = {"top-left", "top-right", "bottom-right", "bottom-left"};
    for (std::size_t i = 0; i < 4; ++i) {
      text << "  " << std::setw(12) << std::left << names[i] << std::right << " (" << (*corners)[i].x() << ", "
           << (*corners)[i].y() << ")\n";
    }
  }
  text << "inliers: " << inliers << " of " << result.matches << " matches (" << result.ref_keypoints << " / "
       << result.cur_keypoints << " keypoints), RMS " << result.estimate->rms_px << " px\n";
  text << "RANSAC iterations: " << result.estimate->iterations << "\n";
  text << "time: " << time_ms << " ms (features " << result.features_ms << ", matching " << result.matching_ms
       << ", RANSAC " << result.ransac_ms << ", ESM " << result.esm_ms << ")\n";
  text << "ESM refinement: "
       << (o.no_esm ? std::string("off (--no-esm)")
                    : result.esm_refined ? "converged, ZNCC " + std::to_string(result.esm_zncc)
                                         : "did not converge (ZNCC " + std::to_string(result.esm_zncc) +
                                               "); the RANSAC homography is printed")
       << "\n";
  if (truth) {
    const vision::HomographyAccuracy a = vision::homography_accuracy(H, *truth, ref.size(), cur.size());
    text << "error against the truth: REF's corners mean " << a.corner_mean_px << " px (max " << a.corner_max_px
         << "; " << a.corners_inside << " of 4 inside CUR, mean " << a.inside_corner_mean_px
         << " px); overlap region mean " << a.overlap_mean_px << " px (max " << a.overlap_max_px << ", "
         << a.overlap_samples << " points)\n";
  }
  std::cout << text.str();
  return kExitSuccess;
}

}  // namespace

void add_homography_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<HomographyOptions>();
  CLI::App* command = app.add_subcommand(
      "homography",
      "Estimate the homography of a plane between two images: features, matches, RANSAC with local "
      "optimization and refinement. Prints the pixel homography REF → CUR, REF's corners mapped into CUR, the "
      "inliers, RANSAC's iterations and the time. Exit 1 when no homography is found.");
  command->add_option("REF", options->ref_path, "reference image (any format OpenCV reads; colour is converted to grey)")
      ->required();
  command->add_option("CUR", options->cur_path, "current image")->required();
  command
      ->add_option("--model", options->model,
                   "full: 4-point RANSAC, general homography; planar: the constrained 2-point model of a camera "
                   "moving on the floor in front of a vertical plane; planar-refit: 2-point samples, full-homography "
                   "scoring and refinement (robust to a slightly tilted camera)")
      ->check(CLI::IsMember({"full", "planar", "planar-refit"}))
      ->capture_default_str();
  command->add_option("--features", options->features, "detector/descriptor: " + join(vision::feature_names()))
      ->capture_default_str();
  command->add_option("--matcher", options->matcher, "brute-force or flann")
      ->check(CLI::IsMember({"brute-force", "flann"}))
      ->capture_default_str();
  command->add_option("--ratio", options->ratio, "Lowe's ratio test threshold, in (0, 1]")->capture_default_str();
  command->add_option("--threshold", options->threshold_px, "RANSAC inlier threshold [px]")->capture_default_str();
  command->add_option("--hfov", options->hfov_deg, "horizontal field of view [deg] (planar models: K from it)")
      ->check(CLI::Range(1.0, 179.0))
      ->capture_default_str();
  command->add_option("--tilt", options->tilt_deg, "known downward pitch of the camera [deg] (planar models)")
      ->check(CLI::Range(-89.0, 89.0))
      ->capture_default_str();
  command->add_option("--seed", options->seed, "RANSAC random seed")->capture_default_str();
  command->add_flag("--no-esm", options->no_esm,
                    "skip the dense ESM refinement of the RANSAC homography over the whole reference image");
  command->add_option("--truth", options->truth_path,
                      "ground-truth homography REF → CUR (OpenCV .xml/.yml matrix or nine numbers row by row, e.g. "
                      "the Oxford sequences' H1to3p): also print the error at REF's corners and over the overlap "
                      "region (REF pixels whose true image is inside CUR)");
  command->add_flag("--json", options->json,
                    "print JSON: H (3×3 row-major), corners (4×2), inliers, iterations, time_ms, and more");
  on_selected(*command, dispatch, options, [](const HomographyOptions& o) { return run_homography(o); });
}

}  // namespace vsnav::cli
