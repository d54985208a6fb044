#include "scene/slope_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace solidray {

double slope_value(const SlopeParams& s, const Vec3& pattern_point, const Vec3& world_point, const Vec3& normal) {
  Vec3 d = s.direction;
  if (s.point_at) {
    const Vec3 to = s.point - world_point;
    const double len = length(to);
    d = len > 0 ? to * (1 / len) : Vec3(0, 0, 0);
  }
  const double cosine = std::clamp(dot(normal, d), -1.0, 1.0);
  double slope = 1 - std::acos(cosine) / std::numbers::pi;
  if (s.hi != s.lo) slope = (slope - s.lo) / (s.hi - s.lo);
  if (!s.altitude) return slope;
  double height = dot(pattern_point, s.altitude_direction);
  if (s.alt_hi != s.alt_lo) height = (height - s.alt_lo) / (s.alt_hi - s.alt_lo);
  return (s.direction_length * slope + s.altitude_length * height) / (s.direction_length + s.altitude_length);
}

}  // namespace solidray
