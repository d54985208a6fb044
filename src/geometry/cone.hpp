#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// cone { <base>, base_radius, <cap>, cap_radius [open] }: a truncated cone (either radius
// may be 0; equal radii make it a cylinder). In object space, with s = max(base_radius,
// cap_radius), z runs from the base (z = 0) to the cap (z = 1) and the radius is
// ρ(z) = ρ0 + k·z, ρ0 = base_radius/s, k = (cap_radius − base_radius)/s; the solid is
//   x² + y² ≤ ρ(z)²,  0 ≤ z ≤ 1,
// placed by world_from_object = frame_along_axis(base, cap, s) then the object's transforms.
// Writing the cone this way, rather than about its apex, keeps nearly equal radii (an
// apex far away) as well conditioned as a cylinder.
//
// Built like Cylinder: the infinite double cone's spans along the ray clipped to the slab
// between the end planes (the slab holds only one nappe, since ρ ≥ 0 at both ends);
// end-plane span ends are the caps. `open` works as for Cylinder (negative parts on the
// missing caps; the inside stays solid).
class Cone final : public TransformedShape {
 public:
  enum Part : std::int32_t { kOpenTop = -2, kOpenBase = -1, kTube = 0, kBaseCap = 1, kTopCap = 2 };

  Cone(const Vec3& base, double base_radius, const Vec3& cap, double cap_radius, bool open = false,
       const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  bool open() const { return open_; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  bool solid_span(const Ray& r, SpanEnd& enter, SpanEnd& exit) const;

  double rho0_, slope_;
  bool open_;
};

}  // namespace solidray
