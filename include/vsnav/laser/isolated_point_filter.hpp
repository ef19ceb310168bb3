#pragma once

// THESIS §4 step 1, second half: removal of "salt and pepper" returns.

#include <span>
#include <vector>

#include "vsnav/laser/laser_scan.hpp"

namespace vsnav::laser {

struct IsolatedPointFilterParams {
  double isolated_point_threshold = 0.1;  //!< [m] a point farther than this from both neighbours is noise, > 0
};

/// Throws ConfigError (key `laser.filter.<name>`) for a threshold that is not finite and > 0.
void validate(const IsolatedPointFilterParams& params);

/// Keeps the points of `points` (valid returns in beam order) that are within the threshold of at least one
/// neighbour, the previous or the next point (THESIS §4 step 1: an isolated point jumps by more than the
/// threshold from both). The distance is the Euclidean one of eq. 2.2, which eq. 2.3's |ρᵢ₊₁ − ρᵢ|
/// approximates; an end point has one neighbour, so it is isolated when that one is far. Replaces the contents
/// of `kept`, reusing its capacity.
void remove_isolated_points(std::span<const ScanPoint> points, const IsolatedPointFilterParams& params,
                            std::vector<ScanPoint>& kept);

/// The same, returned by value.
std::vector<ScanPoint> remove_isolated_points(std::span<const ScanPoint> points,
                                              const IsolatedPointFilterParams& params = {});

}  // namespace vsnav::laser
