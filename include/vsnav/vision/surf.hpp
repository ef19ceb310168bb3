#pragma once

// SURF (Bay, Ess, Tuytelaars & Van Gool, CVIU 2008), written here from the paper: SURF is non-free and
// disabled in Debian's OpenCV, and this is not OpenCV's code.
//
// Detector ("Fast-Hessian"): the determinant of the Hessian approximated by box filters on an integral
// image, det = Dxx Dyy − (0.9 Dxy)², responses normalized by the filter area; filter sizes 9, 15, 21, 27 in the
// first octave, the steps doubling each octave (15, 27, 39, 51; 27, 51, 75, 99; …) with the sampling step
// doubling too; 3 × 3 × 3 non-maximum suppression; sub-pixel, sub-scale refinement by a quadratic fit;
// scale s = 1.2 L / 9. Orientation: Haar wavelet responses of size 4s at points within 6s, Gaussian-weighted
// (σ = 2s), summed in a sliding window of π/3; the longest sum gives the angle. Descriptor: a 20s square
// window along that orientation, 4 × 4 sub-regions of 5 × 5 samples, Haar responses of size 2s weighted by a
// Gaussian of σ = 3.3s, (Σdx, Σdy, Σ|dx|, Σ|dy|) per sub-region: 64 floats, unit length.

#include <memory>

#include "vsnav/vision/feature_extractor.hpp"

namespace vsnav::vision {

struct SurfParams {
  double hessian_threshold = 0.0004;  //!< [1] det threshold on an image scaled to [0, 1] (the paper's units), > 0
  int octaves = 4;                    //!< [1] 1 … 5
  int max_features = 0;               //!< [1] keep the strongest N (0: all), ≥ 0
  bool upright = false;               //!< U-SURF: skip the orientation (faster, for a level camera)

  /// Throws ConfigError naming the field (`surf.<field>`) and its range.
  void validate() const;
};

/// The SURF detector + descriptor; what make_feature_extractor("surf") returns.
std::unique_ptr<FeatureExtractor> make_surf_features(const SurfParams& params = {});

}  // namespace vsnav::vision
