#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// plane { <n>, d }: the surface n·p = d with n normalised. Like POV-Ray's plane it is a
// solid, the half-space n·p < d on the side away from the normal; it has no finite bounds.
// A half-space whose world normal lies along an axis is bounded on one side of that axis
// (plane { y, 1 } is y ≤ 1), and bounds() says so: the component-wise overlap that bounds
// a CSG intersection then becomes finite (a cylinder between two planes), so Embree can
// cull it. Any other orientation is unbounded along every axis.
// POV-Ray keeps d as written when it normalises n (checked against its renders).
class Plane final : public TransformedShape {
 public:
  Plane(const Vec3& normal, double distance, const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override { return bounds_; }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  // intersect(), not virtual and inline, for callers that know they hold a plane. (Not
  // intersect() itself inline: the compiler would then guess every Shape::intersect call
  // beside it to be this one and test for it.) In world space (see world_normal_): every
  // ray of a scene with a floor meets the plane, and the object-space ray cost more than
  // the test itself. t is the same parameter.
  std::optional<Hit> crossing(const Ray& ray, double t_min, double t_max) const {
    const double rate = dot(world_normal_, ray.direction);
    if (rate == 0) return std::nullopt;  // parallel: on the plane counts as no crossing
    const double t = (world_distance_ - dot(world_normal_, ray.origin)) / rate;
    if (t > t_min && t < t_max) return Hit{t, this, 0};
    return std::nullopt;
  }
  // The object normal does not depend on the point, so neither does the world one:
  // TransformedShape::normal's result, computed once.
  Vec3 normal(const Ray&, const Hit&) const override { return unit_world_normal_; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  Vec3 normal_;
  double distance_;
  // The same surface as world_normal_·p = world_distance_ in world space (world_normal_
  // not normalised), so intersect() needs no object-space ray: with object point
  // A·p + b for world point p, n·(A·p + b) − d = (Aᵀn)·p − (d − n·b).
  Vec3 world_normal_;
  double world_distance_;
  Vec3 unit_world_normal_;  // normalize(±world_from_object().normal(normal_)), − when inverted
  Bounds3 bounds_ = Bounds3::infinite();
};

}  // namespace solidray
