#pragma once

#include <cmath>
#include <limits>

#include "core/polynomial_roots.hpp"
#include "core/vec3.hpp"

namespace solidray {

// The crossings of the line q + τu (u a unit vector) with the "lemon", the inner part of
// the spindle torus (ρ + d)² + z² = R² about the z axis (ρ = √(x² + y²), 0 ≤ d < R): the
// surface lemon and ovus share. The torus along the line is the quartic
// (|q|² + d² − R²)² = 4d²(q_x² + q_y²) in τ; its lemon roots are those where
// |q|² + d² − R² = −2dρ < 0 (the outer apple's are +2dρ). Each is Newton-polished on the
// lemon's own g(τ) = (ρ + d)² + z² − R² and kept where it stays a root of g — once: as
// d → 0 an apple root may polish onto a lemon root. `keep(τ, z)` says whether the root at
// height z is wanted (the caller's slab); the kept roots, ascending, go to `out`.
// Returns their count (at most 4).
template <class Keep>
int spindle_lemon_roots(const Vec3& q, const Vec3& u, double d, double R, Keep&& keep, double out[4]) {
  const double b = dot(q, u), k = length_squared(q) + d * d - R * R, d2 = d * d;
  const double c[5] = {1, 4 * b, 4 * b * b + 2 * k - 4 * d2 * (u.x * u.x + u.y * u.y),
                       4 * b * k - 8 * d2 * (q.x * u.x + q.y * u.y), k * k - 4 * d2 * (q.x * q.x + q.y * q.y)};
  double roots[4];
  const int m = solve_quartic(c, roots);
  int n = 0;
  double last = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < m; ++i) {
    double tau = roots[i];
    if (!(length_squared(q + tau * u) + d2 - R * R < 0)) continue;
    for (int it = 0; it < 3; ++it) {
      const Vec3 p = q + tau * u;
      const double rho = std::sqrt(p.x * p.x + p.y * p.y);
      if (!(rho > 0)) break;
      const double g = (rho + d) * (rho + d) + p.z * p.z - R * R;
      const double dg = 2 * (rho + d) * (p.x * u.x + p.y * u.y) / rho + 2 * p.z * u.z;
      if (!(std::abs(dg) > 0)) break;
      tau -= g / dg;
    }
    const Vec3 p = q + tau * u;
    const double rho = std::sqrt(p.x * p.x + p.y * p.y);
    const double g = (rho + d) * (rho + d) + p.z * p.z - R * R;
    if (std::abs(g) <= 1e-9 * R * R && keep(tau, p.z) && tau > last + 1e-12 * R) {
      out[n++] = tau;
      last = tau;
    }
  }
  return n;
}

}  // namespace solidray
