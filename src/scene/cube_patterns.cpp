#include "scene/cube_patterns.hpp"

#include <cmath>

#include "scene/noise.hpp"

namespace solidray {

namespace {

// The offset from the centre of p's unit cube.
Vec3 from_centre(const Vec3& p) {
  return {p.x - std::floor(p.x) - 0.5, p.y - std::floor(p.y) - 0.5, p.z - std::floor(p.z) - 0.5};
}

// 3(1−t)²t·c0 + 3(1−t)t²·c1 + t³: the cubic Bézier from 0 to 1 with inner controls c0, c1.
double bezier(double t, double c0, double c1) {
  const double s = 1 - t;
  return 3 * s * s * t * c0 + 3 * s * t * t * c1 + t * t * t;
}

}  // namespace

Vec3 quilted_tilt(const Vec3& p, double c0, double c1) {
  const Vec3 d = from_centre(p);
  return d * bezier(length(d), c0, c1);
}

double quilted_value(const Vec3& p, double c0, double c1) {
  const Vec3 d = from_centre(p);
  const double bezier = solidray::bezier(length(d), c0, c1);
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
