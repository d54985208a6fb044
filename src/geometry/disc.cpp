#include "geometry/disc.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace solidray {

Disc::Disc(const Vec3& centre, const Vec3& normal, double radius, double hole_radius,
           const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted),
      centre_(centre),
      normal_(normalize(normal)),
      radius_squared_(radius * radius),
      hole_radius_squared_(hole_radius * hole_radius),
      radius_(std::abs(radius)) {
  if (length_squared(normal) == 0) throw InputError("disc: the normal vector is zero");
}

Bounds3 Disc::bounds() const {
  // The annulus spans radius·√(1 − n_i²) along each axis i around its centre.
  Vec3 half;
  for (int i = 0; i < 3; ++i) half[i] = radius_ * std::sqrt(std::max(0.0, 1 - normal_[i] * normal_[i]));
  return world_from_object().bounds(Bounds3{centre_ - half, centre_ + half});
}

bool Disc::on_disc(const Ray& r, double t) const {
  const double d2 = length_squared(r.at(t) - centre_);
  return d2 <= radius_squared_ && d2 >= hole_radius_squared_;
}

std::optional<Hit> Disc::intersect(const Ray& ray, double t_min, double t_max) const {
  const Ray r = object_ray(ray);
  const double rate = dot(normal_, r.direction);
  if (rate == 0) return std::nullopt;  // in or parallel to the plane: no crossing
  const double t = dot(normal_, centre_ - r.origin) / rate;
  if (t > t_min && t < t_max && on_disc(r, t)) return Hit{t, this, kSurface};
  return std::nullopt;
}

void Disc::object_spans(const Ray& r, SpanList& out) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // The half-space n·(p − centre) < 0 along the ray, as for Plane.
  const double f0 = dot(normal_, r.origin - centre_);
  const double rate = dot(normal_, r.direction);
  if (rate == 0) {
    if (f0 < 0) out.push_back({{-inf, this, kPlaneOnly}, {inf, this, kPlaneOnly}});
    return;
  }
  const double t = -f0 / rate;
  const SpanEnd crossing{t, this, on_disc(r, t) ? kSurface : kPlaneOnly};
  if (rate > 0)
    out.push_back({{-inf, this, kPlaneOnly}, crossing});
  else
    out.push_back({crossing, {inf, this, kPlaneOnly}});
}

Vec3 Disc::object_normal(const Vec3&, std::int32_t) const { return normal_; }

bool Disc::object_inside(const Vec3& p) const { return dot(normal_, p - centre_) < 0; }

}  // namespace solidray
