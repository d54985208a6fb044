#include "scene/internal_functions.hpp"

#include <algorithm>
#include <cmath>

#include "scene/noise.hpp"

namespace solidray {

namespace {

double radius(const double* a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// The table, by number: f(x, y, z, P0, …) as POV-Ray 3.7 gives it.
constexpr InternalFunction table[] = {
    // P0, P1, P2: the inverse scales of x, y, z; 1 on the ellipsoid.
    {17, "f_ellipsoid", 6,
     [](const double* a) {
       const double x = a[0] * a[3], y = a[1] * a[4], z = a[2] * a[5];
       return std::sqrt(x * x + y * y + z * z);
     }},
    // The polar angle from +y, in [0, π].
    {47, "f_ph", 3, [](const double* a) { return std::acos(a[1] / radius(a)); }},
    {57, "f_r", 3, [](const double* a) { return radius(a); }},
    // P0: the radius of the corners, P1…P3: the half-sizes; the signed distance outside,
    // less 10⁻⁶ (as POV-Ray's values are).
    {60, "f_rounded_box", 7,
     [](const double* a) {
       const double r = a[3];
       double sum = 0;
       for (int i = 0; i < 3; ++i) {
         const double d = std::max(std::abs(a[i]) - (a[4 + i] - r), 0.0);
         sum += d * d;
       }
       return std::sqrt(sum) - r - 1e-6;
     }},
    {61, "f_sphere", 4, [](const double* a) { return radius(a) - a[3]; }},
    // The azimuth atan2(x, z), in (−π, π].
    {69, "f_th", 3, [](const double* a) { return std::atan2(a[0], a[2]); }},
    // P0: the major radius (in the x-z plane), P1: the minor one.
    {70, "f_torus", 5,
     [](const double* a) {
       const double ring = std::sqrt(a[0] * a[0] + a[2] * a[2]) - a[3];
       return std::sqrt(ring * ring + a[1] * a[1]) - a[4];
     }},
    // Noise in [0, 1] (solidray's, not POV-Ray's lattice: the same character, not the same values).
    {76, "f_noise3d", 3, [](const double* a) { return noise(Vec3(a[0], a[1], a[2])); }},
    // P0 chooses POV-Ray's noise generator; solidray has one.
    {78, "f_noise_generator", 4, [](const double* a) { return noise(Vec3(a[0], a[1], a[2])); }},
};

}  // namespace

const InternalFunction* internal_function(int number) {
  for (const InternalFunction& f : table)
    if (f.number == number) return &f;
  return nullptr;
}

}  // namespace solidray
