#include "scene/facets_normal.hpp"

#include <cmath>

#include "scene/noise.hpp"

namespace solidray {

Vec3 facets_by_size(const Vec3& n, double size) {
  // The nearest jittered lattice point lies among the 3×3×3 around n's nearest lattice point
  // (a jitter of at most half the spacing).
  const Vec3 q = n * (1 / size);
  const double cx = std::floor(q.x + 0.5), cy = std::floor(q.y + 0.5), cz = std::floor(q.z + 0.5);
  Vec3 best = n;
  double best_d = INFINITY;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const long long li = static_cast<long long>(cx) + i, lj = static_cast<long long>(cy) + j,
                        lk = static_cast<long long>(cz) + k;
        const Vec3 point = Vec3(static_cast<double>(li), static_cast<double>(lj), static_cast<double>(lk)) +
                           cell_point(li, lj, lk, 0xfa5e) - Vec3(0.5, 0.5, 0.5);
        const double d = length_squared(point - q);
        if (d < best_d) {
          best_d = d;
          best = point;
        }
      }
  const double len = length(best);
  return len > 0 ? best * (1 / len) : n;
}

Vec3 facets_cell_tilt(const Vec3& p) {
  // The nearest feature point of the crackle cells at 10·p (one per unit cube), and a vector
  // of that cell: the sum of two uniform vectors, triangular in −0.63 … 0.63 per component.
  const Vec3 q = p * 10.0;
  const double fx = std::floor(q.x), fy = std::floor(q.y), fz = std::floor(q.z);
  double best_d = INFINITY;
  long long bi = 0, bj = 0, bk = 0;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const long long li = static_cast<long long>(fx) + i, lj = static_cast<long long>(fy) + j,
                        lk = static_cast<long long>(fz) + k;
        const Vec3 feature =
            Vec3(static_cast<double>(li), static_cast<double>(lj), static_cast<double>(lk)) + cell_point(li, lj, lk, 5);
        const double d = length_squared(feature - q);
        if (d < best_d) {
          best_d = d;
          bi = li;
          bj = lj;
          bk = lk;
        }
      }
  constexpr double spread = 0.63;
  return (cell_point(bi, bj, bk, 0xfa51) + cell_point(bi, bj, bk, 0xfa52) - Vec3(1, 1, 1)) * spread;
}

}  // namespace solidray
