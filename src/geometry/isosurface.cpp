#include "geometry/isosurface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "geometry/sampled_surface.hpp"

namespace solidray {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
}

Isosurface::Isosurface(Settings settings, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), s_(std::move(settings)) {
  if (!s_.function || s_.function->parameter_count() != 3)
    throw std::invalid_argument("an isosurface needs a function of x, y and z");
  if (!(s_.accuracy > 0) || !(s_.max_gradient > 0))
    throw std::invalid_argument("an isosurface's accuracy and max_gradient must be positive");
  if (s_.sphere_container && !(s_.radius > 0)) throw std::invalid_argument("the container sphere's radius must be positive");
  const Vec3 lo = min(s_.box_lo, s_.box_hi), hi = max(s_.box_lo, s_.box_hi);
  s_.box_lo = lo;
  s_.box_hi = hi;
}

Bounds3 Isosurface::bounds() const {
  if (inverted()) return Bounds3::infinite();
  if (s_.sphere_container) return world_from_object().round_bounds(s_.centre, s_.radius, true, true, true);
  return world_from_object().bounds(Bounds3{s_.box_lo, s_.box_hi});
}

bool Isosurface::container_contains(const Vec3& p) const {
  if (s_.sphere_container) return length_squared(p - s_.centre) <= s_.radius * s_.radius;
  return p.x >= s_.box_lo.x && p.x <= s_.box_hi.x && p.y >= s_.box_lo.y && p.y <= s_.box_hi.y &&
         p.z >= s_.box_lo.z && p.z <= s_.box_hi.z;
}

bool Isosurface::chord(const Ray& r, double& t0, double& t1, std::int32_t& part0, std::int32_t& part1) const {
  if (s_.sphere_container) {
    // |o − c + t·d|² = R²: the roots as in Sphere::roots, on the offset origin.
    const Vec3 o = r.origin - s_.centre;
    const double a = dot(r.direction, r.direction), h = dot(o, r.direction);
    const Vec3 closest = o - (h / a) * r.direction;
    const double disc = a * (s_.radius * s_.radius - dot(closest, closest));
    if (!(disc > 0)) return false;
    const double q = -(h + std::copysign(std::sqrt(disc), h));
    t0 = q / a;
    t1 = (dot(o, o) - s_.radius * s_.radius) / q;
    if (t0 > t1) std::swap(t0, t1);
    part0 = part1 = sphere_part;
    return true;
  }
  t0 = -infinity;
  t1 = infinity;
  part0 = part1 = 1;
  for (int axis = 0; axis < 3; ++axis) {
    const double o = r.origin[axis], d = r.direction[axis];
    const double lo = s_.box_lo[axis], hi = s_.box_hi[axis];
    if (d == 0) {
      if (o < lo || o > hi) return false;
      continue;
    }
    double a = (lo - o) / d, b = (hi - o) / d;
    std::int32_t pa = 1 + 2 * axis, pb = 2 + 2 * axis;  // the low face, the high face
    if (a > b) {
      std::swap(a, b);
      std::swap(pa, pb);
    }
    if (a > t0) {
      t0 = a;
      part0 = pa;
    }
    if (b < t1) {
      t1 = b;
      part1 = pb;
    }
  }
  return t0 < t1;
}

double Isosurface::narrow(const Ray& r, double lo, double hi, bool lo_inside) const {
  return bisect_change(r, lo, hi, lo_inside, [this](const Vec3& p) { return level(p) < 0; });
}

template <class F>
bool Isosurface::walk(const Ray& r, double a, double va, double b, F&& crossed) const {
  const double speed = length(r.direction);
  const double rate = s_.max_gradient * speed;  // the most |g| can change per unit of t
  // At least `accuracy` — and at least 10⁻⁵ of the segment, so that a walk takes at most
  // 10⁵ steps even in a huge container (a render must not stall on one ray).
  const double min_step = std::max(s_.accuracy / speed, 1e-5 * (b - a));
  double t = a, v = va;
  while (t < b) {
    // No root lies nearer than |v| / rate; NaN (a function undefined here) steps the least.
    const double safe = std::abs(v) / rate;
    const double step = safe > min_step ? safe : min_step;
    const double t2 = std::min(t + step, b);
    const double v2 = level(r.at(t2));
    if ((v < 0) != (v2 < 0)) {
      if (!crossed(narrow(r, t, t2, v < 0))) return v2 < 0;
    }
    if (!(t2 > t)) break;  // no progress in double precision
    t = t2;
    v = v2;
  }
  return v < 0;
}

std::optional<Hit> Isosurface::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  double c0, c1;
  std::int32_t p0, p1;
  if (!chord(r, c0, c1, p0, p1)) return std::nullopt;
  const double a = std::max(c0, t_min), b = std::min(c1, t_max);
  if (!(a < b)) return std::nullopt;
  const double va = level(r.at(a));
  // Entering the container into the solid: the container's face is the surface.
  if (c0 > t_min && va < 0 && !s_.open) return Hit{c0, this, p0};
  std::optional<Hit> found;
  const bool inside_at_end = walk(r, a, va, b, [&](double t) {
    if (t > t_min && t < t_max) {
      found = Hit{t, this, 0};
      return false;
    }
    return true;
  });
  if (found) return found;
  if (inside_at_end && c1 < t_max && !s_.open) return Hit{c1, this, p1};
  return std::nullopt;
}

void Isosurface::object_spans(const Ray& r, SpanList& out) const {
  double c0, c1;
  std::int32_t p0, p1;
  if (!chord(r, c0, c1, p0, p1)) return;
  const double v0 = level(r.at(c0));
  bool inside = v0 < 0;
  SpanEnd enter{c0, this, container_part(p0)};
  walk(r, c0, v0, c1, [&](double t) {
    if (inside) {
      out.push_back({enter, {t, this, 0}});
    } else {
      enter = {t, this, 0};
    }
    inside = !inside;
    return true;
  });
  if (inside) out.push_back({enter, {c1, this, container_part(p1)}});
}

Vec3 Isosurface::object_normal(const Vec3& p, std::int32_t part) const {
  if (part < 0) part = -part - 1;
  if (part == sphere_part) return p - s_.centre;
  if (part > 0) {
    const int axis = (part - 1) / 2;
    Vec3 n(0.0);
    n[axis] = part % 2 == 1 ? -1.0 : 1.0;
    return n;
  }
  // The gradient by central differences, the step 10⁻⁶ of the point's magnitude.
  const Vec3 g = central_gradient(p, 1e-6, [this](const Vec3& q) { return level(q); });
  if (length_squared(g) > 0) return g;
  return Vec3(0, 1, 0);  // a flat spot: any normal is as good
}

bool Isosurface::object_inside(const Vec3& p) const { return container_contains(p) && level(p) < 0; }

}  // namespace solidray
