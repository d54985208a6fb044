#include "geometry/cylinder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace solidray {

Transform frame_along_axis(const Vec3& base, const Vec3& cap, double radial_scale) {
  const Vec3 axis = cap - base;
  if (length_squared(axis) == 0) throw InputError("degenerate shape: the base and cap points coincide");
  if (!(radial_scale > 0)) throw InputError("degenerate shape: the radius must be positive");
  const Vec3 w = normalize(axis);
  // A helper axis far from w (its smallest component) gives a well-conditioned cross product.
  const Vec3 a = abs(w);
  const Vec3 helper = (a.x <= a.y && a.x <= a.z) ? Vec3(1, 0, 0) : (a.y <= a.z ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
  const Vec3 u = normalize(cross(helper, w));
  const Vec3 v = cross(w, u);
  Matrix4 m = Matrix4::identity();
  for (int i = 0; i < 3; ++i) {
    m.m[i][0] = radial_scale * u[i];
    m.m[i][1] = radial_scale * v[i];
    m.m[i][2] = axis[i];
    m.m[i][3] = base[i];
  }
  return Transform(m);
}

Cylinder::Cylinder(const Vec3& base, const Vec3& cap, double radius, bool open, const Transform& world_from_object,
                   bool inverted)
    : TransformedShape(frame_along_axis(base, cap, radius).then(world_from_object), inverted), open_(open) {}

Bounds3 Cylinder::bounds() const {
  if (inverted()) return Bounds3::infinite();
  // The convex hull of its two end discs (unit radius about the z axis at z = 0 and 1).
  const Transform& m = world_from_object();
  return united(m.round_bounds(Vec3(0, 0, 0), 1, true, true, false), m.round_bounds(Vec3(0, 0, 1), 1, true, true, false));
}

bool Cylinder::solid_span(const Ray& r, SpanEnd& enter, SpanEnd& exit) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const Vec3& o = r.origin;
  const Vec3& d = r.direction;
  // The infinite tube x² + y² ≤ 1: a·t² + 2h·t + c ≤ 0. As for the sphere, the
  // discriminant h² − a·c is a·(1 − |closest|²) with `closest` the ray's nearest approach
  // to the axis (in x, y), so grazing and far-away rays lose no digits.
  double tube0 = -inf, tube1 = inf;
  const double a = d.x * d.x + d.y * d.y;
  if (a == 0) {
    if (o.x * o.x + o.y * o.y > 1) return false;  // parallel to the axis, outside the tube
  } else {
    const double h = o.x * d.x + o.y * d.y;
    const double cx = o.x - (h / a) * d.x, cy = o.y - (h / a) * d.y;
    const double disc = a * (1 - (cx * cx + cy * cy));
    if (!(disc > 0)) return false;  // a tangent ray touches no volume
    const double c = o.x * o.x + o.y * o.y - 1;
    const double q = -(h + std::copysign(std::sqrt(disc), h));
    tube0 = q / a;
    tube1 = c / q;
    if (tube0 > tube1) std::swap(tube0, tube1);
  }
  // The slab 0 ≤ z ≤ 1 between the end planes.
  double slab0 = -inf, slab1 = inf;
  std::int32_t cap0 = kBaseCap, cap1 = kTopCap;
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
  if (open_) {
    cap0 = cap0 == kBaseCap ? kOpenBase : kOpenTop;
    cap1 = cap1 == kBaseCap ? kOpenBase : kOpenTop;
  }
  enter = tube0 >= slab0 ? SpanEnd{tube0, this, kTube} : SpanEnd{slab0, this, cap0};
  exit = tube1 <= slab1 ? SpanEnd{tube1, this, kTube} : SpanEnd{slab1, this, cap1};
  return enter.t < exit.t;
}

std::optional<Hit> Cylinder::intersect(const Ray& ray, double t_min, double t_max) const {
  SpanEnd enter, exit;
  const Ray r = object_ray(ray);
  if (!solid_span(r, enter, exit)) return std::nullopt;
  // POV-Ray 3.7 drops a cylinder's crossings farther than pov_max_distance from the ray's
  // start as measured in this unit space (radius 1, length 1), not in the world: a cylinder
  // of radius 0.01 seen from the side vanishes beyond 1e5 (measured).
  auto hit = nearest_surface_end(this, enter, exit, t_min, t_max);
  if (hit && beyond_reach(pov_max_distance * pov_max_distance, r, hit->t)) return std::nullopt;
  return hit;
}

void Cylinder::object_spans(const Ray& r, SpanList& out) const {
  SpanEnd enter, exit;
  if (solid_span(r, enter, exit)) out.push_back({enter, exit});
}

Vec3 Cylinder::object_normal(const Vec3& p, std::int32_t part) const {
  switch (part) {
    case kTube:
      return {p.x, p.y, 0};
    case kBaseCap:
    case kOpenBase:
      return {0, 0, -1};
    default:
      return {0, 0, 1};
  }
}

bool Cylinder::object_inside(const Vec3& p) const { return p.x * p.x + p.y * p.y <= 1 && p.z >= 0 && p.z <= 1; }

}  // namespace solidray
