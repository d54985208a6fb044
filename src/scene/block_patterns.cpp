// square and triangular: see block_patterns.hpp.

#include "scene/block_patterns.hpp"

#include <cmath>
#include <numbers>

namespace solidray {

namespace {

// The checker's bias: a point exactly on a cell boundary (a face at x = 0) falls on the
// upper side, as POV-Ray's renders of a plane at x = 0 show.
constexpr double eps = 1e-10;

// ⌊v⌋ mod 2 as 0 or 1, for any sign of v.
int parity(double v) {
  const double f = std::floor(v);
  return f - 2 * std::floor(f / 2) >= 1 ? 1 : 0;
}

}  // namespace

int square_index(const Vec3& p) {
  const int i = parity(p.x + eps), k = parity(p.z + eps);
  // (0, 0) → 0, (0, 1) → 1, (1, 1) → 2, (1, 0) → 3.
  return i == 0 ? k : 3 - k;
}

int triangular_index(const Vec3& p) {
  constexpr double h = std::numbers::sqrt3 / 2;  // the height of a triangle
  const double zs = (p.z + eps) / h;
  const double strip = std::floor(zs);
  const double v = zs - strip;  // height inside the strip, 0 … 1 in units of h
  const bool odd = parity(strip) == 1;
  // In odd strips the bottom vertices sit at x = ½ + integer: shift them onto the integers.
  const double shift = odd ? 0.5 : 0.0;
  const double xs = p.x + eps - shift;
  const double f = std::floor(xs);
  const double u = xs - f;  // 0 … 1 along the base from vertex f to vertex f + 1
  // The upward triangle on the base [f, f + 1] is the region under both of its sloping
  // sides, v < 2u and v < 2(1 − u); the rest of the cell belongs to the downward triangles
  // centred over the vertices f (left half) and f + 1 (right half).
  double centre;
  if (v < 2 * u && v < 2 * (1 - u))
    centre = f + 0.5;
  else
    centre = u < 0.5 ? f : f + 1;
  // c: the centre's x in half units, in the unshifted frame.
  const double c = 2 * (centre + shift);
  const int m = static_cast<int>(c - 6 * std::floor(c / 6));  // c mod 6, exact for integers
  // Measured from POV-Ray: the entries along an even strip (c = 0, 1, …, 5) and an odd one.
  static constexpr int even_strip[6] = {1, 0, 3, 4, 5, 2};
  static constexpr int odd_strip[6] = {4, 5, 2, 1, 0, 3};
  return (odd ? odd_strip : even_strip)[m];
}

}  // namespace solidray
