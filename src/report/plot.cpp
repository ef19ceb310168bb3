#include "vsnav/report/plot.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>

#include "vsnav/error.hpp"

namespace vsnav::report {

Color palette(std::size_t index) {
  // matplotlib's tab10: distinguishable, colour-blind friendlier than pure RGB.
  static constexpr std::array<Color, 10> tab10{{{0.122, 0.467, 0.706},
                                                {1.000, 0.498, 0.055},
                                                {0.173, 0.627, 0.173},
                                                {0.839, 0.153, 0.157},
                                                {0.580, 0.404, 0.741},
                                                {0.549, 0.337, 0.294},
                                                {0.890, 0.467, 0.761},
                                                {0.498, 0.498, 0.498},
                                                {0.737, 0.741, 0.133},
                                                {0.090, 0.745, 0.812}}};
  return tab10[index % tab10.size()];
}

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || max_ticks < 2) {
    return {lo};
  }
  const double raw_step = (hi - lo) / (max_ticks - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  double step = magnitude;
  for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
    step = factor * magnitude;
    if (step >= raw_step) {
      break;
    }
  }
  std::vector<double> ticks;
  // A tolerance of a millionth of a step keeps the end ticks that rounding would drop.
  const double tolerance = step * 1e-6;
  for (double tick = std::ceil((lo - tolerance) / step) * step; tick <= hi + tolerance; tick += step) {
    ticks.push_back(std::abs(tick) < tolerance ? 0.0 : tick);
  }
  return ticks;
}

namespace {

bool is_finite(const Eigen::Vector2d& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

std::vector<Eigen::Vector2d> zip(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) {
    throw InputError("plot: x has " + std::to_string(x.size()) + " values but y has " + std::to_string(y.size()));
  }
  std::vector<Eigen::Vector2d> points(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    points[i] = {x[i], y[i]};
  }
  return points;
}

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void set_line(cairo_t* cr, const LineStyle& style) {
  set_color(cr, style.color);
  cairo_set_line_width(cr, style.width);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  switch (style.dash) {
    case Dash::solid:
      cairo_set_dash(cr, nullptr, 0, 0.0);
      break;
    case Dash::dashed: {
      const std::array<double, 2> pattern{6.0 * style.width, 4.0 * style.width};
      cairo_set_dash(cr, pattern.data(), pattern.size(), 0.0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    }
    case Dash::dotted: {
      const std::array<double, 2> pattern{0.0, 3.0 * style.width};
      cairo_set_dash(cr, pattern.data(), pattern.size(), 0.0);
      break;
    }
  }
}

void set_font(cairo_t* cr, double size_px, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_px);
}

double text_width(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return extents.x_advance;
}

// Draws `text` with its anchor at (x, y): h_align 0 left, 0.5 centre, 1 right; v_align likewise from
// the top (0) to the baseline-ish bottom (1).
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double h_align, double v_align) {
  cairo_font_extents_t font;
  cairo_font_extents(cr, &font);
  const double width = text_width(cr, text);
  const double height = font.ascent;
  cairo_move_to(cr, x - h_align * width, y - v_align * height + height);
  cairo_show_text(cr, text.c_str());
}

std::string format_tick(double value, double step) {
  std::array<char, 32> buffer{};
  const double magnitude = std::max(std::abs(value), std::abs(step));
  if (magnitude >= 1e5 || (magnitude > 0.0 && magnitude < 1e-3)) {
    std::snprintf(buffer.data(), buffer.size(), "%.3g", value);
  } else {
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    std::snprintf(buffer.data(), buffer.size(), "%.*f", decimals, value);
  }
  return buffer.data();
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();

  void include(double v) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  bool empty() const { return !(hi >= lo); }
  double span() const { return hi - lo; }
};

// Widens an empty or degenerate range so that a plot of one value or none still has an extent.
Range padded(Range r, bool fitted) {
  if (r.empty()) {
    return {0.0, 1.0};
  }
  if (r.span() <= 0.0) {
    const double half = r.lo == 0.0 ? 1.0 : 0.1 * std::abs(r.lo);
    return {r.lo - half, r.hi + half};
  }
  if (fitted) {
    const double margin = 0.05 * r.span();
    return {r.lo - margin, r.hi + margin};
  }
  return r;
}

struct Rect {
  double x, y, width, height;
};

}  // namespace

class AxesPainter {
 public:
  AxesPainter(const Axes& axes, cairo_t* cr, const Rect& cell) : axes_(axes), cr_(cr) {
    const bool has_title = !axes.title_.empty();
    const double left = axes.ylabel_.empty() ? 55.0 : 72.0;
    const double bottom = axes.xlabel_.empty() ? 28.0 : 46.0;
    const double top = has_title ? 30.0 : 12.0;
    area_ = {cell.x + left, cell.y + top, std::max(cell.width - left - 16.0, 10.0),
             std::max(cell.height - top - bottom, 10.0)};
    compute_limits();
  }

  void paint() {
    paint_grid();
    cairo_save(cr_);
    cairo_rectangle(cr_, area_.x, area_.y, area_.width, area_.height);
    cairo_clip(cr_);
    for (const auto& item : axes_.items_) {
      std::visit([this](const auto& i) { paint_item(i); }, item);
    }
    cairo_restore(cr_);
    paint_frame_and_labels();
    if (axes_.legend_) {
      paint_legend(*axes_.legend_);
    }
  }

 private:
  double px(double x) const { return area_.x + (x - x_.lo) / x_.span() * area_.width; }
  double py(double y) const { return area_.y + area_.height - (y - y_.lo) / y_.span() * area_.height; }
  double scale_x() const { return area_.width / x_.span(); }

  const Axes::BarItem* bar_item() const {
    for (const auto& item : axes_.items_) {
      if (const auto* bars = std::get_if<Axes::BarItem>(&item)) {
        return bars;
      }
    }
    return nullptr;
  }

  void compute_limits() {
    Range x;
    Range y;
    const auto include_point = [&](const Eigen::Vector2d& p) {
      if (is_finite(p)) {
        x.include(p.x());
        y.include(p.y());
      }
    };
    for (const auto& item : axes_.items_) {
      if (const auto* line = std::get_if<Axes::LineItem>(&item)) {
        std::for_each(line->points.begin(), line->points.end(), include_point);
      } else if (const auto* markers = std::get_if<Axes::MarkerItem>(&item)) {
        std::for_each(markers->points.begin(), markers->points.end(), include_point);
      } else if (const auto* polygon = std::get_if<Axes::PolygonItem>(&item)) {
        std::for_each(polygon->vertices.begin(), polygon->vertices.end(), include_point);
      } else if (const auto* circle = std::get_if<Axes::CircleItem>(&item)) {
        include_point(circle->center - Eigen::Vector2d::Constant(circle->radius));
        include_point(circle->center + Eigen::Vector2d::Constant(circle->radius));
      } else if (const auto* arrow = std::get_if<Axes::ArrowItem>(&item)) {
        include_point(arrow->from);
        include_point(arrow->to);
      } else if (const auto* rule = std::get_if<Axes::RuleItem>(&item)) {
        (rule->horizontal ? y : x).include(rule->value);
      } else if (const auto* text = std::get_if<Axes::TextItem>(&item)) {
        include_point(text->at);
      } else if (const auto* bars = std::get_if<Axes::BarItem>(&item)) {
        x.include(-0.5);
        x.include(static_cast<double>(bars->categories.size()) - 0.5);
        y.include(0.0);
        for (const auto& series : bars->series) {
          std::for_each(series.values.begin(), series.values.end(), [&](double v) { y.include(v); });
        }
      }
    }
    const bool has_bars = bar_item() != nullptr;
    x_ = axes_.x_limits_ ? Range{axes_.x_limits_->first, axes_.x_limits_->second} : padded(x, !has_bars);
    y_ = axes_.y_limits_ ? Range{axes_.y_limits_->first, axes_.y_limits_->second} : padded(y, true);
    if (has_bars && !axes_.y_limits_ && y.lo >= 0.0) {
      y_.lo = 0.0;  // bars grow from zero
    }
    if (axes_.equal_aspect_) {
      // Widen the range that is too short so that one unit spans as many pixels on both axes.
      const double units_per_px = std::max(x_.span() / area_.width, y_.span() / area_.height);
      const double x_extra = 0.5 * (units_per_px * area_.width - x_.span());
      const double y_extra = 0.5 * (units_per_px * area_.height - y_.span());
      x_ = {x_.lo - x_extra, x_.hi + x_extra};
      y_ = {y_.lo - y_extra, y_.hi + y_extra};
    }
  }

  void paint_grid() {
    set_color(cr_, colors::white);
    cairo_rectangle(cr_, area_.x, area_.y, area_.width, area_.height);
    cairo_fill(cr_);
    if (!axes_.grid_) {
      return;
    }
    set_line(cr_, {colors::light_grey, 0.8, Dash::solid, {}});
    if (bar_item() == nullptr) {
      for (const double t : nice_ticks(x_.lo, x_.hi)) {
        cairo_move_to(cr_, px(t), area_.y);
        cairo_line_to(cr_, px(t), area_.y + area_.height);
      }
    }
    for (const double t : nice_ticks(y_.lo, y_.hi)) {
      cairo_move_to(cr_, area_.x, py(t));
      cairo_line_to(cr_, area_.x + area_.width, py(t));
    }
    cairo_stroke(cr_);
  }

  void trace(const std::vector<Eigen::Vector2d>& points) {
    bool pen_down = false;
    for (const auto& p : points) {
      if (!is_finite(p)) {
        pen_down = false;
        continue;
      }
      if (pen_down) {
        cairo_line_to(cr_, px(p.x()), py(p.y()));
      } else {
        cairo_move_to(cr_, px(p.x()), py(p.y()));
        pen_down = true;
      }
    }
  }

  void fill_and_stroke(const FillStyle& style) {
    set_color(cr_, style.fill);
    cairo_fill_preserve(cr_);
    if (style.stroke_width > 0.0) {
      set_line(cr_, {style.stroke, style.stroke_width, Dash::solid, {}});
      cairo_stroke(cr_);
    } else {
      cairo_new_path(cr_);
    }
  }

  void paint_item(const Axes::LineItem& line) {
    trace(line.points);
    set_line(cr_, line.style);
    cairo_stroke(cr_);
  }

  void paint_marker(const MarkerStyle& style, double x, double y) {
    const double s = style.size;
    switch (style.marker) {
      case Marker::circle:
        cairo_new_sub_path(cr_);
        cairo_arc(cr_, x, y, s, 0.0, 2.0 * std::numbers::pi);
        cairo_fill(cr_);
        break;
      case Marker::square:
        cairo_rectangle(cr_, x - s, y - s, 2.0 * s, 2.0 * s);
        cairo_fill(cr_);
        break;
      case Marker::triangle:
        cairo_move_to(cr_, x, y - s * 1.2);
        cairo_line_to(cr_, x + s, y + s * 0.8);
        cairo_line_to(cr_, x - s, y + s * 0.8);
        cairo_close_path(cr_);
        cairo_fill(cr_);
        break;
      case Marker::cross:
        cairo_set_line_width(cr_, std::max(1.0, 0.5 * s));
        cairo_move_to(cr_, x - s, y - s);
        cairo_line_to(cr_, x + s, y + s);
        cairo_move_to(cr_, x - s, y + s);
        cairo_line_to(cr_, x + s, y - s);
        cairo_stroke(cr_);
        break;
    }
  }

  void paint_item(const Axes::MarkerItem& markers) {
    set_color(cr_, markers.style.color);
    for (const auto& p : markers.points) {
      if (is_finite(p)) {
        paint_marker(markers.style, px(p.x()), py(p.y()));
      }
    }
  }

  void paint_item(const Axes::PolygonItem& polygon) {
    trace(polygon.vertices);
    cairo_close_path(cr_);
    fill_and_stroke(polygon.style);
  }

  void paint_item(const Axes::CircleItem& circle) {
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, px(circle.center.x()), py(circle.center.y()), circle.radius * scale_x(), 0.0, 2.0 * std::numbers::pi);
    fill_and_stroke(circle.style);
  }

  void paint_item(const Axes::ArrowItem& arrow) {
    const double x0 = px(arrow.from.x());
    const double y0 = py(arrow.from.y());
    const double x1 = px(arrow.to.x());
    const double y1 = py(arrow.to.y());
    set_line(cr_, arrow.style);
    cairo_move_to(cr_, x0, y0);
    cairo_line_to(cr_, x1, y1);
    cairo_stroke(cr_);
    const double angle = std::atan2(y1 - y0, x1 - x0);
    const double head = 4.0 + 2.5 * arrow.style.width;  // [px]
    cairo_move_to(cr_, x1, y1);
    cairo_line_to(cr_, x1 - head * std::cos(angle - 0.4), y1 - head * std::sin(angle - 0.4));
    cairo_line_to(cr_, x1 - head * std::cos(angle + 0.4), y1 - head * std::sin(angle + 0.4));
    cairo_close_path(cr_);
    cairo_fill(cr_);
  }

  void paint_item(const Axes::RuleItem& rule) {
    if (rule.horizontal) {
      cairo_move_to(cr_, area_.x, py(rule.value));
      cairo_line_to(cr_, area_.x + area_.width, py(rule.value));
    } else {
      cairo_move_to(cr_, px(rule.value), area_.y);
      cairo_line_to(cr_, px(rule.value), area_.y + area_.height);
    }
    set_line(cr_, rule.style);
    cairo_stroke(cr_);
  }

  void paint_item(const Axes::TextItem& text) {
    set_color(cr_, text.color);
    set_font(cr_, text.size_px);
    draw_text(cr_, text.text, px(text.at.x()), py(text.at.y()), 0.0, 1.0);
  }

  void paint_item(const Axes::BarItem& bars) {
    const double group_width = 0.8;  // [category units] the rest is the gap between groups
    const double count = static_cast<double>(std::max<std::size_t>(bars.series.size(), 1));
    const double bar_width = group_width / count;
    for (std::size_t s = 0; s < bars.series.size(); ++s) {
      const auto& series = bars.series[s];
      for (std::size_t c = 0; c < series.values.size() && c < bars.categories.size(); ++c) {
        const double value = series.values[c];
        if (!std::isfinite(value)) {
          continue;
        }
        const double left = static_cast<double>(c) - 0.5 * group_width + static_cast<double>(s) * bar_width;
        const double x0 = px(left);
        const double x1 = px(left + bar_width);
        const double y0 = py(0.0);
        const double y1 = py(value);
        cairo_rectangle(cr_, x0, std::min(y0, y1), x1 - x0, std::abs(y1 - y0));
        fill_and_stroke({series.color, series.color, 0.0, {}});
      }
    }
  }

  void paint_frame_and_labels() {
    set_line(cr_, {colors::black, 1.0, Dash::solid, {}});
    cairo_rectangle(cr_, area_.x, area_.y, area_.width, area_.height);
    cairo_stroke(cr_);
    set_font(cr_, 10.0);
    set_color(cr_, colors::black);
    const double tick_length = 4.0;  // [px]
    if (const auto* bars = bar_item()) {
      for (std::size_t c = 0; c < bars->categories.size(); ++c) {
        draw_text(cr_, bars->categories[c], px(static_cast<double>(c)), area_.y + area_.height + tick_length + 2.0,
                  0.5, 0.0);
      }
    } else {
      const auto ticks = nice_ticks(x_.lo, x_.hi);
      const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
      for (const double t : ticks) {
        cairo_move_to(cr_, px(t), area_.y + area_.height);
        cairo_line_to(cr_, px(t), area_.y + area_.height + tick_length);
        cairo_stroke(cr_);
        draw_text(cr_, format_tick(t, step), px(t), area_.y + area_.height + tick_length + 2.0, 0.5, 0.0);
      }
    }
    const auto ticks = nice_ticks(y_.lo, y_.hi);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    for (const double t : ticks) {
      cairo_move_to(cr_, area_.x - tick_length, py(t));
      cairo_line_to(cr_, area_.x, py(t));
      cairo_stroke(cr_);
      draw_text(cr_, format_tick(t, step), area_.x - tick_length - 3.0, py(t), 1.0, 0.5);
    }
    set_font(cr_, 11.0);
    if (!axes_.xlabel_.empty()) {
      draw_text(cr_, axes_.xlabel_, area_.x + 0.5 * area_.width, area_.y + area_.height + 24.0, 0.5, 0.0);
    }
    if (!axes_.ylabel_.empty()) {
      cairo_save(cr_);
      cairo_translate(cr_, area_.x - 58.0, area_.y + 0.5 * area_.height);
      cairo_rotate(cr_, -0.5 * std::numbers::pi);
      draw_text(cr_, axes_.ylabel_, 0.0, 0.0, 0.5, 0.0);
      cairo_restore(cr_);
    }
    if (!axes_.title_.empty()) {
      set_font(cr_, 12.0, true);
      draw_text(cr_, axes_.title_, area_.x + 0.5 * area_.width, area_.y - 20.0, 0.5, 0.0);
    }
  }

  struct LegendEntry {
    std::string label;
    std::variant<LineStyle, MarkerStyle, FillStyle> swatch;
  };

  std::vector<LegendEntry> legend_entries() const {
    std::vector<LegendEntry> entries;
    for (const auto& item : axes_.items_) {
      if (const auto* line = std::get_if<Axes::LineItem>(&item); line && !line->style.label.empty()) {
        entries.push_back({line->style.label, line->style});
      } else if (const auto* markers = std::get_if<Axes::MarkerItem>(&item); markers && !markers->style.label.empty()) {
        entries.push_back({markers->style.label, markers->style});
      } else if (const auto* polygon = std::get_if<Axes::PolygonItem>(&item);
                 polygon && !polygon->style.label.empty()) {
        entries.push_back({polygon->style.label, polygon->style});
      } else if (const auto* circle = std::get_if<Axes::CircleItem>(&item); circle && !circle->style.label.empty()) {
        entries.push_back({circle->style.label, circle->style});
      } else if (const auto* rule = std::get_if<Axes::RuleItem>(&item); rule && !rule->style.label.empty()) {
        entries.push_back({rule->style.label, rule->style});
      } else if (const auto* arrow = std::get_if<Axes::ArrowItem>(&item); arrow && !arrow->style.label.empty()) {
        entries.push_back({arrow->style.label, arrow->style});
      } else if (const auto* bars = std::get_if<Axes::BarItem>(&item)) {
        for (const auto& series : bars->series) {
          if (!series.label.empty()) {
            entries.push_back({series.label, FillStyle{series.color, series.color, 0.0, {}}});
          }
        }
      }
    }
    return entries;
  }

  void paint_legend(LegendPlace place) {
    const auto entries = legend_entries();
    if (entries.empty()) {
      return;
    }
    set_font(cr_, 10.0);
    double widest = 0.0;
    for (const auto& entry : entries) {
      widest = std::max(widest, text_width(cr_, entry.label));
    }
    const double row = 15.0;      // [px]
    const double swatch = 22.0;   // [px]
    const double padding = 6.0;   // [px]
    const double width = padding * 3.0 + swatch + widest;
    const double height = padding * 2.0 + row * static_cast<double>(entries.size());
    const bool right = place == LegendPlace::upper_right || place == LegendPlace::lower_right;
    const bool upper = place == LegendPlace::upper_right || place == LegendPlace::upper_left;
    const double x = right ? area_.x + area_.width - width - 8.0 : area_.x + 8.0;
    const double y = upper ? area_.y + 8.0 : area_.y + area_.height - height - 8.0;
    set_color(cr_, colors::white.with_alpha(0.85));
    cairo_rectangle(cr_, x, y, width, height);
    cairo_fill_preserve(cr_);
    set_line(cr_, {colors::grey, 0.8, Dash::solid, {}});
    cairo_stroke(cr_);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double centre_y = y + padding + row * (static_cast<double>(i) + 0.5);
      const double sx = x + padding;
      if (const auto* line = std::get_if<LineStyle>(&entries[i].swatch)) {
        set_line(cr_, *line);
        cairo_move_to(cr_, sx, centre_y);
        cairo_line_to(cr_, sx + swatch, centre_y);
        cairo_stroke(cr_);
      } else if (const auto* marker = std::get_if<MarkerStyle>(&entries[i].swatch)) {
        set_color(cr_, marker->color);
        paint_marker(*marker, sx + 0.5 * swatch, centre_y);
      } else if (const auto* fill = std::get_if<FillStyle>(&entries[i].swatch)) {
        cairo_rectangle(cr_, sx, centre_y - 5.0, swatch, 10.0);
        fill_and_stroke(*fill);
      }
      set_color(cr_, colors::black);
      set_font(cr_, 10.0);
      draw_text(cr_, entries[i].label, sx + swatch + padding, centre_y, 0.0, 0.5);
    }
  }

  const Axes& axes_;
  cairo_t* cr_;
  Rect area_{};
  Range x_;
  Range y_;
};

Axes& Axes::title(std::string text) {
  title_ = std::move(text);
  return *this;
}
Axes& Axes::xlabel(std::string text) {
  xlabel_ = std::move(text);
  return *this;
}
Axes& Axes::ylabel(std::string text) {
  ylabel_ = std::move(text);
  return *this;
}
Axes& Axes::equal_aspect(bool on) {
  equal_aspect_ = on;
  return *this;
}
Axes& Axes::x_limits(double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw InputError("plot: x limits must be finite with lo < hi");
  }
  x_limits_ = {{lo, hi}};
  return *this;
}
Axes& Axes::y_limits(double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    throw InputError("plot: y limits must be finite with lo < hi");
  }
  y_limits_ = {{lo, hi}};
  return *this;
}
Axes& Axes::grid(bool on) {
  grid_ = on;
  return *this;
}
Axes& Axes::legend(LegendPlace place) {
  legend_ = place;
  return *this;
}

Axes& Axes::line(std::span<const double> x, std::span<const double> y, const LineStyle& style) {
  items_.emplace_back(LineItem{zip(x, y), style});
  return *this;
}
Axes& Axes::line(std::span<const Eigen::Vector2d> points, const LineStyle& style) {
  items_.emplace_back(LineItem{{points.begin(), points.end()}, style});
  return *this;
}
Axes& Axes::step(std::span<const double> x, std::span<const double> y, const LineStyle& style) {
  const auto points = zip(x, y);
  std::vector<Eigen::Vector2d> stairs;
  stairs.reserve(2 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    stairs.push_back(points[i]);
    if (i + 1 < points.size()) {
      stairs.emplace_back(points[i + 1].x(), points[i].y());
    }
  }
  items_.emplace_back(LineItem{std::move(stairs), style});
  return *this;
}
Axes& Axes::scatter(std::span<const double> x, std::span<const double> y, const MarkerStyle& style) {
  items_.emplace_back(MarkerItem{zip(x, y), style});
  return *this;
}
Axes& Axes::scatter(std::span<const Eigen::Vector2d> points, const MarkerStyle& style) {
  items_.emplace_back(MarkerItem{{points.begin(), points.end()}, style});
  return *this;
}
Axes& Axes::polygon(std::span<const Eigen::Vector2d> vertices, const FillStyle& style) {
  items_.emplace_back(PolygonItem{{vertices.begin(), vertices.end()}, style});
  return *this;
}
Axes& Axes::circle(const Eigen::Vector2d& center, double radius, const FillStyle& style) {
  items_.emplace_back(CircleItem{center, radius, style});
  return *this;
}
Axes& Axes::arrow(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const LineStyle& style) {
  items_.emplace_back(ArrowItem{from, to, style});
  return *this;
}
Axes& Axes::horizontal_line(double y, const LineStyle& style) {
  items_.emplace_back(RuleItem{true, y, style});
  return *this;
}
Axes& Axes::vertical_line(double x, const LineStyle& style) {
  items_.emplace_back(RuleItem{false, x, style});
  return *this;
}
Axes& Axes::text(const Eigen::Vector2d& at, std::string text, Color color, double size_px) {
  items_.emplace_back(TextItem{at, std::move(text), color, size_px});
  return *this;
}
Axes& Axes::bars(std::vector<std::string> categories, std::vector<BarSeries> series) {
  for (const auto& s : series) {
    if (s.values.size() != categories.size()) {
      throw InputError("plot: bar series '" + s.label + "' has " + std::to_string(s.values.size()) +
                       " values for " + std::to_string(categories.size()) + " categories");
    }
  }
  items_.emplace_back(BarItem{std::move(categories), std::move(series)});
  return *this;
}

Figure::Figure(int rows, int cols, int width_px, int height_px)
    : rows_(rows), cols_(cols), width_px_(width_px), height_px_(height_px) {
  if (rows < 1 || cols < 1) {
    throw InputError("plot: a figure needs at least one row and one column of axes");
  }
  if (width_px < 50 || height_px < 50 || width_px > 20000 || height_px > 20000) {
    throw InputError("plot: figure size must be within 50..20000 px on each side");
  }
  axes_.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
}

Axes& Figure::axes(int row, int col) {
  if (row < 0 || row >= rows_ || col < 0 || col >= cols_) {
    throw InputError("plot: no axes at (" + std::to_string(row) + ", " + std::to_string(col) + ") in a " +
                     std::to_string(rows_) + "x" + std::to_string(cols_) + " figure");
  }
  return axes_[static_cast<std::size_t>(row * cols_ + col)];
}

Figure& Figure::title(std::string text) {
  title_ = std::move(text);
  return *this;
}

namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

void check(cairo_status_t status, const std::filesystem::path& path) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw InputError("cannot write " + path.string() + ": " + cairo_status_to_string(status));
  }
}

}  // namespace

void Figure::save(const std::filesystem::path& path) const {
  const std::string extension = path.extension().string();
  if (extension != ".png" && extension != ".svg" && extension != ".pdf") {
    throw InputError("cannot write " + path.string() + ": the extension must be .png, .svg or .pdf");
  }
  const auto width = static_cast<double>(width_px_);
  const auto height = static_cast<double>(height_px_);
  SurfacePtr surface(extension == ".png"   ? cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_px_, height_px_)
                     : extension == ".svg" ? cairo_svg_surface_create(path.c_str(), width, height)
                                           : cairo_pdf_surface_create(path.c_str(), width, height),
                     cairo_surface_destroy);
  check(cairo_surface_status(surface.get()), path);
  {
    ContextPtr cr(cairo_create(surface.get()), cairo_destroy);
    set_color(cr.get(), colors::white);
    cairo_paint(cr.get());
    const double top = title_.empty() ? 0.0 : 28.0;
    if (!title_.empty()) {
      set_color(cr.get(), colors::black);
      set_font(cr.get(), 14.0, true);
      draw_text(cr.get(), title_, 0.5 * width, 8.0, 0.5, 0.0);
    }
    const double cell_width = width / cols_;
    const double cell_height = (height - top) / rows_;
    for (int r = 0; r < rows_; ++r) {
      for (int c = 0; c < cols_; ++c) {
        const Rect cell{c * cell_width, top + r * cell_height, cell_width, cell_height};
        AxesPainter(axes_[static_cast<std::size_t>(r * cols_ + c)], cr.get(), cell).paint();
      }
    }
    check(cairo_status(cr.get()), path);
  }
  if (extension == ".png") {
    check(cairo_surface_write_to_png(surface.get(), path.c_str()), path);
  } else {
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), path);
  }
}

}  // namespace vsnav::report
