#include "vsnav/report/plot.hpp"

#include <cairo.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "support/random.hpp"
#include "vsnav/error.hpp"

namespace vsnav::report {
namespace {

using ::testing::HasSubstr;

// A PNG read back into memory, to look at what was drawn.
class Picture {
 public:
  explicit Picture(const std::filesystem::path& path)
      : surface_(cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy) {
    EXPECT_EQ(cairo_surface_status(surface_.get()), CAIRO_STATUS_SUCCESS) << path;
    cairo_surface_flush(surface_.get());
  }

  int width() const { return cairo_image_surface_get_width(surface_.get()); }
  int height() const { return cairo_image_surface_get_height(surface_.get()); }

  // Whether the pixel is close to an opaque colour (premultiplied ARGB32, 8 bits per channel).
  bool is(int x, int y, const Color& c) const {
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    std::uint32_t pixel = 0;
    std::memcpy(&pixel, data + y * stride + 4 * x, sizeof pixel);
    const auto channel = [&](int shift) { return static_cast<double>((pixel >> shift) & 0xffU) / 255.0; };
    constexpr double tolerance = 0.04;  // a few levels of 8-bit rounding
    return std::abs(channel(16) - c.r) < tolerance && std::abs(channel(8) - c.g) < tolerance &&
           std::abs(channel(0) - c.b) < tolerance;
  }

  int count(const Color& c) const {
    int n = 0;
    for (int y = 0; y < height(); ++y) {
      for (int x = 0; x < width(); ++x) {
        n += is(x, y, c) ? 1 : 0;
      }
    }
    return n;
  }

 private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
};

constexpr Color kRed{1.0, 0.0, 0.0};

class PlotFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("vsnav_plot_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::filesystem::path file(const std::string& name) const { return directory_ / name; }

 private:
  std::filesystem::path directory_;
};

TEST(NiceTicks, CoverTheRangeWithRoundSteps) {
  testutil::Rng rng(11);
  const int cases = testutil::property_cases(500);
  for (int i = 0; i < cases; ++i) {
    const double lo = testutil::uniform(rng, -1e3, 1e3);
    const double span = std::pow(10.0, testutil::uniform(rng, -4.0, 4.0));
    const auto ticks = nice_ticks(lo, lo + span, 7);
    ASSERT_GE(ticks.size(), 2U) << "[" << lo << ", " << lo + span << "]";
    ASSERT_LE(ticks.size(), 8U);
    const double step = ticks[1] - ticks[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1.0) < 1e-6 || std::abs(mantissa - 2.0) < 1e-6 ||
                std::abs(mantissa - 5.0) < 1e-6)
        << "step " << step;
    EXPECT_GE(ticks.front(), lo - 1e-9 * span);
    EXPECT_LE(ticks.back(), lo + span + 1e-9 * span);
    // No more than one step is left uncovered at either end.
    EXPECT_LT(ticks.front() - lo, step + 1e-9 * span);
    EXPECT_LT(lo + span - ticks.back(), step + 1e-9 * span);
  }
}

TEST(NiceTicks, AnEmptyRangeGivesOneTick) { EXPECT_EQ(nice_ticks(3.0, 3.0), std::vector<double>{3.0}); }

TEST_F(PlotFiles, APolygonFillsWhereItsDataCoordinatesAre) {
  Figure figure(1, 1, 400, 400);
  const std::vector<Eigen::Vector2d> left_half{{0.0, 0.0}, {0.5, 0.0}, {0.5, 1.0}, {0.0, 1.0}};
  figure.axes().x_limits(0.0, 1.0).y_limits(0.0, 1.0).grid(false).polygon(left_half, {kRed, kRed, 0.0, {}});
  figure.save(file("half.png"));

  const Picture picture(file("half.png"));
  ASSERT_EQ(picture.width(), 400);
  ASSERT_EQ(picture.height(), 400);
  // The plot area takes most of the page: a point at 30 % of the width is at data x ≈ 0.2, one at 80 % at x ≈ 0.8.
  EXPECT_TRUE(picture.is(120, 200, kRed));
  EXPECT_TRUE(picture.is(320, 200, colors::white));
}

TEST_F(PlotFiles, EqualAspectDrawsACircleRound) {
  Figure figure(1, 1, 800, 400);
  figure.axes().equal_aspect().grid(false).circle({0.0, 0.0}, 1.0, {kRed, kRed, 0.0, {}});
  figure.save(file("circle.png"));

  const Picture picture(file("circle.png"));
  // Find the red disc's extent along its middle row and column.
  int min_x = picture.width(), max_x = -1, min_y = picture.height(), max_y = -1;
  for (int y = 0; y < picture.height(); ++y) {
    for (int x = 0; x < picture.width(); ++x) {
      if (picture.is(x, y, kRed)) {
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
    }
  }
  ASSERT_GT(max_x, min_x);
  EXPECT_NEAR(max_x - min_x, max_y - min_y, 2.0);  // anti-aliased edges: a pixel each side
  EXPECT_GT(max_y - min_y, 250);                   // and the disc fills the page's height
}

TEST_F(PlotFiles, ANonFiniteValueLeavesAGapInALine) {
  const auto draw = [&](double middle, const std::string& name) {
    Figure figure(1, 1, 400, 300);
    const std::vector<double> x{0.0, 1.0, 2.0, 3.0};
    const std::vector<double> y{0.0, 1.0, middle, 1.0};
    figure.axes().grid(false).x_limits(0.0, 3.0).y_limits(-0.1, 1.1).line(x, y, {kRed, 3.0, Dash::solid, {}});
    figure.save(file(name));
    return Picture(file(name)).count(kRed);
  };
  const int whole = draw(0.0, "whole.png");
  const int with_gap = draw(std::numeric_limits<double>::quiet_NaN(), "gap.png");
  EXPECT_GT(whole, 0);
  // The two segments that touch the missing value are not drawn: about two thirds of the ink go.
  EXPECT_LT(with_gap, whole / 2);
  EXPECT_GT(with_gap, 0);
}

TEST_F(PlotFiles, ALegendShowsLabelledSeries) {
  const auto draw = [&](bool legend, const std::string& name) {
    Figure figure(1, 1, 400, 300);
    auto& axes = figure.axes().grid(false);
    const std::vector<double> x{0.0, 1.0};
    const std::vector<double> y{0.0, 0.0};
    axes.line(x, y, {kRed, 2.0, Dash::solid, "speed"});
    if (legend) {
      axes.legend(LegendPlace::upper_left);
    }
    figure.save(file(name));
    return Picture(file(name)).count(kRed);
  };
  EXPECT_GT(draw(true, "legend.png"), draw(false, "plain.png"));
}

TEST_F(PlotFiles, BarsAreDrawnInTheirSeriesColour) {
  Figure figure(1, 1, 400, 300);
  figure.axes().bars({"SIFT", "ORB"}, {{"time", {2.0, 1.0}, kRed}}).legend();
  figure.save(file("bars.png"));
  // Two bars of 0.8 category units on a plot area of about 330 × 250 px: thousands of red pixels.
  EXPECT_GT(Picture(file("bars.png")).count(kRed), 5000);
}

TEST_F(PlotFiles, SvgAndPdfAreWrittenByExtension) {
  Figure figure(2, 1);
  figure.title("two panels");
  const std::vector<double> t{0.0, 1.0, 2.0};
  const std::vector<double> v{0.1, 0.2, 0.2};
  figure.axes(0, 0).line(t, v).xlabel("t [s]").ylabel("v [m/s]").title("speed");
  figure.axes(1, 0).step(t, v);
  figure.save(file("figure.svg"));
  figure.save(file("figure.pdf"));

  std::ifstream svg(file("figure.svg"));
  std::string svg_text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_THAT(svg_text, HasSubstr("<svg"));
  std::ifstream pdf(file("figure.pdf"), std::ios::binary);
  std::string pdf_head(4, '\0');
  pdf.read(pdf_head.data(), 4);
  EXPECT_EQ(pdf_head, "%PDF");
}

TEST_F(PlotFiles, AnEmptyFigureStillSaves) {
  Figure(2, 2, 300, 200).save(file("empty.png"));
  const Picture picture(file("empty.png"));
  EXPECT_EQ(picture.width(), 300);
  EXPECT_EQ(picture.height(), 200);
}

TEST_F(PlotFiles, AnUnknownExtensionIsRefusedWithThePath) {
  EXPECT_THAT([&] { Figure().save(file("plot.jpg")); },
              ::testing::ThrowsMessage<InputError>(HasSubstr(".png, .svg or .pdf")));
}

TEST(Plot, AFileThatCannotBeWrittenIsAnInputErrorNamingIt) {
  EXPECT_THAT([] { Figure().save("/nonexistent-directory/plot.png"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("/nonexistent-directory/plot.png")));
}

TEST(Plot, MisuseIsReportedNotDrawn) {
  Figure figure(1, 2);
  EXPECT_THROW(figure.axes(0, 2), InputError);
  EXPECT_THROW(figure.axes(-1, 0), InputError);
  const std::vector<double> three{0.0, 1.0, 2.0};
  const std::vector<double> two{0.0, 1.0};
  EXPECT_THAT([&] { figure.axes().line(three, two); }, ::testing::ThrowsMessage<InputError>(HasSubstr("3 values")));
  EXPECT_THROW(figure.axes().bars({"a", "b"}, {{"s", {1.0}, kRed}}), InputError);
  EXPECT_THROW(figure.axes().x_limits(1.0, 1.0), InputError);
  EXPECT_THROW(Figure(0, 1), InputError);
}

}  // namespace
}  // namespace vsnav::report
