#include "geometry/plane_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/polynomial_roots.hpp"

namespace solidray {

PlaneCurve PlaneCurve::bezier(const std::array<std::array<double, 2>, 4>& p) {
  // (1−s)³P0 + 3s(1−s)²P1 + 3s²(1−s)P2 + s³P3 in powers of s.
  PlaneCurve c;
  for (int k = 0; k < 2; ++k) {
    auto& out = k == 0 ? c.u : c.v;
    out = {-p[0][k] + 3 * p[1][k] - 3 * p[2][k] + p[3][k], 3 * p[0][k] - 6 * p[1][k] + 3 * p[2][k],
           -3 * p[0][k] + 3 * p[1][k], p[0][k]};
  }
  return c;
}

PlaneCurve PlaneCurve::catmull_rom(const std::array<std::array<double, 2>, 4>& p) {
  // ½·(2P1 + (P2 − P0)s + (2P0 − 5P1 + 4P2 − P3)s² + (−P0 + 3P1 − 3P2 + P3)s³).
  PlaneCurve c;
  for (int k = 0; k < 2; ++k) {
    auto& out = k == 0 ? c.u : c.v;
    out = {0.5 * (-p[0][k] + 3 * p[1][k] - 3 * p[2][k] + p[3][k]),
           0.5 * (2 * p[0][k] - 5 * p[1][k] + 4 * p[2][k] - p[3][k]), 0.5 * (p[2][k] - p[0][k]), p[1][k]};
  }
  return c;
}

PlaneCurve PlaneCurve::quadratic_spline(const std::array<std::array<double, 2>, 3>& p) {
  // p1 + T·s + (p2 − p1 − T)·s², T = (p2 − p0)/2.
  PlaneCurve c;
  for (int k = 0; k < 2; ++k) {
    auto& out = k == 0 ? c.u : c.v;
    const double t = 0.5 * (p[2][k] - p[0][k]);
    out = {0, p[2][k] - p[1][k] - t, t, p[1][k]};
  }
  return c;
}

std::array<std::array<double, 2>, 4> PlaneCurve::bezier_points() const {
  // Inverting bezier(): P0 = c3, P1 = c3 + c2/3, P2 = c3 + 2c2/3 + c1/3, P3 = c0 + c1 + c2 + c3.
  std::array<std::array<double, 2>, 4> p{};
  for (int k = 0; k < 2; ++k) {
    const auto& c = k == 0 ? u : v;
    p[0][k] = c[3];
    p[1][k] = c[3] + c[2] / 3;
    p[2][k] = c[3] + (2 * c[2] + c[1]) / 3;
    p[3][k] = c[0] + c[1] + c[2] + c[3];
  }
  return p;
}

double PlaneCurve::nearest(double pu, double pv) const {
  double best = 0, best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 32; ++i) {
    const double s = i / 32.0, du = at(u, s) - pu, dv = at(v, s) - pv;
    if (du * du + dv * dv < best_d) {
      best_d = du * du + dv * dv;
      best = s;
    }
  }
  for (int i = 0; i < 8; ++i) {
    const double du = at(u, best) - pu, dv = at(v, best) - pv;
    const double tu = slope(u, best), tv = slope(v, best);
    const double su = 6 * u[0] * best + 2 * u[1], sv = 6 * v[0] * best + 2 * v[1];
    const double g = du * tu + dv * tv, h = tu * tu + tv * tv + du * su + dv * sv;
    if (!(h > 0)) break;
    best = std::clamp(best - g / h, 0.0, 1.0);
  }
  return best;
}

int unit_cubic_roots(const double c_in[4], double out[3]) {
  // A leading coefficient that is rounding noise (a Catmull–Rom piece whose cubic term
  // cancels to 10⁻¹⁶) is zero: the closed form would chase a root near 10¹⁶ and lose the
  // others.
  double c[4] = {c_in[0], c_in[1], c_in[2], c_in[3]};
  const double scale = std::abs(c[1]) + std::abs(c[2]) + std::abs(c[3]);
  for (int i = 0; i < 2 && std::abs(c[i]) <= 1e-12 * scale; ++i) c[i] = 0;
  if (c[0] == 0 && c[1] == 0 && c[2] == 0) return 0;
  double r[3];
  const int n = solve_cubic(c, r);
  int k = 0;
  for (int i = 0; i < n; ++i)
    if (r[i] >= 0 && r[i] < 1 && (k == 0 || r[i] != out[k - 1])) out[k++] = r[i];
  return k;
}

}  // namespace solidray
