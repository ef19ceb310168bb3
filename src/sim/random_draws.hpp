#pragma once

// Private to the sim module: the draws of its random generators (procedural textures, random scenarios), each
// from a seeded std::mt19937_64 so that a seed gives the same world on every machine.

#include <random>

namespace vsnav::sim::detail {

using Rng = std::mt19937_64;

/// A real drawn uniformly in [lo, hi).
inline double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

/// An integer drawn uniformly in [lo, hi].
inline int uniform_int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

}  // namespace vsnav::sim::detail
