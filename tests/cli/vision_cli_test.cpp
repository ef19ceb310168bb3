// `vsnav homography` and `vsnav track` run as a user would: images written to a temporary directory,
// the binary's exit code, its output and the files it writes checked.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_vsnav.hpp"
#include "vsnav/vision/synthetic_views.hpp"

namespace {

using ::testing::HasSubstr;
using vsnav::testutil::run_vsnav;
namespace fs = std::filesystem;

// A scratch directory per test, removed afterwards.
class VisionCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("vsnav_vision_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    poster_ = vsnav::vision::procedural_poster(300, 380, 7);
    ref_H_poster_ << 1, 0, 170, 0, 1, 50, 0, 0, 1;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Writes the view of the poster through cur_H_ref (relative to the reference view) and returns its path.
  std::string write_view(const std::string& name, const Eigen::Matrix3d& cur_H_ref, double noise = 1.0) const {
    const cv::Mat view = vsnav::vision::render_view(poster_, cur_H_ref * ref_H_poster_, 640, 480, noise, 3);
    cv::imwrite(path(name), view);
    return path(name);
  }

  static Eigen::Matrix3d view_change(double s, double phi, double dx, double dy) {
    Eigen::Matrix3d M;
    M << s * std::cos(phi), -s * std::sin(phi), 320 + dx - 320 * s * std::cos(phi) + 240 * s * std::sin(phi),
        s * std::sin(phi), s * std::cos(phi), 240 + dy - 320 * s * std::sin(phi) - 240 * s * std::cos(phi), 0, 0, 1;
    return M;
  }

  fs::path dir_;
  cv::Mat poster_;
  Eigen::Matrix3d ref_H_poster_;
};

TEST_F(VisionCli, HomographyPrintsJsonWithTheContractKeys) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const Eigen::Matrix3d truth = view_change(0.8, 0.2, 20, -10);
  const std::string cur = write_view("cur.png", truth);
  const auto outcome = run_vsnav("homography '" + ref + "' '" + cur + "' --features orb --json");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto json = nlohmann::json::parse(outcome.output);
  ASSERT_EQ(json["H"].size(), 3U);
  ASSERT_EQ(json["H"][0].size(), 3U);
  ASSERT_EQ(json["corners"].size(), 4U);
  ASSERT_EQ(json["corners"][0].size(), 2U);
  EXPECT_GT(json["inliers"].get<int>(), 20);
  EXPECT_GT(json["iterations"].get<int>(), 0);
  EXPECT_GT(json["time_ms"].get<double>(), 0.0);
  Eigen::Matrix3d H;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      H(r, c) = json["H"][r][c].get<double>();
    }
  }
  // The reference image's bottom-right corner, through the estimate and the truth (ESM-refined: sub-pixel
  // on the poster, which covers the middle of the image; the corner is an extrapolation).
  const Eigen::Vector3d corner(639, 479, 1);
  EXPECT_LT(((H * corner).hnormalized() - (truth * corner).hnormalized()).norm(), 1.0);
  EXPECT_NEAR(json["corners"][2][0].get<double>(), (truth * corner).hnormalized().x(), 1.0);
}

TEST_F(VisionCli, HomographyMeasuresItsErrorAgainstAGroundTruthFile) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const Eigen::Matrix3d truth = view_change(0.8, 0.2, 20, -10);
  const std::string cur = write_view("cur.png", truth);
  std::ofstream(path("truth.txt")) << truth(0, 0) << " " << truth(0, 1) << " " << truth(0, 2) << "\n"
                                   << truth(1, 0) << " " << truth(1, 1) << " " << truth(1, 2) << "\n0 0 1\n";
  const auto json_run =
      run_vsnav("homography '" + ref + "' '" + cur + "' --features orb --json --truth '" + path("truth.txt") + "'");
  ASSERT_EQ(json_run.exit_code, 0) << json_run.output;
  const auto error = nlohmann::json::parse(json_run.output)["truth_error"];
  EXPECT_LT(error["overlap_mean_px"].get<double>(), 0.5);  // ESM-refined on a noise σ = 1 view
  EXPECT_LT(error["corner_mean_px"].get<double>(), 1.0);
  EXPECT_GT(error["overlap_samples"].get<int>(), 1000);
  const auto text_run = run_vsnav("homography '" + ref + "' '" + cur + "' --features orb --truth '" + path("truth.txt") + "'");
  EXPECT_EQ(text_run.exit_code, 0) << text_run.output;
  EXPECT_THAT(text_run.output, HasSubstr("error against the truth: REF's corners mean"));
  EXPECT_THAT(text_run.output, HasSubstr("overlap region mean"));
}

TEST_F(VisionCli, HomographyRejectsAnUnreadableGroundTruthFile) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  std::ofstream(path("truth.txt")) << "1 0 0 0 1";
  const auto outcome = run_vsnav("homography '" + ref + "' '" + ref + "' --truth '" + path("truth.txt") + "'");
  EXPECT_EQ(outcome.exit_code, 2) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("holds no invertible 3×3 matrix"));
}

TEST_F(VisionCli, HomographyExplainsItsResultInText) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  // A motion of the constrained model (scale about the principal point, sideways shift), large enough that
  // the rendering's static background (a second plane, identity motion) does not win RANSAC.
  const std::string cur = write_view("cur.png", view_change(0.8, 0.0, 20, 0));
  const auto outcome = run_vsnav("homography '" + ref + "' '" + cur + "' --features orb --model planar-refit");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("cur_H_ref (pixels, planar-refit model, orb features)"));
  EXPECT_THAT(outcome.output, HasSubstr("inliers:"));
  EXPECT_THAT(outcome.output, HasSubstr("RANSAC iterations:"));
  EXPECT_THAT(outcome.output, HasSubstr("ESM refinement: converged"));
}

TEST_F(VisionCli, HomographyFailsWithExitOneWhenTheImagesShowDifferentThings) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const std::string other = path("other.png");
  cv::imwrite(other, vsnav::vision::procedural_poster(640, 480, 4242));
  const auto outcome = run_vsnav("homography '" + ref + "' '" + other + "' --features orb");
  EXPECT_EQ(outcome.exit_code, 1) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("no homography found"));
}

TEST_F(VisionCli, HomographyRejectsAMissingImage) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const auto outcome = run_vsnav("homography '" + ref + "' '" + path("nowhere.png") + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("nowhere.png' does not exist"));
}

TEST_F(VisionCli, HomographyRejectsACorruptImage) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  std::ofstream(path("corrupt.png")) << "\x89PNG this is not really an image";
  const auto outcome = run_vsnav("homography '" + ref + "' '" + path("corrupt.png") + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("corrupt.png' cannot be read"));
}

TEST_F(VisionCli, HomographyRejectsAnEmptyFile) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  std::ofstream(path("empty.png")).flush();
  const auto outcome = run_vsnav("homography '" + ref + "' '" + path("empty.png") + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("cannot be read"));
}

TEST_F(VisionCli, HomographyRejectsATinyImage) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  cv::imwrite(path("tiny.png"), cv::Mat(8, 8, CV_8UC1, cv::Scalar(100)));
  const auto outcome = run_vsnav("homography '" + ref + "' '" + path("tiny.png") + "'");
  EXPECT_EQ(outcome.exit_code, 2);
  EXPECT_THAT(outcome.output, HasSubstr("is 8×8 px; at least 32 px"));
}

TEST_F(VisionCli, HomographyRejectsAnUnknownModelOrFeature) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const auto model = run_vsnav("homography '" + ref + "' '" + ref + "' --model affine");
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_THAT(model.output, HasSubstr("--model"));
  const auto features = run_vsnav("homography '" + ref + "' '" + ref + "' --features harris");
  EXPECT_EQ(features.exit_code, 2);
  EXPECT_THAT(features.output, HasSubstr("available: sift, orb"));
}

TEST_F(VisionCli, HomographyHelpListsTheModels) {
  const auto outcome = run_vsnav("homography --help");
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_THAT(outcome.output, HasSubstr("planar-refit"));
  EXPECT_THAT(outcome.output, HasSubstr("--json"));
}

// Frames of an approach with the poster sliding out of view at frames 4–5 and back.
std::vector<Eigen::Matrix3d> sequence_truths() {
  std::vector<Eigen::Matrix3d> truths;
  const std::vector<double> shifts{0, 8, 16, 24, 700, 700, 30, 36};
  for (std::size_t k = 0; k < shifts.size(); ++k) {
    Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
    const double s = 0.8 + 0.01 * static_cast<double>(k);
    H << s, 0, 320 + shifts[k] - 320 * s, 0, s, 240 - 240 * s, 0, 0, 1;
    truths.push_back(H);
  }
  return truths;
}

std::vector<std::vector<std::string>> read_csv(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream stream(line);
    std::string cell;
    while (std::getline(stream, cell, ',')) {
      cells.push_back(cell);
    }
    if (!line.empty() && line.back() == ',') {
      cells.emplace_back();
    }
    rows.push_back(cells);
  }
  return rows;
}

const char* kCorners = "--corners 170,50,469,50,469,429,170,429";

TEST_F(VisionCli, TrackWritesOneCsvRowPerFrameWithStatuses) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const auto truths = sequence_truths();
  for (std::size_t k = 0; k < truths.size(); ++k) {
    write_view("frame_" + std::to_string(k) + ".png", truths[k]);
  }
  const std::string csv = path("track.csv");
  const auto outcome =
      run_vsnav("track '" + ref + "' " + kCorners + " --frames '" + path("frame_*.png") + "' --out '" + csv + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("8 frames: 4 tracked, 2 redetected, 2 lost"));
  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 9U);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"frame", "x1", "y1", "x2", "y2", "x3", "y3", "x4", "y4", "status", "time_ms"}));
  const std::vector<std::string> statuses{"redetected", "tracked", "tracked", "tracked", "lost", "lost", "redetected", "tracked"};
  for (std::size_t k = 0; k < truths.size(); ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.size(), 11U);
    EXPECT_EQ(row[0], std::to_string(k));
    EXPECT_EQ(row[9], statuses[k]) << "frame " << k;
    if (statuses[k] != "lost") {
      // Corner 3 (bottom-right) against the truth; ESM: well under a pixel.
      const Eigen::Vector2d expected = (truths[k] * Eigen::Vector3d(469, 429, 1)).hnormalized();
      EXPECT_NEAR(std::stod(row[5]), expected.x(), 0.5);
      EXPECT_NEAR(std::stod(row[6]), expected.y(), 0.5);
    } else {
      EXPECT_EQ(row[1], "");
    }
    EXPECT_GT(std::stod(row[10]), 0.0);
  }
}

TEST_F(VisionCli, TrackReadsAVideo) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const std::string video = path("walk.avi");
  cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(640, 480), false);
  if (!writer.isOpened()) {
    GTEST_SKIP() << "this OpenCV cannot write MJPG AVI files, so no test video can be made";
  }
  const auto truths = sequence_truths();
  for (std::size_t k = 0; k < 4; ++k) {
    writer.write(vsnav::vision::render_view(poster_, truths[k] * ref_H_poster_, 640, 480, 1.0, 3));
  }
  writer.release();
  const auto outcome = run_vsnav("track '" + ref + "' " + kCorners + " --video '" + video + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  EXPECT_THAT(outcome.output, HasSubstr("frame,x1,y1"));
  EXPECT_THAT(outcome.output, HasSubstr("4 frames: 3 tracked, 1 redetected, 0 lost"));
}

TEST_F(VisionCli, TrackRejectsMalformedCorners) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const auto few = run_vsnav("track '" + ref + "' --corners 1,2,3 --frames '" + ref + "'");
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_THAT(few.output, HasSubstr("needs 8 comma-separated numbers"));
  const auto word = run_vsnav("track '" + ref + "' --corners 1,2,3,4,5,6,7,x --frames '" + ref + "'");
  EXPECT_EQ(word.exit_code, 2);
  EXPECT_THAT(word.output, HasSubstr("'x' is not a number"));
  const auto outside = run_vsnav("track '" + ref + "' --corners 0,0,900,0,900,400,0,400 --frames '" + ref + "'");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_THAT(outside.output, HasSubstr("inside the reference image"));
}

TEST_F(VisionCli, TrackNeedsExactlyOneSource) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const auto none = run_vsnav("track '" + ref + "' " + kCorners);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.output, HasSubstr("exactly one of --video FILE or --frames GLOB"));
  const auto both = run_vsnav("track '" + ref + "' " + kCorners + " --frames '" + ref + "' --video '" + ref + "'");
  EXPECT_EQ(both.exit_code, 2);
}

TEST_F(VisionCli, TrackRejectsAGlobThatMatchesNothingAndACorruptFrame) {
  const std::string ref = write_view("ref.png", Eigen::Matrix3d::Identity(), 0.0);
  const auto nothing = run_vsnav("track '" + ref + "' " + kCorners + " --frames '" + path("none_*.png") + "'");
  EXPECT_EQ(nothing.exit_code, 2);
  EXPECT_THAT(nothing.output, HasSubstr("matches no file"));
  std::ofstream(path("seq_1.png")) << "garbage";
  const auto corrupt = run_vsnav("track '" + ref + "' " + kCorners + " --frames '" + path("seq_*.png") + "'");
  EXPECT_EQ(corrupt.exit_code, 2);
  EXPECT_THAT(corrupt.output, HasSubstr("seq_1.png' cannot be read"));
  const auto missing_video = run_vsnav("track '" + ref + "' " + kCorners + " --video '" + path("none.avi") + "'");
  EXPECT_EQ(missing_video.exit_code, 2);
  EXPECT_THAT(missing_video.output, HasSubstr("cannot be opened"));
}

TEST_F(VisionCli, FeaturesEvalWritesTablesAndPlots) {
  const std::string out = path("eval");
  const auto outcome = run_vsnav("features-eval --methods orb,brief --frames 3 --trials 2 --out '" + out + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  for (const char* file : {"features.csv", "features.md", "ransac.csv", "ransac.md", "time_per_frame.png",
                           "time_per_keypoint.png", "true_matches.png", "percent_true.png", "ransac_correct.png",
                           "ransac_time.png"}) {
    EXPECT_GT(fs::file_size(dir_ / "eval" / file), 100U) << file;
  }
  const auto features = read_csv(path("eval/features.csv"));
  // 2 methods × 3 sequences × 2 frames after the reference, and the header.
  EXPECT_EQ(features.size(), 13U);
  const auto ransac = read_csv(path("eval/ransac.csv"));
  EXPECT_EQ(ransac.size(), 19U);  // 6 outlier ratios × 3 models, and the header
  EXPECT_THAT(outcome.output, HasSubstr("features-eval: 24/24 RANSAC full at 90 % outliers"));  // plain lines off a terminal: 6 feature units, 18 RANSAC
}

TEST_F(VisionCli, FeaturesEvalBuildsItsSequencesFromTheImagesGiven) {
  fs::create_directories(dir_ / "posters");
  cv::imwrite(path("posters/wall.png"), vsnav::vision::procedural_poster(500, 400, 21));
  const auto outcome = run_vsnav("features-eval --images '" + path("posters") +
                                 "' --methods orb --frames 2 --trials 1 --out '" + path("eval") + "'");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.output;
  const auto features = read_csv(path("eval/features.csv"));
  ASSERT_EQ(features.size(), 4U);
  EXPECT_EQ(features[1][1], "wall/scale");
}

TEST_F(VisionCli, FeaturesEvalRejectsBadInput) {
  const auto missing = run_vsnav("features-eval --images '" + path("none") + "' --out '" + path("eval") + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.output, HasSubstr("is not a directory"));
  fs::create_directories(dir_ / "empty");
  const auto empty = run_vsnav("features-eval --images '" + path("empty") + "' --out '" + path("eval") + "'");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_THAT(empty.output, HasSubstr("holds no image file"));
  const auto method = run_vsnav("features-eval --methods harris --out '" + path("eval") + "'");
  EXPECT_EQ(method.exit_code, 2);
  EXPECT_THAT(method.output, HasSubstr("unknown features 'harris'"));
  const auto frames = run_vsnav("features-eval --frames 1 --out '" + path("eval") + "'");
  EXPECT_EQ(frames.exit_code, 2);
  EXPECT_THAT(frames.output, HasSubstr("features_eval.frames_per_sequence"));
}

}  // namespace
