#include "geometry/plane.hpp"

#include <cmath>
#include <limits>

namespace solidray {

Plane::Plane(const Vec3& normal, double distance, const Transform& world_from_object, bool inverted)
    : TransformedShape(world_from_object, inverted), normal_(normalize(normal)), distance_(distance) {
  const Transform& m = this->world_from_object();
  world_normal_ = {dot(normal_, m.inverse_vector({1, 0, 0})), dot(normal_, m.inverse_vector({0, 1, 0})),
                   dot(normal_, m.inverse_vector({0, 0, 1}))};
  world_distance_ = distance_ - dot(normal_, m.inverse_point({0, 0, 0}));
  const Vec3 n = m.normal(normal_);
  unit_world_normal_ = normalize(inverted ? -n : n);
  // With the world normal along axis i alone (w = world_normal_[i], its other components
  // exactly 0), the solid is w·p_i < world_distance_: p_i below the surface's coordinate
  // when w > 0, above it when w < 0, and the other way round when inverted. The surface
  // itself lies on that coordinate, so the closed box holds it too. Rounding (the division
  // here, inside() evaluated in object space) is within the pads every user of a box adds.
  int axis = -1, nonzero = 0;
  for (int i = 0; i < 3; ++i)
    if (world_normal_[i] != 0) {
      axis = i;
      ++nonzero;
    }
  if (nonzero == 1) {
    const double w = world_normal_[axis];
    const double at = world_distance_ / w;
    if (std::isfinite(at)) {
      if ((w > 0) != inverted)
        bounds_.hi[axis] = at;
      else
        bounds_.lo[axis] = at;
    }
  }
}

std::optional<Hit> Plane::intersect(const Ray& ray, double t_min, double t_max) const {
  return crossing(ray, t_min, t_max);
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
