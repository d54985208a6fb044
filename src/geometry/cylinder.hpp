#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// The object-to-world map of a shape built along an axis: object z runs from `base`
// (z = 0) to `cap` (z = 1) and object x, y are scaled by `radial_scale` about the axis.
// The choice of the perpendicular axes is arbitrary but deterministic (rotational symmetry).
// Throws InputError when base == cap or radial_scale ≤ 0.
Transform frame_along_axis(const Vec3& base, const Vec3& cap, double radial_scale);

// cylinder { <base>, <cap>, radius [open] }: in object space the unit cylinder
// x² + y² ≤ 1, 0 ≤ z ≤ 1 (base at z = 0, cap at z = 1), placed by
// world_from_object = frame_along_axis(base, cap, radius) then the object's transforms.
//
// Built as in the ray-casting notes: the infinite tube's span along the ray intersected
// with the slab between the two end planes; a span end on an end plane is a cap.
// `open` removes the caps: only the tube is a surface, but, as in POV-Ray, the inside is
// still the solid cylinder, so span ends on the missing caps carry a negative part
// (kOpenBase, kOpenTop) that CSG code must not stop on (see Disc).
class Cylinder final : public TransformedShape {
 public:
  enum Part : std::int32_t { kOpenTop = -2, kOpenBase = -1, kTube = 0, kBaseCap = 1, kTopCap = 2 };

  Cylinder(const Vec3& base, const Vec3& cap, double radius, bool open = false, const Transform& world_from_object = {},
           bool inverted = false);

  Bounds3 bounds() const override;
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;
  bool open() const { return open_; }

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // The solid span along an object-space ray, with its ends' parts; false if none.
  bool solid_span(const Ray& r, SpanEnd& enter, SpanEnd& exit) const;

  bool open_;
};

}  // namespace solidray
