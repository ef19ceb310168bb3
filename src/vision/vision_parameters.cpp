#include "vsnav/vision/vision_parameters.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace vsnav::vision {

namespace {

MatcherKind matcher_from_name(const std::string& name, const std::string& key_path) {
  try {
    return matcher_kind_from_string(name);
  } catch (const InputError&) {
    throw ConfigError(key_path, "must be brute-force or flann (got '" + name + "')");
  }
}

HomographyModel homography_model_from_name(const std::string& name, const std::string& key_path) {
  try {
    return homography_model_from_string(name);
  } catch (const InputError&) {
    throw ConfigError(key_path, "must be full, planar or planar-refit (got '" + name + "')");
  }
}

std::string feature_name_list() {
  std::string names;
  for (const std::string& name : feature_names()) {
    names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}

void require_feature_name(const std::string& features, std::string_view root) {
  const std::vector<std::string> names = feature_names();
  if (std::find(names.begin(), names.end(), features) == names.end()) {
    throw ConfigError(join_key(root, "features"),
                      "unknown features '" + features + "' (available: " + feature_name_list() + ")");
  }
}

}  // namespace

const ParameterTable<FeatureParams>& feature_parameters() {
  static const auto table = ParameterTable<FeatureParams>().whole(
      "max_features", [](auto& p) -> auto& { return p.max_features; }, Range::non_negative(),
      "keep at most this many of the strongest keypoints (0: the method's default)");
  return table;
}

const ParameterTable<MatchParams>& match_parameters() {
  static const auto table = ParameterTable<MatchParams>()
                                .choice(
                                    "matcher", [](auto& p) -> auto& { return p.matcher; }, matcher_from_name,
                                    [](MatcherKind kind) { return to_string(kind); }, "brute-force or flann",
                                    "exact nearest neighbours, or approximate (k-d trees, LSH)")
                                .number(
                                    "ratio", [](auto& p) -> auto& { return p.ratio; }, Range::left_open(0.0, 1.0), "1",
                                    "Lowe's test: a match is kept when d₁ < ratio · d₂ (1 disables it)")
                                .flag(
                                    "cross_check", [](auto& p) -> auto& { return p.cross_check; },
                                    "keep a match only when the reference feature's nearest current feature is it");
  return table;
}

const ParameterTable<RansacParams>& ransac_parameters() {
  static const auto table =
      ParameterTable<RansacParams>()
          .choice(
              "model", [](auto& p) -> auto& { return p.model; }, homography_model_from_name,
              [](HomographyModel model) { return to_string(model); }, "full, planar or planar-refit",
              "the homography sampled, scored and refined (planar: the camera moves on the floor)")
          .number(
              "inlier_threshold_px", [](auto& p) -> auto& { return p.inlier_threshold_px; }, Range::positive(), "px",
              "a match is an inlier when its transfer error is below this")
          .number(
              "confidence", [](auto& p) -> auto& { return p.confidence; }, Range::open(0.0, 1.0), "1",
              "p of the adaptive sample count k = log(1 − p)/log(1 − wⁿ)")
          .whole(
              "max_iterations", [](auto& p) -> auto& { return p.max_iterations; }, Range::at_least(1),
              "cap on the adaptive k")
          .whole(
              "local_optimization_rounds", [](auto& p) -> auto& { return p.local_optimization_rounds; },
              Range::non_negative(), "refits on the inliers each time a better model is found")
          .whole(
              "refinement_iterations", [](auto& p) -> auto& { return p.refinement_iterations; }, Range::non_negative(),
              "Levenberg–Marquardt iterations of the final refinement");
  return table;
}

const ParameterTable<EsmParams>& esm_parameters() {
  static const auto table =
      ParameterTable<EsmParams>()
          .whole(
              "pyramid_levels", [](auto& p) -> auto& { return p.pyramid_levels; }, Range::closed(1, 6),
              "Gaussian pyramid levels (1: full resolution only)")
          .whole(
              "sampling_step", [](auto& p) -> auto& { return p.sampling_step; }, Range::closed(1, 16),
              "template grid step in reference pixels")
          .whole(
              "max_iterations", [](auto& p) -> auto& { return p.max_iterations; }, Range::at_least(1),
              "ESM iterations per pyramid level")
          .number(
              "convergence_px", [](auto& p) -> auto& { return p.convergence_px; }, Range::positive(), "px",
              "a level ends when no template corner moves more than this")
          .flag(
              "estimate_gain_bias", [](auto& p) -> auto& { return p.estimate_gain_bias; },
              "estimate the affine illumination change a T + b jointly")
          .number(
              "min_zncc", [](auto& p) -> auto& { return p.min_zncc; }, Range::closed(-1.0, 1.0), "1",
              "ZNCC of the warped image and the template below this: lost")
          .number(
              "min_visible_fraction", [](auto& p) -> auto& { return p.min_visible_fraction; },
              Range::left_open(0.0, 1.0), "1", "fraction of the template inside the image below this: lost")
          .flag(
              "match_scale", [](auto& p) -> auto& { return p.match_scale; },
              "the poster's scale in the frame picks the template's pyramid level")
          .number(
              "robust_cutoff", [](auto& p) -> auto& { return p.robust_cutoff; }, Range::zero_or_at_least(1.0), "σ",
              "Tukey biweight cut-off in robust standard deviations (4.685: 95 % efficiency); 0: least squares");
  return table;
}

const ParameterTable<FarSearchParams>& far_search_parameters() {
  static const auto table =
      ParameterTable<FarSearchParams>()
          .flag(
              "enabled", [](auto& p) -> auto& { return p.enabled; },
              "correlate shrunk reference posters with the frame when the features find nothing")
          .number(
              "min_width_px", [](auto& p) -> auto& { return p.min_width_px; }, Range::closed(8.0, 4096.0), "px",
              "narrowest poster image searched for (full resolution)")
          .number(
              "max_width_px", [](auto& p) -> auto& { return p.max_width_px; }, Range::closed(8.0, 4096.0), "px",
              "widest one, >= min_width_px (the features find wider ones)")
          .number(
              "width_step", [](auto& p) -> auto& { return p.width_step; }, Range::left_open(1.0, 2.0), "1",
              "ratio of successive template widths")
          .numbers(
              "compressions", [](auto& p) -> auto& { return p.compressions; }, Range::left_open(0.0, 1.0), "1",
              "horizontal compressions of the templates (oblique views); `--set` takes `1,0.8`")
          .number(
              "min_template_px", [](auto& p) -> auto& { return p.min_template_px; }, Range::closed(4.0, 64.0), "px",
              "each template is correlated on the coarsest of the full, ½ and ¼ resolution frames where it is this "
              "wide")
          .number(
              "min_score", [](auto& p) -> auto& { return p.min_score; }, Range::open(0.0, 1.0), "1",
              "a correlation peak below this is no candidate")
          .whole(
              "max_candidates", [](auto& p) -> auto& { return p.max_candidates; }, Range::at_least(1),
              "candidates refined by ESM per frame")
          .number(
              "min_zncc", [](auto& p) -> auto& { return p.min_zncc; }, Range::open(0.0, 1.0), "1",
              "ESM's ZNCC a far candidate needs (stricter than the tracker's)")
          .rule([](const FarSearchParams& p, std::string_view root) {
            if (p.max_width_px < p.min_width_px) {
              throw ConfigError(join_key(root, "max_width_px"),
                                "must be >= min_width_px = " + format_number(p.min_width_px) + " px (got " +
                                    format_number(p.max_width_px) + ")");
            }
          });
  return table;
}

const ParameterTable<DetectorParams>& detector_parameters() {
  static const auto table =
      ParameterTable<DetectorParams>()
          .name(
              "features", [](auto& p) -> auto& { return p.features; }, feature_name_list(), "the feature extractor")
          .whole(
              "max_features", [](auto& p) -> auto& { return p.feature_params.max_features; }, Range::non_negative(),
              "keypoints per frame (0: the method's default)")
          .whole(
              "reference_features_per_scale", [](auto& p) -> auto& { return p.reference_features_per_scale; },
              Range::at_least(10), "strongest features kept per scale of the reference model")
          .numbers(
              "reference_scales", [](auto& p) -> auto& { return p.reference_scales; }, Range::left_open(0.0, 1.0), "1",
              "scales of the reference model")
          .include(
              "matching", [](auto& p) -> auto& { return p.matching; }, match_parameters())
          .include(
              "ransac", [](auto& p) -> auto& { return p.ransac; }, ransac_parameters())
          .whole(
              "min_inliers", [](auto& p) -> auto& { return p.min_inliers; }, Range::at_least(4),
              "fewer RANSAC inliers: not detected")
          .whole(
              "seed", [](auto& p) -> auto& { return p.seed; }, Range::non_negative(),
              "RANSAC's seed, the same for every frame")
          .flag(
              "refine_with_esm", [](auto& p) -> auto& { return p.refine_with_esm; },
              "refine the RANSAC homography with ESM and reject it when ESM loses the poster")
          .include(
              "esm", [](auto& p) -> auto& { return p.esm; }, esm_parameters())
          .number(
              "esm_min_level_size_px", [](auto& p) -> auto& { return p.esm_min_level_size_px; }, Range::positive(),
              "px", "no ESM pyramid level on which the poster (√area) is smaller than this")
          .include(
              "far_search", [](auto& p) -> auto& { return p.far_search; }, far_search_parameters());
  return table;
}

const ParameterTable<LandmarkTrackerParams>& landmark_tracker_parameters() {
  static const auto table =
      ParameterTable<LandmarkTrackerParams>()
          .include("detector", [](auto& p) -> auto& { return p.detector; }, detector_parameters(),
                   {"refine_with_esm", "esm"})  // a redetection is always refined with the tracker's esm
          .include(
              "esm", [](auto& p) -> auto& { return p.esm; }, esm_parameters())
          .flag(
              "predict_motion", [](auto& p) -> auto& { return p.predict_motion; },
              "ESM starts from the last inter-frame motion continued (false: from the previous homography)")
          .flag(
              "fine_refinement", [](auto& p) -> auto& { return p.fine_refinement; },
              "near the reference's size, refine once more on every template pixel (the sparse grid's bias)")
          .number(
              "fine_area_ratio", [](auto& p) -> auto& { return p.fine_area_ratio; }, Range::positive(), "1",
              "the fine refinement runs when the poster covers at least this share of its reference area");
  return table;
}

const ParameterTable<SubpixelParams>& subpixel_parameters() {
  static const auto table =
      ParameterTable<SubpixelParams>()
          .whole(
              "half_window", [](auto& p) -> auto& { return p.half_window; }, Range::closed(1, kMaxSubpixelHalfWindow),
              "the patch is (2·half_window + 1)² pixels")
          .whole(
              "search_px", [](auto& p) -> auto& { return p.search_px; }, Range::closed(1, kMaxSubpixelSearch),
              "integer shifts of the guess tried along each searched axis");
  return table;
}

const ParameterTable<StereoMatchParams>& stereo_match_parameters() {
  static const auto table =
      ParameterTable<StereoMatchParams>()
          .number(
              "ratio", [](auto& p) -> auto& { return p.ratio; }, Range::left_open(0.0, 1.0), "1",
              "Lowe's test among the candidates of the search region (1 disables it)")
          .number(
              "min_disparity_px", [](auto& p) -> auto& { return p.min_disparity_px; }, Range::positive(), "px",
              "smallest disparity matched (the farthest point)")
          .number(
              "max_disparity_px", [](auto& p) -> auto& { return p.max_disparity_px; }, Range::positive(), "px",
              "largest disparity matched (the nearest point), > min_disparity_px")
          .number(
              "row_tolerance_px", [](auto& p) -> auto& { return p.row_tolerance_px; }, Range::non_negative(), "px",
              "largest |v_l − v_r| of a stereo match")
          .number(
              "max_flow_px", [](auto& p) -> auto& { return p.max_flow_px; }, Range::positive(), "px",
              "farthest a feature moves in one camera's image between consecutive pairs")
          .rule([](const StereoMatchParams& p, std::string_view root) {
            if (p.max_disparity_px <= p.min_disparity_px) {
              throw ConfigError(join_key(root, "max_disparity_px"),
                                "must be > min_disparity_px = " + format_number(p.min_disparity_px) + " px (got " +
                                    format_number(p.max_disparity_px) + ")");
            }
          });
  return table;
}

const ParameterTable<StereoRansacParams>& stereo_ransac_parameters() {
  static const auto table =
      ParameterTable<StereoRansacParams>()
          .number(
              "inlier_threshold_px", [](auto& p) -> auto& { return p.inlier_threshold_px; }, Range::positive(), "px",
              "an inlier's reprojection error in both current images is below this")
          .number(
              "confidence", [](auto& p) -> auto& { return p.confidence; }, Range::open(0.0, 1.0), "1",
              "p of the adaptive sample count k = log(1 − p)/log(1 − w³)")
          .whole(
              "max_iterations", [](auto& p) -> auto& { return p.max_iterations; }, Range::at_least(1),
              "cap on the number of 3-point samples")
          .whole(
              "gauss_newton_iterations", [](auto& p) -> auto& { return p.gauss_newton_iterations; }, Range::at_least(1),
              "Gauss–Newton iterations of the final refinement on all inliers")
          .whole(
              "min_inliers", [](auto& p) -> auto& { return p.min_inliers; }, Range::at_least(3),
              "fewer inliers than this is a failed estimate (3: the minimal sample)");
  return table;
}

const ParameterTable<StereoOdometryParams>& stereo_odometry_parameters() {
  static const auto table =
      ParameterTable<StereoOdometryParams>()
          .name(
              "features", [](auto& p) -> auto& { return p.features; }, feature_name_list(), "detector and descriptor")
          .whole(
              "max_features", [](auto& p) -> auto& { return p.max_features; }, Range::non_negative(),
              "keypoints per image (0: the method's default)")
          .include(
              "matching", [](auto& p) -> auto& { return p.matching; }, stereo_match_parameters())
          .flag(
              "subpixel_refinement", [](auto& p) -> auto& { return p.subpixel_refinement; },
              "refine every circle's three matches against its previous-left patch")
          .include(
              "subpixel", [](auto& p) -> auto& { return p.subpixel; }, subpixel_parameters())
          .include(
              "ransac", [](auto& p) -> auto& { return p.ransac; }, stereo_ransac_parameters())
          .number(
              "keyframe_translation", [](auto& p) -> auto& { return p.keyframe_translation; }, Range::positive(), "m",
              "a new keyframe once the camera is this far from the current one …")
          .number(
              "keyframe_rotation", [](auto& p) -> auto& { return p.keyframe_rotation; }, Range::positive(), "rad",
              "… or has turned this much from it (5°) …")
          .whole(
              "keyframe_min_inliers", [](auto& p) -> auto& { return p.keyframe_min_inliers; }, Range::at_least(3),
              "… or fewer inliers than this remain, >= ransac.min_inliers")
          .whole(
              "seed", [](auto& p) -> auto& { return p.seed; }, Range::non_negative(), "RANSAC's random stream")
          .rule([](const StereoOdometryParams& p, std::string_view root) {
            require_feature_name(p.features, root);
            if (p.keyframe_min_inliers < p.ransac.min_inliers) {
              throw ConfigError(join_key(root, "keyframe_min_inliers"),
                                "must be >= ransac.min_inliers = " + std::to_string(p.ransac.min_inliers) + " (got " +
                                    std::to_string(p.keyframe_min_inliers) + ")");
            }
          });
  return table;
}

}  // namespace vsnav::vision
