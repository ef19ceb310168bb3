#include "corners_option.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "vsnav/error.hpp"

namespace vsnav::cli {

vision::Quad parse_corners(const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(value)) {
      throw InputError("--corners: '" + item + "' is not a number (expected x1,y1,x2,y2,x3,y3,x4,y4 in pixels)");
    }
    values.push_back(value);
  }
  if (values.size() != 8) {
    throw InputError("--corners needs 8 comma-separated numbers x1,y1,...,x4,y4 (got " + std::to_string(values.size()) + ")");
  }
  vision::Quad quad;
  for (std::size_t i = 0; i < 4; ++i) {
    quad[i] = Eigen::Vector2d(values[2 * i], values[2 * i + 1]);
  }
  return quad;
}

}  // namespace vsnav::cli
