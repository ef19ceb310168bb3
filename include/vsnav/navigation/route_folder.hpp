#pragma once

// A route on disk: a folder with `route.yaml` and the key views' images (docs/navigation.md, "Routes").
//
//   version: 1
//   key_views:                      # in the order they are driven; the last is the goal
//     - landmark: poster_a          # optional: a name for messages and maps
//       image: key_00.png           # relative to the folder; colour is converted to grey
//       corners: [[212.5, 101.0], [431.0, 99.5], [433.5, 382.0], [210.0, 380.5]]  # [px] TL, TR, BR, BL
//       landmark_size: [0.6, 0.8]   # optional: [m] width, height
//       from_previous: {x: 2.4, y: -0.3, heading_deg: 12.5}  # the robot here in the previous key view's frame

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>

#include "vsnav/navigation/route.hpp"

namespace vsnav::navigation {

/// The file in a route folder that lists its key views.
inline constexpr const char* kRouteFileName = "route.yaml";

/// Reads the route in `folder`. Throws ConfigError naming the key path (`key_views[1].corners`) and the file:
/// no route.yaml, not valid YAML, an unknown or missing key, a value of the wrong kind, an image that cannot be
/// read, and whatever validate(Route) refuses.
Route load_route(const std::filesystem::path& folder);

/// Writes `route` (validated first) into `folder`, created if needed: route.yaml and one PNG per key view
/// (`key_00.png`, …); a route.yaml and key images already there are replaced. Throws InputError when the folder or
/// a file cannot be written.
void save_route(const Route& route, const std::filesystem::path& folder);

/// The file of a folder of landmark pictures (`vsnav teach --bag FILE --landmarks DIR`) that gives their sizes:
///
///   poster_a: [0.6, 0.8]   # [m] width, height of the landmark whose picture is poster_a.png (or .jpg, ...)
inline constexpr const char* kLandmarkSizesFileName = "sizes.yaml";

/// [m] The landmarks' sizes in `file`, by name. Throws ConfigError naming the key and the file: not valid YAML, not a
/// map, a size that is not two positive lengths; InputError when the file cannot be read.
std::map<std::string, Eigen::Vector2d> load_landmark_sizes(const std::filesystem::path& file);

}  // namespace vsnav::navigation
