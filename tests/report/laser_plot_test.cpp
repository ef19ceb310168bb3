#include "vsnav/report/laser_plot.hpp"

#include <cairo.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <random>

#include "laser/scan_scenes.hpp"

namespace vsnav::report {
namespace {

namespace fs = std::filesystem;

// How many pixels of the PNG are within a few 8-bit levels of `colour` (opaque, premultiplied ARGB32).
int pixels_of(const fs::path& png, const Color& colour) {
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create_from_png(png.c_str()), cairo_surface_destroy);
  EXPECT_EQ(cairo_surface_status(surface.get()), CAIRO_STATUS_SUCCESS) << png;
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  int count = 0;
  for (int y = 0; y < cairo_image_surface_get_height(surface.get()); ++y) {
    for (int x = 0; x < cairo_image_surface_get_width(surface.get()); ++x) {
      std::uint32_t pixel = 0;
      std::memcpy(&pixel, data + y * stride + 4 * x, sizeof pixel);
      const auto near = [&](int shift, double value) {
        return std::abs(static_cast<double>((pixel >> shift) & 0xffU) / 255.0 - value) < 0.04;
      };
      count += near(16, colour.r) && near(8, colour.g) && near(0, colour.b) ? 1 : 0;
    }
  }
  return count;
}

class LaserPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    png_ = fs::temp_directory_path() /
           ("vsnav_laser_plot_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".png");
  }
  void TearDown() override { fs::remove(png_); }
  fs::path png_;
};

TEST_F(LaserPlot, DrawsEachObstacleInItsPaletteColour) {
  testutil::Scene scene;
  scene.box({2.0, 1.0}, 0.5, 0.5, 0.3).circle({2.0, -1.0}, 0.3);
  laser::ObstacleModel model;
  ASSERT_EQ(model.update(testutil::cast_scan(scene)), 2U);
  save_laser_figure(model, png_, "two obstacles");
  EXPECT_GT(pixels_of(png_, palette(0)), 200);
  EXPECT_GT(pixels_of(png_, palette(1)), 200);
  EXPECT_LT(pixels_of(png_, palette(2)), 20);  // and no third one
}

TEST_F(LaserPlot, MarksTheIsolatedReturnsItRemoved) {
  testutil::Scene scene;
  scene.polyline({{2.0, -3.0}, {2.0, 3.0}});
  laser::LaserScan scan = testutil::cast_scan(scene);
  laser::ObstacleModel clean;
  clean.update(scan);
  save_laser_figure(clean, png_, "clean");
  const int red_clean = pixels_of(png_, palette(3));
  std::mt19937_64 rng(1);
  testutil::add_salt_pepper_and_nan(scan, 0.05, rng);
  laser::ObstacleModel noisy;
  noisy.update(scan);
  save_laser_figure(noisy, png_, "noisy");
  EXPECT_GT(pixels_of(png_, palette(3)), red_clean + 100);  // the red crosses of the removed points
}

}  // namespace
}  // namespace vsnav::report
