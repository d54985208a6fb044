#include "geometry/cone.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/polynomial_roots.hpp"
#include "geometry/cylinder.hpp"

namespace solidray {

namespace {

double checked_largest_radius(double base_radius, double cap_radius) {
  if (base_radius < 0 || cap_radius < 0) throw InputError("cone: a radius is negative");
  const double s = std::max(base_radius, cap_radius);
  if (!(s > 0)) throw InputError("cone: both radii are zero");
  return s;
}

}  // namespace

Cone::Cone(const Vec3& base, double base_radius, const Vec3& cap, double cap_radius, bool open,
           const Transform& world_from_object, bool inverted)
    : TransformedShape(
          frame_along_axis(base, cap, checked_largest_radius(base_radius, cap_radius)).then(world_from_object),
          inverted),
      rho0_(base_radius / std::max(base_radius, cap_radius)),
      slope_((cap_radius - base_radius) / std::max(base_radius, cap_radius)),
      open_(open) {}

Bounds3 Cone::bounds() const {
  if (inverted()) return Bounds3::infinite();
  // The convex hull of its end discs: radius ρ₀ at z = 0 and ρ₀ + slope at z = 1.
  const Transform& m = world_from_object();
  return united(m.round_bounds(Vec3(0, 0, 0), rho0_, true, true, false),
                m.round_bounds(Vec3(0, 0, 1), rho0_ + slope_, true, true, false));
}

bool Cone::solid_span(const Ray& r, SpanEnd& enter, SpanEnd& exit) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const Vec3& o = r.origin;
  const Vec3& d = r.direction;
  // Along the ray ρ(z(t)) = e + g·t, so x² + y² − ρ² = a·t² + b·t + c. a ≈ 0 (a ray
  // parallel to the cone's side) is handled by the stable quadratic: one root stays
  // precise and the other goes far away.
  const double e = rho0_ + slope_ * o.z, g = slope_ * d.z;
  const double a = d.x * d.x + d.y * d.y - g * g;
  const double b = 2 * (o.x * d.x + o.y * d.y - e * g);
  const double c = o.x * o.x + o.y * o.y - e * e;
  double lo[2], hi[2];
  const int pieces = quadratic_nonpositive_intervals(a, b, c, lo, hi);
  if (pieces == 0) return false;
  // The slab 0 ≤ z ≤ 1.
  double slab0 = -inf, slab1 = inf;
  std::int32_t cap0 = open_ ? kOpenBase : kBaseCap, cap1 = open_ ? kOpenTop : kTopCap;
  if (d.z == 0) {
    if (o.z < 0 || o.z > 1) return false;
  } else {
    slab0 = -o.z / d.z;
    slab1 = (1 - o.z) / d.z;
    if (d.z < 0) {
      std::swap(slab0, slab1);
      std::swap(cap0, cap1);
    }
  }
  // The truncated cone is convex, so the clipped pieces form one span: two pieces survive
  // the slab only when they meet at the apex (ρ = 0 at an end), and their hull is the span.
  bool any = false;
  for (int i = 0; i < pieces; ++i) {
    const SpanEnd piece_enter = lo[i] >= slab0 ? SpanEnd{lo[i], this, kTube} : SpanEnd{slab0, this, cap0};
    const SpanEnd piece_exit = hi[i] <= slab1 ? SpanEnd{hi[i], this, kTube} : SpanEnd{slab1, this, cap1};
    if (!(piece_enter.t < piece_exit.t)) continue;
    if (!any) enter = piece_enter;
    exit = piece_exit;
    any = true;
  }
  return any;
}

std::optional<Hit> Cone::intersect(const Ray& ray, double t_min, double t_max) const {
  SpanEnd enter, exit;
  const Ray r = object_ray(ray);
  if (!solid_span(r, enter, exit)) return std::nullopt;
  // POV-Ray 3.7 drops a cone's crossings farther than pov_max_distance from the ray's start
  // as measured in its own unit cone: the larger radius across, and along the axis the
  // distance from the wide end to the apex, length/|slope| (the length if the radii are
  // equal). Measured: cone { 0, 1, 2z, 0.5 } is hit along its axis up to 4e7, not 1e7.
  auto hit = nearest_surface_end(this, enter, exit, t_min, t_max);
  if (!hit) return hit;
  const double axial = slope_ != 0 ? std::abs(slope_) : 1.0;
  const Ray unit_cone{r.origin, {r.direction.x, r.direction.y, r.direction.z * axial}};
  if (beyond_reach(pov_max_distance * pov_max_distance, unit_cone, hit->t)) return std::nullopt;
  return hit;
}

void Cone::object_spans(const Ray& r, SpanList& out) const {
  SpanEnd enter, exit;
  if (solid_span(r, enter, exit)) out.push_back({enter, exit});
}

Vec3 Cone::object_normal(const Vec3& p, std::int32_t part) const {
  switch (part) {
    case kTube:
      return {p.x, p.y, -(rho0_ + slope_ * p.z) * slope_};  // ½∇(x² + y² − ρ(z)²)
    case kBaseCap:
    case kOpenBase:
      return {0, 0, -1};
    default:
      return {0, 0, 1};
  }
}

bool Cone::object_inside(const Vec3& p) const {
  const double rho = rho0_ + slope_ * p.z;
  return p.z >= 0 && p.z <= 1 && p.x * p.x + p.y * p.y <= rho * rho;
}

}  // namespace solidray
