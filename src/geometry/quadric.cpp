#include "geometry/quadric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/polynomial_roots.hpp"

namespace solidray {

namespace {

Matrix4 matrix_from_coefficients(const Vec3& abc, const Vec3& def, const Vec3& ghi, double j) {
  Matrix4 q;
  q.m[0][0] = abc.x;
  q.m[1][1] = abc.y;
  q.m[2][2] = abc.z;
  q.m[0][1] = q.m[1][0] = 0.5 * def.x;  // D xy
  q.m[0][2] = q.m[2][0] = 0.5 * def.y;  // E xz
  q.m[1][2] = q.m[2][1] = 0.5 * def.z;  // F yz
  q.m[0][3] = q.m[3][0] = 0.5 * ghi.x;  // G x
  q.m[1][3] = q.m[3][1] = 0.5 * ghi.y;  // H y
  q.m[2][3] = q.m[3][2] = 0.5 * ghi.z;  // I z
  q.m[3][3] = j;
  return q;
}

}  // namespace

Quadric::Quadric(const Vec3& abc, const Vec3& def, const Vec3& ghi, double j, const Transform& world_from_object,
                 bool inverted)
    : Quadric(matrix_from_coefficients(abc, def, ghi, j), world_from_object, inverted) {}

Quadric::Quadric(const Matrix4& q, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted) {
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k) q_[i][k] = 0.5 * (q.m[i][k] + q.m[k][i]);
  // With f = xᵀAx + 2bᵀx + c (A the upper 3 × 3 block, b the last column) and σ = −1 when
  // inverted (the solid {f ≥ 0} is then {σf ≤ 0}), the solid is bounded when σA is positive
  // definite (Sylvester: its leading minors are positive). Completing the square about the
  // centre x0 = −A⁻¹b, σf = σ((x − x0)ᵀA(x − x0) − k) with k = bᵀA⁻¹b − c, so the solid is
  // the ellipsoid (x − x0)ᵀ(σA)(x − x0) ≤ σk — nothing when σk < 0 — and its extent along
  // axis i is √(σk·(σA)⁻¹_ii) (the support function of an ellipsoid {yᵀMy ≤ 1} along e_i is
  // √(M⁻¹_ii)).
  //
  // An axis that f does not depend on at all (its row of Q, linear term included, exactly
  // zero) leaves the solid unbounded along it, and f is a quadric of the other axes alone:
  // x² + z² − r² is the disc x² + z² ≤ r² swept along y. The same test on the sub-matrix
  // of the remaining axes then bounds those axes (an infinite cylinder is finite across
  // its axis, x² − 1 ≤ 0 is a slab); the free axes stay infinite.
  separable_ = q_[0][1] == 0 && q_[0][2] == 0 && q_[1][2] == 0;
  const double sigma = inverted ? -1 : 1;
  int axes[3], m = 0;  // the axes f depends on
  for (int i = 0; i < 3; ++i)
    if (q_[i][0] != 0 || q_[i][1] != 0 || q_[i][2] != 0 || q_[i][3] != 0) axes[m++] = i;
  if (m == 0) return;  // f is constant: everything or nothing, left unbounded
  double a[3][3];
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < m; ++k) a[i][k] = sigma * q_[axes[i]][axes[k]];
  double inv[3][3];  // the adjugate, then divided by the determinant
  double det = 0;
  bool definite = false;
  if (m == 3) {
    const double minor2 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    inv[0][0] = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    inv[0][1] = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    inv[0][2] = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    inv[1][1] = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    inv[1][2] = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    inv[2][2] = minor2;
    inv[1][0] = inv[0][1];
    inv[2][0] = inv[0][2];
    inv[2][1] = inv[1][2];
    det = a[0][0] * inv[0][0] + a[0][1] * inv[1][0] + a[0][2] * inv[2][0];
    definite = a[0][0] > 0 && minor2 > 0 && det > 0;
  } else if (m == 2) {
    inv[0][0] = a[1][1];
    inv[0][1] = -a[0][1];
    inv[1][0] = -a[1][0];
    inv[1][1] = a[0][0];
    det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    definite = a[0][0] > 0 && det > 0;
  } else {
    inv[0][0] = 1;
    det = a[0][0];
    definite = det > 0;
  }
  if (!definite) return;
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < m; ++k) inv[i][k] /= det;
  double b[3], centre[3];
  for (int i = 0; i < m; ++i) b[i] = sigma * q_[axes[i]][3];
  double k = -sigma * q_[3][3];
  for (int i = 0; i < m; ++i) {
    double sum = 0;
    for (int l = 0; l < m; ++l) sum += inv[i][l] * b[l];
    centre[i] = -sum;
    k -= b[i] * centre[i];  // bᵀA⁻¹b = −bᵀx0
  }
  if (k < 0) {
    object_bounds_ = Bounds3{};  // empty: σf > 0 everywhere, no surface either
    return;
  }
  Bounds3 box = Bounds3::infinite();
  for (int i = 0; i < m; ++i) {
    const double half = std::sqrt(k * inv[i][i]);
    // A little slack for the rounding of the roots found on the surface.
    const double pad = 1e-9 * (std::abs(centre[i]) + half) + 1e-300;
    const double lo = centre[i] - half - pad, hi = centre[i] + half + pad;
    if (!std::isfinite(lo) || !std::isfinite(hi)) return;
    box.lo[axes[i]] = lo;
    box.hi[axes[i]] = hi;
  }
  object_bounds_ = box;
}

Bounds3 Quadric::bounds() const {
  if (object_bounds_.empty() || object_bounds_.is_infinite()) return object_bounds_;
  return world_from_object().bounds(object_bounds_);
}

namespace {

// The least value of a·x² + b·x for x in [lo, hi] (ends possibly infinite): −∞ where it
// is unbounded below there.
double least_over(double a, double b, double lo, double hi) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (a > 0) {
    const double x = std::clamp(-b / (2 * a), lo, hi);  // the vertex, or the nearer end
    return a * x * x + b * x;
  }
  if (a < 0) return std::isfinite(lo) && std::isfinite(hi) ? std::min(a * lo * lo + b * lo, a * hi * hi + b * hi) : -inf;
  if (b > 0) return std::isfinite(lo) ? b * lo : -inf;
  if (b < 0) return std::isfinite(hi) ? b * hi : -inf;
  return 0;
}

}  // namespace

// With no mixed terms, σf = Σᵢ (aᵢxᵢ² + bᵢxᵢ) + c (σ = −1 when inverted), and within the box
// a point of the solid has, on each axis i, aᵢxᵢ² + bᵢxᵢ ≤ R = −c − Σ_{j≠i} min_j, the least
// the other axes' terms can be in their ranges. For aᵢ > 0 that confines xᵢ to the vertex
// ± √(R/aᵢ + (bᵢ/2aᵢ)²); for aᵢ = 0 to a half-line; aᵢ < 0 (the hyperboloid's own axis)
// confines nothing more. A range one axis loses can shrink another's R, so the axes are
// taken twice. Exact for the box of {σf ≤ 0} ∩ box along each axis up to that decoupling
// (a cone between two planes gets its base disc's square), padded for rounding.
Bounds3 Quadric::solid_bounds_within(const Bounds3& box) const {
  const Bounds3 plain = Shape::solid_bounds_within(box);
  if (!separable_ || plain.empty() || plain.is_infinite()) return plain;
  Bounds3 o = world_from_object().inverse().bounds(plain);
  const double sigma = inverted() ? -1 : 1;
  double a[3], b[3];
  for (int i = 0; i < 3; ++i) {
    a[i] = sigma * q_[i][i];
    b[i] = 2 * sigma * q_[i][3];
  }
  const double c = sigma * q_[3][3];
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < 3; ++i) {
      double rest = -c;
      for (int j = 0; j < 3; ++j)
        if (j != i) rest -= least_over(a[j], b[j], o.lo[j], o.hi[j]);
      if (!std::isfinite(rest)) continue;  // another axis is free to make room
      double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
      if (a[i] > 0) {
        const double v = -b[i] / (2 * a[i]);
        const double half = std::sqrt(std::max(0.0, rest / a[i] + v * v));
        const double pad = 1e-9 * (std::abs(v) + half) + 1e-300;
        lo = v - half - pad;
        hi = v + half + pad;
      } else if (a[i] == 0 && b[i] != 0) {
        // bᵢxᵢ ≤ R: xᵢ ≤ R/bᵢ for bᵢ > 0, xᵢ ≥ R/bᵢ for bᵢ < 0.
        const double edge = rest / b[i];
        const double pad = 1e-9 * std::abs(edge) + 1e-300;
        if (b[i] > 0)
          hi = edge + pad;
        else
          lo = edge - pad;
      } else {
        continue;
      }
      // Never past a point of the range (a solid found empty by rounding keeps a sliver).
      o.lo[i] = std::min(std::max(o.lo[i], lo), o.hi[i]);
      o.hi[i] = std::max(std::min(o.hi[i], hi), o.lo[i]);
    }
  return overlap(plain, world_from_object().bounds(o));
}

double Quadric::object_value(const Vec3& p) const {
  double f = q_[3][3];
  for (int i = 0; i < 3; ++i) {
    f += 2 * q_[i][3] * p[i];
    for (int k = 0; k < 3; ++k) f += q_[i][k] * p[i] * p[k];
  }
  return f;
}

int Quadric::intervals(const Ray& r, double lo[2], double hi[2]) const {
  // Start from the ray's closest approach to the object-space origin: a far-away origin
  // would make pᵀQp large and cancel against the other terms.
  const double vv = dot(r.direction, r.direction);
  if (vv == 0) return 0;
  const double shift = -dot(r.origin, r.direction) / vv;
  const Vec3 p = r.origin + shift * r.direction;
  const Vec3& v = r.direction;
  // Qp for the homogeneous point (p, 1) and Qv for the direction (v, 0).
  double qp[4], qv[3];
  for (int i = 0; i < 4; ++i) qp[i] = q_[i][0] * p.x + q_[i][1] * p.y + q_[i][2] * p.z + q_[i][3];
  for (int i = 0; i < 3; ++i) qv[i] = q_[i][0] * v.x + q_[i][1] * v.y + q_[i][2] * v.z;
  const double a = v.x * qv[0] + v.y * qv[1] + v.z * qv[2];
  const double half_b = v.x * qp[0] + v.y * qp[1] + v.z * qp[2];
  const double c = p.x * qp[0] + p.y * qp[1] + p.z * qp[2] + qp[3];
  const int n = quadratic_nonpositive_intervals(a, 2 * half_b, c, lo, hi);
  for (int i = 0; i < n; ++i) {
    lo[i] += shift;  // ±∞ stays ±∞
    hi[i] += shift;
  }
  return n;
}

std::optional<Hit> Quadric::intersect(const Ray& ray, double t_min, double t_max) const {
  double lo[2], hi[2];
  const int n = intervals(object_ray(ray), lo, hi);
  // The interval ends in ascending order; infinite ends are not surfaces.
  for (int i = 0; i < n; ++i)
    for (double t : {lo[i], hi[i]})
      if (t > t_min && t < t_max && t != std::numeric_limits<double>::infinity()) return Hit{t, this, 0};
  return std::nullopt;
}

void Quadric::object_spans(const Ray& r, SpanList& out) const {
  double lo[2], hi[2];
  const int n = intervals(r, lo, hi);
  for (int i = 0; i < n; ++i) out.push_back({{lo[i], this, 0}, {hi[i], this, 0}});
}

Vec3 Quadric::object_normal(const Vec3& p, std::int32_t) const {
  // ½∇f = the first three rows of Q·(p, 1).
  Vec3 g;
  for (int i = 0; i < 3; ++i) g[i] = q_[i][0] * p.x + q_[i][1] * p.y + q_[i][2] * p.z + q_[i][3];
  return g;
}

bool Quadric::object_inside(const Vec3& p) const { return object_value(p) <= 0; }

}  // namespace solidray
