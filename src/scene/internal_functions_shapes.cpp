// functions.inc's other closed forms, as POV-Ray 3.7 evaluates them (measured at random
// points to 1e-9).

#include <cmath>

#include "scene/internal_functions_families.hpp"

namespace solidray::internal_functions {

// f_poly4(x, y, z, c0, c1, c2, c3, c4): the surface of revolution about y whose radius is the
// quartic c0 + c1·y + c2·y² + c3·y³ + c4·y⁴: √(x² + z²) − that.
double poly4(const double* a) {
  const double y = a[1];
  return std::sqrt(a[0] * a[0] + a[2] * a[2]) - (a[3] + y * (a[4] + y * (a[5] + y * (a[6] + y * a[7]))));
}

// f_superellipsoid(x, y, z, e, n): 1 − ((|x|^(2/e) + |y|^(2/e))^(e/n) + |z|^(2/n))^(n/2), the
// superellipsoid object's surface (e east-west, n north-south) with a field that grows like
// the distance from the centre.
double superellipsoid(const double* a) {
  const double e = a[3], n = a[4];
  const double xy = std::pow(std::abs(a[0]), 2 / e) + std::pow(std::abs(a[1]), 2 / e);
  return 1 - std::pow(std::pow(xy, e / n) + std::pow(std::abs(a[2]), 2 / n), n / 2);
}

}  // namespace solidray::internal_functions
