#include "geometry/poly.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "core/roots.hpp"
#include "core/small_sort.hpp"

namespace solidray {

namespace {

constexpr int kMaxSpans = Poly::kMaxOrder / 2 + 2;

// out = a · (c0 + c1·s), with a of degree `deg` in ascending order (a[d] is the s^d term).
void multiply_linear(const double* a, int deg, double c0, double c1, double* out) {
  out[deg + 1] = a[deg] * c1;
  for (int d = deg; d > 0; --d) out[d] = a[d] * c0 + a[d - 1] * c1;
  out[0] = a[0] * c0;
}

}  // namespace

int Poly::povray_term_index(int order, int i, int j, int k) {
  // Count the terms listed before x^i y^j z^k: all with a larger x exponent, then those with
  // the same x exponent and a larger y exponent, then the larger z exponents.
  int index = 0;
  for (int a = order; a > i; --a) {
    const int m = order - a;  // j + k ≤ m: (m+1)(m+2)/2 terms
    index += (m + 1) * (m + 2) / 2;
  }
  const int m = order - i;
  for (int b = m; b > j; --b) index += m - b + 1;
  index += (m - j) - k;
  return index;
}

Poly::Poly(int order, const std::vector<double>& coefficients, bool sturm, const Transform& world_from_object,
           bool inverted)
    : TransformedShape(world_from_object, inverted), order_(order), sturm_(sturm) {
  if (order < 2 || order > kMaxOrder)
    throw InputError(fmt::format("poly: the order must be between 2 and {}, not {}", kMaxOrder, order));
  if (static_cast<int>(coefficients.size()) != term_count(order))
    throw InputError(
        fmt::format("poly: order {} needs {} coefficients, not {}", order, term_count(order), coefficients.size()));
  for (int i = order; i >= 0; --i)
    for (int j = order - i; j >= 0; --j)
      for (int k = order - i - j; k >= 0; --k) {
        const double c = coefficients[static_cast<std::size_t>(povray_term_index(order, i, j, k))];
        if (!std::isfinite(c)) throw InputError("poly: a coefficient is not a finite number");
        if (c != 0) terms_.push_back({c, i, j, k});
      }
  if (terms_.empty()) throw InputError("poly: all coefficients are zero");
}

double Poly::evaluate(const Vec3& p) const {
  double px[kMaxOrder + 1], py[kMaxOrder + 1], pz[kMaxOrder + 1];
  px[0] = py[0] = pz[0] = 1;
  for (int d = 1; d <= order_; ++d) {
    px[d] = px[d - 1] * p.x;
    py[d] = py[d - 1] * p.y;
    pz[d] = pz[d - 1] * p.z;
  }
  double f = 0;
  for (const Term& t : terms_) f += t.c * px[t.i] * py[t.j] * pz[t.k];
  return f;
}

bool Poly::object_inside(const Vec3& p) const { return evaluate(p) < 0; }

Vec3 Poly::object_normal(const Vec3& p, std::int32_t) const {
  double px[kMaxOrder + 1], py[kMaxOrder + 1], pz[kMaxOrder + 1];
  px[0] = py[0] = pz[0] = 1;
  for (int d = 1; d <= order_; ++d) {
    px[d] = px[d - 1] * p.x;
    py[d] = py[d - 1] * p.y;
    pz[d] = pz[d - 1] * p.z;
  }
  Vec3 g{0, 0, 0};
  for (const Term& t : terms_) {
    if (t.i > 0) g.x += t.c * t.i * px[t.i - 1] * py[t.j] * pz[t.k];
    if (t.j > 0) g.y += t.c * t.j * px[t.i] * py[t.j - 1] * pz[t.k];
    if (t.k > 0) g.z += t.c * t.k * px[t.i] * py[t.j] * pz[t.k - 1];
  }
  return g;
}

int Poly::solid_spans(const Ray& r, double enter[], double exit[]) const {
  const double len2 = dot(r.direction, r.direction);
  if (!(len2 > 0) || !std::isfinite(len2)) return 0;
  const double inv_len = 1 / std::sqrt(len2);
  const Vec3 u = r.direction * inv_len;
  // s is unit length along the ray from its closest approach p to the object's origin: the
  // expanded coefficients then stay of the size of f near the object.
  const double s0 = -dot(r.origin, u);
  const Vec3 p = r.origin + s0 * u;

  // Powers of the linear polynomials x(s) = p.x + u.x·s etc., ascending in s.
  double X[kMaxOrder + 1][kMaxOrder + 1], Y[kMaxOrder + 1][kMaxOrder + 1], Z[kMaxOrder + 1][kMaxOrder + 1];
  X[0][0] = Y[0][0] = Z[0][0] = 1;
  for (int d = 1; d <= order_; ++d) {
    multiply_linear(X[d - 1], d - 1, p.x, u.x, X[d]);
    multiply_linear(Y[d - 1], d - 1, p.y, u.y, Y[d]);
    multiply_linear(Z[d - 1], d - 1, p.z, u.z, Z[d]);
  }
  // g(s) = f(p + s·u) = Σ c·X^i·Y^j·Z^k; the terms are sorted by (i, j), so X^i·Y^j is formed
  // once per group and multiplied by that group's polynomial in z.
  double g[kMaxOrder + 1] = {};
  double zsum[kMaxOrder + 1];
  double xy[2 * kMaxOrder + 1];
  for (std::size_t a = 0; a < terms_.size();) {
    const int i = terms_[a].i, j = terms_[a].j;
    int zdeg = 0;
    std::fill(zsum, zsum + kMaxOrder + 1, 0.0);
    for (; a < terms_.size() && terms_[a].i == i && terms_[a].j == j; ++a) {
      const Term& t = terms_[a];
      for (int d = 0; d <= t.k; ++d) zsum[d] += t.c * Z[t.k][d];
      zdeg = std::max(zdeg, t.k);
    }
    for (int d = 0; d <= i + j; ++d) xy[d] = 0;
    for (int d = 0; d <= i; ++d)
      for (int e = 0; e <= j; ++e) xy[d + e] += X[i][d] * Y[j][e];
    for (int d = 0; d <= i + j; ++d)
      for (int e = 0; e <= zdeg; ++e) g[d + e] += xy[d] * zsum[e];
  }

  // Drop leading coefficients lost to rounding (a ray along an asymptotic direction): the
  // roots they would add lie ~1/ε away.
  double largest = 0;
  for (int d = 0; d <= order_; ++d) largest = std::max(largest, std::abs(g[d]));
  if (largest == 0) return 0;
  int degree = order_;
  while (degree > 0 && std::abs(g[degree]) <= 1e-13 * largest) --degree;

  double c[kMaxOrder + 1];  // descending, for the solvers
  for (int d = 0; d <= degree; ++d) c[d] = g[degree - d];
  double s[kMaxOrder];
  int n = 0;
  if (degree == 1) {
    s[0] = -c[1] / c[0];
    n = 1;
  } else if (degree == 2 && !sturm_) {
    n = solve_quadratic(c[0], c[1], c[2], s);
  } else if (degree == 3 && !sturm_) {
    n = solve_cubic(c, s);
  } else if (degree == 4 && !sturm_) {
    n = solve_quartic(c, s);
  } else if (degree >= 2) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    n = solve_polynomial_sturm(c, degree, -inf, inf, s);
  }
  // Ascending (the solvers mostly are already).
  sort_small(s, s + n);

  auto g_at = [&](double x) {
    double v = c[0];
    for (int d = 1; d <= degree; ++d) v = v * x + c[d];
    return v;
  };
  // The pieces of the line between consecutive roots, the two infinite ends included, each
  // classified by the sign of g at one interior point.
  constexpr double inf = std::numeric_limits<double>::infinity();
  int count = 0;
  bool open = false;
  for (int piece = 0; piece <= n; ++piece) {
    const double lo = piece == 0 ? -inf : s[piece - 1];
    const double hi = piece == n ? inf : s[piece];
    double sample;
    if (n == 0)
      sample = 0;
    else if (piece == 0)
      sample = hi - std::max(1.0, std::abs(hi));
    else if (piece == n)
      sample = lo + std::max(1.0, std::abs(lo));
    else
      sample = 0.5 * (lo + hi);
    const bool inside = lo < hi && g_at(sample) < 0;
    if (inside && !open) {
      enter[count] = lo;
      open = true;
    } else if (!inside && open && lo < hi) {
      exit[count++] = lo;
      open = false;
    }
  }
  if (open) exit[count++] = inf;
  for (int i = 0; i < count; ++i) {
    enter[i] = std::isfinite(enter[i]) ? (s0 + enter[i]) * inv_len : enter[i];
    exit[i] = std::isfinite(exit[i]) ? (s0 + exit[i]) * inv_len : exit[i];
  }
  return count;
}

std::optional<Hit> Poly::intersect(const Ray& ray, double t_min, double t_max) const {
  double enter[kMaxSpans], exit[kMaxSpans];
  const int n = solid_spans(object_ray(ray), enter, exit);
  for (int i = 0; i < n; ++i) {
    if (enter[i] > t_min && enter[i] < t_max && std::isfinite(enter[i])) return Hit{enter[i], this, 0};
    if (exit[i] > t_min && exit[i] < t_max && std::isfinite(exit[i])) return Hit{exit[i], this, 0};
  }
  return std::nullopt;
}

void Poly::object_spans(const Ray& r, SpanList& out) const {
  double enter[kMaxSpans], exit[kMaxSpans];
  const int n = solid_spans(r, enter, exit);
  for (int i = 0; i < n; ++i) out.push_back({{enter[i], this, 0}, {exit[i], this, 0}});
}

}  // namespace solidray
