// What the harnesses that read their input with LLVM's FuzzedDataProvider share: numbers a sensor driver might
// send. C++17, for the ROS harness too.
#pragma once

#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace vsnav::fuzz {

/// Mostly an ordinary value near ±2 `typical`, often one of the values that break arithmetic (NaN, ±inf, 0, -0,
/// denormals, the largest double), sometimes any double.
inline double any_number(FuzzedDataProvider& input, double typical) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const std::array<double, 12> special{0.0,  -0.0, std::nan(""), inf,    -inf, 1e-300,
                                              1e300, -1.0, std::numeric_limits<double>::denorm_min(),
                                              std::numeric_limits<double>::max(), 1e9, -1e9};
  switch (input.ConsumeIntegralInRange<int>(0, 3)) {
    case 0:
      return special[input.ConsumeIntegralInRange<std::size_t>(0, special.size() - 1)];
    case 1:
      return input.ConsumeFloatingPoint<double>();
    default:
      return typical * input.ConsumeFloatingPointInRange<double>(-2.0, 2.0);
  }
}

}  // namespace vsnav::fuzz
