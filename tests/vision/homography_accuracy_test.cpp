#include "vsnav/vision/homography_accuracy.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "support/homographies.hpp"
#include "vsnav/error.hpp"

namespace vsnav::vision {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using testutil::translation_homography;

// A file in the test's own temporary directory, removed with it.
class HomographyFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("vsnav_homography_file_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  std::filesystem::path dir_;
};

TEST(HomographyAccuracy, IsZeroForTheTruthItself) {
  Eigen::Matrix3d H;
  H << 0.76, -0.3, 225.7, 0.33, 1.01, -77.0, 3.5e-4, -1.4e-5, 1.0;
  const HomographyAccuracy a = homography_accuracy(H, H, cv::Size(800, 640), cv::Size(800, 640));
  EXPECT_NEAR(a.corner_mean_px, 0.0, 1e-9);
  EXPECT_NEAR(a.overlap_mean_px, 0.0, 1e-9);
  EXPECT_GT(a.overlap_samples, 1000);
}

TEST(HomographyAccuracy, AShiftedEstimateIsWrongByTheShiftEverywhere) {
  const HomographyAccuracy a =
      homography_accuracy(translation_homography(3.0, 4.0), Eigen::Matrix3d::Identity(), cv::Size(100, 80), cv::Size(100, 80), 1);
  EXPECT_NEAR(a.corner_mean_px, 5.0, 1e-9);
  EXPECT_NEAR(a.corner_max_px, 5.0, 1e-9);
  EXPECT_NEAR(a.overlap_mean_px, 5.0, 1e-9);
  EXPECT_NEAR(a.overlap_max_px, 5.0, 1e-9);
  EXPECT_EQ(a.corners_inside, 4);
  EXPECT_EQ(a.overlap_samples, 100 * 80);
}

TEST(HomographyAccuracy, CountsOnlyTheCornersAndPixelsThatTheTruthMapsIntoCur) {
  // The truth moves REF half a width to the right: its left half stays in CUR, with two corners.
  const Eigen::Matrix3d truth = translation_homography(50.0, 0.0);
  // An estimate rotated about REF's top-left corner: the error grows with the distance from it.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  rotation.topLeftCorner<2, 2>() << std::cos(0.01), -std::sin(0.01), std::sin(0.01), std::cos(0.01);
  const HomographyAccuracy a =
      homography_accuracy(Eigen::Matrix3d(truth * rotation), truth, cv::Size(101, 81), cv::Size(101, 81), 1);
  EXPECT_EQ(a.corners_inside, 2);  // top-left and bottom-left
  const double per_px = 2.0 * std::sin(0.005);  // chord of a 0.01 rad turn per unit radius
  EXPECT_NEAR(a.inside_corner_mean_px, 0.5 * (0.0 + 80.0 * per_px), 1e-9);
  EXPECT_EQ(a.overlap_samples, 51 * 81);  // x = 0 … 50
  EXPECT_NEAR(a.overlap_max_px, std::hypot(50.0, 80.0) * per_px, 1e-9);
  EXPECT_LT(a.overlap_mean_px, a.corner_mean_px);  // the far corners are outside CUR
}

TEST(HomographyAccuracy, RejectsAnEmptyImageOrGrid) {
  EXPECT_THROW(homography_accuracy(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), cv::Size(0, 10), cv::Size(10, 10)),
               InputError);
  EXPECT_THAT([] { homography_accuracy(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Identity(), cv::Size(10, 10),
                                       cv::Size(10, 10), 0); },
              ThrowsMessage<InputError>(HasSubstr("grid step")));
}

TEST_F(HomographyFile, ReadsTheFirstMatrixOfAnOpenCvStorageFile) {
  const std::string path = (dir_ / "H1to3p.xml").string();
  Eigen::Matrix3d H;
  H << 0.76, -0.3, 225.7, 0.33, 1.01, -77.0, 3.5e-4, -1.4e-5, 1.0;
  cv::Mat m;
  cv::eigen2cv(H, m);
  {
    cv::FileStorage storage(path, cv::FileStorage::WRITE);
    storage << "name" << "not a matrix";
    storage << "H13" << m;
  }
  EXPECT_NEAR((load_homography(path) - H).norm(), 0.0, 1e-12);
}

TEST_F(HomographyFile, ReadsNineNumbersRowByRow) {
  const std::string path = write("H1to3p", "1 2 3\n4 5 6\n7 8 10\n");
  Eigen::Matrix3d H;
  H << 1, 2, 3, 4, 5, 6, 7, 8, 10;
  EXPECT_EQ(load_homography(path), H);
}

TEST_F(HomographyFile, RejectsAMissingFileTooFewNumbersOrTrailingText) {
  EXPECT_THAT([&] { load_homography((dir_ / "absent").string()); }, ThrowsMessage<InputError>(HasSubstr("does not exist")));
  const std::string eight = write("eight", "1 2 3 4 5 6 7 8");
  EXPECT_THAT([&] { load_homography(eight); }, ThrowsMessage<InputError>(HasSubstr("no invertible 3×3 matrix")));
  const std::string trailing = write("trailing", "1 0 0 0 1 0 0 0 1 extra");
  EXPECT_THROW(load_homography(trailing), InputError);
  const std::string singular = write("singular", "1 2 3 2 4 6 0 0 1");
  EXPECT_THROW(load_homography(singular), InputError);
  const std::string broken = write("broken.xml", "<?xml version=\"1.0\"?><opencv_storage><H>");
  EXPECT_THROW(load_homography(broken), InputError);
}

}  // namespace
}  // namespace vsnav::vision
