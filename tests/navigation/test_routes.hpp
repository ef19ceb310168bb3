#pragma once

// Routes as the navigation tests build them: key views of textured noise with a landmark quadrilateral in them.

#include <opencv2/core.hpp>
#include <string>

#include "vsnav/navigation/route.hpp"

namespace vsnav::navigation::testroutes {

/// A 640 × 480 view of textured noise (a different texture per seed) with a landmark quadrilateral in it, taught
/// at `previous_T_key` from the key view before.
inline KeyView key_view(unsigned seed, const geometry::Pose2& previous_T_key) {
  KeyView key;
  key.landmark = "poster_" + std::to_string(seed);
  key.reference_image = cv::Mat(480, 640, CV_8UC1);
  cv::RNG random(seed);
  random.fill(key.reference_image, cv::RNG::UNIFORM, 0, 256);
  key.reference_corners = {Eigen::Vector2d(200.25, 100.5), Eigen::Vector2d(440.0, 96.75),
                           Eigen::Vector2d(436.5, 380.0), Eigen::Vector2d(204.0, 384.125)};
  key.previous_T_key = previous_T_key;
  return key;
}

}  // namespace vsnav::navigation::testroutes
