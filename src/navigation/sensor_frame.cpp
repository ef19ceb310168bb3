#include "vsnav/navigation/sensor_frame.hpp"

#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::navigation {

void check_frame(const SensorFrame& frame, const std::optional<double>& previous_stamp) {
  if (!std::isfinite(frame.stamp) || (previous_stamp && frame.stamp <= *previous_stamp)) {
    throw InputError("Navigator::step: the frame stamp " + std::to_string(frame.stamp) +
                     " s must be finite and after the previous one");
  }
  if (frame.image && (frame.image->empty() || frame.image->type() != CV_8UC1)) {
    throw InputError("Navigator::step: the image must be 8-bit grey");
  }
}

}  // namespace vsnav::navigation
