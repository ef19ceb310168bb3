#pragma once

// The Chapter 1 experiment (THESIS §3): local features compared on three sequences with ground-truth
// homographies — scale change, viewpoint change, image blur; the first image of each is the reference —
// by time per frame, time per keypoint, number of true matches and percent of true matches (Figs 1.9–1.11);
// and the constrained 2-point RANSAC against the 4-point one by rate of correct models and time as the
// outlier ratio of planted matches grows (the thesis shows the two models on one image, Figs 1.12–1.13).

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace vsnav::experiments {

struct FeaturesEvalParams {
  std::vector<std::string> methods{"sift", "surf", "mser", "brief", "orb", "brisk", "freak", "akaze"};  //!< feature names
  std::optional<std::filesystem::path> images_dir;  //!< posters to use (every image file in it); none: built-in
  int frames_per_sequence = 6;     //!< [1] images per sequence, the reference included, 2 … 12
  double match_tolerance_px = 3.0;  //!< [px] a match is true when the truth maps it within this, > 0
  std::vector<double> outlier_ratios{0.5, 0.6, 0.7, 0.8, 0.85, 0.9};  //!< [1] RANSAC experiment, each in [0, 1)
  int ransac_trials = 50;          //!< [1] random scenes per outlier ratio, ≥ 1
  int ransac_matches = 200;        //!< [1] matches per scene, ≥ 10
  std::uint64_t seed = 1;          //!< every random choice

  /// Throws ConfigError naming the field (`features_eval.<field>`) and its range; InputError for an
  /// unknown method name or an images_dir that is not a directory.
  void validate() const;
};

/// One (method, sequence, frame) measurement; frame 0 is the reference itself and is not reported.
struct FeatureMeasurement {
  std::string method;
  std::string sequence;      //!< "scale", "viewpoint" or "blur" (prefixed by the poster's name when from DIR)
  int frame = 0;             //!< [1] 1 … frames_per_sequence − 1
  double change = 0.0;       //!< the sequence's parameter: scale factor, viewpoint angle [deg], blur σ [px]
  int keypoints = 0;         //!< [1] in the frame
  double time_ms = 0.0;      //!< [ms] detection + description of the frame
  double time_per_keypoint_us = 0.0;  //!< [µs]
  int matches = 0;           //!< [1] putative matches (nearest neighbour, ratio 0.8)
  int true_matches = 0;      //!< [1] putative matches the ground truth confirms
  double percent_true = 0.0;  //!< [%] true matches / min(reference keypoints, frame keypoints) (THESIS §3)
};

struct RansacMeasurement {
  std::string model;          //!< "planar" (2-point), "planar-refit", "full" (4-point)
  double outlier_ratio = 0.0;  //!< [1]
  double correct_rate = 0.0;   //!< [1] models whose poster corners lie within 2 px of the truth
  double mean_time_ms = 0.0;   //!< [ms]
  double mean_iterations = 0.0;  //!< [1]
};

struct FeaturesEvalResult {
  std::vector<FeatureMeasurement> features;
  std::vector<RansacMeasurement> ransac;
};

/// Called after each unit of work with (done, total, what).
using Progress = std::function<void(int done, int total, const std::string& what)>;

/// Runs both experiments. Throws as validate() does, and InputError for an unreadable image in images_dir.
FeaturesEvalResult run_features_eval(const FeaturesEvalParams& params, const Progress& progress = {});

/// Writes into `out_dir` (created): features.csv, features.md, ransac.csv, ransac.md and the plots
/// time_per_frame.png, time_per_keypoint.png, true_matches.png, percent_true.png, ransac_correct.png,
/// ransac_time.png. Returns the paths written. Throws InputError when the directory cannot be written.
std::vector<std::filesystem::path> write_features_eval(const FeaturesEvalResult& result,
                                                       const std::filesystem::path& out_dir);

}  // namespace vsnav::experiments
