#pragma once

// slope { <direction> [, lo, hi] [altitude <a> [, lo_alt, hi_alt]] } and
// slope { point_at <point> [, lo, hi] }: a pattern of the surface normal at the hit.

#include "core/vec3.hpp"

namespace solidray {

// Measured from POV-Ray 3.7's renders of a unit sphere lit flat (ambient 1), to 10⁻⁴:
//  - the slope s = 1 − acos(n·d̂)/π of the angle between the unit normal n (turned towards
//    the ray, after the normal pattern's perturbation) and the direction: 0 facing away,
//    ½ across, 1 along; with point_at, d is the direction from the point to the reference;
//  - lo, hi stretch it: (s − lo)/(hi − lo) (the wave then wraps what leaves [0, 1));
//  - altitude: the height h = p·â of the point in pattern space, stretched by lo_alt and
//    hi_alt the same way; the value is (|d|·s + |a|·h)/(|d| + |a|);
//  - the direction, the reference point and the normal are not moved by the pattern's
//    transformations (the world's), the altitude's point is.
struct SlopeParams {
  Vec3 direction{0, 1, 0};  // unit
  double direction_length = 1;
  double lo = 0, hi = 1;
  bool point_at = false;
  Vec3 point{0, 0, 0};
  bool altitude = false;
  Vec3 altitude_direction{0, 1, 0};  // unit
  double altitude_length = 0;
  double alt_lo = 0, alt_hi = 1;
};

// The raw value at `pattern_point` (pattern space) for the world point and the unit normal
// there (a zero normal, where none is known, reads as a surface across the direction).
double slope_value(const SlopeParams& s, const Vec3& pattern_point, const Vec3& world_point, const Vec3& normal);

}  // namespace solidray
