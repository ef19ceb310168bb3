// What every harness shares: the bytes as text, and the one rule of the harnesses, that the library may
// refuse an input only with the exceptions it documents (vsnav/error.hpp). Anything else escapes the
// harness, and libFuzzer reports it as a crash with the input that caused it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace vsnav::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace vsnav::fuzz
