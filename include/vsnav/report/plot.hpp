#pragma once

// Plots for people who would rather look than read: trajectories, time series, bar charts, maps.
// A small matplotlib-like layer on Cairo (PNG, SVG and PDF from the same drawing code): a Figure is a
// grid of Axes; an Axes collects what to draw in data coordinates and lays out ticks, labels and a
// legend when the figure is saved. Coordinates are data units; sizes (line widths, markers, fonts)
// are device pixels of the PNG (points in SVG/PDF).

#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace vsnav::report {

struct Color {
  double r = 0.0;  //!< red in [0, 1]
  double g = 0.0;  //!< green in [0, 1]
  double b = 0.0;  //!< blue in [0, 1]
  double a = 1.0;  //!< opacity in [0, 1]

  /// The same colour with opacity `alpha`.
  Color with_alpha(double alpha) const { return {r, g, b, alpha}; }
};

namespace colors {
inline constexpr Color black{0.0, 0.0, 0.0};
inline constexpr Color white{1.0, 1.0, 1.0};
inline constexpr Color grey{0.5, 0.5, 0.5};
inline constexpr Color light_grey{0.85, 0.85, 0.85};
}  // namespace colors

/// The i-th colour of a ten-colour qualitative palette (matplotlib's "tab10"), cycling after ten.
Color palette(std::size_t index);

enum class Dash { solid, dashed, dotted };
enum class Marker { circle, square, cross, triangle };

struct LineStyle {
  Color color = palette(0);
  double width = 1.5;  //!< [px]
  Dash dash = Dash::solid;
  std::string label;  //!< legend entry; empty = not in the legend
};

struct MarkerStyle {
  Color color = palette(0);
  double size = 3.0;  //!< [px] radius of the marker
  Marker marker = Marker::circle;
  std::string label;
};

struct FillStyle {
  Color fill = palette(0).with_alpha(0.3);
  Color stroke = palette(0);
  double stroke_width = 1.0;  //!< [px]; 0 = no outline
  std::string label;
};

/// One series of a grouped bar chart: one value per category.
struct BarSeries {
  std::string label;
  std::vector<double> values;
  Color color = palette(0);
};

enum class LegendPlace { upper_right, upper_left, lower_right, lower_left };

/// "Nice" tick positions (1, 2 or 5 times a power of ten) covering [lo, hi] with at most about
/// `max_ticks` ticks. Returns {lo} when the range is empty.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks = 7);

/// One plot area. Methods return *this so that calls chain. Non-finite values (NaN, ±inf) split a
/// line into pieces and are skipped by markers: a time series with a gap draws as one.
class Axes {
 public:
  Axes& title(std::string text);
  Axes& xlabel(std::string text);
  Axes& ylabel(std::string text);
  /// One data unit is as long on x as on y (maps, trajectories).
  Axes& equal_aspect(bool on = true);
  /// Fixes the visible range instead of fitting the data.
  Axes& x_limits(double lo, double hi);
  Axes& y_limits(double lo, double hi);
  Axes& grid(bool on = true);
  Axes& legend(LegendPlace place = LegendPlace::upper_right);

  Axes& line(std::span<const double> x, std::span<const double> y, const LineStyle& style = {});
  Axes& line(std::span<const Eigen::Vector2d> points, const LineStyle& style = {});
  /// A piecewise-constant signal: y[i] holds from x[i] to x[i+1] (behaviours, switching states).
  Axes& step(std::span<const double> x, std::span<const double> y, const LineStyle& style = {});
  Axes& scatter(std::span<const double> x, std::span<const double> y, const MarkerStyle& style = {});
  Axes& scatter(std::span<const Eigen::Vector2d> points, const MarkerStyle& style = {});
  /// A closed polygon (walls are lines; boxes, footprints and regions are polygons).
  Axes& polygon(std::span<const Eigen::Vector2d> vertices, const FillStyle& style = {});
  Axes& circle(const Eigen::Vector2d& center, double radius, const FillStyle& style = {});
  Axes& arrow(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const LineStyle& style = {});
  Axes& horizontal_line(double y, const LineStyle& style = {});
  Axes& vertical_line(double x, const LineStyle& style = {});
  Axes& text(const Eigen::Vector2d& at, std::string text, Color color = colors::black, double size_px = 11.0);
  /// Grouped bars, one group per category along x, one bar per series in each group.
  Axes& bars(std::vector<std::string> categories, std::vector<BarSeries> series);

 private:
  friend class AxesPainter;  // src/report/plot.cpp: lays out and draws what was collected

  struct LineItem {
    std::vector<Eigen::Vector2d> points;
    LineStyle style;
  };
  struct MarkerItem {
    std::vector<Eigen::Vector2d> points;
    MarkerStyle style;
  };
  struct PolygonItem {
    std::vector<Eigen::Vector2d> vertices;
    FillStyle style;
  };
  struct CircleItem {
    Eigen::Vector2d center;
    double radius;
    FillStyle style;
  };
  struct ArrowItem {
    Eigen::Vector2d from;
    Eigen::Vector2d to;
    LineStyle style;
  };
  struct RuleItem {  // a line across the whole plot area
    bool horizontal;
    double value;
    LineStyle style;
  };
  struct TextItem {
    Eigen::Vector2d at;
    std::string text;
    Color color;
    double size_px;
  };
  struct BarItem {
    std::vector<std::string> categories;
    std::vector<BarSeries> series;
  };
  using Item = std::variant<LineItem, MarkerItem, PolygonItem, CircleItem, ArrowItem, RuleItem, TextItem, BarItem>;

  std::vector<Item> items_;
  std::string title_;
  std::string xlabel_;
  std::string ylabel_;
  bool equal_aspect_ = false;
  bool grid_ = true;
  std::optional<std::pair<double, double>> x_limits_;
  std::optional<std::pair<double, double>> y_limits_;
  std::optional<LegendPlace> legend_;
};

/// A grid of rows × cols Axes drawn on one page of width × height pixels.
class Figure {
 public:
  Figure(int rows = 1, int cols = 1, int width_px = 800, int height_px = 600);

  /// The Axes at (row, col), counted from the top left. Throws InputError outside the grid.
  Axes& axes(int row = 0, int col = 0);
  Figure& title(std::string text);

  /// Writes the figure; the format follows the extension: .png, .svg or .pdf. Throws InputError for
  /// another extension or a file that cannot be written (the message names the path).
  void save(const std::filesystem::path& path) const;

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }

 private:
  int rows_;
  int cols_;
  int width_px_;
  int height_px_;
  std::string title_;
  std::vector<Axes> axes_;
};

}  // namespace vsnav::report
