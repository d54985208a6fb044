#include "geometry/blob.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "core/roots.hpp"
#include "geometry/crossing_spans.hpp"

namespace solidray {

namespace {

// A stretch of the ray (in the unit-speed parameter τ) on which one component's field is
// one quartic: the distance is to a point (a centre, a cylinder's end) or to an axis line.
struct Piece {
  double lo, hi;
  std::uint32_t component;
  enum Kind : std::uint8_t { to_a, to_b, to_axis } kind;
};

// The interval of τ where |w + τ·d|² < r² (w, d in the component's space), if any.
bool within(const Vec3& w, const Vec3& d, double r2, double& lo, double& hi) {
  double roots[2];
  if (solve_quadratic(dot(d, d), 2 * dot(w, d), dot(w, w) - r2, roots) < 2 || !(roots[0] < roots[1])) return false;
  lo = roots[0];
  hi = roots[1];
  return true;
}

// Real roots in (lo, hi] of the polynomial c[0]·σ⁴ + … + c[4], ascending, appended.
void roots_between(const double c[5], double lo, double hi, bool sturm, std::vector<double>& out) {
  int degree = 4, first = 0;
  while (degree > 0 && c[first] == 0) {
    ++first;
    --degree;
  }
  if (degree == 0) return;
  double r[kMaxSturmDegree];
  int n;
  if (sturm) {
    n = solve_polynomial_sturm(c + first, degree, lo, hi, r);
  } else if (degree == 4) {
    n = solve_quartic(c, r);
  } else if (degree == 3) {
    n = solve_cubic(c + 1, r);
  } else if (degree == 2) {
    n = solve_quadratic(c[2], c[3], c[4], r);
  } else {
    r[0] = -c[4] / c[3];
    n = 1;
  }
  for (int i = 0; i < n; ++i)
    if (r[i] > lo && r[i] <= hi) out.push_back(r[i]);
}

}  // namespace

Blob::Blob(std::vector<Component> components, double threshold, bool sturm, const Transform& world_from_object,
           bool inverted)
    : TransformedShape(world_from_object, inverted), threshold_(threshold), sturm_(sturm) {
  if (!(threshold > 0)) throw InputError("a blob's threshold must be positive");
  for (Component& c : components) {
    if (!(c.radius > 0)) throw InputError("a blob component's radius must be positive");
    Prepared p;
    p.moved = !c.placement.is_identity();
    if (c.cylinder) {
      p.length = length(c.b - c.a);
      if (!(p.length > 0)) throw InputError("a blob cylinder's two ends are the same point");
      p.axis_unit = (c.b - c.a) / p.length;
    }
    p.c = std::move(c);
    parts_.push_back(std::move(p));
  }
}

Bounds3 Blob::bounds() const {
  if (inverted()) return Bounds3::infinite();
  // Only components of positive strength make solid; negative ones only carve.
  Bounds3 b;
  for (const Prepared& p : parts_) {
    if (!(p.c.strength > 0)) continue;
    Bounds3 own{min(p.c.a, p.c.cylinder ? p.c.b : p.c.a) - Vec3(p.c.radius),
                max(p.c.a, p.c.cylinder ? p.c.b : p.c.a) + Vec3(p.c.radius)};
    b.grow(p.moved ? p.c.placement.bounds(own) : own);
  }
  return world_from_object().bounds(b);
}

double Blob::contribution(const Prepared& p, const Vec3& point) {
  const Vec3 q = p.moved ? p.c.placement.inverse_point(point) : point;
  Vec3 w = q - p.c.a;
  if (p.c.cylinder) w -= p.axis_unit * std::clamp(dot(w, p.axis_unit), 0.0, p.length);
  const double u = 1 - dot(w, w) / (p.c.radius * p.c.radius);
  return u > 0 ? p.c.strength * u * u : 0.0;
}

double Blob::field(const Vec3& point) const {
  double sum = 0;
  for (const Prepared& p : parts_) sum += contribution(p, point);
  return sum;
}

Shape::PartMaterials Blob::part_materials(const Ray& ray, const Hit& hit) const {
  PartMaterials out;
  out.material[0] = attributes.material;
  out.count = 1;
  if (materials_.size() != parts_.size()) return out;
  const Vec3 p = object_ray(ray).at(hit.t);
  out.count = 0;
  for (std::size_t k = 0; k < parts_.size(); ++k) {
    const double share = std::abs(contribution(parts_[k], p));
    if (!(share > 0)) continue;
    const std::uint32_t m = materials_[k] == own_material ? attributes.material : materials_[k];
    int slot = 0;
    while (slot < out.count && out.material[slot] != m) ++slot;
    if (slot < out.count) {
      out.weight[slot] += share;
    } else if (out.count < PartMaterials::capacity) {
      out.material[out.count] = m;
      out.weight[out.count++] = share;
    } else {  // full: the smallest share gives way to a larger one
      int smallest = 0;
      for (int i = 1; i < out.count; ++i)
        if (out.weight[i] < out.weight[smallest]) smallest = i;
      if (share > out.weight[smallest]) {
        out.material[smallest] = m;
        out.weight[smallest] = share;
      }
    }
  }
  if (out.count == 0) {  // (a hit is within some component's reach; rounding aside)
    out.material[0] = attributes.material;
    out.weight[0] = 1;
    out.count = 1;
    return out;
  }
  double kept = 0;
  for (int i = 0; i < out.count; ++i) kept += out.weight[i];
  for (int i = 0; i < out.count; ++i) out.weight[i] /= kept;
  return out;
}

Vec3 Blob::field_gradient(const Vec3& point) const {
  Vec3 g(0.0);
  for (const Prepared& p : parts_) {
    const Vec3 q = p.moved ? p.c.placement.inverse_point(point) : point;
    Vec3 w = q - p.c.a;  // from the nearest point of the centre or axis to q
    if (p.c.cylinder) w -= p.axis_unit * std::clamp(dot(w, p.axis_unit), 0.0, p.length);
    const double r2 = p.c.radius * p.c.radius;
    const double u = 1 - dot(w, w) / r2;
    if (!(u > 0)) continue;
    // d/dq of S·u² = S·2u·(−2w/R²), back to blob space by the inverse transpose.
    const Vec3 own = w * (-4 * p.c.strength * u / r2);
    g += p.moved ? p.c.placement.normal(own) : own;
  }
  return g;
}

void Blob::crossings(const Ray& r, std::vector<double>& out) const {
  const double speed = length(r.direction);
  if (!(speed > 0)) return;
  const Vec3 dir = r.direction / speed;  // τ = speed·t: distance along the ray
  // Per-thread scratch: the per-ray path does not allocate once warm.
  thread_local std::vector<Piece> pieces;
  thread_local std::vector<double> cuts, roots;
  pieces.clear();
  for (std::uint32_t k = 0; k < parts_.size(); ++k) {
    const Prepared& p = parts_[k];
    const Vec3 o = p.moved ? p.c.placement.inverse_point(r.origin) : r.origin;
    const Vec3 d = p.moved ? p.c.placement.inverse_vector(dir) : dir;
    const double r2 = p.c.radius * p.c.radius;
    double lo, hi;
    if (!p.c.cylinder) {
      if (within(o - p.c.a, d, r2, lo, hi)) pieces.push_back({lo, hi, k, Piece::to_a});
      continue;
    }
    // s(τ) = s0 + s1·τ, the position along the axis: the caps where s < 0 and s > L.
    const Vec3 w = o - p.c.a;
    const double s0 = dot(w, p.axis_unit), s1 = dot(d, p.axis_unit);
    auto clip = [&](double lo, double hi, double s_lo, double s_hi, Piece::Kind kind) {
      // [lo, hi] ∩ {τ : s_lo ≤ s(τ) ≤ s_hi}
      if (s1 != 0) {
        double a = (s_lo - s0) / s1, b = (s_hi - s0) / s1;
        if (a > b) std::swap(a, b);
        lo = std::max(lo, a);
        hi = std::min(hi, b);
      } else if (s0 < s_lo || s0 > s_hi) {
        return;
      }
      if (lo < hi) pieces.push_back({lo, hi, k, kind});
    };
    const double inf = std::numeric_limits<double>::infinity();
    if (within(w, d, r2, lo, hi)) clip(lo, hi, -inf, 0, Piece::to_a);
    if (within(o - p.c.b, d, r2, lo, hi)) clip(lo, hi, p.length, inf, Piece::to_b);
    // The body: the distance to the axis line, |w + τd|² − s(τ)².
    const double a2 = dot(d, d) - s1 * s1, b1 = 2 * (dot(w, d) - s0 * s1), c0 = dot(w, w) - s0 * s0 - r2;
    double roots[2];
    if (a2 > 1e-14 * dot(d, d)) {
      if (solve_quadratic(a2, b1, c0, roots) == 2 && roots[0] < roots[1]) clip(roots[0], roots[1], 0, p.length, Piece::to_axis);
    } else if (c0 < 0) {  // along the axis, within reach of it
      clip(-inf, inf, 0, p.length, Piece::to_axis);
    }
  }
  if (pieces.empty()) return;
  cuts.clear();
  for (const Piece& p : pieces) {
    cuts.push_back(p.lo);
    cuts.push_back(p.hi);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = cuts[i], hi = cuts[i + 1];
    // The pieces' sum in σ = τ − lo, each with the ray's origin moved to τ = lo.
    double c[5] = {0, 0, 0, 0, -threshold_};
    bool any = false;
    for (const Piece& piece : pieces) {
      if (!(piece.lo <= lo && piece.hi >= hi)) continue;
      any = true;
      const Prepared& p = parts_[piece.component];
      const Vec3 o = p.moved ? p.c.placement.inverse_point(r.origin + lo * dir) : r.origin + lo * dir;
      const Vec3 d = p.moved ? p.c.placement.inverse_vector(dir) : dir;
      const Vec3 w = o - (piece.kind == Piece::to_b ? p.c.b : p.c.a);
      double qa = dot(d, d), qb = 2 * dot(w, d), qc = dot(w, w);
      if (piece.kind == Piece::to_axis) {
        const double s0 = dot(w, p.axis_unit), s1 = dot(d, p.axis_unit);
        qa -= s1 * s1;
        qb -= 2 * s0 * s1;
        qc -= s0 * s0;
      }
      // u = 1 − q/R², the field S·u².
      const double r2 = p.c.radius * p.c.radius;
      const double u2 = -qa / r2, u1 = -qb / r2, u0 = 1 - qc / r2, s = p.c.strength;
      c[0] += s * u2 * u2;
      c[1] += s * 2 * u2 * u1;
      c[2] += s * (u1 * u1 + 2 * u2 * u0);
      c[3] += s * 2 * u1 * u0;
      c[4] += s * u0 * u0;
    }
    if (!any) continue;
    roots.clear();
    roots_between(c, 0, hi - lo, sturm_, roots);
    std::sort(roots.begin(), roots.end());
    for (double s : roots) out.push_back((lo + s) / speed);
  }
}

void Blob::object_spans(const Ray& r, SpanList& out) const {
  thread_local std::vector<double> roots;
  thread_local std::vector<Crossing> t;
  roots.clear();
  crossings(r, roots);
  t.clear();
  for (double v : roots) t.emplace_back(v, 0);
  spans_from_crossings(this, r, t, [&](const Vec3& p) { return field(p) > threshold_; }, out);
}

std::optional<Hit> Blob::intersect(const Ray& ray, double t_min, double t_max) const {
  thread_local SpanList spans;
  spans.clear();
  object_spans(object_ray(ray), spans);
  return first_surface_hit(this, spans, t_min, t_max);
}

Vec3 Blob::object_normal(const Vec3& p, std::int32_t) const {
  const Vec3 g = field_gradient(p);
  return length_squared(g) > 0 ? -g : Vec3(0, 1, 0);
}

bool Blob::object_inside(const Vec3& p) const { return field(p) > threshold_; }

}  // namespace solidray
