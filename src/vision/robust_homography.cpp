#include "vsnav/vision/robust_homography.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/vision/homography_fit.hpp"
#include "vsnav/vision/vision_parameters.hpp"

namespace vsnav::vision {
namespace {

// The coordinates a model is sampled and fitted in, and the way back to pixels. For the full model they
// are the pixels themselves; for the planar models, normalized coordinates of the virtual level camera:
// x_level ∝ L x_px with L = level_R_cam K⁻¹, so cur_H_ref(px) = L⁻¹ H_level L.
struct ModelSpace {
  Eigen::Matrix3d level_from_pixel = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d pixel_from_level = Eigen::Matrix3d::Identity();

  Eigen::Vector2d to_model(const Eigen::Vector2d& pixel) const {
    return (level_from_pixel * pixel.homogeneous()).hnormalized();
  }
  Eigen::Matrix3d to_pixel_homography(const Eigen::Matrix3d& level_H) const {
    return pixel_from_level * level_H * level_from_pixel;
  }
};

ModelSpace model_space(const PlanarCamera& camera) {
  ModelSpace space;
  // A camera pitched down by φ: level_R_cam = rotation_x(−φ) (geometry::robot_T_cam uses the same
  // convention).
  space.level_from_pixel = geometry::rotation_x(-camera.tilt_down) * camera.K.inverse();
  space.pixel_from_level = space.level_from_pixel.inverse();
  return space;
}

struct Scored {
  int inlier_count = 0;
  double cost = 0.0;  // truncated squared error (MSAC-like tie-break between equal counts)
};

Scored score(const Eigen::Matrix3d& cur_H_ref, std::span<const PointMatch> matches, double threshold_sq) {
  Scored s;
  for (const PointMatch& m : matches) {
    const double e = transfer_error_squared(cur_H_ref, m);
    if (e < threshold_sq) {
      ++s.inlier_count;
      s.cost += e;
    } else {
      s.cost += threshold_sq;
    }
  }
  return s;
}

bool better(const Scored& a, const Scored& b) {
  return a.inlier_count > b.inlier_count || (a.inlier_count == b.inlier_count && a.cost < b.cost);
}

std::vector<int> inliers_of(const Eigen::Matrix3d& cur_H_ref, std::span<const PointMatch> matches,
                            double threshold_sq) {
  std::vector<int> inliers;
  for (std::size_t i = 0; i < matches.size(); ++i) {
    if (transfer_error_squared(cur_H_ref, matches[i]) < threshold_sq) {
      inliers.push_back(static_cast<int>(i));
    }
  }
  return inliers;
}

template <typename T>
std::vector<T> pick(std::span<const T> all, std::span<const int> indices) {
  std::vector<T> picked;
  picked.reserve(indices.size());
  for (const int i : indices) {
    picked.push_back(all[static_cast<std::size_t>(i)]);
  }
  return picked;
}

// Refits a model on the inliers of `cur_H_ref`: the planar least squares in level coordinates for the
// planar model, the normalized DLT in pixels otherwise.
std::optional<Eigen::Matrix3d> refit(bool planar_scoring, const ModelSpace& space,
                                     std::span<const PointMatch> pixel_matches,
                                     std::span<const PointMatch> model_matches, std::span<const int> inliers) {
  if (planar_scoring) {
    const auto level_H = fit_planar_homography(pick(model_matches, inliers));
    if (!level_H) {
      return std::nullopt;
    }
    return space.to_pixel_homography(*level_H);
  }
  return fit_full_homography(pick(pixel_matches, inliers));
}

}  // namespace

std::string_view to_string(HomographyModel model) {
  switch (model) {
    case HomographyModel::full:
      return "full";
    case HomographyModel::planar:
      return "planar";
    case HomographyModel::planar_refit:
      return "planar-refit";
  }
  return "unknown";
}

HomographyModel homography_model_from_string(std::string_view name) {
  for (const HomographyModel m : {HomographyModel::full, HomographyModel::planar, HomographyModel::planar_refit}) {
    if (name == to_string(m)) {
      return m;
    }
  }
  throw InputError("unknown homography model '" + std::string(name) + "' (expected full, planar or planar-refit)");
}

void RansacParams::validate() const {
  ransac_parameters().validate(*this, "ransac");
}

int ransac_iterations_needed(double inlier_ratio, int sample_size, double confidence, int cap) {
  const double all_inlier_probability = std::pow(std::clamp(inlier_ratio, 0.0, 1.0), sample_size);
  if (all_inlier_probability <= 0.0) {
    return cap;
  }
  if (all_inlier_probability >= 1.0) {
    return 1;
  }
  const double k = std::log(1.0 - confidence) / std::log(1.0 - all_inlier_probability);
  if (!std::isfinite(k) || k >= static_cast<double>(cap)) {
    return cap;
  }
  return std::max(1, static_cast<int>(std::ceil(k)));
}

std::optional<HomographyEstimate> estimate_homography(std::span<const PointMatch> matches,
                                                      const RansacParams& params,
                                                      const std::optional<PlanarCamera>& camera,
                                                      std::mt19937_64& rng) {
  params.validate();
  const bool planar_sampling = params.model != HomographyModel::full;
  const bool planar_scoring = params.model == HomographyModel::planar;
  if (planar_sampling && !camera) {
    throw InputError("estimate_homography: the '" + std::string(to_string(params.model)) +
                     "' model needs the camera intrinsics and tilt (PlanarCamera)");
  }
  const int sample_size = planar_sampling ? 2 : 4;
  const int n = static_cast<int>(matches.size());
  if (n < sample_size) {
    return std::nullopt;
  }
  const ModelSpace space = planar_sampling ? model_space(*camera) : ModelSpace{};
  std::vector<PointMatch> model_matches;
  if (planar_sampling) {
    model_matches.reserve(matches.size());
    for (const PointMatch& m : matches) {
      model_matches.push_back({space.to_model(m.ref), space.to_model(m.cur)});
    }
  }
  const double threshold_sq = params.inlier_threshold_px * params.inlier_threshold_px;

  std::uniform_int_distribution<int> index(0, n - 1);
  std::vector<int> sample(static_cast<std::size_t>(sample_size));
  std::vector<PointMatch> sample_matches(static_cast<std::size_t>(sample_size));
  std::optional<Eigen::Matrix3d> best_H;
  Scored best;
  int needed = params.max_iterations;
  int iteration = 0;
  while (iteration < needed) {
    ++iteration;
    for (int s = 0; s < sample_size; ++s) {
      int candidate = index(rng);
      while (std::find(sample.begin(), sample.begin() + s, candidate) != sample.begin() + s) {
        candidate = index(rng);
      }
      sample[static_cast<std::size_t>(s)] = candidate;
      sample_matches[static_cast<std::size_t>(s)] =
          planar_sampling ? model_matches[static_cast<std::size_t>(candidate)] : matches[static_cast<std::size_t>(candidate)];
    }
    std::optional<Eigen::Matrix3d> H;
    if (planar_sampling) {
      if (const auto level_H = fit_planar_homography(sample_matches)) {
        H = space.to_pixel_homography(*level_H);
      }
    } else {
      H = fit_full_homography(sample_matches);
    }
    if (!H) {
      continue;  // a degenerate sample is a normal event: draw again
    }
    Scored s = score(*H, matches, threshold_sq);
    if (!better(s, best) || s.inlier_count < sample_size) {
      continue;
    }
    // Local optimization (LO-RANSAC): a model fitted to all inliers of a good sample is usually better
    // than the sample's; keep refitting while that adds inliers.
    for (int round = 0; round < params.local_optimization_rounds; ++round) {
      const std::vector<int> inliers = inliers_of(*H, matches, threshold_sq);
      const auto refitted = refit(planar_scoring, space, matches, model_matches, inliers);
      if (!refitted) {
        break;
      }
      const Scored refitted_score = score(*refitted, matches, threshold_sq);
      if (!better(refitted_score, s)) {
        break;
      }
      H = refitted;
      s = refitted_score;
    }
    best = s;
    best_H = H;
    needed = std::min(needed, ransac_iterations_needed(static_cast<double>(best.inlier_count) / n, sample_size,
                                                       params.confidence, params.max_iterations));
  }
  if (!best_H) {
    return std::nullopt;
  }

  // Final refinement of the transfer error over the inliers, in the scoring model's own form.
  Eigen::Matrix3d H = *best_H;
  std::vector<int> inliers = inliers_of(H, matches, threshold_sq);
  if (params.refinement_iterations > 0) {
    if (planar_scoring) {
      const std::vector<PointMatch> level_inliers = pick(std::span<const PointMatch>(model_matches), inliers);
      const Eigen::Matrix3d level_H = space.level_from_pixel * H * space.pixel_from_level;
      // Level coordinates are metres at unit focal length: the refinement's error is the pixel error
      // divided by the focal length (exactly so for a level camera), which has the same minimizer.
      const Eigen::Matrix3d refined = refine_homography(level_H, level_inliers, HomographyForm::planar,
                                                        params.refinement_iterations);
      H = space.to_pixel_homography(refined);
    } else {
      H = refine_homography(H, pick(matches, inliers), HomographyForm::full, params.refinement_iterations);
    }
    const std::vector<int> refined_inliers = inliers_of(H, matches, threshold_sq);
    if (refined_inliers.size() >= inliers.size()) {
      inliers = refined_inliers;
    } else {
      H = *best_H;  // the refinement traded inliers for a lower error on the old set: keep the RANSAC model
    }
  }
  HomographyEstimate estimate;
  // Scaled so that h33 = 1 when it can be (every homography of a plane seen in front of both cameras
  // whose origin maps to a finite point), else to unit norm.
  estimate.cur_H_ref = std::abs(H(2, 2)) > 1e-12 * H.norm() ? Eigen::Matrix3d(H / H(2, 2)) : Eigen::Matrix3d(H / H.norm());
  estimate.iterations = iteration;
  double sum_sq = 0.0;
  for (const int i : inliers) {
    sum_sq += transfer_error_squared(H, matches[static_cast<std::size_t>(i)]);
  }
  estimate.rms_px = inliers.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(inliers.size()));
  estimate.inliers = std::move(inliers);
  return estimate;
}

}  // namespace vsnav::vision
