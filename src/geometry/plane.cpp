#include "geometry/plane.hpp"

#include <limits>

namespace solidray {

Plane::Plane(const Vec3& normal, double distance, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), normal_(normalize(normal)), distance_(distance) {}

std::optional<Hit> Plane::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  const double rate = dot(normal_, r.direction);
  if (rate == 0) return std::nullopt;  // parallel: on the plane counts as no crossing
  const double t = (distance_ - dot(normal_, r.origin)) / rate;
  if (t > t_min && t < t_max) return Hit{t, this, 0};
  return std::nullopt;
}

void Plane::object_spans(const Ray& r, SpanList& out) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // f(t) = n·(o + t·v) − d is linear in t; the solid is f < 0.
  const double f0 = dot(normal_, r.origin) - distance_;
  const double rate = dot(normal_, r.direction);
  if (rate == 0) {
    if (f0 < 0) out.push_back({{-inf, this, 0}, {inf, this, 0}});
    return;
  }
  const double t = -f0 / rate;
  if (rate > 0)
    out.push_back({{-inf, this, 0}, {t, this, 0}});  // leaving the solid at t
  else
    out.push_back({{t, this, 0}, {inf, this, 0}});   // entering it at t
}

Vec3 Plane::object_normal(const Vec3&, std::int32_t) const { return normal_; }

bool Plane::object_inside(const Vec3& p) const { return dot(normal_, p) < distance_; }

}  // namespace solidray
