// `--corners x1,y1,...,x4,y4`: a poster's four corners in an image (vsnav track, vsnav replay).
#pragma once

#include <string>

#include "vsnav/vision/poster_quad.hpp"

namespace vsnav::cli {

/// The corners (top-left, top-right, bottom-right, bottom-left) [px] of 8 comma-separated numbers; throws InputError
/// naming the item that is not a number, or the count.
vision::Quad parse_corners(const std::string& text);

}  // namespace vsnav::cli
