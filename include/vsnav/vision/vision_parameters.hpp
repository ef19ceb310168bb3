#pragma once

// The vision module's parameters, bound once (vsnav/parameter_table.hpp): the landmark tracker's (detector,
// RANSAC, ESM, far search) and the stereo visual odometry's. Each struct's validate() checks its table; the
// navigator takes them under `tracker.*` and `stereo.*`.

#include "vsnav/parameter_table.hpp"
#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/far_poster_search.hpp"
#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/feature_matcher.hpp"
#include "vsnav/vision/landmark_detector.hpp"
#include "vsnav/vision/landmark_tracker.hpp"
#include "vsnav/vision/robust_homography.hpp"
#include "vsnav/vision/stereo_matching.hpp"
#include "vsnav/vision/stereo_motion.hpp"
#include "vsnav/vision/stereo_odometry.hpp"
#include "vsnav/vision/subpixel_refinement.hpp"

namespace vsnav::vision {

const ParameterTable<FeatureParams>& feature_parameters();
const ParameterTable<MatchParams>& match_parameters();
const ParameterTable<RansacParams>& ransac_parameters();
const ParameterTable<EsmParams>& esm_parameters();
const ParameterTable<FarSearchParams>& far_search_parameters();
const ParameterTable<DetectorParams>& detector_parameters();
/// `detector.*` and `esm.*` (the tracking ESM), `predict_motion`.
const ParameterTable<LandmarkTrackerParams>& landmark_tracker_parameters();
const ParameterTable<SubpixelParams>& subpixel_parameters();
const ParameterTable<StereoMatchParams>& stereo_match_parameters();
const ParameterTable<StereoRansacParams>& stereo_ransac_parameters();
const ParameterTable<StereoOdometryParams>& stereo_odometry_parameters();

}  // namespace vsnav::vision
