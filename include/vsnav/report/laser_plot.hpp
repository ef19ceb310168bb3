#pragma once

// Drawings of the laser pipeline (THESIS Figs 2.1–2.11): the points of a scan, the clusters in colours,
// the polygonal and convex chains, the B-spline boundaries and their envelopes.

#include <filesystem>

#include "vsnav/laser/obstacle_boundary.hpp"
#include "vsnav/laser/obstacle_model.hpp"
#include "vsnav/report/plot.hpp"

namespace vsnav::report {

struct LaserPlotOptions {
  laser::EnvelopeDistances envelopes;  //!< ξ₀ and ξ₊ drawn around each boundary
  int width_px = 1200;                 //!< [px] page width
  int height_px = 1000;                //!< [px] page height
};

/// Valid returns in grey, those the isolated-point filter removed as red crosses, the laser as a triangle.
void draw_filtered_points(Axes& axes, const laser::ObstacleModel& model);
/// Each cluster's points in its own colour.
void draw_clusters(Axes& axes, const laser::ObstacleModel& model);
/// Each cluster's points (faint), its polygonal chain (dashed) and its convex chain (solid, with vertices).
void draw_chains(Axes& axes, const laser::ObstacleModel& model);
/// Each cluster's points (faint), its B-spline boundary ξ_obs and the envelopes ξ₀, ξ₊ (with round caps).
void draw_boundaries(Axes& axes, const laser::ObstacleModel& model, const laser::EnvelopeDistances& envelopes);

/// The four panels above on one page, titled `title`; the format follows the extension (.png, .svg, .pdf).
void save_laser_figure(const laser::ObstacleModel& model, const std::filesystem::path& path, const std::string& title,
                       const LaserPlotOptions& options = {});

}  // namespace vsnav::report
