#pragma once
// Directed rounding of doubles to floats, for the float copies of rays and boxes that Embree
// and the CSG operand trees traverse: a bound rounded outward never cuts off what the exact
// double-precision test would still accept.
//
// The neighbour of a finite float is one step of its bit pattern: IEEE 754 orders floats of
// one sign like their bit patterns read as integers (magnitude grows with the pattern), so
// the next float up from a positive f is pattern + 1 and from a negative one pattern − 1.
// Zero (of either sign) steps to ±denorm_min, and FLT_MAX's next pattern up is +∞, as
// std::nextafter gives. No libm call: these run twice per query.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace solidray {

// The next float above f (f finite).
inline float next_float_up(float f) {
  if (f == 0) return std::numeric_limits<float>::denorm_min();
  const auto bits = std::bit_cast<std::uint32_t>(f);
  return std::bit_cast<float>(f > 0 ? bits + 1 : bits - 1);
}
// The next float below f (f finite).
inline float next_float_down(float f) { return -next_float_up(-f); }

// The smallest float ≥ t (±∞ and NaN as they are).
inline float float_above(double t) {
  const float f = static_cast<float>(t);
  if (!(static_cast<double>(f) < t) || !std::isfinite(t)) return f;
  return next_float_up(f);
}
// The largest float ≤ t (±∞ and NaN as they are).
inline float float_below(double t) {
  const float f = static_cast<float>(t);
  if (!(static_cast<double>(f) > t) || !std::isfinite(t)) return f;
  return next_float_down(f);
}

}  // namespace solidray
