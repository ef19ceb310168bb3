// Hot paths of the vision module, each beside a named baseline measured in the same run:
//   ESM tracking of a poster under approach  vs  cv::findTransformECC (homography), same frames and guesses
//   ESM (same approach; the thesis           vs  the textbook ESM (Benhimane & Malis 2004, one level,
//   experiment's frames, one tracker step)       tests/vision/reference_esm_tracker), same frames and guesses
//   2-point RANSAC at 85 % outliers          vs  cv::findHomography (RANSAC), same matches
//   4-point RANSAC (ours) at 85 % outliers   (reference: what the 2-point model saves)
//   ESM (same approach)                      vs  ViSP 3.5 vpTemplateTrackerSSDESM and
//                                                vpTemplateTrackerSSDInverseCompositional (SL3 warp, sampling 2,
//                                                2-level pyramid), when ViSP is installed (a bench-only dependency)
//   poster detection (multi-scale ORB model) vs  SIFT features + matching + RANSAC on the same frames
//   matching ORB, FREAK (ours: exact Hamming   vs  cv::BFMatcher knnMatch, same descriptors, same ratio test
//   search, cascade exit), SURF (sign-gated)
//   Oxford graf1 → graf3, `--model full`     vs  SIFT + ratio test + cv::findHomography (RANSAC), when
//                                                opencv-doc's sample images are installed
// Counters give the accuracy each method reached (corner error p95, rate of correct models, detection
// success), so that a speed-up is never bought with a wrong answer unseen.
// Run: build/<preset>/bench/vsnav_vision_bench; the ratios follow the table.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#ifdef VSNAV_HAVE_VISP
#include "visp_template_trackers.hpp"
#endif

#include "ratio_reporter.hpp"
#include "support/random.hpp"
#include "vsnav/vision/synthetic_views.hpp"
#include "vision/planted_matches.hpp"
#include "vision/reference_esm_tracker.hpp"
#include "vsnav/experiments/mission.hpp"
#include "vsnav/sim/camera_renderer.hpp"
#include "vsnav/sim/scenario.hpp"
#include "vsnav/sim/simulation.hpp"
#include "vsnav/vision/esm_tracker.hpp"
#include "vsnav/vision/homography_fit.hpp"
#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/feature_matcher.hpp"
#include "vsnav/vision/homography_accuracy.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav/vision/image_pair_homography.hpp"
#include "vsnav/vision/landmark_detector.hpp"
#include "vsnav/vision/robust_homography.hpp"

namespace {

using namespace vsnav::vision;

// ---- ESM vs ECC: a 300 × 382 px poster approached until it is 541 × 665 px (the sequence), noise
// σ = 2 grey levels, 960 × 720 images. Each method starts every frame from the previous frame's truth.
struct ApproachSequence {
  cv::Mat poster = vsnav::vision::procedural_poster(300, 382, 11);
  Eigen::Matrix3d ref_H_poster;
  cv::Mat reference;
  Quad ref_corners;
  std::vector<cv::Mat> frames;
  std::vector<Eigen::Matrix3d> truths;  // cur_H_ref

  ApproachSequence() {
    ref_H_poster << 1, 0, 330, 0, 1, 169, 0, 0, 1;
    reference = vsnav::vision::render_view(poster, ref_H_poster, 960, 720, 0.0, 1);
    ref_corners = vsnav::vision::poster_corners_in_view(poster, ref_H_poster);
    const int count = 30;
    for (int k = 0; k < count; ++k) {
      const double t = k / (count - 1.0);
      const double s = 1.0 + 0.8 * t;  // 300 → 541 px wide
      Eigen::Matrix3d H;
      H << s, 0.02 * t, 480 - 480 * s + 15 * t, -0.01 * t, s * 0.97, 360 - 360 * s, 2e-5 * t, 0, 1;
      truths.push_back(H);
      frames.push_back(vsnav::vision::render_view(poster, H * ref_H_poster, 960, 720, 2.0, 100 + k));
    }
  }

  double p95_corner_error(const std::vector<Eigen::Matrix3d>& estimates) const {
    std::vector<double> errors;
    for (std::size_t k = 0; k < estimates.size(); ++k) {
      for (const Eigen::Vector2d& c : ref_corners) {
        errors.push_back(((estimates[k] * c.homogeneous()).hnormalized() - (truths[k] * c.homogeneous()).hnormalized()).norm());
      }
    }
    std::sort(errors.begin(), errors.end());
    return errors.empty() ? 0.0 : errors[static_cast<std::size_t>(0.95 * static_cast<double>(errors.size() - 1))];
  }
};

const ApproachSequence& approach() {
  static const ApproachSequence sequence;
  return sequence;
}

void BM_EsmTrackFrame(benchmark::State& state) {
  const ApproachSequence& seq = approach();
  EsmTracker tracker(seq.reference, seq.ref_corners);
  std::vector<Eigen::Matrix3d> estimates(seq.frames.size());
  std::size_t k = 1;
  for (auto _ : state) {
    estimates[k] = tracker.track(seq.frames[k], seq.truths[k - 1]).cur_H_ref;
    k = k + 1 < seq.frames.size() ? k + 1 : 1;
  }
  estimates[0] = seq.truths[0];
  for (std::size_t i = 1; i < seq.frames.size(); ++i) {
    estimates[i] = tracker.track(seq.frames[i], seq.truths[i - 1]).cur_H_ref;
  }
  state.counters["corner_p95_px"] = seq.p95_corner_error(estimates);
}
BENCHMARK(BM_EsmTrackFrame)->Unit(benchmark::kMillisecond);

void BM_EsmTrackFrame_Baseline_OpenCvFindTransformECC(benchmark::State& state) {
  const ApproachSequence& seq = approach();
  // ECC aligns the poster region of the reference (the template) with the frame; its warp maps template
  // coordinates to frame coordinates: cur_H_ref · (template offset).
  const cv::Rect roi(330, 169, 300, 382);
  const cv::Mat templ = seq.reference(roi).clone();
  Eigen::Matrix3d offset = Eigen::Matrix3d::Identity();
  offset(0, 2) = roi.x;
  offset(1, 2) = roi.y;
  const auto run = [&](std::size_t i) {
    cv::Mat warp;
    cv::eigen2cv(Eigen::Matrix3d(seq.truths[i - 1] * offset), warp);
    warp.convertTo(warp, CV_32F);
    try {
      cv::findTransformECC(templ, seq.frames[i], warp, cv::MOTION_HOMOGRAPHY,
                           cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-6), cv::noArray(), 1);
    } catch (const cv::Exception&) {
      // ECC throws when it diverges; the error counter then shows it.
    }
    Eigen::Matrix3f H;
    cv::cv2eigen(warp, H);
    return Eigen::Matrix3d(H.cast<double>() * offset.inverse());
  };
  std::size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(run(k));
    k = k + 1 < seq.frames.size() ? k + 1 : 1;
  }
  std::vector<Eigen::Matrix3d> estimates(seq.frames.size());
  estimates[0] = seq.truths[0];
  for (std::size_t i = 1; i < seq.frames.size(); ++i) {
    estimates[i] = run(i);
  }
  state.counters["corner_p95_px"] = seq.p95_corner_error(estimates);
}
BENCHMARK(BM_EsmTrackFrame_Baseline_OpenCvFindTransformECC)->Unit(benchmark::kMillisecond);

// ---- ESM against the textbook ESM (tests/vision/reference_esm_tracker: one level, no robust weights, the image
// warped by OpenCV), on the approach above and on the thesis experiment's own frames.
template <typename Tracker>
void run_approach_benchmark(benchmark::State& state) {
  const ApproachSequence& seq = approach();
  Tracker tracker(seq.reference, seq.ref_corners);
  std::size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.track(seq.frames[k], seq.truths[k - 1]));
    k = k + 1 < seq.frames.size() ? k + 1 : 1;
  }
  std::vector<Eigen::Matrix3d> estimates(seq.frames.size());
  estimates[0] = seq.truths[0];
  int iterations = 0;
  for (std::size_t i = 1; i < seq.frames.size(); ++i) {
    const EsmResult result = tracker.track(seq.frames[i], seq.truths[i - 1]);
    estimates[i] = result.cur_H_ref;
    iterations += result.iterations;
  }
  state.counters["corner_p95_px"] = seq.p95_corner_error(estimates);
  state.counters["iterations"] = iterations / static_cast<double>(seq.frames.size() - 1);
}

void BM_EsmTrackApproach(benchmark::State& state) { run_approach_benchmark<EsmTracker>(state); }
BENCHMARK(BM_EsmTrackApproach)->Unit(benchmark::kMillisecond);
void BM_EsmTrackApproach_Baseline_TextbookEsm(benchmark::State& state) {
  run_approach_benchmark<vsnav::testutil::ReferenceEsmTracker>(state);
}
BENCHMARK(BM_EsmTrackApproach_Baseline_TextbookEsm)->Unit(benchmark::kMillisecond);

// The thesis experiment (scenarios/thesis_experiment.yaml, seed 1) as `vsnav run` flies it: the true robot
// poses of the mission, the camera's views from them re-rendered with the scenario's camera effects (noise,
// motion blur), and the true homography of every frame whose poster and predecessor's poster are wholly in
// view. Each step tracks one frame from the previous frame's truth, with the navigator's ESM settings.
struct ThesisFrames {
  cv::Mat reference;
  Quad ref_corners;
  EsmParams params;
  std::vector<cv::Mat> frames;
  std::vector<Eigen::Matrix3d> truths;    // cur_H_ref of each frame
  std::vector<Eigen::Matrix3d> previous;  // cur_H_ref of the frame before it

  ThesisFrames() {
    const vsnav::sim::Scenario scenario = vsnav::sim::load_scenario(VSNAV_SCENARIOS_DIR "/thesis_experiment.yaml");
    const vsnav::navigation::NavigatorConfig config = vsnav::experiments::navigator_config_for(scenario);
    params = config.tracker.esm;
    std::vector<vsnav::sim::GroundTruth> ticks;
    vsnav::experiments::run_mission(scenario, 1, config,
                                    [&](const vsnav::navigation::TickReport&, const vsnav::sim::GroundTruth& truth,
                                        const vsnav::navigation::SensorFrame&) { ticks.push_back(truth); });
    const vsnav::sim::Simulation simulation(scenario, 1);
    const vsnav::navigation::MissionTarget target = vsnav::experiments::mission_target(simulation);
    reference = target.reference_image;
    ref_corners = target.reference_corners;
    std::mt19937_64 rng(7);
    std::optional<Eigen::Matrix3d> last;
    for (const vsnav::sim::GroundTruth& tick : ticks) {
      std::optional<Eigen::Matrix3d> truth;
      if (tick.landmark_fully_visible) {
        std::vector<PointMatch> matches;
        for (std::size_t c = 0; c < 4; ++c) {
          matches.push_back({ref_corners[c], *tick.landmark_corners[c]});
        }
        truth = fit_full_homography(matches);
      }
      if (truth && last) {
        cv::Mat frame = simulation.render_view(tick.world_T_robot);
        vsnav::sim::apply_camera_effects(frame, scenario.sensors.camera, tick.velocity.angular, rng);
        frames.push_back(frame);
        truths.push_back(*truth);
        previous.push_back(*last);
      }
      last = truth;
    }
  }
};

const ThesisFrames& thesis_frames() {
  static const ThesisFrames frames;
  return frames;
}

template <typename Tracker>
void run_thesis_benchmark(benchmark::State& state) {
  const ThesisFrames& seq = thesis_frames();
  Tracker tracker(seq.reference, seq.ref_corners, seq.params);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.track(seq.frames[k], seq.previous[k]));
    k = (k + 1) % seq.frames.size();
  }
  std::vector<double> errors;
  int iterations = 0;
  int tracked = 0;
  for (std::size_t i = 0; i < seq.frames.size(); ++i) {
    const EsmResult result = tracker.track(seq.frames[i], seq.previous[i]);
    iterations += result.iterations;
    tracked += result.status == TrackStatus::tracked ? 1 : 0;
    for (const Eigen::Vector2d& c : seq.ref_corners) {
      errors.push_back(((result.cur_H_ref * c.homogeneous()).hnormalized() -
                        (seq.truths[i] * c.homogeneous()).hnormalized()).norm());
    }
  }
  std::sort(errors.begin(), errors.end());
  state.counters["frames"] = static_cast<double>(seq.frames.size());
  state.counters["tracked_rate"] = tracked / static_cast<double>(seq.frames.size());
  state.counters["corner_p95_px"] = errors[static_cast<std::size_t>(0.95 * static_cast<double>(errors.size() - 1))];
  state.counters["iterations"] = iterations / static_cast<double>(seq.frames.size());
}

void BM_EsmTrackThesisFrame(benchmark::State& state) { run_thesis_benchmark<EsmTracker>(state); }
BENCHMARK(BM_EsmTrackThesisFrame)->Unit(benchmark::kMillisecond);
void BM_EsmTrackThesisFrame_Baseline_TextbookEsm(benchmark::State& state) {
  run_thesis_benchmark<vsnav::testutil::ReferenceEsmTracker>(state);
}
BENCHMARK(BM_EsmTrackThesisFrame_Baseline_TextbookEsm)->Unit(benchmark::kMillisecond);

#ifdef VSNAV_HAVE_VISP
// ---- ViSP's template trackers on the same frames, each frame started from the previous frame's truth (as
// ours and ECC are).
void run_visp_benchmark(benchmark::State& state, vsnav::bench::VispMethod method) {
  const ApproachSequence& seq = approach();
  vsnav::bench::VispTemplateTracker tracker(method, seq.reference, seq.ref_corners, seq.frames);
  std::size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.track(k, seq.truths[k - 1]));
    k = k + 1 < seq.frames.size() ? k + 1 : 1;
  }
  std::vector<Eigen::Matrix3d> estimates(seq.frames.size());
  estimates[0] = seq.truths[0];
  for (std::size_t i = 1; i < seq.frames.size(); ++i) {
    estimates[i] = tracker.track(i, seq.truths[i - 1]);
  }
  state.counters["corner_p95_px"] = seq.p95_corner_error(estimates);
}

void BM_EsmTrackFrame_Baseline_VispSsdEsm(benchmark::State& state) {
  run_visp_benchmark(state, vsnav::bench::VispMethod::ssd_esm);
}
BENCHMARK(BM_EsmTrackFrame_Baseline_VispSsdEsm)->Unit(benchmark::kMillisecond);

void BM_EsmTrackFrame_Baseline_VispSsdInverseCompositional(benchmark::State& state) {
  run_visp_benchmark(state, vsnav::bench::VispMethod::ssd_inverse_compositional);
}
BENCHMARK(BM_EsmTrackFrame_Baseline_VispSsdInverseCompositional)->Unit(benchmark::kMillisecond);
#endif

// ---- RANSAC at 85 % outliers: 200 matches of a planar scene (THESIS §2.1), σ = 0.5 px.
struct RansacScenes {
  std::vector<vsnav::testutil::PlantedMatches> scenes;
  std::vector<Eigen::Matrix3d> truths;

  explicit RansacScenes(double outlier_ratio) {
    vsnav::testutil::Rng rng(7);
    for (int s = 0; s < 100; ++s) {
      const Eigen::Matrix3d truth =
          vsnav::testutil::tilted_pixel_homography(vsnav::testutil::random_planar_level_homography(rng), 0.0);
      truths.push_back(truth);
      scenes.push_back(vsnav::testutil::planted_matches(truth, 200, outlier_ratio, 0.5, rng));
    }
  }
};

const RansacScenes& scenes_85() {
  static const RansacScenes scenes(0.85);
  return scenes;
}

template <typename Estimate>
void run_ransac_benchmark(benchmark::State& state, Estimate estimate) {
  const RansacScenes& s = scenes_85();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(estimate(s.scenes[k].matches));
    k = (k + 1) % s.scenes.size();
  }
  int correct = 0;
  for (std::size_t i = 0; i < s.scenes.size(); ++i) {
    const auto H = estimate(s.scenes[i].matches);
    correct += (H && vsnav::testutil::mean_corner_error_px(*H, s.truths[i]) < 2.0) ? 1 : 0;
  }
  state.counters["correct_rate"] = static_cast<double>(correct) / static_cast<double>(s.scenes.size());
}

void BM_Ransac85PercentOutliers(benchmark::State& state) {
  RansacParams params;
  params.model = HomographyModel::planar;
  std::mt19937_64 rng(1);
  const PlanarCamera camera{vsnav::testutil::test_camera_K(), 0.0};
  run_ransac_benchmark(state, [&](const std::vector<PointMatch>& m) -> std::optional<Eigen::Matrix3d> {
    const auto e = estimate_homography(m, params, camera, rng);
    return e ? std::optional<Eigen::Matrix3d>(e->cur_H_ref) : std::nullopt;
  });
}
BENCHMARK(BM_Ransac85PercentOutliers)->Unit(benchmark::kMillisecond);

void BM_Ransac85PercentOutliers_Baseline_OpenCvFindHomography(benchmark::State& state) {
  run_ransac_benchmark(state, [](const std::vector<PointMatch>& m) -> std::optional<Eigen::Matrix3d> {
    std::vector<cv::Point2f> ref;
    std::vector<cv::Point2f> cur;
    for (const PointMatch& p : m) {
      ref.emplace_back(static_cast<float>(p.ref.x()), static_cast<float>(p.ref.y()));
      cur.emplace_back(static_cast<float>(p.cur.x()), static_cast<float>(p.cur.y()));
    }
    const cv::Mat H = cv::findHomography(ref, cur, cv::RANSAC, 3.0, cv::noArray(), 2000, 0.995);
    if (H.empty()) {
      return std::nullopt;
    }
    Eigen::Matrix3d E;
    cv::cv2eigen(H, E);
    return E;
  });
}
BENCHMARK(BM_Ransac85PercentOutliers_Baseline_OpenCvFindHomography)->Unit(benchmark::kMillisecond);

void BM_Ransac85PercentOutliersFourPoint(benchmark::State& state) {
  RansacParams params;
  std::mt19937_64 rng(1);
  run_ransac_benchmark(state, [&](const std::vector<PointMatch>& m) -> std::optional<Eigen::Matrix3d> {
    const auto e = estimate_homography(m, params, std::nullopt, rng);
    return e ? std::optional<Eigen::Matrix3d>(e->cur_H_ref) : std::nullopt;
  });
}
BENCHMARK(BM_Ransac85PercentOutliersFourPoint)->Unit(benchmark::kMillisecond);

// ---- Detection: 640 × 480 frames of the poster at scales 1 … 0.3, viewpoint changes and blur. The same 10
// views are rendered with several image-noise seeds, so that the success rate says how reliably each
// method finds them, not whether one noise draw happened to suit it.
constexpr int kDetectionNoiseSeeds = 5;

struct DetectionFrames {
  cv::Mat poster = vsnav::vision::procedural_poster(300, 380, 7);
  Eigen::Matrix3d ref_H_poster;
  cv::Mat reference;
  Quad ref_corners;
  std::vector<cv::Mat> frames;
  std::vector<Eigen::Matrix3d> truths;

  // `noise_set` 0 gives the frames the timed loop runs on; 1 … kDetectionNoiseSeeds − 1 the same views
  // with other noise.
  explicit DetectionFrames(int noise_set) {
    ref_H_poster << 1, 0, 170, 0, 1, 50, 0, 0, 1;
    reference = vsnav::vision::render_view(poster, ref_H_poster, 640, 480, 0.0, 1);
    ref_corners = vsnav::vision::poster_corners_in_view(poster, ref_H_poster);
    const auto about_centre = [](double s, double phi, double p) {
      Eigen::Matrix3d M;
      M << s * std::cos(phi), -s * std::sin(phi), 0, s * std::sin(phi), s * std::cos(phi), 0, p, 0, 1;
      Eigen::Matrix3d T = Eigen::Matrix3d::Identity();
      T.topRightCorner<2, 1>() << -320, -240;
      return Eigen::Matrix3d(T.inverse() * M * T);
    };
    const std::uint64_t seed_base = 1000 * static_cast<std::uint64_t>(noise_set);
    std::uint64_t seed = seed_base;
    for (const double s : {0.9, 0.7, 0.5, 0.4, 0.3}) {  // scale
      truths.push_back(about_centre(s, 0.1, 0.0));
    }
    for (const double p : {4e-4, 8e-4, 1.2e-3}) {  // viewpoint (projective foreshortening)
      truths.push_back(about_centre(0.8, 0.0, p));
    }
    for (const Eigen::Matrix3d& H : truths) {
      frames.push_back(vsnav::vision::render_view(poster, H * ref_H_poster, 640, 480, 1.0, ++seed));
    }
    for (const double sigma : {1.5, 3.0}) {  // blur
      const Eigen::Matrix3d H = about_centre(0.8, 0.05, 0.0);
      cv::Mat blurred;
      cv::GaussianBlur(vsnav::vision::render_view(poster, H * ref_H_poster, 640, 480, 1.0, seed_base + 50), blurred,
                       cv::Size(), sigma);
      truths.push_back(H);
      frames.push_back(blurred);
    }
  }

  bool correct(const std::optional<Eigen::Matrix3d>& H, std::size_t k) const {
    if (!H) {
      return false;
    }
    double worst = 0.0;
    for (const Eigen::Vector2d& c : ref_corners) {
      worst = std::max(worst, ((*H * c.homogeneous()).hnormalized() - (truths[k] * c.homogeneous()).hnormalized()).norm());
    }
    return worst < 5.0;
  }
};

const std::vector<DetectionFrames>& detection_frame_sets() {
  static const std::vector<DetectionFrames> sets = [] {
    std::vector<DetectionFrames> s;
    for (int n = 0; n < kDetectionNoiseSeeds; ++n) {
      s.emplace_back(n);
    }
    return s;
  }();
  return sets;
}

const DetectionFrames& detection_frames() { return detection_frame_sets().front(); }

// Times the first set's frames; success_rate counts correct detections over every set's frames
// (kDetectionNoiseSeeds × 10), worst_set_rate the rate of the set where the method did worst.
template <typename Detect>
void run_detection_benchmark(benchmark::State& state, Detect detect) {
  const DetectionFrames& d = detection_frames();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(detect(d.frames[k]));
    k = (k + 1) % d.frames.size();
  }
  int found = 0;
  int frames = 0;
  double worst_set_rate = 1.0;
  for (const DetectionFrames& set : detection_frame_sets()) {
    int found_in_set = 0;
    for (std::size_t i = 0; i < set.frames.size(); ++i) {
      found_in_set += set.correct(detect(set.frames[i]), i) ? 1 : 0;
    }
    found += found_in_set;
    frames += static_cast<int>(set.frames.size());
    worst_set_rate = std::min(worst_set_rate, static_cast<double>(found_in_set) / static_cast<double>(set.frames.size()));
  }
  state.counters["success_rate"] = static_cast<double>(found) / static_cast<double>(frames);
  state.counters["worst_set_rate"] = worst_set_rate;
  state.counters["frames_checked"] = frames;
}

void BM_DetectPoster(benchmark::State& state) {
  const DetectionFrames& d = detection_frames();
  LandmarkDetector detector(d.reference, d.ref_corners);
  run_detection_benchmark(state, [&](const cv::Mat& frame) -> std::optional<Eigen::Matrix3d> {
    const auto found = detector.detect(frame);
    return found ? std::optional<Eigen::Matrix3d>(found->cur_H_ref) : std::nullopt;
  });
}
BENCHMARK(BM_DetectPoster)->Unit(benchmark::kMillisecond);

void BM_DetectPoster_Baseline_Sift(benchmark::State& state) {
  const DetectionFrames& d = detection_frames();
  // The thesis's detector: SIFT on the reference poster (once) and on each frame, ratio-test matches,
  // OpenCV's RANSAC.
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  std::vector<cv::KeyPoint> ref_keypoints;
  cv::Mat ref_descriptors;
  cv::Mat mask = cv::Mat::zeros(d.reference.size(), CV_8UC1);
  mask(cv::Rect(170, 50, 300, 380)).setTo(255);
  sift->detectAndCompute(d.reference, mask, ref_keypoints, ref_descriptors);
  cv::BFMatcher matcher(cv::NORM_L2);
  run_detection_benchmark(state, [&](const cv::Mat& frame) -> std::optional<Eigen::Matrix3d> {
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    sift->detectAndCompute(frame, cv::noArray(), keypoints, descriptors);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(descriptors, ref_descriptors, knn, 2);
    std::vector<cv::Point2f> ref;
    std::vector<cv::Point2f> cur;
    for (const auto& m : knn) {
      if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) {
        ref.push_back(ref_keypoints[static_cast<std::size_t>(m[0].trainIdx)].pt);
        cur.push_back(keypoints[static_cast<std::size_t>(m[0].queryIdx)].pt);
      }
    }
    if (ref.size() < 15) {
      return std::nullopt;
    }
    const cv::Mat H = cv::findHomography(ref, cur, cv::RANSAC, 3.0);
    if (H.empty()) {
      return std::nullopt;
    }
    Eigen::Matrix3d E;
    cv::cv2eigen(H, E);
    return E;
  });
}
BENCHMARK(BM_DetectPoster_Baseline_Sift)->Unit(benchmark::kMillisecond);

// ---- Matching one view's features against a reference's (a 640 × 480 poster, then turned by 0.1 rad,
// scaled by 0.9 and noisy): our matcher against OpenCV's exhaustive one with the same ratio test.
struct MatchingPair {
  Features ref;
  Features cur;
};

const MatchingPair& matching_pair(const std::string& name) {
  static std::map<std::string, MatchingPair> pairs;
  auto found = pairs.find(name);
  if (found == pairs.end()) {
    const cv::Mat poster = procedural_poster(640, 480, 5);
    Eigen::Matrix3d H;
    H << 0.9, -0.1, 40.0, 0.1, 0.9, 10.0, 0.0, 0.0, 1.0;
    const auto extractor = make_feature_extractor(name);
    found = pairs.emplace(name, MatchingPair{extractor->extract(poster),
                                             extractor->extract(render_view(poster, H, 640, 480, 1.0, 6))}).first;
  }
  return found->second;
}

void run_our_matching(benchmark::State& state, const std::string& name) {
  const MatchingPair& p = matching_pair(name);
  FeatureMatcher matcher(p.ref);
  std::size_t kept = 0;
  for (auto _ : state) {
    kept = matcher.match(p.cur).size();
    benchmark::DoNotOptimize(kept);
  }
  state.counters["matches"] = static_cast<double>(kept);
  state.counters["comparisons_M"] = static_cast<double>(p.ref.keypoints.size() * p.cur.keypoints.size()) * 1e-6;
}

void run_opencv_matching(benchmark::State& state, const std::string& name) {
  const MatchingPair& p = matching_pair(name);
  const auto matcher = cv::BFMatcher::create(p.ref.type == DescriptorType::binary_hamming ? cv::NORM_HAMMING : cv::NORM_L2);
  std::size_t kept = 0;
  for (auto _ : state) {
    std::vector<std::vector<cv::DMatch>> nearest;
    matcher->knnMatch(p.cur.descriptors, p.ref.descriptors, nearest, 2);
    kept = 0;
    for (const auto& n : nearest) {
      kept += n.size() == 2 && n[0].distance < 0.8f * n[1].distance ? 1 : 0;
    }
    benchmark::DoNotOptimize(kept);
  }
  state.counters["matches"] = static_cast<double>(kept);
}

void BM_MatchOrb(benchmark::State& state) { run_our_matching(state, "orb"); }
BENCHMARK(BM_MatchOrb)->Unit(benchmark::kMillisecond);
void BM_MatchOrb_Baseline_OpenCvBruteForce(benchmark::State& state) { run_opencv_matching(state, "orb"); }
BENCHMARK(BM_MatchOrb_Baseline_OpenCvBruteForce)->Unit(benchmark::kMillisecond);
void BM_MatchFreak(benchmark::State& state) { run_our_matching(state, "freak"); }
BENCHMARK(BM_MatchFreak)->Unit(benchmark::kMillisecond);
void BM_MatchFreak_Baseline_OpenCvBruteForce(benchmark::State& state) { run_opencv_matching(state, "freak"); }
BENCHMARK(BM_MatchFreak_Baseline_OpenCvBruteForce)->Unit(benchmark::kMillisecond);
void BM_MatchSurf(benchmark::State& state) { run_our_matching(state, "surf"); }
BENCHMARK(BM_MatchSurf)->Unit(benchmark::kMillisecond);
void BM_MatchSurf_Baseline_OpenCvBruteForce(benchmark::State& state) { run_opencv_matching(state, "surf"); }
BENCHMARK(BM_MatchSurf_Baseline_OpenCvBruteForce)->Unit(benchmark::kMillisecond);

// ---- Real images: the Oxford graf1 → graf3 pair (a ~40° change of viewpoint on a painted wall) with its
// published ground truth, from Debian's opencv-doc. The directory can be moved with VSNAV_OPENCV_SAMPLES.
struct GrafPair {
  cv::Mat ref;
  cv::Mat cur;
  Eigen::Matrix3d truth;
};

std::filesystem::path opencv_samples_directory() {
  const char* moved = std::getenv("VSNAV_OPENCV_SAMPLES");
  return moved != nullptr ? std::filesystem::path(moved) : std::filesystem::path("/usr/share/doc/opencv-doc/examples/data");
}

std::optional<GrafPair> load_graf_pair() {
  const std::filesystem::path dir = opencv_samples_directory();
  for (const char* name : {"graf1.png", "graf3.png", "H1to3p.xml"}) {
    if (!std::filesystem::is_regular_file(dir / name)) {
      return std::nullopt;
    }
  }
  return GrafPair{load_grey_image((dir / "graf1.png").string()), load_grey_image((dir / "graf3.png").string()),
                  load_homography((dir / "H1to3p.xml").string())};
}

void report_accuracy(benchmark::State& state, const GrafPair& pair, const std::optional<Eigen::Matrix3d>& H) {
  if (!H) {
    state.SkipWithError("no homography found");
    return;
  }
  const HomographyAccuracy a = homography_accuracy(*H, pair.truth, pair.ref.size(), pair.cur.size());
  state.counters["corner_mean_px"] = a.corner_mean_px;
  state.counters["inside_corner_mean_px"] = a.inside_corner_mean_px;
  state.counters["overlap_mean_px"] = a.overlap_mean_px;
}

void BM_GrafHomography(benchmark::State& state, const GrafPair& pair, const ImagePairParams& params) {
  std::optional<Eigen::Matrix3d> H;
  for (auto _ : state) {
    const ImagePairHomography result = estimate_image_pair_homography(pair.ref, pair.cur, params);
    H = result.estimate ? std::optional<Eigen::Matrix3d>(result.estimate->cur_H_ref) : std::nullopt;
  }
  report_accuracy(state, pair, H);
}

void BM_GrafHomography_Baseline_SiftRansac(benchmark::State& state, const GrafPair& pair) {
  const cv::Ptr<cv::SIFT> sift = cv::SIFT::create();
  cv::BFMatcher matcher(cv::NORM_L2);
  std::optional<Eigen::Matrix3d> H;
  for (auto _ : state) {
    std::vector<cv::KeyPoint> ref_keypoints;
    std::vector<cv::KeyPoint> cur_keypoints;
    cv::Mat ref_descriptors;
    cv::Mat cur_descriptors;
    sift->detectAndCompute(pair.ref, cv::noArray(), ref_keypoints, ref_descriptors);
    sift->detectAndCompute(pair.cur, cv::noArray(), cur_keypoints, cur_descriptors);
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(cur_descriptors, ref_descriptors, knn, 2);
    std::vector<cv::Point2f> ref;
    std::vector<cv::Point2f> cur;
    for (const auto& m : knn) {
      if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) {
        ref.push_back(ref_keypoints[static_cast<std::size_t>(m[0].trainIdx)].pt);
        cur.push_back(cur_keypoints[static_cast<std::size_t>(m[0].queryIdx)].pt);
      }
    }
    const cv::Mat found = ref.size() >= 4 ? cv::findHomography(ref, cur, cv::RANSAC, 3.0) : cv::Mat();
    H.reset();
    if (!found.empty()) {
      Eigen::Matrix3d E;
      cv::cv2eigen(found, E);
      H = E;
    }
  }
  report_accuracy(state, pair, H);
}

void register_graf_benchmarks() {
  static const std::optional<GrafPair> pair = load_graf_pair();
  if (!pair) {
    std::printf("opencv-doc's graf1.png, graf3.png, H1to3p.xml not found in %s: graf benchmarks skipped "
                "(scripts/install-deps.sh --bench installs opencv-doc)\n",
                opencv_samples_directory().string().c_str());
    return;
  }
  // ORB (3000 features: 500 cover too little of graf1 for the ESM region), then the robust ESM refinement.
  ImagePairParams ours;
  ours.features = "orb";
  ours.feature_params.max_features = 3000;
  benchmark::RegisterBenchmark("BM_GrafHomography", BM_GrafHomography, *pair, ours)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_GrafHomography_Baseline_SiftRansac", BM_GrafHomography_Baseline_SiftRansac, *pair)
      ->Unit(benchmark::kMillisecond);
  // FREAK (ours): slower than ORB, but matched over more of graf1 (ORB's matches stop short of the
  // foreshortened right side), so the ESM region is larger and its extrapolation to the corners better.
  ImagePairParams freak;
  freak.features = "freak";
  freak.feature_params.max_features = 1500;
  benchmark::RegisterBenchmark("BM_GrafHomographyFreak", BM_GrafHomography, *pair, freak)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_GrafHomographyFreak_Baseline_SiftRansac", BM_GrafHomography_Baseline_SiftRansac, *pair)
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  // One thread for OpenCV too: every subject and baseline then runs on one core, as the peers were
  // measured, and a shared machine's load does not favour whichever method OpenCV parallelizes.
  cv::setNumThreads(1);
#ifndef VSNAV_HAVE_VISP
  std::printf("ViSP not installed: skipped (its ESM and inverse compositional baselines; scripts/install-deps.sh "
              "--bench installs libvisp-dev)\n");
#endif
  register_graf_benchmarks();
  return vsnav::bench::run_benchmarks_with_ratios(argc, argv);
}
