#pragma once

#include "geometry/shape.hpp"

namespace solidray {

// disc { <centre>, <normal>, radius [, hole_radius] }: the flat annulus of points p on the
// plane n·(p − centre) = 0 with hole_radius ≤ |p − centre| ≤ radius (n normalised).
//
// A disc is an open surface, not a solid. Like POV-Ray, its inside is the half-space
// behind the plane, n·(p − centre) < 0, which is what inside() answers and what spans()
// describes, so a disc inside CSG clips the way POV-Ray's does. Where the ray crosses the
// plane outside the annulus, the span end carries part kPlaneOnly (negative): a boundary
// of the inside region with no surface there. CSG code must not stop on span ends with a
// negative part (the same convention as the open ends of Cylinder and Cone).
//
// bounds() bound the visible annulus, not the half-space: that is POV-Ray's bounding box
// for a disc, and POV-Ray bounds a CSG intersection by the common part of its children's
// boxes, so `intersection { disc {…} sphere {…} }` shows only the disc (checked by
// rendering with POV-Ray 3.7 here). But the spans reach beyond bounds(), and POV-Ray's
// inside test ignores boxes: `difference { sphere {…} disc {…} }` cuts the sphere along
// the whole plane, not only within the disc's box: CSG culls its operands by
// solid_bounds(), which for a disc is unbounded.
class Disc final : public TransformedShape {
 public:
  static constexpr std::int32_t kSurface = 0;
  static constexpr std::int32_t kPlaneOnly = -1;

  Disc(const Vec3& centre, const Vec3& normal, double radius, double hole_radius = 0,
       const Transform& world_from_object = {}, bool inverted = false);

  Bounds3 bounds() const override;
  Bounds3 solid_bounds() const override { return Bounds3::infinite(); }
  std::optional<Hit> intersect(const Ray& ray, double t_min, double t_max) const override;

 protected:
  Vec3 object_normal(const Vec3& p, std::int32_t part) const override;
  bool object_inside(const Vec3& p) const override;
  void object_spans(const Ray& object_ray, SpanList& out) const override;

 private:
  // Whether the plane crossing at t lies on the annulus.
  bool on_disc(const Ray& r, double t) const;

  Vec3 centre_, normal_;
  double radius_squared_, hole_radius_squared_;
  double radius_;
};

}  // namespace solidray
