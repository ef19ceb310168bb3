// vsnav features-eval [--images DIR] [--out DIR]
// THESIS Chapter 1: local features on scale, viewpoint and blur sequences with ground truth (Figs 1.9–1.11)
// and 2-point vs 4-point RANSAC against the outlier ratio (Figs 1.12–1.13): markdown, CSV and PNG plots.

#include <CLI/CLI.hpp>
#include <iostream>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "progress.hpp"
#include "vsnav/experiments/features_eval.hpp"
#include "vsnav/vision/feature_extractor.hpp"

namespace vsnav::cli {
namespace {

struct FeaturesEvalOptions {
  std::string images;
  std::string out = "out/features_eval";
  std::string methods;
  int frames = 6;
  int trials = 50;
  std::uint64_t seed = 1;
};

int run_features_eval_command(const FeaturesEvalOptions& o) {
  experiments::FeaturesEvalParams params;
  if (!o.images.empty()) {
    params.images_dir = o.images;
  }
  if (!o.methods.empty()) {
    params.methods.clear();
    std::stringstream list(o.methods);
    std::string name;
    while (std::getline(list, name, ',')) {
      params.methods.push_back(name);
    }
  }
  params.frames_per_sequence = o.frames;
  params.ransac_trials = o.trials;
  params.seed = o.seed;
  Progress progress("features-eval");
  const auto result = experiments::run_features_eval(
      params, [&](int done, int total, const std::string& what) {
        progress.count(static_cast<std::size_t>(done), static_cast<std::size_t>(total), what);
      });
  const auto written = experiments::write_features_eval(result, o.out);
  std::cout << "features-eval: wrote";
  for (const auto& path : written) {
    std::cout << " " << path.string();
  }
  std::cout << "\n";
  return kExitSuccess;
}

}  // namespace

void add_features_eval_command(CLI::App& app, Dispatch& dispatch) {
  auto options = std::make_shared<FeaturesEvalOptions>();
  CLI::App* command = app.add_subcommand(
      "features-eval",
      "THESIS Chapter 1's comparison of local features: time per frame, time per keypoint, number and percent "
      "of true matches of every feature method on scale, viewpoint and blur sequences with ground-truth "
      "homographies (Figs 1.9–1.11); then the rate of correct models and the time of 2-point vs 4-point RANSAC "
      "on planted matches as the outlier ratio grows (the thesis shows the 2-point model on one image, Figs "
      "1.12–1.13; this measures it). Writes features.md/.csv, ransac.md/.csv and PNG plots.");
  command->add_option("--images", options->images,
                      "directory of poster images to build the sequences from (default: a built-in procedural poster)");
  command->add_option("--out", options->out, "output directory")->capture_default_str();
  std::string all;
  for (const std::string& n : vision::feature_names()) {
    all += (all.empty() ? "" : ",") + n;
  }
  command->add_option("--methods", options->methods, "comma-separated feature methods (default: " + all + ")");
  command->add_option("--frames", options->frames, "images per sequence, the reference included (2 … 12)")
      ->capture_default_str();
  command->add_option("--trials", options->trials, "random scenes per outlier ratio in the RANSAC experiment")
      ->capture_default_str();
  command->add_option("--seed", options->seed, "seed of every random choice")->capture_default_str();
  on_selected(*command, dispatch, options, [](const FeaturesEvalOptions& o) { return run_features_eval_command(o); });
}

}  // namespace vsnav::cli
