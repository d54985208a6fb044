#include "geometry/surface_uv.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace solidray {

namespace {

constexpr double inv_two_pi = 0.5 / std::numbers::pi;

// x wrapped into [0, 1) (atan2's −0.25 is 0.75; a value rounded to 1 is 0).
double wrap_unit(double x) {
  x -= std::floor(x);
  return x < 1 ? x : 0;
}

}  // namespace

double turn_around_y(const Vec3& p) { return wrap_unit(std::atan2(p.z, p.x) * inv_two_pi); }

Vec3 sphere_uv(const Vec3& p) {
  const double r = length(p);
  const double y = r > 0 ? std::clamp(p.y / r, -1.0, 1.0) : 0.0;
  return {turn_around_y(p), 0.5 + std::asin(y) / std::numbers::pi, 0};
}

Vec3 box_uv(const Vec3& p, const Vec3& lo, const Vec3& hi, std::int32_t face) {
  auto place = [](double x, double a, double b) { return b > a ? std::clamp((x - a) / (b - a), 0.0, 1.0) : 0.0; };
  const double x = place(p.x, lo.x, hi.x), y = place(p.y, lo.y, hi.y), z = place(p.z, lo.z, hi.z);
  constexpr double third = 1.0 / 3.0;
  switch (face) {
    case 0: return {0.25 * z, third * (1 + y), 0};                // −x
    case 1: return {0.5 + 0.25 * (1 - z), third * (1 + y), 0};    // +x
    case 2: return {0.25 + 0.25 * x, third * z, 0};               // −y, below +z
    case 3: return {0.25 + 0.25 * x, third * (3 - z), 0};         // +y, above +z
    case 4: return {0.75 + 0.25 * (1 - x), third * (1 + y), 0};   // −z
    default: return {0.25 + 0.25 * x, third * (1 + y), 0};        // +z
  }
}

Vec3 torus_uv(const Vec3& p, double major_radius) {
  const double r = std::sqrt(p.x * p.x + p.z * p.z);
  return {wrap_unit(std::atan2(p.z, -p.x) * inv_two_pi), 0.5 + std::atan2(p.y, r - major_radius) * inv_two_pi, 0};
}

Vec3 bilinear_uv(const Vec3 corners[4], double s, double t) {
  return corners[0] * ((1 - s) * (1 - t)) + corners[1] * (s * (1 - t)) + corners[2] * (s * t) +
         corners[3] * ((1 - s) * t);
}

}  // namespace solidray
