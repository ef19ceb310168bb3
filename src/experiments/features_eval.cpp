#include "vsnav/experiments/features_eval.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>

#include "vsnav/error.hpp"
#include "vsnav/geometry/homography.hpp"
#include "vsnav/geometry/pinhole_camera.hpp"
#include "vsnav/geometry/se3.hpp"
#include "vsnav/report/plot.hpp"
#include "vsnav/vision/feature_extractor.hpp"
#include "vsnav/vision/feature_matcher.hpp"
#include "vsnav/vision/image_io.hpp"
#include "vsnav/vision/robust_homography.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace vsnav::experiments {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

struct Frame {
  cv::Mat image;
  Eigen::Matrix3d cur_H_ref;  // pixels of the sequence's reference image → this frame
  double change;
};

struct Sequence {
  std::string name;
  std::vector<Frame> frames;  // frames[0] is the reference
};

// K of a 60° horizontal field of view on the 640 × 480 image (the thesis's camera resolution).
Eigen::Matrix3d camera_K() { return geometry::PinholeCamera::from_horizontal_fov(kWidth, kHeight, std::numbers::pi / 3).K(); }

// The poster covering the whole image, fronto-parallel and centred: the reference view of every sequence, so
// that every reference feature lies on the plane (as in the thesis's image sets).
Eigen::Matrix3d reference_H_poster(const cv::Mat& poster) {
  const double s = std::max(1.1 * kWidth / poster.cols, 1.1 * kHeight / poster.rows);
  Eigen::Matrix3d H;
  H << s, 0, (kWidth - 1) / 2.0 - s * (poster.cols - 1) / 2.0, 0, s, (kHeight - 1) / 2.0 - s * (poster.rows - 1) / 2.0, 0, 0, 1;
  return H;
}

Eigen::Matrix3d about_centre(double scale, double rotation) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Identity();
  M.topLeftCorner<2, 2>() << scale * std::cos(rotation), -scale * std::sin(rotation), scale * std::sin(rotation),
      scale * std::cos(rotation);
  Eigen::Matrix3d to_centre = Eigen::Matrix3d::Identity();
  to_centre.topRightCorner<2, 1>() << -(kWidth - 1) / 2.0, -(kHeight - 1) / 2.0;
  return to_centre.inverse() * M * to_centre;
}

// The camera moves on a circle around the poster's centre (at depth 1 m) by `angle` [rad], still looking at it:
// X₂ = R X₁ + t with R = rotation_y(angle), t = −R c₂, c₂ the second camera's centre; H = R + t nᵀ/d.
Eigen::Matrix3d viewpoint_change(double angle) {
  const double d = 1.0;
  const Eigen::Vector3d c2(d * std::sin(angle), 0.0, d - d * std::cos(angle));
  const Eigen::Matrix3d R = geometry::rotation_y(angle);
  const Eigen::Matrix3d H = geometry::homography_from_motion(R, -R * c2, Eigen::Vector3d::UnitZ(), d);
  return geometry::pixel_homography(camera_K(), H, camera_K());
}

std::vector<Sequence> sequences_of(const cv::Mat& poster, const std::string& prefix, int frames, std::uint64_t seed) {
  const Eigen::Matrix3d ref_H_poster = reference_H_poster(poster);
  const auto render = [&](const Eigen::Matrix3d& cur_H_ref, std::uint64_t noise_seed) {
    return vision::render_view(poster, cur_H_ref * ref_H_poster, kWidth, kHeight, 1.0, noise_seed);
  };
  std::vector<Sequence> sequences{{prefix + "scale", {}}, {prefix + "viewpoint", {}}, {prefix + "blur", {}}};
  for (auto& s : sequences) {
    s.frames.push_back({render(Eigen::Matrix3d::Identity(), seed), Eigen::Matrix3d::Identity(), 0.0});
  }
  sequences[0].frames[0].change = 1.0;
  for (int k = 1; k < frames; ++k) {
    const double t = static_cast<double>(k) / (frames - 1);
    const std::uint64_t noise_seed = seed + static_cast<std::uint64_t>(k);
    // Scale: down to 0.25 of the reference size, with a slight rotation (a robot backing away and turning).
    const double scale = std::pow(0.25, t);
    const Eigen::Matrix3d S = about_centre(scale, 0.1 * t);
    sequences[0].frames.push_back({render(S, noise_seed), S, scale});
    // Viewpoint: up to 60° around the poster.
    const double angle = t * std::numbers::pi / 3;
    const Eigen::Matrix3d V = viewpoint_change(angle);
    sequences[1].frames.push_back({render(V, noise_seed), V, angle * 180.0 / std::numbers::pi});
    // Blur: Gaussian σ up to 5 px on a slightly shifted view.
    const double sigma = 5.0 * t;
    const Eigen::Matrix3d B = about_centre(0.95, 0.02);
    cv::Mat blurred;
    cv::GaussianBlur(render(B, noise_seed), blurred, cv::Size(), sigma);
    sequences[2].frames.push_back({blurred, B, sigma});
  }
  return sequences;
}

double now_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A floor motion away from the goal that keeps the poster in view (THESIS §2.1's model, level camera).
Eigen::Matrix3d random_planar_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  geometry::PlanarHomographyMotion motion;
  motion.theta = (u(rng) - 0.5) * 0.5;
  motion.tx_over_d = (u(rng) - 0.5) * 0.6;
  motion.tz_over_d = 0.3 + 1.7 * u(rng);
  const double wall = (u(rng) - 0.5) * 0.7;
  motion.nx = std::sin(wall);
  motion.nz = std::cos(wall);
  return geometry::pixel_homography(camera_K(), geometry::planar_homography(motion), camera_K());
}

std::vector<vision::PointMatch> planted(const Eigen::Matrix3d& H, int count, double outlier_ratio, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(170.0, 470.0);
  std::uniform_real_distribution<double> y(40.0, 440.0);
  std::uniform_real_distribution<double> ux(0.0, kWidth - 1.0);
  std::uniform_real_distribution<double> uy(0.0, kHeight - 1.0);
  std::normal_distribution<double> noise(0.0, 0.5);
  const int outliers = static_cast<int>(std::lround(outlier_ratio * count));
  std::vector<vision::PointMatch> matches;
  while (static_cast<int>(matches.size()) < count - outliers) {
    // Draws in statements of their own (here, gcc's order): a call's arguments are evaluated in the compiler's order.
    const double ref_y = y(rng);
    const Eigen::Vector2d ref(x(rng), ref_y);
    const auto cur = geometry::transfer(H, ref);
    if (cur && cur->x() >= 0 && cur->y() >= 0 && cur->x() < kWidth && cur->y() < kHeight) {
      const double noise_y = noise(rng);
      matches.push_back({ref, *cur + Eigen::Vector2d(noise(rng), noise_y)});
    }
  }
  for (int i = 0; i < outliers; ++i) {
    const double ref_y = y(rng);
    const Eigen::Vector2d ref(x(rng), ref_y);
    const double cur_y = uy(rng);
    matches.push_back({ref, Eigen::Vector2d(ux(rng), cur_y)});
  }
  std::shuffle(matches.begin(), matches.end(), rng);
  return matches;
}

double corner_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  double sum = 0.0;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(170, 40), Eigen::Vector2d(470, 40), Eigen::Vector2d(470, 440),
                                   Eigen::Vector2d(170, 440)}) {
    const auto pa = geometry::transfer(a, c);
    const auto pb = geometry::transfer(b, c);
    if (!pa || !pb) {
      return 1e9;
    }
    sum += (*pa - *pb).norm();
  }
  return sum / 4.0;
}

}  // namespace

void FeaturesEvalParams::validate() const {
  if (methods.empty()) {
    throw ConfigError("features_eval.methods", "must name at least one feature method");
  }
  const auto known = vision::feature_names();
  for (const std::string& m : methods) {
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      vision::make_feature_extractor(m);  // throws the InputError that lists the available names
    }
  }
  if (images_dir && !std::filesystem::is_directory(*images_dir)) {
    throw InputError("--images '" + images_dir->string() + "' is not a directory");
  }
  if (frames_per_sequence < 2 || frames_per_sequence > 12) {
    throw ConfigError("features_eval.frames_per_sequence", "must lie in 2 … 12 (got " + std::to_string(frames_per_sequence) + ")");
  }
  if (!(match_tolerance_px > 0.0)) {
    throw ConfigError("features_eval.match_tolerance_px", "must be > 0 px");
  }
  for (const double r : outlier_ratios) {
    if (!(r >= 0.0 && r < 1.0)) {
      throw ConfigError("features_eval.outlier_ratios", "every ratio must lie in [0, 1) (got " + std::to_string(r) + ")");
    }
  }
  if (ransac_trials < 1) {
    throw ConfigError("features_eval.ransac_trials", "must be ≥ 1 (got " + std::to_string(ransac_trials) + ")");
  }
  if (ransac_matches < 10) {
    throw ConfigError("features_eval.ransac_matches", "must be ≥ 10 (got " + std::to_string(ransac_matches) + ")");
  }
}

FeaturesEvalResult run_features_eval(const FeaturesEvalParams& params, const Progress& progress) {
  params.validate();
  std::vector<Sequence> sequences;
  if (params.images_dir) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(*params.images_dir)) {
      static const std::set<std::string> extensions{".png", ".jpg", ".jpeg", ".pgm", ".ppm", ".bmp", ".tif", ".tiff"};
      std::string ext = entry.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (entry.is_regular_file() && extensions.count(ext) > 0) {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      throw InputError("--images '" + params.images_dir->string() + "' holds no image file (png, jpg, pgm, ppm, bmp, tif)");
    }
    for (const auto& file : files) {
      const cv::Mat poster = vision::load_grey_image(file.string());
      for (Sequence& s : sequences_of(poster, file.stem().string() + "/", params.frames_per_sequence, params.seed)) {
        sequences.push_back(std::move(s));
      }
    }
  } else {
    sequences = sequences_of(vision::procedural_poster(800, 640, params.seed), "", params.frames_per_sequence, params.seed);
  }

  const int ransac_units = static_cast<int>(params.outlier_ratios.size()) * 3;
  const int total = static_cast<int>(params.methods.size() * sequences.size()) + ransac_units;
  int done = 0;
  FeaturesEvalResult result;
  for (const std::string& method : params.methods) {
    auto extractor = vision::make_feature_extractor(method);
    for (const Sequence& sequence : sequences) {
      const vision::Features reference = extractor->extract(sequence.frames[0].image);
      std::optional<vision::FeatureMatcher> matcher;
      if (!reference.keypoints.empty()) {
        matcher.emplace(reference);
      }
      for (std::size_t k = 1; k < sequence.frames.size(); ++k) {
        const Frame& frame = sequence.frames[k];
        const double start = now_ms();
        const vision::Features features = extractor->extract(frame.image);
        FeatureMeasurement m;
        m.time_ms = now_ms() - start;
        m.method = method;
        m.sequence = sequence.name;
        m.frame = static_cast<int>(k);
        m.change = frame.change;
        m.keypoints = static_cast<int>(features.keypoints.size());
        m.time_per_keypoint_us = m.keypoints > 0 ? 1000.0 * m.time_ms / m.keypoints : 0.0;
        if (matcher && !features.keypoints.empty()) {
          const auto matches = matcher->match(features);
          m.matches = static_cast<int>(matches.size());
          for (const cv::DMatch& match : matches) {
            const cv::Point2f& r = reference.keypoints[static_cast<std::size_t>(match.trainIdx)].pt;
            const cv::Point2f& c = features.keypoints[static_cast<std::size_t>(match.queryIdx)].pt;
            const auto mapped = geometry::transfer(frame.cur_H_ref, Eigen::Vector2d(r.x, r.y));
            if (mapped && (*mapped - Eigen::Vector2d(c.x, c.y)).norm() < params.match_tolerance_px) {
              ++m.true_matches;
            }
          }
          const int denominator = std::min(m.keypoints, static_cast<int>(reference.keypoints.size()));
          m.percent_true = denominator > 0 ? 100.0 * m.true_matches / denominator : 0.0;
        }
        result.features.push_back(m);
      }
      if (progress) {
        progress(++done, total, method + " on " + sequence.name);
      }
    }
  }

  std::mt19937_64 rng(params.seed);
  const vision::PlanarCamera camera{camera_K(), 0.0};
  for (const double ratio : params.outlier_ratios) {
    for (const vision::HomographyModel model :
         {vision::HomographyModel::planar, vision::HomographyModel::planar_refit, vision::HomographyModel::full}) {
      // The same scenes for every model at this ratio.
      std::mt19937_64 scenes(params.seed + static_cast<std::uint64_t>(std::lround(ratio * 1000)));
      RansacMeasurement m;
      m.model = std::string(vision::to_string(model));
      m.outlier_ratio = ratio;
      vision::RansacParams ransac;
      ransac.model = model;
      int correct = 0;
      double time = 0.0;
      double iterations = 0.0;
      for (int trial = 0; trial < params.ransac_trials; ++trial) {
        const Eigen::Matrix3d truth = random_planar_scene(scenes);
        const auto matches = planted(truth, params.ransac_matches, ratio, scenes);
        const double start = now_ms();
        const auto estimate = vision::estimate_homography(matches, ransac, camera, rng);
        time += now_ms() - start;
        if (estimate) {
          iterations += estimate->iterations;
          correct += corner_error(estimate->cur_H_ref, truth) < 2.0 ? 1 : 0;
        }
      }
      m.correct_rate = static_cast<double>(correct) / params.ransac_trials;
      m.mean_time_ms = time / params.ransac_trials;
      m.mean_iterations = iterations / params.ransac_trials;
      result.ransac.push_back(m);
      if (progress) {
        progress(++done, total, "RANSAC " + m.model + " at " + std::to_string(static_cast<int>(std::lround(ratio * 100))) + " % outliers");
      }
    }
  }
  return result;
}

namespace {

// Per method: the mean of `value` over the frames of each sequence kind, for the grouped bar charts.
void bar_chart(const FeaturesEvalResult& r, const std::string& title, const std::string& ylabel,
               double (*value)(const FeatureMeasurement&), const std::filesystem::path& file) {
  std::vector<std::string> methods;
  std::vector<std::string> kinds{"scale", "viewpoint", "blur"};
  std::map<std::pair<std::string, std::string>, std::pair<double, int>> sums;
  for (const FeatureMeasurement& m : r.features) {
    if (std::find(methods.begin(), methods.end(), m.method) == methods.end()) {
      methods.push_back(m.method);
    }
    const std::string kind = m.sequence.substr(m.sequence.find('/') == std::string::npos ? 0 : m.sequence.find('/') + 1);
    auto& [sum, n] = sums[{m.method, kind}];
    sum += value(m);
    ++n;
  }
  std::vector<report::BarSeries> series;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    report::BarSeries s{kinds[k], {}, report::palette(k)};
    for (const std::string& method : methods) {
      const auto& [sum, n] = sums[{method, kinds[k]}];
      s.values.push_back(n > 0 ? sum / n : 0.0);
    }
    series.push_back(s);
  }
  report::Figure figure(1, 1, 900, 500);
  figure.axes().title(title).ylabel(ylabel).bars(methods, series).legend();
  figure.save(file);
}

void ransac_plot(const FeaturesEvalResult& r, const std::string& title, const std::string& ylabel, bool time,
                 const std::filesystem::path& file) {
  report::Figure figure(1, 1, 800, 500);
  auto& axes = figure.axes().title(title).xlabel("outlier ratio [%]").ylabel(ylabel);
  std::size_t colour = 0;
  for (const std::string model : {"planar", "planar-refit", "full"}) {
    std::vector<double> x;
    std::vector<double> y;
    for (const RansacMeasurement& m : r.ransac) {
      if (m.model == model) {
        x.push_back(100.0 * m.outlier_ratio);
        y.push_back(time ? m.mean_time_ms : 100.0 * m.correct_rate);
      }
    }
    const std::string label = model == std::string("planar") ? "2-point (planar)" : model == std::string("full") ? "4-point (full)" : "2-point sample, full refit";
    axes.line(x, y, {.color = report::palette(colour), .width = 2.0, .dash = report::Dash::solid, .label = label});
    axes.scatter(x, y, {.color = report::palette(colour), .size = 3.0, .marker = report::Marker::circle, .label = ""});
    ++colour;
  }
  axes.legend(time ? report::LegendPlace::upper_left : report::LegendPlace::lower_left);
  figure.save(file);
}

}  // namespace

std::vector<std::filesystem::path> write_features_eval(const FeaturesEvalResult& result,
                                                       const std::filesystem::path& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw InputError("cannot create the output directory '" + out_dir.string() + "': " + error.message());
  }
  std::vector<std::filesystem::path> written;
  const auto open = [&](const std::string& name) {
    const auto path = out_dir / name;
    std::ofstream file(path);
    if (!file) {
      throw InputError("cannot write '" + path.string() + "'");
    }
    written.push_back(path);
    return file;
  };
  {
    auto csv = open("features.csv");
    csv << "method,sequence,frame,change,keypoints,time_ms,time_per_keypoint_us,matches,true_matches,percent_true\n";
    for (const FeatureMeasurement& m : result.features) {
      csv << m.method << "," << m.sequence << "," << m.frame << "," << m.change << "," << m.keypoints << "," << m.time_ms
          << "," << m.time_per_keypoint_us << "," << m.matches << "," << m.true_matches << "," << m.percent_true << "\n";
    }
  }
  {
    auto md = open("features.md");
    md << "# Local features on scale, viewpoint and blur sequences (THESIS Figs 1.9–1.11)\n\n"
          "True matches: ratio-test matches that the ground-truth homography confirms within the tolerance; percent "
          "of true matches: true matches / min(#keypoints reference, #keypoints frame).\n\n"
          "| method | sequence | frame | change | keypoints | time [ms] | time/keypoint [µs] | matches | true | % true |\n"
          "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    md.setf(std::ios::fixed);
    md.precision(2);
    for (const FeatureMeasurement& m : result.features) {
      md << "| " << m.method << " | " << m.sequence << " | " << m.frame << " | " << m.change << " | " << m.keypoints << " | "
         << m.time_ms << " | " << m.time_per_keypoint_us << " | " << m.matches << " | " << m.true_matches << " | "
         << m.percent_true << " |\n";
    }
  }
  {
    auto csv = open("ransac.csv");
    csv << "model,outlier_ratio,correct_rate,mean_time_ms,mean_iterations\n";
    for (const RansacMeasurement& m : result.ransac) {
      csv << m.model << "," << m.outlier_ratio << "," << m.correct_rate << "," << m.mean_time_ms << "," << m.mean_iterations << "\n";
    }
  }
  {
    auto md = open("ransac.md");
    md << "# 2-point (constrained) vs 4-point RANSAC on planted matches (THESIS Figs 1.12–1.13 show one image)\n\n"
          "Planted planar-motion scenes (level camera, vertical poster), 0.5 px inlier noise, 3 px threshold; a model "
          "is correct when the poster's corners lie within 2 px of the truth.\n\n"
          "| model | outliers [%] | correct [%] | time [ms] | iterations |\n| --- | --- | --- | --- | --- |\n";
    md.setf(std::ios::fixed);
    md.precision(2);
    for (const RansacMeasurement& m : result.ransac) {
      md << "| " << m.model << " | " << 100.0 * m.outlier_ratio << " | " << 100.0 * m.correct_rate << " | " << m.mean_time_ms
         << " | " << m.mean_iterations << " |\n";
    }
  }
  const auto plot = [&](const std::string& name, auto draw) {
    const auto path = out_dir / name;
    draw(path);
    written.push_back(path);
  };
  plot("time_per_frame.png", [&](const auto& p) {
    bar_chart(result, "Time per frame (Fig. 1.9)", "ms", [](const FeatureMeasurement& m) { return m.time_ms; }, p);
  });
  plot("time_per_keypoint.png", [&](const auto& p) {
    bar_chart(result, "Time per keypoint", "µs", [](const FeatureMeasurement& m) { return m.time_per_keypoint_us; }, p);
  });
  plot("true_matches.png", [&](const auto& p) {
    bar_chart(result, "Number of true matches (Fig. 1.10)", "matches",
              [](const FeatureMeasurement& m) { return static_cast<double>(m.true_matches); }, p);
  });
  plot("percent_true.png", [&](const auto& p) {
    bar_chart(result, "Percent of true matches (Fig. 1.11)", "%", [](const FeatureMeasurement& m) { return m.percent_true; }, p);
  });
  plot("ransac_correct.png", [&](const auto& p) { ransac_plot(result, "Rate of correct models", "%", false, p); });
  plot("ransac_time.png", [&](const auto& p) { ransac_plot(result, "RANSAC time (Fig. 1.13)", "ms", true, p); });
  return written;
}

}  // namespace vsnav::experiments
