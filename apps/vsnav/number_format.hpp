// A number as the console summaries of `vsnav run` and `vsnav replay` print it.
#pragma once

#include <cstdio>
#include <string>

namespace vsnav::cli {

/// `value` through one printf conversion, e.g. format("%.4f", 0.01234) is "0.0123".
inline std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

}  // namespace vsnav::cli
