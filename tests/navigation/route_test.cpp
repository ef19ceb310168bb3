#include "vsnav/navigation/route.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "vsnav/error.hpp"
#include "vsnav/navigation/route_folder.hpp"
#include "test_routes.hpp"

namespace {

using vsnav::ConfigError;
using vsnav::InputError;
using vsnav::geometry::Pose2;
using vsnav::navigation::key_view_poses;
using vsnav::navigation::KeyView;
using vsnav::navigation::load_route;
using vsnav::navigation::Route;
using vsnav::navigation::save_route;
using vsnav::navigation::testroutes::key_view;

Route three_key_views() {
  Route route;
  route.key_views.push_back(key_view(1, {1.5, 0.0, 0.0}));
  route.key_views.push_back(key_view(2, {2.0, 1.0, std::acos(-1.0) / 2}));
  route.key_views.push_back(key_view(3, {1.0, 0.0, -0.3}));
  route.key_views[1].landmark_size = Eigen::Vector2d(0.6, 0.8);
  route.key_views[2].landmark.clear();
  return route;
}

// A fresh folder per test, removed after it.
class RouteFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("vsnav_route_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  // Saves the three key views, then rewrites route.yaml with `edit` applied to its text.
  void save_and_edit(const std::function<void(std::string&)>& edit) const {
    save_route(three_key_views(), folder_);
    const std::filesystem::path file = folder_ / "route.yaml";
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    edit(text);
    std::ofstream(file) << text;
  }

  // The key path of the ConfigError that loading the folder throws; fails the test without one.
  std::string load_error() const {
    try {
      load_route(folder_);
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), testing::HasSubstr("route.yaml"));  // which file
      return e.key_path();
    }
    ADD_FAILURE() << "no ConfigError";
    return "";
  }

  std::filesystem::path folder_;
};

void replace(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

TEST_F(RouteFolder, SavedRouteLoadsBackTheSameKeyViews) {
  const Route saved = three_key_views();
  save_route(saved, folder_);
  EXPECT_TRUE(std::filesystem::exists(folder_ / "key_00.png"));
  EXPECT_TRUE(std::filesystem::exists(folder_ / "key_02.png"));
  const Route loaded = load_route(folder_);
  ASSERT_EQ(loaded.key_views.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const KeyView& a = saved.key_views[i];
    const KeyView& b = loaded.key_views[i];
    EXPECT_EQ(b.landmark, a.landmark) << i;
    EXPECT_EQ(cv::norm(a.reference_image, b.reference_image, cv::NORM_INF), 0.0) << i;  // PNG is lossless
    for (std::size_t c = 0; c < 4; ++c) {
      EXPECT_NEAR((b.reference_corners[c] - a.reference_corners[c]).norm(), 0.0, 1e-9) << i << " " << c;
    }
    EXPECT_EQ(b.landmark_size.has_value(), a.landmark_size.has_value()) << i;
    EXPECT_NEAR(b.previous_T_key.x, a.previous_T_key.x, 1e-9) << i;
    EXPECT_NEAR(b.previous_T_key.y, a.previous_T_key.y, 1e-9) << i;
    EXPECT_NEAR(b.previous_T_key.theta, a.previous_T_key.theta, 1e-9) << i;
  }
  EXPECT_NEAR((*loaded.key_views[1].landmark_size - Eigen::Vector2d(0.6, 0.8)).norm(), 0.0, 1e-12);
}

TEST(Route, KeyViewPosesComposeTheTaughtRelativePoses) {
  const std::vector<Pose2> poses = key_view_poses(three_key_views());
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_NEAR(poses[0].x, 1.5, 1e-12);
  // 2 m ahead and 1 m left of the first, turned left by 90°; then 1 m ahead of that, along +y.
  EXPECT_NEAR(poses[1].x, 3.5, 1e-12);
  EXPECT_NEAR(poses[1].y, 1.0, 1e-12);
  EXPECT_NEAR(poses[2].x, 3.5, 1e-12);
  EXPECT_NEAR(poses[2].y, 2.0, 1e-12);
  EXPECT_NEAR(poses[2].theta, std::acos(-1.0) / 2 - 0.3, 1e-12);
}

TEST_F(RouteFolder, AFolderWithoutRouteYamlSaysSo) {
  std::filesystem::create_directories(folder_);
  try {
    load_route(folder_);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("no route here"));
    EXPECT_THAT(e.key_path(), testing::EndsWith("route.yaml"));
  }
}

TEST_F(RouteFolder, EachProblemNamesItsKeyPathAndTheFile) {
  save_and_edit([](std::string& text) { replace(text, "version: 1", "version: 2"); });
  EXPECT_EQ(load_error(), "version");
  save_and_edit([](std::string& text) { replace(text, "landmark: poster_1", "colour: red"); });
  EXPECT_EQ(load_error(), "key_views[0].colour");
  save_and_edit([](std::string& text) { replace(text, "[[200.25, 100.5], ", "["); });
  EXPECT_EQ(load_error(), "key_views[0].corners");
  save_and_edit([](std::string& text) { replace(text, "[[200.25, 100.5]", "[[200.25, 900]"); });
  EXPECT_EQ(load_error(), "key_views[0].corners");  // outside the 480 px high image
  save_and_edit([](std::string& text) { replace(text, "key_01.png", "key_09.png"); });
  EXPECT_EQ(load_error(), "key_views[1].image");
  save_and_edit([](std::string& text) { replace(text, "{x: 2, y: 1, heading_deg: 90}", "{x: 2, heading_deg: 90}"); });
  EXPECT_EQ(load_error(), "key_views[1].from_previous.y");
  save_and_edit([](std::string& text) { replace(text, "landmark_size: [0.6, 0.8]", "landmark_size: [0.6, -0.8]"); });
  EXPECT_EQ(load_error(), "key_views[1].landmark_size");
  save_and_edit([](std::string& text) { replace(text, "y: 1,", "y: one,"); });
  EXPECT_EQ(load_error(), "key_views[1].from_previous.y");
  save_and_edit([](std::string& text) { text = "version: 1\nkey_views: []\n"; });
  EXPECT_EQ(load_error(), "key_views");
  save_and_edit([](std::string& text) { text = "version: 1\nkey_views: [\n"; });
  EXPECT_THAT(load_error(), testing::EndsWith("route.yaml"));  // not valid YAML
}

TEST_F(RouteFolder, AnImageOfAnotherSizeIsRefused) {
  save_route(three_key_views(), folder_);
  cv::imwrite((folder_ / "key_02.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(128)));
  EXPECT_EQ(load_error(), "key_views[2].image");
}

TEST(Route, CornersMustGoRoundClockwiseOnTheImage) {
  Route route = three_key_views();
  std::swap(route.key_views[0].reference_corners[1], route.key_views[0].reference_corners[3]);
  try {
    vsnav::navigation::validate(route);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), testing::StartsWith("key_views[0].corners: "));
  }
  EXPECT_THROW(vsnav::navigation::validate(Route{}), InputError);
}

TEST_F(RouteFolder, LandmarkSizesAreReadByNameAndABadOneIsNamedWithItsFile) {
  std::filesystem::create_directories(folder_);
  const std::filesystem::path file = folder_ / vsnav::navigation::kLandmarkSizesFileName;
  std::ofstream(file) << "poster_a: [0.6, 0.8]\nsign: [0.3, 0.2]\n";
  const auto sizes = vsnav::navigation::load_landmark_sizes(file);
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(sizes.at("poster_a"), Eigen::Vector2d(0.6, 0.8));
  EXPECT_EQ(sizes.at("sign"), Eigen::Vector2d(0.3, 0.2));
  for (const auto& [text, key] : {std::pair<const char*, const char*>{"sign: [0.3, -0.2]\n", "sign"},
                                  {"sign: [0.3]\n", "sign"},
                                  {"sign: big\n", "sign"},
                                  {"[0.3, 0.2]\n", ""}}) {
    std::ofstream(file) << text;
    try {
      vsnav::navigation::load_landmark_sizes(file);
      ADD_FAILURE() << "no ConfigError for " << text;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key_path(), key) << text;
      EXPECT_THAT(e.what(), testing::HasSubstr("sizes.yaml"));
    }
  }
  EXPECT_THROW(vsnav::navigation::load_landmark_sizes(folder_ / "none.yaml"), vsnav::InputError);
}

}  // namespace
