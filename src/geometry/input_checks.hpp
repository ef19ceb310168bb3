#pragma once

// Private to the geometry module: the checks that turn bad arguments into InputError messages.

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <string_view>

#include "vsnav/error.hpp"

namespace vsnav::geometry::detail {

template <typename Derived>
void require_finite(const Eigen::MatrixBase<Derived>& value, std::string_view what) {
  if (!value.allFinite()) {
    throw InputError(std::string(what) + " has a non-finite entry (NaN or infinity)");
  }
}

inline void require_finite(double value, std::string_view what) {
  if (!std::isfinite(value)) {
    throw InputError(std::string(what) + " is not finite (" + std::to_string(value) + ")");
  }
}

}  // namespace vsnav::geometry::detail
