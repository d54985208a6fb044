#include "geometry/torus.hpp"
#include "geometry/surface_uv.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"

namespace solidray {

Torus::Torus(double major_radius, double minor_radius, bool sturm, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), major_(major_radius), minor_(minor_radius), sturm_(sturm) {
  if (!(major_radius > 0) || !(minor_radius > 0)) throw InputError("torus: both radii must be positive");
}

Bounds3 Torus::bounds() const {
  if (inverted()) return Bounds3::infinite();
  // The tube is the circle of radius R in the xz plane grown by the ball of radius r, so its
  // box is the sum of theirs (the boxes of a Minkowski sum add).
  const Bounds3 circle = world_from_object().round_bounds(Vec3(0), major_, true, false, true);
  const Bounds3 ball = world_from_object().round_bounds(Vec3(0), minor_, true, true, true);
  const Vec3 centre = world_from_object().point(Vec3(0));
  return {circle.lo + (ball.lo - centre), circle.hi + (ball.hi - centre)};
}

// Inlined into both callers: the Chord then stays in registers (a call and its stores were
// ~5 % of a torus hit).
[[gnu::always_inline]] inline bool Torus::chord(const Ray& r, Chord& ch) const {
  const double len2 = dot(r.direction, r.direction);
  if (len2 == 0) return false;
  ch.len = std::sqrt(len2);
  ch.inv_len = 1 / ch.len;
  const Vec3 u = r.direction * ch.inv_len;
  // s measures unit length along the ray from its closest approach p to the centre.
  const double s0 = -dot(r.origin, u);
  const Vec3 p = r.origin + s0 * u;
  const double pp = dot(p, p);
  const double outer = major_ + minor_;
  if (pp >= outer * outer) return false;  // misses (or touches) the bounding sphere
  const double half_chord = std::sqrt(outer * outer - pp);
  double s_lo = -half_chord, s_hi = half_chord;
  // And the slab |y| ≤ r that holds the tube.
  if (u.y != 0) {
    const double inv_uy = 1 / u.y;
    double a = (-minor_ - p.y) * inv_uy, b = (minor_ - p.y) * inv_uy;
    if (a > b) std::swap(a, b);
    s_lo = std::max(s_lo, a);
    s_hi = std::min(s_hi, b);
    if (!(s_lo < s_hi)) return false;
  } else if (std::abs(p.y) >= minor_) {
    return false;
  }
  // Through the hole: every solid point has ρ = √(x² + z²) ≥ R − r, and the set ρ < R − r
  // (a solid cylinder) is convex, so a chord whose two ends lie in it lies in it and meets
  // no solid. The small margin keeps a ray that grazes the inner equator (ρ = R − r at
  // y = 0) going to the quartic whatever the rounding of the ends.
  if (major_ > minor_) {
    const double hole = (major_ - minor_) * (major_ - minor_) * (1 - 1e-9);
    auto rho2 = [&](double t) {
      const double x = p.x + t * u.x, z = p.z + t * u.z;
      return x * x + z * z;
    };
    if (rho2(s_lo) < hole && rho2(s_hi) < hole) return false;
  }

  // With |p + s·u|² = s² + 2m·s + pp (m = p·u, zero up to rounding) and k = pp + R² − r²:
  //   (s² + 2m·s + k)² − 4R²((p_x + s·u_x)² + (p_z + s·u_z)²) = 0.
  const double R2 = major_ * major_;
  const double m = dot(p, u);
  const double k = pp + R2 - minor_ * minor_;
  ch.c[0] = 1;
  ch.c[1] = 4 * m;
  ch.c[2] = 4 * m * m + 2 * k - 4 * R2 * (u.x * u.x + u.z * u.z);
  ch.c[3] = 4 * m * k - 8 * R2 * (p.x * u.x + p.z * u.z);
  ch.c[4] = k * k - 4 * R2 * (p.x * p.x + p.z * p.z);
  ch.p = p;
  ch.u = u;
  ch.s0 = s0;
  ch.s_lo = s_lo;
  ch.s_hi = s_hi;
  return true;
}

int Torus::solid_spans(const Chord& ch, double enter[2], double exit[2]) const {
  double s[4];
  int n;
  if (sturm_) {
    // A little margin: a root on the bound itself must not fall outside by rounding.
    const double margin = 1e-9 * (major_ + minor_);
    n = solve_polynomial_sturm(ch.c, 4, ch.s_lo - margin, ch.s_hi + margin, s);
  } else {
    n = solve_quartic(ch.c, s);
  }
  if (n < 2) return 0;

  // Keep the gaps between consecutive roots whose midpoint is inside the tube, merging
  // neighbours (an inner surface of a self-intersecting torus separates two inside gaps).
  const double r2 = minor_ * minor_;
  auto inside_at = [&](double t) {
    const Vec3 q = ch.p + t * ch.u;
    const double radial = std::sqrt(q.x * q.x + q.z * q.z) - major_;
    return radial * radial + q.y * q.y <= r2;
  };
  int count = 0;
  bool open = false;
  for (int i = 0; i + 1 < n; ++i) {
    const bool inside = s[i] < s[i + 1] && inside_at(0.5 * (s[i] + s[i + 1]));
    if (inside && !open) {
      enter[count] = s[i];
      open = true;
    } else if (!inside && open) {
      exit[count++] = s[i];
      open = false;
    }
  }
  if (open) exit[count++] = s[n - 1];
  for (int i = 0; i < count; ++i) {
    enter[i] = (ch.s0 + enter[i]) * ch.inv_len;
    exit[i] = (ch.s0 + exit[i]) * ch.inv_len;
  }
  return count;
}

std::optional<Hit> Torus::intersect(const Ray& ray, double t_min, double t_max) const {
  Chord ch;
  if (!chord(object_ray(ray), ch)) return std::nullopt;
  if (!sturm_ && major_ > minor_) {
    // Only the first crossing in (t_min, t_max) matters: search that part of the chord.
    const double lo = std::max(ch.s_lo, t_min * ch.len - ch.s0), hi = std::min(ch.s_hi, t_max * ch.len - ch.s0);
    if (!(lo < hi)) return std::nullopt;
    double s;
    const int found = first_quartic_root(ch.c, lo, hi, s);
    if (found == 0) return std::nullopt;
    if (found > 0) {
      const double t = (ch.s0 + s) * ch.inv_len;
      if (t > t_min && t < t_max) return Hit{t, this, 0};
    }
    // Undecided, or a crossing that rounds onto t_min: all the roots, as below.
  }
  double enter[2], exit[2];
  const int n = solid_spans(ch, enter, exit);
  for (int i = 0; i < n; ++i) {
    if (enter[i] > t_min && enter[i] < t_max) return Hit{enter[i], this, 0};
    if (exit[i] > t_min && exit[i] < t_max) return Hit{exit[i], this, 0};
  }
  return std::nullopt;
}

void Torus::object_spans(const Ray& r, SpanList& out) const {
  Chord ch;
  if (!chord(r, ch)) return;
  double enter[2], exit[2];
  const int n = solid_spans(ch, enter, exit);
  for (int i = 0; i < n; ++i) out.push_back({{enter[i], this, 0}, {exit[i], this, 0}});
}

Vec3 Torus::object_normal(const Vec3& p, std::int32_t) const {
  // From the nearest point of the tube's centre circle to p: the gradient's direction on
  // the surface, without the quartic's large cancelling terms.
  const double rho = std::sqrt(p.x * p.x + p.z * p.z);
  if (rho == 0) {  // on the axis (only on the surface when R < r): the quartic's gradient
    const double g = dot(p, p) + major_ * major_ - minor_ * minor_;
    return {0, p.y * g, 0};
  }
  const double f = 1 - major_ / rho;
  return {p.x * f, p.y, p.z * f};
}

bool Torus::object_inside(const Vec3& p) const {
  const double radial = std::sqrt(p.x * p.x + p.z * p.z) - major_;
  return radial * radial + p.y * p.y <= minor_ * minor_;
}

}  // namespace solidray

namespace solidray {

bool Torus::object_uv(const Vec3& p, std::int32_t, Vec3& uv) const {
  uv = torus_uv(p, major_);
  return true;
}

}  // namespace solidray
