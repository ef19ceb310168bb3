#pragma once

// The poster as the four corners of a quadrilateral, and what its image through a homography must look
// like for the homography to be believable.

#include <Eigen/Core>
#include <array>
#include <optional>

namespace vsnav::vision {

using Quad = std::array<Eigen::Vector2d, 4>;  //!< corners [px], in order around the quadrilateral

/// The corners mapped by cur_H_ref; nothing when one maps to (near) the line at infinity.
std::optional<Quad> map_quad(const Eigen::Matrix3d& cur_H_ref, const Quad& ref_corners);

/// The signed area [px²] of the quadrilateral (> 0 for corners counter-clockwise in a y-up
/// frame, i.e. clockwise on screen).
double signed_area(const Quad& corners);

/// True when cur_H_ref maps the quadrilateral to a convex one of the same orientation, every corner on the
/// same side of the line at infinity, and with an area between `min_area_ratio` and `max_area_ratio` times
/// the reference's: what the image of a plane in front of the camera looks like.
bool is_plausible_poster_image(const Eigen::Matrix3d& cur_H_ref, const Quad& ref_corners, double min_area_ratio = 1e-3,
                               double max_area_ratio = 1e3);

}  // namespace vsnav::vision
