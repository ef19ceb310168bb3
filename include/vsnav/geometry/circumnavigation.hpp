#pragma once

// Going round an obstacle's boundary (THESIS §5): the sense of travel, and the default distances of the two
// envelopes ξ₀ and ξ₊ around the boundary. The laser module computes the errors on the envelopes, the control
// module blends and steers with them; both take these from here, so that there is one enum and one set of
// defaults (the navigator passes its own `avoidance.d0` / `avoidance.d_plus` to both).

namespace vsnav::geometry {

/// Which way the robot goes round an obstacle, seen from above.
enum class Circumnavigation {
  clockwise,          //!< the obstacle stays on the robot's right
  counter_clockwise,  //!< the obstacle stays on the robot's left
};

/// [m] d₀: distance of ξ₀, the envelope the robot follows while going round, from the boundary. THESIS §5 leaves
/// it open; 0.6 m is the thesis robot's footprint radius plus 0.35 m margin, chosen by docs/control.md's
/// avoidance sweep.
inline constexpr double kDefaultEnvelopeD0 = 0.6;
/// [m] d₊: distance of ξ₊, inside which the obstacle is dangerous (λ > 0), from the boundary; > d₀.
inline constexpr double kDefaultEnvelopeDPlus = 1.1;

}  // namespace vsnav::geometry
