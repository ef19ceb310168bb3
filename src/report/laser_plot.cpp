#include "vsnav/report/laser_plot.hpp"

#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace vsnav::report {

namespace {

// The laser itself: a small triangle at the viewpoint.
void draw_laser(Axes& axes, const laser::ObstacleModel& model) {
  const Eigen::Vector2d at = model.viewpoint();
  const std::vector<Eigen::Vector2d> marker{at};
  axes.scatter(marker, {colors::black, 5.0, Marker::triangle, "laser"});
}

void setup(Axes& axes, const std::string& title) {
  axes.title(title).xlabel("x [m] (robot frame)").ylabel("y [m]").equal_aspect().grid();
}

std::string envelope_label(const char* name, const char* symbol, double distance) {
  std::ostringstream label;
  label << name << " (" << symbol << " = " << std::setprecision(3) << distance << " m)";
  return label.str();
}

std::vector<Eigen::Vector2d> positions(std::span<const laser::ScanPoint> points) {
  std::vector<Eigen::Vector2d> result;
  result.reserve(points.size());
  for (const laser::ScanPoint& p : points) {
    result.push_back(p.position);
  }
  return result;
}

}  // namespace

void draw_filtered_points(Axes& axes, const laser::ObstacleModel& model) {
  setup(axes, "valid returns and isolated points (step 1)");
  const auto valid = model.valid_points();
  const auto kept = model.filtered_points();
  std::vector<Eigen::Vector2d> removed;
  std::size_t k = 0;
  for (const laser::ScanPoint& p : valid) {  // both in beam order: kept is a subsequence of valid
    if (k < kept.size() && kept[k].angle == p.angle) {
      ++k;
    } else {
      removed.push_back(p.position);
    }
  }
  axes.scatter(positions(kept), {colors::grey, 1.5, Marker::circle, "kept"});
  axes.scatter(removed, {palette(3), 3.0, Marker::cross, "isolated (removed)"});
  draw_laser(axes, model);
  axes.legend();
}

void draw_clusters(Axes& axes, const laser::ObstacleModel& model) {
  setup(axes, "segments merged into obstacles (steps 2–3)");
  axes.scatter(positions(model.filtered_points()), {colors::light_grey, 1.5, Marker::circle, "not in an obstacle"});
  for (std::size_t o = 0; o < model.size(); ++o) {
    axes.scatter(model.points(o), {palette(o), 2.0, Marker::circle, "obstacle " + std::to_string(o)});
  }
  draw_laser(axes, model);
  axes.legend();
}

void draw_chains(Axes& axes, const laser::ObstacleModel& model) {
  setup(axes, "polygonal and convex chains (steps 5–6)");
  for (std::size_t o = 0; o < model.size(); ++o) {
    const bool first = o == 0;
    axes.scatter(model.points(o), {palette(o).with_alpha(0.35), 1.5, Marker::circle, ""});
    axes.line(model.chain(o), {colors::grey, 1.2, Dash::dashed, first ? "polygonal chain" : ""});
    axes.line(model.convex_chain(o), {palette(o), 2.0, Dash::solid, first ? "convex chain" : ""});
    axes.scatter(model.convex_chain(o), {palette(o), 3.5, Marker::square, ""});
  }
  draw_laser(axes, model);
  axes.legend();
}

void draw_boundaries(Axes& axes, const laser::ObstacleModel& model, const laser::EnvelopeDistances& envelopes) {
  setup(axes, "B-spline boundaries and envelopes (step 7, §5)");
  for (std::size_t o = 0; o < model.size(); ++o) {
    const bool first = o == 0;
    const auto& boundary = model.boundary(o);
    std::vector<Eigen::Vector2d> curve;
    const std::size_t samples = 16 * boundary.segment_count();
    for (std::size_t k = 0; k <= samples; ++k) {
      curve.push_back(boundary.point(boundary.max_parameter() * static_cast<double>(k) / static_cast<double>(samples)));
    }
    axes.scatter(model.points(o), {palette(o).with_alpha(0.35), 1.5, Marker::circle, ""});
    axes.line(curve, {palette(o), 2.0, Dash::solid, first ? "boundary ξ_obs" : ""});
    axes.line(laser::envelope_polyline(boundary, envelopes.inner),
              {palette(o).with_alpha(0.8), 1.0, Dash::dashed, first ? envelope_label("ξ₀", "d₀", envelopes.inner) : ""});
    axes.line(laser::envelope_polyline(boundary, envelopes.outer),
              {palette(o).with_alpha(0.6), 1.0, Dash::dotted, first ? envelope_label("ξ₊", "d₊", envelopes.outer) : ""});
  }
  draw_laser(axes, model);
  axes.legend();
}

void save_laser_figure(const laser::ObstacleModel& model, const std::filesystem::path& path, const std::string& title,
                       const LaserPlotOptions& options) {
  Figure figure(2, 2, options.width_px, options.height_px);
  figure.title(title);
  draw_filtered_points(figure.axes(0, 0), model);
  draw_clusters(figure.axes(0, 1), model);
  draw_chains(figure.axes(1, 0), model);
  draw_boundaries(figure.axes(1, 1), model, options.envelopes);
  figure.save(path);
}

}  // namespace vsnav::report
