#include "vsnav/navigation/mission_target.hpp"

#include <cmath>
#include <string>

#include "vsnav/error.hpp"

namespace vsnav::navigation {

void validate(const MissionTarget& target) {
  if (target.reference_image.empty() || target.reference_image.type() != CV_8UC1) {
    throw InputError("mission target: the reference image must be a non-empty 8-bit grey image");
  }
  if (target.reference_image.cols != target.camera.width() || target.reference_image.rows != target.camera.height()) {
    throw InputError("mission target: the reference image is " + std::to_string(target.reference_image.cols) + " × " +
                     std::to_string(target.reference_image.rows) + " px but the camera is " +
                     std::to_string(target.camera.width()) + " × " + std::to_string(target.camera.height()) + " px");
  }
  for (std::size_t i = 0; i < target.reference_corners.size(); ++i) {
    const Eigen::Vector2d& corner = target.reference_corners[i];
    if (!corner.allFinite() || !target.camera.in_image(corner)) {
      throw InputError("mission target: reference corner " + std::to_string(i) + " is not inside the reference image");
    }
  }
  if (!target.robot_T_cam.matrix().allFinite()) {
    throw InputError("mission target: robot_T_cam is not finite");
  }
  if (target.poster_size && !(target.poster_size->allFinite() && (target.poster_size->array() > 0.0).all())) {
    throw InputError("mission target: the poster size must be two positive lengths [m]");
  }
  if (target.stereo_baseline && !(std::isfinite(*target.stereo_baseline) && *target.stereo_baseline > 0.0)) {
    throw InputError("mission target: the stereo baseline must be > 0 m (got " + std::to_string(*target.stereo_baseline) +
                     ")");
  }
}

}  // namespace vsnav::navigation
