#include "scene/cube_patterns.hpp"

#include <cmath>

#include "scene/noise.hpp"

namespace solidray {

double quilted_value(const Vec3& p, double c0, double c1) {
  const Vec3 d(p.x - std::floor(p.x) - 0.5, p.y - std::floor(p.y) - 0.5, p.z - std::floor(p.z) - 0.5);
  const double t = length(d);
  const double s = 1 - t;
  const double bezier = 3 * s * s * t * c0 + 3 * s * t * t * c1 + t * t * t;
  // 1/(3·√¾): the corner's |d| is √¾.
  constexpr double norm = 0.38490017945975050967;
  return std::abs(bezier) * (std::abs(d.x) + std::abs(d.y) + std::abs(d.z)) * norm;
}

double cells_value(const Vec3& p) {
  const Vec3 r = cell_point(static_cast<long long>(std::floor(p.x)), static_cast<long long>(std::floor(p.y)),
                            static_cast<long long>(std::floor(p.z)), 0xce11);
  return r.x;
}

}  // namespace solidray
